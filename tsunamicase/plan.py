"""From a case's requests to an ordered list of plugin steps, with the reason for each choice.

1. ``requested(spec)`` lists the effects the case asks for, each with the key that asked
   (the scene, the plugins' options through their ``effects_from``, the requests).
2. The request set is closed over the effect dependencies (``effects.EFFECTS``) and
   over each chosen provider's own needs (its manifest).
3. One provider per effect: the fluid plugin the case names (``solver.fluid``, else the default
   provider of ``flow.free_surface``), else the plugin whose manifest marks itself the default,
   else the only one. A physical term (an effect marked ``term``) the fluid plugin does not have
   is left out with a note.
4. Steps are grouped per plugin and ordered so that every plugin runs after the
   plugins whose results it needs.

Nothing outside the closure appears in the plan, so the runner never imports,
compiles or runs it.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

from .effects import closure, vocabulary
from .registry import PluginInfo, discover

FLUID_PREFIXES = ("flow.", "probe.", "load.", "output.")


class PlanError(Exception):
    def __init__(self, key: str, msg: str):
        super().__init__(f"{key}: {msg}" if key else msg)
        self.key = key


@dataclass
class EffectChoice:
    effect: str
    provider: str
    reason: str


@dataclass
class Step:
    plugin: str
    effects: list[str]
    inputs: list[str]
    reason: str


@dataclass
class Plan:
    case: str
    effects: list[EffectChoice]
    steps: list[Step]
    notes: list[str] = field(default_factory=list)

    def to_dict(self) -> dict:
        return asdict(self)

    def step(self, plugin: str) -> Step | None:
        return next((s for s in self.steps if s.plugin == plugin), None)

    @property
    def effect_names(self) -> set[str]:
        return {e.effect for e in self.effects}


def requested(spec, plugins: dict[str, PluginInfo] | None = None) -> list[tuple[str, str]]:
    """(effect, key that asked for it) for everything the case requests: the scene's flow, the
    terms the plugins' options switch on (their ``effects_from``), the measurements, the structural
    responses, the cross-checks and the plugin-owned requests."""
    from .sections import plugin_requests

    plugins = discover() if plugins is None else plugins
    out: list[tuple[str, str]] = []
    r = spec.requests
    if spec.water or spec.wave is not None:
        out.append(("flow.free_surface", "water" if spec.water else "wave"))
    if spec.wave is not None:
        out.append(("flow.wave_paddle", f"wave.{spec.wave.kind}"))
    for name, info in plugins.items():
        if info.effects_from:  # (reading a section the case leaves out imports its plugin's options)
            out += info.effects_for(getattr(spec.solver, name, None), spec)
    if r.pressure:
        out.append(("probe.pressure", "requests.pressure"))
    for i, pr in enumerate(r.pressure):
        if getattr(pr, "sensor", None) is not None:
            out.append(("probe.sensor", f"requests.pressure.{i}.sensor"))
    if r.elevation:
        out.append(("probe.elevation", "requests.elevation"))
    if r.velocity:
        out.append(("probe.velocity", "requests.velocity"))
    if r.front is not None:
        out.append(("probe.front", "requests.front"))
    if r.force:
        out.append(("load.surface_force", "requests.force"))
    if r.snapshots is not None:
        out.append(("output.snapshots", "requests.snapshots"))
    for i, s in enumerate(spec.structures):
        if s.response is not None:
            key = f"structures.{i}.response"
            if s.response.needs_fluid():
                out.append(("load.surface_pressure", key + ".load.source = fluid"))
                out.append(("structure.response", key))
            elif s.response.wants_response():
                out.append(("structure.response", key))
            if s.response.wants_modes():
                out.append(("structure.modes", key + ".modes"))
    for name in r.crosscheck:
        out.append((f"reference.{name}", "requests.crosscheck"))
    for key, _, effect, _ in plugin_requests(spec):
        out.append((effect, f"requests.{key}"))
    return out


def default_fluid(plugins: dict[str, PluginInfo]) -> str | None:
    """The plugin that provides the fluid effects when the case names none: the default provider of
    flow.free_surface."""
    cands = [p for p in plugins.values() if "flow.free_surface" in p.provides]
    pick = [p for p in cands if p.is_default("flow.free_surface")] or cands
    return pick[0].name if pick else None


def _install(info: PluginInfo) -> str:
    return f" ({'; '.join(info.missing())}); install with: {info.install_hint}" if info.install_hint else ""


def make_plan(spec, plugins: dict[str, PluginInfo] | None = None, only: str | None = None) -> Plan:
    plugins = discover() if plugins is None else plugins
    vocab = vocabulary(plugins)
    asked = requested(spec, plugins)
    why: dict[str, str] = {}
    for eff, key in asked:
        why.setdefault(eff, key)
    unknown = [e for e in why if e not in vocab]
    if unknown:
        raise PlanError(why[unknown[0]], f"effect '{unknown[0]}' is in no plugin's vocabulary (found: "
                        f"{sorted(plugins)})")
    notes: list[str] = []
    if only is not None:
        if only not in plugins:
            raise PlanError("--only", f"no plugin named '{only}' (have {sorted(plugins)})")
        if "flow.free_surface" in why and "flow.free_surface" in plugins[only].provides:
            # the plugin runs the fluid scene on its own: its own cross-check is that run
            for eff in [e for e in why if e.startswith("reference.") and e in plugins[only].provides]:
                why.pop(eff)
    fluid = only if only in plugins and any(e.startswith("flow.") for e in plugins[only].provides) else \
        (spec.solver.fluid or default_fluid(plugins))

    def provider_for(effect: str) -> str:
        cands = [p for p in plugins.values() if effect in p.provides]
        if only is not None:
            cands = [p for p in cands if p.name == only]
        if effect.startswith(FLUID_PREFIXES):
            named = [p for p in cands if p.name == fluid]
            if named:
                return named[0].name
        defaults = [p for p in cands if p.is_default(effect)]
        pick = defaults or cands
        if not pick:
            key = why.get(effect, "")
            avail = sorted(p.name for p in plugins.values())
            raise PlanError(key, f"effect '{effect}' ({vocab[effect].description}) is provided by no "
                            f"{'selected ' if only else ''}plugin (found: {avail})")
        return pick[0].name

    # close over effect dependencies and provider needs
    choices: dict[str, str] = {}
    todo = closure(why, vocab)
    for eff in todo:  # give every dependency the effect that pulled it in
        for dep in vocab[eff].depends:
            why.setdefault(dep, f"needed by {eff}")
    while todo:
        eff = todo.pop(0)
        if eff in choices:
            continue
        term = vocab[eff].term
        if only is not None and term and eff not in plugins[only].provides:
            notes.append(f"{eff}: not offered by {only}; left out")
            continue
        if term and eff not in plugins.get(fluid, PluginInfo("", "", "", "", {})).provides:
            notes.append(f"{eff}: the fluid plugin '{fluid}' has no such term; left out")
            continue
        if only is not None and eff not in plugins[only].provides:
            if eff.startswith("flow."):  # the physics of the scene itself: leaving it out would mislead
                raise PlanError(why.get(eff, "--only"), f"effect '{eff}' ({vocab[eff].description}) is not "
                                f"provided by {only}; --only {only} cannot run this scene")
            notes.append(f"{eff} (asked by {why.get(eff, '?')}): not provided by {only}; left out by --only")
            continue
        prov = provider_for(eff)
        choices[eff] = prov
        for dep in closure(plugins[prov].needs(eff) + list(vocab[eff].depends), vocab):
            if dep not in choices and dep not in todo:
                why.setdefault(dep, f"needed by {eff}")
                todo.append(dep)

    for eff, prov in choices.items():
        info = plugins[prov]
        if not info.available:
            raise PlanError(why.get(eff, ""), f"effect '{eff}' needs plugin '{prov}', which is not available "
                            f"here{_install(info)}")

    ordered = [e for e in closure(choices, vocab) if e in choices]
    effects = [EffectChoice(e, choices[e], why.get(e, "")) for e in ordered]

    # group per plugin; a plugin depends on the providers of the needs of its effects
    by_plugin: dict[str, list[str]] = {}
    for e in ordered:
        by_plugin.setdefault(choices[e], []).append(e)
    deps: dict[str, set[str]] = {p: set() for p in by_plugin}
    for e in ordered:
        p = choices[e]
        # hard needs, plus soft "uses" (e.g. fem uses the fluid's panels when the plan has them)
        for d in plugins[p].needs(e) + plugins[p].uses(e) + list(vocab[e].depends):
            if d in choices and choices[d] != p:
                deps[p].add(choices[d])
    steps: list[Step] = []
    done: set[str] = set()
    while len(done) < len(by_plugin):
        ready = [p for p in by_plugin if p not in done and deps[p] <= done]
        if not ready:
            raise PlanError("", f"cyclic plugin dependencies: {deps}")
        for p in ready:
            effs = by_plugin[p]
            reason = "; ".join(sorted({why.get(e, "") for e in effs if why.get(e)}))
            steps.append(Step(p, effs, sorted(deps[p]), reason))
            done.add(p)
    return Plan(spec.name, effects, steps, notes)


def explain(plan: Plan) -> str:
    lines = [f"plan for case '{plan.case}'", "", "effects:"]
    w = max((len(e.effect) for e in plan.effects), default=10)
    for e in plan.effects:
        lines.append(f"  {e.effect:<{w}}  <- {e.provider:<12} because {e.reason}")
    lines += ["", "steps:"]
    for i, s in enumerate(plan.steps, 1):
        inp = f", after {', '.join(s.inputs)}" if s.inputs else ""
        lines.append(f"  {i}. {s.plugin}: {', '.join(s.effects)}{inp}")
    for n in plan.notes:
        lines.append(f"  note: {n}")
    return "\n".join(lines)
