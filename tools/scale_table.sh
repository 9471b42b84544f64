#!/usr/bin/env bash
# Issue 4 point 4's table and issue 6 point 4's build cost, into BENCHMARKS.md.
#
# usage: tools/scale_table.sh [--no-build]
#   1. `cargo run --release -p tvdyn-benches --bin scale_report`: generation time, lines, op counts for the chains
#      n = 2..12, the NSK arm, the UR5, the Panda and the Panda with a payload;
#   2. tools/build_cost.sh (release and dev) for each of them, sequentially (chain12 alone takes minutes and
#      3+ GB; run nothing else heavy meanwhile). With --no-build, reuses $OUT/build.txt.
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
cargo run --release -q -p tvdyn-benches --bin scale_report | tee "$OUT/scale.txt"
if [ "${1:-}" != "--no-build" ]; then
  specs=()
  for n in $(seq 2 12); do specs+=("chain$n=tests/fixtures/chains/chain$n.urdf"); done
  specs+=(nsk_two_link=robots/nsk_two_link.urdf ur5=tests/fixtures/reference/ur5.urdf
          panda_arm=tests/fixtures/reference/panda_arm.urdf panda_payload=tests/fixtures/reference/panda_payload.urdf)
  tools/build_cost.sh --profiles "release dev" "${specs[@]}" | tee "$OUT/build.txt"
fi
{
  echo "Commit $(git rev-parse --short HEAD), $(date -u +%Y-%m-%d). Generation time, lines and operations from \`cargo run --release -p tvdyn-benches --bin scale_report\` (expansion: median of 3 runs; operations: adds / muls / sin+cos, a \`sin_cos\` pair counts 2; \"all together\" counts shared subexpressions once); build times from \`tools/build_cost.sh\` as in section 3 (one run each, sequential; load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)). Chains n ≤ 8 take longer to generate than n = 9 because the generator also tries the Christoffel form of C and of the regressor (from each of the three forms of M) up to 8 joints and keeps the cheapest."
  echo
  python3 tools/benchmarks_md.py scale "$OUT/scale.txt" "$OUT/build.txt"
} > "$OUT/scale.md"
python3 tools/benchmarks_md.py splice BENCHMARKS.md scale "$OUT/scale.md"
echo "table: $OUT/scale.md"
