#!/usr/bin/env bash
# Example 1: render a run to an MP4 video and PNG frames, two ways.
#
#   examples/01-render-video.sh [OUT_DIR] [--short]
#
# (a) `buoyscope render SCENARIO` simulates and draws in one go: OUT_DIR/direct/video.mp4 and a
#     PNG every second (frame_NNNNNN.png, frame k shows t = k / fps exactly).
# (b) `buoyscope simulate --record` keeps every frame's scene in the run folder
#     (OUT_DIR/run/frames.bsrec); `buoyscope render RUN_DIR` then draws it again from another
#     camera without simulating anything (OUT_DIR/side/side.mp4): the cheap way to try views.
#
# OUT_DIR defaults to captures/examples/render. --short (or BUOYSCOPE_EXAMPLE_SHORT=1, what the
# test suite uses) renders 4 s at 640x360 instead of 20 s at 1280x720. The program is
# build/buoyscope of this checkout, or $BUOYSCOPE when set.
set -euo pipefail

source "$(dirname "$0")/lib.sh"
example_args render "$@"
scenario="$root/assets/scenarios/default.toml"  # Case I: buoy, 1 kg pendulum, clutch, 0.9 Hz waves

if [[ "$short" == 1 ]]; then
  duration=4; size=(--width 640 --height 360)
else
  duration=20; size=(--width 1280 --height 720)
fi
mkdir -p "$out"

# (a) Simulate and render together. 30 frames/s (render.fps), so --png-every 30 = one PNG per
# second of simulated time. The follow camera keeps the drifting buoy in view; --hud draws the
# overlay with time, wave, clutch torque and power. --progress plain: a line every 10 %.
"$bs" render "$scenario" --out "$out/direct" --duration "$duration" "${size[@]}" \
  --png-every 30 --camera follow --hud --progress plain

# (b) Simulate once with --record (time series, summary and the frames' scenes), then draw the
# recording from the side. Only render.* keys may change when re-rendering a recorded run: its
# physics is fixed.
"$bs" simulate "$scenario" --out "$out/run" --duration "$duration" --record --progress none
"$bs" render "$out/run" --out "$out/side" --video side.mp4 "${size[@]}" --camera side \
  --no-hud --progress none

echo
echo "videos: $out/direct/video.mp4 (follow camera, HUD), $out/side/side.mp4 (side view)"
pngs=("$out/direct"/frame_*.png)
echo "frames: ${#pngs[@]} PNGs in $out/direct/"
echo "every [render] key used: $out/direct/render.resolved.toml"
