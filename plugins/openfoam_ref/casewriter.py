"""Write an interFoam (ESI v1912) case for a scene: dictionaries, fields, mesh, function objects.

Every dictionary is Python data serialised by :mod:`foamdict`. The case is written in
two stages because the probes are placed on the mesh's own faces:

1. :func:`write_case` -- controlDict (no function objects yet), fvSchemes, fvSolution,
   transportProperties, turbulenceProperties, g, setFieldsDict, decomposeParDict, the
   mesh (blockMeshDict or a castellated polyMesh, see :mod:`mesh`) and the 0/ fields;
2. :func:`write_functions` -- once constant/polyMesh exists: reads it, places the
   sampling faces of every pressure probe, and rewrites controlDict with the function
   objects (patchProbes, probes, interfaceHeight, forces). The plan that maps the
   samples back to the scene's probes, gauges and surfaces is written to
   ``tsunamicase.json`` beside the case, so :mod:`parser` can read a case directory
   on its own.

Pressure convention (same as SPH): gauge pressure, positive in compression. interFoam
solves for ``p_rgh = p - rho g.x`` (hRef = 0); its ``p`` at a point at height z in
still air above is ``-rho_air g z``. We report ``p_gauge = p + rho_air g z``, the
pressure above the local atmospheric pressure, which is 0 in still air and
``rho_w g (h - z)`` under a still water surface at h.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from . import mesh as M
from . import waves as W
from .foamdict import Dimensions, Quoted, Uniform, write_foam_file, write_raw_list

AIR_NU = 1.48e-5

DIMLESS = Dimensions([0, 0, 0, 0, 0, 0, 0])


@dataclass
class CaseInfo:
    """What the runner and the parser need to know about a written case."""

    dim: int
    thickness: float | None
    h: float
    mesh_kind: str
    t_end: float
    output_interval: float
    rho_water: float
    rho_air: float
    g: float
    probes: list[dict] = field(default_factory=list)  # per scene probe: name, samples [(fo, col, w)], z
    gauges: list[dict] = field(default_factory=list)  # per gauge: name, col, z_loc, still_level
    surfaces: list[dict] = field(default_factory=list)  # per surface label: how its force is formed
    front: dict | None = None  # surge-front sampling: axis, along (per column), start
    n_cells: int = 0
    wave: dict | None = None  # the inlet wave: patch, x, kind, model (and why), height, period, depth

    def save(self, case_dir: Path) -> None:
        (Path(case_dir) / "tsunamicase.json").write_text(json.dumps(asdict(self), indent=1))

    @classmethod
    def load(cls, case_dir: Path) -> "CaseInfo":
        return cls(**json.loads((Path(case_dir) / "tsunamicase.json").read_text()))


def _opt(options: dict, key: str, default):
    v = options.get(key, default)
    return default if v is None else v


# ------------------------------------------------------------------ dictionaries
def control_dict(scene, options: dict, functions: dict | None = None) -> dict:
    h = scene.dp / float(_opt(options, "cells_per_dp", 1.0))
    hmax = max(scene.max_water_depth(), h)
    dt0 = min(scene.output_interval, 0.05 * h / math.sqrt(scene.g * hmax))
    d = {
        "application": "interFoam",
        "startFrom": "startTime",
        "startTime": 0,
        "stopAt": "endTime",
        "endTime": float(scene.t_end),
        "deltaT": float(dt0),
        "writeControl": "adjustableRunTime",
        "writeInterval": float(scene.t_end),
        "purgeWrite": 0,
        "writeFormat": "ascii",
        "writePrecision": 8,
        "writeCompression": "off",
        "timeFormat": "general",
        "timePrecision": 8,
        "runTimeModifiable": False,
        "adjustTimeStep": True,
        "maxCo": float(_opt(options, "max_co", 0.5)),
        "maxAlphaCo": float(_opt(options, "max_alpha_co", 0.5)),
        "maxDeltaT": float(scene.output_interval),
    }
    if functions:
        d["functions"] = functions
    return d


def fv_schemes() -> dict:
    """The damBreak tutorial's schemes (v1912): Euler, vanLeer/MULES for alpha."""
    return {
        "ddtSchemes": {"default": "Euler"},
        "gradSchemes": {"default": ("Gauss", "linear")},
        "divSchemes": {
            "div(rhoPhi,U)": ("Gauss", "linearUpwind", "grad(U)"),
            "div(phi,alpha)": ("Gauss", "vanLeer"),
            "div(phirb,alpha)": ("Gauss", "linear"),
            "div(((rho*nuEff)*dev2(T(grad(U)))))": ("Gauss", "linear"),
        },
        "laplacianSchemes": {"default": ("Gauss", "linear", "corrected")},
        "interpolationSchemes": {"default": "linear"},
        "snGradSchemes": {"default": "corrected"},
    }


