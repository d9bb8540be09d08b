"""Beam kernels against a flexibility-based numpy reference and closed-form statics."""

import numpy as np
import pytest

from tsunamicase_fem import beam
from tsunamicase_fem.assembly import build_model
from tsunamicase_fem.materials import BeamSection, Material, rect_torsion_constant
from tsunamicase_fem.mesh import Mesh
from tsunamicase_fem.modal import static

WOOD = Material.isotropic(7.0e9, 0.22, 530.0)


def ref_plane_bending(L, EI, kGA):
    """4x4 stiffness (v_a, th_a, v_b, th_b) from the cantilever flexibility and equilibrium."""
    F = np.array([[L ** 3 / (3 * EI) + (L / kGA if kGA else 0.0), L ** 2 / (2 * EI)],
                  [L ** 2 / (2 * EI), L / EI]])
    kbb = np.linalg.inv(F)
    # end-a forces balancing end-b forces: V_a = -V_b, M_a = -M_b - V_b L
    T = np.array([[-1.0, 0.0], [-L, -1.0]])
    k = np.zeros((4, 4))
    k[2:, 2:] = kbb
    k[:2, 2:] = T @ kbb
    # rigid motion of end a (v_a, th_a) moves end b by (v_a + L th_a, th_a)
    R = np.array([[1.0, L], [0.0, 1.0]])
    k[2:, :2] = -kbb @ R
    k[:2, :2] = -T @ kbb @ R
    return k


@pytest.mark.parametrize("kappa", [0.0, 5.0 / 6.0])
def test_local_stiffness_matches_flexibility_reference(kappa):
    L, b, d = 0.3, 0.038, 0.14
    sec = BeamSection.rectangle(WOOD, b, d)
    G = WOOD.G12
    k = beam.beam_local_stiffness(L, WOOD.E, G, sec.A, sec.Iy, sec.Iz, sec.J, kappa)
    kGA = kappa * G * sec.A
    kv = ref_plane_bending(L, WOOD.E * sec.Iz, kGA)
    idx = [1, 5, 7, 11]
    assert np.allclose(k[np.ix_(idx, idx)], kv, rtol=1e-12)
    kw = ref_plane_bending(L, WOOD.E * sec.Iy, kGA)
    S = np.diag([1.0, -1.0, 1.0, -1.0])          # ry = -dw/dx
    idx = [2, 4, 8, 10]
    assert np.allclose(k[np.ix_(idx, idx)], S @ kw @ S, rtol=1e-12)
    assert np.isclose(k[0, 0], WOOD.E * sec.A / L) and np.isclose(k[3, 3], G * sec.J / L)
    assert np.allclose(k, k.T)


def test_torsion_constant_of_a_square_and_a_thin_strip():
    assert np.isclose(rect_torsion_constant(1.0, 1.0), 0.1406, rtol=2e-3)      # Roark: 0.1406 a^4
    assert np.isclose(rect_torsion_constant(0.01, 1.0), 1.0 * 0.01 ** 3 / 3, rtol=0.01)


def _cantilever(n, L, offset=(0.0, 0.0, 0.0), orient=(0.0, 0.0, 1.0)):
    x = np.linspace(0.0, L, n + 1)
    m = Mesh(nodes=np.c_[x, np.zeros_like(x), np.zeros_like(x)])
    m.beams = np.c_[np.arange(n), np.arange(1, n + 1)]
    m.beam_offsets = np.broadcast_to(offset, (n, 2, 3)).copy()
    m.beam_orient = np.broadcast_to(orient, (n, 3)).copy()
    m.beam_section = np.full(n, m.section_index("stud"))
    m.beam_group = np.full(n, m.group_index("stud"))
    return m


def test_cantilever_tip_load_is_exact_timoshenko():
    L, P = 2.4, 1000.0
    sec = BeamSection.rectangle(WOOD, 0.038, 0.14)
    m = _cantilever(5, L)
    mod = build_model(m, {}, {"stud": sec})
    mod.fixed[:6] = True
    f = np.zeros(mod.ndof)
    f[6 * 5 + 2] = P                          # along local z (the depth): bending about y
    f[6 * 5 + 1] = P                          # along local y: bending about z
    u = static(mod, f)
    kGA = 5 / 6 * WOOD.G12 * sec.A
    assert np.isclose(u[6 * 5 + 2], P * L ** 3 / (3 * WOOD.E * sec.Iy) + P * L / kGA, rtol=1e-10)
    assert np.isclose(u[6 * 5 + 1], P * L ** 3 / (3 * WOOD.E * sec.Iz) + P * L / kGA, rtol=1e-10)
    # fibre stress at the root from the recovery rows: M c / I = P L (d/2) / Iy + P L (b/2) / Iz
    r = np.einsum("eij,ej->ei", mod.Rb, u[mod.dofs_b])
    smax, smin = beam.beam_stress_extremes(r, mod.beam_E, mod.beam_cy, mod.beam_cz)
    expect = P * L * sec.cz / sec.Iy + P * L * sec.cy / sec.Iz
    assert np.isclose(smax[0], expect, rtol=1e-9) and np.isclose(smin[0], -expect, rtol=1e-9)


def test_offset_beam_rigid_modes_and_eccentric_axial_load():
    """Offset beams keep the 6 rigid-body modes; an axial force on the nodes (not the axis)
    bends the beam by the eccentricity moment."""
    L, e = 1.0, 0.1
    sec = BeamSection.rectangle(WOOD, 0.038, 0.14)
    m = _cantilever(4, L, offset=(0.0, 0.0, -e))
    mod = build_model(m, {}, {"stud": sec})
    K = mod.stiffness().toarray()
    ev = np.linalg.eigvalsh(K)
    assert np.sum(ev < 1e-9 * ev.max()) == 6
    mod.fixed[:6] = True
    f = np.zeros(mod.ndof)
    N = 1000.0
    f[6 * 4] = N
    u = static(mod, f)
    # axial force at the node, axis at -e: moment (0, 0, e) x (N, 0, 0) = N e about +y; ry = N e L / EI
    kap = N * e / (WOOD.E * sec.Iy)
    assert np.isclose(u[6 * 4 + 4], kap * L, rtol=1e-9)
    assert np.isclose(u[6 * 4], N * L / (WOOD.E * sec.A) + kap * L * e, rtol=1e-9)


def test_lumped_mass_conserves_mass_and_adds_parallel_axis_terms():
    sec = BeamSection.rectangle(WOOD, 0.038, 0.14)
    m = _cantilever(3, 0.9, offset=(0.0, 0.0, -0.07))
    mod = build_model(m, {}, {"stud": sec}, rot_scale=0.0)
    M = mod.mass.reshape(-1, 6)
    total = WOOD.rho * sec.A * 0.9
    assert np.isclose(M[:, 0].sum(), total) and np.isclose(M[:, 2].sum(), total)
    # rotation about x (beam axis): rho (Iy + Iz) L + m e^2 ; about z: rho Iz L (no e term)
    assert np.isclose(M[:, 3].sum(), WOOD.rho * (sec.Iy + sec.Iz) * 0.9 + total * 0.07 ** 2)
    assert np.isclose(M[:, 5].sum(), WOOD.rho * sec.Iz * 0.9)
