"""Plugins found through the entry-point group ``tsunamicase.plugins``.

Each plugin's declarations come from its manifest, read WITHOUT importing the plugin: listing,
validating or planning never imports a solver. The manifest is ``manifest.toml`` beside the
package's ``__init__.py``, or, for a plugin that is one module, a literal dict ``MANIFEST = {...}``
at its top level (read from the source text, not executed). The plugin's class is imported only
by :meth:`PluginInfo.load`, when a plan step runs it; the light modules a manifest names
(options, checks, compare rows) are imported when the case or a comparison needs them.

The manifest's keys (see ``docs/extending.md``):

* ``name``, ``version``, ``class`` ("module:Class"), ``description``;
* ``[provides."effect"]`` with ``needs``, ``uses`` and ``default`` (see :mod:`tsunamicase.plan`);
* ``[effects."effect"]``: effects the plugin adds to the vocabulary (``description``,
  ``depends``, ``term``: a physical term of the fluid model, left out when the fluid plugin does
  not have it);
* ``options`` ("module:Model"): the pydantic model of the case's ``solver.<name>`` section;
  ``effects_from`` ("module:function"): ``(options, spec) -> [(effect, reason)]``, the effects
  those options ask for;
* ``[requests."key"]`` with ``type`` ("module:Type", validated at ``requests.<key>``) and
  ``effect``: a request the plugin owns, asking for ``effect`` when given;
* ``response`` ("module:Model"): the model of ``structures[i].response`` (the structural model);
* ``check`` ("module:function"): ``(scene, effects, options) -> [(key, message)]``, input the
  plugin cannot run, reported before anything is written;
* ``estimate`` ("module:function"): ``(scene, effects, options) -> dict`` with ``rows`` ([(quantity,
  value)]), ``wall_s``, ``memory_bytes`` (with ``memory_key`` and ``memory_hint``: the key to change
  when it exceeds the machine), ``snapshot_bytes``, ``problems`` and ``warnings`` ([(key, message)]):
  what the plugin's run will cost and what it finds doubtful, for ``validate``
  (:mod:`tsunamicase.estimate`);
* ``compare`` ("module:function"): ``(run_dir) -> [CompareTable]``, tables the plugin adds to
  ``tsunamicase compare`` from the files it wrote; ``compare_series = false``: its result file
  holds no series of its own (compare does not read it as one);
* ``[requires]``: ``executables``, ``python_modules``, ``install_hint``.
"""

from __future__ import annotations

import ast
import copy
import importlib
import importlib.util
import shutil
import tomllib
import warnings
from dataclasses import dataclass, field
from importlib.metadata import entry_points
from pathlib import Path

GROUP = "tsunamicase.plugins"


def load_target(target: str):
    """The object a ``"module:attribute"`` string names (the module is imported)."""
    module, _, attr = target.partition(":")
    return getattr(importlib.import_module(module), attr)


@dataclass
class PluginInfo:
    name: str
    version: str
    description: str
    target: str  # "module:Class"
    provides: dict[str, dict]  # effect -> {"needs": [...], "uses": [...], "default": bool}
    executables: list[str] = field(default_factory=list)
    python_modules: list[str] = field(default_factory=list)
    install_hint: str = ""
    check: str = ""  # "module:function" -> (scene, effects, options) -> [(key, message)]: input it cannot run
    options: str = ""  # "module:Model" of solver.<name>
    effects_from: str = ""  # "module:function" -> (options, spec) -> [(effect, reason)]
    requests: dict[str, dict] = field(default_factory=dict)  # key -> {"type": "module:Type", "effect": ...}
    response: str = ""  # "module:Model" of structures[i].response
    compare: str = ""  # "module:function" -> (run_dir) -> [CompareTable]
    estimate: str = ""  # "module:function" -> (scene, effects, options) -> dict (tsunamicase.estimate)
    compare_series: bool = True  # False: <name>.nc holds no series of its own for compare
    effects: dict[str, dict] = field(default_factory=dict)  # effects this plugin adds to the vocabulary

    def missing(self) -> list[str]:
        out = [f"executable '{e}' not found on PATH" for e in self.executables if shutil.which(e) is None]
        out += [f"python module '{m}' not installed" for m in self.python_modules
                if importlib.util.find_spec(m) is None]
        return out

    @property
    def available(self) -> bool:
        return not self.missing()

    def is_default(self, effect: str) -> bool:
        return bool(self.provides.get(effect, {}).get("default", True))

    def needs(self, effect: str) -> list[str]:
        return list(self.provides.get(effect, {}).get("needs", []))

    def uses(self, effect: str) -> list[str]:
        """Effects this one consumes when the plan has them (soft needs: order and inputs only)."""
        return list(self.provides.get(effect, {}).get("uses", []))

    def check_input(self, scene, effects, options: dict) -> list[tuple[str, str]]:
        """The manifest's input check (imports only the module it names); [] when it has none."""
        if not self.check:
            return []
        return list(load_target(self.check)(scene, effects, options))

    def estimate_run(self, scene, effects, options: dict) -> dict:
        """The manifest's cost estimate (imports only the module it names); {} when it has none."""
        return dict(load_target(self.estimate)(scene, effects, options)) if self.estimate else {}

    def options_model(self):
        """The pydantic model of ``solver.<name>``, or None."""
        return load_target(self.options) if self.options else None

    def effects_for(self, options, spec) -> list[tuple[str, str]]:
        """The effects ``solver.<name>`` asks for, each with the setting that asked."""
        if not self.effects_from or options is None:
            return []
        return list(load_target(self.effects_from)(options, spec))

    def compare_rows(self, run_dir) -> list[dict]:
        return list(load_target(self.compare)(run_dir)) if self.compare else []

    def load(self):
        return load_target(self.target)()


