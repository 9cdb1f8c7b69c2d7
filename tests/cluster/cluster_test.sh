#!/usr/bin/env bash
# Sweeps and runs spread over processes for real: a single-node Slurm cluster brought up
# from Debian's packages (scripts/slurm/local_cluster.sh) and GNU parallel, each checked
# byte for byte against the same work done in one local process.
#
#   cluster_test.sh MODE SLIDERLAB
#     slurm_run       a 4-task job array (sbatch --wait), one `sliderlab run` per task
#     slurm_sweep     scripts/slurm/submit_sweep.sh: 4 shards + the dependent merge job
#     parallel_run    GNU parallel, one `sliderlab run` per value
#     parallel_sweep  GNU parallel, one `sweep --shard I/4` per job, then `sliderlab merge`
#
# Exit 0 pass, 1 fail, 77 skipped (a tool missing, not root, or a sliderlab without
# `sweep --shard` and `merge`). Every wait has a timeout; the daemons started here are
# stopped on every way out.
set -euo pipefail
mode=${1:?usage: cluster_test.sh MODE SLIDERLAB}
sliderlab=$(cd "$(dirname "${2:?}")" && pwd)/$(basename "$2")
here=$(cd "$(dirname "$0")/../.." && pwd)
scenario=$here/scenarios/thesis/4_1_step.ini
short=(--scenario.duration=2)  # points that take milliseconds: the test is about the plumbing
grid=(--grid observer.k=1,5,10 --grid observer.mu=1,1.5)
values=(1 5 10 20)
work=$(mktemp -d /tmp/sliderlab_cluster_XXXXXX)
cluster=$work/cluster

skip() {
  echo "SKIP: $*"
  exit 77
}
fail() {
  echo "FAIL: $*" >&2
  exit 1
}
cleanup() {
  [[ -e $cluster/slurm.conf ]] && "$here/scripts/slurm/local_cluster.sh" stop "$cluster" || true
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

need_sweep_contract() {
  "$sliderlab" sweep --help 2>/dev/null | grep -q -- '--shard' ||
    skip "this sliderlab has no 'sweep --shard'"
  "$sliderlab" merge --help >/dev/null 2>&1 || skip "this sliderlab has no 'merge'"
}

start_cluster() {
  ((EUID == 0)) || skip "a local Slurm cluster runs as root"
  for tool in munged slurmctld slurmd sbatch; do
    command -v "$tool" >/dev/null || skip "$tool not installed (scripts/deps.sh)"
  done
  local t0=$SECONDS
  "$here/scripts/slurm/local_cluster.sh" start "$cluster" >/dev/null
  export SLURM_CONF=$cluster/slurm.conf
  echo "cluster up in $((SECONDS - t0)) s"
}

# the local reference: the same runs, one after the other in this process's children
local_runs() {
  for k in "${values[@]}"; do
    "$sliderlab" run "$scenario" "${short[@]}" --observer.k="$k" --no-plot -q --out "$work/local/k$k"
  done
}

# every run folder's trace.csv and metrics.json equal the local one's
same_runs() {
  local from=$1
  for k in "${values[@]}"; do
    for file in trace.csv metrics.json; do
      cmp "$work/local/k$k/$file" "$from/k$k/$file" || fail "$from/k$k/$file differs from the local run"
    done
  done
  echo "PASS: ${#values[@]} runs byte-identical to the local ones"
}

local_sweep() {
  "$sliderlab" sweep "$scenario" "${grid[@]}" "${short[@]}" -q --out "$work/local_sweep"
}

same_sweep() {
  cmp "$work/local_sweep/sweep.csv" "$1/sweep.csv" || fail "$1/sweep.csv differs from the local sweep"
  echo "PASS: merged sweep.csv byte-identical to the local sweep ($(($(wc -l <"$1/sweep.csv") - 1)) points)"
}

case $mode in
  slurm_run)
    start_cluster
    local_runs
    mkdir -p "$work/slurm"
    # task I runs value I; `k${values[I]}` folders as the local runs
    t0=$SECONDS
    timeout 60 sbatch --wait --quiet --array=0-3 --output="$work/slurm/task_%a.log" \
      --export=ALL,VALUES="${values[*]}" \
      --wrap "set -e; set -- \$VALUES; shift \$SLURM_ARRAY_TASK_ID; k=\$1; \
        '$sliderlab' run '$scenario' ${short[*]} --observer.k=\$k --no-plot -q --out '$work/slurm/k'\$k" ||
      fail "the array job failed or timed out: $(cat "$work"/slurm/task_*.log 2>/dev/null)"
    echo "4-task array job done in $((SECONDS - t0)) s"
    same_runs "$work/slurm"
    ;;
  slurm_sweep)
    need_sweep_contract
    start_cluster
    local_sweep
    t0=$SECONDS
    SLIDERLAB=$sliderlab timeout 90 "$here/scripts/slurm/submit_sweep.sh" -n 4 --wait \
      "$work/slurm" "$scenario" "${grid[@]}" "${short[@]}" ||
      fail "the sweep jobs failed or timed out: $(cat "$work"/slurm/logs/*.log 2>/dev/null)"
    echo "4 shards and the merge done in $((SECONDS - t0)) s"
    same_sweep "$work/slurm/merged"
    ;;
  parallel_run)
    command -v parallel >/dev/null || skip "GNU parallel not installed (scripts/deps.sh)"
    local_runs
    timeout 60 parallel --will-cite --halt now,fail=1 -j 2 \
      "$sliderlab" run "$scenario" "${short[@]}" --observer.k={} --no-plot -q --out "$work/parallel/k{}" \
      ::: "${values[@]}" || fail "parallel failed or timed out"
    same_runs "$work/parallel"
    ;;
  parallel_sweep)
    command -v parallel >/dev/null || skip "GNU parallel not installed (scripts/deps.sh)"
    need_sweep_contract
    local_sweep
    timeout 60 parallel --will-cite --halt now,fail=1 -j 2 \
      "$sliderlab" sweep "$scenario" "${grid[@]}" "${short[@]}" --shard={}/4 -j 1 -q \
      --out "$work/parallel/shard_{}" ::: 0 1 2 3 || fail "parallel failed or timed out"
    timeout 30 "$sliderlab" merge "$work"/parallel/shard_{0,1,2,3} --out "$work/parallel/merged" ||
      fail "merge failed"
    same_sweep "$work/parallel/merged"
    ;;
  *) fail "unknown mode $mode" ;;
esac
