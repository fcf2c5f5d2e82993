#!/usr/bin/env python3
"""Faults while `semloc dataset` and `semloc run --out` write, and what each leaves behind.

Cases: the output volume full (a 1 MiB tmpfs), a read-only output volume, the output path an
existing file, two writers aimed at the same folder at once, a forced replacement of an existing
dataset killed at random points, and a writer killed at random points (50 times by default).
Each must end with a non-zero exit and a clear message (or, when killed, no message at all),
a killed writer's temporary folder must be gone once the next writer to the same folder ran,
never a folder at --out that looks complete but is not, and never a change to another writer's
or an existing dataset's files: whatever is at --out afterwards is either nothing, the old
dataset byte for byte, or the new one byte for byte (compared with a reference written alone).
`semloc run --out` shares its folder with the user's files: there the cases are the volume
full, a read-only volume, the path an existing file, two runs into one folder at once, and a run
killed at random points of its writing (into a new folder and into one holding a user's file and
an earlier run's output); a folder with a metrics.json must hold one run's files whole, and the
user's file must be untouched.
The mounts need root; without it those cases are reported as skipped. Prints one JSON line per
case and exits 1 if any case failed.

    scripts/fault_matrix.py [--semloc build/apps/semloc] [--kills 50] [--seed 1]
                            [--only dataset|run]
"""

import argparse
import hashlib
import json
import os
import pathlib
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
STATION = ROOT / "scenes" / "station.yaml"


def tree_hash(folder):
    """A hash of every file's relative path and bytes under FOLDER, or None if it is missing."""
    folder = pathlib.Path(folder)
    if not folder.exists():
        return None
    digest = hashlib.sha256()
    for path in sorted(p for p in folder.rglob("*") if p.is_file()):
        digest.update(str(path.relative_to(folder)).encode() + b"\0" + path.read_bytes())
    return digest.hexdigest()


