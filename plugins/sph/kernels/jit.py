"""The decorator of the kernels a factory builds: ``numba.njit`` with an on-disk cache that works
for closures.

numba caches a closure under a hash of its cells' pickled contents, and a jitted function in a cell
pickles with a fresh uuid in every process: the cache of a factory's kernel (which closes over the
jitted terms it composes) would never be hit again. :class:`StableCache` keys it instead on a
fingerprint of everything the compiled code depends on: the function's bytecode and constants, the
globals it names, its cells' values, and, recursively, the same of every function or jitted
function among them. Two processes building the same configuration then share one compilation in
``__pycache__`` (measured in docs/sph.md, "Compilation"); a change to any code a kernel inlines
changes its key (and an edit of the file holding the factory empties the index, as numba does). A
value that cannot be fingerprinted exactly is pickled: at worst a miss, never a wrong hit.

``TSUNAMICASE_NUMBA_CACHE=0`` turns the disk cache off (each process compiles, as before).
"""
from __future__ import annotations

import hashlib
import os
import pickle
import types

import numba
import numpy as np
from numba.core.caching import FunctionCache
from numba.core.dispatcher import Dispatcher

ENABLED = os.environ.get("TSUNAMICASE_NUMBA_CACHE", "1") != "0"


def fingerprint(obj, memo: dict | None = None):
    """A nested tuple of plain values that changes whenever ``obj``'s compiled code would."""
    memo = {} if memo is None else memo
    key = id(obj)
    if key in memo:
        return memo[key]
    memo[key] = ("cycle",)
    if isinstance(obj, Dispatcher):
        out = ("jit", fingerprint(obj.py_func, memo), repr(sorted(obj.targetoptions.items())))
    elif isinstance(obj, types.FunctionType):
        code = obj.__code__
        names = tuple((n, fingerprint(obj.__globals__[n], memo)) for n in code.co_names if n in obj.__globals__)
        cells = tuple(fingerprint(c.cell_contents, memo) for c in (obj.__closure__ or ()))
        out = ("function", obj.__module__, obj.__qualname__, fingerprint(code, memo), names, cells)
    elif isinstance(obj, types.CodeType):
        out = ("code", obj.co_code, tuple(fingerprint(c, memo) for c in obj.co_consts), obj.co_names)
    elif isinstance(obj, types.ModuleType):
        out = ("module", obj.__name__)
    elif isinstance(obj, (tuple, list, frozenset)):
        out = (type(obj).__name__, tuple(fingerprint(x, memo) for x in obj))
    elif isinstance(obj, np.ndarray):
        out = ("ndarray", obj.dtype.str, obj.shape, obj.tobytes())
    elif obj is None or isinstance(obj, (bool, int, float, complex, str, bytes, np.generic)):
        out = (type(obj).__name__, repr(obj))
    elif isinstance(obj, type):
        out = ("type", obj.__module__, obj.__qualname__, repr(getattr(obj, "_fields", None)))
    else:
        out = ("pickle", pickle.dumps(obj))
    memo[key] = out
    return out


def digest(fn) -> str:
    return hashlib.sha256(repr(fingerprint(fn)).encode()).hexdigest()


class StableCache(FunctionCache):
    """numba's cache of ``py_func`` with the index keyed on ``key`` (its fingerprint's digest)."""

    def __init__(self, py_func, key: str):
        super().__init__(py_func)
        self._key = key

    def _index_key(self, sig, codegen):
        return (sig, codegen.magic_tuple(), self._key)


def parallel_wanted() -> bool:
    """Whether a kernel declared parallel is compiled so now: only where numba may run more than one
    thread. With one (``--threads 1``, each pytest-xdist worker on 2 cores) a parallel loop runs on one
    thread anyway, and numba's parallel passes double the compilation: the rates kernel 6.7 s against
    3.2 s serial, the run as fast (4.45 s and 4.12-4.50 s, a dam break of 1,658 particles, 2,233 steps,
    this 2-core machine)."""
    return numba.get_num_threads() > 1


def kernel(**options):
    """``@kernel(parallel=True)``: ``numba.njit(**options)`` cached on disk under :class:`StableCache`;
    ``parallel`` only where :func:`parallel_wanted` (the factories' memo keys hold that too).

    The function's qualified name gets its fingerprint's digest: numba names a compiled function's
    symbols by qualified name, types and a per-process counter, so two configurations of one
    factory compiled in two processes could carry the same symbol, and loading both from the cache
    into a third made one call the other's code (a 2-D then a 3-D run in one process crashed). The
    options are part of the digest: a serial and a parallel build of one kernel are cached apart."""
    if options.get("parallel") and not parallel_wanted():
        options = {**options, "parallel": False}

    def decorate(fn):
        if not ENABLED:
            return numba.njit(**options)(fn)
        key = hashlib.sha256(f"{digest(fn)} {sorted(options.items())!r}".encode()).hexdigest()
        fn.__qualname__ = f"{fn.__qualname__}_{key[:16]}"
        dispatcher = numba.njit(**options)(fn)
        dispatcher._cache = StableCache(fn, key)
        return dispatcher
    return decorate
