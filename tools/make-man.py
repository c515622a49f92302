#!/usr/bin/env python3
"""The man pages of the command line and the TUI, made at build time:
  ogive.1, ogive-CMD.1   written by `ogive --man OUTDIR` from the commands' option tables (tools/args.h,
                         tools/man.c): the same tables the parser reads and --help prints
  ogive-tui.1            from `ogive-tui --help` (the TUI has no option table)

usage: tools/make-man.py [--stamp FILE] OUTDIR VERSION OGIVE [OGIVE_TUI] [-- WRAPPER...]
  WRAPPER: what runs the programs (a cross build's qemu-user), if anything
Writes OUTDIR/*.1 and the list of the pages written to FILE (default OUTDIR/stamp).
"""
import datetime
import os
import subprocess
import sys


def run(wrapper, args):
    r = subprocess.run(wrapper + args, capture_output=True, text=True, timeout=60,
                       env=dict(os.environ, COLUMNS="100", OGIVE_DATADIR=""))
    text = r.stdout or r.stderr
    if not text.strip():
        raise SystemExit("make-man: %s printed no help (exit %d)" % (" ".join(args), r.returncode))
    return text


def esc(line):
    """A line of help text as roff: backslashes and leading dots or quotes escaped."""
    line = line.replace("\\", "\\e").replace("-", "\\-")
    if line.startswith((".", "'")):
        line = "\\&" + line
    return line


def page(name, section_title, summary, body_sections, date, version):
    out = ['.\\" made by tools/make-man.py from the program\'s --help; do not edit',
           '.TH %s 1 "%s" "ogive %s" "%s"' % (name.upper(), date, version, section_title),
           ".SH NAME", "%s \\- %s" % (name, esc(summary))]
    for title, lines, verbatim in body_sections:
        out.append(".SH " + title)
        if verbatim:
            out += [".nf"] + [esc(l) for l in lines] + [".fi"]
        else:
            out += lines
    return "\n".join(out) + "\n"


def main(argv):
    args = argv[1:]
    wrapper = []
    if "--" in args:
        i = args.index("--")
        args, wrapper = args[:i], args[i + 1:]
    stamp = None
    if args[:1] == ["--stamp"]:
        stamp, args = args[1], args[2:]
    if len(args) < 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    outdir, version, ogive = args[0], args[1], args[2]
    tui = args[3] if len(args) > 3 else None
    # the build's date would make two builds differ: SOURCE_DATE_EPOCH when set, else a fixed one
    epoch = int(os.environ.get("SOURCE_DATE_EPOCH", "0") or 0)
    date = datetime.datetime.utcfromtimestamp(epoch).strftime("%Y-%m-%d") if epoch else "2026-12-23"
    os.makedirs(outdir, exist_ok=True)
    for old in os.listdir(outdir):  # a page of a command that is gone must not stay
        if old.endswith(".1"):
            os.remove(os.path.join(outdir, old))

    env_lines = [".TP", "\\fBOGIVE_DATADIR\\fR",
                 "the directory of the shipped motors/ and designs/ in place of the installed one",
                 ".TP", "\\fBOGIVE_MOTORS\\fR", "more motor directories, colon-separated",
                 ".TP", "\\fB~/.local/share/ogive/motors\\fR", "the user's motor files (\\fBogive motors add\\fR)"]
    r = subprocess.run(wrapper + [ogive, "--man", outdir], capture_output=True, text=True, timeout=60)
    if r.returncode != 0:
        raise SystemExit("make-man: ogive --man failed: %s" % (r.stdout + r.stderr))
    pages = {}
    if tui:
        text = run(wrapper, [tui, "--help"]).rstrip("\n").split("\n")
        pages["ogive-tui.1"] = page("ogive-tui", "ogive manual", "the terminal UI of ogive",
                                    [("SYNOPSIS AND OPTIONS", text, True), ("ENVIRONMENT", env_lines, False),
                                     ("SEE ALSO", ["\\fBogive\\fR(1)"], False)], date, version)
    for name, text in sorted(pages.items()):
        with open(os.path.join(outdir, name), "w", encoding="utf-8") as f:
            f.write(text)
    written = sorted(n for n in os.listdir(outdir) if n.endswith(".1"))
    with open(stamp or os.path.join(outdir, "stamp"), "w", encoding="utf-8") as f:
        f.write("\n".join(written) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
