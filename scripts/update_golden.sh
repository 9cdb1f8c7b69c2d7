#!/usr/bin/env bash
# Re-pins the golden trace hashes (tests/golden/traces.txt) on purpose, after a change
# that is meant to alter a trace: builds the golden test and runs it with UPDATE_GOLDEN=1.
# Review the diff of the data file and say in the commit why the traces changed.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$here/build}
if [ ! -f "$build/CMakeCache.txt" ]; then
  source "$here/scripts/cmake_env.sh"
  configure "$build" -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build" -j"$(nproc)" --target sim_tests
UPDATE_GOLDEN=1 "$build/tests/sim_tests" --gtest_filter='GoldenTraces.UpdateRewritesTheDataFileOnRequest'
git -C "$here" diff --stat -- tests/golden/traces.txt || true
