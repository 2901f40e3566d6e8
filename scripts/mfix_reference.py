#!/usr/bin/env python3
"""Writes the MFIX GHD reference table (docs/mfix/ghd_reference.txt) from a built ghd_driver.

Usage: GHD_DRIVER=/path/to/ghd_driver MFIX_COMMIT=<hash> python3 scripts/mfix_reference.py > table

ghd_driver is docs/mfix/ghd_driver.f90 linked against MFIX's GhdTheory routines (see
docs/mfix/README.md; the program is not built by this repository).  Every point is evaluated
twice: in the units sigma_s = m_s = T = 1 and in sigma_s = 1.7, m_s = 0.6, T = 2.3.  Both are
reduced to immix's units (n = T = m_s = 1, time 1/nu_HS, nu_HS = n sigma_s^2 sqrt(2T/m_s)) by
the factors REDUCE below; the two reductions must agree (that checks the dimensions assigned
to every MFIX output) and their difference measures MFIX's own numerical noise (its
finite-difference derivatives in D_ij and Dq_ij).  The table holds the first evaluation.
"""
import os
import subprocess
import sys

# the points: s, x(s), sigma_i/sigma_s, m_i/m_s, alpha(i<=j), phi
P2 = [
    # elastic (alpha = 1), identical and unequal species
    (0.5, 1.0, 1.0, 1.0, 1.0, 1.0, 0.10),
    (0.3, 1.5, 2.0, 1.0, 1.0, 1.0, 0.20),
    (0.5, 2.0, 8.0, 1.0, 1.0, 1.0, 0.30),
    # mechanically identical species (one-species limit)
    (0.5, 1.0, 1.0, 0.9, 0.9, 0.9, 0.01),
    (0.5, 1.0, 1.0, 0.8, 0.8, 0.8, 0.25),
    (0.5, 1.0, 1.0, 0.5, 0.5, 0.5, 0.40),
    # near-dilute
    (0.5, 2.0, 8.0, 0.9, 0.9, 0.9, 0.01),
    (0.2, 0.5, 0.1, 0.8, 0.8, 0.8, 0.01),
    (0.8, 1.0, 10.0, 0.7, 0.7, 0.7, 0.01),
    (0.5, 3.0, 5.0, 0.5, 0.5, 0.5, 0.01),
    # phi sweep
    (0.5, 2.0, 4.0, 0.8, 0.8, 0.8, 0.05),
    (0.5, 2.0, 4.0, 0.8, 0.8, 0.8, 0.10),
    (0.5, 2.0, 4.0, 0.8, 0.8, 0.8, 0.20),
    (0.5, 2.0, 4.0, 0.8, 0.8, 0.8, 0.30),
    (0.5, 2.0, 4.0, 0.8, 0.8, 0.8, 0.40),
    (0.5, 2.0, 4.0, 0.8, 0.8, 0.8, 0.50),
    # alpha sweep
    (0.3, 1.5, 2.0, 0.5, 0.5, 0.5, 0.30),
    (0.3, 1.5, 2.0, 0.7, 0.7, 0.7, 0.30),
    (0.3, 1.5, 2.0, 0.9, 0.9, 0.9, 0.30),
    (0.3, 1.5, 2.0, 0.95, 0.95, 0.95, 0.30),
    (0.3, 1.5, 2.0, 0.99, 0.99, 0.99, 0.30),
    # mass ratio sweep (equal diameters)
    (0.5, 1.0, 0.1, 0.85, 0.85, 0.85, 0.20),
    (0.5, 1.0, 0.5, 0.85, 0.85, 0.85, 0.20),
    (0.5, 1.0, 2.0, 0.85, 0.85, 0.85, 0.20),
    (0.5, 1.0, 5.0, 0.85, 0.85, 0.85, 0.20),
    (0.5, 1.0, 10.0, 0.85, 0.85, 0.85, 0.20),
    # diameter ratio sweep (equal masses)
    (0.5, 0.5, 1.0, 0.9, 0.9, 0.9, 0.25),
    (0.5, 1.5, 1.0, 0.9, 0.9, 0.9, 0.25),
    (0.5, 2.0, 1.0, 0.9, 0.9, 0.9, 0.25),
    (0.5, 3.0, 1.0, 0.9, 0.9, 0.9, 0.25),
    # unequal restitution
    (0.4, 1.2, 0.5, 0.6, 0.75, 0.95, 0.35),
    (0.6, 2.5, 3.0, 0.9, 0.7, 0.5, 0.15),
    (0.25, 0.7, 0.3, 0.95, 0.85, 0.75, 0.45),
    # corners
    (0.1, 3.0, 10.0, 0.7, 0.7, 0.7, 0.50),
    (0.9, 0.5, 0.1, 0.6, 0.6, 0.6, 0.50),
]
P3 = [
    # x1 x2 x3, sigma1 sigma2 sigma3, m1 m2 m3, a11 a12 a13 a22 a23 a33, phi
    ((1/3, 1/3, 1/3), (1.0, 1.0, 1.0), (1.0, 1.0, 1.0), (0.9,) * 6, 0.20),
    ((0.2, 0.3, 0.5), (2.0, 1.5, 1.0), (8.0, 3.375, 1.0), (0.8,) * 6, 0.01),
    ((0.2, 0.3, 0.5), (2.0, 1.5, 1.0), (8.0, 3.375, 1.0), (0.8,) * 6, 0.10),
    ((0.2, 0.3, 0.5), (2.0, 1.5, 1.0), (8.0, 3.375, 1.0), (0.8,) * 6, 0.30),
    ((0.2, 0.3, 0.5), (2.0, 1.5, 1.0), (8.0, 3.375, 1.0), (0.8,) * 6, 0.50),
    ((0.5, 0.3, 0.2), (0.5, 1.0, 3.0), (0.1, 1.0, 10.0), (0.9,) * 6, 0.20),
    ((0.3, 0.3, 0.4), (1.5, 1.2, 1.0), (2.0, 1.5, 1.0), (1.0,) * 6, 0.25),
    ((0.3, 0.3, 0.4), (1.0, 2.0, 1.5), (1.0, 5.0, 0.5), (0.95, 0.9, 0.85, 0.8, 0.75, 0.7), 0.35),
    ((0.6, 0.3, 0.1), (1.0, 1.5, 3.0), (1.0, 2.0, 10.0), (0.5,) * 6, 0.40),
    ((0.3, 0.3, 0.4), (1.0, 2.0, 3.0), (0.2, 1.0, 5.0), (0.7,) * 6, 0.01),
]

