"""The parts of the case file that plugins own, validated by the plugins' own models.

The core schema (:mod:`tsunamicase.schema`) knows the scene: tank, bed, water, waves,
structures' geometry, the measurements every fluid plugin makes. Three places belong to plugins,
and their models come from the manifests through the registry (:mod:`tsunamicase.registry`):

* ``solver.<name>``: each plugin's options (manifest ``options``); ``solver.fluid`` names the
  plugin that provides the fluid effects (default: the manifests' default provider);
* ``requests.<key>``: a request a plugin owns (manifest ``[requests.<key>]``, e.g. the design
  codes' ``requests.design_codes``);
* ``structures[i].response``: the structural model (manifest ``response``), read by the core only
  through ``needs_fluid()``, ``wants_response()``, ``wants_modes()`` and ``loaded_faces()``.

Errors keep their full key paths (``solver.sph.boundary: ...``): the models are built with
pydantic's ``create_model`` from the plugins found and validated in place. A plugin request value
may also name the face panels the scene must sample for it (``panels(spec) -> [(structure,
face, key)]``) and what of the case it cannot use (``problems(spec) -> [(key, message)]``).
"""

from __future__ import annotations

from typing import Any

from pydantic import Field, create_model, field_validator

from .plugin_api import Strict
from .registry import discover, load_target


class SolverOptions(Strict):
    """``solver``: one section per plugin (``solver.<name>``), and ``fluid``.

    Only the sections a case gives are validated when it is read (a plugin the case does not
    configure is not even imported); any other plugin's section reads as its defaults."""

    fluid: str | None = Field(None, description="which plugin provides the fluid effects (default: the default "
                              "provider of flow.free_surface, e.g. sph)")

    @field_validator("fluid")
    @classmethod
    def _fluid_plugin(cls, v):
        if v is None:
            return v
        fluid = sorted(n for n, p in discover().items() if "flow.free_surface" in p.provides)
        if v not in fluid:
            raise ValueError(f"expected a plugin that provides the fluid effects, one of {fluid}; got {v!r}")
        return v

    def __getattr__(self, name: str):
        try:
            return super().__getattr__(name)
        except AttributeError:
            info = discover().get(name) if not name.startswith("_") else None
            model = info.options_model() if info is not None else None
            if model is None:
                raise
            return model()  # a section the case leaves out: the plugin's defaults

    def __reduce__(self):
        # the class is built at run time (create_model): pickle the data, rebuild through the registry
        return validate_solver, (self.model_dump(),)


_MODELS: dict[tuple, Any] = {}


def _cached(key, build):
    if key not in _MODELS:
        _MODELS[key] = build()
    return _MODELS[key]


def validate_solver(raw) -> SolverOptions:
    """``solver`` (a mapping; None is refused, as an empty ``solver:`` in a file) through the options
    models of the plugins whose sections it gives."""
    if isinstance(raw, SolverOptions):
        return raw
    plugins = discover()
    given = tuple(sorted(k for k in raw if k in plugins and plugins[k].options)) if isinstance(raw, dict) else ()

    def build():
        fields = {}
        for name in given:
            model = plugins[name].options_model()
            fields[name] = (model, Field(default_factory=model, description=f"{name} plugin options"))
        return create_model("SolverOptions", __base__=SolverOptions, **fields)

    model = _cached(("solver", given, tuple(plugins[n].options for n in given)), build)
    return model.model_validate(raw)


def request_owners(plugins=None) -> dict[str, tuple[str, str]]:
    """``requests.<key>`` -> (the effect it asks for, the plugin that owns it), from the manifests."""
    plugins = discover() if plugins is None else plugins
    return {k: (d.get("effect", ""), n) for n, p in plugins.items() for k, d in p.requests.items()}


def validate_requests(base, raw):
    """``requests`` (a mapping; None is refused) through ``base`` (the core model) plus the types of
    the plugin-owned keys it gives (a key the core has stays the core's)."""
    if isinstance(raw, base):
        return raw
    plugins = discover()
    owners = {k: v for k, v in request_owners(plugins).items() if k not in base.model_fields}
    given = tuple(sorted(k for k in raw if k in owners)) if isinstance(raw, dict) else ()
    types = tuple((k, owners[k][1], plugins[owners[k][1]].requests[k]["type"]) for k in given)

    def build():
        fields = {}
        for k in given:
            effect, plugin = owners[k]
            fields[k] = (load_target(plugins[plugin].requests[k]["type"]),
                         Field(None, description=f"owned by the {plugin} plugin (asks for {effect})"))
        return create_model("Requests", __base__=base, **fields)

    return _cached(("requests", base, types), build).model_validate(raw)


def validate_response(raw):
    """``structures[i].response`` through the structural plugin's model."""
    if raw is None:
        return None
    target = next((p.response for p in discover().values() if p.response), "")
    model = load_target(target) if target else None
    if model is None:
        raise ValueError("no plugin found that models a structure's response (structure.response)")
    if isinstance(raw, model):
        return raw
    return model.model_validate(raw)


def plugin_requests(spec) -> list[tuple[str, Any, str, str]]:
    """(key, value, effect, plugin) of every plugin-owned request the case gives."""
    out = []
    for key, (effect, plugin) in request_owners().items():
        value = getattr(spec.requests, key, None)
        if value is not None:
            out.append((key, value, effect, plugin))
    return out
