#!/usr/bin/env bash
# Writes the frame page (`toonvk explain --format html`) of STYLE (default report) to
# target/frame-page/frame.html and a screenshot of it in headless Chromium (Debian's
# `chromium`, which scripts/setup-conformance.sh installs) to docs/images/frame-page.png.
set -euo pipefail
cd "$(dirname "$0")/.."
style="${1:-report}"
export TOONVK_DEVICE=driver:lavapipe MESA_VK_IGNORE_CONFORMANCE_WARNING=1
mkdir -p target/frame-page
cargo run -q -p toonvk-app -- explain --style "$style" --format html -o target/frame-page/frame.html
chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1280,1800 \
  --screenshot="$PWD/docs/images/frame-page.png" "file://$PWD/target/frame-page/frame.html" 2>/dev/null
echo "wrote target/frame-page/frame.html and docs/images/frame-page.png"
