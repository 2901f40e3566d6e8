#!/usr/bin/env python3
"""Measures how far src/ is from its documented layers (docs/library.md).

usage: layers.py [--max N] [--list]

Each folder of src/ is a layer; data flow one way:
    core < collision < hcs < transport < spectrum,  dsmc beside them (it may use core and
    collision only), compare above both, interface and app on top (anything).
A use is "upward" when a file of one layer calls or names a function that only a layer
it may not use defines (functions are found as definitions `Name(...) {` at the start of a
line, static ones excluded).  Also counted: pairs of .c files that use each other's
functions (circles).  Prints the counts per (from, to) pair; exit status 1 when the total of
upward uses exceeds --max (a ratchet: lower it as the redesign removes them).
"""
import collections
import glob
import re
import sys

ORDER = {'core': 0, 'collision': 1, 'hcs': 2, 'transport': 3, 'spectrum': 4}
ALLOWED = {  # layer -> layers it may use
    **{l: {m for m in ORDER if ORDER[m] <= ORDER[l]} for l in ORDER},
    'dsmc': {'core', 'collision', 'dsmc'},
    'compare': set(ORDER) | {'dsmc', 'compare'},
    'interface': set(ORDER) | {'dsmc', 'compare', 'interface'},
    'app': set(ORDER) | {'dsmc', 'compare', 'interface', 'app'},
}
DEF = re.compile(r'^(?!static\b)[A-Za-z_][\w \*]*?\b(Immix\w+)\s*\([^;{]*\)\s*\{', re.M)
USE = re.compile(r'\b(Immix\w+)\s*\(')


def strip(text):
    text = re.sub(r'/\*.*?\*/', ' ', text, flags=re.S)
    text = re.sub(r'//[^\n]*', ' ', text)
    return re.sub(r'"(\\.|[^"\\])*"', '""', text)


def main(argv):
    limit = None
    if '--max' in argv:
        limit = int(argv[argv.index('--max') + 1])
    files = {p: strip(open(p, errors='replace').read()) for p in glob.glob('src/*/*.c')}
    owner = {}  # function -> (layer, file)
    for p, t in files.items():
        for name in DEF.findall(t):
            owner[name] = (p.split('/')[1], p)
    up = collections.Counter()
    detail = collections.defaultdict(set)
    uses = collections.defaultdict(set)  # file -> files it uses
    for p, t in files.items():
        layer = p.split('/')[1]
        for name in set(USE.findall(t)):
            if name not in owner:
                continue
            ol, of = owner[name]
            if of != p:
                uses[p].add(of)
            if ol not in ALLOWED.get(layer, set()):
                up[(layer, ol)] += 1
                detail[(layer, ol)].add(f'{p} -> {name} ({of})')
    circles = sorted({tuple(sorted((a, b))) for a in uses for b in uses[a] if a in uses.get(b, set())})
    total = sum(up.values())
    for (a, b), n in sorted(up.items()):
        print(f'upward {a} -> {b}: {n}')
        if '--list' in argv:
            for d in sorted(detail[(a, b)]):
                print(f'    {d}')
    for a, b in circles:
        print(f'circle {a} <-> {b}')
    print(f'layers: {total} upward uses, {len(circles)} circles between .c files')
    return 1 if limit is not None and total > limit else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
