"""Executes a plan: one plugin step after another, upstream results handed downstream.

The run directory gets ``case.yaml`` (as resolved), ``plan.json``, one ``<plugin>.nc`` per
step, ``log.txt`` and ``figures/`` (:mod:`tsunamicase.figures`); every run ends with a summary
(:mod:`tsunamicase.summary`) and every result file carries the run's metadata
(:mod:`tsunamicase.metadata`). Ctrl-C / SIGTERM, acknowledged at once, ask the running plugin to
stop at its next step; it returns what it has with ``status=interrupted``, which is written like
any result (a second Ctrl-C abandons the step). Exit codes: 0 completed, 1 a run failed (diverged,
interrupted, solver error), 2 bad input (raised before anything is written: :func:`check_run`).
"""

from __future__ import annotations

import logging
import os
import shutil
import signal
import sys
import time
import traceback
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

import xarray as xr
from rich.console import Console
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

from . import __version__, figures
from .caseio import CaseError, LoadedCase
from .estimate import Estimate, plan_estimate
from .plausibility import check_plausible
from .plan import Plan, make_plan
from .plugin_api import STATUS_COMPLETED, STATUS_INTERRUPTED, STATUSES, PluginError, RunContext
from .registry import discover
from .metadata import run_metadata
from .results import RunDir, add_inundation, read_dataset, write_dataset
from .summary import summarize
from .scene import Scene, resolve


@dataclass
class RunOutcome:
    run_dir: RunDir
    plan: Plan
    statuses: dict[str, str] = field(default_factory=dict)
    messages: dict[str, str] = field(default_factory=dict)
    summary: list[str] = field(default_factory=list)

    @property
    def exit_code(self) -> int:
        return 0 if self.statuses and all(s == STATUS_COMPLETED for s in self.statuses.values()) else 1


def _logger(path: Path, quiet: bool, append: bool) -> logging.Logger:
    log = logging.getLogger(f"tsunamicase.run.{path}")
    for h in log.handlers:
        h.close()
    log.handlers.clear()
    log.setLevel(logging.INFO)
    log.propagate = False
    fh = logging.FileHandler(path, mode="a" if append else "w")
    fh.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(message)s"))
    log.addHandler(fh)
    if not quiet:
        sh = logging.StreamHandler(sys.stderr)
        sh.setFormatter(logging.Formatter("%(levelname)s %(message)s"))
        log.addHandler(sh)
    return log


@contextmanager
def _signals(ctx_holder: list):
    def handler(signum, frame):
        if any(c.stop_requested() for c in ctx_holder):
            raise KeyboardInterrupt  # a second Ctrl-C: stop now, without the last checkpoint
        os.write(2, b"\nstopping at the next step: keeping the results and a checkpoint (--resume continues; "
                 b"Ctrl-C again to abort at once)\n")
        for ctx in ctx_holder:
            ctx.request_stop()

    try:
        old = {s: signal.signal(s, handler) for s in (signal.SIGINT, signal.SIGTERM)}
    except ValueError:  # not the main thread
        old = {}
    try:
        yield
    finally:
        for s, h in old.items():
            signal.signal(s, h)


def prepare(loaded: LoadedCase, only: str | None = None) -> tuple[Scene, Plan]:
    """Resolve and plan; raises CaseError / PlanError before anything is written."""
    scene = resolve(loaded)
    registry = discover()
    plan = make_plan(loaded.spec, registry, only=only)
    problems = []
    for step in plan.steps:  # what a plugin of the plan cannot run (its manifest's check), before anything runs
        opts = getattr(loaded.spec.solver, step.plugin, None)
        problems += registry[step.plugin].check_input(scene, frozenset(step.effects),
                                                      opts.model_dump() if opts is not None else {})
    if problems:
        raise CaseError(problems)
    if not plan.steps:
        raise CaseError([("requests", "nothing to compute: the case asks for no fluid measurement, no structure "
                          "response and no design-code load, so the plan has no step; add a request or a "
                          "structure with a response")])
    return scene, plan


def check_run(loaded: LoadedCase, only: str | None = None) -> tuple[Scene, Plan, Estimate]:
    """:func:`prepare`, then what the run will cost; raises CaseError for what cannot run
    (tsunamicase.estimate), so that ``validate`` and ``run`` refuse the same cases."""
    scene, plan = prepare(loaded, only)
    est = plan_estimate(scene, plan, loaded, discover())
    est.warnings = check_plausible(loaded.spec, scene) + est.warnings
    if est.problems:
        raise CaseError(est.problems)
    return scene, plan, est


PROGRESS_LOG_S = 60.0  # wall seconds between progress lines in the run's log
#: what a run writes into its folder besides <plugin>.nc; a folder holding case.yaml and plan.json is an
#: earlier run's, and --overwrite removes these and the result files of the known plugins, nothing else
RUN_OUTPUTS = ("case.yaml", "plan.json", "log.txt", "checkpoint", "snapshots", "figures", "report.md",
               "report.html", "compare.csv", "compare.md")


