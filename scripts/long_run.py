#!/usr/bin/env python3
"""Long runs with their resident memory: a 10,000-frame dataset and a 10,000-step closed loop.

Runs `semloc` as a child process, samples its resident set size (VmRSS, /proc) every 0.5 s and
prints the curve as numbers: RSS at 10 % steps of the run, after warm-up (the first 10 % of the
wall time), and the growth from there to the largest value of the last half, which the issue's
goal holds to <= 5 %. Usage:

    scripts/long_run.py [--semloc build/apps/semloc] [--out DIR] [--frames 10000] [--steps 10000]
                        [--only dataset|run]
"""

import argparse
import json
import math
import pathlib
import re
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]


def rss_mb(pid):
    try:
        for line in pathlib.Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    except (FileNotFoundError, ProcessLookupError):
        pass
    return None


def measure(name, command):
    """Runs COMMAND, sampling its RSS; returns the summary dict (and prints it)."""
    start = time.monotonic()
    child = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    samples = []  # (seconds since start, MB)
    while child.poll() is None:
        mb = rss_mb(child.pid)
        if mb is not None:
            samples.append((time.monotonic() - start, mb))
        time.sleep(0.5)
    err = child.stderr.read()
    wall = time.monotonic() - start
    if child.returncode != 0 or len(samples) < 10:
        sys.exit(f"{name}: exit {child.returncode} after {wall:.0f} s\n{err}")
    warm = [mb for t, mb in samples if t <= 0.1 * wall][-1]
    late = max(mb for t, mb in samples if t >= 0.5 * wall)
    curve = []
    for tenth in range(1, 11):
        at = [mb for t, mb in samples if t <= tenth * wall / 10.0]
        curve.append(round(at[-1], 1))
    summary = {"job": name, "wall_s": round(wall, 1), "samples": len(samples),
               "rss_after_warmup_mb": round(warm, 1), "rss_max_last_half_mb": round(late, 1),
               "rss_peak_mb": round(max(mb for _, mb in samples), 1),
               "growth_after_warmup": round(late / warm - 1.0, 4),
               "rss_at_each_tenth_mb": curve, "command": " ".join(map(str, command))}
    print(json.dumps(summary), flush=True)
    return summary


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--semloc", default=str(ROOT / "build" / "apps" / "semloc"))
    parser.add_argument("--out", type=pathlib.Path, default=None)
    parser.add_argument("--frames", type=int, default=10000)
    parser.add_argument("--steps", type=int, default=10000)
    parser.add_argument("--only", choices=("dataset", "run"))
    args = parser.parse_args()
    out = args.out or pathlib.Path(tempfile.mkdtemp(prefix="semloc-long-"))
    station = ROOT / "scenes" / "station.yaml"
    results = []
    if args.only in (None, "dataset"):
        # The station's path (178 m) with its frames close enough together for --frames of them;
        # `--set trajectory=...` replaces the whole trajectory entry.
        waypoints = json.loads(re.search(r"waypoints: (\[\[.*\]\])",
                                         station.read_text()).group(1))
        length = sum(math.dist(a, b) for a, b in zip(waypoints, waypoints[1:]))
        spacing = 0.999 * length / args.frames
        trajectory = (f"trajectory={{waypoints: {json.dumps(waypoints)}, speed: 1.0, "
                      f"frame_spacing: {spacing:.6f}}}")
        results.append(measure("dataset", [
            args.semloc, "dataset", station, "--out", out / "dataset", "--force",
            "--frames", str(args.frames), "--width", "256", "--height", "64",
            "--set", trajectory]))
    if args.only in (None, "run"):
        results.append(measure("run", [
            args.semloc, "run", station, "--detector", "soft", "--steps", str(args.steps),
            "--width", "1024", "--height", "256", "--particles", "2000", "--out", out / "run"]))
    failed = [r["job"] for r in results if r["growth_after_warmup"] > 0.05]
    sys.exit(f"memory grew more than 5 % after warm-up: {failed}" if failed else 0)


if __name__ == "__main__":
    main()
