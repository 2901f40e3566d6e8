#!/bin/sh
# The Python binding (python/immix over build/lib/libimmix.so): tests/python_check.py.
cd "$(dirname "$0")/.." || exit 1
PY=${PYTHON:-/usr/bin/python3}
[ -x "$PY" ] || PY=python3
exec "$PY" tests/python_check.py
