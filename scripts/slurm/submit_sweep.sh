#!/usr/bin/env bash
# Submits a sliderlab sweep to Slurm as N array tasks (scripts/slurm/sweep.sbatch, one
# shard each) and a merge job that runs once all of them succeeded:
#
#   scripts/slurm/submit_sweep.sh [-n N] [-c CPUS] [--wait] OUT SCENARIO --grid KEY=V,... [...]
#
# writes OUT/shard_I/ (one per task), OUT/logs/ and OUT/merged/sweep.csv, byte for byte
# the sweep.csv of `sliderlab sweep SCENARIO ... --out DIR`. Prints the two job ids.
# --wait returns when the merge job has ended: 0 once OUT/merged/sweep.csv is written. Extra sbatch options
# (partition, time limit, account) go in SBATCH_* variables, which sbatch reads itself.
# sliderlab is $SLIDERLAB, else the one on PATH; it must be reachable from every node.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tasks=4
cpus=1
wait=()
usage() {
  echo "usage: submit_sweep.sh [-n TASKS] [-c CPUS_PER_TASK] [--wait] OUT SCENARIO [sweep options]" >&2
  exit 2
}
while (($#)); do
  case $1 in
    -n) tasks=${2:?}; shift 2 ;;
    -c) cpus=${2:?}; shift 2 ;;
    --wait) wait=(--wait); shift ;;
    -h | --help) usage ;;
    *) break ;;
  esac
done
(($# >= 2)) || usage
[[ $tasks =~ ^[1-9][0-9]*$ ]] || { echo "submit_sweep.sh: -n $tasks: not a count" >&2; exit 2; }
out=$(mkdir -p "$1" && cd "$1" && pwd)
scenario=$(cd "$(dirname "$2")" && pwd)/$(basename "$2")
shift 2
sliderlab=$(command -v "${SLIDERLAB:-sliderlab}") || {
  echo "submit_sweep.sh: sliderlab not found (set SLIDERLAB)" >&2
  exit 2
}
mkdir -p "$out/logs"
export SLIDERLAB=$sliderlab
array=$(sbatch --parsable --array="0-$((tasks - 1))" --cpus-per-task="$cpus" \
  --output="$out/logs/shard_%a.log" "$here/sweep.sbatch" "$out" "$scenario" "$@")
array=${array%%;*}
shards=()
for ((i = 0; i < tasks; i++)); do shards+=("$out/shard_$i"); done
merge_command=$(printf '%q ' "$sliderlab" merge "${shards[@]}" --out "$out/merged")
echo "array job $array: $tasks shards of $scenario"
# a failed shard leaves the merge's dependency unsatisfiable: Slurm then cancels it
merge=$(sbatch --parsable "${wait[@]}" --dependency="afterok:$array" --kill-on-invalid-dep=yes \
  --job-name=sliderlab-merge --output="$out/logs/merge.log" --wrap "$merge_command")
echo "merge job ${merge%%;*}: $out/merged/sweep.csv"
# sbatch --wait exits 0 for a merge cancelled that way: the merged file tells
if ((${#wait[@]})) && [[ ! -s $out/merged/sweep.csv ]]; then
  echo "submit_sweep.sh: the sweep failed; see $out/logs/" >&2
  exit 1
fi
