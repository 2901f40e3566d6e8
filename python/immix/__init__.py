"""immix: exact kinetic theory of granular mixtures of inelastic Maxwell particles.

A thin ctypes binding over libimmix.so (include/immix/flat.h); numpy arrays in and out, all
state points of a call computed by one library call (ImmixFlatHCSMany, ImmixFlatTransportMany).

    import numpy as np, immix
    hcs = immix.hcs(d=3, masses=[1, 2, 5], x=[0.2, 0.3, 0.5], alpha=0.9)
    hcs["lambda"], hcs["T"]                      # cooling exponent, T_i/T per species
    tr = immix.transport(d=3, masses=[1, 2, 5], x=[[0.2, 0.3, 0.5], [0.1, 0.3, 0.6]], alpha=0.9)
    tr["D_ij"], tr["eta"], tr["kappa"]           # arrays over the state points

Units of every output: n = T = m_s = nu = 1 (m_s: mass of the last species).
The library is found through $IMMIX_LIBRARY, then next to this package in a build tree
(build/lib), then in the installed prefix (lib/), then by the system's loader.
"""
import ctypes
import ctypes.util
import os

import numpy as np

__all__ = ["hcs", "transport", "spectrum", "spatial", "dsmc", "enskog_closure", "ImmixError", "library_path"]


class ImmixError(RuntimeError):
    """A computation refused its input or failed; the message is immix's one line."""


def _candidates():
    env = os.environ.get("IMMIX_LIBRARY")
    if env:
        yield env
    here = os.path.dirname(os.path.abspath(__file__))
    for rel in ("../../build/lib/libimmix.so", "../../../libimmix.so", "../../libimmix.so"):
        yield os.path.normpath(os.path.join(here, rel))
    found = ctypes.util.find_library("immix")
    if found:
        yield found


def _load():
    for mpi in ("libmpi.so", ctypes.util.find_library("mpi")):
        if mpi:
            try:  # Open MPI's plugins need libmpi's symbols global
                ctypes.CDLL(mpi, mode=ctypes.RTLD_GLOBAL)
                break
            except OSError:
                pass
    for path in _candidates():
        if path and (os.path.exists(path) or not os.path.dirname(path)):
            try:
                return ctypes.CDLL(path, mode=ctypes.RTLD_GLOBAL), path
            except OSError:
                continue
    raise ImmixError("libimmix.so not found: build immix (make) or set IMMIX_LIBRARY")


_lib, library_path = _load()
_dp = ctypes.POINTER(ctypes.c_double)
_ip = ctypes.POINTER(ctypes.c_int)
_lib.ImmixFlatInitialize.argtypes = [ctypes.POINTER(ctypes.c_void_p)]
_lib.ImmixFlatLastError.argtypes = [ctypes.c_void_p]
_lib.ImmixFlatLastError.restype = ctypes.c_char_p
_lib.ImmixFlatHCS.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int, _dp, _dp, _dp, _dp]
_lib.ImmixFlatTransport.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int, _dp, _dp, _dp, _dp, _ip]
_lib.ImmixFlatTransportSize.argtypes = [ctypes.c_int]
_lib.ImmixFlatHCSModel.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_int, _dp, _dp, _dp, _dp, _dp]
_lib.ImmixFlatTransportModel.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_int, _dp, _dp, _dp, _dp, _dp, _ip]
_lib.ImmixFlatDSMC.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_int, _dp, _dp, _dp, _dp,
                               ctypes.c_int, ctypes.c_int, ctypes.c_double, ctypes.c_double, ctypes.c_ulong, _dp]
_lib.ImmixFlatSpectrumSize.argtypes = [ctypes.c_int, ctypes.c_int]
_lib.ImmixFlatSpectrum.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int, _dp, _dp, _dp, ctypes.c_int, ctypes.c_int,
                                   _ip, _dp, _dp, _ip]
_lib.ImmixFlatHCSMany.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_int, ctypes.c_int, _dp, _dp, _dp, _dp, _dp, _ip]
_lib.ImmixFlatEnskogClosure.argtypes = [ctypes.c_void_p, ctypes.c_int, _dp, _dp, _dp, ctypes.c_int, _dp, _dp, _dp]
_lib.ImmixFlatSpatialModes.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int, _dp, _dp, _dp, ctypes.c_int, ctypes.c_int,
                                       ctypes.c_int, _dp, _ip, _ip, _dp]
