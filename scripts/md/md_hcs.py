#!/usr/bin/env python3
"""Granular MD check of the dense HCS of a binary hard-sphere mixture (docs/enskog_md.md).

Called by scripts/md_hcs.sh.  Subcommands:
  plan OUT            write OUT/jobs.txt (one LAMMPS command line per run) and OUT/plan.tsv
  e2 OUT              the two-particle restitution test: OUT/e2.tsv and the phase-mean e
  parse LOG           one run's block averages from a LAMMPS log (prints them; used by tests)
  flow DUMP           the long-wavelength current diagnostic of one run's dump
  table OUT           combine the runs, extrapolate t_c -> 0, compare with bin/immix hcs
Environment: LMP (LAMMPS binary), QUICK=1 (short runs), IMMIX (default bin/immix).
Units of the runs: sigma_2 = m_2 = 1, T = 1 (rescaled); species 2 is immix's species s.
"""
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DECK = os.path.join(HERE, "hcs.lmp")
DECK_E2 = os.path.join(HERE, "e2.lmp")

E_NOMINAL = 0.9
DTFAC = 20          # time steps per contact
NRES = 100          # steps between two velocity rescalings
# mixtures: name, m1/m2, sigma1/sigma2, N1 = N/2
MIXTURES = [("A", 4.0, 1.0), ("B", 8.0, 2.0)]
PHIS = [0.1, 0.2, 0.3]
TCNU = [0.015, 0.03, 0.06]      # contact time x mean Enskog collision frequency
NCELL = 5                       # N = 4 ncell^3 = 500 (larger boxes: long-wave flows, docs)
SEEDS = [11, 12, 13, 14, 15, 16, 17, 18]
SIZE_SEEDS = SEEDS[:4]              # the box-size check
# box-size check: mixture A, phi = 0.1 and 0.3, middle t_c, N = 256, 1372, 4000 (and 500 above)
SIZE_CHECK = [("A", phi, 0.03, nc) for phi in (0.1, 0.3) for nc in (4, 7, 10)]
# low-density anchor: mixture A at phi = 0.05, two shorter contacts (the overlap v t_c/sigma
# grows as 1/phi at fixed t_c nu), line through the two
ANCHOR = [("A", 0.05, tcnu) for tcnu in (0.005, 0.01)]


def lengths():
    if os.environ.get("QUICK"):
        return 10.0, 60.0       # equilibration, production (mean collision times)
    return 20.0, 200.0


def contact_params(tc, e):
    """damping eta0 and w0 of k_ij = meff w0^2: contact time tc, restitution e (linear dashpot)."""
    eta = -2.0 * math.log(e) / tc
    w = math.pi / tc
    return eta, math.sqrt(w * w + eta * eta / 4.0)


def chi_bmcsl(phi, x1, s1):
    """BMCSL chi_ij (d = 3), i, j in {1, 2}, sigma_2 = 1: written here from the formula
    (docs/enskog.md E.1), independently of src/core/rdf.c."""
    x = [x1, 1.0 - x1]
    s = [s1, 1.0]
    m2 = sum(xi * si ** 2 for xi, si in zip(x, s))
    m3 = sum(xi * si ** 3 for xi, si in zip(x, s))
    out = {}
    for i in range(2):
        for j in range(2):
            q = s[i] * s[j] / (0.5 * (s[i] + s[j])) * m2 / m3
            out[(i, j)] = 1 / (1 - phi) + 1.5 * phi / (1 - phi) ** 2 * q + 0.5 * phi ** 2 / (1 - phi) ** 3 * q * q
    return out


def number_density(phi, x1, s1):
    return phi / (math.pi / 6 * (x1 * s1 ** 3 + 1 - x1))


def collision_frequency(phi, mu, s1, x1=0.5):
    """mean collision frequency per particle, Enskog, Maxwellians at T_1 = T_2 = 1."""
    n = number_density(phi, x1, s1)
    chi = chi_bmcsl(phi, x1, s1)
    m = [mu, 1.0]
    s = [s1, 1.0]
    x = [x1, 1 - x1]
    nu = 0.0
    for i in range(2):
        for j in range(2):
            mred = m[i] * m[j] / (m[i] + m[j])
            sij = 0.5 * (s[i] + s[j])
            nu += x[i] * x[j] * n * chi[(i, j)] * sij ** 2 * math.sqrt(8 * math.pi / mred)
    return nu


