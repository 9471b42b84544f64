#!/usr/bin/env bash
# Issue 11 points 3 and 4: the CLI on a 4 MB URDF and on 100,000 states, timed over runs, peak memory
# measured, into BENCHMARKS.md by hand (the script prints the table's rows).
#
# usage: tools/large_inputs.sh [--against REV]
#   1. `cargo run --release -p tvdyn-benches --bin large_inputs`: writes $OUT/lumped.urdf (4 MB, 13,000 fixed
#      links to lump) and $OUT/states.json (100,000 NSK states, 18 MB);
#   2. `tvdyn generate` on the URDF (5 runs) and `tvdyn eval` on the states (3 runs), each under
#      /usr/bin/time: median wall time and largest peak resident set;
#   3. what the derive does inside rustc for the same URDF (scale_report's expand_ms, median of 3);
#   4. with --against REV: the same two commands of the CLI built at REV (in a git worktree), one run each,
#      side by side in this run.
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
TARGET=${CARGO_TARGET_DIR:-$REPO/target}
OUT=${OUT:-$TARGET/large_inputs}
. "$REPO/tools/require.sh"
require_cmd cargo "to build the CLI"
require_cmd python3 "to take medians"
[ -x /usr/bin/time ] || { echo "large_inputs.sh: needs /usr/bin/time (GNU time, package \`time\`) for peak memory" >&2; exit 2; }
cd "$REPO"
cargo build --release -q -p tvdyn-cli
cargo run --release -q -p tvdyn-benches --bin large_inputs -- "$OUT"
cp robots/nsk_two_link.urdf "$OUT/nsk_two_link.urdf"

# measure LABEL RUNS CLI ARGS...: runs `CLI ARGS` in $OUT RUNS times; prints "LABEL median_s peak_MB".
measure() {
  local label=$1 runs=$2 cli=$3; shift 3
  local log="$OUT/$label.time"; : > "$log"
  for _ in $(seq "$runs"); do
    (cd "$OUT" && /usr/bin/time -a -o "$log" -f "%e %M" "$cli" "$@" > /dev/null)
  done
  python3 - "$label" "$log" <<'PY'
import sys, statistics
label, log = sys.argv[1:]
rows = [tuple(map(float, l.split())) for l in open(log) if l.strip() and l[0].isdigit()]
print(f"{label} runs={len(rows)} median_s={statistics.median(r[0] for r in rows):.3f} peak_MB={max(r[1] for r in rows) / 1024:.0f}")
PY
}

echo "commit $(git rev-parse --short HEAD), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
measure generate_4MB 5 "$TARGET/release/tvdyn" generate lumped.urdf
measure eval_100k 3 "$TARGET/release/tvdyn" eval nsk_two_link.urdf states.json
cargo run --release -q -p tvdyn-benches --bin scale_report -- "$OUT/lumped.urdf" | sed -n 's/.*\(expand_ms=[0-9.]*\).*/derive_4MB \1/p'

if [ "${1:-}" = "--against" ]; then
  rev=$2
  tree="$TARGET/large_inputs_at_$rev"
  [ -d "$tree" ] || git worktree add --detach "$tree" "$rev" > /dev/null
  (cd "$tree" && CARGO_TARGET_DIR="$TARGET/at_$rev" cargo build --release -q -p tvdyn-cli)
  measure "generate_4MB@$rev" 1 "$TARGET/at_$rev/release/tvdyn" generate lumped.urdf
  measure "eval_100k@$rev" 1 "$TARGET/at_$rev/release/tvdyn" eval nsk_two_link.urdf states.json
  git worktree remove --force "$tree"
fi
