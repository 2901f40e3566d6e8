#!/usr/bin/env python3
"""Every Immix* name that the documentation mentions must be declared in a header.

usage: docnames.py [--public-only] DOC.md ...

A name counts as declared when it appears, outside comments, in a header of include/
(the public API), as a string literal in src/ (a name shown at run time: a log event of
-log_view, a class name), or, unless --public-only, in a private header under src/ (the derivation
documents in docs/ cite implementation names too; those are reported as private).
Python names (immix.X) and the wildcard pattern "ImmixXxx" are skipped.  Prints one line
per undeclared name with the documents naming it; exit status 1 if there is any.
"""
import glob
import re
import sys

NAME = re.compile(r'(?<![A-Za-z0-9_.])Immix[A-Za-z0-9_]+')


def runtime(paths):
    """names the program shows at run time: string literals such as log events ("ImmixHCSSolve")"""
    names = set()
    for p in paths:
        for lit in re.findall(r'"(Immix[A-Za-z0-9_]+)"', open(p, errors='replace').read()):
            names.add(lit)
    return names


def declared(paths):
    names = set()
    for p in paths:
        text = open(p, errors='replace').read()
        text = re.sub(r'/\*.*?\*/', ' ', text, flags=re.S)  # block comments
        text = re.sub(r'//[^\n]*', ' ', text)                 # line comments
        names.update(re.findall(r'\bImmix[A-Za-z0-9_]*', text))
    return names


def main(argv):
    public_only = '--public-only' in argv
    docs = [a for a in argv if not a.startswith('--')]
    public = declared(glob.glob('include/*.h') + glob.glob('include/immix/*.h'))
    public |= runtime(glob.glob('src/**/*.c', recursive=True))
    private = set() if public_only else declared(glob.glob('src/**/*.h', recursive=True))
    missing, nprivate, total = {}, 0, set()
    for d in docs:
        for n in set(NAME.findall(open(d, errors='replace').read())):
            total.add(n)
            if n in public:
                continue
            if n in private:
                nprivate += 1
                continue
            missing.setdefault(n, []).append(d)
    for n in sorted(missing):
        print(f'undeclared: {n} (named in {", ".join(sorted(missing[n]))})')
    print(f'{len(total)} names in {len(docs)} documents: {len(total) - len(missing)} declared '
          f'({nprivate} of them in private headers), {len(missing)} undeclared')
    return 1 if missing else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
