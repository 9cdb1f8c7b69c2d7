#!/usr/bin/env bash
# The main job: installs what building and running sliderlab needs (only that), builds it
# and runs the default scenario headless into out/demo: trace, metrics, plot and video.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/build.sh" --main --target sliderlab
"$here/build/sliderlab" run "$here/scenarios/thesis/4_1_step.ini" --out "$here/out/demo" --render "$@"
