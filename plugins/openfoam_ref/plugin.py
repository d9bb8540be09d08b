"""The OpenFOAM plugin: the same scene and its probes in interFoam (ESI v1912).

``reference.openfoam`` (asked for by ``requests.crosscheck: [openfoam]``) means: run the
scene the case describes, measure at the scene's own probes, gauges and surfaces, and
write ``openfoam.nc`` with the same variable names as the SPH plugin. With
``--only openfoam`` (or ``solver.fluid: openfoam``) the plugin is the fluid provider
and the plan hands it the probe effects instead; it does the same.

The case directory is ``<run dir>/openfoam_case`` (always kept when a run fails;
removed after a successful run when ``solver.openfoam.keep_case`` is false).
"""

from __future__ import annotations

import shutil
import time
from pathlib import Path

from tsunamicase.plugin_api import STATUS_COMPLETED, STATUS_INTERRUPTED, Plugin, PluginError, RunContext

from . import __version__
from . import casewriter as cw
from . import sampling
from .parser import parse_case
from .runner import require, run_solver, run_tool

TOOLS = ("blockMesh", "setFields", "interFoam")


class OpenFOAMPlugin(Plugin):
    name = "openfoam"

    def run(self, scene, effects: frozenset[str], inputs: dict, ctx: RunContext):
        opts = dict(ctx.options or {})
        require(TOOLS)
        t0 = time.perf_counter()
        case_dir = Path(ctx.out_dir) / "openfoam_case"
        if case_dir.exists():
            shutil.rmtree(case_dir)
        try:
            info, grid = cw.write_case(scene, case_dir, opts)
        except (NotImplementedError, ValueError) as exc:
            raise PluginError(f"cannot write the OpenFOAM case: {exc}") from None
        ctx.log.info("openfoam: case in %s, %s mesh, cell size %.4g m (dp %.4g m / cells_per_dp %s)",
                     case_dir, info.mesh_kind, info.h, scene.dp, opts.get("cells_per_dp", 1.0))
        if info.wave is not None:
            w = info.wave
            ctx.log.info("openfoam: wave inlet at x = %.4g m (the paddle's x0): %s, H = %.4g m%s; %s", w["x"],
                         w["model"], w["height"], f", T = {w['period']:.4g} s" if w.get("period") else "", w["reason"])
            if w.get("sf_capped_from") is not None:
                ctx.log.warning("openfoam: the inlet wave is %.4g m high, not the case's %.4g m (no steady wave of "
                                "that height exists)", w["height"], w["sf_capped_from"])
        if info.mesh_kind == "blockmesh":
            run_tool(case_dir, "blockMesh")
        cw.write_fields_for_mesh(case_dir, scene, info)
        info = sampling.write_functions(scene, case_dir, opts, info, grid)
        run_tool(case_dir, "setFields")
        n_proc = int(ctx.threads or opts.get("threads") or 1)
        ctx.log.info("openfoam: %d cells, %d pressure probes, %d gauges, %d surfaces; interFoam on %d process%s",
                     info.n_cells, len(info.probes), len(info.gauges), len(info.surfaces), n_proc,
                     "" if n_proc == 1 else "es")

        def partial():
            ctx.flush(parse_case(case_dir, info, status=STATUS_INTERRUPTED))

        out = run_solver(case_dir, n_proc, t_end=scene.t_end, progress=ctx.progress, stop=ctx.stop_requested,
                         on_partial=partial)
        ds = parse_case(case_dir, info, status=out.status, wall_time_s=time.perf_counter() - t0)
        ds.attrs["solver_wall_time_s"] = float(out.wall_time_s)
        ds.attrs["n_processes"] = n_proc
        ds.attrs["plugin_version"] = __version__
        if info.wave is not None:
            ds.attrs["inlet_wave_model"] = info.wave["model"]
            ds.attrs["inlet_wave_height"] = float(info.wave["height"])
            ds.attrs["inlet_wave_reason"] = info.wave["reason"]
        if out.message:
            ds.attrs["message"] = out.message
        ctx.log.info("openfoam: %s, %d steps, %.1f s (interFoam %.1f s)", out.status, ds.attrs["n_steps"],
                     ds.attrs["wall_time_s"], out.wall_time_s)
        if out.status == STATUS_COMPLETED and not opts.get("keep_case", True):
            shutil.rmtree(case_dir, ignore_errors=True)
            ds.attrs["case_dir"] = ""
        return ds
