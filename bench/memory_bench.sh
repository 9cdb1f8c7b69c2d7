#!/usr/bin/env bash
# Peak memory of `sliderlab run` against the simulated duration: a run streams its trace
# to disk and measures and plots as it ticks, so the peak RSS should stay flat while the
# trace grows. Each run writes trace.csv, metrics.json and plot.png (scenario 4.1 at
# dt = 1 ms) and is timed with /usr/bin/time -v; the peak RSS of the process tree
# (sliderlab, or gnuplot when it is the larger) is what time reports.
#
#   bench/memory_bench.sh [BUILD_DIR] [DURATION_S ...]   (default: build, 20 200 2000 3600)
#   TRACE_EVERY=10 bench/memory_bench.sh ...              (the trace decimated)
#   LIMIT_MB=100                                          (exit 1 when a run peaks above)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true
durations=("$@")
[ ${#durations[@]} -gt 0 ] || durations=(20 200 2000 3600)
every=${TRACE_EVERY:-1}
limit_mb=${LIMIT_MB:-100}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

printf '%10s %10s %10s %12s %14s\n' "duration_s" "ticks" "wall_s" "peak_rss_MB" "trace_csv_MB"
status=0
for d in "${durations[@]}"; do
  out="$work/run_$d"
  /usr/bin/time -v -o "$work/time_$d" "$build/sliderlab" run scenarios/thesis/4_1_step.ini \
    --quiet --out "$out" --trace-every "$every" --scenario.duration="$d" --scenario.dt=1e-3
  rss_kb=$(awk -F: '/Maximum resident set size/ {gsub(/ /, "", $2); print $2}' "$work/time_$d")
  wall=$(awk '/Elapsed \(wall clock\)/ {print $NF}' "$work/time_$d")
  trace_bytes=$(stat -c %s "$out/trace.csv")
  [ -s "$out/metrics.json" ] || { echo "no metrics.json for $d s" >&2; status=1; }
  if command -v gnuplot >/dev/null; then
    [ -s "$out/plot.png" ] || { echo "no plot.png for $d s" >&2; status=1; }
  fi
  awk -v d="$d" -v rss="$rss_kb" -v wall="$wall" -v bytes="$trace_bytes" 'BEGIN {
    printf "%10s %10d %10s %12.1f %14.1f\n", d, d * 1000, wall, rss / 1024, bytes / 1048576 }'
  if [ "$rss_kb" -gt $((limit_mb * 1024)) ]; then
    echo "peak RSS above $limit_mb MB for $d s" >&2
    status=1
  fi
  rm -rf "$out"
done
exit $status
