"""Elastic materials and shell/beam sections.

Plane-stress constitutive matrices use engineering shear strain, ordering
``[xx, yy, xy]``; transverse shear ``[xz, yz]`` with Mindlin's correction
``kappa = 5/6``. A layered shell section (layers at offsets from the node plane)
gives the 6x6 ``[[A, B], [B, D]]`` matrix relating ``[N, M]`` to membrane strain and
curvature, the 2x2 transverse-shear stiffness, the mass and the rotary inertia per
unit area.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

KAPPA_SHEAR = 5.0 / 6.0


@dataclass(frozen=True)
class Material:
    """Linear elastic material; isotropic when ``E1 == E2`` and no orthotropic data.

    Orthotropic materials give the in-plane principal moduli E1 (along ``direction``,
    a global vector projected onto each shell's plane), E2, the Poisson ratio nu12 and
    the shear moduli G12, G13, G23. All in SI (Pa, kg m-3).
    """

    E1: float
    E2: float
    nu12: float
    G12: float
    G13: float
    G23: float
    rho: float
    direction: tuple[float, float, float] = (1.0, 0.0, 0.0)
    name: str = ""

    @classmethod
    def isotropic(cls, E: float, nu: float, rho: float, name: str = "") -> "Material":
        G = E / (2.0 * (1.0 + nu))
        return cls(E, E, nu, G, G, G, rho, name=name)

    @property
    def is_isotropic(self) -> bool:
        return self.E1 == self.E2 and self.G12 == self.G13 == self.G23 and np.isclose(
            self.G12, self.E1 / (2 * (1 + self.nu12)), rtol=1e-12)

    @property
    def E(self) -> float:
        return self.E1

    @property
    def G(self) -> float:
        return self.G12

    def wave_speed(self) -> float:
        """Plane-stress longitudinal wave speed [m s-1] of the stiffer direction."""
        nu21 = self.nu12 * self.E2 / self.E1
        return float(np.sqrt(max(self.E1, self.E2) / (self.rho * (1.0 - self.nu12 * nu21))))


def plane_stress_q(m: Material) -> np.ndarray:
    """Plane-stress stiffness in the material axes (3x3)."""
    nu21 = m.nu12 * m.E2 / m.E1
    den = 1.0 - m.nu12 * nu21
    return np.array([[m.E1 / den, m.nu12 * m.E2 / den, 0.0],
                     [m.nu12 * m.E2 / den, m.E2 / den, 0.0],
                     [0.0, 0.0, m.G12]])


def strain_rotation(angle: np.ndarray) -> np.ndarray:
    """T_eps (..., 3, 3): material engineering strains = T_eps @ element strains.

    ``angle`` is the angle of material axis 1 from the element x axis [rad].
    """
    c, s = np.cos(angle), np.sin(angle)
    T = np.empty(np.shape(angle) + (3, 3))
    T[..., 0, 0], T[..., 0, 1], T[..., 0, 2] = c * c, s * s, c * s
    T[..., 1, 0], T[..., 1, 1], T[..., 1, 2] = s * s, c * c, -c * s
    T[..., 2, 0], T[..., 2, 1], T[..., 2, 2] = -2 * c * s, 2 * c * s, c * c - s * s
    return T


def rotated_q(m: Material, angle: np.ndarray) -> np.ndarray:
    """Plane-stress stiffness (..., 3, 3) in element axes, material axis 1 at ``angle``."""
    T = strain_rotation(np.asarray(angle, dtype=float))
    return np.einsum("...ki,kl,...lj->...ij", T, plane_stress_q(m), T)


def rotated_shear(m: Material, angle: np.ndarray) -> np.ndarray:
    """Transverse shear stiffness per unit thickness (..., 2, 2) in element axes."""
    angle = np.asarray(angle, dtype=float)
    c, s = np.cos(angle), np.sin(angle)
    R = np.empty(angle.shape + (2, 2))
    R[..., 0, 0], R[..., 0, 1], R[..., 1, 0], R[..., 1, 1] = c, s, -s, c
    G = np.diag([m.G13, m.G23])
    return np.einsum("...ki,kl,...lj->...ij", R, G, R)


@dataclass(frozen=True)
class Layer:
    material: Material
    thickness: float           # [m]
    offset: float = 0.0        # layer mid-plane above the node plane, along the normal [m]


@dataclass(frozen=True)
class ShellSection:
    """A stack of layers; ``offset`` of each layer is measured along the shell normal."""

    layers: tuple[Layer, ...]
    name: str = ""

    @classmethod
    def single(cls, material: Material, thickness: float, offset: float = 0.0, name: str = ""):
        return cls((Layer(material, thickness, offset),), name=name)

    @property
    def z_top(self) -> float:
        return max(L.offset + 0.5 * L.thickness for L in self.layers)

    @property
    def z_bottom(self) -> float:
        return min(L.offset - 0.5 * L.thickness for L in self.layers)

    @property
    def thickness(self) -> float:
        return self.z_top - self.z_bottom

    def layer_at(self, z: float) -> Layer:
        best = min(self.layers, key=lambda L: abs(L.offset - z) - 0.5 * L.thickness)
        return best

    def mass_per_area(self) -> float:
        return sum(L.material.rho * L.thickness for L in self.layers)

    def rotary_per_area(self) -> float:
        """Physical rotary inertia per unit area about the node plane [kg]."""
        return sum(L.material.rho * (L.thickness ** 3 / 12.0 + L.thickness * L.offset ** 2)
                   for L in self.layers)

    def matrices(self, angle: np.ndarray):
        """ABD (n, 6, 6) and transverse shear (n, 2, 2) for material angles ``angle`` (n,)."""
        angle = np.atleast_1d(np.asarray(angle, dtype=float))
        C = np.zeros(angle.shape + (6, 6))
        Cs = np.zeros(angle.shape + (2, 2))
        for L in self.layers:
            Q = rotated_q(L.material, angle)
            z0, z1 = L.offset - 0.5 * L.thickness, L.offset + 0.5 * L.thickness
            C[..., :3, :3] += Q * (z1 - z0)
            C[..., :3, 3:] += Q * (z1 ** 2 - z0 ** 2) / 2.0
            C[..., 3:, :3] += Q * (z1 ** 2 - z0 ** 2) / 2.0
            C[..., 3:, 3:] += Q * (z1 ** 3 - z0 ** 3) / 3.0
            Cs += KAPPA_SHEAR * L.thickness * rotated_shear(L.material, angle)
        return C, Cs

    def surface_q(self, angle: np.ndarray):
        """Plane-stress matrices (n, 3, 3) of the top and bottom surface layers."""
        top = self.layer_at(self.z_top)
        bot = self.layer_at(self.z_bottom)
        return rotated_q(top.material, angle), rotated_q(bot.material, angle)

    def membrane_wave_speed(self) -> float:
        return max(L.material.wave_speed() for L in self.layers)


def rect_torsion_constant(b: float, d: float) -> float:
    """Saint-Venant torsion constant of a b x d rectangle [m4] (Roark)."""
    a, c = max(b, d), min(b, d)
    return a * c ** 3 * (1.0 / 3.0 - 0.21 * (c / a) * (1.0 - (c / a) ** 4 / 12.0))


@dataclass(frozen=True)
class BeamSection:
    """Rectangular (or general) beam section; local z is the depth direction.

    ``Iy`` is the second moment for bending in the local x-z plane (about local y),
    ``Iz`` for bending in the local x-y plane. ``cy``/``cz`` are the extreme-fibre
    distances used for stress recovery.
    """

    material: Material
    A: float
    Iy: float
    Iz: float
    J: float
    cy: float
    cz: float
    name: str = ""
    extra: dict = field(default_factory=dict, compare=False)

    @classmethod
    def rectangle(cls, material: Material, width: float, depth: float, name: str = ""):
        """``width`` along local y, ``depth`` along local z [m]."""
        return cls(material, width * depth, width * depth ** 3 / 12.0, depth * width ** 3 / 12.0,
                   rect_torsion_constant(width, depth), 0.5 * width, 0.5 * depth, name=name)
