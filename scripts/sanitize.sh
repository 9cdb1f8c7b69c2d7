#!/usr/bin/env bash
# Builds everything with AddressSanitizer + UBSan into build-asan/ (-Og -g1) and runs the
# whole test suite there. Any finding aborts the test that made it; Mesa's own leaks are
# suppressed by tests/sanitizers/lsan.supp. Arguments go to ctest (e.g. -R friction).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${SANITIZE_BUILD_DIR:-$here/build-asan}
"$here/scripts/deps.sh" test
source "$here/scripts/cmake_env.sh"
# children (the sliderlab binary the tests start, sliderlab-render) inherit these
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:detect_stack_use_after_return=0:strict_string_checks=1:check_initialization_order=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export LSAN_OPTIONS=suppressions=$here/tests/sanitizers/lsan.supp:print_suppressions=0
configure "$build" -DCMAKE_BUILD_TYPE=Sanitize -DSLIDERLAB_SANITIZE=ON -DSLIDERLAB_WERROR=ON \
  -DSLIDERLAB_BENCH=OFF
cmake --build "$build" -j"$(nproc)"
cd "$build"
ctest --output-on-failure -j"$(nproc)" --timeout "${SANITIZE_TEST_TIMEOUT:-900}" "$@"
