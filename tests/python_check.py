"""Checks of the Python binding (run by tests/cli_python.sh): values against bin/immix's
tables (the C path), exact limits, vectorisation, and errors as ImmixError."""
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import immix  # noqa: E402

npass = nfail = 0


def check(name, cond, detail=""):
    global npass, nfail
    if cond:
        npass += 1
    else:
        nfail += 1
    print("%s %s%s" % ("PASS" if cond else "FAIL", name, (": " + detail) if detail else ""))


def table(cmd, opts):
    out = subprocess.run(["bin/immix", cmd] + opts.split(), capture_output=True, text=True, check=True).stdout
    rows = [l.split("\t") for l in out.splitlines() if not l.startswith("#")]
    return [dict(zip(rows[0], r)) for r in rows[1:]]


# HCS and transport at a sweep of x1 equal bin/immix's tables (12 digits printed)
x1 = np.linspace(0.05, 0.95, 7)
rows = table("hcs", "-d 2 -mu 3.5 -alpha11 0.7 -alpha22 0.9 -alpha12 0.8 -sweep x1 -sweep_min 0.05 -sweep_max 0.95 -sweep_n 7")
h = immix.hcs(2, [3.5, 1.0], x1, [[0.7, 0.8], [0.8, 0.9]])
dl = max(abs(h["lambda"][k] - float(rows[k]["lambda"])) / abs(float(rows[k]["lambda"])) for k in range(7))
check("hcs lambda = bin/immix hcs over 7 points", dl < 1e-10, "max rel diff %.2e" % dl)
dg = max(abs(h["T"][k, 0] / h["T"][k, 1] - float(rows[k]["gamma"])) / float(rows[k]["gamma"]) for k in range(7))
check("hcs T1/T2 = gamma of bin/immix hcs", dg < 1e-10, "max rel diff %.2e" % dg)
check("hcs p1* + p2* = 1", np.allclose(h["p"].sum(axis=1), 1, atol=1e-14, rtol=0))
check("hcs: x_i T_i/T sum to 1", np.allclose((h["T"] * np.stack([x1, 1 - x1], 1)).sum(axis=1), 1, atol=1e-13, rtol=0))
rows = table("transport", "-d 3 -mu 4 -alpha 0.8 -sweep x1 -sweep_min 0.1 -sweep_max 0.9 -sweep_n 5")
t = immix.transport(3, [4, 1], np.linspace(0.1, 0.9, 5), 0.8)
for name in ("D", "Dp", "Dprime", "eta", "Dpp", "L", "kappa"):
    diff = max(abs(t[name][k] - float(rows[k][name])) / max(abs(float(rows[k][name])), 1e-300) for k in range(5))
    check("transport %s = bin/immix transport over 5 points" % name, diff < 1e-10, "max rel diff %.2e" % diff)
check("transport status ok", all(s == ("ok", "ok", "ok") for s in t["status"]))
# elastic limit: D = D0 = d p/(2 mbar nu) exactly (seed eq. 5.1), no cooling
mu = 2.5
t = immix.transport(3, [mu, 1], 0.3, 1.0)
D0 = 3 / (2 * mu / (1 + mu))
check("elastic D = D0", abs(t["D"][0] / D0 - 1) < 1e-12, "D/D0 = %.15g" % (t["D"][0] / D0))
h = immix.hcs(3, [mu, 1], 0.3, 1.0)
check("elastic lambda = 0 and T_i = T", abs(h["lambda"][0]) < 1e-14 and np.allclose(h["T"], 1, atol=1e-13, rtol=0))
# masses in any unit: rescaled to m_s = 1
h2 = immix.hcs(3, [5.0, 2.0], 0.3, 1.0)
check("masses (5, 2) = (2.5, 1)", np.allclose(h2["T"], h["T"], rtol=1e-14, atol=0))
# three species: the table of bin/immix (-species 3) and the splitting symmetry
rows = table("transport", "-species 3 -masses 1,2,5 -x 0.2,0.3,0.5 -alpha 0.9")
t3 = immix.transport(3, [1, 2, 5], [0.2, 0.3, 0.5], 0.9)
diff = max(abs(t3["D_ij"][0, i, j] - float(rows[0]["D_%d%d" % (i + 1, j + 1)])) / abs(float(rows[0]["D_%d%d" % (i + 1, j + 1)]))
           for i in range(3) for j in range(2))
