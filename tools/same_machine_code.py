#!/usr/bin/env python3
"""Which functions of two builds differ in their machine code, addresses aside.

A timing that moves between two builds means something about a change only where the function's machine code
changed: the same instructions at another address have run up to 3x slower or faster on the AMD EPYC host
(BENCHMARKS.md section 1, twenty-seventh session). This disassembles both binaries (objdump), normalises what
moves with the layout (addresses, RIP-relative offsets, jump and call targets, symbol hashes) and compares the
functions' instructions. It prints how many functions each binary has, how many differ, and the differing
ones of the second binary with their instruction counts, the longest first.

usage: tools/same_machine_code.py BEFORE_BIN AFTER_BIN [--min-instructions N]
  e.g. two builds of anchor_timing: target/anchor-native/release/anchor_timing of each revision
"""

import argparse
import collections
import hashlib
import re
import signal
import subprocess
import sys

FUNCTION = re.compile(r"^[0-9a-f]+ <(.*)>:$")


def normalised(instruction):
    """The instruction with what the layout moves replaced by placeholders."""
    instruction = re.sub(r"#.*", "", instruction)
    instruction = re.sub(r"rip\+0x[0-9a-f]+", "rip+X", instruction)
    instruction = re.sub(r"\b[0-9a-f]{4,} <[^>]*>", "TARGET", instruction)
    instruction = re.sub(r"^(j\w+|call)\s+[0-9a-f]+\b", r"\1 TARGET", instruction.strip())
    return instruction


def functions(path):
    """{hash of the normalised instructions: (name, instruction count)} and the count of each hash."""
    try:
        out = subprocess.run(
            ["objdump", "-d", "--no-show-raw-insn", "-M", "intel", "-C", path],
            capture_output=True, text=True, check=True,
        ).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        sys.exit(f"same_machine_code: cannot disassemble {path}: {e}")
    names, counts = {}, collections.Counter()
    name, body = None, []

    def close():
        if name is not None:
            h = hashlib.sha1("\n".join(body).encode()).hexdigest()
            counts[h] += 1
            names.setdefault(h, (re.sub(r"::h[0-9a-f]{16}$", "", name), len(body)))

    for line in out.split("\n"):
        m = FUNCTION.match(line)
        if m:
            close()
            name, body = m.group(1), []
        elif name is not None and "\t" in line:
            body.append(normalised(line.split("\t", 1)[1]))
    close()
    return names, counts


def main():
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # piped into `head`: stop quietly
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("before")
    p.add_argument("after")
    p.add_argument("--min-instructions", type=int, default=0,
                   help="list only the differing functions at least this long")
    a = p.parse_args()
    before_names, before = functions(a.before)
    after_names, after = functions(a.after)
    gone, new = before - after, after - before
    print(f"functions: {sum(before.values())} before, {sum(after.values())} after; "
          f"differing: {sum(gone.values())} before, {sum(new.values())} after")
    rows = sorted((after_names[h] for h in new), key=lambda r: (-r[1], r[0]))
    for name, count in rows:
        if count >= a.min_instructions:
            print(f"  {count:6d}  {name}")


if __name__ == "__main__":
    main()
