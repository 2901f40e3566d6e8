#!/usr/bin/env python3
"""Generate docs/reference.md from the program itself.

usage: reference.py [--bin bin/immix] [-o docs/reference.md] [--check]

Every command of `immix -help`; for each, the options of `immix CMD -help` (immix's own
sections: PETSc's and SLEPc's object sections -- KSP, PC, EPS, ST, BV, DS, RG and the viewer
options -- are left to PETSc's manual; `immix CMD -help petsc` lists them), each with its
default, allowed range and meaning as -help prints them; then the output columns with their
units, read from the "# columns" block that heads every table, for the variants of each
command listed in VARIANTS below (small, fast runs: the columns are the point, not the
numbers).  --check regenerates into memory and exits 1 (with a diff) if the file differs.
"""
import concurrent.futures
import difflib
import os
import re
import subprocess
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))

# the PETSc/SLEPc sections of -help (not immix's options)
FOREIGN = re.compile(r'^(Viewer \(|Krylov Method \(KSP\)|Preconditioner \(PC\)|Basis Vectors \(BV\)|'
                     r'Direct Solver \(or Dense System\) \(DS\)|Eigenvalue Problem Solver \(EPS\)|'
                     r'Region \(RG\)|Spectral Transformation \(ST\))')

F3 = '-d 2 -alpha11 0.9 -alpha12 0.9 -alpha22 0.6 -mu 2 -x1 0.2'
TERNARY = '-species 3 -masses 1,2,5 -x 0.2,0.3,0.5 -alpha 0.9'
# (command, variant name, options): each variant's table header names its columns
VARIANTS = [
    ('hcs', 'binary, finite x1', '-mu 4 -x1 0.5'),
    ('hcs', 'tracer limit (-tracer)', '-tracer -mu 4'),
    ('hcs', 'relaxation (-relax)', '-relax -relax_n 3'),
    ('hcs', 's species (-species 3)', TERNARY),
    ('hcs', 'hard spheres (-collision hard_spheres)', '-collision hard_spheres -mu 4 -x1 0.5'),
    ('hcs', 'dense hard spheres (-packing_fraction 0.2)', '-collision hard_spheres -packing_fraction 0.2 -mu 4 -x1 0.5'),
    ('transport', 'binary, finite x1', '-mu 4 -x1 0.2 -alpha 0.8'),
    ('transport', 'tracer limit (-tracer)', '-tracer -mu 4'),
    ('transport', 'with -elastic_reference', '-mu 4 -x1 0.2 -elastic_reference'),
    ('transport', 's species (-species 3)', TERNARY),
    ('transport', 'hard spheres (-collision hard_spheres -sonine_order 2)', '-collision hard_spheres -sonine_order 2 -mu 4 -x1 0.2'),
    ('transport', 'dense hard spheres (-packing_fraction 0.2)', '-collision hard_spheres -packing_fraction 0.2 -mu 4 -x1 0.2'),
    ('spectrum', 'modes (default -spectrum_table)', '-degree 4 -mu 2 -x1 0.2'),
    ('spectrum', '-spectrum_table blocks', '-degree 4 -mu 2 -x1 0.2 -spectrum_table blocks'),
    ('spectrum', '-spectrum_table moments', '-degree 4 -mu 2 -x1 0.2 -spectrum_table moments'),
    ('spatial', 'binary', F3 + ' -k_n 3 -spatial_degree 4'),
    ('dsmc', 'binary Maxwell', '-N 1000 -x1 0.1 -tau_equil 1 -tau_sample 2 -replicas 2'),
    ('dsmc', 's species (-species 3)', TERNARY + ' -N 1000 -tau_equil 1 -tau_sample 2 -replicas 2'),
    ('dsmc', 'hard spheres (-collision hard_spheres)', '-collision hard_spheres -N 1000 -x1 0.5 -tau_equil 1 -tau_sample 2 -replicas 2'),
    ('dsmc-spatial', 'binary', F3 + ' -N 4000 -replicas 2 -tau_equil 1 -tau_run 4 -dsmcs_L 12 -dsmcs_cells 40 -dsmcs_amp 0.05 -seed 9'),
    ('dsmc-usf', 'binary', F3 + ' -N 4000 -replicas 2 -tau_equil 1 -dsmc_shear 0.1 -dsmc_shear_tau 2 -dsmc_shear_window 1,2'),
    ('enskog-table', 'SI grid', '-sigma_m 1e-3 -rho_s 2500 -restitution 0.8 -phi_min 0.1 -phi_max 0.4 -phi_n 2 -T_min 1e-9 -T_max 1e-7 -T_n 2'),
]


def run(prog, args):
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT='1', OMPI_ALLOW_RUN_AS_ROOT_CONFIRM='1', LC_ALL='C')
    r = subprocess.run([prog] + args, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True)
    if r.returncode != 0:
        raise SystemExit('reference.py: %s %s failed: %s' % (prog, ' '.join(args), r.stderr.strip()[:300]))
    return r.stdout


def commands(prog):
    out, seen = [], False
    for line in run(prog, ['-help']).split('\n'):
        if line.startswith('commands:'):
            seen = True
        elif seen and line.startswith('  '):
            name, _, what = line.strip().partition(' ')
            out.append((name, what.strip()))
    return out


def md(text):
    return text.replace('|', '\\|')


OPT = re.compile(r'^  (-\S+?):? <(.*?)>:? ?(.*)$|^  (-\S+?): (.*)$')