check("ternary D_ij = bin/immix transport -species 3", diff < 1e-10, "max rel diff %.2e" % diff)
check("ternary kappa = bin/immix", abs(t3["kappa"][0] / float(rows[0]["kappa"]) - 1) < 1e-10)
h3 = immix.hcs(3, [1, 2, 5], [[0.2, 0.3, 0.5], [0.0, 0.5, 0.5]], 0.9)
check("ternary hcs: two points, sum p = 1", h3["p"].shape == (2, 3) and np.allclose(h3["p"].sum(axis=1), 1, atol=1e-14, rtol=0))
# splitting: species 1 of a binary mixture into two identical halves leaves kappa, eta, lambda
tb = immix.transport(3, [2.5, 1], 0.3, [[0.7, 0.8], [0.8, 0.9]])
ts = immix.transport(3, [2.5, 2.5, 1], [0.1, 0.2, 0.7], [0.7, 0.7, 0.8, 0.7, 0.8, 0.9])
for name in ("eta", "kappa", "L"):
    check("splitting 2 -> 3 leaves %s" % name, abs(ts[name][0] / tb[name][0] - 1) < 1e-12, "%.15g vs %.15g" % (ts[name][0], tb[name][0]))
# collision models (docs/collision_models.md): the improved model = bin/immix -collision maxwell_improved
rows = table("transport", "-species 3 -masses 1,2,5 -x 0.2,0.3,0.5 -alpha 0.9 -diameters 1,1.5,2 -collision maxwell_improved")
ti = immix.transport(3, [1, 2, 5], [0.2, 0.3, 0.5], 0.9, collision="maxwell_improved", diameters=[1, 1.5, 2])
check("improved ternary kappa = bin/immix -collision maxwell_improved", abs(ti["kappa"][0] / float(rows[0]["kappa"]) - 1) < 1e-10)
hi = immix.hcs(3, [1, 1], 0.3, 0.8, collision="maxwell_improved")
want = -8 * np.sqrt(np.pi) / 3 * np.sqrt(2) * (1 - 0.64) / 4
check("improved, equal species: lambda = -K_3 sqrt2 (1-alpha^2)/4", abs(hi["lambda"][0] / want - 1) < 1e-12, "%.15g vs %.15g" % (hi["lambda"][0], want))
try:
    immix.hcs(3, [2, 1], 0.3, 0.8, collision="no_such")
    check("unknown collision model refused", False, "no error")
except immix.ImmixError as e:
    check("unknown collision model refused: %s" % e, "registered" in str(e) and "\n" not in str(e))
# bad input: one-line errors as ImmixError
for args, text in (((3, [2, 1], [0.3, 0.6], 0.9), "sum to 1"), ((3, [2, -1], 0.3, 0.9), "mass"),
                   ((3, [2, 1], 0.3, 1.5), "restitution"), ((9, [2, 1], 0.3, 0.9), "dimension")):
    try:
        immix.hcs(*args)
        check("bad input %s refused" % (args,), False, "no error")
    except immix.ImmixError as e:
        check("bad input refused: %s" % e, text in str(e) and "\n" not in str(e))
# integer ranges and array shapes checked before the library is called (issue 19, item 6)
for args, kw, text in (((2**32 + 3, [2, 1], 0.3, 0.9), {}, "out of range"), ((2.9, [2, 1], 0.3, 0.9), {}, "must be an integer"),
                       ((2**40, [2, 1], 0.3, 0.9), {}, "out of range"), ((True, [2, 1], 0.3, 0.9), {}, "must be an integer"),
                       ((3, [2, 1], np.full((2, 2, 2), 0.5), 0.9), {}, "shape (2, 2, 2)"),
                       ((3, [[2, 1]], 0.3, 0.9), {}, "1-d array"), ((3, [2, 1], 0.3, np.full((2, 2, 2), 0.9)), {}, "restitution must be")):
    for fn in (immix.hcs, immix.transport):
        try:
            fn(*args, **kw)
            check("%s%s refused" % (fn.__name__, str(args)[:60]), False, "no error")
        except immix.ImmixError as e:
            check("%s: bad argument refused: %s" % (fn.__name__, e), text in str(e) and "\n" not in str(e), str(e))
