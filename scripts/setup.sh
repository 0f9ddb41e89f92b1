#!/usr/bin/env bash
# Installs what toonvk needs to build, render headless on lavapipe, and run its tests, on
# Debian 12 / Ubuntu 22.04 or later. Idempotent: installs only what is missing. Uses sudo
# when not run as root.
set -euo pipefail

packages=(
  # Vulkan: loader, lavapipe (Mesa's CPU driver), validation layer, vulkaninfo
  libvulkan1 libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
  # shaderc's static libraries (linked at build time by build.rs), glslc for checking shaders
  libshaderc-dev glslang-dev spirv-tools glslc
  # C/C++ toolchain for the nv-flip image metric (tests) and shaderc's C++ runtime
  build-essential pkg-config
  # The window viewer: X client libraries winit loads at run time; Xvfb and xdotool for
  # its tests (a virtual display, scripted resizes, keys and drags)
  libx11-6 libx11-xcb1 libxcursor1 libxrandr2 libxi6 libxkbcommon-x11-0 xvfb xdotool
  # The GL twin (`toonvk twin`): EGL and Mesa's GL driver (llvmpipe), no display needed
  libegl1 libegl-mesa0 libgl1-mesa-dri
  # The format tests load PLY, STL and glTF files written by another program (assimp)
  assimp-utils
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ "${#missing[@]}" -gt 0 ]; then
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  echo "setup: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: system packages already installed"
fi

if ! command -v cargo >/dev/null 2>&1; then
  echo "setup: cargo not found. Install Rust 1.88 or newer with rustup (https://rustup.rs), then run this again." >&2
  exit 1
fi
rust_minor=$(rustc --version | sed -E 's/^rustc 1\.([0-9]+).*/\1/')
if [ "$rust_minor" -lt 88 ]; then
  echo "setup: rustc $(rustc --version) is too old; toonvk needs 1.88 or newer (rustup update)." >&2
  exit 1
fi
for c in rustfmt clippy; do
  if ! cargo "${c/rustfmt/fmt}" --version >/dev/null 2>&1 && command -v rustup >/dev/null 2>&1; then
    rustup component add "$c"
  fi
done
echo "setup: done"
