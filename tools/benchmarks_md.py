#!/usr/bin/env python3
"""Turns the raw lines of tools/bench_anchor.sh and tools/scale_table.sh into the tables of BENCHMARKS.md.

  benchmarks_md.py anchor RESULTS_FILE > fragment.md   side-by-side table from RESULT lines
  benchmarks_md.py scale SCALE_FILE BUILD_FILE > fragment.md   issue 4 point 4's table
  benchmarks_md.py criterion LOG... > fragment.md   table of criterion's estimates from `cargo bench` output
  benchmarks_md.py build BUILD_FILE name=label... > fragment.md   build-cost table of tools/build_cost.sh
  benchmarks_md.py before_after RESULTS_FILE > fragment.md   issue 15's f64 before/after and f32 table
  benchmarks_md.py dispatch DIR ROBOT... > fragment.md   instructions of native / default / --portable (callgrind)
  benchmarks_md.py instructions DIR ROBOT... > fragment.md   instructions after / before a change (callgrind)
  benchmarks_md.py splice BENCHMARKS.md NAME fragment.md   replaces <!-- begin NAME --> ... <!-- end NAME -->

RESULT lines: `RESULT side=pinocchio|tvdyn round=R label=.. fn=.. dof=.. median_ns=.. min_ns=.. p90_ns=..`.
Per (side, robot, fn), the figure is the median over rounds of each round's median; min is the least min and
p90 the median of the rounds' p90. Ratios are tvdyn / Pinocchio of those medians, and their spread is the
range of the per-round ratios (each round runs the two sides back to back).
"""
import re
import statistics
import sys
from collections import defaultdict

KINEMATICS = [  # the same, for tools/kinematics_anchor.sh (issue 13)
    ("every frame's pose", "fk_frames", "fk_frames", 0.3),
    ("every frame's Jacobian", "jacobians", "jacobians", 0.3),
    ("every frame's J̇ q̇", "bias", "bias", None),
    ("centre of mass and its Jacobian", "com", "com", None),
    ("**forward dynamics**", "aba", "aba", 0.3),
    ("forward dynamics against crba + Cholesky", "aba", "crba_cholesky", None),
]

PAIRS = [  # (row, ours, Pinocchio's, target ratio): issue 14's targets
    ("M", "M", "M_crba", 0.35),
    ("C", "C", "C_coriolis", 0.35),
    ("g", "g", "g_gravity", None),
    ("Y", "Y", "Y_regressor", 0.35),
    ("Yτ (torque_regressor: Y at v = q̇, as Pinocchio's)", "Y_torque", "Y_regressor", 0.35),
    ("M+C+g+Y (separate calls)", "M+C+g+Y", "M+C+g+Y", None),
    ("**M+C+F+g+Y** (terms()+regressor())", "M+C+F+g+Y", "M+C+g+Y", 0.3),
    ("τ (joint_torques, the inverse dynamics at v = q̇, as rnea)", "tau_rnea", "tau_rnea", None),
]


def parse(path):
    rows = []
    for line in open(path):
        if not line.startswith("RESULT "):
            continue
        rows.append(dict(kv.split("=", 1) for kv in line.split()[1:]))
    return rows


def grouped(path):
    """The RESULT lines by (side, robot, function), and the robots in the order they first appear."""
    data = defaultdict(list)
    for r in parse(path):
        data[(r["side"], r["label"], r["fn"])].append(r)
    robots = []
    for (_, label, _) in data:
        if label not in robots:
            robots.append(label)
    return data, robots


