#!/usr/bin/env bash
# A change to the generated code, counted instead of timed: the instructions each generated function executes
# (inclusive of what it calls: the sines and cosines), by callgrind, at REV and in the working tree, both
# built for the native CPU as tools/bench_anchor.sh builds ours. Callgrind's counts do not move with the
# VM's other load, which moves timings by 0.6–1.8 × (BENCHMARKS.md §8). Rewrites the section MARK of
# BENCHMARKS.md (default "instructions").
#
# usage: tools/instructions_before_after.sh REV   (ROBOTS: the eight arms of §1 by default; CALLS=20000;
#        BEFORE_BIN / AFTER_BIN: timing binaries already built at REV / from the working tree)
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
REV=${1:?usage: tools/instructions_before_after.sh REV}
ROBOTS=${ROBOTS:-"nsk ur5 panda kinova z1 ur10 iiwa14 gen3 jaco7 gen3_lite"}
CALLS=${CALLS:-20000}
TARGET=${CARGO_TARGET_DIR:-$REPO/target}
OUT=${OUT:-$TARGET/instructions_before_after}
FLAGS="-C target-cpu=native"
. "$REPO/tools/require.sh"
require_cmd cargo "to build the timing binary"
require_cmd valgrind "to count instructions (callgrind)"
require_cmd callgrind_annotate "to read callgrind's counts"
require_cmd python3 "to write the table"
MARK=${MARK:-instructions}
# A section that is not there would fail only after the whole run, leaving the worktree behind.
if [ -f "$REPO/BENCHMARKS.md" ] && ! grep -qF "<!-- begin $MARK -->" "$REPO/BENCHMARKS.md"; then
  echo "$(basename "$0"): BENCHMARKS.md has no section $MARK (<!-- begin $MARK --> … <!-- end $MARK -->); add it or set MARK" >&2
  exit 2
fi
mkdir -p "$OUT"
TREE=$OUT/tree
if [ -z "${BEFORE_BIN:-}" ]; then
  [ -d "$TREE" ] || git -C "$REPO" worktree add --detach "$TREE" "$REV" >/dev/null
  (cd "$TREE" && CARGO_TARGET_DIR=$OUT/target-before RUSTFLAGS=$FLAGS cargo build --release -p tvdyn-benches --bin anchor_timing)
fi
[ -n "${AFTER_BIN:-}" ] || (cd "$REPO" && CARGO_TARGET_DIR=$TARGET/anchor-native RUSTFLAGS=$FLAGS cargo build --release -p tvdyn-benches --bin anchor_timing)
BEFORE=${BEFORE_BIN:-$OUT/target-before/release/anchor_timing}
AFTER=${AFTER_BIN:-$TARGET/anchor-native/release/anchor_timing}
for robot in $ROBOTS; do
  for side in before after; do
    if [ "$side" = before ]; then bin=$BEFORE; else bin=$AFTER; fi
    valgrind --tool=callgrind --callgrind-out-file="$OUT/$side.$robot.out" \
      "$bin" --robot "$robot" --calls "$CALLS" --warmup 1000 >/dev/null 2>&1
    callgrind_annotate --inclusive=yes "$OUT/$side.$robot.out" > "$OUT/$side.$robot.txt"
  done
done
{
echo "Counted $(date -u +%Y-%m-%d) by \`tools/instructions_before_after.sh $REV\` (before: $REV, after: $(git -C "$REPO" rev-parse --short HEAD)$(git -C "$REPO" diff --quiet -- . ':!BENCHMARKS.md' || echo ' with uncommitted changes'); callgrind, CALLS=$CALLS per function, RUSTFLAGS=\"$FLAGS\"; the instructions of each generated function over the run, inclusive of the sines and cosines it calls, the same calls on both sides):"
echo
python3 "$REPO/tools/benchmarks_md.py" instructions "$OUT" $ROBOTS
echo
echo "After / before. A function small enough to be inlined into the timing loop (g and M of the smaller arms) is no symbol of its own and shows –."
} > "$OUT/instructions.md"
cat "$OUT/instructions.md"
if [ -f "$REPO/BENCHMARKS.md" ]; then
  python3 "$REPO/tools/benchmarks_md.py" splice "$REPO/BENCHMARKS.md" "$MARK" "$OUT/instructions.md"
fi
[ -d "$TREE" ] && git -C "$REPO" worktree remove --force "$TREE" || true