def lmp_binary():
    return os.environ.get("LMP", "lmp")


def run_vars(mix, phi, tcnu, seed, ncell):
    name, mu, s1 = [m for m in MIXTURES if m[0] == mix][0]
    nu = collision_frequency(phi, mu, s1)
    tc = tcnu / nu
    eta, w0 = contact_params(tc, E_NOMINAL)
    teq, trun = lengths()
    dt = tc / DTFAC
    nblk = max(NRES, int(round(2.0 / nu / dt / NRES)) * NRES)       # about 2 collision times
    ndump = max(nblk, int(round(trun / 20 / nu / dt / nblk)) * nblk)  # 20 snapshots per run
    N = 4 * ncell ** 3
    v = dict(seed=seed, ncell=ncell, phi=phi, x1n=N // 2, m1=mu, s1=s1, w0="%.10g" % w0,
             eta="%.10g" % eta, tc="%.10g" % tc, dtfac=DTFAC, nres=NRES, teq="%.6g" % (teq / nu),
             trun="%.6g" % (trun / nu), nblk=nblk, ndump=ndump)
    return v, nu


def tag(mix, phi, tcnu, seed, ncell):
    return "%s_phi%g_tc%g_N%d_s%d" % (mix, phi, tcnu, 4 * ncell ** 3, seed)


def plan(out):
    rows = []
    for mix, _, _ in MIXTURES:
        for phi in PHIS:
            for tcnu in TCNU:
                for seed in SEEDS:
                    rows.append((mix, phi, tcnu, seed, NCELL))
    for mix, phi, tcnu, ncell in SIZE_CHECK:
        for seed in SIZE_SEEDS:
            rows.append((mix, phi, tcnu, seed, ncell))
    for mix, phi, tcnu in ANCHOR:
        for seed in SEEDS:
            rows.append((mix, phi, tcnu, seed, NCELL))
    with open(os.path.join(out, "jobs.txt"), "w") as jf, open(os.path.join(out, "plan.tsv"), "w") as pf:
        pf.write("tag\tmix\tphi\ttcnu\tseed\tN\tnu\ttc\tsteps\n")
        for r in rows:
            v, nu = run_vars(*r)
            t = tag(*r)
            args = " ".join("-var %s %s" % (k, val) for k, val in v.items())
            jf.write("%s -nocite -screen none -log %s/%s.log -var dump %s/%s.dump -in %s %s\n"
                     % (lmp_binary(), out, t, out, t, DECK, args))
            steps = (float(v["teq"]) + float(v["trun"])) / float(v["tc"]) * DTFAC
            pf.write("%s\t%s\t%g\t%g\t%d\t%d\t%.6g\t%s\t%d\n" % (t, r[0], r[1], r[2], r[3], 4 * r[4] ** 3,
                                                                  nu, v["tc"], steps))


def e2(out):
    """restitution of the contact model: every pair type, two speeds, K phases of the step grid."""
    tc = 0.01
    eta, w0 = contact_params(tc, E_NOMINAL)
    K = 16
    rows = []
    cases = [(1, 2, 4.0, 1.0, 1.0, tc), (1, 1, 4.0, 1.0, 1.0, tc), (2, 2, 4.0, 1.0, 1.0, tc),
             (1, 2, 8.0, 2.0, 1.0, tc), (1, 2, 4.0, 1.0, 3.0, tc), (1, 2, 4.0, 1.0, 1.0, tc / 7)]
    for ti, tj, m1, s1, v, t in cases:
        et, wt = contact_params(t, E_NOMINAL)
        for k in range(K):
            ph = (k + 0.5) / K
            cmd = [lmp_binary(), "-nocite", "-log", "none", "-screen", "none", "-echo", "none",
                   "-in", DECK_E2, "-var", "ti", str(ti), "-var", "tj", str(tj), "-var", "m1", str(m1),
                   "-var", "s1", str(s1), "-var", "w0", "%.12g" % wt, "-var", "eta", "%.12g" % et,
                   "-var", "tc", "%.12g" % t, "-var", "dtfac", str(DTFAC), "-var", "v", str(v),
                   "-var", "ph", "%.6g" % ph, "-var", "out", os.path.join(out, "e2.tmp")]
            subprocess.run(cmd, check=True)
            with open(os.path.join(out, "e2.tmp")) as f:
                e = float(f.read().split()[-1])
            rows.append((ti, tj, m1, s1, v, t, ph, e))
    with open(os.path.join(out, "e2.tsv"), "w") as f:
        f.write("ti\ttj\tm1\ts1\tv\ttc\tphase\te\n")
        for r in rows:
            f.write("%d\t%d\t%g\t%g\t%g\t%.6g\t%.6g\t%.10f\n" % r)
    base = [r[7] for r in rows if r[:6] == cases[0]]
    mean = sum(base) / len(base)
    spread = max(abs(r[7] - base[i % K]) for i, r in enumerate(rows))
    with open(os.path.join(out, "e2.txt"), "w") as f:
        f.write("%.6f\t%.6f\t%.6f\t%.3g\n" % (mean, min(base), max(base), spread))
    print("e2: phase-mean e = %.6f (phases %.6f .. %.6f; largest difference between pair types, "
          "speeds, t_c at equal phase %.2g)" % (mean, min(base), max(base), spread))
    return mean