def anchor(path, pairs=None):
    pairs = PAIRS if pairs is None else pairs
    data, robots = grouped(path)
    out = []

    def stat(side, label, fn):
        rs = data.get((side, label, fn))
        if not rs:
            return None
        med = statistics.median(float(r["median_ns"]) for r in rs)
        mn = min(float(r["min_ns"]) for r in rs)
        p90 = statistics.median(float(r["p90_ns"]) for r in rs)
        by_round = {r["round"]: float(r["median_ns"]) for r in rs}
        return med, mn, p90, by_round, len(rs)

    if pairs is PAIRS:
        out += summary(robots, stat)
    for label in robots:
        out.append(f"\n#### {label}\n")
        out.append("| term | tvdyn median ns (min / p90) | Pinocchio median ns (min / p90) | ratio | per-round ratios | target |")
        out.append("|---|---|---|---|---|---|")
        for row, ours, theirs, target in pairs:
            a, b = stat("tvdyn", label, ours), stat("pinocchio", label, theirs)
            if a is None or b is None:
                continue
            ratio = a[0] / b[0]
            rr = [a[3][k] / b[3][k] for k in a[3] if k in b[3]]
            spread = f"{min(rr):.3f}–{max(rr):.3f} ({len(rr)} rounds)" if rr else ""
            if target is None:
                verdict = ""
            elif ratio <= target:
                verdict = f"≤ {target} met"
            else:
                verdict = f"≤ {target} **missed** ({ratio / target:.2f}× over)"
            out.append(
                f"| {row} ({ours} vs {theirs}) | {a[0]:.1f} ({a[1]:.1f} / {a[2]:.1f}) | {b[0]:.1f} ({b[1]:.1f} / {b[2]:.1f}) "
                f"| {ratio:.3f} | {spread} | {verdict} |"
            )
        for fn in ("F", "tau_polar", "step_separate", "step_one_pass", "sin_cos"):
            a = stat("tvdyn", label, fn)
            if a:
                out.append(f"| {fn} (tvdyn only) | {a[0]:.1f} ({a[1]:.1f} / {a[2]:.1f}) | – | – | – | |")
        t = stat("tvdyn", label, "tau_rnea")
        b = stat("pinocchio", label, "tau_rnea")
        if b and not t:
            out.append(f"| (Pinocchio rnea, for scale) | – | {b[0]:.1f} ({b[1]:.1f} / {b[2]:.1f}) | – | – | |")
    return "\n".join(out) + "\n"


SUM = ("M", "C", "g", "Y")  # "all terms": the sum of the medians, as issue 14's independent harness reads it
SUM_PIN = ("M_crba", "C_coriolis", "g_gravity", "Y_regressor")


