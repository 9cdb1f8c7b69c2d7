#!/usr/bin/env bash
# Configures and builds sliderlab into build/ (Release, warnings as errors, Ninja).
#   build.sh [--main] [cmake --build arguments...]
# --main: only what building and running sliderlab needs (scripts/demo.sh): no tests or
# benchmarks, and only their packages installed. Without it, everything.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
purpose=test
if [[ ${1:-} == --main ]]; then
  purpose=main
  shift
fi
"$here/scripts/deps.sh" "$purpose"
source "$here/scripts/cmake_env.sh"
with_tests=ON
[[ $purpose == main ]] && with_tests=OFF
configure "$here/build" -DCMAKE_BUILD_TYPE=Release -DSLIDERLAB_WERROR=ON \
  -DSLIDERLAB_TESTS=$with_tests -DSLIDERLAB_BENCH=$with_tests
cmake --build "$here/build" -j"$(nproc)" "$@"
