"""The explicit FE solver stays stable where it is hardest: a stiff-soft member mix stepped just
under its critical step, and the same step 1.1 x over it as the breakage that must fail.

A cantilever strip 0.6 m long, 50 mm wide, clamped at its base: the lower half steel 5 mm thick
(E 200 GPa), the upper half timber 12 mm thick (E 10 GPa) - a 20 : 1 stiffness contrast in one
mesh, whose critical step the steel's elements set while the timber carries most of the motion.
A uniform pressure of 1 kPa is applied at t = 0 and held. Undamped, the run must keep (bounds from
measurement, in the comments): finite displacements, the energy budget (kinetic + strain never
above the work of the load by more than 1 %: the central-difference scheme conserves a shadow
energy, it makes none), and the tip within twice its static deflection (a step load's dynamic
amplification is at most 2 for a linear system), over 12 first-mode periods.
"""
from __future__ import annotations

import numpy as np
import pytest
from tsunamicase_fem.assembly import build_model
from tsunamicase_fem.bcs import fixed_mask, named_sets
from tsunamicase_fem.explicit import LoadSet, critical_step
from tsunamicase_fem.loads import column, pressure_pattern
from tsunamicase_fem.materials import Material, ShellSection
from tsunamicase_fem.mesh import append, merge_nodes, rectangle
from tsunamicase_fem.modal import modes, static
from tsunamicase_fem.transient import TransientOptions, run_transient

pytestmark = [pytest.mark.xdist_group("fem_stiff_soft"), pytest.mark.heavy(25)]

STEEL = Material.isotropic(200e9, 0.3, 7850.0)
TIMBER = Material.isotropic(10e9, 0.3, 500.0)
L, B, P = 0.6, 0.05, 1000.0


@pytest.fixture(scope="module")
def strip():
    lower = rectangle(B, L / 2, nx=2, ny=10, e1=(0, -1, 0), e2=(0, 0, 1), origin=(0, B, 0), section="steel")
    upper = rectangle(B, L / 2, nx=2, ny=10, e1=(0, -1, 0), e2=(0, 0, 1), origin=(0, B, L / 2),
                      section="timber")
    m = merge_nodes(append(lower, upper))
    mod = build_model(m, {"steel": ShellSection.single(STEEL, 0.005), "timber": ShellSection.single(TIMBER, 0.012)},
                      {})
    mod.fixed = fixed_mask(mod.ndof, m.nodes, [("zmin", "fixed")], named_sets(m.nodes))
    # one of the two columns of shells loaded, so that the load twists the strip too: under a uniform
    # load on one column of shells the modes that limit the step were never excited (their load
    # component exactly 0, a dense eigensolve shows) and 1.3 x critical ran; here the highest
    # excited mode allows 1.086 x the critical step (4.7365e-6 s: power iteration and dense agree)
    d, v = column(*pressure_pattern(mod, np.r_[0:10, 20:30]))
    load = LoadSet.from_columns([0.0, 1.0], [[P], [P]], [(d, v)])
    tip = np.nonzero(np.isclose(m.nodes[:, 2], L))[0]
    u_static = static(mod, load.force(0.0, mod.ndof))[6 * tip].mean()
    freqs, _ = modes(mod, 2)
    dt_crit = critical_step(mod, power_iters=2000)["dt_power"]
    return mod, load, tip, u_static, 1.0 / freqs[0], dt_crit


def broken(res, tip, u_static) -> list[str]:
    out = []
    if res.status != "completed":
        out.append(f"status {res.status}: {res.message}")
    if not np.all(np.isfinite(res.displacement)):
        out.append("non-finite displacement")
        return out
    excess = (res.kinetic + res.strain - res.work).max() / max(res.work.max(), 1e-300)
    if excess > 0.01:
        out.append(f"energy above the load's work by {excess:.3g} of it")
    amp = np.abs(res.displacement[:, tip, 0].mean(axis=1)).max() / abs(u_static)
    if amp > 2.05:
        out.append(f"tip at {amp:.3f} x its static deflection")
    return out


def _run(strip, factor):
    mod, load, tip, us, T1, dt_crit = strip
    return run_transient(mod, load, 12 * T1, T1 / 20,
                         TransientOptions(dt=factor * dt_crit, guard=False, power_iters=0))


def test_stiff_soft_strip_just_under_its_critical_step(strip):
    # measured: completed (105,120 steps), kinetic + strain never above the work (max excess 0.0, at
    # t = 0), tip 2.0008 x static
    res = _run(strip, 0.95)
    assert broken(res, strip[2], strip[3]) == []


def test_breakage_the_step_over_critical_fails(strip):
    # measured: diverged at t = 0.0020 s (1.05 x still completes: the highest excited mode's limit)
    res = _run(strip, 1.1)
    assert broken(res, strip[2], strip[3])
