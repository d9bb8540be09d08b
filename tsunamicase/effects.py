"""The closed vocabulary of effects and what each depends on.

An effect is something a case can ask for (a measurement, a physical term, a
structural response, a reference run). Plugins declare which effects they provide
(their ``manifest.toml``); the planner closes a case's requests over the
dependencies below and picks one provider per effect. A plugin may add effects of its own
(its manifest's ``[effects."name"]``): :func:`vocabulary` is this list plus theirs.

``term``: a physical term of the fluid model (a viscosity, a correction) or a way of reading it (a
sensor), which a fluid plugin may not have; the planner leaves such an effect out, with a note,
instead of failing.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Effect:
    name: str
    description: str
    depends: tuple[str, ...] = ()
    term: bool = False


_LIST = [
    Effect("flow.free_surface", "free-surface flow of the water in the tank"),
    Effect("flow.wave_paddle", "a moving piston paddle generating waves", ("flow.free_surface",)),
    Effect("flow.viscosity.artificial", "Monaghan artificial viscosity", ("flow.free_surface",), term=True),
    Effect("flow.viscosity.laminar_sps", "laminar viscosity with SPS turbulence", ("flow.free_surface",), term=True),
    Effect("flow.density_diffusion", "delta-SPH density diffusion", ("flow.free_surface",), term=True),
    Effect("flow.wall_function", "the walls' shear from the smooth-wall law of the wall", ("flow.free_surface",),
           term=True),
    Effect("flow.tensile_correction", "Monaghan's artificial pressure against the tensile instability",
           ("flow.free_surface",), term=True),
    Effect("flow.riemann", "pressure and continuity fluxes from a low-dissipation Riemann solver (Zhang, Hu & "
           "Adams 2017)", ("flow.free_surface",), term=True),
    Effect("flow.particle_shifting", "particle shifting: fluid particles moved down the gradient of the particle "
           "concentration after each step (Lind et al. 2012)", ("flow.free_surface",), term=True),
    Effect("flow.damping_zone", "passive wave absorption: the fluid's velocity reduced in zones (Altomare et al. "
           "2017)", ("flow.free_surface",), term=True),
    Effect("probe.pressure", "pressure at named points and on face panels", ("flow.free_surface",)),
    Effect("probe.sensor", "pressure read as a transducer does: averaged over its face and over each sampling "
           "interval", ("probe.pressure",), term=True),
    Effect("probe.elevation", "free-surface elevation at gauges", ("flow.free_surface",)),
    Effect("probe.runup", "run-up: how high the water stands up a vertical face", ("flow.free_surface",)),
    Effect("probe.velocity", "velocity at probes", ("flow.free_surface",)),
    Effect("probe.front", "surge-front position", ("flow.free_surface",)),
    Effect("load.surface_pressure", "pressure panels on a structure's faces (the input of FE)", ("probe.pressure",)),
    Effect("load.surface_force", "force on structure faces, sum of panel p*A", ("load.surface_pressure",)),
    Effect("structure.response", "transient structural response to the surface pressures"),
    Effect("structure.modes", "natural frequencies and mode shapes of a structure"),
    Effect("reference.openfoam", "the same scene run in OpenFOAM interFoam as a cross-check"),
    Effect("reference.design_codes", "design-code loads from the simulated bore",
           ("probe.elevation", "probe.velocity", "load.surface_force")),
    Effect("output.snapshots", "VTK snapshots of the particles/fields", ("flow.free_surface",)),
]

EFFECTS: dict[str, Effect] = {e.name: e for e in _LIST}


def vocabulary(plugins: dict | None = None) -> dict[str, Effect]:
    """The core's effects and those the plugins' manifests add (a name the core has keeps its own)."""
    out = dict(EFFECTS)
    for info in (plugins or {}).values():
        for name, d in info.effects.items():
            out.setdefault(name, Effect(name, str(d.get("description", "")), tuple(d.get("depends", ())),
                                        bool(d.get("term", False))))
    return out


def closure(names, vocab: dict[str, Effect] | None = None) -> list[str]:
    """All effects needed by ``names``, dependencies first."""
    vocab = EFFECTS if vocab is None else vocab
    out: list[str] = []

    def visit(n):
        if n in out:
            return
        for d in vocab[n].depends:
            visit(d)
        out.append(n)

    for n in names:
        visit(n)
    return out
