#!/usr/bin/env python3
"""Lists the C functions longer than N lines (issue "one house", item 4: a thin program).

usage: funclen.py [--max N] [--allow FILE:FUNC ...] [FILES or folders ...]   (default: src/app)

A function is a definition at the start of a line (its signature line, possibly continued
over several lines, then "{" at the start of a line or at the end of the signature); its length
counts from the signature line to its closing "}" at the start of a line, both included.
Prints "FILE FUNC LENGTH" for each function longer than N (default 80), longest first, then
a summary line; exit status 1 when any function longer than N is not in the --allow list.
"""
import glob
import os
import re
import sys

SIG = re.compile(r'^(?!typedef\b|struct\b|enum\b|union\b|return\b|else\b|if\b|for\b|while\b|do\b|switch\b|#)'
                 r'[A-Za-z_][\w \*]*?\b([A-Za-z_]\w*)\s*\(')


def functions(path):
    """(name, first line, length) of every function defined in path"""
    lines = open(path, errors='replace').read().split('\n')
    out, i = [], 0
    while i < len(lines):
        m = SIG.match(lines[i])
        if not m or lines[i].rstrip().endswith(';'):
            i += 1
            continue
        # the signature may continue over lines until the body opens
        j = i
        while j < len(lines) and not (lines[j].startswith('{') or lines[j].rstrip().endswith('{')):
            if lines[j].rstrip().endswith(';') or (j > i and SIG.match(lines[j])):
                break
            j += 1
        if j >= len(lines) or not (lines[j].startswith('{') or lines[j].rstrip().endswith('{')):
            i += 1
            continue
        if '=' in lines[i].split('(')[0]:  # an initialised variable, not a function
            i += 1
            continue
        k = j if lines[j].startswith('}') else j + 1
        while k < len(lines) and not lines[k].startswith('}'):
            k += 1
        out.append((m.group(1), i + 1, k - i + 1))
        i = k + 1
    return out


def main(argv):
    limit, allow, paths = 80, set(), []
    k = 0
    while k < len(argv):
        if argv[k] == '--max':
            limit = int(argv[k + 1])
            k += 2
        elif argv[k] == '--allow':
            k += 1
            while k < len(argv) and ':' in argv[k] and not argv[k].startswith('--'):
                allow.add(argv[k])
                k += 1
        else:
            paths.append(argv[k])
            k += 1
    files = []
    for p in paths or ['src/app']:
        files += sorted(glob.glob(os.path.join(p, '*.c'))) if os.path.isdir(p) else [p]
    long_, bad, n = [], 0, 0
    for f in files:
        for name, line, length in functions(f):
            n += 1
            if length > limit:
                long_.append((length, f, name, line))
    for length, f, name, line in sorted(long_, reverse=True):
        allowed = f'{os.path.basename(f)}:{name}' in allow
        bad += 0 if allowed else 1
        print(f'{f}:{line} {name} {length}{" (allowed exception)" if allowed else ""}')
    print(f'funclen: {n} functions in {len(files)} files, {len(long_)} longer than {limit} lines, {bad} not allowed')
    return 1 if bad else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