def summary(robots, stat):
    """One row per arm: all terms (the sum of the medians of M, C, g and Y against Pinocchio's) and each of M,
    C, Y, with the range of the per-round ratios; the targets of issue 14 (0.15, and 0.35 for each term). Then
    the same with the regressor at v = q̇ (`torque_regressor`, what Pinocchio's regressor computes), and the
    four called in turn in one loop."""
    out = ["", "| arm | all terms (≤ 0.15) | M (≤ 0.35) | C (≤ 0.35) | Y (≤ 0.35) | all terms, fastest batches "
           "| Yτ (≤ 0.35) | all terms with Yτ | the four in one loop, fastest batches | one control step, one pass / separate calls |",
           "|---|---|---|---|---|---|---|---|---|---|"]
    for label in robots:
        ours = [stat("tvdyn", label, f) for f in SUM]
        theirs = [stat("pinocchio", label, f) for f in SUM_PIN]
        if None in ours or None in theirs:
            continue
        with_torque = ours[:3] + [stat("tvdyn", label, "Y_torque")]
        def cell(idx, target, ours=ours):
            if any(ours[i] is None for i in idx):
                return ""
            rounds = [k for k in ours[0][3] if all(k in x[3] for x in [ours[i] for i in idx] + theirs)]
            a = sum(ours[i][0] for i in idx)
            b = sum(theirs[i][0] for i in idx)
            rr = [sum(ours[i][3][k] for i in idx) / sum(theirs[i][3][k] for i in idx) for k in rounds]
            mark = "" if a / b <= target else " **missed**"
            return f"{a / b:.3f} ({min(rr):.3f}–{max(rr):.3f}){mark}"
        one, sep = stat("tvdyn", label, "step_one_pass"), stat("tvdyn", label, "step_separate")
        step = f"{one[0]:.0f} / {sep[0]:.0f} ns = {one[0] / sep[0]:.2f}" if one and sep else ""
        fastest = sum(x[1] for x in ours) / sum(x[1] for x in theirs)
        fastest_torque = (f"; fastest {sum(x[1] for x in with_torque) / sum(x[1] for x in theirs):.3f}"
                          if None not in with_torque else "")
        turn_a, turn_b = stat("tvdyn", label, "M+C+g+Y"), stat("pinocchio", label, "M+C+g+Y")
        turn = f"{turn_a[1] / turn_b[1]:.3f}" if turn_a and turn_b else ""
        turn_t = stat("tvdyn", label, "M+C+g+Y_torque")
        if turn and turn_t:
            turn += f"; with Yτ {turn_t[1] / turn_b[1]:.3f}"
        out.append(f"| {label} | {cell(range(4), 0.15)} | {cell([0], 0.35)} | {cell([1], 0.35)} | {cell([3], 0.35)} | {fastest:.3f} "
                   f"| {cell([3], 0.35, with_torque)} | {cell(range(4), 0.15, with_torque)}{fastest_torque} | {turn} | {step} |")
    out.append("")
    out.append("Ratios are tvdyn / Pinocchio of the medians over rounds, in parentheses the range over rounds; the per-term tables follow. "
               "\"Fastest batches\": the same sum of M, C, g and Y from each function's fastest batch of 1000 calls in the whole run, "
               "on each side: each side's time when the VM's other tenants leave the core alone (they can only add time); it "
               "moves by a few per cent between runs, where the medians' ratio moves by up to 2 ×. "
               "Yτ: `torque_regressor(q, q̇, q̈)`, the regressor at v = q̇, which is what Pinocchio's `computeJointTorqueRegressor` "
               "computes (Y is the Slotine–Li regressor at a reference velocity v ≠ q̇, called with v = q̇). "
               "\"The four in one loop\": M, C, g and Y called in turn in one timed loop, on each side, fastest batches: "
               "what a loop that calls them all sees (section 1: ours then pays more than the sum of its separate calls, Pinocchio's hardly).")
    out += default_vs_native(robots, stat)
    return out


def default_vs_native(robots, stat):
    """Issue 14, point 3: the default build (no RUSTFLAGS) against the native one, same run, same rounds; the
    default build as it runs (the large functions in their AVX2+FMA copy where the CPU has it) and with
    `--portable` (the baseline copy, what the default build ran before `tvdyn::dispatch`)."""
    fns = ["M", "C", "g", "Y", "M+C+F+g+Y", "step_one_pass"]
    out = []
    for side, what in (("default", "the default build as it runs (`tvdyn::dispatch` selects the widest copy of the large functions this CPU runs: AVX-512, or AVX2+FMA)"),
                       ("portable", "the same binary with `--portable` (the baseline x86-64 copy: what the default build ran before `tvdyn::dispatch`)")):
        rows = []
        for label in robots:
            cells = []
            for fn in fns:
                a, b = stat(side, label, fn), stat("tvdyn", label, fn)
                if a is None or b is None:
                    cells.append("")
                    continue
                rr = [a[3][k] / b[3][k] for k in a[3] if k in b[3]]
                cells.append(f"{a[0] / b[0]:.2f} ({min(rr):.2f}–{max(rr):.2f})")
            if any(cells):
                rows.append(f"| {label} | " + " | ".join(cells) + " |")
        if rows:
            out += ["", f"Default build against the native one: {what}, against `RUSTFLAGS=\"-C target-cpu=native\"`; "
                    "the median time over the native build's, range over rounds; goal ≤ 1.2:", "",
                    "| arm | " + " | ".join(fns) + " |", "|---|" + "---|" * len(fns)] + rows
    return out