def fv_solution() -> dict:
    return {
        "solvers": {
            Quoted("alpha.water.*"): {"nAlphaCorr": 2, "nAlphaSubCycles": 1, "cAlpha": 1, "MULESCorr": True,
                                      "nLimiterIter": 5, "solver": "smoothSolver", "smoother": "symGaussSeidel",
                                      "tolerance": 1e-8, "relTol": 0},
            Quoted("pcorr.*"): {"solver": "PCG", "preconditioner": "DIC", "tolerance": 1e-5, "relTol": 0},
            "p_rgh": {"solver": "PCG", "preconditioner": "DIC", "tolerance": 1e-7, "relTol": 0.05},
            "p_rghFinal": {"$p_rgh": None, "relTol": 0},
            Quoted("U.*"): {"solver": "smoothSolver", "smoother": "symGaussSeidel", "tolerance": 1e-6, "relTol": 0},
        },
        "PIMPLE": {"momentumPredictor": False, "nOuterCorrectors": 1, "nCorrectors": 3,
                   "nNonOrthogonalCorrectors": 0},
        "relaxationFactors": {"equations": {Quoted(".*"): 1}},
    }


def transport_properties(scene, options: dict) -> dict:
    return {
        "phases": ["water", "air"],
        "water": {"transportModel": "Newtonian", "nu": float(scene.nu), "rho": float(scene.rho0)},
        "air": {"transportModel": "Newtonian", "nu": AIR_NU, "rho": float(_opt(options, "air_density", 1.2))},
        "sigma": float(_opt(options, "surface_tension", 0.07)),
    }


def set_fields_dict(scene, grid: M.Grid) -> dict:
    big = 1e3 * max(1.0, float(np.abs(grid.lines[0]).max()), float(np.abs(grid.lines[2]).max()))
    regions = []
    for lo, hi in scene.water_blocks:
        a, b = M.to_foam(lo, scene.dim)[0], M.to_foam(hi, scene.dim)[0]
        if scene.dim == 2:
            a[1], b[1] = -big, big
        regions += ["boxToCell", {"box": (a.tolist(), b.tolist()),
                                  "fieldValues": [("volScalarFieldValue", "alpha.water", 1)]}]
    for level, x0, x1 in scene.still_water:
        a = [x0, -big, -big]
        b = [x1, big, level]
        regions += ["boxToCell", {"box": (a, b), "fieldValues": [("volScalarFieldValue", "alpha.water", 1)]}]
    return {"defaultFieldValues": [("volScalarFieldValue", "alpha.water", 0)], "regions": regions}


def decompose_par_dict(n: int) -> dict:
    return {"numberOfSubdomains": int(n), "method": "simple", "coeffs": {"n": [int(n), 1, 1]},
            "distributed": False, "roots": []}


MAPPED_INLET = {  # the solitary inlet: values from constant/boundaryData/inlet (write_solitary_inlet)
    "U": {"type": "timeVaryingMappedFixedValue", "offset": [0.0, 0.0, 0.0], "setAverage": False, "mapMethod": "nearest",
          "value": Uniform([0, 0, 0])},
    "p_rgh": {"type": "fixedFluxPressure", "value": Uniform(0)},
    "alpha.water": {"type": "timeVaryingMappedFixedValue", "offset": 0.0, "setAverage": False, "mapMethod": "nearest",
                    "value": Uniform(0)},
}


def _bc(ptype: str, field_name: str, patch: str = "", inlet: str | None = None) -> dict:
    if ptype == "empty":
        return {"type": "empty"}
    if patch == M.INLET and inlet == W.GORING_INLET:
        return MAPPED_INLET[field_name]
    if patch == M.INLET:  # the wave inlet: v1912's wave boundary conditions (constant/waveProperties)
        return {"U": {"type": "waveVelocity", "value": Uniform([0, 0, 0])},
                "p_rgh": {"type": "fixedFluxPressure", "value": Uniform(0)},
                "alpha.water": {"type": "waveAlpha", "value": Uniform(0)}}[field_name]
    if ptype == "patch":  # the open roof
        return {"U": {"type": "pressureInletOutletVelocity", "value": Uniform([0, 0, 0])},
                "p_rgh": {"type": "totalPressure", "p0": Uniform(0)},
                "alpha.water": {"type": "inletOutlet", "inletValue": Uniform(0), "value": Uniform(0)}}[field_name]
    return {"U": {"type": "noSlip"}, "p_rgh": {"type": "fixedFluxPressure", "value": Uniform(0)},
            "alpha.water": {"type": "zeroGradient"}}[field_name]


