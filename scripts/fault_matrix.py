#!/usr/bin/env python3
"""Faults while `semloc dataset` writes, and what each leaves behind.

Cases: the output volume full (a 1 MiB tmpfs), a read-only output volume, the output path an
existing file, two writers aimed at the same folder at once, a forced replacement of an existing
dataset killed at random points, and a writer killed at random points (50 times by default).
Each must end with a non-zero exit and a clear message (or, when killed, no message at all),
a killed writer's temporary folder must be gone once the next writer to the same folder ran,
never a folder at --out that looks complete but is not, and never a change to another writer's
or an existing dataset's files: whatever is at --out afterwards is either nothing, the old
dataset byte for byte, or the new one byte for byte (compared with a reference written alone).
The mounts need root; without it those cases are reported as skipped. Prints one JSON line per
case and exits 1 if any case failed.

    scripts/fault_matrix.py [--semloc build/apps/semloc] [--kills 50] [--seed 1]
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


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--semloc", default=str(ROOT / "build" / "apps" / "semloc"))
    parser.add_argument("--kills", type=int, default=50)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    work = pathlib.Path(tempfile.mkdtemp(prefix="semloc-faults-"))
    m = Matrix(args.semloc, work)
    rng = random.Random(args.seed)

    # References: the new dataset (seed 3) and an "existing" one (seed 4), each written alone.
    start = time.monotonic()
    status, _ = m.run(m.dataset_args(work / "reference", seed=3))
    duration = time.monotonic() - start
    assert status == 0, "the reference dataset could not be written"
    m.run(m.dataset_args(work / "existing_reference", seed=4))
    new_hash, old_hash = tree_hash(work / "reference"), tree_hash(work / "existing_reference")
    print(json.dumps({"reference_s": round(duration, 2), "work": str(work)}), flush=True)

    full = m.mount("full", "size=1m")
    if full is None:
        m.report("volume full", True, skipped="mount needs root")
    else:
        status, message = m.run(m.dataset_args(full / "ds"))
        left = sorted(p.name for p in full.iterdir())
        m.report("volume full", status != 0 and not left, exit=status, message=message[0],
                 left_behind=left)
        m.unmount(full)

    read_only = m.mount("read_only", "size=16m,ro")
    if read_only is None:
        m.report("read-only volume", True, skipped="mount needs root")
    else:
        status, message = m.run(m.dataset_args(read_only / "ds"))
        m.report("read-only volume", status != 0 and not any(read_only.iterdir()), exit=status,
                 message=message[0])
        m.unmount(read_only)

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


if __name__ == "__main__":
    main()
