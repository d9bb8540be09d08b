"""Input checks of the FE plugin: the files a structural model reads (its manifest's ``check``) and
doubtful values (its ``estimate``, :func:`advise`).

Called before anything is written, so a load record or mesh that is missing, not a regular file or
too large exits 2 naming its key instead of failing the run later. Imports no numba.
"""

from __future__ import annotations

import math

import numpy as np
from pydantic import BaseModel

from tsunamicase.estimate import fmt_bytes
from tsunamicase.files import data_file


MAX_CHECKED_ELEMENTS = 2e5  # the check lays out meshes up to this size (a second at most)


def _layout_problems(resp, key: str, base) -> list[tuple[str, str]]:
    """What the mesh cannot take: a support selecting no node or naming no node set, a loaded face the
    mesh does not have (found by laying the mesh out, as the run will; no assembly)."""
    from .bcs import named_sets, select_nodes
    from .layout import build_mesh, supports_of

    try:
        mesh, _, _, extra, _ = build_mesh(resp, base)
    except (KeyError, ValueError, OSError) as exc:
        return [(key, f"the structural model cannot be laid out: {exc}")]
    sets = named_sets(mesh.nodes, extra)
    out = []
    for j, (where, _) in enumerate(supports_of(resp) if resp.supports else []):
        if isinstance(where, list) and not where:
            out.append((f"{key}.supports.{j}.where", "an empty list selects no node"))
            continue
        try:
            if len(select_nodes(mesh.nodes, where, sets)) == 0:
                out.append((f"{key}.supports.{j}.where", f"{where!r} selects no node of the mesh"))
        except (KeyError, ValueError) as exc:
            out.append((f"{key}.supports.{j}.where", str(exc).strip("'\"")))
    ld = resp.load
    if ld is not None and ld.source in ("pulse", "step", "design_code", "file"):
        for j, f in enumerate(ld.fe_faces):
            if f not in mesh.faces:
                out.append((f"{key}.load.fe_faces.{j}", f"the FE model has no face '{f}' (faces: {mesh.faces})"))
    if ld is not None:
        for face, fe in ld.face_map.items():
            if fe not in mesh.faces:
                out.append((f"{key}.load.face_map.{face}", f"the FE model has no face '{fe}' (faces: {mesh.faces})"))
    return out


def check_input(scene, effects, options: dict) -> list[tuple[str, str]]:
    problems = []
    base = scene.case.base_dir
    for i, st in enumerate(scene.spec.structures):
        resp = st.response
        if resp is None:
            continue
        key = f"structures.{i}.response"
        with np.errstate(all="ignore"):
            try:
                n = _elements(resp)
            except (OverflowError, ValueError):
                n = float("inf")
        if n is not None and n <= MAX_CHECKED_ELEMENTS:  # (a gmsh mesh: its file is checked below)
            problems += _layout_problems(resp, key, base)
        if resp.load is not None and resp.load.source == "file":
            _, why = data_file(base, resp.load.path, "load file", confine=False)
            if why:
                problems.append((key + ".load.path", why + _hint(resp.load.path)))
        if resp.model == "gmsh" and resp.gmsh is not None:
            _, why = data_file(base, resp.gmsh.path, "gmsh mesh")  # geometry: under the case folder
            if why:
                problems.append((key + ".gmsh.path", why))
    return problems


def _hint(path: str) -> str:
    """A load file under runs/<name>/ is an upstream run's result: say which case writes it."""
    parts = path.replace("\\", "/").split("/")
    if "runs" in parts and parts.index("runs") + 1 < len(parts) - 1:
        return f" (it is written by running the case named '{parts[parts.index('runs') + 1]}' first)"
    return ""


# (low, high, unit, what) of the values a structural model gives; outside, a warning (not a refusal)
RANGES = {"modulus": (1e6, 1e12, "Pa", "from soft rubber (1 MPa) to steel (210 GPa) and beyond"),
          "rho": (100.0, 20000.0, "kg m-3", "from light timber (about 400) to steel (7850) and lead"),
          "size": (1e-4, 1e3, "m", "members and panels of 0.1 mm to 1 km")}


