"""Input checks of the FE plugin: the files a structural model reads (its manifest's ``check``) and
doubtful values (its ``estimate``, :func:`advise`).

Called before anything is written, so a load record or mesh that is missing, not a regular file or
too large exits 2 naming its key instead of failing the run later. Imports no numba.
"""

from __future__ import annotations

from tsunamicase.files import data_file


def check_input(scene, effects, options: dict) -> list[tuple[str, str]]:
    problems = []
    base = scene.case.base_dir
    for i, st in enumerate(scene.spec.structures):
        resp = st.response
        if resp is None:
            continue
        key = f"structures.{i}.response"
        if resp.load is not None and resp.load.source == "file":
            _, why = data_file(base, resp.load.path, "load file", confine=False)
            if why:
                problems.append((key + ".load.path", why + _hint(resp.load.path)))
        if resp.model == "gmsh" and resp.gmsh is not None:
            _, why = data_file(base, resp.gmsh.path, "gmsh mesh", confine=False)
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
        elif hasattr(v, "model_fields"):
            out += _sizes(v, f"{key}.{name}")
    return out


def advise(scene, effects, options: dict) -> dict:
    """The manifest's ``estimate``: warnings on doubtful material values, sizes and stud layouts."""
    warns = []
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
    return {"warnings": warns}
