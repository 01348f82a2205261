#!/bin/sh
# Smoke test of the real window: matmesh-viewer under Xvfb renders a few frames of a sample with its
# panels and writes a screenshot; then, canvas only, its picture must match the headless binary's of
# the same input at the same size, for the shape and every later stage (TOOLCHAIN.md: GLX under Xvfb and OSMesa draw the same; the panels'
# status line holds timings, so it cannot be compared). Exit 77 (CTest: skipped) without xvfb-run.
# Usage: window_smoke.sh VIEWER IMAGE_DIFF INPUT OUT_DIR
set -u
viewer=$1 image_diff=$2 input=$3 out=$4
if ! command -v xvfb-run >/dev/null 2>&1; then
  echo "SKIP: xvfb-run not found (apt-get install xvfb xauth)"
  exit 77
fi
mkdir -p "$out/cwd"
rm -f "$out"/*.png
cd "$out/cwd" || exit 1  # the file panel lists the working folder: keep it empty
run_window() {
  xvfb-run -a -s "-screen 0 1280x800x24" "$viewer" --size 1024x640 --frames 4 "$@" "$input"
}
run_window --screenshot "$out/window-ui.png" || { echo "FAIL: the window did not render"; exit 1; }
[ -s "$out/window-ui.png" ] || { echo "FAIL: no window screenshot"; exit 1; }
run_window --no-panels --screenshot "$out/window.png" || { echo "FAIL: the window did not render"; exit 1; }
env -u DISPLAY "$viewer" --headless --no-panels --size 1024x640 --frames 4 --screenshot "$out/headless.png" \
  "$input" || { echo "FAIL: the headless render failed"; exit 1; }
"$image_diff" "$out/headless.png" "$out/window.png" "$out/diff.png" ||
  { echo "FAIL: window and headless pictures differ (see $out)"; exit 1; }
# The medial axis stages: the window computes the axis on its worker thread and waits for it before a
# screenshot, so its picture of each stage matches the headless one too. Xvfb's pointer rests in the
# middle of the screen, over a pickable region: the hover overlay is hidden for the comparison.
for stage in offsets mat regions subdomains mesh; do
  run_window --stage "$stage" --screenshot "$out/window-ui-$stage.png" ||
    { echo "FAIL: the window did not render the $stage stage"; exit 1; }
  run_window --stage "$stage" --no-panels --hide Hover --screenshot "$out/window-$stage.png" ||
    { echo "FAIL: the window did not render the $stage stage"; exit 1; }
  env -u DISPLAY "$viewer" --headless --no-panels --hide Hover --size 1024x640 --frames 4 --stage "$stage" \
    --screenshot "$out/headless-$stage.png" "$input" || { echo "FAIL: the headless $stage render failed"; exit 1; }
  "$image_diff" "$out/headless-$stage.png" "$out/window-$stage.png" "$out/diff-$stage.png" ||
    { echo "FAIL: window and headless pictures of the $stage stage differ (see $out)"; exit 1; }
done
echo "window and headless pictures match, every stage"
