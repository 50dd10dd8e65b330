#!/usr/bin/env bash
# Wall time of a whole study, output included: the median of N runs of `railsim study`, with the
# split the command itself reports (simulation and writing, summed over the runs).
#   benchmarks/study_wall.sh [STUDY_FILE] [ENGINE] [N]
# defaults: studies/section_5_1.toml statespace 5
set -euo pipefail
cd "$(dirname "$0")/.."
study="${1:-studies/section_5_1.toml}"
engine="${2:-statespace}"
runs="${3:-5}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
walls=()
for ((i = 0; i < runs; ++i)); do
  start=$(date +%s.%N)
  ./build/railsim study "$study" --engine "$engine" --out "$out/results" >"$out/log"
  end=$(date +%s.%N)
  walls+=("$(awk -v a="$start" -v b="$end" 'BEGIN {print b - a}')")
  grep '^time:' "$out/log"
done
median=$(printf '%s\n' "${walls[@]}" | sort -n | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}')
echo "$study, $engine engine, $(nproc) cores: median wall $median s over $runs runs"
du -sh "$out/results" | awk '{print "output: " $1}'
