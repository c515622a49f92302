#!/usr/bin/env python3
"""The documents' figure blocks, printed by the tests and measuring scripts of the same commit, so
that the README and the docs carry the figures of the commit they sit in. A source prints lines
"README[NAME]: text"; a document holds them between "<!-- figures:NAME -->" and "<!-- /figures -->".

usage: tools/readme-blocks.py [--write] [--within FRACTION] DOC.md... SOURCE...
  SOURCE: a test executable (run, its output read) or a text file of such lines (tools/mcu-figures.py's)
Each block a source prints is checked in every document that holds it (exit 1 when one differs, or
when no document holds it); blocks no source printed are left to the other checks. --write rewrites
them instead. --within F lets each number of a block differ from the measured one by the fraction F
(the rest of the text must be the same): for host instruction counts, which a machine's libm (its
CPU's variants of log, exp ...) moves a little. Exit 77 (skipped) when a test skips because
../shared/reference is absent.
"""
import os
import re
import subprocess
import sys

BLOCK = re.compile(r"(<!-- figures:(\w+) -->\n)(.*?)(<!-- /figures -->)", re.S)
NUMBER = re.compile(r"[0-9][0-9,]*(?:\.[0-9]+)?")


def same(have, want, within):
    """The block's text against the measured one: equal, or each number within the fraction."""
    if have == want:
        return True
    if not within:
        return False
    if NUMBER.sub("#", have) != NUMBER.sub("#", want):
        return False
    for a, b in zip(NUMBER.findall(have), NUMBER.findall(want)):
        x, y = float(a.replace(",", "")), float(b.replace(",", ""))
        if abs(x - y) > within * max(abs(x), abs(y)):
            return False
    return True


def lines_of(source):
    """The source's output; None when it skipped."""
    if os.access(source, os.X_OK) and not source.endswith((".txt", ".md")):
        r = subprocess.run([source], capture_output=True, text=True)
        out = r.stdout + r.stderr
        if r.returncode != 0:
            print(out[-3000:])
            raise SystemExit("readme-blocks: %s failed" % source)
    else:
        with open(source, encoding="utf-8") as f:
            out = f.read()
    found = re.findall(r"^README\[(\w+)\]: ?(.*)$", out, re.M)
    if not found and re.search(r"^skipped:", out, re.M):
        return None
    return found


def main(argv):
    args = argv[1:]
    write = bool(args) and args[0] == "--write"
    if write:
        args = args[1:]
    within = 0.0
    if len(args) > 1 and args[0] == "--within":
        within = float(args[1])
        args = args[2:]
    docs = [a for a in args if a.endswith(".md")]
    sources = [a for a in args if not a.endswith(".md")]
    if not docs or not sources:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    made = {}
    for source in sources:
        found = lines_of(source)
        if found is None:
            print("readme-blocks: skipped, %s found no reference data" % source)
            return 77
        for name, text in found:
            made.setdefault(name, []).append(text)
    status = 0
    held = set()
    for doc in docs:
        with open(doc, encoding="utf-8") as f:
            text = f.read()
        for m in BLOCK.finditer(text):
            name = m.group(2)
            if name not in made:
                continue
            held.add(name)
            want = "\n".join(made[name])
            if not same(m.group(3).rstrip("\n"), want, within) and not write:
                print("readme-blocks: the block %s of %s is not what was measured; it should be:\n%s\n(it has:)\n%s"
                      % (name, doc, want, m.group(3)))
                status = 1
        if write:
            new = BLOCK.sub(lambda m: m.group(1) + "\n".join(made.get(m.group(2), [m.group(3).rstrip("\n")])) + "\n"
                            + m.group(4), text)
            if new != text:
                with open(doc, "w", encoding="utf-8") as f:
                    f.write(new)
                print("readme-blocks: %s rewritten" % doc)
    for name in sorted(set(made) - held):
        print("readme-blocks: no document holds the block %s" % name)
        status = 1
    if status == 0 and not write:
        print("readme-blocks: %s hold the blocks %s as measured" % (", ".join(docs), ", ".join(sorted(held))))
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv))
