#!/usr/bin/env bash
# tools/link_layouts.sh OUTDIR [LAYOUTS]: builds `anchor_timing` for the native CPU as tools/bench_anchor.sh
# does (in its target directory, target/anchor-native) and links it 1 + LAYOUTS times (default 6), its
# functions in another order each time (tools/layout_linker.sh); copies them into OUTDIR and prints their
# comma-separated paths, which tools/ab_timing.py takes as one side.
#
# Why: on the VM of BENCHMARKS.md the same machine code of a large function runs faster or slower by where
# the linker put it (section 1, twenty-ninth session), so a change that moves other functions moves cells
# it did not touch. Comparing two builds over several layouts each samples that.
set -euo pipefail
out=${1:?usage: tools/link_layouts.sh OUTDIR [LAYOUTS]}
layouts=${2:-6}
repo=$(cd "$(dirname "$0")/.." && pwd)
. "$repo/tools/layouts.sh"
build_layouts "${CARGO_TARGET_DIR:-$repo/target}/anchor-native" "-C target-cpu=native" "$layouts"
mkdir -p "$out"
paths=()
for k in "${!LAYOUT_BINS[@]}"; do
  name=anchor_timing
  [ "$k" -eq 0 ] || name=anchor_timing.layout$k
  cp "${LAYOUT_BINS[$k]}" "$out/$name"
  paths+=("$out/$name")
done
(IFS=,; echo "${paths[*]}")
