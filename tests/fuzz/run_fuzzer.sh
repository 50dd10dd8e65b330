#!/usr/bin/env bash
# One bounded libFuzzer run, as a ctest: run_fuzzer.sh FUZZER WORK_DIR RUNS SEED_DIR...
# Starts from a fresh work corpus (new inputs land there, never in the source tree) plus the seed
# and crasher directories; a crash, a timeout (10 s on one input), more than 2 GB or an uncaught
# exception writes the input to WORK_DIR/artifacts/ and fails the test.
set -euo pipefail
fuzzer="$1" work="$2" runs="$3"
shift 3
rm -rf "$work"
mkdir -p "$work/corpus" "$work/artifacts"
dirs=()
for d in "$@"; do [[ -d "$d" ]] && dirs+=("$d"); done
status=0
"$fuzzer" -runs="$runs" -seed=1 -timeout=10 -rss_limit_mb=2048 -max_total_time=1200 \
  -print_final_stats=1 -artifact_prefix="$work/artifacts/" "$work/corpus" "${dirs[@]}" \
  >"$work/log" 2>&1 || status=$?
grep -E "^(#[0-9]+.*(INITED|DONE)|Done [0-9]+ runs|stat::number_of_executed_units)" "$work/log" || true
if (( status != 0 )); then
  tail -n 60 "$work/log"
  echo "run_fuzzer.sh: $fuzzer failed (exit $status); the input is in $work/artifacts/:" \
    "copy it into tests/fuzz/crashers/ beside the target's seeds, fix, and keep it there" >&2
  exit 1
fi