check("numpy integer d accepted", abs(immix.hcs(np.int64(3), [2, 1], 0.3, 0.9)["lambda"][0] - immix.hcs(3, [2, 1], 0.3, 0.9)["lambda"][0]) == 0)
# one library call for all points (ImmixFlatTransportMany) = the per-point C calls, bit for bit
xs = np.column_stack([np.linspace(0.05, 0.4, 9), np.full(9, 0.3)])
xs = np.column_stack([xs, 1 - xs.sum(axis=1)])
tv = immix.transport(3, [1, 2, 5], xs, 0.85)
size = immix._lib.ImmixFlatTransportSize(3)
worst = 0
for k in range(9):
    one, st = np.empty(size), np.zeros(3, dtype=np.intc)
    m, a, xk = np.array([1.0, 2, 5]), np.full(6, 0.85), np.ascontiguousarray(xs[k])
    rc = immix._lib.ImmixFlatTransport(immix._ctx, 3, 3, immix._ptr(m), immix._ptr(xk), immix._ptr(a), immix._ptr(one), st.ctypes.data_as(immix._ip))
    flat = np.concatenate([np.atleast_1d(tv[n][k]).ravel() for n, _ in immix._transport_layout(3)])
    worst = max(worst, 0 if rc == 0 and np.array_equal(flat, one) else 1)
check("transport over 9 points in one library call = 9 per-point C calls, bit for bit", worst == 0)
try:
    immix.hcs(3, [1, 2, 5], [[0.2, 0.3, 0.5], [0.2, 0.3, 0.9], [0.1, 0.2, 0.7]], 0.9)
    check("a bad point among many refused", False, "no error")
except immix.ImmixError as e:
    check("a bad point among many: refused naming it: %s" % e, str(e).startswith("point 1: ") and "\n" not in str(e), str(e))
# the spectrum: the program's table of immix spectrum -species 3, mode by mode
sp = immix.spectrum(3, [1, 2, 5], [0.2, 0.3, 0.5], 0.8, degree=4)
rows = table("spectrum", "-species 3 -masses 1,2,5 -x 0.2,0.3,0.5 -alpha 0.8 -degree 4 -table_digits 17")
same = len(rows) == len(sp["re"]) and all(float(r["re"]) == sp["re"][k] and float(r["im"]) == sp["im"][k] and int(r["degree"]) == sp["degree"][k]
                                          and int(r["ell"]) == sp["ell"][k] and (r["kind"] == "hydrodynamic") == sp["hydrodynamic"][k] for k, r in enumerate(rows))
check("spectrum() = immix spectrum -species 3 -degree 4, %d modes, digit for digit" % len(sp["re"]), same)
# spatial modes: the program's hydro table of immix spatial, row by row (ternary and binary,
# both sectors); the NS columns "-" where not available are NaN here
def num(v):
    return float("nan") if v == "-" else float(v)


for opts, args in (("-species 3 -masses 1,2,5 -x 0.2,0.3,0.5 -alpha 0.8", (3, [1, 2, 5], [0.2, 0.3, 0.5], 0.8)),
                   ("-mu 2 -x1 1e-3 -alpha11 0.9 -alpha12 0.9 -alpha22 0.6 -d 2", (2, [2, 1], 1e-3, [0.9, 0.9, 0.6]))):
    for sec in ("longitudinal", "transverse"):
        kk = [0.0, 0.15, 0.3]
        opts_d = opts if " -d " in opts else opts + " -d 3"
        rows = table("spatial", "%s -spatial_degree 4 -spatial_sector %s -k_min 0 -k_max 0.3 -k_n 3 -table_digits 17" % (opts_d, sec))
        r = immix.spatial(args[0], args[1], args[2], args[3], k=kk, degree=4, sector=sec)
        flat = [(kk[j], r["mode"][j][h], r["re"][j, h], r["im"][j, h], r["ns_re"][j, h], r["ns_im"][j, h]) for j in range(3) for h in range(len(r["mode"][j]))]
        same = len(rows) == len(flat) and all(float(w["k"]) == f[0] and w["mode"] == f[1] and float(w["re"]) == f[2] and float(w["im"]) == f[3]
                                              and (num(w["ns_re"]) == f[4] or (np.isnan(f[4]) and w["ns_re"] == "-"))
                                              and (num(w["ns_im"]) == f[5] or (np.isnan(f[5]) and w["ns_im"] == "-")) for w, f in zip(rows, flat))
        check("spatial(%s, %s) = immix spatial %s, %d rows digit for digit" % (opts.split()[0], sec, sec, len(rows)), same)
        check("spatial(%s, %s): re = s0 at k = 0" % (opts.split()[0], sec), np.allclose(r["re"][0], r["s0"][0], rtol=0, atol=1e-13))
