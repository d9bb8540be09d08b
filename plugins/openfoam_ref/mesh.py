"""Meshes for interFoam from a scene: orthogonal hexahedra only, and the polyMesh reader.

Why only orthogonal cells: in Debian's OpenFOAM v1912 (1912.200626-1+b1) the
``fvc::reconstruct`` used by interFoam's pressure-velocity update returns wrong cell
vectors as soon as a cell is non-orthogonal (see docs/openfoam.md: a 3-degree kink
gives |U| of 67 m/s from a correct 1 m/s face flux), so every non-orthogonal mesh
diverges within a few dozen steps. Orthogonal meshes (uniform or graded) are exact.

Two writers, one grid logic (:func:`plan_grid`): per axis, break points (tank ends,
structure and water-block edges) are kept as grid lines and every segment between
them gets ``round(length / h)`` cells with ``h = dp / cells_per_dp``:

* ``blockmesh``: a box tank with no solid inside -- a tensor product of blockMesh
  blocks, one per segment pair (one block when there is one segment per axis);
* ``castellated``: cells whose centre lies inside a structure or below the bed are
  removed and the polyMesh is written directly (points, faces, owner, neighbour,
  boundary): a stepped, still orthogonal, approximation of beds, walls, boxes and
  section profiles such as a recurve wall.

2-D scenes (x, z) become one cell layer in y (``y`` in [-t/2, t/2], ``t`` the cell
size) with ``empty`` front and back; OpenFOAM coordinates are then (x, 0, z).

Patch names: ``tank_xmin``, ``tank_xmax``, ``tank_zmin`` (and ``tank_ymin``,
``tank_ymax`` in 3-D), ``atmosphere`` (the open roof), ``frontBack`` (2-D),
``<structure>_<face>`` for each structure face, ``bed`` and ``walls`` for the rest.
A scene with a wave maker starts at the paddle's rest position x0 (the tank behind
the paddle is not meshed) and its x-min end is the patch ``inlet`` (type ``patch``)
where the wave boundary conditions act.
"""

from __future__ import annotations

from pathlib import Path

from .castellated import PolyMesh, _read_boundary, castellate, read_polymesh, write_polymesh  # noqa: F401
from .foamdict import write_foam_file
from .grid import (INLET, Grid, from_foam, needs_castellation, patch_name, plan_grid, to_foam,  # noqa: F401
                   wave_inlet_x)


