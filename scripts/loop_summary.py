#!/usr/bin/env python3
"""Summarises the metrics.json files under a loop_experiment folder (scripts/loop_experiment)."""
import json
import pathlib
import statistics
import sys


def main(folder):
    runs = [json.loads(p.read_text()) for p in sorted(pathlib.Path(folder).glob("seed_*/metrics.json"))]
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
    kid = [r for r in runs if "kidnap_step" in r]
    if kid:
        back = [r for r in kid
                if r["reconverged_step"] is not None and r["reconverged_step"] - r["kidnap_step"] <= 20]
        line += f"; reconverged within 20 steps of the kidnapping: {len(back)}/{len(kid)}"
    print(line)


if __name__ == "__main__":
    main(sys.argv[1])
