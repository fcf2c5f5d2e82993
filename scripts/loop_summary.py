#!/usr/bin/env python3
"""Summarises the metrics.json files under a loop_experiment folder (scripts/loop_experiment)."""
import csv
import json
import math
import pathlib
import statistics
import sys


CENTRE = (44.0, 20.5)  # the station's hall centre.


def on_twin(run_dir):
    """True if the last estimate in errors.csv is within 1 m of the twin of the true pose."""
    rows = list(csv.reader((run_dir / "errors.csv").open()))
    if len(rows) < 2:
        return False
    ex, ey, _, tx, ty, _ = map(float, rows[-1][5:11])
    return math.hypot(ex - (2 * CENTRE[0] - tx), ey - (2 * CENTRE[1] - ty)) < 1.0


def settles_on_truth_or_twin(run_dir, kidnap_step, within):
    """True if from some step <= kidnap_step + within to the end the estimate stays within
    1 m and 10 deg of the true pose or of its twin (the convergence criteria, either pose)."""
    rows = [list(map(float, r)) for r in list(csv.reader((run_dir / "errors.csv").open()))[1:]]

    def close(r):
        step, err_m, err_deg, _, _, ex, ey, eyaw, tx, ty, tyaw = r[:11]
        if err_m < 1.0 and err_deg < 10.0:
            return True
        twin_yaw = (tyaw + 360.0) % 360.0 - 180.0
        dyaw = abs((eyaw - twin_yaw + 180.0) % 360.0 - 180.0)
        return math.hypot(ex - (2 * CENTRE[0] - tx), ey - (2 * CENTRE[1] - ty)) < 1.0 and dyaw < 10.0

    start = None
    for r in rows:
        if r[0] < kidnap_step:
            continue
        if close(r):
            start = r[0] if start is None else start
        else:
            start = None
    return start is not None and start - kidnap_step <= within


def main(folder):
    paths = sorted(pathlib.Path(folder).glob("seed_*/metrics.json"))
    runs = [json.loads(p.read_text()) for p in paths]
    dirs = [p.parent for p in paths]
    if not runs:
        print("no runs")
        return
    ok = [r for r in runs if r["succeeded"]]
    conv = [r["converged_step"] for r in runs if r["converged_step"] is not None]
    err = [r["mean_position_error_after_convergence_m"] for r in ok]
    line = (f"{runs[0]['detector']}: {len(runs)} seeds, success {len(ok)}/{len(runs)} = "
            f"{len(ok) / len(runs):.2f}, median converged step "
            f"{statistics.median(conv) if conv else 'n/a'}, median error after convergence "
            f"{statistics.median(err) if err else float('nan'):.2f} m (successful runs)")
    # Failures that end within 1 m of the 180-degree twin of the true pose about the hall
    # centre: the hall itself is symmetric and most landmarks nearly so (scenes/station.yaml
    # breaks the symmetry in six placements), so a count here means look-alike ambiguity.
    twins = sum(1 for d, r in zip(dirs, runs) if not r["succeeded"] and on_twin(d))
    line += f"; failures on the twin pose: {twins}/{len(runs) - len(ok)}"
    kid = [r for r in runs if "kidnap_step" in r]
    if kid:
        back = [r for r in kid
                if r["reconverged_step"] is not None and r["reconverged_step"] - r["kidnap_step"] <= 20]
        line += f"; reconverged within 20 steps of the kidnapping: {len(back)}/{len(kid)}"
        after = [r["reconverged_step"] - r["kidnap_step"] for r in kid if r["reconverged_step"] is not None]
        if after:
            line += f" (median {statistics.median(after)} steps after it, max {max(after)})"
        either = sum(1 for d, r in zip(dirs, runs)
                     if "kidnap_step" in r and settles_on_truth_or_twin(d, r["kidnap_step"], 20))
        line += f" (on the true pose or its twin: {either}/{len(kid)})"
    print(line)


if __name__ == "__main__":
    main(sys.argv[1])
