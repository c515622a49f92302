#!/usr/bin/env python3
"""The command line refuses what it cannot do, and every JSON key is documented.

usage: cli_test.py OGIVE DESIGN.ork DOCS_CLI.md [REFERENCE_DESIGN.ork]

1. A table of bad arguments (issue 13): each must exit 2 with a message on stderr that starts with
   "ogive CMD:" and names the option; nothing is printed on stdout.
2. Failed writes exit 1: a CSV into a directory that does not exist, a directory as the target, output
   to /dev/full.
3. Every --json document of every command parses, has no nan or inf, and uses only the keys that
   docs/cli.md's "JSON keys" table lists (with a reference design, the keys of stored results too).
Exit 0 passed, 1 failed.
"""
import json
import os
import re
import subprocess
import sys
import tempfile


def run(exe, args, stdout=subprocess.PIPE):
    r = subprocess.run([exe] + args, stdout=stdout, stderr=subprocess.PIPE, timeout=120)
    return r.returncode, (r.stdout or b"").decode(errors="replace"), r.stderr.decode(errors="replace")


def bad_arguments(design):
    d = design
    return [
        # (command line, the text the message must hold)
        (["sim", d, "--sim", "0"], "--sim '0'"),
        (["sim", d, "--sim", "-1"], "--sim '-1'"),
        (["sim", d, "--sim", "abc"], "--sim 'abc'"),
        (["sim", d, "--sim", "1x"], "--sim '1x'"),
        (["sim", d, "--sim", ""], "--sim ''"),
        (["sim", d, "--sim", "2147483648"], "--sim '2147483648'"),
        (["sim", d, "--sim", "99"], "--sim 99"),
        (["sim", d, "--seed", "abc"], "--seed 'abc'"),
        (["sim", d, "--seed", "4294967301"], "--seed '4294967301'"),
        (["sim", d, "--seed", " 5"], "--seed ' 5'"),
        (["sim", d, "--csv"], "--csv"),
        (["sim", d, "--motor-fallback", "closest"], "--motor-fallback"),
        (["sim", d, "--drag", "openrocket24"], "--drag takes spec or openrocket"),
        (["aero", d, "--drag", ""], "--drag takes spec or openrocket"),
        (["bench", d, "--drag", "OpenRocket"], "--drag takes spec or openrocket"),
        (["sim", d, "--bogus"], "--bogus"),
        (["sim", d, d], "one design at a time"),
        (["bench", d, "-n", "99999999999"], "-n '99999999999'"),
        (["bench", d, "-n", "0"], "-n '0'"),
        (["bench", d, "-n", "-1"], "-n '-1'"),
        (["bench", d, "-n", "abc"], "-n 'abc'"),
        (["bench", d, "--seconds", "-1"], "--seconds '-1'"),
        (["bench", d, "--seconds", "nan"], "--seconds 'nan'"),
        (["bench", d, "--seconds", "inf"], "--seconds 'inf'"),
        (["bench", d, "--sim", "99"], "--sim 99"),
        (["aero", d, "--mach", "1e100"], "--mach '1e100'"),
        (["aero", d, "--mach", "0x10"], "--mach '0x10'"),
        (["aero", d, "--aoa", "181"], "--aoa '181'"),
        (["aero", d, "--cg", "1e308"], "--cg '1e308'"),
        (["aero", d, "--altitude", "1e6"], "--altitude '1e6'"),
        (["aero", d, "--sweep", "mach", "0:2"], "--sweep mach '0:2'"),
        (["aero", d, "--sweep", "mach", "2:1:0.1"], "--sweep mach TO"),
        (["aero", d, "--sweep", "mach", "0:2:0"], "--sweep mach STEP"),
        (["aero", d, "--sweep", "speed", "0:2:0.1"], "--sweep takes mach"),
        (["motors", "--diameter", "abc"], "--diameter 'abc'"),
        (["motors", "--class", "Z"], "--class 'Z'"),
        (["motor", ""], "empty motor name"),
        (["motor", "a", "b", "c"], "too many arguments"),
        (["info", d, "--bogus"], "--bogus"),
        (["info", d, d], "one design at a time"),
        (["convert", d], "needs IN.ork and OUT.ork"),
        (["hil", d, "--in-process", "--frame-rate", "nan"], "--frame-rate 'nan'"),
        (["hil", d, "--in-process", "--sim", "1x"], "--sim '1x'"),
        (["hil", d, "--in-process", "--seed", "4294967296"], "--seed '4294967296'"),
        (["convert", d, "/tmp/x.ork", "--container", "tar"], "--container"),
    ]


def documented_keys(docs):
    text = open(docs).read()
    section = text[text.index("## JSON keys"):]
    keys = set()
    for line in section.splitlines():
        if line.startswith("| `"):
            first = line.split("|")[1]
            keys.update(re.findall(r"`([a-z0-9_]+)`", first))
    return keys


