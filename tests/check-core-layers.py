#!/usr/bin/env python3
"""The core's modules form layers: no module uses (calls or reads) a symbol of a module that uses it,
directly or round a longer loop. Reads the objects of the core's static library with nm, prints the
modules bottom first, and fails naming the loop when there is one.
    usage: check-core-layers.py path/to/libogive-core.a [nm]"""
import collections
import subprocess
import sys


def symbols(lib, nm, *flags):
    out = subprocess.run([nm, "-A", *flags, lib], check=True, capture_output=True, text=True).stdout
    for line in out.splitlines():
        parts = line.split()
        member = parts[0].split(":")[1] if parts[0].count(":") >= 2 else parts[0].split(":")[0]
        yield member.replace(".c.o", "").replace(".o", ""), parts[-1]


def main():
    lib = sys.argv[1]
    nm = sys.argv[2] if len(sys.argv) > 2 else "nm"
    owner = {}
    for module, sym in symbols(lib, nm, "--defined-only", "--extern-only"):
        owner[sym] = module
    uses = collections.defaultdict(set)
    modules = set(owner.values())
    for module, sym in symbols(lib, nm, "--undefined-only"):
        modules.add(module)
        if sym in owner and owner[sym] != module:
            uses[module].add(owner[sym])
    order, state = [], {}

    def visit(m, path):
        if state.get(m) == "done":
            return None
        if state.get(m) == "open":
            return path[path.index(m):] + [m]
        state[m] = "open"
        for n in sorted(uses[m]):
            loop = visit(n, path + [m])
            if loop:
                return loop
        state[m] = "done"
        order.append(m)
        return None

    for m in sorted(modules):
        loop = visit(m, [])
        if loop:
            print("FAIL: the core's modules use each other round a loop: " + " -> ".join(loop))
            return 1
    print("core modules, each using only those before it: " + " ".join(order))
    return 0


if __name__ == "__main__":
    sys.exit(main())
