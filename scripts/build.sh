#!/usr/bin/env bash
# Configures and builds sliderlab into build/ (Release, warnings as errors).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/deps.sh"
cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=Release -DSLIDERLAB_WERROR=ON >/dev/null
cmake --build "$here/build" -j"$(nproc)" "$@"