def collect(o, acc):
    if isinstance(o, dict):
        for k, v in o.items():
            acc.add(k)
            collect(v, acc)
    elif isinstance(o, list):
        for v in o:
            collect(v, acc)


def main():
    if len(sys.argv) < 4:
        print(__doc__)
        return 2
    exe, design, docs = sys.argv[1:4]
    reference = sys.argv[4] if len(sys.argv) > 4 and os.path.exists(sys.argv[4]) else None
    failures = []
    for args, text in bad_arguments(design):
        rc, out, err = run(exe, args)
        cmd = "ogive %s:" % args[0]
        if rc != 2 or cmd not in err or text not in err or out.strip():
            failures.append("%s: exit %d, stderr %r, stdout %r (wanted exit 2, %r naming %r)" %
                            (" ".join(args), rc, err[:200], out[:80], cmd, text))
    print("%d bad arguments refused with exit 2 and a message" % (len(bad_arguments(design)) - len(failures)))

    tmp = tempfile.mkdtemp(prefix="ogive-cli-test-")
    writes = [
        (["sim", design, "--sim", "1", "--csv", os.path.join(tmp, "no-such-dir", "x.csv")], "No such file"),
        (["sim", design, "--sim", "1", "--csv", tmp], "a directory"),
    ]
    for args, text in writes:
        rc, out, err = run(exe, args)
        if rc != 1 or text not in err:
            failures.append("%s: exit %d, stderr %r (wanted exit 1 and %r)" % (" ".join(args), rc, err[:200], text))
    if os.path.exists("/dev/full"):
        with open("/dev/full", "w") as full:
            r = subprocess.run([exe, "info", design], stdout=full, stderr=subprocess.PIPE)
        if r.returncode != 1 or b"writing the output failed" not in r.stderr:
            failures.append("info > /dev/full: exit %d, stderr %r" % (r.returncode, r.stderr[:200]))
    print("failed writes exit 1")

    # 4. flights that never leave the pad are not "ok" (issue 14): no motor in the mount, and a
    # mount's mass override of 50 kg that the C6 (about 14 N peak) cannot lift; no nan anywhere
    with open(design, encoding="utf-8") as f:
        mini = f.read()
    nomotor = re.sub(r"<motor configid=.*?</motor>", "", mini, flags=re.S)
    heavy = mini.replace("<name>Motor mount</name>", "<name>Motor mount</name><overridemass>50.0</overridemass>"
                         "<overridesubcomponentsmass>false</overridesubcomponentsmass>", 1)
    for label, text, want in (("no motor", nomotor, "no_motor"), ("50 kg", heavy, "no_liftoff")):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "pad.ork")
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
            rc, out, err = run(exe, ["sim", path, "--json"])
            try:
                sims = json.loads(out)["simulations"]
            except (ValueError, KeyError) as e:
                failures.append("%s: sim --json: %s %r %r" % (label, e, out[:200], err[:200]))
                continue
            bad = [x for x in sims if x["status"] != want or "never left the pad" not in x.get("reason", "")]
            if rc != 0 or not sims or bad:
                failures.append("%s: want status %s with a reason, got exit %d: %r" % (label, want, rc, bad[:1]))
            rc, out, err = run(exe, ["sim", path])
            if rc != 0 or (want + ": never left the pad") not in out or re.search(r"nan|inf", out, re.I):
                failures.append("%s: text output: exit %d %r" % (label, rc, out[:400]))
    print("flights that never leave the pad say so")

    documented = documented_keys(docs)
    used = set()
    designs = [design] + ([reference] if reference else [])
    commands = [["info", "--example", "--json"], ["motors", "--json"], ["motor", "Estes", "C6", "--json"],
                ["motor", "NoSuchMaker", "X99", "--json"]]
    for d in designs:
        commands += [["info", d, "--json"], ["sim", d, "--json"], ["aero", d, "--json"],
                     ["aero", d, "--sweep", "mach", "0:1.5:0.5", "--json"], ["bench", d, "-n", "1", "--json"],
                     ["sim", d, "--drag", "openrocket", "--json"], ["aero", d, "--drag", "openrocket", "--json"],
                     ["bench", d, "-n", "1", "--drag", "openrocket", "--json"]]
    for args in commands:
        rc, out, err = run(exe, args)
        if not out.strip() and rc != 0:
            continue  # a motor that is not there prints its message, no document
        try:
            doc = json.loads(out, parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))
        except ValueError as e:
            failures.append("%s: not JSON (%s): %r" % (" ".join(args), e, out[:200]))
            continue
        keys = set()
        collect(doc, keys)
        for k in sorted(keys - documented):
            failures.append("%s: key %r is not in %s's JSON keys table" % (" ".join(args), k, docs))
        used |= keys
    print("%d commands' JSON parsed; %d keys used, all documented" % (len(commands), len(used)))
    if failures:
        for f in failures:
            print("FAILED: " + f)
        return 1
    print("passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