def write_fields(case_dir: Path, patches: dict[str, str], inlet: str | None = None) -> None:
    specs = {"U": ("volVectorField", Dimensions([0, 1, -1, 0, 0, 0, 0]), Uniform([0, 0, 0])),
             "p_rgh": ("volScalarField", Dimensions([1, -1, -2, 0, 0, 0, 0]), Uniform(0)),
             "alpha.water": ("volScalarField", DIMLESS, Uniform(0))}
    for name, (cls, dims, val) in specs.items():
        body = {"dimensions": dims, "internalField": val,
                "boundaryField": {p: _bc(t, name, p, inlet) for p, t in patches.items()}}
        write_foam_file(Path(case_dir) / "0" / name, body, cls=cls, obj=name, location="0")


# ------------------------------------------------------------------ stage 1
def write_case(scene, case_dir: Path, options: dict) -> tuple[CaseInfo, M.Grid]:
    """Write everything but the function objects; returns the info and the grid.

    After this, the runner runs blockMesh when ``info.mesh_kind == "blockmesh"``, then
    calls :func:`write_fields_for_mesh` and :func:`write_functions`.
    """
    if scene.tank_lo is None:
        raise ValueError("the OpenFOAM plugin needs domain.tank")
    inlet = None
    if scene.wave is not None:
        problems = check_scene(scene, options)
        if problems:
            raise ValueError("; ".join(f"{k}: {m}" for k, m in problems))
        inlet = W.inlet_wave(scene.wave, float(scene.g), float(scene.wave.spec.x0), options)
    if scene.periodic_axis is not None:
        raise NotImplementedError("periodic domains are not written for OpenFOAM yet")
    case_dir = Path(case_dir)
    for sub in ("system", "constant", "0"):
        (case_dir / sub).mkdir(parents=True, exist_ok=True)
    write_foam_file(case_dir / "system" / "controlDict", control_dict(scene, options), obj="controlDict",
                    location="system")
    write_foam_file(case_dir / "system" / "fvSchemes", fv_schemes(), obj="fvSchemes", location="system")
    write_foam_file(case_dir / "system" / "fvSolution", fv_solution(), obj="fvSolution", location="system")
    write_foam_file(case_dir / "constant" / "transportProperties", transport_properties(scene, options),
                    obj="transportProperties", location="constant")
    write_foam_file(case_dir / "constant" / "turbulenceProperties", {"simulationType": "laminar"},
                    obj="turbulenceProperties", location="constant")
    write_foam_file(case_dir / "constant" / "g", {"dimensions": Dimensions([0, 1, -2, 0, 0, 0, 0]),
                                                  "value": [0.0, 0.0, -float(scene.g)]},
                    cls="uniformDimensionedVectorField", obj="g", location="constant")
    kind, grid = M.write_mesh(case_dir, scene, float(_opt(options, "cells_per_dp", 1.0)),
                              str(_opt(options, "mesh", "auto")))
    write_foam_file(case_dir / "system" / "setFieldsDict", set_fields_dict(scene, grid), obj="setFieldsDict",
                    location="system")
    if inlet is not None and inlet.model != W.GORING_INLET:
        write_foam_file(case_dir / "constant" / "waveProperties",
                        W.wave_properties(M.INLET, inlet, inlet_depth(scene)),
                        obj="waveProperties", location="constant")
    n = int(_opt(options, "threads", 1))
    write_foam_file(case_dir / "system" / "decomposeParDict", decompose_par_dict(max(n, 1)),
                    obj="decomposeParDict", location="system")
    info = CaseInfo(dim=scene.dim, thickness=grid.thickness, h=grid.h, mesh_kind=kind, t_end=float(scene.t_end),
                    output_interval=float(scene.output_interval), rho_water=float(scene.rho0),
                    rho_air=float(_opt(options, "air_density", 1.2)), g=float(scene.g), n_cells=grid.n_cells)
    if inlet is not None:
        info.wave = {"patch": M.INLET, "x": float(scene.wave.spec.x0), "kind": scene.wave.kind, "model": inlet.model,
                     "reason": inlet.reason, "height": inlet.target_height, "period": inlet.period,
                     "depth": inlet.depth, "depth_ref": inlet_depth(scene), **_plain(inlet.info)}
    return info, grid


