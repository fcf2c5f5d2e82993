#!/usr/bin/python3
"""Checks `semloc stress search` on the ci suite's station_removed case: at least one failure,
shrunk to no more removed landmarks than where it was found, its written scene failing again
when rerun, and the sample just below the shrunk count (when sampled) passing."""
import csv
import re
import sys

out = sys.argv[1]
with open(f"{out}/failures.csv") as f:
    failures = list(csv.DictReader(f))
with open(f"{out}/samples.csv") as f:
    samples = list(csv.DictReader(f))
problems = []
if not failures:
    problems.append("no failure found")
count = lambda text: int(re.search(r"remove_landmarks.count=(\d+)", text).group(1))
for row in failures:
    if row["confirmed"] != "true":
        problems.append(f"failure {row['failure']} not confirmed by its rerun")
    if count(row["shrunk"]) > count(row["found"]):
        problems.append(f"failure {row['failure']} grew when shrunk")
    below = [s for s in samples if count(s["params"]) == count(row["shrunk"]) - 1]
    if any(s["succeeded"] != "true" for s in below):
        problems.append(f"the sample one below failure {row['failure']}'s count fails too")
if problems:
    print("\n".join(problems))
    sys.exit(1)
print(f"{len(failures)} failure(s); smallest removal that fails: "
      f"{min(count(r['shrunk']) for r in failures)} landmarks")
