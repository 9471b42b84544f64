#!/usr/bin/env bash
# Side by side with Pinocchio (issue 6 point 2): the generated code and Pinocchio's crba,
# computeCoriolisMatrix, computeGeneralizedGravity and computeJointTorqueRegressor on the same URDFs
# and the default build of ours without target-cpu=native (side "default", and side "portable": the same
# binary with --portable, the baseline copy of the large functions that tvdyn::dispatch replaces by AVX2+FMA)
# (NSK arm, UR5, Panda, and the Kinova Jaco2, Unitree Z1, UR10, KUKA iiwa 14 and Kinova Gen3 of issue 14), alternated ROUNDS times in one run, then the table of BENCHMARKS.md.
#
# usage: tools/bench_anchor.sh            (ROUNDS=5 CALLS=100000 by default)
# env:   PIN_TOOLS  the harness (default ../shared/tools/pinocchio beside the repo; used, never copied)
#        PIN_ANCHOR its install dir (default $HOME/.cache/pinocchio-anchor: setup.sh and build_bench.sh
#                   run there once if their products are missing)
#        CARGO_TARGET_DIR (default target/) -- ours is built in $CARGO_TARGET_DIR/anchor-native with
#                   RUSTFLAGS="-C target-cpu=native", to match the harness's -O3 -march=native.
#        ROBOTS     which of them (default all ten, and gen3_snapped: the Gen3 with snap_angles = 1e-4)
#        OUT        where the raw lines go (default $CARGO_TARGET_DIR/bench_anchor)
#        PIN_CPU    the CPU both sides run on (default 0; empty: wherever the scheduler puts them). On the
#                   2-vCPU VM of BENCHMARKS.md (2026-12-20), the generated code once ran 1.6 x slower on vCPU 1
#                   than on vCPU 0 (Panda's C: 320 against 520-600 ns, alternated four times each) while
#                   Pinocchio's ran the same on both (2722 / 2725 ns): FMA-dense code suffers most from a
#                   tenant on the same host core. Pinning keeps a run on one vCPU; which one the tenant
#                   shares moves over time, so the rounds still spread (BENCHMARKS.md section 1 says by how much).
#        PAGES      "fresh" (default): before each run, each side's executable (and Pinocchio's own shared
#                   libraries) is dropped from the page cache, so that the kernel reads its code into other
#                   physical pages for every run. Where a binary's code sits in physical memory moved single
#                   cells by up to 2.5x with the same file (BENCHMARKS.md section 1, twenty-eighth session); with
#                   fresh pages each round samples another placement, which the medians over rounds average.
#                   "kept": every run from the pages the files happen to occupy.
#        LAYOUTS    how many more links of each of our binaries (default ROUNDS - 1), each with its functions
#                   in another order (tools/layout_linker.sh); round k runs the k-th (cycling). The same
#                   machine code of a large function ran up to 1.6x faster or slower by where the linker put
#                   it (BENCHMARKS.md section 1, twenty-ninth session), in every run of that binary: one link
#                   is one draw, which no number of rounds averages. 0: one link, as before.
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
PIN_TOOLS=${PIN_TOOLS:-$REPO/../shared/tools/pinocchio}
export PIN_ANCHOR=${PIN_ANCHOR:-$HOME/.cache/pinocchio-anchor}
ROUNDS=${ROUNDS:-5}
CALLS=${CALLS:-100000}
PAGES=${PAGES:-fresh}
LAYOUTS=${LAYOUTS:-$((ROUNDS - 1))}
TARGET=${CARGO_TARGET_DIR:-$REPO/target}
OUT=${OUT:-$TARGET/bench_anchor}
. "$REPO/tools/require.sh"
require_cmd cargo "to build the generated code's timing binary"
require_cmd python3 "to create Pinocchio's venv and write the tables"
require_cmd g++ "to build Pinocchio's timing harness"
require_dir "$PIN_TOOLS" "the Pinocchio anchor tools (setup.sh, build_bench.sh, bench.cpp)" \
  "they are the shared tools beside this repository (../shared/tools/pinocchio); set PIN_TOOLS to where they are"
mkdir -p "$OUT"

[ -x "$PIN_ANCHOR/venv/bin/python" ] || bash "$PIN_TOOLS/setup.sh"
[ -x "$PIN_ANCHOR/bench/bench_native" ] || bash "$PIN_TOOLS/build_bench.sh" native
PIN=$PIN_ANCHOR/bench/bench_native
# Pinocchio's code: the harness (its algorithms are templates, instantiated there) and its own libraries.
mapfile -t PIN_LIBS < <(ldd "$PIN" | awk '$3 ~ /libpinocchio/ {print $3}')

. "$REPO/tools/layouts.sh"
build_layouts "$TARGET/anchor-native" "-C target-cpu=native" "$LAYOUTS"
OURS_ALL=("${LAYOUT_BINS[@]}")
# The default build (issue 14, point 3): what a user's `cargo build --release` makes, no flags but the
# linker (which links as rustc's default does, then the layouts).
build_layouts "$TARGET/anchor-default" "" "$LAYOUTS"
DEFAULT_ALL=("${LAYOUT_BINS[@]}")

