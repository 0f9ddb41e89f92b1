#!/usr/bin/env bash
# Regenerates docs/window.md: the viewer's window calls (swapchain, frames in flight,
# acquire, submit, present, a recreation after one resize) as `toonvk view --explain-window`
# logs them on lavapipe, under $DISPLAY or an Xvfb of its own. The viewer test
# `the_window_explanation_is_current` fails when the committed file is stale.
set -euo pipefail
cd "$(dirname "$0")/.."
export TOONVK_DEVICE=driver:lavapipe MESA_VK_IGNORE_CONFORMANCE_WARNING=1
unset WAYLAND_DISPLAY
if [ -z "${DISPLAY:-}" ]; then
  Xvfb :98 -screen 0 1600x1200x24 -nolisten tcp >/dev/null 2>&1 &
  xvfb=$!
  trap 'kill "$xvfb"' EXIT
  export DISPLAY=:98
  for _ in $(seq 100); do [ -e /tmp/.X11-unix/X98 ] && break; sleep 0.1; done
fi
cargo run -q -p toonvk-app -- view --frames 6 --explain-window docs/window.md
