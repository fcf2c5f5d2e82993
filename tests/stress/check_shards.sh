#!/bin/sh
# Runs the suite as two shards under GNU parallel, merges them, and compares the merged
# results.csv and junit.xml byte for byte with one process's (the stress_ci test's output).
# Usage: check_shards.sh SEMLOC SUITE OUT
set -eu
semloc=$1 suite=$2 out=$3
rm -rf "$out/shard1" "$out/shard2" "$out/merged"
parallel --halt now,fail=1 "$semloc" stress "$suite" --shard {}/2 --out "$out/shard{}" ::: 1 2
"$semloc" stress merge "$out/shard1" "$out/shard2" --out "$out/merged"
cmp "$out/one/results.csv" "$out/merged/results.csv"
cmp "$out/one/junit.xml" "$out/merged/junit.xml"
echo "merged shards match one run: $(wc -l < "$out/merged/results.csv") lines"
