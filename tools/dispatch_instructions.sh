#!/usr/bin/env bash
# Issue 14, point 3, counted instead of timed: the instructions each large generated function executes in
# the native build, the default build (tvdyn::dispatch running the AVX2+FMA copy) and the default build with
# --portable (the baseline copy), by callgrind, which the VM's other load cannot change. Uses the two timing
# binaries tools/bench_anchor.sh builds (run it first, or set NATIVE_BIN / DEFAULT_BIN); rewrites the
# "dispatch" section of BENCHMARKS.md.
#
# usage: tools/dispatch_instructions.sh        (ROBOTS="ur5 panda iiwa14" CALLS=20000 by default)
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
TARGET=${CARGO_TARGET_DIR:-$REPO/target}
NATIVE_BIN=${NATIVE_BIN:-$TARGET/anchor-native/release/anchor_timing}
DEFAULT_BIN=${DEFAULT_BIN:-$TARGET/anchor-default/release/anchor_timing}
ROBOTS=${ROBOTS:-"ur5 panda iiwa14"}
CALLS=${CALLS:-20000}
OUT=${OUT:-$TARGET/dispatch_instructions}
. "$REPO/tools/require.sh"
require_cmd valgrind "to count instructions (callgrind)"
require_cmd callgrind_annotate "to read callgrind's counts"
for bin in "$NATIVE_BIN" "$DEFAULT_BIN"; do
  [ -x "$bin" ] || { echo "error: $bin is missing: run tools/bench_anchor.sh first (it builds both)" >&2; exit 1; }
done
mkdir -p "$OUT"
for robot in $ROBOTS; do
  for side in native default portable; do
    case $side in
      native) cmd=("$NATIVE_BIN") ;;
      default) cmd=("$DEFAULT_BIN") ;;
      portable) cmd=("$DEFAULT_BIN" --portable) ;;
    esac
    valgrind --tool=callgrind --callgrind-out-file="$OUT/$side.$robot.out" \
      "${cmd[@]}" --robot "$robot" --calls "$CALLS" --warmup 1000 >/dev/null 2>&1
    callgrind_annotate --inclusive=yes "$OUT/$side.$robot.out" > "$OUT/$side.$robot.txt"
  done
done
{
echo "Counted $(date -u +%Y-%m-%d) at commit $(git -C "$REPO" rev-parse --short HEAD) by \`tools/dispatch_instructions.sh\` (callgrind, CALLS=$CALLS per function; the instructions of each generated function over the run, inclusive of what it calls, the same calls on every side):"
echo
python3 "$REPO/tools/benchmarks_md.py" dispatch "$OUT" $ROBOTS
} > "$OUT/dispatch.md"
cat "$OUT/dispatch.md"
if [ -f "$REPO/BENCHMARKS.md" ]; then
  python3 "$REPO/tools/benchmarks_md.py" splice "$REPO/BENCHMARKS.md" dispatch "$OUT/dispatch.md"
fi
