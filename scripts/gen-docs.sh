#!/usr/bin/env bash
# Regenerates docs/gl-to-vulkan.md and docs/frame.svg from `toonvk explain` on lavapipe (the
# device every test runs on). `cargo test -p toonvk-app --test explain` fails when either
# committed file is stale.
set -euo pipefail
cd "$(dirname "$0")/.."
export TOONVK_DEVICE=driver:lavapipe MESA_VK_IGNORE_CONFORMANCE_WARNING=1
cargo run -q -p toonvk-app -- explain --style report --format markdown > docs/gl-to-vulkan.md.tmp
mv docs/gl-to-vulkan.md.tmp docs/gl-to-vulkan.md
cargo run -q -p toonvk-app -- explain --style report --format svg -o docs/frame.svg
echo "wrote docs/gl-to-vulkan.md, docs/frame.svg"
