"""SPH boundary treatments, registered by name (``solver.sph.boundary``).

A boundary is a :class:`Boundary` subclass with a ``name``; defining the subclass registers it
(``BOUNDARIES``), and the options model accepts its name from then on. What a boundary may change,
each through one method or attribute (the defaults are plain DBC's):

* ``fit_bed``: generation lowers the water columns onto the bed line (mDBC takes the water to
  dp/2 of its surface, so the lattice's gap would let the still water sink);
* ``extra_arrays(particles)``: per-particle arrays it keeps in the state (permuted and
  checkpointed with the particles), e.g. the ghost offsets;
* ``wrap(evaluator, run)``: the force evaluation it wraps (e.g. boundary densities from ghost
  nodes after every neighbour rebuild);
* ``viscous_factor()``: the factor on the viscous terms between fluid and boundary particles;
* ``attributes()``: what it writes into the results' attributes;
* ``honours``: the options only this boundary acts on, each with why (``wall_function`` needs
  mDBC's ghost nodes): the options model refuses them with any other boundary.

This module and the variants' own modules import no numba: their kernels are imported when
``wrap`` runs, so that validating a case stays light. ``docs/extending.md`` adds one.
"""
from __future__ import annotations

from typing import ClassVar

BOUNDARIES: dict[str, type["Boundary"]] = {}


class Boundary:
    name: ClassVar[str] = ""
    description: ClassVar[str] = ""
    honours: ClassVar[dict[str, str]] = {}
    fit_bed: ClassVar[bool] = False

    def __init_subclass__(cls, **kw):
        super().__init_subclass__(**kw)
        if cls.name:
            BOUNDARIES[cls.name] = cls

    def __init__(self, options):
        self.options = options

    def viscous_factor(self) -> float:
        return self.options.viscosity.boundary_factor

    def extra_arrays(self, particles) -> dict:
        return {}

    def wrap(self, evaluator, run):
        return evaluator

    def attributes(self) -> dict:
        return {}


def boundary_names() -> list[str]:
    return list(BOUNDARIES)


def make_boundary(options) -> Boundary:
    return BOUNDARIES[options.boundary](options)


from . import dbc, mdbc  # noqa: E402,F401  (the built-in variants register themselves)
