"""Natural frequencies of the validation plates of Jacinto et al. (2002) (THESIS_FACTS,
"Structural models") against Leissa's clamped-plate values and the beam formula.

Plate B: 0.95 x 0.95 m x 0.9 mm steel (E = 180 GPa, nu = 0.3, rho = 7850), clamped on all
edges. Leissa (1969, Vibration of Plates, NASA SP-160) clamped square: omega a^2 sqrt(rho t/D)
= 35.985, 73.394 (twice), 108.22, 131.58, 132.20. Tolerances from issue 5: 1 % of Leissa on
the finest thesis mesh (2.5 cm), 2 % of the thesis's FE values. The thesis values
(8.32/17.14/25.23/31.32 Hz) sit above Leissa's by 0.5/1.5/1.4/3.5 %: they are matched on the
thesis's coarse 7.5 cm mesh, where a 4-node plate is that much stiffer; on the finest mesh
mode 4 cannot be within 2 % of both references (see test_references_are_inconsistent_for_mode_4).

Plate A: 1 m wide x 1.5 m high x 2.1 mm cantilever; Jacinto's FE 0.74/2.51/4.63/8.48 Hz (2 %);
the first mode within 2 % of the cantilever value lambda^2 = 3.516 with the plate-strip
stiffness D = E t^3 / 12(1 - nu^2) (the narrow-beam stiffness E t^3/12 gives a value 4.6 %
lower; a plate of aspect 1.5 lies between the two, see docs/fem.md).
"""


import numpy as np
import pytest

from tests.helpers.targets import tolerance

from tsunamicase_fem.assembly import build_model
from tsunamicase_fem.bcs import fixed_mask, named_sets
from tsunamicase_fem.materials import Material, ShellSection
from tsunamicase_fem.mesh import rectangle
from tsunamicase_fem.modal import distinct, modes

STEEL = Material.isotropic(180e9, 0.3, 7850.0)
LEISSA = np.array([35.985, 73.394, 108.22, 131.58])
THESIS_B = np.array([8.32, 17.14, 25.23, 31.32])
JACINTO_A = np.array([0.74, 2.51, 4.63, 8.48])
A_B, T_B = 0.95, 0.0009


def leissa_hz():
    D = STEEL.E * T_B ** 3 / (12 * (1 - 0.3 ** 2))
    return LEISSA / (2 * np.pi * A_B ** 2) * np.sqrt(D / (STEEL.rho * T_B))


def plate_b(n):
    m = rectangle(A_B, A_B, nx=n, ny=n, e1=(0, -1, 0), e2=(0, 0, 1), origin=(0, A_B, 0))
    mod = build_model(m, {"plate": ShellSection.single(STEEL, T_B)}, {}, rot_scale=0.0)
    mod.fixed = fixed_mask(mod.ndof, m.nodes, [(["ymin", "ymax", "zmin", "zmax"], "fixed")], named_sets(m.nodes))
    return mod


def plate_a(h):
    m = rectangle(1.0, 1.5, h=h, e1=(0, -1, 0), e2=(0, 0, 1), origin=(0, 1.0, 0))
    mod = build_model(m, {"plate": ShellSection.single(STEEL, 0.0021)}, {}, rot_scale=0.0)
    mod.fixed = fixed_mask(mod.ndof, m.nodes, [("zmin", "fixed")], named_sets(m.nodes))
    return mod


@pytest.fixture(scope="module")
def plate_b_freqs():
    # the thesis meshes 7.5, 4.7 and 2.5 cm: 13, 20 and 38 elements across 0.95 m
    return {n: distinct(modes(plate_b(n), 7)[0])[:4] for n in (13, 20, 38)}


@pytest.mark.xdist_group("fem_plate_b")
def test_plate_b_within_1_percent_of_leissa_on_the_finest_mesh(plate_b_freqs):
    err = plate_b_freqs[38] / leissa_hz() - 1
    # measured: +0.04, +0.14, -0.03, +0.35 %
    assert np.all(np.abs(err) < tolerance("plate_b_leissa")), err


@pytest.mark.xdist_group("fem_plate_b")
def test_plate_b_mesh_convergence_trend(plate_b_freqs):
    errs = [np.abs(plate_b_freqs[n] / leissa_hz() - 1) for n in (13, 20, 38)]
    assert np.all(errs[0] > errs[1]) and np.all(errs[1] > errs[2]), errs
    # measured at 7.5 / 4.7 / 2.5 cm, mode 4: 3.44 / 1.34 / 0.35 %


@pytest.mark.xdist_group("fem_plate_b")
def test_plate_b_within_2_percent_of_the_thesis_on_its_coarse_mesh(plate_b_freqs):
    err = plate_b_freqs[13] / THESIS_B - 1
    # measured: -0.17, -0.25, -1.52, -0.05 %
    assert np.all(np.abs(err) < 0.02), err
    # modes 1-3 also on the finest mesh (measured -0.49, -1.38, -1.39 %)
    assert np.all(np.abs(plate_b_freqs[38][:3] / THESIS_B[:3] - 1) < 0.02)


def test_references_are_inconsistent_for_mode_4():
    """Leissa's 4th distinct frequency is 3.4 % below the thesis's: no value is within 1 % of
    the one and 2 % of the other, so the finest-mesh check of mode 4 is against Leissa only."""
    f4 = leissa_hz()[3]
    assert f4 * 1.01 < THESIS_B[3] * 0.98


def test_plate_a_cantilever():
    f = {h: modes(plate_a(h), 4)[0] for h in (0.075, 0.05, 0.025)}
    for h, fr in f.items():
        err = fr / JACINTO_A - 1
        assert np.all(np.abs(err) < 0.02), (h, err)      # measured 2.5 cm: +0.45, -0.10, -0.21, -0.25 %
    L, t = 1.5, 0.0021
    D = STEEL.E * t ** 3 / (12 * (1 - 0.3 ** 2))
    beam_D = 3.516 / (2 * np.pi * L ** 2) * np.sqrt(D / (STEEL.rho * t))
    beam_E = beam_D * np.sqrt(1 - 0.3 ** 2)
    f1 = f[0.025][0]
    assert abs(f1 / beam_D - 1) < 0.02                   # measured -1.78 %
    assert beam_E < f1 < beam_D
    # convergence of the higher modes towards the finest mesh
    assert abs(f[0.025][3] - f[0.05][3]) < abs(f[0.05][3] - f[0.075][3])


def test_modal_analysis_of_plate_b_20x20():
    # its time (0.06-0.13 s) is measured by benchmarks/throughput/fem_throughput.py, not here
    f, _ = modes(plate_b(20), 6)
    assert abs(f[0] / leissa_hz()[0] - 1) < 0.01
