"""mDBC (English et al. 2021): boundary densities from ghost nodes mirrored into the fluid
(``ghost_evaluator.py`` gathers them, ``kernels/ghost.py`` and ``kernels/wall_density.py`` compute
them); with it, the wall function and the own-pressure floor."""
from __future__ import annotations

from . import Boundary


class MDBC(Boundary):
    name = "mdbc"
    description = "density from a ghost node mirrored into the fluid (English et al. 2021)"
    honours = {"wall_function": "the shear is applied at its ghost nodes", "mdbc_own_pressure": ""}
    fit_bed = True

    def viscous_factor(self) -> float:
        # the wall function replaces the viscous terms between fluid and boundary particles
        return 0.0 if self.options.wall_function else self.options.viscosity.boundary_factor

    def extra_arrays(self, particles) -> dict:
        return {"ghost": particles.ghost}

    def wrap(self, evaluator, run):
        from .ghost_evaluator import GhostDensityEvaluator

        o = self.options
        return GhostDensityEvaluator(evaluator, dim=run.scene.dim, kernel=o.kernel, h=run.h, rho0=run.scene.rho0,
                                     c0=run.c0, g=run.scene.g, periodic_axis=run.grid.periodic_axis,
                                     period=run.grid.period, order=o.mdbc_order,
                                     wall_function="flow.wall_function" in run.effects, nu=run.scene.nu,
                                     dp=run.scene.dp, own_pressure=o.mdbc_own_pressure)

    def attributes(self) -> dict:
        o = self.options
        return {"mdbc_order": int(o.mdbc_order), "wall_function": int(o.wall_function),
                "mdbc_own_pressure": int(o.mdbc_own_pressure)}
