#!/usr/bin/env bash
# Installs deqp-runner (Mesa CI's test runner, from crates.io) for `toonvk conformance`
# under its gtest-runner, and for the test that runs it. About 1.5 minutes of compiling
# on 2 cores; skipped when gtest-runner 0.24 is already installed.
set -euo pipefail
export PATH="$HOME/.cargo/bin:$PATH"
if gtest-runner --version 2>/dev/null | grep -q "0.24"; then
  echo "setup-conformance: gtest-runner $(gtest-runner --version | awk '{print $2}') present"
  exit 0
fi
cargo install deqp-runner --version 0.24.0 --locked --quiet
echo "setup-conformance: installed $(gtest-runner --version)"