def parse(log):
    """production block rows of one LAMMPS log: list of (T, T1, T2, zeta) per block, and info."""
    info = {}
    rows = []
    prod = False
    prev_frs = None
    with open(log) as f:
        for line in f:
            w = line.split()
            if line.startswith("MDHCS begin"):
                for k in range(2, len(w) - 1, 2):
                    info[w[k]] = float(w[k + 1])
                prod = True
                continue
            if line.startswith("MDHCS end"):
                break
            if not prod or not w:
                continue
            if w[0] == "Step":
                cols = w
                continue
            if len(w) != 9:
                continue
            try:
                vals = [float(x) for x in w]
            except ValueError:
                continue
            frs = vals[cols.index("f_rs")]
            if prev_frs is not None:
                T = vals[cols.index("f_av[1]")]
                T1 = vals[cols.index("f_av[2]")]
                T2 = vals[cols.index("f_av[3]")]
                # energy added by the rescalings over the block / (block time x (3/2) N T)
                # (thermo_modify norm no: f_rs is the total energy removed)
                zeta = -(frs - prev_frs) / (info["nblk"] * info["dt"] * 1.5 * info["N"] * T)
                rows.append((T, T1, T2, zeta))
            prev_frs = frs
    return rows, info


def run_stats(log, nbatch=10):
    """batch means of one run: T1/T2 and lambda = -zeta/nu_HS, nu_HS = n sqrt(2T) (sigma_2 = m_2 = 1)."""
    rows, info = parse(log)
    if len(rows) < nbatch:
        raise SystemExit("md_hcs: %s has %d production blocks, fewer than %d" % (log, len(rows), nbatch))
    per = len(rows) // nbatch
    r_b, l_b = [], []
    for b in range(nbatch):
        blk = rows[b * per:(b + 1) * per]
        T = sum(r[0] for r in blk) / per
        T1 = sum(r[1] for r in blk) / per
        T2 = sum(r[2] for r in blk) / per
        z = sum(r[3] * r[0] for r in blk) / sum(r[0] for r in blk)   # total energy / total KE time
        r_b.append(T1 / T2)
        l_b.append(-z / (info["n"] * math.sqrt(2 * T)))
    def mean_err(a):
        m = sum(a) / len(a)
        return m, math.sqrt(sum((x - m) ** 2 for x in a) / (len(a) * (len(a) - 1)))
    return mean_err(r_b), mean_err(l_b), info, len(rows)


