"""Load mapping conserves total force and moment to 1e-10 relative (issue 5), on synthetic fields."""

import numpy as np
import pytest

from tsunamicase_fem.assembly import build_model
from tsunamicase_fem.coupling import Probes, fluid_loading, frame_for, design_patterns
from tsunamicase_fem.loads import (FaceFrame, cch_pressure, column, fe_face_frame, froude, map_points,
                                   pressure_pattern, resultant, triangular_pulse)
from tsunamicase_fem.materials import Material, ShellSection
from tsunamicase_fem.mesh import house, rectangle

STEEL = Material.isotropic(180e9, 0.3, 7850.0)
TOL = 1e-10


def _wall(nx=7, ny=5, W=1.4, H=1.0):
    m = rectangle(W, H, nx=nx, ny=ny, e1=(0, -1, 0), e2=(0, 0, 1), origin=(0, W, 0))
    return build_model(m, {"plate": ShellSection.single(STEEL, 0.01)}, {})


def _rel(a, b):
    return np.linalg.norm(a - b) / max(np.linalg.norm(b), 1e-300)


def _point_resultant(x, F, origin=np.zeros(3)):
    return F.sum(axis=0), np.cross(x - origin, F).sum(axis=0)


@pytest.mark.parametrize("outside", [False, True])
def test_point_loads_conserve_force_and_moment(outside):
    mod = _wall()
    rng = np.random.default_rng(7)
    k = 200
    pts = np.c_[rng.normal(0, 0.003, k), rng.uniform(0, 1.4, k), rng.uniform(0, 1.0, k)]
    if outside:       # beyond the face and off its plane: clipped, the moment goes to the rotations
        pts[:20, 1] = rng.uniform(1.5, 1.8, 20)
        pts[:20, 0] = 0.05
    F = rng.standard_normal((k, 3)) * 100
    d, v, score = map_points(mod, np.arange(mod.mesh.n_shells), pts, F)
    origin = np.array([0.3, -2.0, 5.0])
    Fn, Mn = resultant(d, v, mod.mesh.nodes, origin)
    Fp, Mp = _point_resultant(pts, F, origin)
    assert _rel(Fn, Fp) < TOL and _rel(Mn, Mp) < TOL
    if not outside:
        assert np.all(score <= 1 + 1e-9)
        pts[:, 0] = 0.0                   # in the plane: the shape functions alone carry the moment
        d, v, _ = map_points(mod, np.arange(mod.mesh.n_shells), pts, F)
        assert np.abs(v.reshape(k, 4, 6)[:, :, 3:]).max() < 1e-12 * np.abs(F).max()


def test_uniform_and_cch_pressures_are_exact():
    mod = _wall()
    el = np.arange(mod.mesh.n_shells)
    d, v = pressure_pattern(mod, el)
    F, M = resultant(d, v, mod.mesh.nodes)
    assert _rel(F, np.array([1.4 * 1.0, 0, 0])) < TOL               # 1 Pa pushes towards +x
    assert _rel(M, np.cross([0, 0.7, 0.5], [1.4, 0, 0])) < TOL
    fr = fe_face_frame(mod, "front")
    for h, tol in ((0.2, TOL), (0.3, 2e-4)):     # 3h on an element edge: exact; inside: Gauss 8x8 (1.4e-4)
        p = cch_pressure(h)
        d, v = pressure_pattern(mod, el, lambda x: p((x - fr.anchor) @ fr.e2), order=8)
        F, M = resultant(d, v, mod.mesh.nodes)
        total = 4.5 * 1000 * 9.81 * h ** 2 * 1.4
        assert abs(F[0] / total - 1) < tol
        assert abs(M[1] / (F[0] * h) - 1) < tol * 10               # resultant at h above the base
    pats = design_patterns(mod, ["front"], type("D", (), {"bore_heights": [h], "density": 1000.0,
                                                          "gravity": 9.81, "code": "cch"})())
    assert np.isclose(pats[0][2], total)


def _synthetic_probes_3d(frame_pts, n_out, nu=(6, 4), size=(1.0, 0.5), t=None):
    """Cell-centred probes on a fluid face x = 2 (normal -x), y in [3, 4], z in [0.1, 0.6]."""
    W, H = size
    ys = 3.0 + (np.arange(nu[0]) + 0.5) * W / nu[0]
    zs = 0.1 + (np.arange(nu[1]) + 0.5) * H / nu[1]
    Y, Zs = np.meshgrid(ys, zs, indexing="ij")
    pos = np.c_[np.full(Y.size, 2.0), Y.ravel(), Zs.ravel()]
    t = np.linspace(0, 1, 11) if t is None else t
    rng = np.random.default_rng(2)
    p = rng.uniform(0, 5e3, (len(t), len(pos)))
    trib = np.full(len(pos), W * H / len(pos))
    verts = np.array([[2.0, 3.0, 0.1], [2.0, 4.0, 0.1], [2.0, 4.0, 0.6], [2.0, 3.0, 0.6]])
    return Probes(t, p, pos, np.tile([-1.0, 0, 0], (len(pos), 1)), trib, False,
                  FaceFrame.from_points(verts, np.array([-1.0, 0, 0])))


