"""The solitary-wave inlet's ``constant/boundaryData/inlet``: face centres and, per time, U and alpha.water.

v1912's solitary wave models are broken in this build, so the inlet imposes the SPH
paddle's own forcing through ``timeVaryingMappedFixedValue`` (see :mod:`waves`); this
module writes the tables it reads (:func:`write_solitary_inlet`, called by
:func:`casewriter.write_fields_for_mesh`).
"""

from __future__ import annotations

from pathlib import Path
import numpy as np

from . import mesh as M
from . import waves as W
from .caseinfo import CaseInfo
from .foamlists import write_raw_list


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