def before_after(path):
    """Issue 15: f64 before and after the generic scalar, side by side; and f32 against f64 (after)."""
    data, robots = grouped(path)
    fns = ["M", "C", "F", "g", "Y", "M+C+F+g+Y", "step_one_pass"]

    def med(side, label, fn):
        rs = data.get((side, label, fn))
        if not rs:
            return None
        return (statistics.median(float(r["median_ns"]) for r in rs), {r["round"]: float(r["median_ns"]) for r in rs},
                min(float(r["min_ns"]) for r in rs))

    out = ["", "| arm | " + " | ".join(fns) + " |", "|---|" + "---|" * len(fns)]
    for label in robots:
        cells = []
        for fn in fns:
            a, b = med("after", label, fn), med("before", label, fn)
            if a is None or b is None:
                cells.append("")
                continue
            rr = [a[1][k] / b[1][k] for k in a[1] if k in b[1]]
            cells.append(f"{b[0]:.1f} → {a[0]:.1f} ns = **{a[0] / b[0]:.3f}** ({min(rr):.2f}–{max(rr):.2f}); min {a[2] / b[2]:.3f}")
        out.append(f"| {label} | " + " | ".join(cells) + " |")
    out += ["", "f64 before → after the change: medians over rounds of each round's median ns, their ratio after/before (range of the per-round ratios), and the ratio of the fastest batches (min over rounds, the figure least disturbed by the machine's other load); goal 0.95–1.05.", "",
            "| arm | f32 M+C+F+g+Y | f32 control step | against f64 |", "|---|---|---|---|"]
    for label in robots:
        a, b = med("f32", label, "M+C+F+g+Y"), med("after", label, "M+C+F+g+Y")
        c, d = med("f32", label, "step_one_pass"), med("after", label, "step_one_pass")
        if a and b and c and d:
            out.append(f"| {label} | {a[0]:.1f} ns | {c[0]:.1f} ns | {a[0] / b[0]:.2f}, {c[0] / d[0]:.2f} |")
    return "\n".join(out) + "\n"


def parse_kv(path, tag):
    rows = []
    for line in open(path):
        if line.startswith(tag + " "):
            rows.append(dict(kv.split("=", 1) for kv in line.split()[1:]))
    return rows


