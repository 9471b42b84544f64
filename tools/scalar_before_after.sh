#!/usr/bin/env bash
# Issue 15, point 2: the generated code made generic over the scalar must cost f64 nothing. Builds the timing
# binary (benches/src/bin/anchor_timing.rs) at REV (the commit before the change) in a worktree and at the
# working tree, both in the default build a user gets (`cargo build --release`, no RUSTFLAGS), and alternates
# them ROUNDS times in one run; then the f32 set of the working tree, and the table of BENCHMARKS.md §8.
#
# usage: tools/scalar_before_after.sh REV      (ROUNDS=5 CALLS=100000 by default; BEFORE_BIN=path skips
#        building REV's binary when one built at REV with no RUSTFLAGS is at hand, AFTER_BIN=path the
#        working tree's; FLAGS=".." builds both with those RUSTFLAGS instead, e.g. "-C target-cpu=native",
#        where tvdyn::dispatch has nothing to choose and the comparison is of the generic scalar alone;
#        MARK=name the section of BENCHMARKS.md it rewrites, default "scalar")
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
REV=${1:?usage: tools/scalar_before_after.sh REV}
ROUNDS=${ROUNDS:-5}
CALLS=${CALLS:-100000}
TARGET=${CARGO_TARGET_DIR:-$REPO/target}
OUT=${OUT:-$TARGET/scalar_before_after}
. "$REPO/tools/require.sh"
require_cmd cargo "to build the timing binary"
require_cmd python3 "to write the table"
mkdir -p "$OUT"
TREE=$OUT/tree-$REV
if [ -z "${BEFORE_BIN:-}" ]; then
  [ -d "$TREE" ] || git -C "$REPO" worktree add --detach "$TREE" "$REV" >/dev/null
  (cd "$TREE" && CARGO_TARGET_DIR=$OUT/target-before${FLAGS:+-flags} RUSTFLAGS=${FLAGS:-} cargo build --release -p tvdyn-benches --bin anchor_timing)
fi
[ -n "${AFTER_BIN:-}" ] || (cd "$REPO" && CARGO_TARGET_DIR=$OUT/target-after${FLAGS:+-flags} RUSTFLAGS=${FLAGS:-} cargo build --release -p tvdyn-benches --bin anchor_timing)
BEFORE=${BEFORE_BIN:-$OUT/target-before${FLAGS:+-flags}/release/anchor_timing}
AFTER=${AFTER_BIN:-$OUT/target-after${FLAGS:+-flags}/release/anchor_timing}
if [ -n "${FLAGS:-}" ]; then BUILD="both built with RUSTFLAGS=\"$FLAGS\""; else BUILD="default build, no RUSTFLAGS"; fi
RAW=$OUT/results.txt
: > "$RAW"
for round in $(seq 1 "$ROUNDS"); do
  for robot in nsk ur5 panda; do
    if [ $((round % 2)) -eq 1 ]; then order="before after"; else order="after before"; fi
    for side in $order; do
      if [ "$side" = before ]; then bin=$BEFORE; else bin=$AFTER; fi
      "$bin" --robot "$robot" --calls "$CALLS" | sed "s/^RESULT /RESULT side=$side round=$round /" | tee -a "$RAW"
    done
    "$AFTER" --robot "$robot" --set f32 --calls "$CALLS" | sed "s/^RESULT /RESULT side=f32 round=$round /" | tee -a "$RAW"
  done
done
{
  echo "Measured $(date -u +%Y-%m-%d) by \`tools/scalar_before_after.sh $REV\` (before: $REV, after: $(git -C "$REPO" rev-parse --short HEAD)$(git -C "$REPO" diff --quiet || echo ' with uncommitted changes'); ROUNDS=$ROUNDS, CALLS=$CALLS; $BUILD; load average at the end: $(cut -d' ' -f1-3 /proc/loadavg))."
  python3 "$REPO/tools/benchmarks_md.py" before_after "$RAW"
} > "$OUT/before_after.md"
if [ -f "$REPO/BENCHMARKS.md" ]; then
  python3 "$REPO/tools/benchmarks_md.py" splice "$REPO/BENCHMARKS.md" "${MARK:-scalar}" "$OUT/before_after.md"
fi
[ -d "$TREE" ] && git -C "$REPO" worktree remove --force "$TREE" || true
echo "raw: $RAW; table: $OUT/before_after.md"
