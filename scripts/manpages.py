#!/usr/bin/env python3
"""Every public function carries a PETSc-style man page above its definition.

usage: manpages.py [--list] [--max N]

The public functions are those declared in include/immix/*.h (outside comments) with a
return type PetscErrorCode, PetscReal, PetscBool, PetscInt, void, int, double, const char *,
unsigned long or uint64_t and a name Immix*.  Each is looked up in src/*/*.c; it has a man
page when its definition is immediately preceded (blank lines aside) by a block
"/*@" or "/*@C" ... "@*/" whose first line names it: "ImmixFoo - one-line summary".
Prints the counts with and without a man page; --list prints the missing ones (with the
file of the definition, or "no definition"); --max N exits 1 when more than N are missing
(a ratchet: lower N as man pages are written, never raise it).
"""
import glob
import re
import sys

TYPES = r'(?:PetscErrorCode|PetscReal|PetscBool|PetscInt|void|int|double|const\s+char\s*\*|unsigned\s+long|uint64_t)'
DECL = re.compile(r'^\s*(?:PETSC_EXTERN\s+|extern\s+)?' + TYPES + r'\s*\**\s*(Immix\w+)\s*\(', re.M)
DEF = re.compile(r'^' + TYPES + r'\s*\**\s*(Immix\w+)\s*\([^;{]*\)\s*\{', re.M)
BLOCK = re.compile(r'/\*@C?\s*\n?(.*?)@\*/\s*$', re.S)


def strip_comments(text):
    text = re.sub(r'/\*.*?\*/', lambda m: '\n' * m.group(0).count('\n'), text, flags=re.S)
    return re.sub(r'//[^\n]*', '', text)


def public_functions():
    names = []
    for h in sorted(glob.glob('include/immix/*.h')):
        for n in DECL.findall(strip_comments(open(h, errors='replace').read())):
            if n not in names:
                names.append(n)
    return names


def has_page(before, name):
    """before: the text of the file up to the definition"""
    before = before.rstrip()
    if not before.endswith('@*/'):
        return False
    start = max(before.rfind('/*@\n'), before.rfind('/*@C\n'), before.rfind('/*@ '), before.rfind('/*@C '))
    if start < 0:
        return False
    body = before[start:].split('\n', 1)
    first = body[0][3:].lstrip('C').strip()  # text on the /*@ line itself, if any
    if not first and len(body) > 1:
        first = body[1].lstrip().split('\n', 1)[0].strip()
    return re.match(re.escape(name) + r'\s+-\s+\S', first) is not None


def main(argv):
    listing = '--list' in argv
    maxmiss = None
    if '--max' in argv:
        maxmiss = int(argv[argv.index('--max') + 1])
    defs = {}
    for c in sorted(glob.glob('src/*/*.c')):
        text = open(c, errors='replace').read()
        for m in DEF.finditer(text):
            defs.setdefault(m.group(1), (c, has_page(text[:m.start()], m.group(1))))
    names = public_functions()
    missing = []
    for n in names:
        if n not in defs:
            missing.append((n, 'no definition'))
        elif not defs[n][1]:
            missing.append((n, defs[n][0]))
    if listing:
        for n, where in missing:
            print(f'missing: {n} ({where})')
    print(f'{len(names)} public functions: {len(names) - len(missing)} with a man page, {len(missing)} without')
    if maxmiss is not None and len(missing) > maxmiss:
        print(f'more than {maxmiss} public functions without a man page (the ratchet of tests/cli_docs.sh)')
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
