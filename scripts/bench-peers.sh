#!/usr/bin/env bash
# toonvk beside its peer on the same rasterizer: glmark2's cel scene (GL on llvmpipe) and
# `toonvk view` (Vulkan on lavapipe) drawing glmark2's own cat model at the same size, in
# one run, alternating, several rounds. Prints each frame rate and toonvk's ratio.
#
#   scripts/bench-peers.sh [ROUNDS] [WxH]        (default: 3 rounds, 800x600)
#
# Installs glmark2, its models and assimp-utils (to convert the cat to OBJ) when missing.
# The cat is glmark2's data: it is converted at run time into a temporary folder and never
# copied into the repository. With ../shared/models present, the skull (100k triangles)
# in the ink style at 1280x720 is measured too.
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-3}
size=${2:-800x600}
frames=300

. scripts/need-packages.sh
need_packages bench-peers glmark2-x11 glmark2-data assimp-utils xvfb

work=$(mktemp -d)
xvfb_pid=""
cleanup() { [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null; rm -rf "$work"; }
trap cleanup EXIT

assimp export /usr/share/glmark2/models/cat.3ds "$work/cat.obj" >/dev/null
cargo build --release -q -p toonvk-app
toonvk=target/release/toonvk

# A virtual display: glmark2 needs one even off-screen, the viewer draws into it.
exec 3<> "$work/display"
Xvfb -displayfd 3 -screen 0 1600x1200x24 -nolisten tcp >"$work/xvfb.log" 2>&1 &
xvfb_pid=$!
for _ in $(seq 100); do [ -s "$work/display" ] && break; sleep 0.1; done
export DISPLAY=":$(head -n1 "$work/display")"
export MESA_VK_IGNORE_CONFORMANCE_WARNING=1

glmark() { # [--off-screen]: glmark2's cel scene off-screen (the issue's measure) or in a
  # window (presented through GLX, as toonvk view presents).
  glmark2 "$@" -s "$size" -b shading:shading=cel:duration=5 2>&1 |
    sed -n 's/.*FPS: \([0-9.]*\).*/\1/p' | head -n1
}
view() { # MODEL SIZE [options...]: the frame rate toonvk view prints at exit. The camera
  # turns 1 degree a frame, as glmark2 turns its model, so view-dependent work (line
  # extraction) runs every frame; `spin=0 view ...` keeps it still.
  local model=$1 sz=$2; shift 2
  "$toonvk" view "$model" --size "$sz" --frames "$frames" --present-mode immediate --spin "${spin:-1}" "$@" 2>&1 |
    sed -n 's/^frames: .*ms, \([0-9.]*\) fps.*/\1/p'
}
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (b > 0) printf "%.2f", a / b; else print "-" }'; }

echo "bench-peers: cat (14,348 triangles) at $size, $rounds rounds, $("$toonvk" devices 2>/dev/null | grep -m1 -o 'llvmpipe[^)]*)' || echo lavapipe)"
# Ratios are to glmark2 off-screen. toonvk view presents in software on lavapipe
# (`--present-path auto`); the swapchain column is the same frame through lavapipe's WSI.
# The one-sided column draws front faces only (`shading.two_sided = false`), the state
# glmark2 draws its cat in (glEnable(GL_CULL_FACE) in its canvas): the cat is open, and
# toonvk's default also draws and lights its inside.
# The last column is the report style without its outline (`--no-outline`): one pass, the
# work glmark2's cel scene does, so the outline's share of the frame shows in the same run.
printf '%-6s %12s %12s %14s %8s %20s %22s %8s %12s %8s %12s %8s\n' round "glmark2 cel" "(in window)" "toonvk report" ratio "(swapchain present)" "report + lines (segm.)" ratio "(one-sided)" ratio "(no outline)" ratio
for r in $(seq "$rounds"); do
  g=$(glmark --off-screen)
  gw=$(glmark)
  t=$(view "$work/cat.obj" "$size")
  ts=$(view "$work/cat.obj" "$size" --present-path swapchain)
  l=$(view "$work/cat.obj" "$size" --lines contours,suggestive --line-method segments)
  o=$(view "$work/cat.obj" "$size" --set shading.two_sided=false)
  n=$(view "$work/cat.obj" "$size" --no-outline)
  printf '%-6s %12s %12s %14s %8s %20s %22s %8s %12s %8s %12s %8s\n' "$r" "$g" "$gw" "$t" "$(ratio "$t" "$g")" "$ts" "$l" "$(ratio "$l" "$g")" "$o" "$(ratio "$o" "$g")" "$n" "$(ratio "$n" "$g")"
done

skull=../shared/models/skull/skull.obj
if [ -f "$skull" ]; then
  # glmark2 draws the skull too: its data folder, linked into a temporary one with the
  # skull's OBJ beside its own models (glmark2 loads .obj), `--data-path`, `model=skull`.
  mkdir -p "$work/glmark2/models"
  for f in /usr/share/glmark2/*; do [ "$(basename "$f")" = models ] || ln -s "$f" "$work/glmark2/"; done
  ln -s /usr/share/glmark2/models/* "$work/glmark2/models/"
  ln -s "$(realpath "$skull")" "$work/glmark2/models/skull.obj"
  for r in $(seq "$rounds"); do
    gs=$(glmark2 --off-screen --data-path "$work/glmark2" -s 1280x720 -b shading:shading=cel:model=skull:duration=5 2>&1 |
      sed -n 's/.*FPS: \([0-9.]*\).*/\1/p' | head -n1)
    ink=$(view "$skull" 1280x720 --style ink)
    rep=$(view "$skull" 1280x720)
    echo "skull (100k triangles), 1280x720, round $r: glmark2 cel $gs fps; toonvk ink $ink fps turning ($(ratio "$ink" "$gs")), $(spin=0 view "$skull" 1280x720 --style ink) fps still; report style turning: $rep fps ($(ratio "$rep" "$gs")), $(view "$skull" 1280x720 --set outline.cull=false) fps drawing every back face's lines, $(view "$skull" 1280x720 --no-outline) fps without the outline"
  done
fi
