#!/usr/bin/env bash
# Re-pins the golden trace hashes (tests/golden/traces.txt) on purpose, after a change
# that is meant to alter a trace: builds the golden test and runs it with UPDATE_GOLDEN=1.
# Review the diff of the data file and say in the commit why the traces changed.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$here/build}
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$build" -j"$(nproc)" --target golden_trace_test
UPDATE_GOLDEN=1 "$build/tests/golden_trace_test" --gtest_filter='GoldenTraces.UpdateRewritesTheDataFileOnRequest'
git -C "$here" diff --stat -- tests/golden/traces.txt || true
