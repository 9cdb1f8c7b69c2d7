#!/usr/bin/env bash
# `sliderlab check scenarios/thesis` timed end to end: every thesis scenario's cases run
# (metrics only) and every claim evaluated, as CI runs it. Wall time, CPU time (user +
# system) and peak resident memory from GNU time, medians of the repeats. The issue's
# target on this machine: <= 30 s.
#
#   bench/check_bench.sh [--repeats R] [BINARY]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
repeats=3
binary="$here/build/sliderlab"
while (($#)); do
  case $1 in
    --repeats) repeats=$2; shift 2 ;;
    *) binary=$1; shift ;;
  esac
done
[[ -x /usr/bin/time ]] || { echo "check_bench: needs GNU time (apt-get install time)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
walls=() rss=() cpus=()
for ((r = 0; r < repeats; r++)); do
  status=0
  (cd "$here" && /usr/bin/time -f '%e %M %U %S' -o "$work/time" "$binary" check scenarios/thesis \
    -q --json "$work/check.json") || status=$?
  ((status == 0)) || { echo "check_bench: sliderlab check exited $status" >&2; exit 1; }
  read -r wall kb user system <"$work/time"
  walls+=("$wall") rss+=("$kb") cpus+=("$(awk -v u="$user" -v s="$system" 'BEGIN {print u + s}')")
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }
claims=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['claims'])" "$work/check.json" 2>/dev/null || echo "?")
cases=$(grep -o '"meaning"' "$work/check.json" | wc -l)
echo "check scenarios/thesis: $cases cases, $claims claims; median of $repeats:" \
  "wall $(median "${walls[@]}") s, CPU $(median "${cpus[@]}") s, peak $(($(median "${rss[@]}") / 1024)) MB"