def _plain(d: dict) -> dict:
    """The JSON-able scalars of a dict (numpy numbers as Python ones)."""
    def conv(v):
        if isinstance(v, (bool, np.bool_)):
            return bool(v)
        if isinstance(v, (int, np.integer)):
            return int(v)
        return float(v) if isinstance(v, (float, np.floating)) else v
    keep = (str, bool, float, int, np.number, np.bool_)
    return {k: conv(v) for k, v in d.items() if v is None or isinstance(v, keep)}


# ------------------------------------------------------------------ waves: input checks
def check_input(scene, effects, options: dict) -> list[tuple[str, str]]:
    """The manifest's ``check``: what this plugin cannot write, as (YAML key, message).

    Called before anything runs, so bad input exits 2 naming its key."""
    problems: list[tuple[str, str]] = []
    if scene.tank_lo is None:
        problems.append(("domain.tank", "the OpenFOAM plugin needs a tank (domain.tank)"))
        return problems
    if scene.periodic_axis is not None:
        problems.append(("domain.periodic", "periodic domains are not written for OpenFOAM"))
    return problems + check_scene(scene, dict(options or {}))


def _still_level_at(scene, x: float) -> float | None:
    for level, xa, xb in scene.still_water:
        if xa - 1e-9 <= x <= xb + 1e-9:
            return float(level)
    for lo, hi in scene.water_blocks:
        if lo[0] - 1e-9 <= x <= hi[0] + 1e-9:
            return float(hi[-1])
    return None


def inlet_depth(scene) -> float:
    """Still-water depth over the bed at the inlet (the paddle's rest position)."""
    x0 = float(scene.wave.spec.x0)
    level = _still_level_at(scene, x0)
    return float(level - scene.bed_z(np.array([x0]))[0]) if level is not None else float(scene.wave.spec.depth)


def check_scene(scene, options: dict) -> list[tuple[str, str]]:
    """Problems (YAML key, message) of a scene the OpenFOAM plugin cannot write as asked.

    With a wave maker: the wave kind and its model (``solver.openfoam.wave_model``), a
    delayed start, the still water and the depth at the inlet (the paddle's ``depth``
    must be the water depth at ``x0``: the inlet imposes the wave over the meshed water
    column), and everything the case measures or builds must lie downstream of the
    inlet (the tank behind the paddle is not meshed).
    """
    problems: list[tuple[str, str]] = []
    if scene.wave is None:
        return problems
    kind, w = scene.wave.kind, scene.wave.spec
    key = f"wave.{kind}"
    forced = options.get("wave_model") or "auto"
    if kind == "regular_piston":
        if forced not in ("auto",) + W.REGULAR_MODELS:
            problems.append(("solver.openfoam.wave_model", f"{forced!r} is not a regular-wave model of v1912 "
                             f"({', '.join(W.REGULAR_MODELS)}, or auto) for {key}"))
    elif kind == "solitary_piston":
        if forced != "auto":
            problems.append(("solver.openfoam.wave_model", f"{forced!r} for {key}: v1912's solitary wave models "
                             "(Boussinesq, Grimshaw, McCowan) are broken in this build (their base class reads "
                             "waveAngle before setting it: SIGSEGV / SIGFPE or a garbage x0); leave it auto (the "
                             "inlet then imposes the paddle's own velocity, docs/openfoam.md)"))
    else:
        problems.append((key, "not written for OpenFOAM: the v1912 inlet makes regular_piston and solitary_piston "
                         "waves only (run this case with SPH alone)"))
        return problems
    if w.start > 0:
        problems.append((key + ".start", f"the v1912 inlet starts its wave at t = 0; a delayed start ({w.start} s) "
                         "is not written for OpenFOAM"))
    x0 = float(w.x0)
    level = _still_level_at(scene, x0)
    if level is None:
        problems.append((key + ".x0", f"no still water at the inlet x0 = {x0} m (the OpenFOAM inlet needs water)"))
    else:
        depth = level - float(scene.bed_z(np.array([x0]))[0])
        h_cell = scene.dp / float(_opt(options, "cells_per_dp", 1.0))
        if abs(depth - w.depth) > max(0.5 * h_cell, 0.01 * w.depth):
            problems.append((key + ".depth", f"{w.depth} m, but the water at the inlet x0 = {x0} m is {depth:.4g} m "
                             "deep (still level minus bed): the OpenFOAM inlet imposes the wave over that column"))
    for name, p in zip(scene.probes.names, scene.probes.position):
        if p[0] < x0:
            problems.append(("requests.pressure", f"probe {name} at x = {p[0]:.4g} m lies behind the inlet x0 = {x0} "
                             "m (not meshed in OpenFOAM)"))
    for name, p in zip(scene.gauges.names, scene.gauges.position):
        if p[0] < x0:
            problems.append(("requests.elevation", f"gauge {name} at x = {p[0]:.4g} m lies behind the inlet x0 = {x0} "
                             "m (not meshed in OpenFOAM)"))
    for name, p in zip(scene.vprobe_names, scene.vprobe_position):
        if p[0] < x0:
            problems.append(("requests.velocity", f"probe {name} at x = {p[0]:.4g} m lies behind the inlet x0 = "
                             f"{x0} m (not meshed in OpenFOAM)"))
    for i, s in enumerate(scene.structures):
        if s.kind is not None and s.lo is not None and s.lo[0] < x0:
            problems.append((f"structures.{i}", f"{s.name} reaches x = {s.lo[0]:.4g} m, behind the inlet x0 = {x0} m"))
    for label in scene.surfaces:
        if label.startswith("tank.xmin"):
            problems.append(("requests", f"{label}: the tank's x-min wall is the wave inlet in OpenFOAM"))
    return problems


