"""Reading a case file: YAML, ``--set`` overrides, validation into a :class:`CaseSpec`.

Every problem is reported as ``key.path: message`` through :class:`CaseError`
(exit code 2 in the CLI); nothing here raises anything else for bad input.
"""

from __future__ import annotations

import copy
import hashlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ValidationError

from .files import read_case_text
from .schema import CaseSpec


class CaseError(Exception):
    """Bad input: a list of (key path, message)."""

    def __init__(self, problems: list[tuple[str, str]]):
        self.problems = problems
        super().__init__("\n".join(f"{k}: {m}" if k else m for k, m in problems))


@dataclass
class LoadedCase:
    spec: CaseSpec
    raw: dict
    path: Path | None
    text: str
    warnings: list[tuple[str, str]] = field(default_factory=list)

    @property
    def base_dir(self) -> Path:
        return self.path.parent if self.path is not None else Path.cwd()

    @property
    def sha256(self) -> str:
        return hashlib.sha256(self.text.encode()).hexdigest()


def _fmt_loc(loc) -> str:
    parts = []
    for p in loc:
        # pydantic adds the union member or literal name to the location; drop the noise
        if isinstance(p, str) and ("[" in p or p.startswith(("function-", "<")) or p in ("list[...]",)):
            continue
        parts.append(str(p))
    return ".".join(parts)


def validation_problems(err: ValidationError) -> list[tuple[str, str]]:
    out, seen = [], set()
    for e in err.errors():
        key = _fmt_loc(e["loc"])
        msg = e["msg"]
        if e["type"] == "extra_forbidden":
            msg = "unknown key"
        elif e["type"] == "missing":
            msg = "required key missing"
        item = (key, msg)
        if item not in seen:
            seen.add(item)
            out.append(item)
    return out


MAX_DEPTH = 64  # nesting of mappings and lists; the shipped cases use at most 7


class _CaseLoader(yaml.SafeLoader):
    """Safe YAML that refuses nesting past MAX_DEPTH (duplicate keys: :func:`_duplicate_keys`)."""

    _depth = 0

    def compose_node(self, parent, index):
        self._depth += 1
        if self._depth > MAX_DEPTH:
            mark = self.peek_event().start_mark
            raise CaseError([("", f"nesting deeper than {MAX_DEPTH} levels at line {mark.line + 1}")])
        try:
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1


MERGE = "tag:yaml.org,2002:merge"


def _duplicate_keys(root) -> list[tuple[str, int, int]]:
    """(key path, first line, second line) of every scalar key given twice in one mapping of the
    composed YAML tree (merge keys, ``<<: *base``, are YAML's own way to repeat and are skipped)."""
    out, stack, seen_nodes = [], [(root, ())], set()
    while stack:
        node, path = stack.pop()
        if id(node) in seen_nodes:  # an alias: its node is walked once
            continue
        seen_nodes.add(id(node))
        if isinstance(node, yaml.MappingNode):
            first: dict = {}
            for k, v in node.value:
                if isinstance(k, yaml.ScalarNode) and k.tag != MERGE:
                    line = k.start_mark.line + 1
                    if k.value in first:
                        out.append((".".join(map(str, path + (k.value,))), first[k.value], line))
                    else:
                        first[k.value] = line
                stack.append((v, path + ((k.value,) if isinstance(k, yaml.ScalarNode) else ("?",))))
        elif isinstance(node, yaml.SequenceNode):
            stack.extend((v, path + (i,)) for i, v in enumerate(node.value))
    return sorted(out, key=lambda d: d[1])


def parse_yaml(text: str, source: str = "case") -> dict:
    loader = _CaseLoader(text)
    try:
        try:
            node = loader.get_single_node()
            duplicates = _duplicate_keys(node) if node is not None else []
            data = loader.construct_document(node) if node is not None else None
        finally:
            loader.dispose()
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else "unknown position"
        raise CaseError([("", f"{source}: YAML syntax error at {where}: {exc.problem or exc}")]) from None
    except yaml.YAMLError as exc:
        raise CaseError([("", f"{source}: YAML error: {exc}")]) from None
    if not isinstance(data, dict):
        raise CaseError([("", f"{source}: the case must be a mapping of keys, got {type(data).__name__}")])
    if duplicates:
        raise CaseError([(k, f"given twice in one mapping (lines {a} and {b}); give each key once")
                         for k, a, b in duplicates])
    if _too_many_values(data):
        raise CaseError([("", f"{source}: more than {MAX_VALUES:,} values once YAML aliases are expanded")])
    return data


