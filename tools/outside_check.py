#!/usr/bin/env python3
"""The generator on URDFs it was never tuned on, against Pinocchio (docs/outside_checks.md).

Run with the Pinocchio venv's python (../shared/tools/pinocchio/setup.sh installs it; PIN_TOOLS names that
directory if it is not beside the repository), after `cargo build --release -p tvdyn-cli`:

  $HOME/.cache/pinocchio-anchor/venv/bin/python tools/outside_check.py [--out DIR] ROBOT.urdf ...

For each URDF: `tvdyn generate` (generated, refused with a positioned error, or anything else: a panic, a
signal, a timeout, which is a bug); for each generated one, Pinocchio's dynamics (the shared ref_data.py:
M, C, g and the regressor, 20 seeded states) and kinematics (tools/kinematics_reference.py: every link's
pose and Jacobian, the centre of mass, the energies, aba's qdd), and `tvdyn eval` at the same states. Prints
one line a URDF and a summary: how many generate, the refusals by kind, the worst relative difference of
each quantity (relative to max(1, |Pinocchio's|), as the reference tests measure it), and every URDF past
the reference tests' 1e-9; exits 1 on either. A URDF that generates but that Pinocchio's scripts cannot take
(ref_data.py fails on a single joint) is listed as not checked.
"""
import argparse
import collections
import json
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TVDYN = os.path.join(REPO, "target", "release", "tvdyn")
# The shared Pinocchio harness, used, never copied (as tools/bench_anchor.sh: PIN_TOOLS, default beside the
# repository).
PIN_TOOLS = os.environ.get("PIN_TOOLS", os.path.join(REPO, "..", "shared", "tools", "pinocchio"))
REF_DATA = os.path.join(PIN_TOOLS, "ref_data.py")
KINEMATICS = os.path.join(REPO, "tools", "kinematics_reference.py")
FIELDS = ["m", "mx", "my", "mz", "ixx", "ixy", "iyy", "ixz", "iyz", "izz"]
TOL = 1e-9


def rel(ours, theirs):
    """|ours - theirs|_inf / max(1, |theirs|_inf); both null (no centre of mass) is agreement."""
    if ours is None or theirs is None:
        return 0.0 if ours is None and theirs is None else float("inf")
    a, b = np.asarray(ours, float), np.asarray(theirs, float)
    return float(np.abs(a - b).max() / max(1.0, np.abs(b).max()))


