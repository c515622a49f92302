#!/usr/bin/env python3
"""og_error_set (src/core/status.c) formats %s, %d, %g and %% only: any other conversion prints as text or
reads the wrong argument (a %.3f before a %s reads a double as a pointer). This lists every other
conversion in the string literals of every og_error_set call, across lines, in the files given.
    usage: tools/check-error-formats.py FILE.c...   (exit status 1 when it lists any)"""
import re
import sys


def literals(text, start):
    """The string literals of the call whose argument list starts at text[start], and where each is."""
    depth, i = 1, start
    while depth and i < len(text):
        c = text[i]
        if c == '"':
            j = i + 1
            while text[j] != '"':
                j += 2 if text[j] == '\\' else 1
            yield i, text[i + 1:j]
            i = j
        elif c == "'":
            i = text.index("'", i + 2 if text[i + 1] == '\\' else i + 1)
        elif c == '(':
            depth += 1
        elif c == ')':
            depth -= 1
        i += 1


bad = 0
for path in sys.argv[1:]:
    text = open(path).read()
    for m in re.finditer(r'\bog_error_set\s*\(', text):
        for at, lit in literals(text, m.end()):
            for f in re.finditer(r'%(.)', lit.replace('%%', '')):
                if f.group(1) not in 'sdg':
                    print(f'{path}:{text.count(chr(10), 0, at) + 1}: og_error_set does not format "%{f.group(1)}": "{lit}"')
                    bad += 1
sys.exit(1 if bad else 0)
