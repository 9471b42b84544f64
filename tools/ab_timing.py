#!/usr/bin/env python3
"""Two builds of `anchor_timing` against each other, alternated in one run: what a change did to each cell.

On the 2-vCPU VM of BENCHMARKS.md two things move a cell that the change did not (section 1, twenty-seventh
and twenty-eighth sessions): the VM's other tenants, and where each binary's code sits in physical memory
(the same file ran a function 2.5x slower than a copy of it). So each round runs both binaries, in
alternating order, each from its pages dropped from the page cache first (posix_fadvise DONTNEED: the
kernel reads the code into other pages). Rounds thus sample placements; the report gives, per arm and term,
the new build's time over the old one's by the medians over rounds and by the fastest batches of the run
(what the tenants leave alone). Read a moved cell together with `tools/same_machine_code.py`: where the
machine code is the same, it is not the change.

A third thing moves a cell: where the linker put each function (the same machine code of the Gen3's
`control_step` ran 1.13x slower in one build than in another, twelve rounds from fresh pages, twenty-ninth
session). So each side may be several links of one build, its sections in other orders
(`tools/link_layouts.sh`): give them comma-separated, and round k runs the k-th of each side (cycling).

usage: tools/ab_timing.py OLD_BIN[,OLD_BIN2,...] NEW_BIN[,NEW_BIN2,...] [--rounds N] [--calls N]
                          [--robots a,b,...] [--raw FILE]
  e.g. OLD_BIN a copy of target/anchor-native/release/anchor_timing built at the revision before
"""

import argparse
import collections
import os
import re
import statistics
import subprocess
import sys

ROBOTS = "nsk,ur5,panda,kinova,z1,ur10,iiwa14,gen3,gen3_snapped,jaco7,gen3_lite,xarm7"
TERMS = ["M", "C", "g", "Y", "M+C+F+g+Y", "step_one_pass"]
RESULT = re.compile(r"(\w[\w+]*)=(\S+)")


def fresh_pages(path):
    """Drops the file's pages from the page cache, so that the next run reads it into other pages."""
    fd = os.open(path, os.O_RDONLY)
    try:
        os.posix_fadvise(fd, 0, 0, os.POSIX_FADV_DONTNEED)
    finally:
        os.close(fd)


def run(binary, robot, calls):
    """The RESULT lines of one run of `binary` on `robot`, pinned to CPU 0 where taskset exists."""
    fresh_pages(binary)
    command = [binary, "--robot", robot, "--calls", str(calls)]
    if subprocess.run(["which", "taskset"], capture_output=True).returncode == 0:
        command = ["taskset", "-c", "0"] + command
    out = subprocess.run(command, capture_output=True, text=True, check=True).stdout
    return [dict(RESULT.findall(line)) for line in out.splitlines() if line.startswith("RESULT ")]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--calls", type=int, default=50000)
    parser.add_argument("--robots", default=ROBOTS)
    parser.add_argument("--raw", help="also write every RESULT line here")
    args = parser.parse_args()
    olds, news = args.old.split(","), args.new.split(",")
    for path in olds + news:
        if not os.access(path, os.X_OK):
            sys.exit(f"ab_timing: {path} is not an executable file")
    robots = args.robots.split(",")
    median = collections.defaultdict(list)
    fastest = collections.defaultdict(lambda: float("inf"))
    raw = open(args.raw, "w") if args.raw else None
    for round_ in range(1, args.rounds + 1):
        for robot in robots:
            sides = [("old", olds[(round_ - 1) % len(olds)]), ("new", news[(round_ - 1) % len(news)])]
            for side, binary in sides if round_ % 2 else sides[::-1]:
                for r in run(binary, robot, args.calls):
                    key = (side, robot, r["fn"])
                    median[key].append(float(r["median_ns"]))
                    fastest[key] = min(fastest[key], float(r["min_ns"]))
                    if raw:
                        raw.write(f"side={side} round={round_} " + " ".join(f"{k}={v}" for k, v in r.items()) + "\n")
    layouts = f", {len(olds)} and {len(news)} layouts" if len(olds) + len(news) > 2 else ""
    print(f"new / old, {args.rounds} rounds alternated{layouts}, each run from fresh pages: medians over rounds; fastest batches")
    print("| arm | " + " | ".join(TERMS) + " | M+C+g+Y |")
    print("|---|" + "---|" * (len(TERMS) + 1))
    for robot in robots:
        cells = []
        for term in TERMS + ["sum"]:
            fns = ["M", "C", "g", "Y"] if term == "sum" else [term]
            if any(("old", robot, f) not in median for f in fns):
                cells.append("–")
                continue
            med = [sum(statistics.median(median[(s, robot, f)]) for f in fns) for s in ("old", "new")]
            low = [sum(fastest[(s, robot, f)] for f in fns) for s in ("old", "new")]
            cells.append(f"{med[1] / med[0]:.2f}; {low[1] / low[0]:.2f}")
        print(f"| {robot} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
