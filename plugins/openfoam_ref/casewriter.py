"""Write an interFoam (ESI v1912) case for a scene: dictionaries, 0/ fields, mesh and :func:`write_case`.

Every dictionary is Python data serialised by :mod:`foamdict`. The case is written in
two stages because the probes are placed on the mesh's own faces:

1. :func:`write_case` -- controlDict (no function objects yet), fvSchemes, fvSolution,
   transportProperties, turbulenceProperties, g, setFieldsDict, decomposeParDict, the
   mesh (blockMeshDict or a castellated polyMesh, see :mod:`mesh`); then, once the mesh
   exists, :func:`write_fields_for_mesh` writes the 0/ fields (and the solitary inlet's
   boundaryData, :mod:`solitary_inlet`);
2. :func:`sampling.write_functions` -- once constant/polyMesh exists: reads it, places the
   sampling faces of every pressure probe, and rewrites controlDict with the function
   objects (patchProbes, probes, interfaceHeight, forces). The plan that maps the
   samples back to the scene's probes, gauges and surfaces is written to
   ``tsunamicase.json`` beside the case, so :mod:`parser` can read a case directory
   on its own.

The input checks (the manifest's ``check``) are in :mod:`checks`.

Pressure convention (same as SPH): gauge pressure, positive in compression. interFoam
solves for ``p_rgh = p - rho g.x`` (hRef = 0); its ``p`` at a point at height z in
still air above is ``-rho_air g z``. We report ``p_gauge = p + rho_air g z``, the
pressure above the local atmospheric pressure, which is 0 in still air and
``rho_w g (h - z)`` under a still water surface at h.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from . import mesh as M
from . import waves as W
from .caseinfo import CaseInfo
from .checks import _opt, check_scene, inlet_depth
from .options import cell_size, cells_per_dp
from .foamdict import Dimensions, Quoted, Uniform, write_foam_file
from .solitary_inlet import write_solitary_inlet

AIR_NU = 1.48e-5

DIMLESS = Dimensions([0, 0, 0, 0, 0, 0, 0])


# ------------------------------------------------------------------ dictionaries
def control_dict(scene, options: dict, functions: dict | None = None) -> dict:
    h = cell_size(scene.dp, cells_per_dp(options))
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
    calls :func:`write_fields_for_mesh` and :func:`sampling.write_functions`.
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
    kind, grid = M.write_mesh(case_dir, scene, cells_per_dp(options),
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


def write_fields_for_mesh(case_dir: Path, scene=None, info: CaseInfo | None = None) -> dict[str, str]:
    """The 0/ fields once the mesh exists (and, for a solitary wave, the inlet's boundaryData)."""
    patches = M.patch_types(case_dir)
    inlet = info.wave["model"] if info is not None and info.wave else None
    if inlet == W.GORING_INLET:
        write_solitary_inlet(case_dir, scene, info)
    write_fields(case_dir, patches, inlet)
    return patches
