#!/usr/bin/env python3
"""The table of the decisive experiment (docs/dsmc_spatial.md sect. 6d; issue 20).

usage: decisive_table.py DIR LC_TSV

DIR holds one folder per (mu, x1, wave, seed) written by scripts/experiment_decisive.sh:
run.tsv (nominal fit window), w<t0>-<decay>.tsv (the same run refitted over a family of
windows), curves.  Writes DIR/seeds.tsv (one row per seed and harmonic), DIR/decisive.tsv
(one row per (mu, x1, wave, harmonic): the seeds combined, the deviations from the NS and
Boltzmann responses in sigma, with the fit-window systematic, a stable-box flag and a verdict)
and DIR/curves-mu<mu>-x<x1>-<wave>.tsv (seed-mean decays a_n/a_n(0) with the NS and Boltzmann
responses, for the figures).  Standard library only.
"""
import math
import os
import re
import sys

INF = float('inf')


def num(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return INF


def read_table(path):
    """rows of an immix table as dicts (by column name), and its comment lines"""
    rows, head, comments = [], None, []
    with open(path) as f:
        for line in f:
            line = line.rstrip('\n')
            if line.startswith('#'):
                comments.append(line)
                continue
            cells = line.split('\t')
            if head is None:
                head = cells
                continue
            rows.append(dict(zip(head, cells)))
    return rows, comments


def combine(vals):
    """inverse-variance mean of (value, error) pairs, its error inflated by the Birge ratio
    sqrt(chi2/dof) when the seeds scatter more than their errors; and chi2, dof"""
    v = [(x, e) for x, e in vals if math.isfinite(x) and math.isfinite(e) and e > 0]
    if not v:
        return INF, INF, INF, 0
    w = sum(1 / e ** 2 for _, e in v)
    m = sum(x / e ** 2 for x, e in v) / w
    err = 1 / math.sqrt(w)
    chi2 = sum((x - m) ** 2 / e ** 2 for x, e in v)
    dof = len(v) - 1
    if dof > 0 and chi2 > dof:
        err *= math.sqrt(chi2 / dof)
    return m, err, chi2, dof


def fmt(x, p=4):
    if isinstance(x, str):
        return x
    if x is None or not math.isfinite(x):
        return 'inf'
    return f'{x:.{p}g}'


def main():
    top, lcpath = sys.argv[1], sys.argv[2]
    lc = {}
    if os.path.exists(lcpath):
        rows, _ = read_table(lcpath)
        for r in rows:
            lc[(r['mu'], r['x1'])] = (num(r['Lc']), num(r['Lc_sem']), num(r['Lc_ns']))  # scripts/experiment_lc.sh
    pat = re.compile(r'^mu(?P<mu>[^-]+)-x(?P<x1>.+)-(?P<wave>concentration|shear|heat)-s(?P<seed>\d+)$')
    runs = {}
    for name in sorted(os.listdir(top)):
        m = pat.match(name)
        if not m or not os.path.exists(os.path.join(top, name, 'run.tsv')):
            continue
        runs.setdefault((m['mu'], m['x1'], m['wave']), []).append((int(m['seed']), os.path.join(top, name)))
    seed_lines, lines = [], []
    for key in sorted(runs, key=lambda k: (float(k[0]), -float(k[1]), k[2])):
        mu, x1, wave = key
        per = {}  # harmonic -> list of per-seed dicts
        L = INF
        for seed, d in sorted(runs[key]):
            rows, com = read_table(os.path.join(d, 'run.tsv'))
            for c in com:
                mm = re.search(r'L = ([0-9.eE+-]+) l,', c)
                if mm:
                    L = float(mm.group(1))
            wins = {}
            for f in os.listdir(d):
                mw = re.match(r'^w([0-9.]+)-([0-9.]+)\.tsv$', f)
                if mw:
                    wrows, _ = read_table(os.path.join(d, f))
                    wins[(float(mw.group(1)), float(mw.group(2)))] = {int(r['n']): r for r in wrows if r['wave'] == wave}
            for r in rows:
                if r['wave'] != wave or int(r['n']) < 1:
                    continue
                n = int(r['n'])
                rec = dict(seed=seed, k=num(r['k']), rate=num(r['rate']), err=num(r['rate_err']), t1=num(r['fit_end']),
                           nsr=num(r.get('ns_response')), br=num(r.get('boltz_response')), flags=r['flags'],
                           wins={w: (num(v[n]['rate']), num(v[n]['rate_err']), num(v[n].get('ns_response')), num(v[n].get('boltz_response')))
                                 for w, v in wins.items() if n in v})
                per.setdefault(n, []).append(rec)
                seed_lines.append([mu, x1, wave, n, fmt(rec['k']), seed, fmt(rec['rate'], 6), fmt(rec['err'], 3), fmt(rec['nsr'], 6),
                                   fmt((rec['rate'] - rec['nsr']) / rec['err'] if math.isfinite(rec['nsr']) and rec['err'] > 0 else INF, 3),
                                   fmt(rec['br'], 6), fmt(rec['t1']), rec['flags']])
        Lc, Lc_sem, Lc_ns = lc.get((mu, x1), (INF, INF, INF))
        for n in sorted(per):
            recs = per[n]
            k = recs[0]['k']
            rate, rate_e, chi2, dof = combine([(r['rate'], r['err']) for r in recs])
            dns, dns_e, _, _ = combine([(r['rate'] - r['nsr'], r['err']) for r in recs])
            dbz, dbz_e, _, _ = combine([(r['rate'] - r['br'], r['err']) for r in recs])
            fin = [r['nsr'] for r in recs if math.isfinite(r['nsr'])]
            nsr = sum(fin) / len(fin) if fin else INF  # seeds' windows end at slightly different tau
            fin = [r['br'] for r in recs if math.isfinite(r['br'])]
            br = sum(fin) / len(fin) if fin else INF
            # the fit-window systematic: half the spread of the seed-combined deviations over the windows
            allw = set().union(*[set(r['wins']) for r in recs])
            dw_ns, dw_bz = [], []
            for w in sorted(allw):
                got = [r['wins'][w] for r in recs if w in r['wins']]
                a, _, _, _ = combine([(g[0] - g[2], g[1]) for g in got])
                b, _, _, _ = combine([(g[0] - g[3], g[1]) for g in got])
                if math.isfinite(a):
                    dw_ns.append(a)
                if math.isfinite(b):
                    dw_bz.append(b)
            sys_ns = (max(dw_ns) - min(dw_ns)) / 2 if len(dw_ns) > 1 else INF
            sys_bz = (max(dw_bz) - min(dw_bz)) / 2 if len(dw_bz) > 1 else INF
            tot_ns = math.hypot(dns_e, sys_ns) if math.isfinite(sys_ns) else INF
            tot_bz = math.hypot(dbz_e, sys_bz) if math.isfinite(sys_bz) else INF
            sig_ns = dns / tot_ns if math.isfinite(dns) and tot_ns > 0 else INF
            sig_bz = dbz / tot_bz if math.isfinite(dbz) and tot_bz > 0 else INF
            t0 = 1.0  # the nominal window's start (options/experiments/decisive/*.opts)
            length = sum(r['t1'] for r in recs) / len(recs) - t0
            decay = abs(rate) * length if math.isfinite(rate) else INF
            stable = 'yes' if math.isfinite(Lc) and L <= 0.8 * Lc * (1 + 1e-9) else 'no'
            flags = sorted(set(f for r in recs for f in r['flags'].split(',') if f != 'ok'))
            if not math.isfinite(rate):
                verdict = 'no fit'
            elif length < 2:
                verdict = 'window < 2 tau'
            elif not math.isfinite(sig_ns):
                # binary IMM: the theory exists; an inf response is one that grows or changes sign
                # in the window (the ordered phase's coupled NS modes, Re lambda > 0), so no decay
                verdict = 'NS: no decaying response'
            elif math.isfinite(tot_ns) and tot_ns > (abs(nsr - br) if math.isfinite(br) else abs(rate)) / 2:
                # the error (statistics and window) cannot tell NS from Boltzmann apart (no Boltzmann: swamps the rate)
                verdict = 'undecided: error > |NS - Boltzmann|/2' if math.isfinite(br) else 'undecided: error > |rate|/2'
            elif abs(sig_ns) <= 2 and decay >= 1 and (not math.isfinite(sig_bz) or abs(sig_bz) <= 2):
                verdict = 'hydrodynamic' if math.isfinite(sig_bz) else 'NS holds (no Boltzmann moments)'
            elif abs(sig_ns) <= 2:
                verdict = 'NS within 2 sigma, decay < 1/e' if decay < 1 else 'NS holds, Boltzmann differs'
            elif math.isfinite(sig_bz) and abs(sig_bz) <= 2:
                verdict = 'kinetic: Boltzmann, not NS'
            else:
                verdict = 'NS fails'
            lines.append([mu, x1, wave, n, fmt(k), fmt(L), fmt(Lc), stable, len(recs), fmt(rate, 5), fmt(rate_e, 2), fmt(chi2, 3), dof,
                          fmt(nsr, 5), fmt(sig_ns, 3), fmt(sys_ns, 2), fmt(br, 5), fmt(sig_bz, 3), fmt(length, 3), fmt(decay, 3),
                          ','.join(flags) or 'ok', verdict])
    with open(os.path.join(top, 'seeds.tsv'), 'w') as f:
        f.write('# decisive experiment, one row per seed and harmonic (scripts/decisive_table.py); units: k in 1/l, rates in nu (scaled frame)\n')
        f.write('# dev_ns = (rate - ns_response)/rate_err: this seed alone, the nominal window (jackknife error over its replicas)\n')
        f.write('\t'.join(['mu', 'x1', 'wave', 'n', 'k', 'seed', 'rate', 'rate_err', 'ns_response', 'dev_ns', 'boltz_response', 'fit_end', 'flags']) + '\n')
        for r in seed_lines:
            f.write('\t'.join(str(c) for c in r) + '\n')
    with open(os.path.join(top, 'decisive.tsv'), 'w') as f:
        f.write('# The decisive experiment (docs/dsmc_spatial.md sect. 6d; scripts/experiment_decisive.sh): fig. 3 system, d = 2, alpha11 = alpha12 = 0.9, alpha22 = 0.6\n')
        f.write('# units: lengths in l = v0/nu (v0 = sqrt(2T/mbar)), k in 1/l, rates in nu (scaled frame, a ~ exp(rate tau))\n')
        f.write('# columns: L box; Lc measured instability length (scripts/experiment_lc.sh); stable: L <= 0.8 Lc; seeds; rate, rate_err: seeds combined (inverse variance, Birge-inflated), chi2/dof of the seeds;\n')
        f.write('#   ns_response: NS initial-value response rate (every coupled mode, same window); sig_ns = (rate - ns_response)/sqrt(stat^2 + sys_ns^2), sys_ns half the spread over the fit windows (t0, decay) of the family;\n')
        f.write('#   boltz_response, sig_bz the same for the linearised Boltzmann response (inf: the HCS moments it needs do not exist, ordered phase); window: fit length in tau; decay: |rate| x window\n')
        f.write('# verdict: hydrodynamic = |sig_ns| <= 2 over a decay >= 1 and |sig_bz| <= 2; undecided where the NS error (stat + window) exceeds half of |NS - Boltzmann| (no Boltzmann: of |rate|)\n')
        f.write('\t'.join(['mu', 'x1', 'wave', 'n', 'k', 'L', 'Lc', 'stable', 'seeds', 'rate', 'rate_err', 'chi2', 'dof', 'ns_response', 'sig_ns', 'sys_ns',
                           'boltz_response', 'sig_bz', 'window', 'decay', 'flags', 'verdict']) + '\n')
        for r in lines:
            f.write('\t'.join(str(c) for c in r) + '\n')
    # seed-mean curves for the figures
    for key, lst in runs.items():
        mu, x1, wave = key
        data = []
        for _, d in lst:
            p = os.path.join(d, 'curves')
            if not os.path.exists(p):
                continue
            rows, _ = [], None
            with open(p) as f:
                hdr = None
                for line in f:
                    if line.startswith('# tau'):
                        hdr = line[2:].split()
                        continue
                    if line.startswith('#'):
                        continue
                    rows.append(dict(zip(hdr, line.split())))
            data.append(rows)
        if not data:
            continue
        nm = len([c for c in data[0][0] if c.startswith('a_')])
        out = os.path.join(top, f'curves-mu{mu}-x{x1}-{wave}.tsv')
        with open(out, 'w') as f:
            f.write(f'# seed-mean a_n(tau)/a_n(0) of {len(data)} seeds, its standard error over seeds, NS response ns_n, Boltzmann response bz_n (inf: none); tau after the wave\n')
            f.write('tau' + ''.join(f'\ta_{n}\terr_{n}\tns_{n}\tbz_{n}' for n in range(1, nm + 1)) + '\n')
            nt = min(len(r) for r in data)
            for i in range(nt):
                cells = [data[0][i]['tau']]
                for n in range(1, nm + 1):
                    v = [num(r[i][f'a_{n}']) / num(r[0][f'a_{n}']) for r in data]
                    m = sum(v) / len(v)
                    e = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1) / len(v)) if len(v) > 1 else INF
                    cells += [fmt(m, 6), fmt(e, 3), data[0][i].get(f'ns_{n}', 'inf'), data[0][i].get(f'bz_{n}', 'inf')]
                f.write('\t'.join(cells) + '\n')
    print(open(os.path.join(top, 'decisive.tsv')).read(), end='')


if __name__ == '__main__':
    main()