def write_fields_for_mesh(case_dir: Path, scene=None, info: CaseInfo | None = None) -> dict[str, str]:
    """The 0/ fields once the mesh exists (and, for a solitary wave, the inlet's boundaryData)."""
    patches = M.patch_types(case_dir)
    inlet = info.wave["model"] if info is not None and info.wave else None
    if inlet == W.GORING_INLET:
        write_solitary_inlet(case_dir, scene, info)
    write_fields(case_dir, patches, inlet)
    return patches


def write_solitary_inlet(case_dir: Path, scene, info: CaseInfo) -> None:
    """constant/boundaryData/inlet: the inlet face centres and, per time, U and alpha.water.

    U is the paddle's velocity on every face below the level (the whole face moves, so the
    water flux of the interface face is alpha U exactly), 0 above; alpha is the face's wet
    fraction under the level base + h + eta(t) (:func:`waves.solitary_inlet_series`)."""
    pm = M.read_polymesh(case_dir)
    p = pm.patches[M.INLET]
    idx = np.arange(p["startFace"], p["startFace"] + p["nFaces"])
    cen, _ = pm.patch_geometry(M.INLET)
    P = pm.points[np.asarray(pm.faces)[idx]]
    zlo, zhi = P[:, :, 2].min(1), P[:, :, 2].max(1)
    base = float(zlo.min())
    w = scene.wave.spec
    dur = float(scene.paddle_motion.t[-1])
    dt = float(np.clip(scene.output_interval, dur / 1000.0, dur / 200.0))  # 200 to 1000 tables over the motion
    t, U, eta = W.solitary_inlet_series(scene.paddle_motion, float(w.height), info.wave["depth_ref"], float(scene.g),
                                        float(scene.t_end), dt)
    root = Path(case_dir) / "constant" / "boundaryData" / M.INLET
    write_raw_list(root / "points", cen)
    for ti, ui, ei in zip(t, U, eta):
        level = base + info.wave["depth_ref"] + ei
        frac = np.clip((level - zlo) / np.maximum(zhi - zlo, 1e-300), 0.0, 1.0)
        u = np.where(frac > 0, ui, 0.0)
        d = root / _time_name(ti)
        write_raw_list(d / "U", np.stack([u, np.zeros_like(u), np.zeros_like(u)], 1))
        write_raw_list(d / "alpha.water", frac)
    info.wave["table_dt"] = dt
    info.wave["table_times"] = int(len(t))


def _time_name(t: float) -> str:
    """An OpenFOAM time-directory name (what timeName writes for 'general' format, 8 digits)."""
    return f"{t:.8g}"