def scale(scale_path, build_path, genmem_path=None):
    builds = {}
    for r in parse_kv(build_path, "BUILD"):
        builds[(r["name"], r["profile"])] = r
    genmem = {r["name"]: int(r["peak_kb"]) // 1024 for r in parse_kv(genmem_path, "GENMEM")} if genmem_path else {}
    out = [
        "| n / model | dof | φ0 | φ1 | expansion ms | generate ms | generate peak MB | lines | M (+ / * / trig) | C | F | g | Y (Y0,Y1,Y2) | all together | release build s (peak MB) | dev build s (peak MB) |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in parse_kv(scale_path, "SCALE"):
        def b(profile):
            x = builds.get((r["name"], profile))
            if not x:
                return "not measured"
            return f"{float(x['wall_s']):.1f} ({int(x['peak_kb']) // 1024})"
        ops = " | ".join(r[t].replace("+/", " / ").replace("*/", " / ").rstrip("t") for t in ("M", "C", "F", "g", "Y", "all"))
        out.append(
            f"| {r['name']} | {r['dof']} | {r['p0']} | {r['p1']} | {r['expand_ms']} | {r['generate_ms']} | {genmem.get(r['name'], 'not measured')} | {r['lines']} | {ops} | {b('release')} | {b('dev')} |"
        )
    return "\n".join(out) + "\n"


def criterion(path):
    """Criterion's terminal output: `<id>  time: [lo est hi]` (the id may sit alone on the line before)."""
    out = ["| benchmark | time (criterion's 95 % interval: low / **estimate** / high) |", "|---|---|"]
    last = None
    for line in open(path):
        m = re.match(r"^(\S.*?)\s+time:\s+\[(.*)\]", line)
        if m:
            last = m.group(1).strip()
        else:
            m = re.match(r"^\s+time:\s+\[(.*)\]", line)
            if m is None:
                s = line.strip()
                if s and not line.startswith(" ") and not s.startswith(("Benchmarking", "Found", "Warning", "Gnuplot")):
                    last = s
                continue
        lo, est, hi = [" ".join(x) for x in zip(*[iter(m.groups()[-1].split())] * 2)]
        out.append(f"| {last} | {lo} / **{est}** / {hi} |")
    return "\n".join(out) + "\n"


def build(path, names):
    """The build-cost table for the models in `names` (name=label pairs), from BUILD lines."""
    rows = {}
    for r in parse_kv(path, "BUILD"):
        rows[(r["name"], r["profile"])] = r
    out = ["| model | release build s | release peak MB | dev build s | dev peak MB |", "|---|---|---|---|---|"]
    for spec in names:
        name, label = spec.split("=", 1)
        cells = []
        for profile in ("release", "dev"):
            x = rows.get((name, profile))
            cells += [f"{float(x['wall_s']):.1f}", str(int(x["peak_kb"]) // 1024)] if x else ["not measured"] * 2
        out.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join(out) + "\n"


GENERATED = ["mass_matrix", "coriolis", "gravity", "regressor", "terms", "forward_dynamics", "control_step"]


def callgrind_counts(path):
    """Inclusive instructions of each generated method in a `callgrind_annotate --inclusive=yes` listing."""
    c = {}
    for line in open(path):
        m = re.match(r"\s*([\d,]+) \(.*\)\s+\?\?\?:<[\w:]+ as tvdyn::model::Model<[\w,]+>>::(\w+) ", line)
        if m and m.group(2) in GENERATED and m.group(2) not in c:
            c[m.group(2)] = int(m.group(1).replace(",", ""))
    return c


def dispatch(out, robots):
    rows = ["| arm | function | native | default (dispatched) | default --portable | dispatched / native | portable / native |",
            "|---|---|---|---|---|---|---|"]
    for robot in robots:
        n, d, p = (callgrind_counts(f"{out}/{s}.{robot}.txt") for s in ("native", "default", "portable"))
        for fn in GENERATED:
            if fn in n and fn in d and fn in p:
                rows.append(f"| {robot} | {fn} | {n[fn]:,} | {d[fn]:,} | {p[fn]:,} | {d[fn] / n[fn]:.3f} | {p[fn] / n[fn]:.3f} |")
    return "\n".join(rows) + "\n"


def instructions(out, robots):
    rows = ["| arm | " + " | ".join(GENERATED) + " |", "|---|" + "---|" * len(GENERATED)]
    for robot in robots:
        b, a = (callgrind_counts(f"{out}/{s}.{robot}.txt") for s in ("before", "after"))
        cells = [f"{a[f] / b[f]:.3f}" if f in a and f in b else "–" for f in GENERATED]
        rows.append(f"| {robot} | " + " | ".join(cells) + " |")
    return "\n".join(rows) + "\n"


def splice(md, name, frag):
    text = open(md).read()
    body = open(frag).read()
    begin, end = f"<!-- begin {name} -->", f"<!-- end {name} -->"
    pat = re.compile(re.escape(begin) + ".*?" + re.escape(end), re.S)
    if not pat.search(text):
        sys.exit(f"{md}: no section {name}")
    text = pat.sub(lambda _: f"{begin}\n{body.rstrip()}\n{end}", text)
    open(md, "w").write(text)


if __name__ == "__main__":
    cmd = sys.argv[1]
    if cmd == "anchor":
        sys.stdout.write(anchor(sys.argv[2]))
    elif cmd == "kinematics":
        sys.stdout.write(anchor(sys.argv[2], KINEMATICS))
    elif cmd == "scale":
        sys.stdout.write(scale(*sys.argv[2:5]))
    elif cmd == "criterion":
        sys.stdout.write("".join(criterion(f) for f in sys.argv[2:]))
    elif cmd == "build":
        sys.stdout.write(build(sys.argv[2], sys.argv[3:]))
    elif cmd == "before_after":
        sys.stdout.write(before_after(sys.argv[2]))
    elif cmd == "dispatch":
        sys.stdout.write(dispatch(sys.argv[2], sys.argv[3:]))
    elif cmd == "instructions":
        sys.stdout.write(instructions(sys.argv[2], sys.argv[3:]))
    elif cmd == "splice":
        splice(sys.argv[2], sys.argv[3], sys.argv[4])
    else:
        sys.exit(__doc__)
