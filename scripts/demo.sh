#!/usr/bin/env bash
# The main job: builds sliderlab and runs the default scenario headless into out/demo.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/build.sh" --target sliderlab
"$here/build/sliderlab" run "$here/scenarios/thesis/4_1_step.ini" --out "$here/out/demo" --render "$@"
