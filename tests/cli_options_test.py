#!/usr/bin/env python3
"""Every option of every command: the parser, the help and docs/cli.md say the same.

usage: cli_options_test.py OGIVE DOCS_CLI.md TOOLS_DIR

1. `ogive --help` lists the commands; `ogive CMD --help` of each lists its options (exit 0, on stdout).
2. The parser takes every option the help lists: given with a value where the help shows one, it is
   never an "unknown option" nor an option that "needs a value" (a bad value is a usage error of its
   own); an option no help lists is unknown (exit 2). No command parses its options otherwise than
   through its table (no getopt or struct option of its own in tools/cmd_*.c), so what the parser
   accepts is what the table holds, and the help is printed from that table.
3. docs/cli.md's section of each command (`## ogive CMD ...`) names each of its options, and names no
   option (`--x` in backquotes or in the heading) that the command does not have.
Exit 0 passed, 1 failed.
"""
import glob
import os
import re
import subprocess
import sys


def run(exe, args):
    r = subprocess.run([exe] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=60,
                       stdin=subprocess.DEVNULL)
    return r.returncode, r.stdout.decode(errors="replace"), r.stderr.decode(errors="replace")


def commands(exe):
    code, out, _ = run(exe, ["--help"])
    assert code == 0, "ogive --help exits %d" % code
    names = []
    for line in out.splitlines():
        m = re.match(r"^  ([a-z]+(?: [a-z]+)?)(?=\s|$)", line)
        if m:
            names.append(m.group(1))
    return names


def options(exe, cmd):
    """{long name: takes a value} and {short letter: long name} of `ogive CMD --help`."""
    code, out, err = run(exe, cmd.split() + ["--help"])
    if code != 0 or not out.startswith("usage: ogive " + cmd):
        return None, None
    longs, shorts = {}, {}
    for line in out.splitlines():
        # an option's row: "  -n, --flights FLIGHTS  ..." or "      --sim N  ..." (a description's
        # line is indented by two columns only)
        m = re.match(r"^  (?:-([a-zA-Z]), |    )--([a-z0-9-]+)(?: (\S+))?", line)
        if m and m.group(2) != "help":
            longs[m.group(2)] = m.group(3) is not None
            if m.group(1):
                shorts[m.group(1)] = m.group(2)
    return longs, shorts


def doc_sections(path):
    text = open(path, encoding="utf-8").read()
    sections = {}
    for m in re.finditer(r"^## ogive ([a-z]+(?: add)?)(.*?)(?=^## |\Z)", text, re.M | re.S):
        sections[m.group(1)] = m.group(2)
    return sections


def main():
    exe, docs, tools = sys.argv[1], sys.argv[2], sys.argv[3]
    failures = []
    names = commands(exe)
    if len(names) < 9:
        failures.append("ogive --help lists %d commands: %s" % (len(names), names))
    sections = doc_sections(docs)
    for src in sorted(glob.glob(os.path.join(tools, "cmd_*.c"))):
        body = open(src, encoding="utf-8").read()
        if re.search(r"\bgetopt(_long)?\s*\(|struct option\b", body):
            failures.append("%s parses options of its own (getopt): use its og_option table" % src)
    checked = 0
    for cmd in names:
        longs, shorts = options(exe, cmd)
        if longs is None:
            failures.append("ogive %s --help does not print its usage on stdout with exit 0" % cmd)
            continue
        for name, takes in sorted(longs.items()):
            args = cmd.split() + ["--" + name] + (["x"] if takes else [])
            code, out, err = run(exe, args)
            if "unknown option" in err or "needs a value" in err:
                failures.append("ogive %s: the help lists --%s, the parser refuses it: %s" % (cmd, name, err.strip()))
            checked += 1
        for letter, name in sorted(shorts.items()):
            code, out, err = run(exe, cmd.split() + ["-" + letter, "x"])
            if "unknown option" in err:
                failures.append("ogive %s: the help lists -%s, the parser refuses it" % (cmd, letter))
        code, out, err = run(exe, cmd.split() + ["--no-such-option-here"])
        if code != 2 or "unknown option '--no-such-option-here'" not in err:
            failures.append("ogive %s takes --no-such-option-here (exit %d)" % (cmd, code))
        section = sections.get(cmd)
        if section is None:
            failures.append("docs/cli.md has no section '## ogive %s'" % cmd)
            continue
        for name in longs:
            if not re.search(r"--%s(?![a-z0-9-])" % re.escape(name), section):
                failures.append("docs/cli.md's section of ogive %s does not name --%s" % (cmd, name))
        heading = section.split("\n", 1)[0]
        named = set(re.findall(r"`[^`]*?--([a-z0-9-]+)[^`]*`", section)) | set(re.findall(r"--([a-z0-9-]+)", heading))
        for name in sorted(named - set(longs) - {"help"}):
            failures.append("docs/cli.md's section of ogive %s names --%s, which it does not take" % (cmd, name))
    for f in failures:
        print("FAIL:", f)
    print("%d commands, %d options: parser, help and docs/cli.md %s" %
          (len(names), checked, "agree" if not failures else "disagree"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
