"""The runner-facing FE plugin: builds the model of the structure that asks for a response,
computes its modes, its transient response to the chosen load and any quasi-static
design loads, and returns one dataset per the results contract."""

from __future__ import annotations

import math
import time as _time
from pathlib import Path

import numpy as np
import xarray as xr

from tsunamicase.plugin_api import Plugin, PluginError
from tsunamicase_fem.options import FemOptions

from . import __version__
from .coupling import (design_patterns, fluid_loading, frame_for, probes_from_csv, probes_from_dataset,
                       uniform_loading)
from .explicit import rayleigh
from .loads import triangular_pulse
from .modal import modes as modal_modes
from .modal import static as static_solve
from .model import build
from .transient import Monitor, TransientOptions, element_stresses, run_transient


def _var(dims, data, units, long_name, **kw):
    return xr.Variable(dims, np.asarray(data), attrs={"units": units, "long_name": long_name, **kw})


class FEMPlugin(Plugin):
    name = "fem"

    def run(self, scene, effects, inputs, ctx):
        t0 = _time.perf_counter()
        log = ctx.log
        opts = FemOptions(**(ctx.options or {}))
        structs = [s for s in scene.structures if getattr(s, "response", None) is not None]
        if len(structs) != 1:
            raise PluginError(f"fem handles one structure with a response per case, found {len(structs)}")
        st = structs[0]
        resp = st.response
        base_dir = getattr(getattr(scene, "case", None), "base_dir", None)
        try:
            fe = build(resp, opts, base_dir)
        except (KeyError, ValueError, OSError) as exc:
            raise PluginError(f"fem model of '{st.name}': {exc}") from exc
        model = fe.model
        log.info("fem: %s: %d nodes, %d shells, %d beams, %d constrained DOFs", fe.description, model.mesh.n_nodes,
                 len(model.Ks), len(model.Kb), int(model.fixed.sum()))
        if not model.fixed.any():
            log.warning("fem: the model has no support; it can move as a rigid body")
        ds = xr.Dataset(coords={"node": np.arange(model.mesh.n_nodes), "axis": ["x", "y", "z"],
                                "element": np.arange(model.n_elements), "component": ["xx", "yy", "xy"]})
        self._geometry(ds, model)
        attrs = {"plugin": "fem", "plugin_version": __version__, "n_elements": model.n_elements,
                 "n_nodes": model.mesh.n_nodes, "n_steps": 0, "status": "completed", "model": fe.description,
                 "structure": st.name}
        freqs = None
        want_modes = "structure.modes" in effects or resp.modes > 0
        damp = resp.damping
        need_f1 = damp.ratio > 0 and not damp.frequencies
        if want_modes or need_f1:
            mm = model if opts.modal_rotary_inertia == "scaled" else model.with_mass(0.0)
            tm = _time.perf_counter()
            freqs, shapes = modal_modes(mm, max(resp.modes, 1))
            log.info("fem: modes %s Hz (%.2f s)", np.array2string(freqs, precision=4), _time.perf_counter() - tm)
            if want_modes:
                ds = ds.assign_coords(mode=np.arange(1, len(freqs) + 1))
                ds["frequency"] = _var(("mode",), freqs, "Hz", "natural frequency")
                sh = shapes.reshape(len(freqs), -1, 6)[:, :, :3]
                sh = sh / np.maximum(np.abs(sh).reshape(len(freqs), -1).max(axis=1), 1e-300)[:, None, None]
                ds["mode_shape"] = _var(("mode", "node", "axis"), sh, "1",
                                        "mode shape (translations, largest component 1)")
        alpha = beta = 0.0
        if damp.ratio > 0:
            fd = list(damp.frequencies) or [float(freqs[0])]
            alpha, beta = rayleigh(damp.ratio, fd, damp.kind)
            attrs.update(damping_ratio=damp.ratio, damping_frequencies_hz=fd, rayleigh_alpha=alpha,
                         rayleigh_beta=beta)

        src = resp.load.source
        if src in ("fluid", "file", "pulse", "step"):
            try:
                loading = self._loading(resp, st, scene, model, inputs, base_dir, log)
            except (KeyError, ValueError, OSError) as exc:
                raise PluginError(f"fem load of '{st.name}': {exc}") from exc
            duration = resp.duration or loading.duration or scene.t_end
            interval = resp.output_interval or scene.output_interval
            interval = self._check_output(model, duration, interval, opts, log)
            res = run_transient(model, loading.loads, duration, interval, TransientOptions(
                dt=opts.dt, alpha=alpha, beta=beta, safety=opts.safety, power_iters=opts.power_iterations,
                output_nodes=self._out_nodes(resp, model, opts), stresses=opts.stresses, bound=opts.dt_bound,
                threads=ctx.threads), Monitor(progress=lambda d, tot: ctx.progress(d, tot, f"t = {d:.4g} s"),
                                              stop=ctx.stop_requested, log=log))
            self._transient_vars(ds, model, res, opts)
            attrs.update(n_steps=res.n_steps, status=res.status, dt=res.dt, load=loading.description,
                         dt_critical_element=res.steps_info["dt_element"],
                         dt_critical_power=res.steps_info["dt_power"], duration=duration)
            if res.message:
                attrs["message"] = res.message
            attrs.update(self._peaks(ds, model))
        statics = []
        if src == "design_code":
            statics.append(resp.load.design_code)
        if resp.quasi_static is not None:
            statics.append(resp.quasi_static)
        if statics:
            self._statics(ds, model, resp, statics, attrs, log)
        attrs["wall_time_s"] = _time.perf_counter() - t0
        ds.attrs.update(attrs)
        return ds

    # ------------------------------------------------------------------ pieces
    @staticmethod
    def _geometry(ds, model):
        mesh = model.mesh
        ns, nb = mesh.n_shells, mesh.n_beams
        conn = -np.ones((ns + nb, 4), np.int64)
        conn[:ns] = mesh.shells
        conn[ns:, :2] = mesh.beams
        ds["node_position"] = _var(("node", "axis"), mesh.nodes, "m", "node position (FE model coordinates)")
        ds["element_nodes"] = _var(("element", "corner"), conn, "1", "element corner nodes (-1: none)")
        ds["element_type"] = _var(("element",), np.array(["shell"] * ns + ["beam"] * nb), "1", "element type")
        groups = [mesh.groups[g] for g in mesh.shell_group] + [mesh.groups[g] for g in mesh.beam_group]
        ds["element_group"] = _var(("element",), np.array(groups, dtype=str), "1",
                                   "element group (plate, sheathing, sheathing_inner, stud, rail)")
        faces = [mesh.faces[f] if f >= 0 else "" for f in mesh.shell_face] + [""] * nb
        ds["element_face"] = _var(("element",), np.array(faces, dtype=str), "1", "loaded face of the element")

    def _loading(self, resp, st, scene, model, inputs, base_dir, log):
        ld = resp.load
        if ld.source == "step":
            return uniform_loading(model, ld.fe_faces, [0.0, 1.0], [ld.pressure, ld.pressure],
                                   f"step pressure {ld.pressure} Pa on {ld.fe_faces}")
        if ld.source == "pulse":
            t, v = triangular_pulse(ld.pulse.peak, ld.pulse.duration, ld.pulse.rise)
            return uniform_loading(model, ld.fe_faces, t, v, f"triangular pulse {ld.pulse.peak} Pa, "
                                   f"{ld.pulse.duration} s (rise {ld.pulse.rise} s) on {ld.fe_faces}")
        if ld.source == "fluid":
            ds = next((inputs[k] for k in ("sph", "openfoam") if k in inputs), None)
            if ds is None:
                ds = next((v for v in inputs.values() if "pressure" in v), None)
            if ds is None:
                raise PluginError("fem: no upstream fluid results with face pressures (load.surface_pressure)")
            surfaces = [f"{st.name}.{f}" for f in resp.faces]
            probes = probes_from_dataset(ds, surfaces)
            by_fe = {}
            for f, s in zip(resp.faces, surfaces):
                pr = probes[s]
                pr.frame = frame_for(pr, st.faces.get(f) if getattr(st, "faces", None) else None, ld.anchor)
                by_fe[ld.face_map.get(f, f)] = pr
            return fluid_loading(model, by_fe, ld.scale, ld.layers, ld.time_shift, log, ld.auto_start)
        path = Path(ld.path)
        if base_dir is not None and not path.is_absolute():
            path = Path(base_dir) / path
        if not path.is_file():
            raise PluginError(f"fem: load file {path} not found")
        if path.suffix.lower() == ".csv":
            if not ld.heights:
                raise PluginError("fem: a CSV load file needs load.heights")
            pr = probes_from_csv(path, ld.heights)
            by_fe = {ld.fe_faces[0]: pr}
        else:
            with xr.open_dataset(path, engine="netcdf4") as fds:
                fds = fds.load()
            surf = [ld.surface] if isinstance(ld.surface, str) else ld.surface
            probes = probes_from_dataset(fds, surf, True if ld.two_d else None)
            by_fe = {}
            for s, pr in probes.items():
                pr.frame = frame_for(pr, None, ld.anchor)
                face = s.split(".", 1)[-1]
                by_fe[ld.face_map.get(face, face if len(probes) > 1 else ld.fe_faces[0])] = pr
        return fluid_loading(model, by_fe, ld.scale, ld.layers, ld.time_shift, log, ld.auto_start)

    @staticmethod
    def _out_nodes(resp, model, opts):
        if opts.output_nodes == "all":
            return None
        el = np.concatenate([model.mesh.face_elements(f) for f in resp.load.fe_faces] or [np.zeros(0, int)])
        return np.unique(model.mesh.shells[el]) if len(el) else None

    @staticmethod
    def _check_output(model, duration, interval, opts, log):
        per = 8 * (3 * model.mesh.n_nodes + (7 * model.n_elements if opts.stresses else 0))
        n = duration / interval + 1
        mb = per * n / 1e6
        if mb > opts.max_output_mb:
            k = math.ceil(mb / opts.max_output_mb)
            log.warning("fem: outputs every %.4g s would take %.0f MB (> max_output_mb = %.0f): writing every "
                        "%.4g s", interval, mb, opts.max_output_mb, interval * k)
            interval *= k
        return interval

    @staticmethod
    def _transient_vars(ds, model, res, opts):
        ns = len(model.Ks)
        ds.coords["time"] = res.time
        ds.attrs["output_nodes"] = "all" if res.displacement.shape[1] == model.mesh.n_nodes else "loaded"
        if res.displacement.shape[1] == model.mesh.n_nodes:
            ds["displacement"] = _var(("time", "node", "axis"), res.displacement, "m", "nodal displacement")
        else:
            ds["displacement"] = _var(("time", "onode", "axis"), res.displacement, "m",
                                      "nodal displacement of the output nodes")
        mag = np.linalg.norm(res.displacement, axis=2)
        ds["displacement_max"] = _var(("time",), mag.max(axis=1) if mag.size else np.zeros(len(res.time)), "m",
                                      "largest displacement magnitude over the nodes")
        if opts.stresses:
            ne = model.n_elements
            top = np.full((len(res.time), ne, 3), np.nan)
            bot = np.full((len(res.time), ne, 3), np.nan)
            top[:, :ns], bot[:, :ns] = res.stress_top, res.stress_bottom
            ds["stress_max_principal"] = _var(("time", "element"), res.stress_max_principal, "Pa",
                                              "maximum principal stress (shells: larger of both surfaces at the "
                                              "centre; beams: largest fibre stress)")
            ds["stress_top"] = _var(("time", "element", "component"), top, "Pa",
                                    "in-plane stress on the +normal shell surface at the centre, element axes")
            ds["stress_bottom"] = _var(("time", "element", "component"), bot, "Pa",
                                       "in-plane stress on the -normal shell surface at the centre, element axes")
        ds["kinetic_energy"] = _var(("time",), res.kinetic, "J", "structural kinetic energy")
        ds["strain_energy"] = _var(("time",), res.strain, "J", "strain energy")
        ds["external_work"] = _var(("time",), res.work, "J", "work done by the applied loads")
        ds["reaction_force"] = _var(("time", "axis"), res.reaction, "N", "sum of support reactions")
        ds["applied_force"] = _var(("time", "axis"), res.load_total, "N", "sum of applied nodal forces")
        ds["dt"] = _var(("time",), np.full(len(res.time), res.dt), "s", "time step in use")

    @staticmethod
    def _peaks(ds, model) -> dict:
        out = {}
        if "displacement_max" in ds and ds.sizes.get("time", 0):
            k = int(np.argmax(ds["displacement_max"].values))
            u = ds["displacement"].values[k]
            out.update(peak_displacement=float(ds["displacement_max"].values[k]), peak_displacement_time=float(
                ds["time"].values[k]), peak_displacement_node=int(np.argmax(np.linalg.norm(u, axis=1))))
        if "stress_max_principal" in ds and ds.sizes.get("time", 0):
            s = ds["stress_max_principal"].values
            t, e = np.unravel_index(int(np.argmax(s)), s.shape)
            out.update(peak_stress=float(s[t, e]), peak_stress_time=float(ds["time"].values[t]),
                       peak_stress_element=int(e))
            groups = ds["element_group"].values
            for g in np.unique(groups):
                out[f"peak_stress_{g}"] = float(np.nanmax(s[:, groups == g]))
        return out

    @staticmethod
    def _statics(ds, model, resp, designs, attrs, log):
        cases = [c for d in designs for c in design_patterns(model, resp.load.fe_faces, d)]
        sol = static_solve(model, np.stack([c[1] for c in cases], axis=1))
        groups = ds["element_group"].values
        U, S, F = [], [], []
        for k, (label, f, nom) in enumerate(cases):
            u = sol[:, k]
            U.append(u.reshape(-1, 6)[:, :3])
            S.append(element_stresses(model, u)[2])
            F.append(f.reshape(-1, 6)[:, :3].sum(axis=0))
            for g in np.unique(groups):
                attrs[f"static_{label}_peak_stress_{g}"] = float(np.max(S[-1][groups == g]))
            log.info("fem: static %s: load %.4g N (4.5 rho g h^2 b = %.4g N), max |u| %.4g m, max stress %.4g Pa",
                     label, np.linalg.norm(F[-1]), nom, np.abs(U[-1]).max(), S[-1].max())
        ds.coords["load_case"] = [c[0] for c in cases]
        ds["static_displacement"] = _var(("load_case", "node", "axis"), np.array(U), "m",
                                         "static displacement under the design load")
        ds["static_stress_max_principal"] = _var(("load_case", "element"), np.array(S), "Pa",
                                                 "maximum principal stress under the design load")
        ds["static_applied_force"] = _var(("load_case", "axis"), np.array(F), "N", "applied design load")
        ds["static_nominal_force"] = _var(("load_case",), np.array([c[2] for c in cases]), "N",
                                          "design formula force 4.5 rho g h^2 b")