def _earlier_outputs(root: Path, plugins) -> list[Path]:
    """The files of an earlier run in ``root`` ([] when it holds none: no case.yaml and plan.json)."""
    if not (root / "case.yaml").is_file() or not (root / "plan.json").is_file():
        return []
    names = list(RUN_OUTPUTS) + [f"{p}.nc" for p in plugins]
    return sorted(p for n in names if (p := root / n).exists())


def _clear(paths: list[Path]) -> None:
    for p in paths:
        if p.is_dir() and not p.is_symlink():
            shutil.rmtree(p)
        else:
            p.unlink()


def run_case(loaded: LoadedCase, out: Path | None = None, *, only: str | None = None, threads: int | None = None,
             resume: bool = False, overwrite: bool = False, quiet: bool = False,
             progress: bool = True) -> RunOutcome:
    """Run the plan into ``out`` (default runs/<name>/). A folder holding an earlier run (its
    case.yaml and plan.json) is refused unless ``resume`` (continue it) or ``overwrite`` (remove that
    run's files, RUN_OUTPUTS and <plugin>.nc, first; nothing else in the folder is touched)."""
    scene, plan, _ = check_run(loaded, only)
    rd = RunDir(Path(out) if out is not None else Path("runs") / loaded.spec.name)
    earlier = _earlier_outputs(rd.root, discover())
    if resume:
        if not rd.case_yaml.is_file():
            raise CaseError([("--resume", f"no earlier run in {rd.root} to resume")])
        if rd.case_yaml.read_text() != loaded.text:
            raise CaseError([("--resume", f"the case differs from the one run in {rd.root}; resume needs the "
                              "same case (and --set values)")])
    elif earlier and not overwrite:
        raise CaseError([("--out", f"{rd.root} holds an earlier run ({', '.join(p.name for p in earlier[:4])}"
                          f"{', ...' if len(earlier) > 4 else ''}): pass --resume to continue it or --overwrite to "
                          "replace it")])
    elif earlier:
        _clear(earlier)
    rd.root.mkdir(parents=True, exist_ok=True)
    rd.write_text(rd.case_yaml, loaded.text)
    rd.write_json(rd.plan_json, plan.to_dict())
    log = _logger(rd.log, quiet, append=resume)
    log.info("tsunamicase %s: case %s (sha256 %s), %s", __version__, loaded.spec.name, loaded.sha256[:12],
             "resuming" if resume else "starting")
    meta = run_metadata()
    log.info("run on %s, %s, Python %s; command: %s%s", meta["run_host"], meta["run_platform"],
             meta["version_python"], meta["run_command"],
             f"; tsunamicase commit {meta['run_git_commit']}" if meta["run_git_commit"] else "")
    for key, msg in scene.warnings:
        log.warning("%s: %s", key, msg)
    for n in plan.notes:
        log.info("plan note: %s", n)
    outcome = RunOutcome(rd, plan)
    datasets: dict[str, xr.Dataset] = {}
    console = Console(stderr=True)
    holder: list[RunContext] = []
    bar = Progress(TextColumn("[bold]{task.description}"), BarColumn(), TextColumn("{task.percentage:>5.1f}%"),
                   TextColumn("{task.fields[text]}"), TimeElapsedColumn(), TimeRemainingColumn(),
                   console=console, disable=quiet or not progress, transient=False)
    registry = discover()
    with bar, _signals(holder):
        for step in plan.steps:
            if any(c.stop_requested() for c in holder):
                log.info("skipping %s: the run was interrupted", step.plugin)
                break
            task = bar.add_task(step.plugin, total=1.0, text="")

            last_logged = [time.perf_counter()]

            def prog(done, total, text="", _t=task, _p=step.plugin, _last=last_logged):
                bar.update(_t, completed=min(done / total, 1.0) if total else 0.0, text=text)
                now = time.perf_counter()
                if now - _last[0] >= PROGRESS_LOG_S:  # the log file shows progress too (quiet runs)
                    _last[0] = now
                    log.info("%s: %.1f %% %s", _p, 100.0 * done / total if total else 0.0, text)

            def flush(ds, _p=step.plugin):
                write_dataset(_finish_attrs(ds, _p, registry, loaded, scene, None, meta), rd.result(_p))

            opts = getattr(loaded.spec.solver, step.plugin, None)
            ctx = RunContext(out_dir=rd.root, options=opts.model_dump() if opts is not None else {},
                             threads=threads, resume=resume, log=log, progress=prog, flush=flush,
                             plugin_name=step.plugin)
            holder.append(ctx)
            if resume and rd.result(step.plugin).is_file():  # a step the earlier run finished is kept
                done = read_dataset(rd.result(step.plugin))
                if done.attrs.get("status") == STATUS_COMPLETED:
                    log.info("step %s: completed in the earlier run, kept (%s)", step.plugin, rd.result(step.plugin))
                    datasets[step.plugin] = done
                    outcome.statuses[step.plugin] = STATUS_COMPLETED
                    bar.update(task, completed=1.0)
                    continue
            inputs = {p: datasets[p] for p in step.inputs if p in datasets}
            for p in step.inputs:
                if p not in inputs and rd.result(p).is_file():
                    inputs[p] = read_dataset(rd.result(p))
            log.info("step %s: %s", step.plugin, ", ".join(step.effects))
            t0 = time.perf_counter()
            try:
                plugin = registry[step.plugin].load()
                ds = plugin.run(scene, frozenset(step.effects), inputs, ctx)
            except KeyboardInterrupt:  # a second Ctrl-C: the step is abandoned, what was flushed is kept
                log.error("%s aborted by a second interrupt; kept: the last checkpoint and partial results, if "
                          "any (--resume continues from the checkpoint)", step.plugin)
                outcome.statuses[step.plugin] = STATUS_INTERRUPTED
                outcome.messages[step.plugin] = "aborted at once by a second Ctrl-C"
                break
            except PluginError as exc:
                log.error("%s failed: %s", step.plugin, exc)
                outcome.statuses[step.plugin] = "failed"
                outcome.messages[step.plugin] = str(exc)
                break
            except Exception as exc:  # a bug or solver crash: keep the traceback in the log
                log.error("%s crashed: %s\n%s", step.plugin, exc, traceback.format_exc())
                outcome.statuses[step.plugin] = "failed"
                outcome.messages[step.plugin] = f"{type(exc).__name__}: {exc} (traceback in {rd.log})"
                break
            wall = time.perf_counter() - t0
            ds = _finish_attrs(ds, step.plugin, registry, loaded, scene, wall, meta)
            write_dataset(ds, rd.result(step.plugin))
            datasets[step.plugin] = ds
            status = ds.attrs["status"]
            outcome.statuses[step.plugin] = status
            msg = ds.attrs.get("message", "")
            outcome.messages[step.plugin] = msg
            bar.update(task, completed=1.0 if status == STATUS_COMPLETED else None)
            if figures.enabled():
                try:
                    drawn = figures.plot_result(ds, step.plugin, rd.figures)
                    log.info("%s: %d figures in %s", step.plugin, len(drawn), rd.figures)
                except Exception as exc:  # a figure is not worth the run: say so and go on
                    log.warning("%s: figures not drawn: %s: %s", step.plugin, type(exc).__name__, exc)
            loop = ds.attrs.get("wall_time_s", wall)
            log.info("%s %s in %.1f s (set-up and compiling included; time loop %.1f s) -> %s%s", step.plugin,
                     status, wall, loop, rd.result(step.plugin), f": {msg}" if msg else "")
            if status != STATUS_COMPLETED:
                break
    if any(c.stop_requested() for c in holder) and not any(s == STATUS_INTERRUPTED for s in outcome.statuses.values()):
        outcome.statuses.setdefault("run", STATUS_INTERRUPTED)
    outcome.summary = summarize(datasets, outcome.statuses)
    for line in outcome.summary:
        _file_only(log, line)
    return outcome


