"""Plugins found through the entry-point group ``tsunamicase.plugins``.

Each plugin's declarations come from a ``manifest.toml`` beside its package's
``__init__.py`` (or ``manifests/<name>.toml`` in the core package), read WITHOUT
importing the package: listing or planning never imports a solver. The plugin's
class is imported only by :meth:`PluginInfo.load`, when a plan step runs it.
"""

from __future__ import annotations

import importlib.util
import shutil
import tomllib
from dataclasses import dataclass, field
from importlib.metadata import entry_points
from pathlib import Path

GROUP = "tsunamicase.plugins"


@dataclass
class PluginInfo:
    name: str
    version: str
    description: str
    target: str  # "module:Class"
    provides: dict[str, dict]  # effect -> {"needs": [...], "default": bool}
    executables: list[str] = field(default_factory=list)
    python_modules: list[str] = field(default_factory=list)
    install_hint: str = ""
    check: str = ""  # "module:function" -> (scene, effects, options) -> [(key, message)]: input it cannot run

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
        module, _, fn = self.check.partition(":")
        return list(getattr(importlib.import_module(module), fn)(scene, effects, options))

    def load(self):
        module, _, cls = self.target.partition(":")
        mod = importlib.import_module(module)
        return getattr(mod, cls)()


def _package_dir(top: str) -> Path | None:
    spec = importlib.util.find_spec(top)  # a top-level package: found, not executed
    if spec is None or not spec.submodule_search_locations:
        return None
    return Path(list(spec.submodule_search_locations)[0])


def read_manifest(path: Path, target: str) -> PluginInfo:
    data = tomllib.loads(path.read_text())
    req = data.get("requires", {})
    return PluginInfo(
        name=data["name"], version=str(data.get("version", "0")), description=data.get("description", ""),
        target=data.get("class", target), provides={k: dict(v) for k, v in data.get("provides", {}).items()},
        executables=list(req.get("executables", [])), python_modules=list(req.get("python_modules", [])),
        install_hint=req.get("install_hint", ""), check=str(data.get("check", "")))


def discover() -> dict[str, PluginInfo]:
    found: dict[str, PluginInfo] = {}
    for ep in entry_points(group=GROUP):
        top = ep.value.split(":")[0].split(".")[0]
        d = _package_dir(top)
        if d is None:
            continue
        for cand in (d / "manifests" / f"{ep.name}.toml", d / "manifest.toml"):
            if cand.is_file():
                info = read_manifest(cand, ep.value)
                if info.name == ep.name:
                    found[info.name] = info
                    break
    return dict(sorted(found.items()))
