#!/usr/bin/env bash
# Times .ci/run as a machine with an empty compiler cache would run it: a fresh clone of
# this checkout's HEAD (or REV) in a new folder, ccache off (CCACHE_DISABLE=1) and no
# clang-tidy result cache; prints each stage's wall time, then a summary. The packages are
# those installed already (a bare machine adds their download and install to the first
# stage). --warm keeps both caches: the figure for a machine that ran CI before.
#   bench/cold_ci.sh [--warm] [REV]     log: $LOG (default: the clone's folder/ci.log)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
warm=0
if [[ ${1:-} == --warm ]]; then
  warm=1
  shift
fi
rev=${1:-HEAD}
clone=$(mktemp -d /tmp/sliderlab-cold-ci.XXXXXX)
git clone -q "$here" "$clone"
git -C "$clone" checkout -q "$rev"
log=${LOG:-$clone/ci.log}
env_vars=(CI=true)
((warm)) || env_vars+=(CCACHE_DISABLE=1 TIDY_CACHE=)
echo "clone: $clone at $(git -C "$clone" rev-parse --short HEAD); $( ((warm)) && echo warm || echo cold) caches; log: $log"
start=$SECONDS
status=0
(cd "$clone" && env "${env_vars[@]}" bash .ci/run) >"$log" 2>&1 </dev/null || status=$?
total=$((SECONDS - start))
echo "stage wall times:"
sed -n 's/^== \(.*\): \([0-9]*\) s$/  \1: \2 s/p' "$log"
echo "  .ci/run in all: $total s (exit $status)"
grep -E '^[0-9]+% tests passed|tests passed, [0-9]+ tests failed' "$log" | sed 's/^/  /' || true
exit "$status"
