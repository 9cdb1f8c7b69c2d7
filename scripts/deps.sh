#!/usr/bin/env bash
# Installs the Debian 12 packages sliderlab needs, only those missing, by purpose:
#   deps.sh main   building sliderlab and running a scenario with its plot and video
#                  (what scripts/demo.sh uses)
#   deps.sh test   main, and what the tests and checks use (scripts/test.sh): GoogleTest,
#                  the browser, the Slurm cluster, fuzzing, clang-tidy, the bench tools
# With no argument: test.
set -euo pipefail
purpose=${1:-test}
main=(
  build-essential cmake ninja-build pkg-config git ccache lld
  libbullet-dev libeigen3-dev libboost-program-options-dev nlohmann-json3-dev libmuparser-dev
  # rendering: OSMesa, PNG, text; the video and the plots
  libosmesa6-dev libpng-dev libstb-dev fonts-dejavu-core ffmpeg gnuplot-nox
)
test=(
  libgtest-dev libgmock-dev libbenchmark-dev clang-format python3
  # the report page checked in a real headless browser (tests/report/report_browser_test.sh)
  chromium
  # sweeps at scale: a single-node Slurm cluster for the tests, GNU parallel
  slurm-wlm munge parallel
  # GNU time and hyperfine, for the bench scripts
  hyperfine time
  # the checks: libFuzzer targets and clang-tidy
  clang libfuzzer-14-dev clang-tidy
)
case $purpose in
  main) packages=("${main[@]}") ;;
  test) packages=("${main[@]}" "${test[@]}") ;;
  *)
    echo "usage: deps.sh [main|test]" >&2
    exit 2
    ;;
esac
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
