"""When an SPH probe is wet (tsunamicase_sph.measure): the fluid kernel sum against the open share.

A still water lattice (dp, depth H) over a floor of three boundary layers, the water kept half a
dp further off the floor than the lattice would put it (DBC holds the fluid about 1 to 1.5 dp from
the first boundary layer), with the pressure of each fluid particle set to rho g (H - z). A probe a
quarter dp above the floor is in full water, but a third of its support is floor and the gap
takes more: its fluid kernel sum (0.36 in 2-D, 0.39 in 3-D) is under DualSPHysics' 0.5, so the
plain rule read it dry (the bottom row of every face panel read 0). Against the open share
1 - S_s (0.64, 0.61) it is wet and reads the Shepard mean of the water above it. In open water
the rule is the plain one, and a point above the surface stays dry.
"""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from tsunamicase_sph.kernels import CellGrid, make_interpolator
from tsunamicase_sph.measure import KC_LIMIT, Measurements

RHO, G = 1000.0, 9.81


def _lattice(dim, dp, W, H):
    nx, nz = round(W / dp), round(H / dp)
    ax = [(np.arange(nx) + 0.5) * dp] * (dim - 1)
    fluid = np.stack(np.meshgrid(*ax, (np.arange(nz) + 1.0) * dp, indexing="ij"), -1).reshape(-1, dim)
    floor = np.stack(np.meshgrid(*ax, -(np.arange(3) + 0.5) * dp, indexing="ij"), -1).reshape(-1, dim)
    pos = np.vstack([fluid, floor])
    kind = np.r_[np.zeros(len(fluid), np.int8), np.ones(len(floor), np.int8)]
    return pos, kind


@pytest.mark.parametrize("dim", [2, 3])
def test_a_probe_near_the_floor_is_wet_and_one_above_the_water_dry(dim):
    dp, H = 0.02, 0.3 + 0.01  # the water's surface: the top layer at H - dp/2
    W = 0.6 if dim == 2 else 0.24
    pos, kind = _lattice(dim, dp, W, H)
    h = math.sqrt(dim) * dp
    grid = CellGrid(np.full(dim, -0.1), np.full(dim, W + 0.1), 2 * h)
    cl = grid.build(pos)
    pos, kind = pos[cl.perm], kind[cl.perm]
    n = len(pos)
    rho, mass = np.full(n, RHO), np.full(n, RHO * dp**dim)
    press = np.where(kind == 0, RHO * G * (H - pos[:, -1]), 0.0)
    mid = [W / 2] * (dim - 1)
    z = np.array([0.25 * dp, 0.5 * H, H + 2.5 * h])  # at the floor, mid-depth, above the water
    pts = np.array([mid + [zk] for zk in z])

    # the plain rule: the point at the floor is dry in full water
    sample, _, _ = make_interpolator(dim, "wendland", h)
    p, v, ks, solid = np.zeros(3), np.zeros((3, dim)), np.zeros(3), np.zeros(3)
    sample(pts, pos, np.zeros((n, dim)), rho, press, mass, kind, cl.cell_start, cl.cell_end, grid.lo,
           grid.inv_cell, grid.ncell, KC_LIMIT, 1.0, p, v, ks, np.zeros(3))
    # the boundary particles' kernel sum at the points, from the open-share pass (its p is not used)
    sample(pts, pos, np.zeros((n, dim)), rho, press, mass, kind, cl.cell_start, cl.cell_end, grid.lo,
           grid.inv_cell, grid.ncell, KC_LIMIT, 0.5, np.zeros(3), np.zeros((3, dim)), np.zeros(3), solid)
    assert ks[0] < KC_LIMIT and p[0] == 0.0
    assert 0.3 < solid[0] < 0.6 and solid[1] == 0.0       # half the floor point's support is floor
    assert ks[0] >= KC_LIMIT * (1.0 - solid[0])           # ... and the water fills the rest

    scene = SimpleNamespace(dim=dim, dp=dp, rho0=RHO, g=G, front_axis=None, water_blocks=[], surfaces={},
                            vprobe_names=[], probes=SimpleNamespace(names=["floor", "mid", "air"], position=pts,
                                                                    normal=np.zeros((3, dim))))
    m = Measurements(scene, frozenset({"probe.pressure"}), grid, h, "wendland", probe_offset=0.0)
    state = SimpleNamespace(pos=pos, vel=np.zeros((n, dim)), rho=rho, mass=mass, kind=kind)
    lo, hi = np.zeros(dim), np.r_[[W] * (dim - 1), 1.0]
    out = m(state, press, SimpleNamespace(cell_start=cl.cell_start, cell_end=cl.cell_end), lo, hi)["pressure"]
    # wet at the floor: the Shepard mean of the water above it, within the floor's kernel-weighted
    # depth offset (its support's fluid centroid sits under h above the point)
    assert out[0] > 0.0
    assert RHO * G * (H - 0.25 * dp - h) < out[0] <= RHO * G * (H - 0.25 * dp)
    assert out[1] == pytest.approx(RHO * G * 0.5 * H, rel=1e-3)  # open water: the plain rule's value
    assert out[2] == 0.0
