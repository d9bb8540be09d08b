"""Does the installed OpenFOAM reconstruct cell velocities correctly on non-orthogonal cells?

``python -m tsunamicase_openfoam.diagnose`` runs two tiny checks (about a second each)
and prints what it finds; docs/openfoam.md records the results for Debian's v1912.

1. **potentialFoam, uniform flow through a rectangle whose interior grid line is
   tilted** (two blocks, the shared edge leaning by ``shear`` of the height). The exact
   answer is U = (1, 0, 0) everywhere. We compare OpenFOAM's U (``fvc::reconstruct``
   of its face flux) with a numpy reconstruction of the same face flux,
   ``U_P = (sum_f n_f S_f^T)^-1 sum_f n_f phi_f`` over the cell's faces.
2. **interFoam, water at rest in a box sheared by ``shear``**: the number of steps
   before the solver stops, and whether it stopped on a floating-point trap.

Orthogonal meshes (``shear = 0``) are exact in both; on Debian's
``openfoam 1912.200626-1+b1`` any shear breaks check 1 (OpenFOAM's U is wrong while
its face flux is right) and makes check 2 diverge within a few dozen steps.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from . import casewriter as cw
from .foamdict import Dimensioned, Dimensions, Uniform, read_foam_file, write_foam_file
from .foamlists import read_list_file
from .runner import foam_env

L, HGT, T = 0.6, 0.6, 0.02


def _box_blocks(shear: float, kink: bool) -> dict:
    if kink:  # rectangle; the interior line from (L/2, 0) leans to (L/2 + shear*H, H)
        v = [(0, 0), (L / 2, 0), (L, 0), (L, HGT), (L / 2 + shear * HGT, HGT), (0, HGT)]
        verts = [[x, 0.0, z] for x, z in v] + [[x, T, z] for x, z in v]
        blocks = [("hex", [0, 1, 7, 6, 5, 4, 10, 11], [15, 1, 30], "simpleGrading", [1, 1, 1]),
                  ("hex", [1, 2, 8, 7, 4, 3, 9, 10], [15, 1, 30], "simpleGrading", [1, 1, 1])]
        bnd = ["inlet", {"type": "patch", "faces": [[0, 6, 11, 5]]},
               "outlet", {"type": "patch", "faces": [[2, 3, 9, 8]]},
               "walls", {"type": "wall", "faces": [[0, 1, 7, 6], [1, 2, 8, 7], [5, 11, 10, 4], [4, 10, 9, 3]]},
               "frontBack", {"type": "empty", "faces": [[0, 5, 4, 1], [1, 4, 3, 2], [6, 7, 10, 11], [7, 8, 9, 10]]}]
    else:  # the whole box sheared: x += shear * z
        s = shear * HGT
        v = [(0, 0), (L, 0), (L + s, HGT), (s, HGT)]
        verts = [[x, 0.0, z] for x, z in v] + [[x, T, z] for x, z in v]
        blocks = [("hex", [0, 1, 5, 4, 3, 2, 6, 7], [30, 1, 30], "simpleGrading", [1, 1, 1])]
        bnd = ["walls", {"type": "wall", "faces": [[0, 4, 7, 3], [1, 2, 6, 5], [0, 1, 5, 4]]},
               "atmosphere", {"type": "patch", "faces": [[3, 7, 6, 2]]},
               "frontBack", {"type": "empty", "faces": [[0, 3, 2, 1], [4, 5, 6, 7]]}]
    return {"convertToMeters": 1, "vertices": verts, "blocks": blocks, "edges": [], "boundary": bnd,
            "mergePatchPairs": []}


def _run(case: Path, *cmd: str) -> subprocess.CompletedProcess:
    r = subprocess.run([cmd[0], "-case", str(case), *cmd[1:]], capture_output=True, text=True, env=foam_env())
    (case / f"log.{cmd[0]}").write_text(r.stdout + r.stderr)
    return r


def _control(app: str, end: float, dt: float) -> dict:
    return {"application": app, "startFrom": "startTime", "startTime": 0, "stopAt": "endTime", "endTime": end,
            "deltaT": dt, "writeControl": "adjustableRunTime", "writeInterval": end, "writeFormat": "ascii",
            "writePrecision": 12, "runTimeModifiable": False, "adjustTimeStep": True, "maxCo": 0.5,
            "maxAlphaCo": 0.5, "maxDeltaT": 1.0}


def potential_flow_check(shear: float, root: Path) -> dict:
    """Check 1: max |U_z| from OpenFOAM and from numpy for the same face flux (exact: 0)."""
    case = root / f"potential_{shear:g}"
    write_foam_file(case / "system" / "blockMeshDict", _box_blocks(shear, kink=True))
    write_foam_file(case / "system" / "controlDict", _control("potentialFoam", 1, 1))
    write_foam_file(case / "system" / "fvSchemes", cw.fv_schemes())
    write_foam_file(case / "system" / "fvSolution", {
        "solvers": {"Phi": {"solver": "PCG", "preconditioner": "DIC", "tolerance": 1e-12, "relTol": 0}},
        "potentialFlow": {"nNonOrthogonalCorrectors": 5}})
    write_foam_file(case / "constant" / "transportProperties",
                    {"transportModel": "Newtonian", "nu": Dimensioned([0, 2, -1, 0, 0, 0, 0], 1e-6)})
    bc_u = {"inlet": {"type": "fixedValue", "value": Uniform([1, 0, 0])}, "outlet": {"type": "zeroGradient"},
            "walls": {"type": "slip"}, "frontBack": {"type": "empty"}}
    bc_p = {"inlet": {"type": "zeroGradient"}, "outlet": {"type": "fixedValue", "value": Uniform(0)},
            "walls": {"type": "zeroGradient"}, "frontBack": {"type": "empty"}}
    write_foam_file(case / "0" / "U", {"dimensions": Dimensions([0, 1, -1, 0, 0, 0, 0]),
                                       "internalField": Uniform([0, 0, 0]), "boundaryField": bc_u},
                    cls="volVectorField")
    write_foam_file(case / "0" / "p", {"dimensions": Dimensions([0, 2, -2, 0, 0, 0, 0]),
                                       "internalField": Uniform(0), "boundaryField": bc_p}, cls="volScalarField")
    for cmd in (("blockMesh",), ("potentialFoam", "-writephi")):
        r = _run(case, *cmd)
        if r.returncode:
            raise RuntimeError(f"{cmd[0]} failed:\n{r.stdout[-2000:]}{r.stderr[-2000:]}")
    m = case / "constant" / "polyMesh"
    pts, faces = read_list_file(m / "points")[1], read_list_file(m / "faces")[1]
    own, nei = read_list_file(m / "owner")[1], read_list_file(m / "neighbour")[1]
    phi_i = np.asarray(read_foam_file(case / "0" / "phi")["internalField"].values, float)
    U_of = np.asarray(read_foam_file(case / "0" / "U")["internalField"].values, float)
    P = pts[faces]
    S = 0.5 * np.cross(P[:, 2] - P[:, 0], P[:, 3] - P[:, 1])
    ni = len(nei)
    phi = S[:, 0].copy()  # boundary fluxes of the exact field (inlet/outlet 1 m/s, walls 0)
    phi[:ni] = phi_i
    nc = int(own.max()) + 1
    Tn = np.zeros((nc, 3, 3))
    b = np.zeros((nc, 3))
    n = S / np.linalg.norm(S, axis=1, keepdims=True)
    keep = np.abs(n[:, 1]) < 0.5  # the empty front/back faces take no part
    for cells in (own, nei):  # n_f S_f and n_f phi_f are the same seen from either side
        k = np.arange(len(cells))
        k = k[keep[k]]
        np.add.at(Tn, cells[k], n[k, :, None] * S[k, None, :])
        np.add.at(b, cells[k], n[k] * phi[k, None])
    Tn[:, 1, 1] += 1.0
    U_np = np.linalg.solve(Tn, b[..., None])[..., 0]
    flux_err = float(np.abs(phi_i - S[:ni, 0]).max() / np.abs(S[:ni, 0]).max())
    return {"shear": shear, "flux_rel_error": flux_err, "openfoam_max_Uz": float(np.abs(U_of[:, 2]).max()),
            "numpy_max_Uz": float(np.abs(U_np[:, 2]).max())}


def still_water_check(shear: float, root: Path, end: float = 0.2) -> dict:
    """Check 2: interFoam, water at rest in a sheared box."""
    case = root / f"still_{shear:g}"
    write_foam_file(case / "system" / "blockMeshDict", _box_blocks(shear, kink=False))
    write_foam_file(case / "system" / "controlDict", _control("interFoam", end, 1e-4))
    write_foam_file(case / "system" / "fvSchemes", cw.fv_schemes())
    write_foam_file(case / "system" / "fvSolution", cw.fv_solution())
    write_foam_file(case / "constant" / "transportProperties", {
        "phases": ["water", "air"], "water": {"transportModel": "Newtonian", "nu": 1e-6, "rho": 1000.0},
        "air": {"transportModel": "Newtonian", "nu": 1.48e-5, "rho": 1.0}, "sigma": 0.07})
    write_foam_file(case / "constant" / "turbulenceProperties", {"simulationType": "laminar"})
    write_foam_file(case / "constant" / "g", {"dimensions": Dimensions([0, 1, -2, 0, 0, 0, 0]),
                                              "value": [0.0, 0.0, -9.81]}, cls="uniformDimensionedVectorField")
    write_foam_file(case / "system" / "setFieldsDict", {
        "defaultFieldValues": [("volScalarFieldValue", "alpha.water", 0)],
        "regions": ["boxToCell", {"box": ([-1, -1, -1], [10, 1, 0.3]),
                                  "fieldValues": [("volScalarFieldValue", "alpha.water", 1)]}]})
    _run(case, "blockMesh")
    cw.write_fields(case, {"walls": "wall", "atmosphere": "patch", "frontBack": "empty"})
    _run(case, "setFields")
    r = _run(case, "interFoam")
    text = r.stdout + r.stderr
    return {"shear": shear, "completed": r.returncode == 0, "steps": text.count("\nTime = "),
            "sigfpe": "sigFpe::sigHandler" in text}


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    shears = [float(x) for x in argv] or [0.0, 0.05, 0.2]
    if shutil.which("potentialFoam") is None or shutil.which("interFoam") is None:
        print("OpenFOAM not on PATH")
        return 2
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        print("1. potentialFoam, uniform 1 m/s flow, tilted interior grid line (exact |Uz| = 0)")
        for s in shears:
            r = potential_flow_check(s, root)
            print(f"   shear {s:<5g} face-flux rel. error {r['flux_rel_error']:.1e}; max |Uz|: OpenFOAM "
                  f"{r['openfoam_max_Uz']:.3g} m/s, numpy from the same flux {r['numpy_max_Uz']:.3g} m/s")
        print("2. interFoam, still water in a sheared box, 0.2 s")
        for s in shears:
            r = still_water_check(s, root)
            state = "completed" if r["completed"] else ("SIGFPE" if r["sigfpe"] else "failed")
            print(f"   shear {s:<5g} {state} after {r['steps']} steps")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
