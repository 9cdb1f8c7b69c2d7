#!/usr/bin/env bash
# The report page in a real browser: `sliderlab report --render` over two short scenarios
# (a Smith step with a k sweep and a k x mu map; the P-P baseline with its analysis), then
# Debian's headless chromium opens OUT/index.html from disk:
#   --dump-dom: the page's own script has marked every <img> (complete, naturalWidth > 0)
#     and <video> (loadedmetadata with a picture size); every one must have loaded, and
#     the browser's log must hold no console message
#   --screenshot: kept as build/artifacts/report.png for CI
# and, so the check is known to catch a broken page, once more with one figure removed:
# that copy must report the image missing.
# A video the browser cannot decode (a chromium without H.264) is checked with ffprobe
# instead, and said so; a missing one fails.
#
# usage: report_browser_test.sh SLIDERLAB SOURCE_DIR ARTIFACT_DIR; exit 77 without chromium
set -euo pipefail
sliderlab=$1 source_dir=$2 artifacts=$3
command -v chromium >/dev/null || { echo "skipped: chromium is not installed"; exit 77; }

work=$(mktemp -d)
browser_group=""
cleanup() {
  [[ -n $browser_group ]] && kill -KILL -- "-$browser_group" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }

# chromium in its own process group, bounded; whatever it leaves is killed with the group
browser() {
  local url=$1 stdout=$2 stderr=$3
  shift 3
  setsid timeout -k 5 120 chromium --headless --no-sandbox --disable-gpu --no-first-run \
    --user-data-dir="$work/profile" --virtual-time-budget=10000 "$@" "$url" \
    >"$stdout" 2>"$stderr" &
  browser_group=$!
  local status=0
  wait "$browser_group" || status=$?
  kill -KILL -- "-$browser_group" 2>/dev/null || true
  browser_group=""
  ((status == 0)) || fail "chromium exited $status (see $stderr): $(tail -3 "$stderr")"
}

# status attribute NAME of the page's load-status element in a dumped DOM
load_status() {
  grep -o '<p id="load-status"[^>]*>' "$1" | grep -o "data-$2=\"[0-9]*\"" | grep -o '[0-9]\+' ||
    echo "none"
}

dir=$work/scenarios
mkdir -p "$dir"
for stem in 4_1_step 4_2_pp; do
  sed -e "s|^rig = ../../models|rig = $source_dir/models|" -e 's|^duration = .*|duration = 6|' \
    "$source_dir/scenarios/thesis/$stem.ini" >"$dir/$stem.ini"
done
cat >"$dir/report_sweeps.cfg" <<'CFG'
[4_1_step.ini k]
title = effect of k, mu = 1
grid = observer.k=1,5,20
set = observer.mu=1
overlay = true

[4_1_step.ini k_mu]
title = settling time over k and mu
grid = observer.k=1:20:4
grid = observer.mu=1:2:3
CFG
out=$work/out
"$sliderlab" report "$dir" --out "$out" --render -q || fail "sliderlab report exited $?"
[[ -f $out/index.html ]] || fail "no index.html"

browser "file://$out/index.html" "$work/dom.html" "$work/dom.log" --enable-logging=stderr --v=0 \
  --dump-dom
images=$(grep -o '<img ' "$out/index.html" | wc -l)
videos=$(grep -o '<video ' "$out/index.html" | wc -l)
((images >= 6)) || fail "the page shows $images images; expected the panels, sweeps and analysis"
((videos == 2)) || fail "the page shows $videos videos, not one per scenario"
[[ $(load_status "$work/dom.html" images) == "$images" ]] ||
  fail "the page's script did not run: load-status images = $(load_status "$work/dom.html" images)"
[[ $(load_status "$work/dom.html" images-ok) == "$images" ]] ||
  fail "$(load_status "$work/dom.html" images-missing) of $images images did not load"
if grep -q 'INFO:CONSOLE' "$work/dom.log"; then
  fail "console messages: $(grep 'INFO:CONSOLE' "$work/dom.log" | head -3)"
fi
videos_ok=$(load_status "$work/dom.html" videos-ok)
if [[ $videos_ok == "$videos" ]]; then
  echo "browser: $images images and $videos videos loaded (H.264 decoded)"
else
  # the browser could not decode them: each must still be a whole H.264 mp4
  for mp4 in $(grep -o '<video [^>]*src="[^"]*"' "$out/index.html" | sed 's/.*src="//; s/"$//'); do
    [[ -f $out/$mp4 ]] || fail "video $mp4 is missing"
    codec=$(ffprobe -v error -select_streams v:0 -show_entries stream=codec_name -of csv=p=0 \
      "$out/$mp4")
    [[ $codec == h264 ]] || fail "video $mp4 is not H.264 (ffprobe: '$codec')"
  done
  echo "browser: $images images loaded; $videos_ok of $videos videos decoded by this chromium," \
    "the rest verified as H.264 mp4 by ffprobe"
fi

mkdir -p "$artifacts"
browser "file://$out/index.html" "$work/shot.out" "$work/shot.log" \
  --screenshot="$artifacts/report.png" --window-size=1280,2000 --hide-scrollbars
[[ $(head -c 8 "$artifacts/report.png" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] ||
  fail "no PNG screenshot at $artifacts/report.png"
echo "screenshot: $artifacts/report.png"

# the same page with one figure gone must be caught
broken=$work/broken
cp -r "$out" "$broken"
rm "$broken/4_2_pp/analysis/bode.png"
browser "file://$broken/index.html" "$work/broken.html" "$work/broken.log" --dump-dom
[[ $(load_status "$work/broken.html" images-missing) == 1 ]] ||
  fail "a removed figure went unnoticed (images-missing = $(load_status "$work/broken.html" images-missing))"
echo "ok: a removed figure is reported missing"
