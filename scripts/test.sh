#!/usr/bin/env bash
# Installs what is missing, builds everything, checks formatting, runs every test.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/build.sh"
"$here/scripts/format.sh" --check
cd "$here/build"
ctest --output-on-failure -j"$(nproc)" --timeout 600
