#!/usr/bin/env python3
"""`lock` and `tip` against Pinocchio's buildReducedModel (docs/outside_checks.md).

Run with the Pinocchio venv's python, from the repository's root, after `cargo build --release -p tvdyn-cli`:

  $HOME/.cache/pinocchio-anchor/venv/bin/python tools/lock_check.py ROBOT.urdf [--tip LINK [--root LINK]] [JOINT[=Q] ...]

Builds the URDF's model (buildModelFromUrdf: a <mimic> joint is a joint of its own), locks JOINT ... at
q = Q (default 0; the reference configuration of buildReducedModel), with --tip every joint that does not
support LINK's frame (`tvdyn --tip LINK`), with --root every joint that supports its link's frame
(`tvdyn --root LINK`), and, as tvdyn does, every joint whose <mimic> follows a held one
where the coupling puts it; and compares its M (crba, symmetrised), C (computeCoriolisMatrix) and g at 10
seeded states with
`tvdyn eval --lock JOINT[=Q] ... [--tip LINK]`, as |tvdyn - Pinocchio| / max(1, |Pinocchio|); exits 1 past 1e-9.

  $HOME/.cache/pinocchio-anchor/venv/bin/python tools/lock_check.py --every-leaf ROBOT.urdf ...

does so with --tip at every leaf link of each URDF (one a last moving joint) that two moving joints or more
support: every chain a tree holds. With --accept-refused-inertia, a chain refused only for inertias past the
triangle inequality or massless links with an inertia is generated again with `--accept-inertia` for each
(and `--accept-inertia LINK` passes one through in the single-file form). Prints a line a chain that generates and a summary: how many agree, the
refusals by rule (tvdyn's, positioned), the chains Pinocchio cannot reduce (a link and a joint of one name),
the worst difference; exits 1 on a difference past 1e-9 or a bug (an error without a position, a panic).
"""
import collections
import contextlib
import io
import json
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TVDYN = os.path.join(REPO, "target", "release", "tvdyn")


def parse_xml(urdf):
    """The URDF's root element; namespace prefixes a file uses undeclared (Gazebo's `<sensor:camera>`, which
    urdfdom and tvdyn read) declared first, as tvdyn does."""
    text = open(urdf, encoding="utf-8", errors="replace").read()
    try:
        return ET.fromstring(text)
    except ET.ParseError:
        prefixes = sorted(set(re.findall(r"</?([A-Za-z_][\w.-]*):", text)) - {"xml"})
        declared = " ".join('xmlns:%s="urn:undeclared:%s"' % (p, p) for p in prefixes)
        return ET.fromstring(re.sub(r"<robot\b", "<robot " + declared, text, count=1))


def mimics(urdf):
    """{follower: (leader, multiplier, offset)} of the URDF's moving joints with a <mimic>."""
    out = {}
    for joint in parse_xml(urdf).iter("joint"):
        m = joint.find("mimic")
        if m is not None and joint.get("type") not in ("fixed", None):
            out[joint.get("name")] = (m.get("joint"), float(m.get("multiplier", 1)), float(m.get("offset", 0)))
    return out


def main(urdf, locked, tip=None, accept=(), root=None):
    full = pin.buildModelFromUrdf(urdf)
    held = {n.partition("=")[0]: float(n.partition("=")[2] or 0) for n in locked}
    ids = {full.getJointId(n) for n in held}
    supports = lambda link: set(full.supports[full.frames[full.getFrameId(link, pin.FrameType.BODY)].parentJoint])
    if tip is not None:
        ids |= set(range(1, full.njoints)) - supports(tip)
    if root is not None:  # with a tip: the joints above the root's body
        ids |= supports(root) - {0}
    # tvdyn's rule: a follower of a held joint is held where its <mimic> puts it, unless named.
    at = {full.names[i]: held.get(full.names[i], 0.0) for i in ids}
    named = set(held)
    coupled = mimics(urdf)
    for _ in range(len(coupled) + 1):
        for follower, (leader, k, o) in coupled.items():
            if leader in at and follower not in named:
                at[follower] = k * at[leader] + o
                ids.add(full.getJointId(follower))
    reference = pin.neutral(full)
    for name, value in at.items():
        j = full.joints[full.getJointId(name)]
        if j.nq == j.nv:
            reference[j.idx_q] = value
        else:  # continuous: (cos, sin)
            reference[j.idx_q], reference[j.idx_q + 1] = np.cos(value), np.sin(value)
    model = pin.buildReducedModel(full, sorted(ids), reference)
    data = model.createData()
    rng = np.random.default_rng(0)
    states = []
    for _ in range(10):
        th, qd = rng.uniform(-np.pi, np.pi, model.nv), rng.uniform(-2, 2, model.nv)
        q = np.zeros(model.nq)
        for j in model.joints[1:]:
            if j.nq == j.nv:
                q[j.idx_q] = th[j.idx_v]
            else:  # continuous: (cos, sin)
                q[j.idx_q], q[j.idx_q + 1] = np.cos(th[j.idx_v]), np.sin(th[j.idx_v])
        M = pin.crba(model, data, q)
        M = np.triu(M) + np.triu(M, 1).T
        states.append(dict(q=th.tolist(), qd=qd.tolist(), M=M, C=pin.computeCoriolisMatrix(model, data, q, qd),
                           g=pin.computeGeneralizedGravity(model, data, q)))
    path = os.path.join(REPO, "target", "lock_check_states.json")
    with open(path, "w") as f:
        json.dump({"states": [dict(q=s["q"], qd=s["qd"]) for s in states]}, f)
    args = [TVDYN, "eval", urdf, path] + [a for n in locked for a in ("--lock", n)]
    args += ["--tip", tip] if tip is not None else []
    args += ["--root", root] if root is not None else []
    args += [a for link in accept for a in ("--accept-inertia", link)]
    ours = json.loads(subprocess.run(args, capture_output=True, text=True, check=True).stdout)
    joints = [model.names[i] for i in range(1, model.njoints)]
    if ours["joints"] != joints:
        sys.exit("joints %s, Pinocchio's %s" % (ours["joints"], joints))
    worst = {k: max(np.abs(np.asarray(r[k]) - s[k]).max() / max(1.0, np.abs(s[k]).max())
                    for r, s in zip(ours["results"], states)) for k in ("M", "C", "g")}
    held = ", ".join(locked + (["off the chain to " + tip] if tip is not None else [])
                     + (["above " + root] if root is not None else []))
    taken = " (inertia of %s accepted)" % ", ".join(accept) if accept else ""
    print("%s, %s locked%s: %d joints; %s" % (os.path.basename(urdf), held, taken, model.nv,
                                            " ".join("%s %.1e" % kv for kv in worst.items())))
    return 1 if max(worst.values()) > 1e-9 else 0


