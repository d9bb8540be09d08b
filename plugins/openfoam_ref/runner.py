"""Run the OpenFOAM tools of a written case: serial, or decomposed with MPI.

* every tool writes ``<case>/log.<tool>``; a tool that fails raises
  :class:`~tsunamicase.plugin_api.PluginError` with the last lines of its log (the
  case directory is kept for inspection);
* interFoam runs in the background while its log is followed: ``progress(t, t_end)``
  on every ``Time =`` line, ``stop()`` checked a few times a second (the solver is
  terminated and what it wrote is parsed), ``on_partial()`` every ``flush_every``
  seconds of wall time;
* ``n > 1`` processes: ``decomposePar`` (method ``simple``, the only one this build
  offers besides ``hierarchical``: scotch/metis are stubs) then
  ``mpirun --allow-run-as-root -np N interFoam -parallel``; function objects write
  their series into the case's own postProcessing/ from the master process.
"""

from __future__ import annotations

import os
import re
import shutil
import signal
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from tsunamicase.plugin_api import PluginError

DEFAULT_PROJECT_DIR = "/usr/share/openfoam"
_TIME = re.compile(rb"^Time = ([-+0-9.eE]+)\s*$", re.M)


def foam_env() -> dict[str, str]:
    env = dict(os.environ)
    env.setdefault("WM_PROJECT_DIR", DEFAULT_PROJECT_DIR)
    # Open MPI as root (containers, CI)
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    env.setdefault("OMPI_MCA_btl_vader_single_copy_mechanism", "none")
    return env


_LIST_BLOCK = re.compile(r"\n(\d+)\n\(\n(?:[^\n]*\n)*?\)\n")


def tail(path: Path, n: int = 25) -> str:
    """The end of a log: from the last 'FOAM FATAL' message when there is one (long lists of
    valid choices shortened), else the last n lines."""
    try:
        text = Path(path).read_text(errors="replace")
    except OSError:
        return "(no log)"
    k = text.rfind("--> FOAM FATAL")
    if k >= 0:
        part = _LIST_BLOCK.sub(lambda m: f"\n({m.group(1)} entries)\n", text[k:])
        return "\n".join(part.splitlines()[:n])
    return "\n".join(text.splitlines()[-n:])


def require(tools) -> None:
    missing = [t for t in tools if shutil.which(t) is None]
    if missing:
        raise PluginError(f"OpenFOAM tools not found on PATH: {', '.join(missing)} "
                          "(install Debian's openfoam: sudo apt-get install openfoam)")


def run_tool(case_dir: Path, tool: str, *args: str, log_name: str | None = None, timeout: float | None = None) -> Path:
    """Run an OpenFOAM utility on the case; raise PluginError with its log's tail on failure."""
    require([tool])
    log = Path(case_dir) / f"log.{log_name or tool}"
    with open(log, "wb") as fh:
        proc = subprocess.run([tool, "-case", str(case_dir), *args], stdout=fh, stderr=subprocess.STDOUT,
                              env=foam_env(), timeout=timeout)
    if proc.returncode != 0:
        raise PluginError(f"{tool} failed (exit {proc.returncode}) in {case_dir}; last lines of {log}:\n{tail(log)}")
    return log


@dataclass
class SolverOutcome:
    status: str  # completed, interrupted, diverged
    returncode: int
    wall_time_s: float
    log: Path
    message: str = ""


def _diverged(log_text: str, rc: int) -> bool:
    """A floating-point trap (the solver's stack trace names sigFpe::sigHandler, or SIGFPE killed it)."""
    return "sigFpe::sigHandler" in log_text or rc in (-8, 128 + 8)


def run_solver(case_dir: Path, n_proc: int = 1, *, t_end: float | None = None,
               progress: Callable[..., None] | None = None, stop: Callable[[], bool] | None = None,
               on_partial: Callable[[], None] | None = None, flush_every: float = 60.0,
               poll: float = 0.25) -> SolverOutcome:
    """Run interFoam (decomposed when n_proc > 1) and follow its log."""
    case_dir = Path(case_dir)
    if n_proc > 1:
        require(["interFoam", "decomposePar", "mpirun"])
        from .casewriter import decompose_par_dict
        from .foamdict import write_foam_file

        for d in case_dir.glob("processor*"):
            shutil.rmtree(d)
        write_foam_file(case_dir / "system" / "decomposeParDict", decompose_par_dict(n_proc), obj="decomposeParDict",
                        location="system")
        run_tool(case_dir, "decomposePar", "-force")
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(n_proc), "interFoam", "-parallel",
               "-case", str(case_dir)]
    else:
        require(["interFoam"])
        cmd = ["interFoam", "-case", str(case_dir)]
    log = case_dir / "log.interFoam"
    t0 = time.perf_counter()
    last_flush = t0
    pos = 0
    buf = b""
    interrupted = False
    with open(log, "wb") as fh:
        proc = subprocess.Popen(cmd, stdout=fh, stderr=subprocess.STDOUT, env=foam_env(), start_new_session=True)
        try:
            while True:
                rc = proc.poll()
                try:
                    with open(log, "rb") as rd:
                        rd.seek(pos)
                        chunk = rd.read()
                        pos += len(chunk)
                except OSError:
                    chunk = b""
                if chunk:
                    buf = (buf + chunk)[-4096:]
                    m = list(_TIME.finditer(chunk)) or list(_TIME.finditer(buf))
                    if m and progress is not None and t_end:
                        t = float(m[-1].group(1))
                        progress(min(t, t_end), t_end, f"t = {t:.4g} s")
                if rc is not None:
                    break
                if stop is not None and stop():
                    interrupted = True
                    _terminate(proc)
                    break
                now = time.perf_counter()
                if on_partial is not None and now - last_flush > flush_every:
                    last_flush = now
                    try:
                        on_partial()
                    except Exception:  # a partial parse must never kill the run
                        pass
                time.sleep(poll)
        except BaseException:
            _terminate(proc)
            raise
    wall = time.perf_counter() - t0
    rc = proc.returncode if proc.returncode is not None else -1
    text = log.read_text(errors="replace")
    if interrupted:
        return SolverOutcome("interrupted", rc, wall, log, "stopped on request")
    if rc == 0 and "End" in text[-200:]:
        return SolverOutcome("completed", rc, wall, log)
    if _diverged(text, rc):
        times = _TIME.findall(text.encode())
        t_last = float(times[-1]) if times else 0.0
        return SolverOutcome("diverged", rc, wall, log,
                             f"interFoam stopped with a floating-point exception near t = {t_last:.6g} s; "
                             f"last lines of {log}:\n{tail(log, 15)}")
    raise PluginError(f"interFoam failed (exit {rc}) in {case_dir}; last lines of {log}:\n{tail(log)}")


def _terminate(proc: subprocess.Popen, grace: float = 10.0) -> None:
    if proc.poll() is not None:
        return
    try:
        os.killpg(proc.pid, signal.SIGTERM)
    except (ProcessLookupError, PermissionError):
        proc.terminate()
    try:
        proc.wait(timeout=grace)
    except subprocess.TimeoutExpired:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            proc.kill()
        proc.wait()
