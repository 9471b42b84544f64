#!/usr/bin/env bash
# What a loop pays for calling different generated functions in turn (BENCHMARKS.md section 1, "the
# functions called in turn"): `anchor_timing --set pairs` times M, C, g, Y and Y_torque alone and called two
# or three in one loop (C+C, M+g, C+g, M+C, M+C+g, Y+Y_torque; for the iiwa 14 also with the Kinova's M, C
# and Y, functions of about the same size: M+M_other, C+C_other, Y+Y_other beside M+M, Y+Y), ROUNDS times
# alternated, on one CPU; prints for each combination its fastest batch against the sum of its members'
# fastest batches, over the run.
#
# usage: tools/pairs_timing.sh   (ROUNDS=6, ROBOTS="ur5 panda iiwa14", PIN_CPU=0; built for the native CPU
#        in $CARGO_TARGET_DIR/anchor-native as tools/bench_anchor.sh builds it)
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
ROUNDS=${ROUNDS:-6}
ROBOTS=${ROBOTS:-"ur5 panda iiwa14"}
PIN_CPU=${PIN_CPU:-0}
TARGET=${CARGO_TARGET_DIR:-$REPO/target}
. "$REPO/tools/require.sh"
for robot in $ROBOTS; do
  case $robot in
    ur5 | panda | iiwa14) ;;
    *) echo "$(basename "$0"): ROBOTS: $robot has no pairs set (expected ur5, panda or iiwa14)" >&2; exit 2 ;;
  esac
done
require_cmd cargo "to build the timing binary"
require_cmd python3 "to summarise the runs"
require_cmd taskset "to keep the run on one CPU"
(cd "$REPO" && CARGO_TARGET_DIR=$TARGET/anchor-native RUSTFLAGS="-C target-cpu=native" \
  cargo build --release -q -p tvdyn-benches --bin anchor_timing)
BIN=$TARGET/anchor-native/release/anchor_timing
RAW=$(mktemp)
for _ in $(seq "$ROUNDS"); do
  for robot in $ROBOTS; do
    taskset -c "$PIN_CPU" "$BIN" --set pairs --robot "$robot" 2>/dev/null | grep '^RESULT' >> "$RAW"
  done
done
python3 - "$RAW" <<'EOF'
import sys
fastest = {}
for line in open(sys.argv[1]):
    kv = dict(f.split("=", 1) for f in line.split()[1:])
    key = (kv["label"], kv["fn"])
    fastest[key] = min(fastest.get(key, float("inf")), float(kv["min_ns"]))
print("| arm | called in turn | its fastest batch, ns | sum of the members' fastest batches, ns | ratio |")
print("|---|---|---|---|---|")
for (arm, fn), t in sorted(fastest.items()):
    if "+" not in fn:
        continue
    members = sum(fastest[(arm, m)] for m in fn.split("+"))
    print(f"| {arm} | {fn} | {t:.1f} | {members:.1f} | {t / members:.2f} |")
EOF
rm -f "$RAW"