def _range(key, v, what):
    lo, hi, unit, why = RANGES[what]
    if v is not None and not lo <= v <= hi:
        return [(key, f"{v:.4g} {unit} is outside the plausible range {lo:g} to {hi:g} {unit} ({why}): check the "
                 "value and its units")]
    return []


def _sizes(obj, key):
    """Every positive length field of a geometry model (its description ends in '[m]')."""
    out = []
    for name, f in type(obj).model_fields.items():
        v = getattr(obj, name)
        if isinstance(v, float) and (f.description or "").rstrip().endswith("[m]"):
            out += _range(f"{key}.{name}", v, "size")
        elif isinstance(v, BaseModel):
            out += _sizes(v, f"{key}.{name}")
    return out


# memory of a run: the interpreter, and per shell element the assembly and the sparse factorisation
# of the modal solve, whose fill-in grows faster than the element count. Measured (peak RSS) on plate B:
# 1,444 elements 299 MB, 23,104 elements 1,096 MB (mesh 25 and 6.25 mm)
BASE_BYTES, ELEMENT_BYTES, REF_ELEMENTS = 0.3e9, 35e3, 23104.0


def _cells(x: float) -> float:
    """Elements along a length of x element sizes (a float: a mistyped size may make it astronomical)."""
    return float(math.ceil(x)) if x < 1e15 else float(x)


def _elements(resp) -> float | None:
    """Shell elements of the structural model from its geometry and mesh sizes (None: a mesh file)."""
    h, m = resp.mesh.size, resp.mesh
    g = getattr(resp, resp.model, None)
    if resp.model == "plate":
        return _cells(g.width / h) * _cells(g.height / h)
    if resp.model == "stud_wall":
        n = _cells(g.width / h) * _cells(g.height / h)
        if m.loaded_size and m.loaded_below:  # the refined zone: finer rows below loaded_below
            n += _cells(g.width / h) * _cells(min(m.loaded_below, g.height) / m.loaded_size)
        return n * (2 if g.sheathing.sides == 2 else 1)
    if resp.model == "house":
        fine = m.loaded_size or h
        walls = 2 * _cells(g.length / h) * _cells(g.height / h) + _cells(g.width / fine) * _cells(
            g.height / fine) + _cells(g.width / h) * _cells(g.height / h)
        return walls + (_cells(g.length / h) * _cells(g.width / h) if g.roof else 0)
    return None


def advise(scene, effects, options: dict) -> dict:
    """The manifest's ``estimate``: the model's size and memory, and warnings on doubtful material
    values, sizes and stud layouts."""
    warns, rows, memory, mem_key = [], [], 0.0, ""
    for i, st in enumerate(scene.spec.structures):
        resp = st.response
        if resp is None:
            continue
        with np.errstate(all="ignore"):
            try:
                n = _elements(resp)
            except (OverflowError, ValueError):
                n = float("inf")
        if n is None:
            continue
        mem = BASE_BYTES + ELEMENT_BYTES * n * max(1.0, n / REF_ELEMENTS) ** 0.5
        if mem > memory:
            memory, mem_key = mem, f"structures.{i}.response.mesh.size"
        rows.append((f"{st.name}: elements", f"about {n:,.0f} shells, {fmt_bytes(mem)} of memory"))
    for i, st in enumerate(scene.spec.structures):
        resp = st.response
        if resp is None:
            continue
        key = f"structures.{i}.response"
        for name, m in resp.materials.items():
            for field in ("E", "E1", "E2", "G12", "G13", "G23"):
                warns += _range(f"{key}.materials.{name}.{field}", getattr(m, field), "modulus")
            warns += _range(f"{key}.materials.{name}.rho", m.rho, "rho")
        geom = getattr(resp, resp.model, None)
        if geom is not None:
            warns += _sizes(geom, f"{key}.{resp.model}")
            studs, width = getattr(geom, "studs", None), getattr(geom, "width", None)
            if studs is not None and width is not None and studs.spacing >= width:
                warns.append((f"{key}.{resp.model}.studs.spacing", f"stud spacing {studs.spacing:g} m is not "
                              f"less than the wall width {width:g} m: the wall has no stud between its ends"))
    out = {"warnings": warns, "rows": rows, "memory_bytes": memory}
    if mem_key:
        out.update(memory_key=mem_key, memory_hint="make the mesh coarser or the structure smaller")
    return out
