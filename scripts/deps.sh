#!/usr/bin/env bash
# Installs the Debian 12 packages sliderlab needs, only those missing.
set -euo pipefail
packages=(
  build-essential cmake pkg-config git
  libbullet-dev libeigen3-dev libboost-program-options-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libmuparser-dev
  libosmesa6-dev libpng-dev libstb-dev fonts-dejavu-core
  ffmpeg gnuplot-nox clang-format ccache
  # the report page checked in a real headless browser (tests/report/report_browser_test.sh)
  chromium
  # sweeps at scale: a single-node Slurm cluster for the tests, GNU parallel
  slurm-wlm munge parallel
  # GNU time and hyperfine, for the bench scripts
  hyperfine time
  # the checks: libFuzzer targets and clang-tidy
  clang libfuzzer-14-dev clang-tidy python3
  # the linker (CMakeLists.txt: SLIDERLAB_LLD)
  lld
)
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