MAX_VALUES = 200_000  # a case with a long bed profile or paddle record holds a few thousand


def _too_many_values(data) -> bool:
    """True when walking ``data`` (aliases expanded, as validation will) visits more than MAX_VALUES."""
    stack, n = [data], 0
    while stack:
        v = stack.pop()
        n += 1
        if n > MAX_VALUES:
            return True
        if isinstance(v, dict):
            stack.extend(v.values())
            stack.extend(v.keys())
        elif isinstance(v, list):
            stack.extend(v)
    return False


def apply_set(raw: dict, assignment: str) -> dict:
    """Apply ``key.path=value`` (value parsed as YAML) to a copy of ``raw``."""
    if "=" not in assignment:
        raise CaseError([("--set", f"expected key.path=value, got {assignment!r}")])
    path, value = assignment.split("=", 1)
    keys = [k for k in path.strip().split(".") if k]
    if not keys:
        raise CaseError([("--set", f"empty key path in {assignment!r}")])
    try:
        val = yaml.safe_load(value)
    except yaml.YAMLError:
        raise CaseError([(path, f"--set value {value!r} is not valid YAML")]) from None
    out = copy.deepcopy(raw)
    node: Any = out
    for i, k in enumerate(keys[:-1]):
        if isinstance(node, list):
            if not k.isdigit() or int(k) >= len(node):
                raise CaseError([(".".join(keys[: i + 1]), f"--set: no list item {k} here")])
            node = node[int(k)]
        elif isinstance(node, dict):
            node = node.setdefault(k, {})
        else:
            raise CaseError([(".".join(keys[: i + 1]), "--set: this key path does not exist")])
    last = keys[-1]
    if isinstance(node, list):
        if not last.isdigit() or int(last) >= len(node):
            raise CaseError([(path, f"--set: no list item {last} here")])
        node[int(last)] = val
    elif isinstance(node, dict):
        node[last] = val
    else:
        raise CaseError([(path, "--set: this key path does not exist")])
    return out


def validate_raw(raw: dict, sets: list[str] = ()) -> tuple[CaseSpec, dict]:
    """Apply the ``--set`` overrides and validate; return the spec and the overridden raw dict."""
    paths = []
    for s in sets:
        raw = apply_set(raw, s)
        paths.append(s.split("=", 1)[0].strip())
    try:
        spec = CaseSpec.model_validate(raw)
    except ValidationError as err:
        problems = validation_problems(err)
        for key, msg in problems:  # an unknown key that a --set made: name the --set path
            for path in paths:
                if msg == "unknown key" and (path == key or path.startswith(key + ".")):
                    raise CaseError([(path, "--set: this key path does not exist in the case schema")]) from None
        raise CaseError(problems) from None
    problems = _booleans_as_numbers(raw, spec, ())
    if problems:
        raise CaseError(problems)
    return spec, raw


def _booleans_as_numbers(raw, model, path: tuple) -> list[tuple[str, str]]:
    """Where YAML gave true/false and validation made a number of it (pydantic reads true as 1)."""
    if isinstance(raw, bool):
        if isinstance(model, (int, float)) and not isinstance(model, bool):
            return [(".".join(map(str, path)), f"expected a number, got the boolean {str(raw).lower()}")]
        return []
    out = []
    if isinstance(raw, dict):
        for k, v in raw.items():
            if isinstance(model, BaseModel):
                sub = getattr(model, str(k), None) if str(k) in type(model).model_fields else None
            elif isinstance(model, dict):
                sub = model.get(k)
            else:
                continue
            out += _booleans_as_numbers(v, sub, path + (k,))
    elif isinstance(raw, list) and isinstance(model, (list, tuple)) and len(raw) == len(model):
        for i, (v, sub) in enumerate(zip(raw, model)):
            out += _booleans_as_numbers(v, sub, path + (i,))
    return out


def load_case(path: str | Path, sets: list[str] = ()) -> LoadedCase:
    """Read, override and validate a case file; resolve it into a scene to catch geometry problems."""
    p = Path(path)
    text, why = read_case_text(p)
    if why:
        raise CaseError([("", why)])
    raw = parse_yaml(text, str(p))
    spec, raw = validate_raw(raw, sets)
    resolved_text = yaml.safe_dump(raw, sort_keys=False) if sets else text
    return LoadedCase(spec=spec, raw=raw, path=p, text=resolved_text)


def load_text(text: str, sets: list[str] = ()) -> LoadedCase:
    raw = parse_yaml(text)
    spec, raw = validate_raw(raw, sets)
    return LoadedCase(spec=spec, raw=raw, path=None, text=text)