for bad, text in (({"sector": "full"}, "sector"), ({"k": [0.2, 0.1]}, "increasing"), ({"degree": 0}, "degree")):
    try:
        immix.spatial(3, [1, 2, 5], [0.2, 0.3, 0.5], 0.8, **dict({"k": [0.1]}, **bad))
        check("spatial %s refused" % bad, False, "no error")
    except immix.ImmixError as e:
        check("spatial: bad argument refused: %s" % e, text in str(e) and "\n" not in str(e), str(e))
# the DSMC: the program's statistics, digit for digit, with the same parameters and seed
for c in ("maxwell", "hard_spheres"):
    ds = immix.dsmc(3, [1, 2, 5], [0.2, 0.3, 0.5], 0.8, N=3000, replicas=3, tau_equil=5, tau_sample=10, seed=21, collision=c)
    rows = table("dsmc", "-species 3 -masses 1,2,5 -x 0.2,0.3,0.5 -alpha 0.8 -N 3000 -replicas 3 -tau_equil 5 -tau_sample 10 -seed 21 -collision %s -table_digits 17" % c)
    r0 = rows[0]
    same = all(abs(ds["T"][k] / float(r0["T_%d" % (k + 1)]) - 1) < 1e-15 and abs(ds["a2_err"][k] - float(r0["a2_%d_err" % (k + 1)])) <= 1e-15 * abs(ds["a2_err"][k]) for k in range(3))
    same = same and abs(ds["lambda"] / float(r0["lambda"]) - 1) < 1e-15 and abs(ds["lambda_err"] / float(r0["lambda_err"]) - 1) < 1e-15
    check("dsmc(%s) = immix dsmc -species 3 -collision %s (same seed; T_k, a2_k errors, lambda and its error)" % (c, c), same and ds["N"].sum() == 3000)
for bad, text in (({"replicas": 1}, "replicas"), ({"N": 2.5}, "N must be an integer"), ({"collision": "maxwell_improved"}, "DSMC kernel")):
    try:
        immix.dsmc(3, [1, 2, 5], [0.2, 0.3, 0.5], 0.8, **bad)
        check("dsmc %s refused" % bad, False, "no error")
    except immix.ImmixError as e:
        check("dsmc: bad argument refused: %s" % e, text in str(e) and "\n" not in str(e), str(e))
# the Enskog closure over a field of cells (immix.enskog_closure, SI): one species, pressure
# p = n T (1 + 2 (1 + alpha) phi chi), chi = (1 - phi/2)/(1 - phi)^3 (Carnahan-Starling),
# n = 6 phi/(pi sigma^3), written out here; a binary field: shapes, a cell without solids = 0
phi1 = np.linspace(0.01, 0.5, 1000)
sg, rho, al, Tg = 1e-3, 2500.0, 0.9, 2e-7
ec = immix.enskog_closure([sg], [rho], al, phi1, Tg)
nn = 6 * phi1 / (np.pi * sg ** 3)
pcs = nn * Tg * (1 + 2 * (1 + al) * phi1 * (1 - phi1 / 2) / (1 - phi1) ** 3)
dp = np.max(np.abs(ec["p"] / pcs - 1))
check("enskog_closure: one species p = n T (1 + 2 (1+alpha) phi chi_CS) over 1000 cells", dp < 1e-12, "max rel diff %.2e" % dp)
check("enskog_closure: one species T_i = T", np.allclose(ec["T_i"][:, 0], Tg, rtol=1e-14, atol=0))
phi2 = np.array([[0.1, 0.2], [0.0, 0.0], [0.3, 0.05]])
eb = immix.enskog_closure([1e-3, 2e-3], [2500, 1500], [0.9, 0.85, 0.8], phi2, [1e-7, 1e-7, 3e-7])
check("enskog_closure: binary field shapes, the empty cell is zero", eb["DT"].shape == (3, 2) and eb["p"][1] == 0 and eb["eta"][1] == 0 and eb["p"][0] > 0 and eb["eta"][2] > 0)
try:
    immix.enskog_closure([1e-3], [2500], 0.9, [-0.1], 1e-7)
    check("enskog_closure: negative phi refused", False, "no error")
except immix.ImmixError as e:
    check("enskog_closure: negative phi refused: %s" % e, "phi" in str(e) and "\n" not in str(e))
print("python_check: %d passed, %d failed" % (npass, nfail))
sys.exit(1 if nfail else 0)
