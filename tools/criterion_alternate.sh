#!/usr/bin/env bash
# Two criterion bench binaries (e.g. benches/dynamics.rs built at two commits) run alternately ROUNDS times in
# one run, so that the machine's drift falls on both alike; prints a table of criterion's estimates: the
# median over rounds per benchmark and side, and after/before.
#
# usage: tools/criterion_alternate.sh BEFORE_BIN AFTER_BIN   (ROUNDS=3, criterion's --warm-up-time 1
#        --measurement-time 2)
# The binaries are what `cargo bench --bench dynamics --no-run` prints (target/release/deps/dynamics-*),
# one built in a worktree at the earlier commit.
set -euo pipefail
BEFORE=${1:?usage: tools/criterion_alternate.sh BEFORE_BIN AFTER_BIN}
AFTER=${2:?usage: tools/criterion_alternate.sh BEFORE_BIN AFTER_BIN}
ROUNDS=${ROUNDS:-3}
OUT=${OUT:-$(mktemp -d)}
mkdir -p "$OUT"
: > "$OUT/raw.txt"
for round in $(seq 1 "$ROUNDS"); do
  if [ $((round % 2)) -eq 1 ]; then order="before after"; else order="after before"; fi
  for side in $order; do
    if [ "$side" = before ]; then bin=$BEFORE; else bin=$AFTER; fi
    CRITERION_HOME=$OUT/criterion-$side "$bin" --bench --noplot --warm-up-time 1 --measurement-time 2 2>/dev/null \
      | sed "s/^/$side $round /" >> "$OUT/raw.txt"
  done
done
python3 - "$OUT/raw.txt" <<'PY'
import re, statistics, sys, collections
est = collections.defaultdict(list)
unit = {"ps": 1e-3, "ns": 1.0, "µs": 1e3, "us": 1e3, "ms": 1e6}
name = {}
for line in open(sys.argv[1]):
    side, rnd, rest = line.split(" ", 2)
    m = re.match(r"(\S+/\S+)\s+time:\s+\[(\S+) (\S+) (\S+) (\S+) (\S+) (\S+)\]", rest)
    if m:
        est[(side, m.group(1))].append(float(m.group(4)) * unit[m.group(5)])
        continue
    m = re.match(r"(\S+/\S+)\s*$", rest)
    if m:
        name[(side, rnd)] = m.group(1)
        continue
    m = re.match(r"\s+time:\s+\[(\S+) (\S+) (\S+) (\S+) (\S+) (\S+)\]", rest)
    if m and (side, rnd) in name:
        est[(side, name[(side, rnd)])].append(float(m.group(3)) * unit[m.group(4)])
benches = sorted({b for (_, b) in est}, key=lambda b: (b.split("/")[0] != "nsk", b.split("/")[0] != "ur5", b))
print("| benchmark | before ns | after ns | after / before | per round |")
print("|---|---|---|---|---|")
for b in benches:
    a, c = est.get(("before", b)), est.get(("after", b))
    if not a or not c:
        continue
    rr = ", ".join(f"{y / x:.2f}" for x, y in zip(a, c))
    print(f"| {b} | {statistics.median(a):.1f} | {statistics.median(c):.1f} | **{statistics.median(c) / statistics.median(a):.3f}** | {rr} |")
PY