# ------------------------------------------------------------------ stage 2: probes
def _bracket_2d(cen: np.ndarray, p: np.ndarray, n: np.ndarray, h: float) -> list[tuple[int, float]]:
    """Faces (index, weight) whose linear interpolation gives the value at p on a 2-D patch.

    cen: face centres (x, z); p: probe (x, z); n: normal of the face at p. Faces are the
    ones lying within h/2 of the line through p along the face; the two that bracket p
    along the face are interpolated linearly; a probe beyond the last face takes it.
    """
    t = np.array([n[1], -n[0]]) if np.linalg.norm(n) > 0 else np.array([0.0, 1.0])
    d = cen - p
    s = d @ t
    off = np.abs(d @ (n if np.linalg.norm(n) > 0 else np.array([1.0, 0.0])))
    near = np.nonzero(off <= 0.5 * h + 1e-9 * max(1.0, h))[0]
    dist = np.linalg.norm(d, axis=1)
    if len(near) == 0:
        return [(int(dist.argmin()), 1.0)]
    j0 = near[np.abs(s[near]).argmin()]
    if abs(s[j0]) <= 1e-9 * max(1.0, h) or len(near) < 2:
        return [(int(j0), 1.0)]
    below = near[s[near] < 0]
    above = near[s[near] > 0]
    if len(below) == 0 or len(above) == 0:
        return [(int(j0), 1.0)]
    a = below[s[below].argmax()]
    b = above[s[above].argmin()]
    if s[b] - s[a] > 2.5 * h:  # a gap in the patch (the face is split): nearest only
        return [(int(j0), 1.0)]
    w = float(-s[a] / (s[b] - s[a]))
    return [(int(a), 1.0 - w), (int(b), w)]


def _bracket_3d(cen: np.ndarray, p: np.ndarray, n: np.ndarray, h: float) -> list[tuple[int, float]]:
    """Faces (index, weight) interpolating bilinearly to p on a grid-aligned 3-D patch.

    For a face whose normal lies along a grid axis the patch faces near p form a grid in
    the two other axes: the four faces around p get bilinear weights. Otherwise, or when
    one of the four is missing (an edge or a gap), the nearest face alone.
    """
    dist = np.linalg.norm(cen - p, axis=1)
    nearest = [(int(dist.argmin()), 1.0)]
    nn = np.abs(np.asarray(n, float))
    if len(nn) != 3 or nn.max() < 0.999:
        return nearest
    ax = int(nn.argmax())
    others = [a for a in range(3) if a != ax]
    tol = 1e-9 * max(1.0, h)
    near = np.nonzero(np.abs(cen[:, ax] - p[ax]) <= 0.5 * h + tol)[0]
    if len(near) == 0:
        return nearest
    brackets = []
    for a in others:
        c = np.unique(np.round(cen[near, a], 12))
        lo, hi = c[c <= p[a] + tol], c[c >= p[a] - tol]
        if len(lo) == 0 or len(hi) == 0:  # beyond the patch's last faces along this axis: take the edge row
            edge = float(hi.min() if len(lo) == 0 else lo.max())
            brackets.append([(edge, 1.0)])
            continue
        c0, c1 = float(lo.max()), float(hi.min())
        if c1 - c0 > 2.5 * h:
            return nearest
        t = 0.0 if c1 - c0 < tol else (p[a] - c0) / (c1 - c0)
        brackets.append([(c0, 1.0 - t), (c1, t)] if c1 - c0 >= tol else [(c0, 1.0)])
    out: dict[int, float] = {}
    for c0, w0 in brackets[0]:
        for c1, w1 in brackets[1]:
            if w0 * w1 <= 1e-12:
                continue
            on = (np.abs(cen[near, others[0]] - c0) < tol + 1e-9) & (np.abs(cen[near, others[1]] - c1) < tol + 1e-9)
            m = near[on]
            if len(m) == 0:
                return nearest
            j = int(m[0])
            out[j] = out.get(j, 0.0) + w0 * w1
    return list(out.items()) or nearest


def _sample_plan(scene, pm: M.PolyMesh, info: CaseInfo):
    """Per scene probe: which sampling locations on which patch, with weights."""
    dim = scene.dim
    walls = [n for n, p in pm.patches.items() if p["type"] == "wall"]
    geo = {n: pm.patch_geometry(n) for n in walls}
    per_patch: dict[str, list[list[float]]] = {}
    interior: list[list[float]] = []
    probes = []
    for i, name in enumerate(scene.probes.names):
        p = scene.probes.position[i]
        nrm = scene.probes.normal[i]
        label = scene.probes.surface[i]
        pf = M.to_foam(p, dim)[0]
        meta = {"normal": np.asarray(nrm, float).tolist(), "weight": float(scene.probes.weight[i]),
                "surface": label}
        if np.linalg.norm(nrm) == 0 or not walls:
            interior.append(pf.tolist())
            probes.append({"name": name, "samples": [["interior", len(interior) - 1, 1.0]], "z": float(pf[2]),
                           "position": pf.tolist(), "sampled": [pf.tolist()], **meta})
            continue
        patch = None
        if label:
            struct, face = label.split(".", 1)
            cand = M.patch_name(struct, face) if struct != "tank" else f"tank_{face}"
            if cand in geo and len(geo[cand][0]):
                patch = cand
        if patch is None:  # nearest wall face of any wall patch
            best = np.inf
            for n_, (c, _) in geo.items():
                if len(c) == 0:
                    continue
                d = np.linalg.norm(c - pf, axis=1).min()
                if d < best:
                    best, patch = d, n_
        cen, S = geo[patch]
        if dim == 2:
            picks = _bracket_2d(M.from_foam(cen, 2), p, nrm, info.h)
        else:
            picks = _bracket_3d(cen, pf, nrm, info.h)
        locs = per_patch.setdefault(patch, [])
        samples, sampled = [], []
        for j, w in picks:
            loc = cen[j].tolist()
            if loc in locs:
                col = locs.index(loc)
            else:
                locs.append(loc)
                col = len(locs) - 1
            samples.append([f"pressure_{patch}", col, w])
            sampled.append(loc)
        probes.append({"name": name, "samples": samples, "z": float(pf[2]), "position": pf.tolist(),
                       "sampled": sampled, "patch": patch, **meta})
    return per_patch, interior, probes, geo


