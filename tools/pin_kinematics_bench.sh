#!/usr/bin/env bash
# Pinocchio's side of the kinematics / forward-dynamics benchmarks (issue 13): builds
# tools/pin_kinematics_bench.cpp against the Pinocchio of the `pin` wheel, like the shared harness's `native`
# variant (../shared/tools/pinocchio/build_bench.sh: same flags, defines, includes and libraries, from the
# venv's cmeel prefix), then runs it.  The build is skipped when the binary is newer than the .cpp.
#
# usage: tools/pin_kinematics_bench.sh                 build, then time the four reference arms
#                                                      (UR5, Panda, both payload arms; CALLS per function)
#        tools/pin_kinematics_bench.sh ROBOT.urdf [--label NAME] [--calls N] [--batch B] [--warmup W]
#                                                      build, then time that URDF
#        tools/pin_kinematics_bench.sh --build-only    build, print the binary's path
# prints:  RESULT label=.. fn=.. dof=.. median_ns=.. min_ns=.. p90_ns=.. calls=..  one line per function
#          (fk_frames, jacobians, bias, com, aba, crba_cholesky), as ../shared/tools/pinocchio/bench.cpp
# env:     PIN_ANCHOR  Pinocchio's install dir (default $HOME/.cache/pinocchio-anchor; its venv comes from
#                      ../shared/tools/pinocchio/setup.sh); the binary goes to $PIN_ANCHOR/bench/kinematics_native
#          CXX (default g++), CALLS (default 100000), BUILD_NICE (default 10: the compile, ~2 min, runs
#          under nice on a shared machine)
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
PIN_ANCHOR=${PIN_ANCHOR:-$HOME/.cache/pinocchio-anchor}
VENV=$PIN_ANCHOR/venv
OUT=$PIN_ANCHOR/bench
BIN=$OUT/kinematics_native
SRC=$REPO/tools/pin_kinematics_bench.cpp
CXX=${CXX:-g++}
CALLS=${CALLS:-100000}
BUILD_NICE=${BUILD_NICE:-10}
. "$REPO/tools/require.sh"
require_cmd "$CXX" "to build Pinocchio's kinematics timing harness"
require_cmd nice "to build at a low priority"
require_dir "$VENV" "Pinocchio's venv (pin 4.1.0 with its headers and libraries)" \
  "create it with ../shared/tools/pinocchio/setup.sh (set PIN_ANCHOR if it is elsewhere)"

if [ ! -x "$BIN" ] || [ "$SRC" -nt "$BIN" ]; then
  P=$("$VENV/bin/python" -c "import pinocchio,os; print(os.path.abspath(os.path.join(os.path.dirname(pinocchio.__file__),'../../../..')))")
  # as build_bench.sh's `native`: -march=native needs Eigen's alignment kept at 16 bytes, because the wheel's
  # libraries (the URDF parser builds the Model) are SSE2 builds
  FLAGS="-O3 -march=native -DNDEBUG -DEIGEN_MAX_ALIGN_BYTES=16 -DEIGEN_MALLOC_ALREADY_ALIGNED=1"
  # compile definitions of lib/cmake/pinocchio/pinocchioTargets.cmake
  DEFS="-DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS \
 -DBOOST_FUSION_INVOKE_MAX_ARITY=12 -DPINOCCHIO_WITH_URDFDOM -DPINOCCHIO_URDFDOM_HEADERS_MAJOR_VERSION=3 \
 -DPINOCCHIO_URDFDOM_HEADERS_MINOR_VERSION=0 -DPINOCCHIO_URDFDOM_HEADERS_PATCH_VERSION=0"
  INC="-isystem $P/include -isystem $P/include/eigen3 -isystem $P/include/urdfdom_headers -isystem $P/include/urdfdom"
  LIBS="-L$P/lib -Wl,-rpath,$P/lib -lpinocchio_parsers -lpinocchio_default -lurdfdom_model -lboost_filesystem -lboost_serialization"
  mkdir -p "$OUT"
  t0=$(date +%s)
  # shellcheck disable=SC2086  # the flag lists are meant to split
  nice -n "$BUILD_NICE" "$CXX" -std=c++17 $FLAGS $DEFS $INC "$SRC" -o "$BIN.tmp" $LIBS
  mv "$BIN.tmp" "$BIN"
  echo "$CXX -std=c++17 $FLAGS" > "$BIN.flags"
  echo "built $BIN [$CXX -std=c++17 $FLAGS] in $(( $(date +%s) - t0 )) s" >&2
fi

if [ "${1:-}" = --build-only ]; then
  echo "$BIN"
elif [ $# -gt 0 ]; then
  exec "$BIN" "$@"
else
  R=$REPO/tests/fixtures/reference
  for robot in ur5:ur5 panda:panda_arm ur5_payload:ur5_payload panda_payload:panda_payload; do
    "$BIN" "$R/${robot#*:}.urdf" --label "${robot%%:*}" --calls "$CALLS"
  done
fi
