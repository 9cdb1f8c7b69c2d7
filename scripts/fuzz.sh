#!/usr/bin/env bash
# Builds the libFuzzer targets with clang into build-fuzz/ and runs each for a bounded time
# on a seed corpus from scenarios/, models/ and a real trace (tests/fuzz/seeds/). Fails on
# any crash, sanitizer report, leak, timeout or out-of-memory; the input that did it is
# kept in build-fuzz/artifacts/.
#   FUZZ_SECONDS   seconds per target (60)       FUZZ_RSS_MB  memory limit per target (2048)
#   FUZZ_TIMEOUT   seconds per input (10)        FUZZ_JOBS    targets run at once (nproc)
#   FUZZ_SEED      libFuzzer's random seed (1, so a CI run repeats the last one's inputs;
#                  0: a new seed each run, for exploring by hand)
#   arguments: the targets to run (default: all)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${FUZZ_BUILD_DIR:-$here/build-fuzz}
seconds=${FUZZ_SECONDS:-60}
rss_mb=${FUZZ_RSS_MB:-2048}
timeout_s=${FUZZ_TIMEOUT:-10}
fuzz_seed=${FUZZ_SEED:-1}
jobs=${FUZZ_JOBS:-$(nproc)}
targets=("$@")
((${#targets[@]})) || targets=(scenario_load_fuzz coefficient_fuzz trace_read_fuzz)

"$here/scripts/deps.sh" test
source "$here/scripts/cmake_env.sh"
configure "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DSLIDERLAB_FUZZ=ON -DSLIDERLAB_WERROR=ON
cmake --build "$build" -j"$(nproc)" --target "${targets[@]}"

# seeds: whole scenario and rig files; for the scenario loader also a file with command-line
# keys and overrides after a NUL; every value a rig file gives, for the expression parser
seeds=$build/seeds
rm -rf "$seeds" "$build/corpus" "$build/artifacts"
mkdir -p "$seeds"/{scenario_load_fuzz,coefficient_fuzz,trace_read_fuzz} "$build/artifacts"
mapfile -t ini_files < <(find "$here/scenarios" "$here/models" -name '*.ini' | sort)
cp "${ini_files[@]}" "$seeds/scenario_load_fuzz/"
printf '%s\0--plant.mass=7\nobserver.k=3\n--friction.model=lugre\n' \
  "$(cat "$here/scenarios/thesis/4_1_step.ini")" >"$seeds/scenario_load_fuzz/with_sources"
n=0
while IFS= read -r value; do
  printf '%s' "$value" >"$seeds/coefficient_fuzz/value_$n"
  n=$((n + 1))
done < <(sed -n 's/#.*//; s/^[A-Za-z_0-9]* *= *\(.*[^ ]\) *$/\1/p' "${ini_files[@]}" | sort -u)
# muparser refuses 20000 characters or more as soon as it is given the text
{ printf t; printf '+t%.0s' $(seq 10000); } >"$seeds/coefficient_fuzz/overlong"
cp "$here"/tests/fuzz/seeds/*.csv "$seeds/trace_read_fuzz/"

# one target: a fresh corpus grown from the seeds; prints the executions it ran
run_target() {
  local target=$1 log=$build/$1.log
  mkdir -p "$build/corpus/$target"
  local status=0
  # the outer timeout bounds the stage even if libFuzzer itself wedges; --foreground keeps
  # it in the caller's process group, so a stage limit stops it too
  timeout --foreground --kill-after=30 $((seconds + 120)) "$build/tests/fuzz/$target" \
    -max_total_time="$seconds" -seed="$fuzz_seed" -rss_limit_mb="$rss_mb" -timeout="$timeout_s" \
    -print_final_stats=1 -artifact_prefix="$build/artifacts/$target-" \
    "$build/corpus/$target" "$seeds/$target" >"$log" 2>&1 || status=$?
  local runs
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  if ((status != 0)); then
    echo "FAIL $target (exit $status): see $log"
    grep -E '^==[0-9]+==|^SUMMARY|runtime error|Test unit written' "$log" | head -20
    return 1
  fi
  echo "ok   $target: ${runs:-?} executions in ${seconds} s, corpus $(ls "$build/corpus/$target" | wc -l) inputs"
}

export -f run_target
export build seeds seconds rss_mb timeout_s fuzz_seed
export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c 'run_target {}'
