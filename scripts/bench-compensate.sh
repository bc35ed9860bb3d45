#!/bin/bash
# The compensate benchmark as a user runs it (issue 10): a 1 000 000-point CSV tool path
# (tests/bench/bench_toolpath.cpp writes it) compensated at 1 µm on a model identified from a
# simulated session, with the command's time and maximum resident set size (/usr/bin/time -v).
#   scripts/bench-compensate.sh [POINTS] [SPACING_MM] [THREADS]    (defaults 1000000 0.1 1)
set -euo pipefail
cd "$(dirname "$0")/.."
points=${1:-1000000}
spacing=${2:-0.1}
threads=${3:-1}
bin=build/bin
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$bin/hybridcal" simulate --errors paper --seed 1 --out "$dir/s.csv" --truth-out "$dir/t.json" > /dev/null
"$bin/hybridcal" calibrate "$dir/s.csv" --out "$dir/m.json" > /dev/null
"$bin/hybridcal-bench-toolpath" --write-path "$dir/path.csv" "$points" "$spacing"
/usr/bin/time -v "$bin/hybridcal" compensate "$dir/path.csv" --model "$dir/m.json" --threads "$threads" --out "$dir/p.nc" \
    > "$dir/result.json" 2> "$dir/time.txt"
cat "$dir/result.json"
grep -E 'Elapsed|User time|System time|Maximum resident' "$dir/time.txt"
