#!/usr/bin/env bash
# Runs fluid-viewer headless under Xvfb on dam_break for 5 frames, saves a screenshot and checks it with
# viewer-screenshot-check; then checks that the checker rejects an all-black image and the screenshot
# mirrored left to right (so the test can fail). Arguments: fluid-viewer, viewer-screenshot-check, xvfb-run.
set -euo pipefail
viewer="$1"
checker="$2"
xvfb_run="$3"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# Under the sanitizer build, LeakSanitizer reports what the window system's libraries keep at exit
# (libdbus, and the GL driver Mesa loads with dlopen, whose frames have no module name to suppress).
# That is not our memory: leak checking stays on for everything else, and the viewer's own code is
# covered by viewer-tests, which run without a window.
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
    timeout 25 "$xvfb_run" -a -s "-screen 0 1024x768x24" "$viewer" --scene dam_break --particles 2000 --frames 5 \
    --screenshot "$work/shot.png"
echo "screenshot:"
"$checker" "$work/shot.png"

"$checker" --write-blank "$work/blank.png" 960 640
"$checker" --write-mirrored "$work/shot.png" "$work/mirrored.png"
for negative in blank mirrored; do
    echo "$negative image (must fail):"
    if "$checker" "$work/$negative.png"; then
        echo "viewer_screenshot_test: the checker accepted the $negative image" >&2
        exit 1
    fi
done
echo "viewer_screenshot_test: ok"