def _file_only(log: logging.Logger, line: str) -> None:
    """Write ``line`` to the log file only (the CLI prints the summary itself)."""
    for h in log.handlers:
        if isinstance(h, logging.FileHandler):
            h.emit(log.makeRecord(log.name, logging.INFO, __file__, 0, "%s", (line,), None))


def _finish_attrs(ds: xr.Dataset, plugin: str, registry, loaded: LoadedCase, scene: Scene, wall,
                  meta: dict) -> xr.Dataset:
    ds = ds.copy()
    info = registry.get(plugin)
    a = ds.attrs
    a.setdefault("plugin", plugin)
    a.setdefault("plugin_version", info.version if info else "0")
    a["case_name"] = loaded.spec.name
    a["case_sha256"] = loaded.sha256
    a.setdefault("dp", scene.dp)
    a.setdefault("dimension", scene.dim)
    a.setdefault("status", STATUS_COMPLETED)
    if a["status"] not in STATUSES:
        raise PluginError(f"plugin {plugin} returned unknown status {a['status']!r}")
    if wall is not None:
        a.setdefault("wall_time_s", float(wall))
        a["wall_time_total_s"] = float(wall)  # the step as the user waited for it: set-up and compiling too
    a.update(meta)
    if len(scene.gauges.names) and "gauge" in ds.dims:  # on land the depth above ground, 0 when dry
        ds = add_inundation(ds, scene.gauges.bed, scene.gauges.still_level)
        a = ds.attrs
    a["case_yaml"] = loaded.text
    a["case_dir"] = str(loaded.base_dir.resolve())  # where the case's relative paths (references) point
    return ds
