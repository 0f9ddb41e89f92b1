#!/usr/bin/env bash
# Measures how far each scene of a conformance suite strays from its references on this
# machine, over every lavapipe code path one machine can reach: rasterizer threads
# (LP_NUM_THREADS 0/1/2/4), vector width (LP_NATIVE_VECTOR_WIDTH 128/256) and the CPU
# features llvmpipe compiles for (GALLIUM_OVERRIDE_CPU_CAPS), and writes the measurements as
# conformance/spread/<suite>-<cpu>.toml, the data `toonvk conformance spread --check` (and
# the tests) hold the suite's tolerances to. Prints the table for the notes.
#
#   scripts/measure-spread.sh [SUITE.toml]     # default: the default suite
#
# TOONVK (the binary, default target/release/toonvk) and SPREAD_OUT (the runs' folders,
# default target/spread) can be set. A code path that crashes lavapipe is reported and
# left out (LP_NATIVE_VECTOR_WIDTH=128 corrupts llvmpipe 22.3.6's heap on AVX-512 CPUs).
set -euo pipefail
cd "$(dirname "$0")/.."
export MESA_VK_IGNORE_CONFORMANCE_WARNING=1
toonvk=${TOONVK:-target/release/toonvk}
[ -x "$toonvk" ] || cargo build --release --quiet
out=${SPREAD_OUT:-target/spread}
suite=("$@")
rm -rf "$out"
mkdir -p "$out"

paths=(
  ""
  "LP_NUM_THREADS=0" "LP_NUM_THREADS=1" "LP_NUM_THREADS=2" "LP_NUM_THREADS=4"
  "LP_NATIVE_VECTOR_WIDTH=128" "LP_NATIVE_VECTOR_WIDTH=256"
  "GALLIUM_OVERRIDE_CPU_CAPS=sse2" "GALLIUM_OVERRIDE_CPU_CAPS=sse3"
  "GALLIUM_OVERRIDE_CPU_CAPS=ssse3" "GALLIUM_OVERRIDE_CPU_CAPS=sse4.1"
  "GALLIUM_OVERRIDE_CPU_CAPS=avx"
)
runs=()
for p in "${paths[@]}"; do
  name=${p:-default}
  dir="$out/${name//[^A-Za-z0-9.]/_}"
  # A failing scene is data here; only a run that wrote no results is left out.
  if env $p "$toonvk" conformance "${suite[@]}" --jobs 2 --out "$dir" >"$dir.log" 2>&1 \
      || [ -f "$dir/results.json" ]; then
    runs+=("$dir")
    echo "measure-spread: $name: $(tail -n 1 "$dir.log" | cut -c1-120)" >&2
  else
    echo "measure-spread: $name: no results (lavapipe crashed: $(grep -m1 -iE 'fault|abort|malloc|panick' "$dir.log" || tail -n 1 "$dir.log")); left out" >&2
  fi
done

cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)
slug=$(echo "$cpu" | tr 'A-Z' 'a-z' | sed -E 's/[^a-z0-9]+/-/g; s/^-|-$//g')
name=$(basename "${suite[0]:-default.toml}" .toml)
mkdir -p conformance/spread
"$toonvk" conformance spread "${runs[@]}" --out "conformance/spread/$name-$slug.toml"
