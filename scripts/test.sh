#!/usr/bin/env bash
# Installs what is missing, builds everything, checks formatting, runs every test; then the
# fuzzers for a bounded time (FUZZ_SECONDS each), the whole suite again built with ASan +
# UBSan (scripts/sanitize.sh) and clang-tidy (scripts/tidy.sh). Each stage has a time limit
# (minutes: TEST_MINUTES, FUZZ_MINUTES, SANITIZE_MINUTES, TIDY_MINUTES) and prints its wall
# time. SLIDERLAB_CHECKS=quick stops after the first stage.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
stage() {
  local name=$1 minutes=$2 start=$SECONDS
  shift 2
  echo "== $name (limit $minutes min)"
  timeout --kill-after=30 $((minutes * 60)) "$@"
  echo "== $name: $((SECONDS - start)) s"
}
stage "build and tests" "${TEST_MINUTES:-15}" bash -c '
  set -euo pipefail
  "$1/scripts/build.sh"
  "$1/scripts/format.sh" --check
  ctest --test-dir "$1/build" --output-on-failure -j"$(nproc)" --timeout 600' _ "$here"
[[ ${SLIDERLAB_CHECKS:-all} == quick ]] && exit 0
FUZZ_SECONDS=${FUZZ_SECONDS:-60} stage "fuzzing" "${FUZZ_MINUTES:-10}" "$here/scripts/fuzz.sh"
stage "sanitizers" "${SANITIZE_MINUTES:-40}" "$here/scripts/sanitize.sh"
stage "clang-tidy" "${TIDY_MINUTES:-15}" "$here/scripts/tidy.sh"
echo "== all stages: $SECONDS s"
