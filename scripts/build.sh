#!/usr/bin/env bash
# Configures and builds sliderlab into build/ (Release, warnings as errors).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/deps.sh"
launcher=()
# a compiler cache makes rebuilds of a fresh clone cheap when one is installed
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# paths below the checkout hash as relative ones, so another clone hits the same cache
export CCACHE_BASEDIR="$here"
cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=Release -DSLIDERLAB_WERROR=ON "${launcher[@]}" >/dev/null
cmake --build "$here/build" -j"$(nproc)" "$@"