def _cell_weights(grid: M.Grid, p: np.ndarray, active) -> list[tuple[list[float], float]]:
    """Cell centres around a point (OpenFOAM coords) and their multilinear weights.

    Axes with a single cell (the 2-D y layer) take that cell. A centre inside a solid
    (``active(centre)`` False) is dropped and the remaining weights renormalised.
    """
    per_axis = []
    for ax, c in enumerate(grid.centres()):
        if len(c) == 1:
            per_axis.append([(c[0], 1.0)])
            continue
        k = int(np.clip(np.searchsorted(c, p[ax]) - 1, 0, len(c) - 2))
        t = float(np.clip((p[ax] - c[k]) / (c[k + 1] - c[k]), 0.0, 1.0))
        per_axis.append([(c[k], 1.0 - t), (c[k + 1], t)])
    out = []
    for a in per_axis[0]:
        for b in per_axis[1]:
            for d in per_axis[2]:
                w = a[1] * b[1] * d[1]
                if w > 1e-12:
                    out.append(([float(a[0]), float(b[0]), float(d[0])], w))
    keep = [(loc, w) for loc, w in out if active(np.array([loc]))[0]]
    if not keep:
        keep = [max(out, key=lambda x: x[1])]
    tot = sum(w for _, w in keep)
    return [(loc, w / tot) for loc, w in keep]


