#!/usr/bin/python3
"""Reads the ci suite's junit.xml with junitparser (Debian's python3-junitparser), as a CI
system would: one testsuite named after the suite, one testcase per seed group, classnames
naming the cases, no failure. Exit 1 with a message otherwise."""
import sys

import junitparser

junit_path, suite_path = sys.argv[1], sys.argv[2]
xml = junitparser.JUnitXml.fromfile(junit_path)
suites = list(xml)
problems = []
if len(suites) != 1 or suites[0].name != "ci":
    problems.append(f"expected one testsuite 'ci', got {[s.name for s in suites]}")
cases = [c for s in suites for c in s]
# ci.yaml: station (1 group), station_removed (3), symmetric_station (1), kidnapped (1).
expected = {"ci.station": 1, "ci.station_removed": 3, "ci.symmetric_station": 1, "ci.kidnapped": 1}
counts = {}
for c in cases:
    counts[c.classname] = counts.get(c.classname, 0) + 1
if counts != expected:
    problems.append(f"testcases per case {counts}, expected {expected}")
failed = [c.name for c in cases if not c.is_passed]
if failed:
    problems.append(f"failed testcases: {failed}")
if suites and (suites[0].tests != len(cases) or suites[0].failures != len(failed)):
    problems.append(f"testsuite counts tests={suites[0].tests} failures={suites[0].failures}")
if problems:
    print("\n".join(problems))
    sys.exit(1)
print(f"{len(cases)} testcases read from {junit_path}, all passed")
