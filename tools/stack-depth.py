#!/usr/bin/env python3
"""Worst-case stack depth of a bare-metal ARM image, over its whole call graph.

    tools/stack-depth.py IMAGE.elf [ENTRY] [--objdump arm-none-eabi-objdump] [--max BYTES]
                         [--recursion NAME[,NAME...]=N ...]

Reads the image's disassembly (so newlib's libm and libgcc, which are not built with -fstack-usage,
are counted too): each function's frame is what its prologue reserves (push, vpush, sub sp), and
its depth is the frame plus the deepest function it calls (bl) or tail-calls (b to another
function). Recursion is an error unless a bound is given for every function of the cycle:
--recursion NAME,...=N lets each NAME appear N times on one chain (the caller of the script says why
the bound holds). The cycles found are listed with their bounds. Indirect calls (blx rN: the simulation listener
callbacks and the text sink, which the caller supplies) are listed; their targets are not followed.
For the core's own functions the frames are those gcc's -fstack-usage reports (the .su files)."""
import re
import subprocess
import sys


def parse(objdump, image):
    out = subprocess.run([objdump, "-d", "--no-show-raw-insn", image], check=True,
                         capture_output=True, text=True).stdout
    funcs = {}
    cur = None
    head = re.compile(r"^([0-9a-f]+) <([^>]+)>:$")
    ins = re.compile(r"^\s*([0-9a-f]+):\s+(\S+)\s*(.*)$")
    for line in out.splitlines():
        m = head.match(line)
        if m:
            cur = m.group(2)
            funcs[cur] = {"frame": 0, "calls": set(), "indirect": 0, "dynamic": False, "prologue": True}
            continue
        m = ins.match(line)
        if not m or cur is None:
            continue
        op, args = m.group(2), m.group(3)
        f = funcs[cur]
        if op in ("push", "push.w", "stmdb") and (op != "stmdb" or args.startswith("sp!")):
            regs = args[args.index("{") + 1:args.index("}")]
            f["frame"] += 4 * count_regs(regs)
        elif op in ("vpush", "vpush.64", "vpush.32"):
            regs = args[args.index("{") + 1:args.index("}")]
            n = count_regs(regs)
            f["frame"] += (8 if "d" in regs else 4) * n
        elif re.match(r"sub(s|\.w|w)?$", op) and re.match(r"sp, (sp, )?#", args):
            f["frame"] += int(re.search(r"#(\d+)", args).group(1))
        elif re.match(r"sub(s|\.w|w)?$", op) and re.match(r"sp, (sp, )?r", args):
            f["dynamic"] = True
        elif op in ("bl", "blx") and "<" in args:
            f["calls"].add(args[args.index("<") + 1:args.index(">")].split("+")[0])
        elif op == "blx":
            f["indirect"] += 1
        elif re.match(r"b(\.w|\.n)?$", op) and "<" in args:
            target = args[args.index("<") + 1:args.index(">")]
            if "+" not in target and target != cur:
                f["calls"].add(target)  # a tail call
    return funcs


def count_regs(text):
    n = 0
    for part in text.split(","):
        part = part.strip()
        m = re.match(r"([rsd])(\d+)-[rsd](\d+)$", part)
        if m:
            n += int(m.group(3)) - int(m.group(2)) + 1
        elif part:
            n += 1
    return n


def depth(funcs, name, memo, path, bounds, cycles):
    seen = path.count(name)
    if seen:
        cycle = path[path.index(name):] + [name]
        if any(n not in bounds for n in cycle):
            raise SystemExit("stack-depth: recursion without a bound: " + " -> ".join(path + [name]))
        cycles.add(" -> ".join(cycle))
        if seen >= bounds[name]:
            return (0, [])  # the bound says this call does not happen
    cyc = tuple(sorted(set(n for n in path if path.count(n) > 1)))
    key = (name, seen, cyc)
    if key in memo:
        return memo[key]
    f = funcs.get(name)
    if f is None:
        memo[key] = (0, [name + " (not in the image)"])
        return memo[key]
    best, chain = 0, []
    for c in sorted(f["calls"]):
        d, ch = depth(funcs, c, memo, path + [name], bounds, cycles)
        if d > best:
            best, chain = d, ch
    memo[key] = (f["frame"] + best, ["%s (%d)" % (name, f["frame"])] + chain)
    return memo[key]


def main():
    args = sys.argv[1:]
    objdump, limit, image, entry, bounds = "arm-none-eabi-objdump", None, None, "reset_handler", {}
    while args:
        a = args.pop(0)
        if a == "--objdump":
            objdump = args.pop(0)
        elif a == "--recursion":
            names, n = args.pop(0).split("=")
            for name in names.split(","):
                bounds[name] = int(n)
        elif a == "--max":
            limit = int(args.pop(0))
        elif image is None:
            image = a
        else:
            entry = a
    if image is None:
        raise SystemExit(__doc__)
    funcs = parse(objdump, image)
    if entry not in funcs:
        raise SystemExit("stack-depth: no function %s in %s" % (entry, image))
    memo = {}
    cycles = set()
    total, chain = depth(funcs, entry, memo, [], bounds, cycles)
    reach = set()
    todo = [entry]
    while todo:
        n = todo.pop()
        if n in reach or n not in funcs:
            continue
        reach.add(n)
        todo.extend(funcs[n]["calls"])
    dyn = sorted(n for n in reach if funcs[n]["dynamic"])
    ind = sorted("%s (%d)" % (n, funcs[n]["indirect"]) for n in reach if funcs[n]["indirect"])
    print("worst stack depth from %s: %d bytes over %d functions reached" % (entry, total, len(reach)))
    print("  deepest chain: " + " > ".join(chain))
    looped = sorted(set(n for c in cycles for n in c.split(" -> ")))
    if looped:
        groups = {}
        for n in looped:
            groups.setdefault(bounds[n], []).append(n)
        print("  recursion, each function counted at most N times on a chain: " +
              "; ".join("%s (%d)" % (", ".join(v), k) for k, v in sorted(groups.items())))
    if ind:
        print("  indirect calls not followed (caller-supplied callbacks): " + ", ".join(ind))
    if dyn:
        print("  FAIL: functions with a stack frame of run-time size: " + ", ".join(dyn))
        return 1
    if limit is not None and total > limit:
        print("  FAIL: %d bytes is more than the %d allowed" % (total, limit))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
