"""A tour of the semloc module: render the station, record and read a dataset, detect and
localize on numpy arrays, run the closed loop, with timings of the numpy conversion against the
C++ calls. Run from the build tree:

    PYTHONPATH=build/python python3 python/examples/tour.py [--out DIR]
"""

import argparse
import math
import pathlib
import statistics
import tempfile
import time

import numpy as np

import semloc

ROOT = pathlib.Path(__file__).resolve().parents[2]


def timed(call, repeat):
    """Median wall time of call() in milliseconds, and its last result."""
    times, result = [], None
    for _ in range(repeat):
        start = time.perf_counter()
        result = call()
        times.append((time.perf_counter() - start) * 1e3)
    return statistics.median(times), result


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=pathlib.Path, default=None,
                        help="folder for the dataset and the run (default: a temporary one)")
    args = parser.parse_args()
    out = args.out or pathlib.Path(tempfile.mkdtemp(prefix="semloc-tour-"))

    scene = semloc.Scene.load(ROOT / "scenes" / "station.yaml")
    print(f"scene {scene.name}: {len(scene.landmarks)} landmarks of {scene.classes}, "
          f"{len(scene.trajectory)} trajectory frames")
    sim = semloc.Simulator(scene)
    pose = scene.trajectory[10]
    sim.render(pose)  # the first render compiles the shaders
    for width, height in ((2048, 512), (1024, 256)):
        totals, cpps = [], []
        for _ in range(20):
            start = time.perf_counter()
            frame = sim.render(pose, width=width, height=height)
            totals.append((time.perf_counter() - start) * 1e3)
            cpps.append(sim.last_render_ms)
        total_ms, cpp_ms = statistics.median(totals), statistics.median(cpps)
        conversion_ms = statistics.median(t - c for t, c in zip(totals, cpps))
        copy_ms, _ = timed(lambda: {k: np.array(frame[k]) for k in ("rgb", "range", "class",
                                                                      "instance")}, 10)
        print(f"render {width} x {height}: {total_ms:.1f} ms in Python, {cpp_ms:.1f} ms of it in "
              f"C++ -> conversion {conversion_ms:.2f} ms (no pixel copied; copying the four "
              f"arrays would take {copy_ms:.2f} ms)")
    visible = frame["annotations"]["landmarks"]
    print(f"  {len(visible)} landmarks visible; rgb {frame['rgb'].shape} {frame['rgb'].dtype}, "
          f"range {np.nanmin(frame['range']):.2f}..{np.max(frame['range'][np.isfinite(frame['range'])]):.2f} m")

    dataset_dir = out / "dataset"
    status, _, err = semloc.cli(["dataset", str(scene.path), "--out", str(dataset_dir),
                                 "--frames", "10", "--force"])
    assert status == 0, err
    dataset = semloc.Dataset(dataset_dir)
    read_ms, _ = timed(lambda: dataset[3], 5)
    frames = list(dataset)
    print(f"dataset {dataset_dir}: {len(dataset)} frames, frame read {read_ms:.1f} ms; frame 3 "
          f"has {len(frames[3]['odometry'])} odometry readings and scans "
          f"{ {k: v['points'].shape for k, v in frames[3]['scans'].items()} }")

    detector = semloc.SoftDetector(sim)
    pf = semloc.ParticleFilter(sim, particles=2000, seed=1, gain=0.5)
    pf.initialize_gaussian(frames[0]["pose"], 0.5, 5.0)
    for frame in frames:
        if len(frame["odometry"]):
            pf.predict_odometry(frame["odometry"])
        summary = pf.update(detector.detect(frame["rgb"]))
    x, y, _ = summary["estimate"]
    tx, ty, _ = frames[-1]["pose"]
    print(f"soft detector + particle filter on the dataset's arrays: final error "
          f"{math.hypot(x - tx, y - ty):.2f} m, {len(summary['modes'])} modes")

    start = time.perf_counter()
    metrics = semloc.run(scene.path, detector="soft", steps=40, out=out / "run")
    print(f"semloc.run: {time.perf_counter() - start:.1f} s, converged at step "
          f"{metrics['converged_step']}, final error {metrics['final_position_error_m']:.2f} m; "
          f"report {out / 'run' / 'report.html'}")


if __name__ == "__main__":
    main()
