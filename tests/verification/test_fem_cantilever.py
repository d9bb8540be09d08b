"""Explicit dynamics of a suddenly loaded cantilever strip (issue 5 tolerances).

A steel strip 0.5 m long, 50 mm wide, 5 mm thick (10 x 1 shells), clamped at its base and
loaded at t = 0 by a uniform pressure that is then held. For an undamped linear system the
response is u(t) = sum_i phi_i (phi_i . f) / w_i^2 (1 - cos w_i t): the tip oscillates about
the static deflection with the first period, peaking at twice it (within the small
contribution of the higher modes). References: the static solve and the modal analysis of
the same discrete model; the damping ratio from the logarithmic decrement.
"""

import logging
import math

import numpy as np
import pytest

from tests.helpers.targets import tolerance

from tsunamicase_fem.assembly import build_model
from tsunamicase_fem.bcs import fixed_mask, named_sets
from tsunamicase_fem.explicit import LoadSet, critical_step, rayleigh
from tsunamicase_fem.loads import column, pressure_pattern
from tsunamicase_fem.materials import Material, ShellSection
from tsunamicase_fem.mesh import rectangle
from tsunamicase_fem.modal import modes, static
from tsunamicase_fem.transient import TransientOptions, run_transient

# the module-scoped run is computed once: its tests go to one xdist worker (pyproject: --dist loadgroup)
pytestmark = pytest.mark.xdist_group("fem_cantilever")

STEEL = Material.isotropic(180e9, 0.3, 7850.0)
L, B, T, P = 0.5, 0.05, 0.005, 1000.0


@pytest.fixture(scope="module")
def strip():
    m = rectangle(B, L, nx=1, ny=10, e1=(0, -1, 0), e2=(0, 0, 1), origin=(0, B, 0))
    mod = build_model(m, {"plate": ShellSection.single(STEEL, T)}, {})      # explicit mass (rotary scaled)
    mod.fixed = fixed_mask(mod.ndof, m.nodes, [("zmin", "fixed")], named_sets(m.nodes))
    d, v = column(*pressure_pattern(mod, np.arange(m.n_shells)))
    load = LoadSet.from_columns([0.0, 1.0], [[P], [P]], [(d, v)])
    tip = np.nonzero(np.isclose(m.nodes[:, 2], L))[0]
    f = load.force(0.0, mod.ndof)
    u_static = static(mod, f)[6 * tip].mean()
    freqs, shapes = modes(mod, 6)
    return mod, load, tip, u_static, freqs, shapes, f


def _tip(res, tip):
    return res.displacement[:, tip, 0].mean(axis=1)


def _crossings(t, y):
    s = np.nonzero((y[:-1] < 0) & (y[1:] >= 0))[0]
    return t[s] - y[s] * (t[s + 1] - t[s]) / (y[s + 1] - y[s])


@pytest.fixture(scope="module")
def undamped(strip):
    mod, load, tip, us, freqs, *_ = strip
    T1 = 1.0 / freqs[0]
    return run_transient(mod, load, 50 * T1, T1 / 25)


def test_peak_is_twice_static_and_matches_modal_superposition(strip, undamped):
    mod, load, tip, us, freqs, shapes, f = strip
    x = _tip(undamped, tip)
    # measured +1.0 % (the higher modes add to mode 1)
    assert abs(x.max() / (2 * us) - 1) < tolerance("cantilever_peak")
    # the same discrete model by modal superposition (all 6 lowest modes; the rest static)
    w = 2 * np.pi * freqs
    t = undamped.time
    q = (shapes @ f) / w ** 2                        # modal static amplitudes (mass-normalised shapes)
    dofs = 6 * tip
    dyn = ((1 - np.cos(np.outer(t, w))) * q) @ shapes[:, dofs]
    residual = us - (q @ shapes[:, dofs]).mean()
    ref = dyn.mean(axis=1) + residual
    assert np.abs(x - ref).max() < 2e-3 * us         # measured 2.5e-4 of the static deflection


def test_period_within_1_percent_of_mode_1(strip, undamped):
    mod, load, tip, us, freqs, *_ = strip
    tc = _crossings(undamped.time, _tip(undamped, tip) - us)
    period = np.diff(tc).mean()
    assert abs(period * freqs[0] - 1) < 0.01         # measured -7e-5
    # and against the modal analysis with the physical rotary inertia
    f_phys = modes(mod.with_mass(0.0), 1)[0][0]
    assert abs(period * f_phys - 1) < 0.01          # measured +0.19 %


def test_energy_drift_under_1_percent_over_50_periods(undamped):
    E = undamped.kinetic + undamped.strain - undamped.work
    assert np.abs(E).max() < 0.01 * undamped.strain.max()     # measured 5.5e-8
    assert len(undamped.time) == 50 * 25 + 1


@pytest.mark.parametrize("kind,freqs_factor", [("mass", (1.0,)), ("rayleigh", (1.0, 5.0))])
def test_damping_ratio_from_logarithmic_decrement(strip, kind, freqs_factor):
    mod, load, tip, us, freqs, *_ = strip
    zeta = 0.02
    alpha, beta = rayleigh(zeta, [freqs[0] * k for k in freqs_factor], kind)
    T1 = 1.0 / freqs[0]
    n_per = 12 if kind == "mass" else 6
    res = run_transient(mod, load, n_per * T1, T1 / 40, TransientOptions(alpha=alpha, beta=beta, power_iters=0))
    y = _tip(res, tip) - us
    peaks = [y[i] for i in range(1, len(y) - 1) if y[i] > y[i - 1] and y[i] >= y[i + 1] and y[i] > 0]
    delta = np.log(peaks[0] / peaks[-1]) / (len(peaks) - 1)
    measured = delta / math.sqrt(4 * math.pi ** 2 + delta ** 2)
    assert abs(measured / zeta - 1) < 0.05, measured      # measured: mass +0.8 %, rayleigh +1.2 %


def test_critical_step_guard(strip, caplog):
    """1.05 x the critical step diverges in a raw run; the guarded run reduces the step."""
    mod, load, tip, us, freqs, *_ = strip
    info = critical_step(mod, power_iters=2000)
    dt_crit = info["dt_power"]                 # the estimate of the true limit (from above)
    assert info["dt_element"] <= dt_crit       # Irons: the element bound is on the safe side
    raw = run_transient(mod, load, 4200 * dt_crit, 210 * dt_crit, TransientOptions(dt=1.05 * dt_crit, guard=False,
                                                                                 power_iters=0))
    assert raw.status == "diverged" and math.isclose(raw.dt, 1.05 * dt_crit)   # measured: within 200 steps
    assert "at node" in raw.message
    ok = run_transient(mod, load, 4000 * dt_crit, 200 * dt_crit, TransientOptions(dt=0.98 * info["dt_element"],
                                                                                guard=False, power_iters=0))
    assert ok.status == "completed" and np.abs(ok.displacement).max() < 3 * abs(us)
    with caplog.at_level(logging.WARNING):
        guarded = run_transient(mod, load, 4000 * dt_crit, 200 * dt_crit, TransientOptions(dt=1.05 * dt_crit))
    assert guarded.status == "completed" and guarded.dt < dt_crit
    assert any("reduced" in r.message for r in caplog.records)
