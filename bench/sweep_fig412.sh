#!/usr/bin/env bash
# The Fig. 4.12 sweep (observer k x mu over scenarios/thesis/4_1_step.ini) timed end to
# end: wall time and peak resident memory of the whole `sliderlab sweep` process, from
# GNU time, as the median of the repeats; with the CPU time (user + system), which on a
# shared machine says what the wall time would be on idle cores (CPU / jobs).
#
#   bench/sweep_fig412.sh [--points N] [--jobs J] [--repeats R] [--duration S] [BINARY]
#
# N x N points (default 40: 1600 points), k = 1..20 and mu = 1..2 evenly spaced, J jobs
# (default: every core), R repeats (default 3), S simulated seconds per point (default:
# the scenario's 20 s). The issue's targets on two cores: 40 x 40 in <= 15 s and
# <= 150 MB; 100 x 100 at the same peak.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
points=40 jobs=$(nproc) repeats=3 duration=""
binary="$here/build/sliderlab"
while (($#)); do
  case $1 in
    --points) points=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --repeats) repeats=$2; shift 2 ;;
    --duration) duration=$2; shift 2 ;;
    *) binary=$1; shift ;;
  esac
done
[[ -x /usr/bin/time ]] || { echo "sweep_fig412: needs GNU time (apt-get install time)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
args=(sweep "$here/scenarios/thesis/4_1_step.ini" --grid "observer.k=1:20:$points"
      --grid "observer.mu=1:2:$points" -j "$jobs" -q --no-plot --out "$work/out")
[[ -n $duration ]] && args+=("--scenario.duration=$duration")
walls=() rss=() cpus=()
for ((r = 0; r < repeats; r++)); do
  rm -rf "$work/out"
  /usr/bin/time -f '%e %M %U %S' -o "$work/time" "$binary" "${args[@]}"
  read -r wall kb user system <"$work/time"
  walls+=("$wall") rss+=("$kb") cpus+=("$(awk -v u="$user" -v s="$system" 'BEGIN {print u + s}')")
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }
rows=$(($(wc -l <"$work/out/sweep.csv") - 1))
echo "fig 4.12 sweep: ${points}x${points} = $rows points, -j $jobs, duration ${duration:-20} s," \
  "median of $repeats: wall $(median "${walls[@]}") s, CPU $(median "${cpus[@]}") s," \
  "peak RSS $(($(median "${rss[@]}") / 1024)) MB" \
  "(load average $(cut -d' ' -f1 /proc/loadavg))"
