#!/usr/bin/env bash
# Wall time of the whole report over scenarios/thesis: `sliderlab report` without video
# (goal <= 60 s on the 2-core machine) and with --render (goal <= 5 min), each run
# REPEATS times into a fresh folder; prints every run, the median, the goal and the page's
# size (figures, videos, bytes).
#
#   bench/report_bench.sh [BUILD_DIR]                 (default: build)
#   REPEATS=3 RENDER_REPEATS=1 bench/report_bench.sh  (the defaults)
#   DIR=scenarios/thesis                              (the folder reported)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
repeats=${REPEATS:-3}
render_repeats=${RENDER_REPEATS:-1}
dir=${DIR:-scenarios/thesis}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

status=0
bench() {  # label goal_s repeats [report options]
  local label=$1 goal=$2 n=$3
  shift 3
  : >"$work/times"
  for ((i = 0; i < n; ++i)); do
    local out="$work/$label-$i" start end
    start=$(date +%s.%N)
    "$build/sliderlab" report "$dir" --out "$out" -q "$@" 2>/dev/null
    end=$(date +%s.%N)
    echo "$end - $start" | bc >>"$work/times"
    printf '%-10s run %d: %6.1f s\n' "$label" "$i" "$(tail -1 "$work/times")"
    if ((i == n - 1)); then
      printf '%-10s page: %d images, %d videos, %s in %s\n' "$label" \
        "$(grep -o '<img ' "$out/index.html" | wc -l)" "$(grep -o '<video ' "$out/index.html" | wc -l)" \
        "$(du -sh "$out" | cut -f1)" "$out"
    fi
    [[ $i -lt $((n - 1)) ]] && rm -rf "$out"
  done
  local m
  m=$(median <"$work/times")
  printf '%-10s median %.1f s over %d run(s), goal <= %d s: %s\n' "$label" "$m" "$n" "$goal" \
    "$(awk -v m="$m" -v g="$goal" 'BEGIN { print (m <= g) ? "met" : "MISSED" }')"
  awk -v m="$m" -v g="$goal" 'BEGIN { exit !(m <= g) }' || status=1
}

echo "sliderlab report $dir on $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
bench no-video 60 "$repeats"
bench render 300 "$render_repeats" --render
exit $status