# immix unit of each output column: (power of n, power of T, power of m_s, power of nu_HS)
def unit(name):
    if name[0] == 'n' and name[1:].isdigit():
        return (1, 0, 0, 0)
    if name[0] == 'T' and name[1:].isdigit():
        return (0, 1, 0, 0)
    if name[:2] == 'DT':
        return (0, 1, -1, -1)
    table = {'zeta0': (0, 0, 0, 1), 'zetaU': (0, 0, 0, 0), 'p': (1, 1, 0, 0),
             'eta': (1, 1, 0, -1), 'kappa': (1, 1, 0, -1), 'lambda': (1, 1, -1, -1),
             'DF': (1, 0, 0, -1), 'Dij': (1, 1, -1, -1), 'Lij': (1, 1, -1, -1),
             'Dq': (1, 0, -1, -1)}
    key = name.split('_')[0]
    if key in table:
        return table[key]
    return None  # dimensionless or an input

UNITNAME = {(1, 0, 0, 0): 'n', (0, 1, 0, 0): 'T', (0, 1, -1, -1): 'T/(m_s*nu_HS)',
            (0, 0, 0, 1): 'nu_HS', (0, 0, 0, 0): '1', (1, 1, 0, 0): 'n*T',
            (1, 1, 0, -1): 'n*T/nu_HS', (1, 1, -1, -1): 'n*T/(m_s*nu_HS)',
            (1, 0, 0, -1): 'n/nu_HS', (1, 0, -1, -1): 'n/(m_s*nu_HS)'}

def lines(points, s):
    out = []
    for p in points:
        if s == 2:
            x1, r, mu, a11, a12, a22, phi = p
            vals = [2, x1, 1 - x1, r, 1.0, mu, 1.0, a11, a12, a22, phi]
        else:
            x, sg, m, a, phi = p
            vals = [3, *x, *sg, *m, *a, phi]
        out.append(' '.join(repr(float(v)) if i else str(v) for i, v in enumerate(vals)))
    return '\n'.join(out) + '\n'

def run(driver, text, units):
    args = [driver, '-header'] + (['-units'] + [str(u) for u in units] if units else [])
    r = subprocess.run(args, input=text, capture_output=True, text=True, check=True)
    if r.stderr:
        sys.stderr.write(r.stderr)
    rows = r.stdout.splitlines()
    names = rows[0].split()[2:]
    return names, [[float(v) for v in row.split()] for row in rows[1:]]