_lib.ImmixFlatTransportMany.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_int, ctypes.c_int, _dp, _dp, _dp, _dp, _dp, _ip, _ip]

_ctx = ctypes.c_void_p()
if _lib.ImmixFlatInitialize(ctypes.byref(_ctx)):
    raise ImmixError("ImmixFlatInitialize failed")

HCS_NSCALAR = 3          # lambda, xi, fourth (include/immix/flat.h)
STATUS = {0: "ok", 1: "diverges", 2: "does not exist"}


def _upper(alpha, s):
    """alpha: a number, the s(s+1)/2 upper-triangle entries, or an s x s matrix."""
    a = np.asarray(alpha, dtype=float)
    if a.ndim == 0:
        return np.full(s * (s + 1) // 2, float(a))
    if a.ndim == 2:
        if a.shape != (s, s):
            raise ImmixError("restitution matrix must be %d x %d, got %s" % (s, s, a.shape))
        return a[np.triu_indices(s)].copy()
    if a.size != s * (s + 1) // 2:
        raise ImmixError("restitution: %d values given, %d species need %d" % (a.size, s, s * (s + 1) // 2))
    return a.astype(float).copy()


def _dim(d):
    """d: an integer (Python or NumPy, not bool) that fits the library's C int; checked here,
    before ctypes would silently truncate 2.9 to 2 or wrap 2**32 + 3 to 3."""
    if isinstance(d, (bool, np.bool_)) or not isinstance(d, (int, np.integer)):
        raise ImmixError("dimension d must be an integer, got %r (%s)" % (d, type(d).__name__))
    if not -2**31 <= int(d) < 2**31:
        raise ImmixError("dimension d = %d is out of range (the library's int; dimensions are small positive integers)" % int(d))
    return int(d)


def _points(masses, x, alpha):
    """Broadcast masses (s), fractions (s, or npoints x s; a 1-d x of a binary mixture is x_1)
    and restitution to arrays of state points."""
    m = np.asarray(masses, dtype=float)
    if m.ndim > 1:
        raise ImmixError("masses must be a number or a 1-d array of s values, got shape %s" % (m.shape,))
    m = np.atleast_1d(m)
    s = m.size
    if s < 1:
        raise ImmixError("masses: no species given")
    xs = np.asarray(x, dtype=float)
    if xs.ndim > 2:
        raise ImmixError("mole fractions must be s values or an npoints x s array, got shape %s" % (xs.shape,))
    if np.asarray(alpha).ndim > 2:
        raise ImmixError("restitution must be a number, s(s+1)/2 values or an s x s matrix, got shape %s" % (np.asarray(alpha).shape,))
    if s == 2 and xs.ndim <= 1 and (xs.ndim == 0 or xs.size != 2):
        xs = np.stack([np.atleast_1d(xs), 1 - np.atleast_1d(xs)], axis=-1)
    xs = np.atleast_2d(xs)
    if xs.shape[-1] != s:
        raise ImmixError("mole fractions: %d per point given, %d species" % (xs.shape[-1], s))
    return s, m, xs, _upper(alpha, s)


def _ptr(a):
    return a.ctypes.data_as(_dp)


def _check(rc):
    if rc:
        raise ImmixError(_lib.ImmixFlatLastError(_ctx).decode() or "immix error %d" % rc)


def _model(collision, diameters, s):
    """None for the plain path, else (model name as bytes, diameters array or None)."""
    if collision == "maxwell" and diameters is None:
        return None
    sg = None
    if diameters is not None:
        sg = np.ascontiguousarray(np.asarray(diameters, dtype=float))
        if sg.size != s:
            raise ImmixError("diameters: %d values given, %d species" % (sg.size, s))
    return str(collision).encode(), sg


def _many(n, s, m, xs, a, md):
    """The per-point arrays of the library's one-call path (include/immix/flat.h *Many): masses,
    restitution and diameters repeated for each of the n points, C-contiguous."""
    mm = np.ascontiguousarray(np.tile(m, n))
    xx = np.ascontiguousarray(xs, dtype=float).reshape(-1)
    aa = np.ascontiguousarray(np.tile(a, n))
    sg = None if md is None or md[1] is None else np.ascontiguousarray(np.tile(md[1], n))
    return mm, xx, aa, sg


def hcs(d, masses, x, alpha, collision="maxwell", diameters=None):
    """Homogeneous cooling state at each state point: dict of arrays
    lambda, xi, fourth_exists (npoints), p, T, Lambda4 (npoints x s).
    collision: "maxwell" (default, plain IMM) or "maxwell_improved" (docs/collision_models.md;
    time unit 1/nu_HS), diameters: s values (default equal)."""
    dd = _dim(d)
    s, m, xs, a = _points(masses, x, alpha)
    md = _model(collision, diameters, s)
    n = xs.shape[0]
    mm, xx, aa, sg = _many(n, s, m, xs, a, md)
    out = np.empty((n, HCS_NSCALAR + 3 * s))
    err = np.zeros(n, dtype=np.intc)
    _check(_lib.ImmixFlatHCSMany(_ctx, None if md is None else md[0], dd, s, n, _ptr(mm), _ptr(xx), _ptr(aa),
                                 None if sg is None else _ptr(sg), _ptr(out), err.ctypes.data_as(_ip)))
    return {"lambda": out[:, 0], "xi": out[:, 1], "fourth_exists": out[:, 2] > 0,
            "p": out[:, 3:3 + s], "T": out[:, 3 + s:3 + 2 * s], "Lambda4": out[:, 3 + 2 * s:]}


def _transport_layout(s):
    """(name, shape) of the flat transport record (include/immix/flat.h)."""
    return (("D_ij", (s, s - 1)), ("Dp_i", (s,)), ("DT_i", (s,)), ("eta", ()), ("eta_i", (s,)),
            ("Dpp_j", (s - 1,)), ("L", ()), ("kappa", ()), ("kappa_i", (s,)))


def transport(d, masses, x, alpha, collision="maxwell", diameters=None):
    """Navier-Stokes coefficients at each state point, any number of species s
    (docs/multicomponent.md): D_ij (npoints x s x (s-1)), Dp_i, DT_i, eta_i, kappa_i
    (npoints x s), Dpp_j (npoints x (s-1)), eta, L, kappa (npoints), status per point
    (mass, viscosity, heat); collision and diameters as in hcs().  Binary mixtures also get the seed's names D, Dp, Dprime,
    Dpp (docs/transport.md: D = mu D_11, Dp = Dp_1, D' = DT_1, D'' = Dpp_1)."""
    dd = _dim(d)
    s, m, xs, a = _points(masses, x, alpha)
    md = _model(collision, diameters, s)
    n = xs.shape[0]
    size = _lib.ImmixFlatTransportSize(s)
    mm, xx, aa, sg = _many(n, s, m, xs, a, md)
    out = np.empty((n, size))
    st = np.zeros((n, 3), dtype=np.intc)
    err = np.zeros(n, dtype=np.intc)
    _check(_lib.ImmixFlatTransportMany(_ctx, None if md is None else md[0], dd, s, n, _ptr(mm), _ptr(xx), _ptr(aa),
                                       None if sg is None else _ptr(sg), _ptr(out), st.ctypes.data_as(_ip),
                                       err.ctypes.data_as(_ip)))
    res, off = {}, 0
    for name, shape in _transport_layout(s):
        w = int(np.prod(shape)) if shape else 1
        res[name] = out[:, off:off + w].reshape((n,) + shape)
        off += w
    res["status"] = [tuple(STATUS[v] for v in row) for row in st]
    if s == 2:
        mu = m[0] / m[1]
        res.update(D=mu * res["D_ij"][:, 0, 0], Dp=res["Dp_i"][:, 0], Dprime=res["DT_i"][:, 0], Dpp=res["Dpp_j"][:, 0])
    return res


def _count(v, name, lo, hi):
    """an integer argument in [lo, hi] (not bool), checked before ctypes could truncate it"""
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, (int, np.integer)):
        raise ImmixError("%s must be an integer, got %r" % (name, v))
    if not lo <= int(v) <= hi:
        raise ImmixError("%s = %d is out of range [%d, %d]" % (name, int(v), lo, hi))
    return int(v)


def dsmc(d, masses, x, alpha, N=20000, replicas=8, tau_equil=50.0, tau_sample=200.0, seed=1,
         collision="maxwell", diameters=None):
    """Homogeneous DSMC of s species at one state point (immix/dsmc_multi.h; the replicas run one
    after the other): dict with lambda, lambda_err, rate, rate_err (collisions per particle per
    tau), collisions_per_second, and per species (arrays of s) N, T, T_err, Lambda4, Lambda4_err,
    a2, a2_err; errors are standard errors over the independent replicas (seeds seed + r).
    collision: "maxwell" (plain IMM) or "hard_spheres" (time unit 1/nu_HS, lambda = -zeta*)."""
    dd = _dim(d)
    s, m, xs, a = _points(masses, x, alpha)
    if xs.shape[0] != 1:
        raise ImmixError("dsmc: one state point per call (x of shape (%d, %d) given)" % xs.shape)
    md = _model(collision, diameters, s)
    n, r = _count(N, "N", 2, 2**31 - 1), _count(replicas, "replicas", 2, 100000)
    sd = _count(seed, "seed", 0, 2**31 - 1)
    out = np.empty(5 + 7 * s)
    xk = np.ascontiguousarray(xs[0])
    _check(_lib.ImmixFlatDSMC(_ctx, None if md is None else md[0], dd, s, _ptr(m), _ptr(xk), _ptr(a),
                              None if md is None or md[1] is None else _ptr(md[1]), n, r,
                              float(tau_equil), float(tau_sample), sd, _ptr(out)))
    sp = out[5:].reshape(s, 7)
    return {"lambda": out[0], "lambda_err": out[1], "rate": out[2], "rate_err": out[3],
            "collisions_per_second": out[4], "N": sp[:, 0].astype(int), "T": sp[:, 1], "T_err": sp[:, 2],
            "Lambda4": sp[:, 3], "Lambda4_err": sp[:, 4], "a2": sp[:, 5], "a2_err": sp[:, 6]}


def spectrum(d, masses, x, alpha, degree=4):
    """Eigenvalues of the linearised scaled Boltzmann operator about the HCS (plain IMM,
    docs/spectrum.md), moments of degree <= degree, at one state point: dict of arrays re, im
    (units nu), degree, ell, hydrodynamic (bool), multiplicity."""
    dd = _dim(d)
    s, m, xs, a = _points(masses, x, alpha)
    if xs.shape[0] != 1:
        raise ImmixError("spectrum: one state point per call (x of shape (%d, %d) given)" % xs.shape)
    q = _count(degree, "degree", 0, 60)
    nmax = _lib.ImmixFlatSpectrumSize(s, q)
    re, im, info = np.empty(nmax), np.empty(nmax), np.zeros(4 * nmax, dtype=np.intc)
    nm = ctypes.c_int(0)
    xk = np.ascontiguousarray(xs[0])
    _check(_lib.ImmixFlatSpectrum(_ctx, dd, s, _ptr(m), _ptr(xk), _ptr(a), q, nmax, ctypes.byref(nm), _ptr(re), _ptr(im),
                                  info.ctypes.data_as(_ip)))
    n, inf = nm.value, info.reshape(-1, 4)
    return {"re": re[:n], "im": im[:n], "degree": inf[:n, 0].copy(), "ell": inf[:n, 1].copy(),
            "hydrodynamic": inf[:n, 2] > 0, "multiplicity": inf[:n, 3].copy()}


_SPATIAL_MAXMODES, _SPATIAL_NVALUES = 16 + 8 + 1, 5  # IMMIX_FLAT_SPATIAL_MAXMODES, _NVALUES (flat.h)
_SPATIAL_NAMES = ("diffusion", "density", "momentum", "temperature", "shear")


def spatial(d, masses, x, alpha, k, degree=4, sector="longitudinal"):
    """Hydrodynamic modes of the linearised Boltzmann hierarchy at wave numbers k (plain IMM,
    docs/spatial.md; the rows of `immix spatial`): k an increasing array of k l (units of the
    inverse mean free path), moments of degree <= degree, sector "longitudinal" or "transverse".
    Returns a dict: k (nk), mode (list of nk lists of labels), and arrays of shape (nk, nmodes):
    re, im (units nu), s0 (exact k = 0 value), ns_re, ns_im (Navier-Stokes, NaN where that
    prediction is not available)."""
    dd = _dim(d)
    s, m, xs, a = _points(masses, x, alpha)
    if xs.shape[0] != 1:
        raise ImmixError("spatial: one state point per call (x of shape (%d, %d) given)" % xs.shape)
    q = _count(degree, "degree", 1, 14)
    sectors = {"longitudinal": 0, "transverse": 1}
    if sector not in sectors:
        raise ImmixError("spatial: sector must be 'longitudinal' or 'transverse', got %r" % (sector,))
    kk = np.ascontiguousarray(np.atleast_1d(np.asarray(k, dtype=float)))
    if kk.ndim != 1 or kk.size < 1:
        raise ImmixError("spatial: k must be a number or a 1-d array of wave numbers, got shape %s" % (kk.shape,))
    nk = kk.size
    nmodes = np.zeros(nk, dtype=np.intc)
    code = np.full(nk * _SPATIAL_MAXMODES, -1, dtype=np.intc)
    out = np.full(nk * _SPATIAL_MAXMODES * _SPATIAL_NVALUES, np.nan)
    xk = np.ascontiguousarray(xs[0])
    _check(_lib.ImmixFlatSpatialModes(_ctx, dd, s, _ptr(m), _ptr(xk), _ptr(a), q, sectors[sector], nk, _ptr(kk),
                                      nmodes.ctypes.data_as(_ip), code.ctypes.data_as(_ip), _ptr(out)))
    n = int(nmodes.max())
    if int(nmodes.min()) != n:
        raise ImmixError("spatial: the number of hydrodynamic modes changes with k (%d to %d)" % (int(nmodes.min()), n))
    v = out.reshape(nk, _SPATIAL_MAXMODES, _SPATIAL_NVALUES)[:, :n, :]
    c = code.reshape(nk, _SPATIAL_MAXMODES)[:, :n]
    return {"k": kk, "mode": [[_SPATIAL_NAMES[i] for i in row] for row in c], "re": v[:, :, 0].copy(),
            "im": v[:, :, 1].copy(), "s0": v[:, :, 2].copy(), "ns_re": v[:, :, 3].copy(), "ns_im": v[:, :, 4].copy()}


def enskog_closure(sigma, rho_s, alpha, phi, T):
    """The Enskog closure for CFD codes (GHD, first Sonine, d = 3; docs/enskog.md), SI units, over
    a field of cells in one call: sigma[s] diameters [m], rho_s[s] material densities [kg/m^3],
    alpha restitution (a number, or the upper triangle a11, a12, ..., ass), phi volume fractions
    of shape (ncell, s) (or (ncell,) for one species), T granular temperature per cell [J]
    (energy per particle).  Returns a dict of arrays over the cells: p [Pa], eta and bulk [Pa s],
    lambda [1/(m s)] (q = -lambda grad T), zeta0 [1/s], zetaU, and DT [m^2/s] and T_i [J] of
    shape (ncell, s).  A cell without solids gives zeros."""
    sg = np.ascontiguousarray(np.atleast_1d(np.asarray(sigma, dtype=float)))
    rs = np.ascontiguousarray(np.atleast_1d(np.asarray(rho_s, dtype=float)))
    s = sg.shape[0]
    if sg.ndim != 1 or rs.shape != (s,):
        raise ImmixError("enskog_closure: sigma and rho_s must be 1-d arrays of the same length s")
    a = _upper(alpha, s)
    ph = np.asarray(phi, dtype=float)
    if ph.ndim == 1 and s == 1:
        ph = ph.reshape(-1, 1)
    if ph.ndim != 2 or ph.shape[1] != s:
        raise ImmixError("enskog_closure: phi must have shape (ncell, %d), got %r" % (s, ph.shape))
    ph = np.ascontiguousarray(ph)
    n = ph.shape[0]
    tt = np.ascontiguousarray(np.broadcast_to(np.asarray(T, dtype=float), (n,)))
    w = 6 + 2 * s
    out = np.empty(n * w)
    _check(_lib.ImmixFlatEnskogClosure(_ctx, s, _ptr(sg), _ptr(rs), _ptr(a), n, _ptr(ph), _ptr(tt), _ptr(out)))
    o = out.reshape(n, w)
    return {"p": o[:, 0].copy(), "eta": o[:, 1].copy(), "bulk": o[:, 2].copy(), "lambda": o[:, 3].copy(),
            "zeta0": o[:, 4].copy(), "zetaU": o[:, 5].copy(), "DT": o[:, 6:6 + s].copy(), "T_i": o[:, 6 + s:].copy()}
