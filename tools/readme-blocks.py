#!/usr/bin/env python3
"""The README's figure blocks printed by the tests of the same build, so that its figures are the
commit's: a test prints lines "README[NAME]: text", and the README holds them between
"<!-- figures:NAME -->" and "<!-- /figures -->".

usage: tools/readme-blocks.py README.md TEST_EXE...            exit 1 when a block differs
       tools/readme-blocks.py --write README.md TEST_EXE...    rewrite the blocks
Exit 77 (skipped) when a test skips because ../shared/reference is absent.
"""
import re
import subprocess
import sys

BLOCK = re.compile(r"(<!-- figures:(\w+) -->\n)(.*?)(<!-- /figures -->)", re.S)


def main(argv):
    write = len(argv) > 1 and argv[1] == "--write"
    args = argv[2:] if write else argv[1:]
    if len(args) < 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    readme, exes = args[0], args[1:]
    made = {}
    for exe in exes:
        r = subprocess.run([exe], capture_output=True, text=True)
        out = r.stdout + r.stderr
        if r.returncode != 0:
            print(out[-3000:])
            print("readme-blocks: %s failed" % exe, file=sys.stderr)
            return 1
        lines = re.findall(r"^README\[(\w+)\]: (.*)$", out, re.M)
        if not lines and re.search(r"^skipped:", out, re.M):
            print("readme-blocks: skipped, %s found no reference data" % exe)
            return 77
        for name, text in lines:
            made.setdefault(name, []).append(text)
    with open(readme, encoding="utf-8") as f:
        text = f.read()
    names = {m.group(2) for m in BLOCK.finditer(text)}
    status = 0
    for name in sorted(names - set(made)):
        print("readme-blocks: no test printed the block %s of %s" % (name, readme))
        status = 1
    new = BLOCK.sub(lambda m: m.group(1) + "\n".join(made.get(m.group(2), [m.group(3).rstrip("\n")])) + "\n"
                    + m.group(4), text)
    if new != text:
        if write:
            with open(readme, "w", encoding="utf-8") as f:
                f.write(new)
            print("readme-blocks: %s rewritten" % readme)
        else:
            for m in BLOCK.finditer(text):
                want = "\n".join(made.get(m.group(2), []))
                if m.group(3).rstrip("\n") != want:
                    print("readme-blocks: the block %s of %s is not what the tests print; it should be:\n%s"
                          % (m.group(2), readme, want))
            status = 1
    else:
        print("readme-blocks: %s holds the blocks %s as the tests print them" % (readme, ", ".join(sorted(names))))
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv))