def options(prog, cmd):
    """[(section title, [(option, default, range, meaning)])] of immix's own sections"""
    text = run(prog, [cmd, '-help']).split('\n')
    sections, cur = [], None
    i = 0
    while i < len(text):
        line = text[i]
        if line.startswith('-----'):
            title = text[i + 1].strip() if i + 1 < len(text) else ''
            cur = None if FOREIGN.match(title) else (title.rstrip(':'), [])
            if cur:
                sections.append(cur)
            i += 2
            continue
        if cur is not None:
            m = OPT.match(line)
            if m and m.group(1):
                name, bracket, meaning = m.group(1), m.group(2), m.group(3)
                if ' : ' in bracket:
                    default = bracket.split(' : ')[1].replace('formerly', '').strip()
                else:
                    default = 'none'  # array options print their count only
                default = default or '(empty)'
                meaning = meaning.strip()
                rng = ''
                mm = re.search(r'; allowed (.*)$', meaning)
                if mm:
                    rng, meaning = mm.group(1), meaning[:mm.start()]
                cur[1].append((name, default, rng, meaning))
            elif m and m.group(4):
                cur[1].append((m.group(4), '', '', m.group(5).strip()))
            elif line.startswith('    ') and cur[1]:  # a continued meaning
                n, d, r, mn = cur[1][-1]
                cur[1][-1] = (n, d, r, mn + ' ' + line.strip())
        i += 1
    return sections


def columns(prog, cmd, opts):
    """(units line, [(name, description)]) of a table's "# columns" block"""
    out = run(prog, [cmd] + opts.split())
    units, cols, inside = '', [], False
    for line in out.split('\n'):
        if line.startswith('# columns'):
            inside, units = True, line[len('# columns'):].strip().strip('():')
            continue
        if inside:
            m = re.match(r'^#   (\S+)\s*(.*)$', line)
            if not m:
                break
            cols.append((m.group(1), m.group(2).strip()))
    return units, cols


def generate(prog):
    out = ['# immix reference: commands, options, output columns', '',
           '<!-- generated by scripts/reference.py from `bin/immix -help`, `bin/immix CMD -help` and the',
           '     "# columns" headers of the tables; do not edit: tests/cli_doctest.sh fails if this file',
           '     differs from what the program prints (regenerate: python3 scripts/reference.py) -->', '',
           'Every table is tab-separated: `#` comment lines (the command, its options, the state, the',
           'units, the column descriptions below), one header line, one row per state point.  Units are',
           'those of the "columns" line of each variant unless a column states its own.  PETSc\'s and',
           'SLEPc\'s own options (`-ksp_*`, `-pc_*`, `-eps_*`, `-st_*`, viewers, `-log_view`) work',
           'everywhere and are listed by `immix CMD -help petsc`, not here.  "Range" is the allowed range',
           'that the program checks (a value outside it is a one-line error, exit status 1).', '']
    cmds = commands(prog)
    # the program's runs, two at a time (MPI/PETSc start-up dominates their cost)
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        helps = {n: pool.submit(options, prog, n) for n, _ in cmds}
        tables = {(c, o): pool.submit(columns, prog, c, o) for c, _, o in VARIANTS}
        helps = {n: f.result() for n, f in helps.items()}
        tables = {k: f.result() for k, f in tables.items()}
    out.append('| command | what it computes |')
    out.append('|---|---|')
    for name, what in cmds:
        out.append('| [`%s`](#immix-%s) | %s |' % (name, name, md(what)))
    out.append('')
    for name, what in cmds:
        out.append('## immix %s' % name)
        out.append('')
        out.append(md(what[0].upper() + what[1:]) + '.')
        out.append('')
        out.append('### Options')
        out.append('')
        for title, opts in helps[name]:
            out.append('**%s**' % md(title))
            out.append('')
            out.append('| option | default | range | meaning |')
            out.append('|---|---|---|---|')
            for o, d, r, m in opts:
                out.append('| `%s` | %s | %s | %s |' % (o, md(d), md(r), md(m)))
            out.append('')
        variants = [(v, o) for c, v, o in VARIANTS if c == name]
        if variants:
            out.append('### Output columns')
            out.append('')
            seen = {}
            for v, o in variants:
                units, cols = tables[(name, o)]
                new = [(c, dsc) for c, dsc in cols if seen.get(c) != dsc]
                out.append('**%s** (`immix %s %s`; %s):' % (md(v), name, o, md(units)))
                out.append('')
                if len(new) < len(cols):
                    out.append('%d columns; those not described above:' % len(cols))
                    out.append('')
                if new:
                    out.append('| column | meaning and units |')
                    out.append('|---|---|')
                    for c, dsc in new:
                        out.append('| `%s` | %s |' % (c, md(dsc) if dsc else '(its standard error)' if c.endswith('_err') else ''))
                        seen[c] = dsc
                else:
                    out.append('(no other columns)')
                out.append('')
    return '\n'.join(out).rstrip('\n') + '\n'


def main(argv):
    prog, dest, check = os.path.join(ROOT, 'bin/immix'), 'docs/reference.md', False
    it = iter(argv)
    for a in it:
        if a == '--bin':
            prog = os.path.abspath(next(it))
        elif a == '-o':
            dest = next(it)
        elif a == '--check':
            check = True
    text = generate(prog)
    if not os.path.isabs(dest) and not os.path.exists(os.path.dirname(dest) or '.'):
        dest = os.path.join(ROOT, dest)
    if check:
        old = open(dest).read() if os.path.exists(dest) else ''
        if old != text:
            sys.stdout.writelines(difflib.unified_diff(old.splitlines(True), text.splitlines(True), dest, 'generated'))
            print('%s differs from the program (regenerate: python3 scripts/reference.py)' % dest)
            return 1
        print('%s: up to date (%d lines)' % (dest, text.count('\n')))
        return 0
    open(dest, 'w').write(text)
    print('wrote %s (%d lines)' % (dest, text.count('\n')))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
