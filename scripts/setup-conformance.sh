#!/usr/bin/env bash
# Installs what `toonvk conformance` uses beside the renderer, and the tests that run it:
# - deqp-runner (Mesa CI's test runner, from crates.io) for the suite under its gtest-runner;
#   about 1.5 minutes of compiling on 2 cores, skipped when gtest-runner 0.24 is installed;
# - gfxreconstruct and piglit (with the Python modules its replayer imports) for
#   `conformance --traces` and its replay (scripts/piglit-replay);
# - RenderDoc's capture tool and Python module, for the capture test (docs/conformance.md);
# - Chromium, headless, for the frame page's test (`toonvk explain --format html`).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
# shellcheck source=scripts/need-packages.sh
. scripts/need-packages.sh
need_packages setup-conformance gfxreconstruct piglit python3-packaging python3-pil python3-yaml \
  renderdoccmd python3-renderdoc chromium
if gtest-runner --version 2>/dev/null | grep -q "0.24"; then
  echo "setup-conformance: gtest-runner $(gtest-runner --version | awk '{print $2}') present"
  exit 0
fi
cargo install deqp-runner --version 0.24.0 --locked --quiet
echo "setup-conformance: installed $(gtest-runner --version)"
