"""Memoisation of the kernel factories: one compilation per configuration and process."""
from __future__ import annotations

import functools

import numpy as np

from .jit import parallel_wanted


def _freeze(v):
    if isinstance(v, np.ndarray):
        return ("__nd__", v.dtype.str, v.shape, tuple(v.ravel().tolist()))
    if isinstance(v, (list, tuple)):
        return tuple(_freeze(x) for x in v)
    if isinstance(v, (np.floating, np.integer)):
        return v.item()
    return v


def memoize_factory(fn):
    """Cache a ``make_*`` factory on its (frozen) arguments, so equal configurations share the
    same jitted functions (and their compilation)."""
    cache: dict = {}

    @functools.wraps(fn)
    def wrapper(*args, **kw):
        key = (tuple(_freeze(a) for a in args), tuple(sorted((k, _freeze(v)) for k, v in kw.items())),
               parallel_wanted())  # a factory built for one thread compiled its kernels serial (jit.py)
        try:
            return cache[key]
        except KeyError:
            pass
        except TypeError:          # unhashable argument: build without caching
            return fn(*args, **kw)
        out = fn(*args, **kw)
        cache[key] = out
        return out

    wrapper.cache_clear = cache.clear
    return wrapper
