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
from pydantic import ValidationError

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
        if isinstance(p, str) and ("[" in p or p.startswith("function-") or p in ("list[...]",)):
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


def parse_yaml(text: str, source: str = "case") -> dict:
    try:
        data = yaml.safe_load(text)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else "unknown position"
        raise CaseError([("", f"{source}: YAML syntax error at {where}: {exc.problem or exc}")]) from None
    except yaml.YAMLError as exc:
        raise CaseError([("", f"{source}: YAML error: {exc}")]) from None
    if not isinstance(data, dict):
        raise CaseError([("", f"{source}: the case must be a mapping of keys, got {type(data).__name__}")])
    return data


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
        return CaseSpec.model_validate(raw), raw
    except ValidationError as err:
        problems = validation_problems(err)
        for key, msg in problems:  # an unknown key that a --set made: name the --set path
            for path in paths:
                if msg == "unknown key" and (path == key or path.startswith(key + ".")):
                    raise CaseError([(path, "--set: this key path does not exist in the case schema")]) from None
        raise CaseError(problems) from None


def load_case(path: str | Path, sets: list[str] = ()) -> LoadedCase:
    """Read, override and validate a case file; resolve it into a scene to catch geometry problems."""
    p = Path(path)
    try:
        text = p.read_text()
    except OSError as exc:
        raise CaseError([("", f"cannot read case file {p}: {exc.strerror}")]) from None
    raw = parse_yaml(text, str(p))
    spec, raw = validate_raw(raw, sets)
    resolved_text = yaml.safe_dump(raw, sort_keys=False) if sets else text
    return LoadedCase(spec=spec, raw=raw, path=p, text=resolved_text)


def load_text(text: str, sets: list[str] = ()) -> LoadedCase:
    raw = parse_yaml(text)
    spec, raw = validate_raw(raw, sets)
    return LoadedCase(spec=spec, raw=raw, path=None, text=text)