def leaves(urdf):
    """The chains of every leaf of a URDF: one leaf link per last moving joint, two joints or more."""
    full = pin.buildModelFromUrdf(urdf)
    parents = {f.parentFrame for f in full.frames}
    out = {}
    for i, f in enumerate(full.frames):
        if f.type == pin.FrameType.BODY and i not in parents and len(full.supports[f.parentJoint]) > 2:
            out.setdefault(f.parentJoint, f.name)
    return [out[k] for k in sorted(out)]


# The refusals `--accept-inertia` answers: a tensor past the triangle inequality, a massless link's inertia.
ACCEPTABLE = re.compile(r'^[^\n]*:\d+:\d+: (<inertia> of link "([^"]*)" violates the triangle inequality'
                        r'|link "([^"]*)" has zero mass but a non-zero <inertia>)')


def acceptable(stderr):
    """The links of a refusal made only of what `--accept-inertia` answers, or None."""
    lines = [l for l in stderr.strip().split("\n") if l]
    found = [ACCEPTABLE.match(l) for l in lines]
    if not lines or not all(found):
        return None
    return [m.group(2) or m.group(3) for m in found]


def every_leaf(urdfs, accept_refused=False):
    seen, worst, bad = collections.Counter(), 0.0, 0
    for urdf in urdfs:
        try:
            tips = leaves(urdf)
        except Exception:
            seen["Pinocchio cannot read the file"] += 1
            continue
        for tip in tips:
            gen = subprocess.run([TVDYN, "generate", urdf, "--tip", tip], capture_output=True, text=True)
            accept = acceptable(gen.stderr) if accept_refused and gen.returncode == 1 else None
            if accept:
                gen = subprocess.run([TVDYN, "generate", urdf, "--tip", tip]
                                     + [a for link in accept for a in ("--accept-inertia", link)],
                                     capture_output=True, text=True)
            if gen.returncode == 1 and re.match(r"^[^\n]*:\d+:\d+: ", gen.stderr):
                first = gen.stderr.split("\n")[0].split(": ", 1)[-1]
                rule = re.sub(r"\"[^\"]*\"|-?\d[\d.]*(e[-+]?\d+)?", "_", first)
                seen["refused: " + rule[:70]] += 1
                continue
            if gen.returncode != 0:
                print("BUG", urdf, tip, gen.returncode, gen.stderr[:300])
                bad += 1
                continue
            out = io.StringIO()
            try:
                with contextlib.redirect_stdout(out):
                    rc = main(urdf, [], tip, accept or ())
            except ValueError:  # buildReducedModel: "Several frames match the filter"
                seen["Pinocchio cannot reduce it"] += 1
                continue
            line = out.getvalue().strip()
            print(line)
            worst = max([worst] + [float(x) for x in line.split()[-5::2]])
            seen[("agree" if rc == 0 else "DISAGREE") + (" (inertia accepted)" if accept else "")] += 1
            bad += rc
    for k, v in sorted(seen.items(), key=lambda kv: -kv[1]):
        print("%5d %s" % (v, k))
    print("worst %.1e" % worst)
    return 1 if bad else 0


if __name__ == "__main__":
    args = sys.argv[1:]
    if args[:1] == ["--every-leaf"]:
        accept_refused = "--accept-refused-inertia" in args
        sys.exit(every_leaf([a for a in args[1:] if a != "--accept-refused-inertia"], accept_refused))
    accept = []
    while "--accept-inertia" in args[1:-1]:
        at = args.index("--accept-inertia")
        accept.append(args[at + 1])
        del args[at:at + 2]
    ends = {}
    for flag in ("--tip", "--root"):
        if flag in args[1:-1]:
            at = args.index(flag)
            ends[flag] = args[at + 1]
            del args[at:at + 2]
    tip, root = ends.get("--tip"), ends.get("--root")
    if root is not None and tip is None:
        sys.exit("--root is checked with a --tip")
    if len(args) < 1 or (len(args) < 2 and tip is None):
        sys.exit(__doc__)
    sys.exit(main(args[0], args[1:], tip, accept, root))