# ------------------------------------------------------------------ blockMesh (box tank)
def block_mesh_dict(grid: Grid, inlet: bool = False) -> dict:
    """blockMeshDict body for a box tank: a tensor product of blocks, patches on the outside.

    ``inlet``: the x-min end is the wave inlet (patch ``inlet``, type ``patch``)."""
    xs = [grid.segments[0][0][0]] + [s[1] for s in grid.segments[0]]
    ys = [grid.segments[1][0][0]] + [s[1] for s in grid.segments[1]]
    zs = [grid.segments[2][0][0]] + [s[1] for s in grid.segments[2]]
    nX, nY, nZ = len(xs), len(ys), len(zs)

    def vid(i, j, k):
        return i + nX * (j + nY * k)

    vertices = [[x, y, z] for z in zs for y in ys for x in xs]
    blocks = []
    for k in range(nZ - 1):
        for j in range(nY - 1):
            for i in range(nX - 1):
                v = [vid(i, j, k), vid(i + 1, j, k), vid(i + 1, j + 1, k), vid(i, j + 1, k),
                     vid(i, j, k + 1), vid(i + 1, j, k + 1), vid(i + 1, j + 1, k + 1), vid(i, j + 1, k + 1)]
                n = [grid.segments[0][i][2], grid.segments[1][j][2], grid.segments[2][k][2]]
                blocks.append(("hex", v, n, "simpleGrading", [1, 1, 1]))
    faces: dict[str, list] = {n: [] for n in ("tank_xmin", "tank_xmax", "tank_ymin", "tank_ymax", "tank_zmin",
                                                "atmosphere")}
    for k in range(nZ - 1):
        for j in range(nY - 1):
            faces["tank_xmin"].append([vid(0, j, k), vid(0, j, k + 1), vid(0, j + 1, k + 1), vid(0, j + 1, k)])
            i = nX - 1
            faces["tank_xmax"].append([vid(i, j, k), vid(i, j + 1, k), vid(i, j + 1, k + 1), vid(i, j, k + 1)])
    for k in range(nZ - 1):
        for i in range(nX - 1):
            faces["tank_ymin"].append([vid(i, 0, k), vid(i + 1, 0, k), vid(i + 1, 0, k + 1), vid(i, 0, k + 1)])
            j = nY - 1
            faces["tank_ymax"].append([vid(i, j, k), vid(i, j, k + 1), vid(i + 1, j, k + 1), vid(i + 1, j, k)])
    for j in range(nY - 1):
        for i in range(nX - 1):
            faces["tank_zmin"].append([vid(i, j, 0), vid(i, j + 1, 0), vid(i + 1, j + 1, 0), vid(i + 1, j, 0)])
            k = nZ - 1
            faces["atmosphere"].append([vid(i, j, k), vid(i + 1, j, k), vid(i + 1, j + 1, k), vid(i, j + 1, k)])
    boundary = []
    if inlet:
        boundary += [INLET, {"type": "patch", "faces": faces["tank_xmin"]}]
    for name in ("tank_xmax", "tank_zmin") if inlet else ("tank_xmin", "tank_xmax", "tank_zmin"):
        boundary += [name, {"type": "wall", "faces": faces[name]}]
    if grid.dim == 2:
        boundary += ["frontBack", {"type": "empty", "faces": faces["tank_ymin"] + faces["tank_ymax"]}]
    else:
        for name in ("tank_ymin", "tank_ymax"):
            boundary += [name, {"type": "wall", "faces": faces[name]}]
    boundary += ["atmosphere", {"type": "patch", "faces": faces["atmosphere"]}]
    return {"convertToMeters": 1, "vertices": vertices, "blocks": blocks, "edges": [], "boundary": boundary,
            "mergePatchPairs": []}


def write_mesh(case_dir: Path, scene, cells_per_dp: float, kind: str = "auto") -> tuple[str, Grid]:
    """Write system/blockMeshDict (box tank) or constant/polyMesh (castellated).

    Returns (kind used, grid). ``kind``: auto, blockmesh, castellated.
    """
    grid = plan_grid(scene, cells_per_dp)
    inlet = wave_inlet_x(scene) is not None
    if kind == "auto":
        kind = "castellated" if needs_castellation(scene) else "blockmesh"
    if kind == "blockmesh":
        if needs_castellation(scene):
            raise ValueError("blockmesh meshes only box tanks; this scene has a bed or structures (use castellated)")
        write_foam_file(Path(case_dir) / "system" / "blockMeshDict", block_mesh_dict(grid, inlet), obj="blockMeshDict",
                        location="system")
    elif kind == "castellated":
        mesh, patches = castellate(scene, grid, inlet)
        write_polymesh(case_dir, mesh, patches)
    else:
        raise ValueError(f"unknown mesh kind {kind!r}")
    return kind, grid


def patch_types(case_dir: Path) -> dict[str, str]:
    """Patch name -> type from constant/polyMesh/boundary (after the mesh exists)."""
    return {k: v["type"] for k, v in _read_boundary(Path(case_dir) / "constant" / "polyMesh" / "boundary").items()}


__all__ = ["Grid", "PolyMesh", "INLET", "wave_inlet_x", "plan_grid", "write_mesh", "read_polymesh", "block_mesh_dict",
           "castellate",
           "write_polymesh", "to_foam", "from_foam", "patch_name", "patch_types"]