class Matrix:
    def __init__(self, semloc, work):
        self.semloc, self.work, self.failed = semloc, work, []

    def dataset_args(self, out, seed=3, force=False):
        args = [self.semloc, "dataset", str(STATION), "--out", str(out), "--frames", "6",
                "--width", "256", "--height", "64", "--seed", str(seed)]
        return args + (["--force"] if force else [])

    def run(self, args):
        done = subprocess.run(args, capture_output=True, text=True, timeout=300)
        return done.returncode, done.stderr.strip().splitlines()[-1:] or [""]

    def report(self, case, ok, **details):
        print(json.dumps({"case": case, "ok": ok, **details}), flush=True)
        if not ok:
            self.failed.append(case)

    def mount(self, name, options):
        point = self.work / name
        point.mkdir()
        done = subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", str(point)],
                              capture_output=True, text=True)
        return point if done.returncode == 0 else None

    def unmount(self, point):
        subprocess.run(["umount", str(point)], capture_output=True)

    def volume_cases(self, prefix, full_size, make_args):
        """The output volume full (a tmpfs of FULL_SIZE) and read-only: a non-zero exit and
        nothing left on the volume. MAKE_ARGS(folder) is the command writing into FOLDER."""
        for case, options in (("volume full", f"size={full_size}"),
                              ("read-only volume", "size=16m,ro")):
            point = self.mount(prefix.replace(": ", "_") + case.split()[0], options)
            if point is None:
                self.report(prefix + case, True, skipped="mount needs root")
                continue
            status, message = self.run(make_args(point))
            left = sorted(p.name for p in point.iterdir())
            self.report(prefix + case, status != 0 and not left, exit=status,
                        message=message[0], left_behind=left)
            self.unmount(point)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--semloc", default=str(ROOT / "build" / "apps" / "semloc"))
    parser.add_argument("--kills", type=int, default=50)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--only", choices=["dataset", "run"])
    args = parser.parse_args()
    work = pathlib.Path(tempfile.mkdtemp(prefix="semloc-faults-"))
    m = Matrix(args.semloc, work)
    rng = random.Random(args.seed)
    if args.only != "dataset":
        run_matrix(m, work, rng, args.kills)
    if args.only == "run":
        if m.failed:
            sys.exit(f"failed: {m.failed} (kept {work})")
        shutil.rmtree(work)
        return

    # References: the new dataset (seed 3) and an "existing" one (seed 4), each written alone.
    start = time.monotonic()
    status, _ = m.run(m.dataset_args(work / "reference", seed=3))
    duration = time.monotonic() - start
    assert status == 0, "the reference dataset could not be written"
    m.run(m.dataset_args(work / "existing_reference", seed=4))
    new_hash, old_hash = tree_hash(work / "reference"), tree_hash(work / "existing_reference")
    print(json.dumps({"reference_s": round(duration, 2), "work": str(work)}), flush=True)

    m.volume_cases("", "1m", lambda folder: m.dataset_args(folder / "ds"))

    a_file = work / "a_file"
    a_file.write_text("not a folder\n")
    status, message = m.run(m.dataset_args(a_file))
    m.report("output path is a file", status == 2 and a_file.read_text() == "not a folder\n",
             exit=status, message=message[0])

    # Two writers at once into one new folder: one dataset whole, the other refused.
    outcomes = {}
    for trial in range(5):
        out = work / f"together_{trial}"
        procs = [subprocess.Popen(m.dataset_args(out), stdout=subprocess.DEVNULL,
                                  stderr=subprocess.PIPE, text=True) for _ in range(2)]
        results = [(p.wait(), p.stderr.read().strip().splitlines()[-1:]) for p in procs]
        statuses = sorted(s for s, _ in results)
        ok = statuses[0] == 0 and statuses[1] != 0 and tree_hash(out) == new_hash
        loser = [msg for s, msg in results if s != 0]
        outcomes[trial] = {"exits": statuses, "message": (loser[0] or [""])[0] if loser else ""}
        if not ok:
            break
    m.report("two writers, one folder", all(o["exits"][0] == 0 and o["exits"][1] != 0
                                              for o in outcomes.values()) and ok,
             trials=outcomes)

    # A forced replacement of an existing dataset, killed at random points.
    kinds = {"old": 0, "new": 0}
    bad = []
    for trial in range(max(1, args.kills // 5)):
        out = work / f"replace_{trial}"
        shutil.copytree(work / "existing_reference", out)
        proc = subprocess.Popen(m.dataset_args(out, force=True), stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL)
        time.sleep(rng.uniform(0.0, duration * 1.5))
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        h = tree_hash(out)
        if h == old_hash:
            kinds["old"] += 1
        elif h == new_hash:
            kinds["new"] += 1
        else:
            bad.append(trial)
    m.report("forced replacement killed", not bad, outcomes=kinds, broken_trials=bad)

    # A writer killed at random points: nothing at --out, or the whole dataset.
    kinds = {"nothing": 0, "complete": 0}
    bad, leftovers = [], 0
    for trial in range(args.kills):
        out = work / f"killed_{trial}"
        proc = subprocess.Popen(m.dataset_args(out), stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL)
        time.sleep(rng.uniform(0.0, duration * 1.1))
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        h = tree_hash(out)
        if h is None:
            kinds["nothing"] += 1
        elif h == new_hash:
            kinds["complete"] += 1
        else:
            bad.append(trial)
        leftovers += len(list(work.glob(f"killed_{trial}.partial-*")))
        # The next writer to the same folder completes it and removes the killed one's leftovers.
        if h is None:
            status, _ = m.run(m.dataset_args(out))
            if status != 0 or tree_hash(out) != new_hash:
                bad.append(trial)
        if list(work.glob(f"killed_{trial}.partial-*")):
            bad.append(trial)
    m.report("writer killed", not bad, kills=args.kills, outcomes=kinds, broken_trials=bad,
             partial_folders_after_kill=leftovers, partial_folders_after_next_writer=0 if not bad
             else "see broken_trials")

    if m.failed:
        sys.exit(f"failed: {m.failed} (kept {work})")
    shutil.rmtree(work)


RUN_DETERMINISTIC = ("errors.csv", "trajectory_gt.txt", "trajectory_est.txt")


def run_args(semloc, out, seed):
    return [semloc, "run", str(STATION), "--detector", "oracle", "--steps", "5",
            "--particles", "500", "--seed", str(seed), "--out", str(out)]


def run_files(folder):
    """The files of a run's output that the same seed reproduces byte for byte (metrics.json
    and report.html carry timings), by name."""
    folder = pathlib.Path(folder)
    return {name: (folder / name).read_bytes() for name in RUN_DETERMINISTIC
            if (folder / name).exists()}


def run_whole(folder, references):
    """True if FOLDER has no metrics.json (incomplete, and says so), or a metrics.json whose
    run's files are all there, each from that run."""
    metrics = pathlib.Path(folder) / "metrics.json"
    if not metrics.exists():
        return True
    seed = json.loads(metrics.read_text())["seed"]
    return seed in references and run_files(folder) == references[seed]


def start_writing(semloc, out, seed):
    """Starts a run and returns (process, seconds until its output folder `<out>.partial-<pid>`
    appeared, or None if it ended first): the writing starts there."""
    proc = subprocess.Popen(run_args(semloc, out, seed), stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    start = time.monotonic()
    while proc.poll() is None:
        if list(out.parent.glob(out.name + ".partial-*")):
            return proc, time.monotonic() - start
        time.sleep(0.002)
    return proc, None


def run_matrix(m, work, rng, kills):
    references, writing = {}, []
    for seed in (3, 4):
        out = work / f"run_reference_{seed}"
        proc, _ = start_writing(m.semloc, out, seed)
        started = time.monotonic()
        assert proc.wait() == 0, "the reference run could not be written"
        writing.append(time.monotonic() - started)
        references[seed] = run_files(out)
    write_s = max(writing)
    print(json.dumps({"run_writing_s": round(write_s, 3)}), flush=True)

    m.volume_cases("run: ", "64k", lambda folder: run_args(m.semloc, folder / "out", 3))

    a_file = work / "run_a_file"
    a_file.write_text("not a folder\n")
    start = time.monotonic()
    status, message = m.run(run_args(m.semloc, a_file, 3))
    m.report("run: output path is a file", status == 2 and a_file.read_text() == "not a folder\n",
             exit=status, message=message[0], seconds=round(time.monotonic() - start, 2))

    # Two runs at once into one folder holding a user's file: they take turns, so the folder
    # ends with one run's files whole and the user's file as it was.
    bad = []
    for trial in range(5):
        out = work / f"run_together_{trial}"
        out.mkdir()
        (out / "notes.txt").write_text("mine\n")
        procs = [subprocess.Popen(run_args(m.semloc, out, seed), stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL) for seed in (3, 4)]
        statuses = [p.wait() for p in procs]
        if statuses != [0, 0] or not (out / "metrics.json").exists() or \
                not run_whole(out, references) or (out / "notes.txt").read_text() != "mine\n":
            bad.append(trial)
    m.report("run: two runs, one folder", not bad, trials=5, broken_trials=bad)

    # Killed at random points of its writing (from the moment its partial folder appears), into
    # a new folder and into one holding a user's file and an earlier run's output (seed 4).
    for kind in ("new folder", "shared folder"):
        outcomes = {"nothing": 0, "incomplete": 0, "earlier run whole": 0, "new run whole": 0}
        bad = []
        for trial in range(kills):
            out = work / f"run_killed_{kind.split()[0]}_{trial}"
            if kind == "shared folder":
                shutil.copytree(work / "run_reference_4", out)
                (out / "notes.txt").write_text("mine\n")
            proc, _ = start_writing(m.semloc, out, 3)
            time.sleep(rng.uniform(0.0, write_s * 1.2))
            proc.send_signal(signal.SIGKILL)
            proc.wait()
            if not out.exists():
                outcomes["nothing"] += 1
            elif (out / "metrics.json").exists():
                seed = json.loads((out / "metrics.json").read_text())["seed"]
                outcomes["new run whole" if seed == 3 else "earlier run whole"] += 1
            else:
                outcomes["incomplete"] += 1
            if not run_whole(out, references) or (kind == "shared folder" and
                                                   (out / "notes.txt").read_text() != "mine\n"):
                bad.append(trial)
        m.report(f"run: killed, {kind}", not bad, kills=kills, outcomes=outcomes,
                 broken_trials=bad)


if __name__ == "__main__":
    main()