@pytest.mark.parametrize("scale", [1.0, 3.0])
def test_fluid_probes_map_with_froude_scaling(scale):
    """Synthetic 3-D panel pressures on a model-scale face, mapped on the prototype FE face:
    the FE resultant force and moment equal the fluid's, scaled by s^3 and s^4."""
    mod = _wall(nx=12, ny=9, W=1.0 * scale, H=0.5 * scale)
    pr = _synthetic_probes_3d(None, 0)
    lo = fluid_loading(mod, {"front": pr}, scale=scale)
    G = lo.loads.pattern(mod.ndof)
    fr_fe = fe_face_frame(mod, "front")
    for k in (0, 5, 10):
        f = G @ lo.loads.values[k]
        d = np.arange(mod.ndof)
        F, M = resultant(d, f, mod.mesh.nodes, fr_fe.anchor)
        Fp = (pr.pressure[k] * pr.tributary)[:, None] * np.array([1.0, 0, 0])
        Ff, Mf = _point_resultant(pr.position, Fp, pr.frame.anchor)
        lf, pf, tf, ff = froude(scale)
        assert _rel(F, Ff * ff) < TOL and _rel(M, Mf * ff * lf) < TOL
    assert np.allclose(lo.loads.times, pr.times * np.sqrt(scale))
    assert lo.info["front"]["outside_fraction"] == 0.0


def test_two_d_pressures_spread_across_the_width_and_layers_conserve_force():
    mod = _wall(nx=10, ny=8, W=2.0, H=1.0)
    z = (np.arange(10) + 0.5) * 0.08                        # a 2-D wall face from z = 0 to 0.8
    t = np.linspace(0.0, 0.5, 6)
    p = np.random.default_rng(4).uniform(0, 1e4, (len(t), len(z)))
    pr = Probes(t, p, np.c_[np.full(10, 5.0), np.zeros(10), z], np.tile([-1.0, 0, 0], (10, 1)),
                np.full(10, 0.08), True)
    pr.frame = frame_for(pr)
    assert np.allclose(pr.frame.anchor, [5.0, 0.0, 0.0])
    for layers in (None, 3):
        lo = fluid_loading(mod, {"front": pr}, layers=layers)
        G = lo.loads.pattern(mod.ndof)
        for k in range(len(t)):
            F, M = resultant(np.arange(mod.ndof), G @ lo.loads.values[k], mod.mesh.nodes)
            per_m = (p[k] * 0.08).sum()
            assert abs(F[0] / (per_m * 2.0) - 1) < TOL
            if layers is None:    # exact centre of pressure along the height, centred across the width
                zc = (p[k] * 0.08 * z).sum() / per_m
                assert _rel(M, np.cross([0, 1.0, zc], [F[0], 0, 0])) < TOL


def test_house_faces_frames_and_pulse():
    m = house(1.2, 0.9, 0.9, h=0.3, h_front=0.15, spacing=0.42, sheath_thickness=0.01, stud_depth=0.1,
              back_sheathing=False)
    assert set(m.faces) == {"front", "back", "right", "left", "top"}
    wood = Material.isotropic(7e9, 0.22, 530.0)
    from tsunamicase_fem.materials import BeamSection

    beams = {k: BeamSection.rectangle(wood, 0.038, 0.1) for k in ("stud", "stud_double", "rail", "rail_double")}
    mod = build_model(m, {"sheathing": ShellSection.single(wood, 0.01)}, beams)
    for face, n in (("front", [-1, 0, 0]), ("back", [1, 0, 0]), ("right", [0, -1, 0]), ("left", [0, 1, 0]),
                    ("top", [0, 0, 1])):
        fr = fe_face_frame(mod, face)
        assert np.allclose(fr.n, n)
        el = m.face_elements(face)
        assert np.allclose(mod.frames_s[el, 2], n)
    t, v = triangular_pulse(100.0, 0.01, 0.002)
    assert np.interp(0.002, t, v) == 100.0 and np.interp(0.02, t, v) == 0.0
    d, v = column(*pressure_pattern(mod, m.face_elements("front")))
    F, _ = resultant(d, v, m.nodes)
    assert np.isclose(F[0], 0.9 * 0.9)


def test_csv_pressure_history(tmp_path):
    from tsunamicase_fem.coupling import probes_from_csv

    path = tmp_path / "p.csv"
    path.write_text("# digitised wall pressures\ntime,p1,p2,p3\n0.0,0,0,0\n0.1,300,200,100\n0.2,0,0,0\n")
    pr = probes_from_csv(path, [0.1, 0.3, 0.5])
    assert np.allclose(pr.tributary, 0.2) and pr.two_d and pr.pressure.shape == (3, 3)
    mod = _wall(nx=6, ny=6, W=1.2, H=0.6)
    lo = fluid_loading(mod, {"front": pr})
    F, _ = resultant(np.arange(mod.ndof), lo.loads.force(0.1, mod.ndof), mod.mesh.nodes)
    assert np.isclose(F[0], (300 + 200 + 100) * 0.2 * 1.2, rtol=1e-10) and lo.duration == 0.2


def test_auto_start_skips_the_quiet_approach():
    mod = _wall(nx=4, ny=4, W=1.0, H=0.4)
    t = np.round(np.arange(0.0, 2.01, 0.1), 10)
    p = np.where(t[:, None] >= 1.0, 1000.0, 0.0) * np.ones((1, 4))
    z = (np.arange(4) + 0.5) * 0.1
    pr = Probes(t, p, np.c_[np.zeros(4), np.zeros(4), z], np.tile([-1.0, 0, 0], (4, 1)), np.full(4, 0.1), True)
    pr.frame = frame_for(pr)
    lo = fluid_loading(mod, {"front": pr}, auto_start=0.2)
    assert np.isclose(lo.info["auto_start_shift_s"], 0.8)
    assert np.isclose(lo.duration, 1.2)
    F = [resultant(np.arange(mod.ndof), lo.loads.force(tt, mod.ndof), mod.mesh.nodes)[0][0] for tt in (0.0, 0.1, 0.2)]
    assert np.allclose(F, [0.0, 0.0, 1000 * 0.4 * 1.0])
