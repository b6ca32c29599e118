#!/usr/bin/env bash
# run_fuzzer.sh FUZZER SEEDS REGRESSIONS WORK SECONDS
# Replays every checked-in crash input (each must now pass), then fuzzes for
# SECONDS from a copy of the seed corpus. Any crash fails the test and is
# left in WORK/ as crash-*, to be checked in under REGRESSIONS/.
set -euo pipefail
fuzzer=$1 seeds=$2 regressions=$3 work=$4 seconds=$5
rm -rf "$work" && mkdir -p "$work/corpus"
if compgen -G "$regressions/*" >/dev/null; then
  "$fuzzer" -runs=0 "$regressions"/* 2>"$work/regressions.log" || { cat "$work/regressions.log" >&2; exit 1; }
  echo "$(ls "$regressions" | wc -l) regression inputs pass"
fi
cp "$seeds"/* "$work/corpus/"
cd "$work"
"$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
  -print_final_stats=1 corpus >fuzz.out 2>fuzz.log || { tail -60 fuzz.log >&2; exit 1; }
grep -E "^stat::(number_of_executed_units|new_units_added)" fuzz.log || true
echo "corpus: $(ls corpus | wc -l) inputs"