def flow(dump, N1):
    """long-wavelength currents: S = <|j_k|^2> / <sum m^2 v^2> over the 13 wave vectors of the three
    lowest shells (1 for uncorrelated velocities); the flow's share of T_i: dT_i = m_i <u^2>/3 with
    <u^2> = 2 sum_k (|j_k|^2 - sum m^2 v^2) / M^2 (k and -k).  Returns S of shell 1, dT1/T1 - dT2/T2."""
    import numpy as np
    ks = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, -1, 0), (1, 0, 1), (1, 0, -1), (0, 1, 1), (0, 1, -1),
          (1, 1, 1), (1, 1, -1), (1, -1, 1), (-1, 1, 1)]
    snaps = []
    with open(dump) as f:
        lines = f.read().split("\n")
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: NUMBER OF ATOMS"):
            n = int(lines[i + 1])
            lo, hi = [float(x) for x in lines[i + 3].split()[:2]]
            L = hi - lo
            a = np.array([[float(x) for x in l.split()] for l in lines[i + 7:i + 7 + n]])
            snaps.append((L, a))
            i += 7 + n
        else:
            i += 1
    S1, dR, Sn, Fl = [], [], [], []
    for L, a in snaps:
        typ = a[:, 1]
        m = a[:, 2]
        r = a[:, 3:6]
        v = a[:, 6:9]
        th = np.sum(m * m * np.sum(v * v, axis=1))
        M = m.sum()
        ex, s1 = 0.0, []
        for k in ks:
            ph = np.exp(1j * (2 * np.pi / L) * (r @ np.array(k, float)))
            j = (m * ph) @ v
            jj = float(np.sum(np.abs(j) ** 2))
            ex += jj - th
            if sum(abs(c) for c in k) == 1:
                s1.append(jj / th)
                Sn.append(abs(np.sum(ph)) ** 2 / len(m))
        u2 = 2 * ex / M ** 2
        T1 = np.sum(m[typ == 1] * np.sum(v[typ == 1] ** 2, axis=1)) / (3 * np.sum(typ == 1))
        T2 = np.sum(m[typ == 2] * np.sum(v[typ == 2] ** 2, axis=1)) / (3 * np.sum(typ == 2))
        m1 = m[typ == 1][0]
        m2 = m[typ == 2][0]
        S1.append(sum(s1) / len(s1))
        dR.append(m1 * u2 / 3 / T1 - m2 * u2 / 3 / T2)
        Fl.append(M * u2 / (3 * len(m) * (np.sum(m * np.sum(v * v, axis=1)) / (3 * len(m)))))
    n = len(S1)
    ms = sum(S1) / n
    md = sum(dR) / n
    es = math.sqrt(sum((x - ms) ** 2 for x in S1) / (n * (n - 1)))
    ed = math.sqrt(sum((x - md) ** 2 for x in dR) / (n * (n - 1)))
    flow.S_nn = sum(Sn) / len(Sn)      # density structure factor of shell 1 (mean)
    # the flows' share f of the kinetic energy (mean, standard error)
    mf = sum(Fl) / n
    flow.f = (mf, math.sqrt(sum((x - mf) ** 2 for x in Fl) / (n * (n - 1))))
    return ms, es, md, ed


def theory(mix, phi, alpha, M):
    _, mu, s1 = [m for m in MIXTURES if m[0] == mix][0]
    immix = os.environ.get("IMMIX", "bin/immix")
    cmd = [immix, "hcs", "-collision", "hard_spheres", "-d", "3", "-mu", "%g" % mu, "-x1", "0.5",
           "-diameters", "%g,1" % s1, "-alpha", "%.6f" % alpha, "-packing_fraction", "%g" % phi,
           "-sonine_order", str(M)]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    lines = [l for l in out.split("\n") if l and not l.startswith("#")]
    h = lines[0].split("\t")
    v = lines[1].split("\t")
    T1 = float(v[h.index("T_1")])
    T2 = float(v[h.index("T_2")])
    return T1 / T2, float(v[h.index("lambda")])


def wfit(xs, ys, es):
    """weighted straight line y = a + b x: a, its error, chi^2."""
    w = [1 / e ** 2 for e in es]
    S = sum(w)
    Sx = sum(wi * x for wi, x in zip(w, xs))
    Sy = sum(wi * y for wi, y in zip(w, ys))
    Sxx = sum(wi * x * x for wi, x in zip(w, xs))
    Sxy = sum(wi * x * y for wi, x, y in zip(w, xs, ys))
    D = S * Sxx - Sx * Sx
    a = (Sxx * Sy - Sx * Sxy) / D
    b = (S * Sxy - Sx * Sy) / D
    chi2 = sum(wi * (y - a - b * x) ** 2 for wi, x, y in zip(w, xs, ys))
    return a, math.sqrt(Sxx / D), b, chi2


def combine(vals):
    """runs (mean, err) -> mean of the run means; error the larger of sqrt(sum err^2)/n (the runs'
    batch errors) and the standard error of the run means (the batch errors miss the slow
    long-wave flows; docs/enskog_md.md)."""
    n = len(vals)
    m = sum(v[0] for v in vals) / n
    e = math.sqrt(sum(v[1] ** 2 for v in vals)) / n
    if n > 1:
        e = max(e, math.sqrt(sum((v[0] - m) ** 2 for v in vals) / (n * (n - 1))))
    return m, e


