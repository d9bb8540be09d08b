"""What a plugin sees of the core: the run context, the base class and the shared vocabulary.

A plugin package holds:

* ``manifest.toml`` beside its ``__init__.py``: its name, version, the effects it
  provides and what each needs, the light modules that hold its options model, the effects
  those options ask for, its checks and its compare rows, and what it requires of the machine
  (see :mod:`tsunamicase.registry`). The registry reads this file *without importing the
  package*, so that planning a case never imports a solver the plan does not use.
* its options model (a :class:`Strict` pydantic model, importable without numba), validated at
  ``solver.<name>`` of every case, and ``effects_from(options, spec)``, the effects they ask for;
* a class named by the ``tsunamicase.plugins`` entry point, subclassing
  :class:`Plugin`, whose :meth:`Plugin.run` is called by the runner with the scene,
  the effects the plan enabled for it, the upstream datasets and a
  :class:`RunContext`.

One name per plugin: entry point, manifest ``name``, options section ``solver.<name>`` and
result file ``<name>.nc`` are the same word; its package is ``tsunamicase_<name>``.

``run`` returns an :class:`xarray.Dataset` following the results contract (see
``tsunamicase.results``) with the global attribute ``status`` set to one of
``completed``, ``interrupted`` or ``diverged``. A plugin whose time loop sees
``ctx.stop_requested()`` returns what it has with ``status="interrupted"``; a
plugin that finds a non-finite value returns what it had at the last good output
with ``status="diverged"`` and a ``message`` attribute saying what, where and when.
"""

from __future__ import annotations

import logging
import threading
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any, Callable

from pydantic import BaseModel, ConfigDict, Field

STATUS_COMPLETED = "completed"
STATUS_INTERRUPTED = "interrupted"
STATUS_DIVERGED = "diverged"
STATUSES = (STATUS_COMPLETED, STATUS_INTERRUPTED, STATUS_DIVERGED)


class Strict(BaseModel):
    """Base of every case-file model: unknown keys and non-finite numbers are errors."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


#: a position or extent: (x, z) in 2-D, (x, y, z) in 3-D [m]
Vec = Annotated[list[float], Field(min_length=2, max_length=3)]
#: a 3-vector (x, y, z)
Vec3 = Annotated[list[float], Field(min_length=3, max_length=3)]


@dataclass
class CompareTable:
    """A table a plugin adds to ``tsunamicase compare`` (its manifest's ``compare`` hook returns a list
    of them): ``rows`` are dicts of values, ``columns`` the (key, header) pairs shown, in order."""

    title: str
    rows: list[dict]
    columns: list[tuple[str, str]]


class PluginError(RuntimeError):
    """A plugin could not run (solver error, missing tool); the run exits with code 1."""


@dataclass
class RunContext:
    """Everything a plugin needs from the runner besides the scene and inputs.

    Attributes:
        out_dir: the run directory (``runs/<name>/``).
        options: the case's ``solver.<plugin>`` options as a plain dict (defaults filled).
        threads: number of worker threads the user asked for (``--threads``), or None.
        resume: True when ``--resume`` was given: continue from ``checkpoint_dir``.
        log: a logger writing to the run's ``log.txt`` and stderr.
        progress: ``progress(done, total, text="")`` advances the progress bar
            (``done``/``total`` in the plugin's own unit, e.g. simulated seconds).
        flush: ``flush(dataset)`` writes a partial result to ``<plugin>.nc`` so that a
            crash or kill keeps what was computed so far.
    """

    out_dir: Path
    options: dict[str, Any] = field(default_factory=dict)
    threads: int | None = None
    resume: bool = False
    log: logging.Logger = field(default_factory=lambda: logging.getLogger("tsunamicase"))
    progress: Callable[..., None] = lambda done, total, text="": None
    flush: Callable[[Any], None] = lambda ds: None
    plugin_name: str = ""
    _stop: threading.Event = field(default_factory=threading.Event)

    @property
    def checkpoint_dir(self) -> Path:
        return self.out_dir / "checkpoint"

    @property
    def snapshot_dir(self) -> Path:
        return self.out_dir / "snapshots"

    @property
    def figure_dir(self) -> Path:
        return self.out_dir / "figures"

    def stop_requested(self) -> bool:
        """True once Ctrl-C / SIGTERM arrived: stop at the next step (keep what was computed) and return."""
        return self._stop.is_set()

    def request_stop(self) -> None:
        self._stop.set()


class Plugin:
    """Base class of the objects the ``tsunamicase.plugins`` entry points name.

    Subclasses set ``name`` (must equal the manifest's) and implement :meth:`run`.
    Importing the subclass's module may be expensive (numba); the registry only
    imports it when the plan has a step for this plugin.
    """

    name: str = ""

    def run(self, scene, effects: frozenset[str], inputs: dict, ctx: RunContext):
        """Run the plugin for ``effects`` on ``scene``.

        Args:
            scene: the resolved :class:`tsunamicase.scene.Scene`.
            effects: the effects the plan assigned to this plugin (a closed set:
                compute nothing outside it).
            inputs: upstream datasets by plugin name (e.g. ``{"sph": ds}`` for fem).
            ctx: the run context.

        Returns:
            an ``xarray.Dataset`` per the results contract.
        """
        raise NotImplementedError
