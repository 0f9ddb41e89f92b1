#!/usr/bin/env bash
# toonvk's lines beside rtsc's (Rusinkiewicz and DeCarlo's program, the reference for
# contours and suggestive contours) at exactly matched views. Not part of CI.
#
#   scripts/compare-rtsc.sh [MODELS_DIR]        (default: ../shared/models)
#
# rtsc and trimesh2 are GPL: this script builds them from their public sources in a
# temporary folder (never in the repository) and only runs them. Sources:
#   TRIMESH2_SRC  a git URL or clone of trimesh2 (default https://github.com/Forceflow/trimesh2)
#   RTSC_SRC      a git URL or clone of rtsc     (default https://github.com/mike-at-hypothetic/rtsc;
#                 its first commit, 89fd368, is the original rtsc.cc untouched)
# It installs freeglut3-dev, libglu1-mesa-dev, libxi-dev, libxmu-dev, xvfb and xdotool
# when missing. Both programs run on Mesa's software rasterizers under Xvfb.
#
# The views: the skull and the Stanford bunny, front (yaw 0, pitch 0) and three-quarter
# (yaw 35, pitch 20), the eye at 5 bounding radii (rtsc's default distance), a 1024x1024
# window (rtsc's drawing area is 1024x992 under its control panel), trimesh2's field of
# view (0.7 across the diagonal). rtsc reads the camera from MODEL.xf, toonvk from the same
# numbers (examples/rtsc_compare.rs prints both). Line pixels: darker than 128; matched
# within 2 px. For each toonvk line method: F1 of the contours, F1 of contours + suggestive
# contours, and the suggestive contours' ink against rtsc's; then the other line types
# rtsc draws (apparent ridges, suggestive highlights, principal highlights, ridges and
# valleys) with toonvk's default method. "rtsc-blend" rows blend every segment on its own
# (lines.ink = false), as rtsc's GL lines do, instead of toonvk's ink.
#
# rtsc is built twice (the "rtsc" column): "2.12-solve", on trimesh2 with the linear solver
# of its releases up to 2.12 (rtsc 1.6 predates TriMesh 2.13), and "published", on trimesh2
# exactly as published, whose 3x3 solver shortcut (2.13) biases every curvature rtsc draws
# from (see the build step below). RTSC_VARIANTS picks one or both; RTSC_METHODS and
# RTSC_KINDS fewer rows (empty: none).
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
models=${1:-../shared/models}
trimesh_src=${TRIMESH2_SRC:-https://github.com/Forceflow/trimesh2}
rtsc_src=${RTSC_SRC:-https://github.com/mike-at-hypothetic/rtsc}
rtsc_commit=89fd368

. scripts/need-packages.sh
need_packages compare-rtsc freeglut3-dev libglu1-mesa-dev libxi-dev libxmu-dev xvfb xdotool g++ make

work=$(mktemp -d)
xvfb_pid=""
cleanup() {
  [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

echo "compare-rtsc: building trimesh2 and rtsc in $work"
git clone -q "$trimesh_src" "$work/trimesh2"
git clone -q "$rtsc_src" "$work/rtsc"
git -C "$work/rtsc" checkout -q "$rtsc_commit"
make -C "$work/trimesh2" -j"$(nproc)" >"$work/trimesh2.log" 2>&1 || { tail -20 "$work/trimesh2.log"; exit 1; }
# The second build: trimesh2 with the solver of its releases up to 2.12. TriMesh 2.13
# (Forceflow's commit 097034c) gave ldltdc a shortcut for N <= 3 that takes the last pivot
# d2 = A22 - A20^2/d0 - A21^2/d1 before it has filled in A20 and A21, while its callers fill
# only the upper triangle. The 3x3 fit of the second fundamental form then solves with
# d2 = w22 instead of w22 - w12^2/d1, and every curvature rtsc draws from is off wherever
# a face's edges are not symmetric about its frame: the skull's median |k1| comes out 13 %
# low. 2.12's general loop, which the shortcut skips, is exact (toonvk's curvatures agree
# with it to 1e-5). The patch turns the shortcut off; nothing else changes.
cp -a "$work/trimesh2" "$work/trimesh2-2.12-solve"
sed -i 's/} else if (N <= 3) {/} else if (false) {/' "$work/trimesh2-2.12-solve/include/lineqn.h"
grep -q '} else if (false) {' "$work/trimesh2-2.12-solve/include/lineqn.h" \
  || { echo "compare-rtsc: trimesh2's ldltdc shortcut not found; the patch needs a look" >&2; exit 1; }
make -C "$work/trimesh2-2.12-solve/libsrc" -j"$(nproc)" >"$work/trimesh2-2.12-solve.log" 2>&1 \
  || { tail -20 "$work/trimesh2-2.12-solve.log"; exit 1; }
# rtsc_build NAME TRIMESH_DIR: rtsc linked against one trimesh2 build.
rtsc_build() {
  g++ -O2 -fopenmp -I"$2/include" -o "$work/rtsc/$1" \
    "$work/rtsc/rtsc.cc" "$work/rtsc/apparentridge.cc" \
    -L"$2/lib.Linux64" -lgluit -ltrimesh -lGLU -lGL -lX11 -lXi -lXmu
}
rtsc_build rtsc-published "$work/trimesh2"
# gluit comes from the first build (it does not use the solver).
cp "$work/trimesh2/lib.Linux64/libgluit.a" "$work/trimesh2-2.12-solve/lib.Linux64/"
rtsc_build rtsc-2.12-solve "$work/trimesh2-2.12-solve"
# Which rtsc the table is scored against: 2.12-solve (default) or published.
variants=${RTSC_VARIANTS:-2.12-solve published}

cargo build --release -q -p toonvk-app
cargo build --release -q -p toonvk --example rtsc_compare
toonvk="$repo/target/release/toonvk"
tool="$repo/target/release/examples/rtsc_compare"

display=:$((90 + RANDOM % 100))
Xvfb "$display" -screen 0 1600x1400x24 -nolisten tcp >/dev/null 2>&1 &
xvfb_pid=$!
export DISPLAY=$display
for _ in $(seq 1 100); do xdotool getdisplaygeometry >/dev/null 2>&1 && break; sleep 0.1; done

# Waits (at most 60 s) until FILE holds PATTERN at least N times (rtsc prints some of its
# messages without a newline).
wait_for() {
  local file=$1 pattern=$2 n=$3
  for _ in $(seq 1 600); do
    [ "$(grep -o "$pattern" "$file" 2>/dev/null | wc -l)" -ge "$n" ] && return 0
    sleep 0.1
  done
  echo "compare-rtsc: timed out waiting for '$pattern' x$n in $file" >&2
  tail -5 "$file" >&2
  return 1
}

# rtsc_images DIR MESH VARIANT: rtsc's pictures, one per key sequence (img0.ppm, img1.ppm, ...):
# 0 contours + suggestive contours (its defaults), 1 contours, 2 apparent ridges,
# 3 suggestive highlights, 4 principal highlights, 5 ridges and valleys.
rtsc_images() {
  local dir=$1 mesh=$2 variant=$3
  local pid win="" start
  # Now and then freeglut fails to start under Xvfb: up to three starts.
  for start in 1 2 3; do
    ( cd "$dir" && exec "$work/rtsc/rtsc-$variant" "$mesh" +1024,1024 >rtsc.log 2>&1 ) &
    pid=$!
    for _ in $(seq 1 600); do
      win=$(xdotool search --name "RTSC" 2>/dev/null | head -1 || true)
      [ -n "$win" ] && break
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    [ -n "$win" ] && break
    echo "compare-rtsc: no rtsc window (start $start); its log:" >&2
    cat "$dir/rtsc.log" >&2
    kill "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
  [ -n "$win" ] || return 1
  local drawn=1
  wait_for "$dir/rtsc.log" "Elapsed time" "$drawn"
  # Each key redraws (one more "Elapsed time"); a dump comes after the redraw.
  press() {
    for k in "$@"; do
      xdotool key --window "$win" "$k" 2>/dev/null
      drawn=$((drawn + 1))
      wait_for "$dir/rtsc.log" "Elapsed time" "$drawn"
    done
  }
  local shot=0
  # dump NAME: rtsc saves the first free img<k>.ppm; each is moved away at once, so that is
  # always img0.ppm; kept as NAME.ppm once all are taken.
  # It prints "Saving image" when it opens the file and "Done." when it has written it.
  dump() {
    local done
    done=$(grep -o "Done\." "$dir/rtsc.log" | wc -l)
    press I
    wait_for "$dir/rtsc.log" "Saving image" $((shot + 1))
    wait_for "$dir/rtsc.log" "Done\." $((done + 1))
    shot=$((shot + 1))
    mv "$dir/img0.ppm" "$dir/shot-$1.ppm"
  }
  dump img0                             # contours + suggestive contours
  press D; dump img1                    # contours
  press d A; dump img2                  # apparent ridges only
  press A F; dump img3                  # suggestive highlights
  press F r v; dump img4                # principal highlights (ridge and valley kinds)
  # Under Xvfb rtsc now and then takes a Ctrl+key without acting on it (the next picture
  # is then the same as the one before, as in some earlier runs of this script, which
  # compared toonvk's ridges and valleys with rtsc's ridges alone). toggle KEY NAME BEFORE
  # presses KEY, dumps NAME and presses again while NAME equals BEFORE.
  toggle() {
    local try
    for try in 1 2 3; do
      press "$1"; dump "$2"
      cmp -s "$dir/shot-$2.ppm" "$dir/shot-$3.ppm" || return 0
      echo "compare-rtsc: rtsc did not act on $1 (try $try); pressing it again" >&2
    done
    echo "compare-rtsc: rtsc ignored $1 three times" >&2
    return 1
  }
  press r v; dump plain                 # principal highlights off again
  toggle ctrl+r ridges plain            # ridges
  toggle ctrl+v img5 ridges             # ridges and valleys
  xdotool key --window "$win" q >/dev/null 2>&1 || true
  wait "$pid" 2>/dev/null || true
  # The next rtsc must not find this window.
  for _ in $(seq 1 100); do
    [ -z "$(xdotool search --name "RTSC" 2>/dev/null || true)" ] && break
    sleep 0.1
  done
  local f
  for f in "$dir"/shot-*.ppm; do mv "$f" "$dir/${f##*/shot-}"; done
}

methods=${RTSC_METHODS-segments band report rtsc-blend}
kinds=${RTSC_KINDS-apparent-ridges suggestive-highlights principal-highlights ridges,valleys}
declare -A rows=()
printf '\n%-20s %-11s %-10s %-12s %-12s %s\n' "view" "rtsc" "method" "contours" "contours+sug" "suggestive ink"
for spec in "skull skull/skull.obj" "bunny bunny/stanford-bunny.obj"; do
  set -- $spec
  name=$1 rel=$2
  [ -f "$models/$rel" ] || { echo "compare-rtsc: no $models/$rel, skipped"; continue; }
  for view in "front 0 0" "three-quarter 35 20"; do
    set -- $view
    vname=$1 yaw=$2 pitch=$3
    dir="$work/$name-$vname"
    mkdir -p "$dir"
    ext=${rel##*.}
    cp "$models/$rel" "$dir/mesh.$ext"
    mapfile -t lines < <("$tool" view "$dir/mesh.$ext" "$yaw" "$pitch" 1024 992)
    echo "${lines[0]}" > "$dir/mesh.xf"
    read -r -a camera <<< "${lines[1]}"
    for variant in $variants; do
      mkdir -p "$dir/$variant"
      cp "$dir/mesh.$ext" "$dir/mesh.xf" "$dir/$variant/"
      rtsc_images "$dir/$variant" "mesh.$ext" "$variant"
    done
    render() {
      "$toonvk" render "$dir/mesh.$ext" "${camera[@]}" --style ink --set outline.enabled=false "$@" >/dev/null
    }
    for method in $methods; do
      # rtsc-blend: segments, each blended on its own as rtsc's GL lines are (lines.ink = false).
      how=(--line-method "${method/rtsc-blend/segments}")
      [ "$method" = rtsc-blend ] && how+=(--set lines.ink=false)
      render "${how[@]}" --lines contours,suggestive -o "$dir/ours-$method-cs.png"
      render "${how[@]}" --lines contours -o "$dir/ours-$method-c.png"
      for variant in $variants; do
        r="$dir/$variant"
        c=$("$tool" score "$dir/ours-$method-c.png" "$r/img1.ppm")
        cs=$("$tool" score "$dir/ours-$method-cs.png" "$r/img0.ppm" "$dir/ours-$method-c.png" "$r/img1.ppm")
        printf '%-20s %-11s %-10s %-12s %-12s %s\n' "$name $vname" "$variant" "$method" \
          "$(echo "$c" | sed 's/precision [0-9.]* recall [0-9.]* //')" \
          "$(echo "$cs" | sed 's/precision [0-9.]* recall [0-9.]* //; s/ suggestive-ink.*//')" \
          "$(echo "$cs" | sed 's/.*suggestive-ink //')"
      done
    done
    i=2
    for kind in apparent-ridges suggestive-highlights principal-highlights ridges,valleys; do
      case " $kinds " in *" $kind "*) ;; *) i=$((i + 1)); continue ;; esac
      render --lines "$kind" -o "$dir/ours-$kind.png"
      render --lines "$kind" --set lines.ink=false -o "$dir/ours-$kind-rtsc-blend.png"
      for variant in $variants; do
        rows["$name $vname|$variant|$kind"]=$("$tool" score "$dir/ours-$kind.png" "$dir/$variant/img$i.ppm")
        rows["$name $vname|$variant|$kind (rtsc-blend)"]=$("$tool" score "$dir/ours-$kind-rtsc-blend.png" "$dir/$variant/img$i.ppm")
      done
      i=$((i + 1))
    done
    # KEEP_RTSC_PICTURES=DIR keeps both programs' pictures.
    if [ -n "${KEEP_RTSC_PICTURES:-}" ]; then
      mkdir -p "$KEEP_RTSC_PICTURES"
      for f in "$dir"/*.png; do cp "$f" "$KEEP_RTSC_PICTURES/$name-$vname-$(basename "$f")"; done
      for variant in $variants; do
        for f in "$dir/$variant"/*.ppm; do
          cp "$f" "$KEEP_RTSC_PICTURES/$name-$vname-$variant-$(basename "$f")"
        done
      done
    fi
  done
done

printf '\n%-20s %-11s %-36s %s\n' "view" "rtsc" "line type" "against rtsc"
for key in "${!rows[@]}"; do
  IFS='|' read -r v var kind <<< "$key"
  printf '%-20s %-11s %-36s %s\n' "$v" "$var" "$kind" "${rows[$key]}"
done | sort
