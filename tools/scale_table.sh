#!/usr/bin/env bash
# Issue 4 point 4's table and issue 6 point 4's build cost, into BENCHMARKS.md.
#
# usage: tools/scale_table.sh [--no-build]
#   1. `cargo run --release -p tvdyn-benches --bin scale_report`: generation time, lines, op counts for the chains
#      n = 2..12 and 16, 20, 24 (written under target/scale_chains), the NSK arm, the UR5, the Panda and the
#      Panda with a payload;
#      then the peak memory of `tvdyn generate` on each (/usr/bin/time, one run);
#   2. tools/build_cost.sh (release and dev; the chains past 12 joints release only) for each of them,
#      sequentially (about 20 minutes in all; run nothing else heavy meanwhile). With --no-build, reuses
#      $OUT/build.txt.
#   3. the table, spliced into BENCHMARKS.md (section "scale").
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
TARGET=${CARGO_TARGET_DIR:-$REPO/target}
OUT=${OUT:-$TARGET/scale_table}
. "$REPO/tools/require.sh"
require_cmd cargo "to run the scale report"
require_cmd python3 "to write the table"
mkdir -p "$OUT"
cd "$REPO"
# The chains past the fixtures' 12 joints, written where build_cost.sh (paths relative to the repository)
# finds them; their dev builds are not measured (minutes each, and a debug build is not what they are for).
LONG_CHAINS="16 20 24"
LONG_DIR=target/scale_chains
cargo run --release -q -p tvdyn-benches --bin scale_report -- --write-chains "$LONG_DIR" $LONG_CHAINS >/dev/null
models=(robots/nsk_two_link.urdf tests/fixtures/reference/ur5.urdf tests/fixtures/reference/panda_arm.urdf
        tests/fixtures/reference/panda_payload.urdf)
paths=()
for n in $(seq 2 12); do paths+=("tests/fixtures/chains/chain$n.urdf"); done
for n in $LONG_CHAINS; do paths+=("$LONG_DIR/chain$n.urdf"); done
cargo run --release -q -p tvdyn-benches --bin scale_report -- "${paths[@]}" "${models[@]}" | tee "$OUT/scale.txt"
# Peak memory of generation: `tvdyn generate` (the release CLI) under /usr/bin/time, one run per URDF.
[ -x /usr/bin/time ] || { echo "$(basename "$0"): needs /usr/bin/time (GNU time, Debian package \`time\`) for the generator's peak memory" >&2; exit 2; }
cargo build --release -q -p tvdyn-cli
: > "$OUT/genmem.txt"
for path in "${paths[@]}" "${models[@]}"; do
  name=$(basename "$path" .urdf)
  /usr/bin/time -f "GENMEM name=$name wall_s=%e peak_kb=%M" -a -o "$OUT/genmem.txt" \
    "$TARGET/release/tvdyn" generate "$path" > /dev/null
done
if [ "${1:-}" != "--no-build" ]; then
  specs=()
  for n in $(seq 2 12); do specs+=("chain$n=tests/fixtures/chains/chain$n.urdf"); done
  specs+=(nsk_two_link=robots/nsk_two_link.urdf ur5=tests/fixtures/reference/ur5.urdf
          panda_arm=tests/fixtures/reference/panda_arm.urdf panda_payload=tests/fixtures/reference/panda_payload.urdf)
  tools/build_cost.sh --profiles "release dev" "${specs[@]}" | tee "$OUT/build.txt"
  long=()
  for n in $LONG_CHAINS; do long+=("chain$n=$LONG_DIR/chain$n.urdf"); done
  tools/build_cost.sh "${long[@]}" | tee -a "$OUT/build.txt"
fi
{
  echo "Commit $(git rev-parse --short HEAD), $(date -u +%Y-%m-%d), \`tools/scale_table.sh\`. Generation time, lines and operations from \`cargo run --release -p tvdyn-benches --bin scale_report -- PATHS\` (the fixtures' chains, the chains of $LONG_CHAINS joints written by \`--write-chains\`, the four models; expansion: median of 3 runs; generate peak MB: \`tvdyn generate\` (the release CLI) under /usr/bin/time, one run; operations: adds / muls / sin+cos, a \`sin_cos\` pair counts 2; \"all together\" counts shared subexpressions once); build times from \`tools/build_cost.sh\` as in section 3, every f64 method called (one run each, sequential, release and dev up to 12 joints and for the models, release only for $LONG_CHAINS; load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)). Chains n ≤ 8 take longer to generate than n = 9 because the generator also derives the Christoffel, Newton–Euler and recursion forms of C and the regressor up to 8 joints and keeps the cheapest; chains up to 10 joints have the bundle \`terms\` and up to 6 joints \`control_step\` (from 7 joints its one function would be printed in segments, and the generator leaves it to the separate calls; up to 10 before the twenty-ninth session), the longer chains the separate calls."
  echo
  python3 tools/benchmarks_md.py scale "$OUT/scale.txt" "$OUT/build.txt" "$OUT/genmem.txt"
} > "$OUT/scale.md"
python3 tools/benchmarks_md.py splice BENCHMARKS.md scale "$OUT/scale.md"
echo "table: $OUT/scale.md"