def reduce(names, row, sig_u, m_u, T_u):
    s = int(row[0])
    d = dict(zip(names, row))
    n, nu = d['n'], d['nu_HS']
    red = []
    for name, v in zip(names, row):
        if name.startswith('sigma'):
            v = v/sig_u
        elif name[0] == 'm' and name[1:].isdigit():
            v = v/m_u
        elif name in ('n', 'nu_HS'):
            continue
        else:
            u = unit(name)
            if u is not None:
                v = v/(n**u[0]*T_u**u[1]*m_u**u[2]*nu**u[3])
        red.append((name, v))
    red.insert(3*s + s*(s + 1)//2 + 3, ('n_sigma3', n*sig_u**3))
    return red

def main():
    driver = os.environ.get('GHD_DRIVER')
    commit = os.environ.get('MFIX_COMMIT', 'unknown')
    if not driver:
        sys.exit('mfix_reference.py: set GHD_DRIVER to the built ghd_driver')
    U2 = (1.7, 0.6, 2.3)
    print('# MFIX GHD reference table (issue 18, item 3): MFIX\'s GHD_MODEL evaluated per point')
    print('# MFIX: github.com/CurtinIDS/mfix, commit %s, model/GhdTheory/*.f unmodified' % commit)
    print('# driver: docs/mfix/ghd_driver.f90 + docs/mfix/mfix_stubs.f90 (F_GS = 0: no gas drag);')
    print('# table:  GHD_DRIVER=<built driver> MFIX_COMMIT=<hash> python3 scripts/mfix_reference.py')
    print('# d = 3, first Sonine (MFIX has nothing else).  Definitions, MFIX names: docs/mfix/README.md.')
    print('# Units (immix): n = T = m_s = 1 (s = the last species), time 1/nu_HS with')
    print('#   nu_HS = n sigma_s^2 sqrt(2 T/m_s); sigma_i, m_i are the ratios sigma_i/sigma_s, m_i/m_s;')
    print('#   phi = (pi/6) n sum_i x_i sigma_i^3 (exact pi); phi_mfix = the same with MFIX\'s')
    print('#   pi = 3.14159265458979323846 (what MFIX actually uses, see README); n_sigma3 = n sigma_s^3.')
    print('# A column X is the MFIX output divided by the unit given in the "# units:" line.')
    print('# rescale_dev_D: max relative difference of Dij, Dq (relative to the largest |entry| of each')
    print('#   matrix) between the evaluations in units (sigma_s, m_s, T) = (1, 1, 1) and %s,' % (U2,))
    print('#   i.e. the noise of MFIX\'s finite-difference derivatives; rescale_dev: the same for all')
    print('#   other outputs.  hcs_residual: max_i |zeta_i - zeta_1| (relative to the largest pair')
    print('#   collision frequency) at MFIX\'s T_i, recomputed by the driver.')
    print('# All alpha = 1: lambda, DT, DF, Dij, Lij, Dq are NaN (MFIX\'s linear systems are singular).')
    print('# s = 3: MFIX sets its I_ilj terms to zero (ordinary_diff.f, binary-only), so Dij and Dq')
    print('#   are not GHD\'s full first-Sonine values there (README).')
    for s, points in ((2, P2), (3, P3)):
        text = lines(points, s)
        names, rows1 = run(driver, text, None)
        _, rows2 = run(driver, text, U2)
        print('#')
        print('# s = %d: %d points' % (s, len(rows1)))
        for k, (r1, r2) in enumerate(zip(rows1, rows2)):
            a = reduce(names, r1, 1.0, 1.0, 1.0)
            b = reduce(names, r2, *U2)
            dev, devD = 0.0, 0.0
            groups = {}
            for (na, va), (nb, vb) in zip(a, b):
                if na in ('s', 'n_sigma3', 'hcs_residual') or va != va:
                    continue
                g = na.split('_')[0] if '_' in na else na.rstrip('0123456789')
                groups.setdefault(g, []).append((va, vb))
            for g, vv in groups.items():
                scale = max(abs(va) for va, vb in vv)
                if scale < 1e-10:
                    continue  # zero by symmetry (e.g. DT_i of identical species): rounding only
                dd = max(abs(va - vb) for va, vb in vv)/scale
                if g in ('Dij', 'Dq'):
                    devD = max(devD, dd)
                else:
                    dev = max(dev, dd)
            if k == 0:
                print('# columns: ' + ' '.join(na for na, va in a) + ' rescale_dev rescale_dev_D')
                print('# units: ' + ' '.join(UNITNAME.get(unit(na), '1') if unit(na) else '-'
                                            for na, va in a) + ' - -')
            vals = [va for na, va in a] + [dev, devD]
            print(' '.join('%d' % v if i == 0 else '%.15e' % v for i, v in enumerate(vals)))

if __name__ == '__main__':
    main()