def write_functions(scene, case_dir: Path, options: dict, info: CaseInfo, grid: M.Grid) -> CaseInfo:
    """Place the probes on the mesh and write controlDict's function objects."""
    case_dir = Path(case_dir)
    pm = M.read_polymesh(case_dir)
    info.n_cells = pm.n_cells
    per_patch, interior, probes, geo = _sample_plan(scene, pm, info)

    def active(pts):
        return ~scene.inside_solid(M.from_foam(pts, scene.dim))

    every_step = {"writeControl": "timeStep", "writeInterval": 1}
    fos: dict = {}
    for patch, locs in per_patch.items():
        fos[f"pressure_{patch}"] = {"type": "patchProbes", "libs": [Quoted("libsampling.so")], "patch": patch,
                                    "fields": ["p"], "probeLocations": locs, **every_step}
    # interior probes: multilinear interpolation between the surrounding cell centres
    int_locs: list[list[float]] = []
    for pr in probes:
        if pr["samples"][0][0] != "interior":
            continue
        samples, sampled = [], []
        for loc, w in _cell_weights(grid, np.array(pr["position"]), active):
            if loc not in int_locs:
                int_locs.append(loc)
            samples.append(["pressure_interior", int_locs.index(loc), w])
            sampled.append(loc)
        pr["samples"], pr["sampled"] = samples, sampled
    if int_locs:
        fos["pressure_interior"] = {"type": "probes", "libs": [Quoted("libsampling.so")], "fields": ["p"],
                                    "probeLocations": int_locs, **every_step}
    info.probes = probes
    # gauges: alpha.water at every cell centre of the vertical column through the gauge;
    # the water depth is sum(alpha * dz) (interfaceHeight is not in v1912)
    gauges = []
    g_locs: list[list[float]] = []
    if len(scene.gauges.names):
        xc, yc, zc = grid.centres()
        zl = grid.lines[2]
        dz = np.diff(zl)
        for k, gname in enumerate(scene.gauges.names):
            x = scene.gauges.position[k]
            p3 = np.array([x[0], 0.0 if scene.dim == 2 else x[1], zc[0]])
            columns = []
            for loc, w in _cell_weights(grid, p3, lambda pts: np.ones(len(pts), bool)):
                if loc[2] != zc[0] and len(zc) > 1:
                    continue  # only the horizontal weights (the column's foot)
                col = np.stack([np.full(len(zc), loc[0]), np.full(len(zc), loc[1]), zc], 1)
                wet = active(col)
                cols = []
                for q in np.nonzero(wet)[0]:
                    g_locs.append(col[q].tolist())
                    cols.append(len(g_locs) - 1)
                base = float(zl[np.nonzero(wet)[0][0]]) if wet.any() else float(zl[-1])
                columns.append({"cols": cols, "dz": dz[wet].tolist(), "base": base, "w": w, "x": loc[0],
                                "y": loc[1]})
            tot = sum(c["w"] for c in columns)
            for c in columns:
                c["w"] /= tot
            gauges.append({"name": gname, "columns": columns, "position": np.asarray(x, float).tolist(),
                           "still_level": float(scene.gauges.still_level)})
        fos["elevation"] = {"type": "probes", "libs": [Quoted("libsampling.so")], "fields": ["alpha.water"],
                            "probeLocations": g_locs, **every_step}
    info.gauges = gauges
    # surge front: alpha.water in the lowest fluid cell of every column; the front is the
    # outer face of the farthest column with alpha >= 0.5 (cell-size resolution), in the
    # direction the water runs (away from the side of the tank holding the water blocks)
    info.front = None
    if scene.front_axis is not None:
        ax = 0 if scene.front_axis == 0 else 1
        xc, yc, zc = grid.centres()
        lines = grid.lines[ax]
        half = {float(c): 0.5 * (b - a) for a, b, c in zip(lines[:-1], lines[1:], grid.centres()[ax])}
        mid = 0.5 * (float(scene.tank_lo[scene.front_axis]) + float(scene.tank_hi[scene.front_axis]))
        wc = [0.5 * (lo[scene.front_axis] + hi[scene.front_axis]) for lo, hi in scene.water_blocks]
        sign = -1.0 if wc and np.mean(wc) > mid else 1.0
        locs, along = [], []
        ys = yc if scene.dim == 3 else yc[:1]
        for x in xc:
            for y in ys:
                col = np.stack([np.full(len(zc), x), np.full(len(zc), y), zc], 1)
                wet = np.nonzero(active(col))[0]
                if len(wet):
                    locs.append(col[wet[0]].tolist())
                    c = float(x if ax == 0 else y)
                    along.append(c + sign * half[c])
        if locs:
            fos["front"] = {"type": "probes", "libs": [Quoted("libsampling.so")], "fields": ["alpha.water"],
                            "probeLocations": locs, **every_step}
            start = [float(lo[scene.front_axis] if sign < 0 else hi[scene.front_axis])
                     for lo, hi in scene.water_blocks]
            info.front = {"axis": int(scene.front_axis), "along": along, "sign": sign,
                          "start": (min(start) if sign < 0 else max(start)) if start else float(along[0])}
    # surfaces: planar faces with their own patch use the forces object; others sum panel probes
    surfaces = []
    for label, idx in scene.surfaces.items():
        struct, face = label.split(".", 1)
        sface = scene.structure(struct).faces[face]
        patch = M.patch_name(struct, face) if struct != "tank" else f"tank_{face}"
        planar = sface.normal is not None and patch in geo and len(geo[patch][0]) > 0
        if planar:
            cen, S = geo[patch]
            inward = -M.to_foam(np.asarray(sface.normal, float)[None], scene.dim)[0]
            inward /= np.linalg.norm(inward)
            corr = (info.rho_air * info.g * (cen[:, 2:3] * S)).sum(0)  # N: gauge correction, + to the FO force
            fos[f"force_{patch}"] = {"type": "forces", "libs": [Quoted("libforces.so")], "patches": [patch],
                                     "rho": "rho", "p": "p", "U": "U", "CofR": [0.0, 0.0, 0.0], **every_step}
            surfaces.append({"label": label, "method": "forces", "fo": f"force_{patch}", "direction": inward.tolist(),
                             "air_correction": corr.tolist(), "patch": patch})
        else:
            surfaces.append({"label": label, "method": "panels", "probes": [int(i) for i in idx],
                             "weights": [float(scene.probes.weight[i]) for i in idx]})
    info.surfaces = surfaces
    cd = control_dict(scene, options, fos or None)
    write_foam_file(case_dir / "system" / "controlDict", cd, obj="controlDict", location="system")
    info.save(case_dir)
    return info