def table(out):
    with open(os.path.join(out, "e2.txt")) as f:
        e = float(f.read().split()[0])
    plan_rows = [l.rstrip("\n").split("\t") for l in open(os.path.join(out, "plan.tsv"))][1:]
    runs = {}
    lines = []
    lines.append("# per run: tag, blocks, T1/T2 +- err, lambda +- err (10 batch means), flow S(k1), "
                 "flow shift of T1/T1 - T2/T2")
    for p in plan_rows:
        t, mix, phi, tcnu, seed, N = p[0], p[1], float(p[2]), float(p[3]), int(p[4]), int(p[5])
        log = os.path.join(out, t + ".log")
        if not os.path.exists(log):
            continue
        (r, re), (l, le), info, nb = run_stats(log)
        S, Se, dR, dRe = flow(os.path.join(out, t + ".dump"), N // 2)
        f, fe = flow.f
        # flow-corrected: T_i minus m_i <u^2>/3 (first order in dR); lambda x (1 - f)^(-3/2) (the
        # dissipation follows the thermal T, the measured T includes the flow energy)
        rc = (r * (1 - dR), math.hypot(re * (1 - dR), r * dRe))
        lc = (l * (1 - f) ** -1.5, math.hypot(le, l * 1.5 * fe) * (1 - f) ** -1.5)
        runs.setdefault((mix, phi, tcnu, N), []).append(((r, re), (l, le), (S, Se), (dR, dRe), (flow.S_nn, 0.0), rc, lc, (f, fe)))
        lines.append("# %s\t%d\t%.5f +- %.5f\t%.5f +- %.5f\t%.3f +- %.3f\t%.5f +- %.5f" % (t, nb, r, re, l, le, S, Se, dR, dRe))
    res = []
    verdicts = []
    res.append("# restitution of the contact model (two-particle test, phase mean): e = %.5f" % e)
    res.append("# S_k1: long-wave current |j_k|^2 / sum m^2 v^2 (1 without velocity correlations), flow_dR: the shift of"
               " T1/T1 - T2/T2 by the flows of the 13 longest waves, S_nn: density structure factor at k = 2 pi/L"
               " (equilibrium hard spheres, Carnahan-Starling, k -> 0: %s)" % ", ".join(
                   "%.3f at phi = %g" % ((1 - p) ** 4 / ((1 + 2 * p) ** 2 - p ** 3 * (4 - p)), p) for p in PHIS))
    res.append("# flow_f: the flows' share of the kinetic energy (13 longest waves); *_fc: flow-corrected, T_i - m_i <u^2>/3"
               " and lambda (1 - flow_f)^(-3/2)")
    res.append("mix\tphi\tN\ttcnu\tnseeds\tT1_T2\tT1_T2_err\tlambda\tlambda_err\tS_k1\tflow_dR\tS_nn\tflow_f\tT1_T2_fc\tT1_T2_fc_err\tlambda_fc\tlambda_fc_err")
    for k in sorted(runs):
        c = runs[k]
        r = combine([x[0] for x in c])
        l = combine([x[1] for x in c])
        S = combine([x[2] for x in c])
        d = combine([x[3] for x in c])
        sn = sum(x[4][0] for x in c) / len(c)
        fl = combine([x[7] for x in c])
        rc = combine([x[5] for x in c])
        lc = combine([x[6] for x in c])
        res.append("%s\t%g\t%d\t%g\t%d\t%.5f\t%.5f\t%.5f\t%.5f\t%.3f\t%.5f\t%.3f\t%.5f\t%.5f\t%.5f\t%.5f\t%.5f" % (k[0], k[1], k[3], k[2], len(c), r[0], r[1], l[0], l[1], S[0], d[0], sn, fl[0], rc[0], rc[1], lc[0], lc[1]))
    res.append("")
    res.append("# t_c -> 0: weighted straight line through the three t_c (N = %d), intercept MD0 +- err (statistical,"
               " slope free); sys = |MD0 - weighted mean of the three| (what the extrapolation moved); chi2 of"
               " the line (1 dof); z = (MD0 - theory)/err" % (4 * NCELL ** 3))
    res.append("mix\tphi\tquantity\tMD0\terr\tsys\tchi2\tM0\tz0\tM1\tz1\tM2\tz2")
    for mix, _, _ in MIXTURES:
        for phi in PHIS:
            pts = [(tcnu, runs[(mix, phi, tcnu, 4 * NCELL ** 3)]) for tcnu in TCNU if (mix, phi, tcnu, 4 * NCELL ** 3) in runs]
            if len(pts) < 3:
                continue
            th = [theory(mix, phi, e, M) for M in (0, 1, 2)]
            for qi, qn, ti in ((0, "T1_T2", 0), (1, "lambda", 1), (5, "T1_T2_flowcorr", 0), (6, "lambda_flowcorr", 1)):
                xs = [p[0] for p in pts]
                vals = [combine([x[qi] for x in p[1]]) for p in pts]
                a, ae, b, chi2 = wfit(xs, [v[0] for v in vals], [v[1] for v in vals])
                # the t_c-independent alternative: the weighted mean of the three
                w = [1 / v[1] ** 2 for v in vals]
                c = sum(wi * v[0] for wi, v in zip(w, vals)) / sum(w)
                sys_ = abs(a - c)
                s = ae
                row = "%s\t%g\t%s\t%.5f\t%.5f\t%.5f\t%.2f" % (mix, phi, qn, a, ae, sys_, chi2)
                for t in th:
                    row += "\t%.5f\t%+.1f" % (t[ti], (a - t[ti]) / s)
                res.append(row)
                verdicts.append("RESULT md-hcs %s phi=%g %s: MD (t_c -> 0) %.5f +- %.5f (sys %.5f) vs Maxwellian %.5f "
                                "(z %+.1f), first Sonine %.5f (z %+.1f)" % (mix, phi, qn, a, ae, sys_, th[0][ti],
                                (a - th[0][ti]) / s, th[1][ti], (a - th[1][ti]) / s))
    res.append("")
    res.append("# low-density anchor: line through the two t_c (exact), error propagated")
    res.append("mix\tphi\tquantity\tMD0\terr\tM0\tz0\tM1\tz1\tM2\tz2")
    pts = [(tcnu, runs.get((mix, phi, tcnu, 4 * NCELL ** 3))) for mix, phi, tcnu in ANCHOR]
    if all(p[1] for p in pts):
        mix, phi = ANCHOR[0][0], ANCHOR[0][1]
        th = [theory(mix, phi, e, M) for M in (0, 1, 2)]
        (x1, c1), (x2, c2) = pts
        for qi, qn in ((0, "T1_T2"), (1, "lambda")):
            (y1, e1), (y2, e2) = combine([x[qi] for x in c1]), combine([x[qi] for x in c2])
            a = (x2 * y1 - x1 * y2) / (x2 - x1)
            ae = math.sqrt((x2 * e1) ** 2 + (x1 * e2) ** 2) / (x2 - x1)
            row = "%s\t%g\t%s\t%.5f\t%.5f" % (mix, phi, qn, a, ae)
            for t in th:
                row += "\t%.5f\t%+.1f" % (t[qi], (a - t[qi]) / ae)
            res.append(row)
            z = (a - th[1][qi]) / ae
            verdicts.append("%s md-hcs anchor %s phi=%g %s (seeds %s): MD %.5f +- %.5f vs first Sonine %.5f (|z| = %.2f)"
                            % ("PASS" if abs(z) <= 3 else "FAIL", mix, phi, qn, ",".join(str(x) for x in SEEDS),
                               a, ae, th[1][qi], abs(z)))
    text = "\n".join(lines + res + [""] + verdicts) + "\n"
    with open(os.path.join(out, "md_hcs.tsv"), "w") as f:
        f.write(text)
    print(text, end="")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        raise SystemExit(__doc__)
    cmd, arg = sys.argv[1], sys.argv[2]
    if cmd == "plan":
        plan(arg)
    elif cmd == "e2":
        e2(arg)
    elif cmd == "parse":
        (r, re), (l, le), info, nb = run_stats(arg, int(sys.argv[3]) if len(sys.argv) > 3 else 10)
        print("blocks %d N %d n %.6g T1/T2 %.6f +- %.6f lambda %.6f +- %.6f" % (nb, info["N"], info["n"], r, re, l, le))
    elif cmd == "flow":
        print("S_k1 %.4f +- %.4f flow_dR %.5f +- %.5f" % flow(arg, 0))
    elif cmd == "table":
        table(arg)
    else:
        raise SystemExit(__doc__)
