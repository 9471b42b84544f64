#!/usr/bin/env bash
# Side by side with Pinocchio (issue 13): every frame's pose, every Jacobian, every J̇q̇, the centre of mass and
# forward dynamics of the generated code against Pinocchio's forwardKinematics + updateFramePlacements,
# getFrameJacobian, getFrameClassicalAcceleration, centerOfMass + jacobianCenterOfMass and aba (and crba +
# Cholesky), on the UR5 and the Panda, alternated ROUNDS times in one run; the table goes into BENCHMARKS.md.
#
# usage: tools/kinematics_anchor.sh            (ROUNDS=5 CALLS=100000 by default)
# env:   PIN_ANCHOR, CARGO_TARGET_DIR, OUT as tools/bench_anchor.sh; Pinocchio's side is
#        tools/pin_kinematics_bench.sh (built once under $PIN_ANCHOR/bench).
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
export PIN_ANCHOR=${PIN_ANCHOR:-$HOME/.cache/pinocchio-anchor}
ROUNDS=${ROUNDS:-5}
CALLS=${CALLS:-100000}
TARGET=${CARGO_TARGET_DIR:-$REPO/target}
OUT=${OUT:-$TARGET/kinematics_anchor}
. "$REPO/tools/require.sh"
require_cmd cargo "to build the generated code's timing binary"
require_cmd python3 "to write the table"
mkdir -p "$OUT"
PIN=$("$REPO/tools/pin_kinematics_bench.sh" --build-only | tail -1)
(cd "$REPO" && CARGO_TARGET_DIR=$TARGET/anchor-native RUSTFLAGS="-C target-cpu=native" \
  cargo build --release -q -p tvdyn-benches --bin anchor_timing)
OURS=$TARGET/anchor-native/release/anchor_timing

declare -A URDF=(
  [ur5]=tests/fixtures/reference/ur5.urdf
  [panda]=tests/fixtures/reference/panda_arm.urdf
)
RAW=$OUT/results.txt
: > "$RAW"
for round in $(seq 1 "$ROUNDS"); do
  for robot in ur5 panda; do
    if [ $((round % 2)) -eq 1 ]; then order="pinocchio tvdyn"; else order="tvdyn pinocchio"; fi
    for side in $order; do
      if [ "$side" = pinocchio ]; then
        "$PIN" "$REPO/${URDF[$robot]}" --label "$robot" --calls "$CALLS" 2>/dev/null
      else
        "$OURS" --set kinematics --robot "$robot" --calls "$CALLS"
      fi | grep '^RESULT ' | sed "s/^RESULT /RESULT side=$side round=$round /" | tee -a "$RAW"
    done
  done
done

{
  echo "Measured $(date -u +%Y-%m-%d) at commit $(git -C "$REPO" rev-parse --short HEAD) by \`tools/kinematics_anchor.sh\` (ROUNDS=$ROUNDS, CALLS=$CALLS per function and round)."
  echo
  echo "- machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load average at the start of the run: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "- tvdyn: $(rustc --version), release, RUSTFLAGS=\"-C target-cpu=native\"; Pinocchio: pin 4.1.0, \`$(cat "$PIN_ANCHOR/bench/kinematics_native.flags" 2>/dev/null || echo 'g++ -O3 -march=native')\`"
  echo "- Pinocchio computes every frame of the model for fk_frames and every URDF link's frame for jacobians and bias; tvdyn every URDF link's, in one function each (\`frame_poses\`, \`frame_jacobians\`, \`frame_biases\`)"
  python3 "$REPO/tools/benchmarks_md.py" kinematics "$RAW"
} > "$OUT/kinematics.md"
python3 "$REPO/tools/benchmarks_md.py" splice "$REPO/BENCHMARKS.md" kinematics "$OUT/kinematics.md"
echo "raw: $RAW; table: $OUT/kinematics.md"