declare -A URDF=(
  [nsk]=robots/nsk_two_link.urdf
  [ur5]=tests/fixtures/reference/ur5.urdf
  [panda]=tests/fixtures/reference/panda_arm.urdf
  [kinova]=tests/fixtures/reference/kinova.urdf
  [z1]=tests/fixtures/reference/z1.urdf
  [ur10]=tests/fixtures/reference/ur10.urdf
  [iiwa14]=tests/fixtures/reference/iiwa14.urdf
  [gen3]=tests/fixtures/reference/gen3.urdf
  [gen3_snapped]=tests/fixtures/reference/gen3.urdf
  [jaco7]=tests/fixtures/reference/jaco7.urdf
  [gen3_lite]=tests/fixtures/reference/gen3_lite.urdf
  [xarm7]=tests/fixtures/reference/xarm7.urdf
)
ROBOTS=${ROBOTS:-"nsk ur5 panda kinova z1 ur10 iiwa14 gen3 gen3_snapped jaco7 gen3_lite xarm7"}
PIN_CPU=${PIN_CPU-0}
ON_CPU=()
WHERE="any CPU (unpinned)"
if [ -n "$PIN_CPU" ]; then
  WHERE="CPU $PIN_CPU (taskset)"
  require_cmd taskset "to run both sides on CPU $PIN_CPU (PIN_CPU= runs them unpinned)"
  ON_CPU=(taskset -c "$PIN_CPU")
fi
# Drops the files' pages from the page cache (PAGES=fresh): the next run reads them into new pages.
fresh_pages() {
  [ "$PAGES" = fresh ] || return 0
  python3 - "$@" <<'PY'
import os, sys
for path in sys.argv[1:]:
    fd = os.open(path, os.O_RDONLY)
    os.posix_fadvise(fd, 0, 0, os.POSIX_FADV_DONTNEED)
    os.close(fd)
PY
}
RAW=$OUT/results.txt
: > "$RAW"
for round in $(seq 1 "$ROUNDS"); do
  OURS=${OURS_ALL[$(((round - 1) % ${#OURS_ALL[@]}))]}
  DEFAULT=${DEFAULT_ALL[$(((round - 1) % ${#DEFAULT_ALL[@]}))]}
  for robot in $ROBOTS; do
    # alternate which side goes first, so that drifts of the machine do not favour one
    if [ $((round % 2)) -eq 1 ]; then order="pinocchio tvdyn default portable"; else order="portable default tvdyn pinocchio"; fi
    for side in $order; do
      if [ "$side" = pinocchio ]; then fresh_pages "$PIN" "${PIN_LIBS[@]}"; elif [ "$side" = tvdyn ]; then fresh_pages "$OURS"; else fresh_pages "$DEFAULT"; fi
      if [ "$side" = pinocchio ]; then
        "${ON_CPU[@]}" "$PIN" "$REPO/${URDF[$robot]}" --label "$robot" --calls "$CALLS"
      elif [ "$side" = tvdyn ]; then
        "${ON_CPU[@]}" "$OURS" --robot "$robot" --calls "$CALLS"
      elif [ "$side" = default ]; then
        "${ON_CPU[@]}" "$DEFAULT" --robot "$robot" --calls "$CALLS"
      else
        "${ON_CPU[@]}" "$DEFAULT" --robot "$robot" --calls "$CALLS" --portable
      fi | sed "s/^RESULT /RESULT side=$side round=$round /" | tee -a "$RAW"
    done
  done
done

{
  echo "Measured $(date -u +%Y-%m-%d) at commit $(git -C "$REPO" rev-parse --short HEAD) by \`tools/bench_anchor.sh\` (ROUNDS=$ROUNDS, CALLS=$CALLS per function and round; batches of 1000 calls)."
  echo
  echo "- machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(grep -m1 flags /proc/cpuinfo | grep -o 'avx512f' | head -1 | sed 's/avx512f/AVX-512/') $(free -g | awk '/Mem/ {print $2 " GB"}'), load average at the start of the run: $(cut -d' ' -f1-3 /proc/loadavg); both sides on $WHERE; each run from $([ "$PAGES" = fresh ] && echo "pages read afresh (PAGES=fresh)" || echo "the pages the files occupied (PAGES=kept)"); each of our binaries in $((LAYOUTS + 1)) link$([ "$LAYOUTS" -gt 0 ] && echo "s, their functions in other orders (LAYOUTS=$LAYOUTS), one a round")"
  echo "- tvdyn: $(rustc --version), profile release (opt-level 3, the workspace's settings), RUSTFLAGS=\"-C target-cpu=native\""
  echo "- Pinocchio: pin 4.1.0 wheel, harness \`$(cat "$PIN_ANCHOR/bench/bench_native.flags" 2>/dev/null || echo 'g++ -O3 -march=native')\`"
  python3 "$REPO/tools/benchmarks_md.py" anchor "$RAW"
} > "$OUT/anchor.md"
if [ -f "$REPO/BENCHMARKS.md" ]; then
  python3 "$REPO/tools/benchmarks_md.py" splice "$REPO/BENCHMARKS.md" anchor "$OUT/anchor.md"
fi
echo "raw: $RAW; table: $OUT/anchor.md"
