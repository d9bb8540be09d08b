"""Plane-stress rotation and layered sections against closed forms."""

import numpy as np

from tsunamicase_fem.materials import Material, ShellSection, plane_stress_q, rotated_q, rotated_shear

PLY = Material(10e9, 4e9, 0.3, 0.8e9, 0.6e9, 0.3e9, 600.0)


def ref_qbar(Q, th):
    """Classical laminate theory expressions (Jones, Mechanics of Composite Materials, eq. 2.85)."""
    c, s = np.cos(th), np.sin(th)
    Q11, Q12, Q22, Q66 = Q[0, 0], Q[0, 1], Q[1, 1], Q[2, 2]
    q11 = Q11 * c ** 4 + 2 * (Q12 + 2 * Q66) * s * s * c * c + Q22 * s ** 4
    q12 = (Q11 + Q22 - 4 * Q66) * s * s * c * c + Q12 * (s ** 4 + c ** 4)
    q22 = Q11 * s ** 4 + 2 * (Q12 + 2 * Q66) * s * s * c * c + Q22 * c ** 4
    q16 = (Q11 - Q12 - 2 * Q66) * s * c ** 3 + (Q12 - Q22 + 2 * Q66) * s ** 3 * c
    q26 = (Q11 - Q12 - 2 * Q66) * s ** 3 * c + (Q12 - Q22 + 2 * Q66) * s * c ** 3
    q66 = (Q11 + Q22 - 2 * Q12 - 2 * Q66) * s * s * c * c + Q66 * (s ** 4 + c ** 4)
    return np.array([[q11, q12, q16], [q12, q22, q26], [q16, q26, q66]])


def test_rotated_plane_stress_matches_laminate_theory():
    Q = plane_stress_q(PLY)
    for th in (0.0, 0.3, np.pi / 4, 1.2, -0.7):
        assert np.allclose(rotated_q(PLY, th), ref_qbar(Q, th), rtol=1e-12, atol=1e-3)


def test_isotropic_is_rotation_invariant_and_shear_rotates():
    iso = Material.isotropic(200e9, 0.3, 7850.0)
    assert iso.is_isotropic
    assert np.allclose(rotated_q(iso, 0.9), plane_stress_q(iso), atol=1e-3)
    Gs = rotated_shear(PLY, np.pi / 2)
    assert np.allclose(Gs, np.diag([PLY.G23, PLY.G13]), atol=1e-6)


def test_layered_section_abd():
    iso = Material.isotropic(7.7e9, 0.22, 750.0)
    t, z0 = 0.013, 0.0765
    Q = plane_stress_q(iso)
    one = ShellSection.single(iso, t, offset=-z0)
    C, Cs = one.matrices(np.zeros(1))
    A, B, D = C[0, :3, :3], C[0, :3, 3:], C[0, 3:, 3:]
    assert np.allclose(A, Q * t)
    assert np.allclose(B, -z0 * Q * t)                       # B = z0 A for an offset layer
    assert np.allclose(D, Q * (t ** 3 / 12 + t * z0 ** 2))
    two = ShellSection((one.layers[0], ShellSection.single(iso, t, offset=z0).layers[0]))
    C2, _ = two.matrices(np.zeros(1))
    assert np.allclose(C2[0, :3, 3:], 0.0, atol=1e-6)        # symmetric sandwich: no coupling
    assert np.isclose(two.mass_per_area(), 2 * 750 * t)
    assert np.isclose(two.rotary_per_area(), 2 * 750 * (t ** 3 / 12 + t * z0 ** 2))
    assert np.isclose(two.z_top, z0 + t / 2) and np.isclose(two.z_bottom, -z0 - t / 2)
    assert np.allclose(Cs[0], 5 / 6 * iso.G * t * np.eye(2))