def _package_dir(top: str) -> Path | None:
    spec = importlib.util.find_spec(top)  # a top-level package: found, not executed
    if spec is None or not spec.submodule_search_locations:
        return None
    return Path(list(spec.submodule_search_locations)[0])


def _info(data: dict, target: str) -> PluginInfo:
    req = data.get("requires", {})
    return PluginInfo(
        name=data["name"], version=str(data.get("version", "0")), description=data.get("description", ""),
        target=data.get("class", target), provides={k: dict(v) for k, v in data.get("provides", {}).items()},
        executables=list(req.get("executables", [])), python_modules=list(req.get("python_modules", [])),
        install_hint=req.get("install_hint", ""), check=str(data.get("check", "")),
        options=str(data.get("options", "")), effects_from=str(data.get("effects_from", "")),
        requests={k: dict(v) for k, v in data.get("requests", {}).items()}, response=str(data.get("response", "")),
        compare=str(data.get("compare", "")), estimate=str(data.get("estimate", "")),
        compare_series=bool(data.get("compare_series", True)),
        effects={k: dict(v) for k, v in data.get("effects", {}).items()})


def read_manifest(path: Path, target: str) -> PluginInfo:
    return _info(tomllib.loads(path.read_text()), target)


def module_manifest(module: str) -> dict | None:
    """``MANIFEST`` of a one-module plugin, read from its source text without importing it (None, with a
    warning, when it cannot be read: the plugin is then not found)."""
    spec = importlib.util.find_spec(module)
    if spec is None or spec.origin is None or not spec.origin.endswith(".py"):
        return None
    try:
        tree = ast.parse(Path(spec.origin).read_text())
        for node in tree.body:
            if isinstance(node, ast.Assign) and any(isinstance(t, ast.Name) and t.id == "MANIFEST"
                                                    for t in node.targets):
                return ast.literal_eval(node.value)
    except (OSError, SyntaxError, ValueError) as exc:
        warnings.warn(f"plugin module {module}: its MANIFEST cannot be read ({exc}); plugin ignored", stacklevel=2)
    return None


def _find(ep) -> PluginInfo | None:
    """The manifest of the entry point's plugin whose name is the entry point's, or None."""
    module = ep.value.split(":")[0]
    top = module.split(".")[0]
    d = _package_dir(top)
    if d is None:
        data = module_manifest(module)
        info = _info(data, ep.value) if data else None
        return info if info is not None and info.name == ep.name else None
    for cand in (d / "manifests" / f"{ep.name}.toml", d / "manifest.toml"):
        if cand.is_file():
            info = read_manifest(cand, ep.value)
            if info.name == ep.name:
                return info
    return None


_FOUND: dict[str, PluginInfo] | None = None


def discover(refresh: bool = False) -> dict[str, PluginInfo]:
    """The plugins found, by name (a fresh copy each call; ``refresh`` looks for them again, e.g.
    after installing one)."""
    global _FOUND
    if _FOUND is None or refresh:
        importlib.invalidate_caches()
        found: dict[str, PluginInfo] = {}
        for ep in entry_points(group=GROUP):
            info = _find(ep)
            if info is not None and info.name == ep.name:
                found[info.name] = info
        _FOUND = dict(sorted(found.items()))
    return {k: copy.deepcopy(v) for k, v in _FOUND.items()}
