#!/usr/bin/env python3
"""The CLI fed options and states at random, on URDFs it was never tuned on (docs/outside_checks.md).

After `cargo build --release -p tvdyn-cli`:

  python3 tools/cli_fuzz.py generate [--seed K] [--runs N] DIR ...
  python3 tools/cli_fuzz.py eval [--seed K] [--runs N] ROBOT.urdf ...

`generate`: a URDF drawn from the DIRs' files and `--tip`, `--root`, `--lock` (with or without a coordinate,
finite or not, or text), `--accept-inertia` and `--snap-angles` drawn from its own names and from values a
slip makes. `eval`: a states file for a robot drawn from the arguments, with vectors of the right length
or not, NaN, 1e400, strings and nulls in them, links that are and are not in the file, unknown fields,
gravity of every shape, truncated JSON. Every run must end with status 0, 1 with a message, or clap's 2,
and never with a panic, a signal or a timeout; a status 0 of `eval` must print JSON. Prints each failing
command and a summary; exits 1 on any.
"""
import argparse
import glob
import json
import os
import random
import re
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TVDYN = os.path.join(REPO, "target", "release", "tvdyn")
SLIPS = ["0", "-0", "1", "-1", "0.3", "1e300", "-1e300", "nan", "inf", "-inf", "1e-320", "abc", "", "100"]
WEIRD = [float("nan"), 1e308, -1e308, 0.0, -0.0, 1e-320, None, "x", [], {}, True, 1e400]


def names(text, tag):
    return re.findall(r'<%s\s[^>]*name\s*=\s*"([^"]*)"' % tag, text)


def run(cmd):
    """The status, stderr and stdout of `cmd`, or a failure's description."""
    try:
        p = subprocess.run(cmd, capture_output=True, timeout=120)
    except subprocess.TimeoutExpired:
        return "timeout", "", ""
    return p.returncode, p.stderr.decode(errors="replace"), p.stdout.decode(errors="replace")


def bad(status, err):
    return status not in (0, 1, 2) or "panicked" in err or (status != 0 and not err.strip())


def generate_args(rng, text):
    links, joints = names(text, "link"), names(text, "joint")
    args = []
    if rng.random() < 0.7:
        args += ["--tip", rng.choice(links + ["nope"])]
    if rng.random() < 0.4:
        args += ["--root", rng.choice(links + ["nope"])]
    for _ in range(rng.choice([0, 0, 1, 2, 3]) if joints else 0):
        j = rng.choice(joints)
        args += ["--lock", j if rng.random() < 0.5 else j + "=" + rng.choice(SLIPS)]
    for _ in range(rng.choice([0, 0, 1, 2])):
        args += ["--accept-inertia", rng.choice(links)]
    if rng.random() < 0.2:
        args += ["--snap-angles", rng.choice(["1e-4", "0", "1e-12", "0.01", "nan", "-1", "1e-3"])]
    return args


def fuzz_generate(rng, runs, dirs):
    files = sorted(f for d in dirs for f in glob.glob(os.path.join(d, "*.urdf")))
    failures = 0
    for _ in range(runs):
        path = rng.choice(files)
        text = open(path, errors="replace").read()
        if not names(text, "link"):
            continue
        cmd = [TVDYN, "generate", path] + generate_args(rng, text)
        status, err, _ = run(cmd)
        if bad(status, err):
            failures += 1
            print("BAD", status, " ".join(cmd), err[-300:], flush=True)
    return failures


def vector(rng, n):
    r = rng.random()
    if r < 0.7:
        return [rng.uniform(-3, 3) for _ in range(n)]
    if r < 0.8:
        return [rng.uniform(-3, 3) for _ in range(max(0, n + rng.choice([-1, 1, 5])))]
    if r < 0.95 and n > 0:
        v = [rng.uniform(-3, 3) for _ in range(n)]
        v[rng.randrange(n)] = rng.choice(WEIRD)
        return v
    return rng.choice(WEIRD)


def states_text(rng, n, links):
    states = []
    for _ in range(rng.choice([0, 1, 2, 3])):
        s = {"q": vector(rng, n), "qd": vector(rng, n)}
        for key in ["v", "a", "tau"]:
            if rng.random() < 0.4:
                s[key] = vector(rng, n)
        if rng.random() < 0.4:
            values = {}
            for key, size in [("mass", 1), ("inertia", 6), ("mass_rate", 1), ("inertia_rate", 6)]:
                if rng.random() < 0.5:
                    values[key] = vector(rng, size) if size > 1 else rng.choice([rng.uniform(-1, 2)] + WEIRD)
            if rng.random() < 0.1:
                values["massx"] = 1
            s["links"] = {rng.choice(links + ["nope"]): values}
        if rng.random() < 0.05:
            s["extra"] = 1
        states.append(s)
    doc = {"states": states}
    if rng.random() < 0.4:
        doc["gravity"] = rng.choice([[0, 0, -9.81], [0, 0], [1e5, 0, 0], None, [float("nan"), 0, 0], "g"])
    text = json.dumps(doc, allow_nan=True)
    return text[: rng.randrange(len(text) + 1)] if rng.random() < 0.1 else text


def fuzz_eval(rng, runs, robots):
    sizes = {}
    for path in robots:
        text = open(path, errors="replace").read()
        moving = re.findall(r'<joint\s[^>]*type\s*=\s*"(?:revolute|continuous|prismatic)"', text)
        sizes[path] = (len(moving), names(text, "link"))
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        states = os.path.join(tmp, "states.json")
        for _ in range(runs):
            path = rng.choice(robots)
            n, links = sizes[path]
            n = n if rng.random() < 0.8 else rng.choice([1, 2, 3, 4])
            open(states, "w").write(states_text(rng, n, links))
            status, err, out = run([TVDYN, "eval", path, states])
            if bad(status, err):
                failures += 1
                print("BAD", status, path, open(states).read()[:300], err[-300:], flush=True)
            elif status == 0:
                try:
                    json.loads(out)
                except ValueError as e:
                    failures += 1
                    print("BAD JSON", path, e, flush=True)
    return failures


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("command", choices=["generate", "eval"])
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--runs", type=int, default=300)
    parser.add_argument("paths", nargs="+")
    a = parser.parse_args()
    rng = random.Random(a.seed)
    fuzz = fuzz_generate if a.command == "generate" else fuzz_eval
    failures = fuzz(rng, a.runs, a.paths)
    print(f"{a.command}: {a.runs} runs, {failures} failures")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
