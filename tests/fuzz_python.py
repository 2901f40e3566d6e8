"""Seeded fuzz of the Python module (tests/fuzz.sh): random state points, models and
malformed arguments through immix.hcs / immix.transport.  Every call either returns arrays
without NaN or raises ImmixError with a one-line message; anything else is a failure.
usage: fuzz_python.py SEED CALLS; prints "RESULT sets errors python" or FUZZFAIL lines."""
import os
import random
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import immix  # noqa: E402

seed, calls = int(sys.argv[1]), int(sys.argv[2])
rng = random.Random(seed)
sets = errors = 0
for i in range(calls):
    s = rng.choice([1, 2, 2, 3, 4, 6])
    d = rng.choice([1, 2, 3, 3, 5, 8, 0, 9, 2**32 + 3, 2**40, 2.9, -1])
    m = [10 ** rng.uniform(-3, 3) for _ in range(s)]
    npts = rng.choice([1, 2, 4])
    x = np.array([[rng.random() + 1e-3 for _ in range(s)] for _ in range(npts)])
    x /= x.sum(axis=1, keepdims=True)
    if rng.random() < 0.1:
        x = x.reshape((npts, s, 1))
    if rng.random() < 0.05:
        x = x[:, :max(1, s - 1)]
    alpha = rng.choice([rng.uniform(0, 1), 1.0, 0.0, [rng.uniform(0, 1)] * (s * (s + 1) // 2), 1.5])
    coll = rng.choice(["maxwell", "maxwell", "maxwell_improved"])
    fn = rng.choice([immix.hcs, immix.transport])
    what = "%s(d=%r, s=%d, npts=%d, x shape %s, alpha=%r, collision=%s)" % (fn.__name__, d, s, npts, x.shape, alpha, coll)
    try:
        r = fn(d, m, x, alpha, collision=coll)
    except immix.ImmixError as e:
        if "\n" in str(e) or not str(e):
            print("FUZZFAIL python: error without one line (%r): %s" % (str(e), what))
        errors += 1
        continue
    except Exception as e:  # noqa: BLE001 (the point: anything but ImmixError is a failure)
        print("FUZZFAIL python: %s: %s: %s" % (type(e).__name__, e, what))
        continue
    bad = [k for k, v in r.items() if isinstance(v, np.ndarray) and v.dtype.kind == "f" and np.isnan(v).any()]
    if bad:
        print("FUZZFAIL python: NaN in %s: %s" % (bad, what))
        continue
    sets += npts
print("RESULT %d %d python" % (sets, errors))
