#!/usr/bin/env bash
# Start-up and short-run benchmarks of sliderlab: medians of repeated runs, wall time and
# peak memory. Usage: scripts/bench_start.sh [BUILD_DIR] [RUNS]
#
#   sliderlab --help                                   goal <= 10 ms, <= 10 MB
#   sliderlab run 4_1_step.ini --no-plot               goal <= 60 ms
#   sliderlab run 4_1_step.ini (with its plot)         goal <= 0.2 s
#
# Wall times come from hyperfine (Debian `hyperfine`) when it is installed, else from a
# loop here; peak memory (max RSS) from GNU time. Both are medians over RUNS runs. A
# loaded machine inflates wall times: the CPU time (user + system) is printed beside them.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
runs=${2:-20}
bin=$build/sliderlab
[[ -x $bin ]] || { echo "bench_start.sh: $bin: not built" >&2; exit 2; }
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cd "$here"

median() { sort -g | awk '{a[NR] = $1} END {print (NR % 2 ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2)}'; }

# prints "<median wall ms> <median cpu ms> <median max RSS MB>" of a command, run $runs times
measure() {
  local wall=() cpu=() rss=() i line
  "$@" >/dev/null 2>&1 || true  # warm the page cache
  for ((i = 0; i < runs; i++)); do
    line=$(/usr/bin/time -f '%e %U %S %M' "$@" 2>&1 >/dev/null | tail -1)
    read -r e u s m <<<"$line"
    wall+=("$(awk -v e="$e" 'BEGIN {print e * 1000}')")
    cpu+=("$(awk -v u="$u" -v s="$s" 'BEGIN {print (u + s) * 1000}')")
    rss+=("$(awk -v m="$m" 'BEGIN {print m / 1024}')")
  done
  if command -v hyperfine >/dev/null; then
    # hyperfine's clock is finer than GNU time's 10 ms
    hyperfine -N --warmup 3 --runs "$runs" --export-json "$scratch/h.json" "${*}" >/dev/null 2>&1
    wall=("$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['results'][0]['median'] * 1000)" "$scratch/h.json")")
  fi
  printf '%8.1f %8.1f %8.1f\n' "$(printf '%s\n' "${wall[@]}" | median)" \
    "$(printf '%s\n' "${cpu[@]}" | median)" "$(printf '%s\n' "${rss[@]}" | median)"
}

scenario=scenarios/thesis/4_1_step.ini
printf '%-52s %8s %8s %8s\n' "command (median of $runs)" "wall ms" "cpu ms" "RSS MB"
printf '%-52s %s\n' "sliderlab --help" "$(measure "$bin" --help)"
printf '%-52s %s\n' "sliderlab run 4_1_step --no-plot" \
  "$(measure "$bin" run "$scenario" --no-plot -q --out "$scratch/noplot")"
printf '%-52s %s\n' "sliderlab run 4_1_step (plot.png)" \
  "$(measure "$bin" run "$scenario" -q --out "$scratch/plot")"
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores"
