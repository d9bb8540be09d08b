"""How a case's ``Response`` becomes a mesh, its sections, node sets and supports, without
assembling anything (numpy only: the input checks use it; :mod:`tsunamicase_fem.model` assembles).

Geometry conventions (see :mod:`tsunamicase_fem.options`): plates and stud walls stand in
the y-z plane at x = 0, loaded face 'front' towards -x; houses span the box
[0, length] x [0, width] x [0, height] with the scene's box face names.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .bcs import named_sets
from .materials import BeamSection, Material, ShellSection
from .mesh import Mesh, from_gmsh, house, rectangle, wall_panel


def material(name: str, spec) -> Material:
    if spec.E is not None:
        m = Material.isotropic(spec.E, spec.nu, spec.rho, name=name)
        return Material(m.E1, m.E2, m.nu12, m.G12, m.G13, m.G23, m.rho, tuple(spec.direction), name)
    G12 = spec.G12
    return Material(spec.E1, spec.E2, spec.nu12, G12, spec.G13 or G12, spec.G23 or G12, spec.rho,
                    tuple(spec.direction), name)


def _materials(resp) -> dict[str, Material]:
    return {k: material(k, v) for k, v in resp.materials.items()}


def _get(mats, name, key):
    if name not in mats:
        raise KeyError(f"{key}: no material '{name}' (materials: {sorted(mats)})")
    return mats[name]


def _stud_sections(mats, studs, sheath, prefix):
    wood = _get(mats, studs.material, prefix + ".studs.material")
    ply = _get(mats, sheath.material, prefix + ".sheathing.material")
    shell = {"sheathing": ShellSection.single(ply, sheath.thickness, name="sheathing")}
    beams = {
        "stud": BeamSection.rectangle(wood, studs.width, studs.depth, name="stud"),
        "stud_double": BeamSection.rectangle(wood, 2 * studs.width, studs.depth, name="stud_double"),
        "rail": BeamSection.rectangle(wood, studs.width, studs.depth, name="rail"),
        "rail_double": BeamSection.rectangle(wood, 2 * studs.width, studs.depth, name="rail_double"),
    }
    return shell, beams


def build_mesh(resp, base_dir: Path | None = None) -> tuple[Mesh, dict, dict, dict, str]:
    """Mesh, shell sections, beam sections, extra node sets and a one-line description."""
    mats = _materials(resp)
    h = resp.mesh.size
    if resp.model == "plate":
        g = resp.plate
        m = rectangle(g.width, g.height, h=h, e1=(0.0, -1.0, 0.0), e2=(0.0, 0.0, 1.0), origin=(0.0, g.width, 0.0))
        shell = {"plate": ShellSection.single(_get(mats, g.material, "plate.material"), g.thickness)}
        desc = f"plate {g.width} x {g.height} x {g.thickness} m"
        return m, shell, {}, _edge_sets(m.nodes), desc
    if resp.model == "gmsh":
        g = resp.gmsh
        path = Path(g.path) if base_dir is None or Path(g.path).is_absolute() else Path(base_dir) / g.path
        m = from_gmsh(path, face=g.face)
        shell = {"plate": ShellSection.single(_get(mats, g.material, "gmsh.material"), g.thickness)}
        return m, shell, {}, {}, f"gmsh mesh {path.name}"
    if resp.model == "stud_wall":
        g = resp.stud_wall
        rails = g.rails if g.rails is not None else [0.0, 0.5 * g.height, g.height]
        m = wall_panel(g.width, g.height, h, spacing=g.studs.spacing, sheath_thickness=g.sheathing.thickness,
                       stud_depth=g.studs.depth, rails=rails, back_sheathing=g.sheathing.sides == 2,
                       double_ends=g.double_ends, double_top=g.double_top, h_fine=resp.mesh.loaded_size,
                       fine_below=resp.mesh.loaded_below)
        shell, beams = _stud_sections(mats, g.studs, g.sheathing, "stud_wall")
        desc = (f"stud wall {g.width} x {g.height} m, studs {g.studs.width * 1e3:.0f} x {g.studs.depth * 1e3:.0f} mm "
                f"@ {g.studs.spacing * 1e3:.0f} mm, {g.sheathing.thickness * 1e3:.0f} mm sheathing x "
                f"{g.sheathing.sides}")
        return m, shell, beams, _edge_sets(m.nodes), desc
    if resp.model == "house":
        g = resp.house
        m = house(g.length, g.width, g.height, h=h, h_front=resp.mesh.loaded_size or h, spacing=g.studs.spacing,
                  sheath_thickness=g.sheathing.thickness, stud_depth=g.studs.depth,
                  back_sheathing=g.sheathing.sides == 2, roof=g.roof)
        shell, beams = _stud_sections(mats, g.studs, g.sheathing, "house")
        base = np.nonzero(np.abs(m.nodes[:, 2]) < 1e-9)[0]
        desc = f"house {g.length} x {g.width} x {g.height} m, sheathing x {g.sheathing.sides}"
        return m, shell, beams, {"base": base}, desc
    raise ValueError(resp.model)


def _edge_sets(nodes: np.ndarray) -> dict:
    s = named_sets(nodes)
    out = {"bottom": s["zmin"], "top": s["zmax"], "ymin": s["ymin"], "ymax": s["ymax"]}
    out["sides"] = np.union1d(s["ymin"], s["ymax"])
    out["edges"] = np.unique(np.concatenate([s["zmin"], s["zmax"], s["ymin"], s["ymax"]]))
    # only nodes of the loaded (outer) plane count as edges of a stud wall
    plane = np.abs(nodes[:, 0]) < 1e-9
    return {k: v[plane[v]] for k, v in out.items()}


DEFAULT_SUPPORTS = {"plate": [], "gmsh": [], "stud_wall": [("sides", "pinned")], "house": [("base", "pinned")]}


def supports_of(resp) -> list:
    if resp.supports:
        out = []
        for s in resp.supports:
            w = s.where if isinstance(s.where, (str, list)) else s.where.model_dump(exclude_none=True)
            out.append((w, s.kind))
        return out
    return DEFAULT_SUPPORTS[resp.model]
