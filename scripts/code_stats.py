#!/usr/bin/env python3
"""Largest source files and functions of the tree (a heuristic brace matcher, no parser).

Usage: scripts/code_stats.py [--files N] [--functions N] [--min-function-lines L] [ROOT]
Counts every .h/.cpp under ROOT except build folders; a function is a brace block opened on a
line that closes a parameter list and is not a control statement or a lambda.
"""
import argparse
import os
import re

CONTROL = re.compile(r"^\s*(if|for|while|switch|else|do|catch|try|case|return)\b")
SKIP_DIRS = {"build", ".git", "out"}


def sources(root):
    for base, dirs, files in os.walk(root):
        dirs[:] = [d for d in dirs if d not in SKIP_DIRS and not d.startswith("build")]
        for f in files:
            if f.endswith((".h", ".cpp")):
                yield os.path.join(base, f)


def strip_code(line):
    line = re.sub(r'"(\\.|[^"\\])*"', '""', line)
    line = re.sub(r"'(\\.|[^'\\])*'", "''", line)
    return line.split("//", 1)[0]


def functions(path):
    lines = [strip_code(l.rstrip("\n")) for l in open(path, encoding="utf-8", errors="replace")]
    found = []
    i = 0
    while i < len(lines):
        text = lines[i].rstrip()
        if text.endswith("{") and not CONTROL.match(text) and "=" not in text.split("(")[0]:
            # The signature may start a few lines up (parameters wrapped).
            start = i
            while start > 0 and not re.search(r"[;{}]\s*$", lines[start - 1]) and \
                    lines[start - 1].strip() and i - start < 8:
                start -= 1
            signature = " ".join(l.strip() for l in lines[start:i + 1])
            is_function = (")" in signature and "(" in signature and "[" not in signature.split("(")[0]
                           and not re.match(r"^(struct|class|namespace|enum|union)\b", signature)
                           and not CONTROL.match(signature) and "](" not in signature)
            if is_function:
                depth = 0
                for j in range(i, len(lines)):
                    depth += lines[j].count("{") - lines[j].count("}")
                    if depth <= 0:
                        break
                name = re.sub(r"\s*\(.*", "", signature).split()[-1] if signature else "?"
                found.append((j - start + 1, name, start + 1))
                i = j + 1
                continue
        i += 1
    return found


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("root", nargs="?", default=os.path.join(os.path.dirname(__file__), ".."))
    parser.add_argument("--files", type=int, default=15)
    parser.add_argument("--functions", type=int, default=40)
    parser.add_argument("--min-function-lines", type=int, default=101)
    args = parser.parse_args()
    root = os.path.abspath(args.root)
    files, funcs = [], []
    for path in sources(root):
        rel = os.path.relpath(path, root)
        files.append((sum(1 for _ in open(path, encoding="utf-8", errors="replace")), rel))
        funcs += [(n, rel, name, line) for n, name, line in functions(path)]
    print("largest files (lines):")
    for n, rel in sorted(files, reverse=True)[:args.files]:
        print(f"  {n:5d}  {rel}")
    long = [f for f in sorted(funcs, reverse=True) if f[0] >= args.min_function_lines]
    print(f"functions of {args.min_function_lines}+ lines: {len(long)}")
    for n, rel, name, line in long[:args.functions]:
        print(f"  {n:5d}  {rel}:{line}  {name}")


if __name__ == "__main__":
    main()