def run(args, timeout=300):
    try:
        return subprocess.run(args, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None


def generate(urdf):
    """('generated', '') or ('refused', kind) or ('bug', what)."""
    out = run([TVDYN, "generate", urdf])
    if out is None:
        return "bug", "timeout"
    if out.returncode == 0:
        return "generated", ""
    first = out.stderr.splitlines()[0] if out.stderr else ""
    if out.returncode != 1 or "panicked" in out.stderr or not re.match(r"^.+:\d+:\d+: ", first):
        return "bug", "status %s: %s" % (out.returncode, out.stderr[:300])
    # The kind of refusal: the message without its position, names and numbers.
    kind = re.sub(r'"[^"]*"', '"…"', first.split(": ", 1)[1])
    kind = re.sub(r"-?\d[\d.e+-]*", "N", kind)
    return "refused", kind[:110]


def evaluate(urdf, states):
    path = os.path.join(args.out, "states.json")
    with open(path, "w") as f:
        json.dump({"gravity": [0.0, 0.0, -9.81], "states": states}, f)
    out = run([TVDYN, "eval", urdf, path])
    if out is None or out.returncode != 0:
        raise RuntimeError("eval failed: %s" % ("timeout" if out is None else out.stderr[:300]))
    return json.loads(out.stdout)


def dynamics(urdf, stem):
    """M, C, g and Y0 (column by column against Pinocchio's, the dropped ones against zero)."""
    ref = json.load(open(os.path.join(args.out, "dynamics", stem + ".json")))
    S = ref["states"]
    child = {j.get("name"): j.find("child").get("link") for j in ET.parse(urdf).getroot().findall("joint")}
    bodies = [child[n] for n in ref["joint_names"]]
    ours = evaluate(urdf, [dict(q=s["q"], qd=s["qd"], v=s["qd"], a=s["qdd"]) for s in S])
    if ours["joints"] != ref["joint_names"]:
        raise RuntimeError("joint order %s, Pinocchio's %s" % (ours["joints"], ref["joint_names"]))
    columns = [10 * bodies.index(n.rsplit(".", 1)[0]) + FIELDS.index(n.rsplit(".", 1)[1])
               for n in ours["phi0_names"]]
    e = collections.defaultdict(float)
    for r, s in zip(ours["results"], S):
        for k in "M", "C", "g":
            e[k] = max(e[k], rel(r[k], s[k]))
        Y = np.asarray(s["Y"])
        y = np.zeros_like(Y)
        y[:, columns] = np.asarray(r["Y0"]).reshape(len(Y), -1)
        e["Y"] = max(e["Y"], rel(y, Y))
    return e


def kinematics(urdf, stem):
    """Every link's pose and Jacobian, the centre of mass, the energies and (where M is regular) q̈."""
    ref = json.load(open(os.path.join(args.out, "kinematics", stem + ".json")))
    S = ref["states"]
    with_fd = all(s["qdd"] is not None for s in S)
    states = [dict(q=s["q"], qd=s["qd"], **({"tau": s["tau"]} if with_fd else {})) for s in S]
    ours = evaluate(urdf, states)
    e = collections.defaultdict(float)
    for r, s in zip(ours["results"], S):
        if set(r["frames"]) != set(s["frames"]):
            raise RuntimeError("frames %s against %s" % (sorted(r["frames"]), sorted(s["frames"])))
        for link, f in s["frames"].items():
            for k in "position", "rotation", "jacobian":
                e["frames"] = max(e["frames"], rel(r["frames"][link][k], f[k]))
        for k in "com", "com_jacobian", "kinetic_energy", "potential_energy":
            e[k] = max(e[k], rel(r[k], s[k]))
        if with_fd:
            e["qdd"] = max(e["qdd"], rel(r["qdd"], s["qdd"]))
    return e, with_fd, S[0]["com"] is None


class Unchecked(Exception):
    """Pinocchio's scripts could not compute the reference (a limit of theirs, not a fault of tvdyn)."""


def reference(script, urdf, sub):
    """Pinocchio's data for `urdf`, computed once into OUT/sub (delete OUT to recompute)."""
    if os.path.exists(os.path.join(args.out, sub, stem_of(urdf) + ".json")):
        return
    out = run([sys.executable, script, "--n", "20", "--seed", "0", "--out", os.path.join(args.out, sub), urdf])
    if out is None or not os.path.exists(os.path.join(args.out, sub, stem_of(urdf) + ".json")):
        raise Unchecked("%s failed: %s" % (os.path.basename(script), "timeout" if out is None else out.stderr[-300:]))


def stem_of(urdf):
    return os.path.splitext(os.path.basename(urdf))[0]


def main():
    global args
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--out", default=os.path.join(REPO, "target", "outside_check"))
    p.add_argument("urdfs", nargs="+")
    args = p.parse_args()
    for needed in TVDYN, REF_DATA:
        if not os.path.exists(needed):
            sys.exit("%s not found (the CLI: cargo build --release -p tvdyn-cli; the harness: set PIN_TOOLS)" % needed)
    for sub in "dynamics", "kinematics":
        os.makedirs(os.path.join(args.out, sub), exist_ok=True)
    outcome, refusals, worst, past, bugs, unchecked = collections.Counter(), collections.Counter(), {}, [], [], []
    kinds = collections.Counter()
    for urdf in args.urdfs:
        stem = stem_of(urdf)
        status, what = generate(urdf)
        outcome[status] += 1
        if status == "refused":
            refusals[what] += 1
            print("%s: refused: %s" % (stem, what))
            continue
        if status == "bug":
            bugs.append((stem, what))
            print("%s: BUG: %s" % (stem, what))
            continue
        try:
            reference(REF_DATA, urdf, "dynamics")
            reference(KINEMATICS, urdf, "kinematics")
        except Unchecked as why:
            unchecked.append((stem, str(why).splitlines()[-1]))
            print("%s: generated, not checked: %s" % (stem, unchecked[-1][1]))
            continue
        try:
            e = dynamics(urdf, stem)
            k, with_fd, massless = kinematics(urdf, stem)
        except RuntimeError as err:
            bugs.append((stem, str(err)))
            print("%s: BUG: %s" % (stem, err))
            continue
        e.update(k)
        kinds["without mass" if massless else "with mass"] += 1
        kinds["with forward dynamics"] += with_fd
        for key, v in e.items():
            if key not in worst or v > worst[key][0]:
                worst[key] = (v, stem)
        if max(e.values()) > TOL:
            past.append((stem, max(e.items(), key=lambda kv: kv[1])))
        print("%s: generated; %s" % (stem, " ".join("%s %.1e" % kv for kv in sorted(e.items()))))
    print("\n%d URDFs: %d generated (%s; %d not checked: Pinocchio's scripts failed), %d refused, %d bugs"
          % (len(args.urdfs), outcome["generated"], ", ".join("%d %s" % (n, kind) for kind, n in sorted(kinds.items())),
             len(unchecked), outcome["refused"], len(bugs)))
    for kind, count in refusals.most_common():
        print("  refused %3d × %s" % (count, kind))
    print("worst relative difference from Pinocchio:")
    for key, (v, stem) in sorted(worst.items()):
        print("  %-17s %.1e  (%s)" % (key, v, stem))
    for stem, (key, v) in past:
        print("PAST %.0e: %s %s %.1e" % (TOL, stem, key, v))
    for stem, what in unchecked:
        print("NOT CHECKED: %s: %s" % (stem, what))
    for stem, what in bugs:
        print("BUG: %s: %s" % (stem, what))
    return 1 if bugs or past else 0


if __name__ == "__main__":
    sys.exit(main())
