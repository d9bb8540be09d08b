"""One small serializer from Python data to OpenFOAM dictionary text, and its parser.

The mapping (both directions):

==========================  ===========================================================
Python                      OpenFOAM
==========================  ===========================================================
``dict``                    a sub-dictionary ``key { ... }`` (insertion order kept)
``str``                     a word when it is a valid word (``div(phi,U)``, ``$p``),
                            else a quoted string
``Quoted(str)``             always a quoted string (regex keys ``".*"``, file names)
``bool``                    ``true`` / ``false``
``int`` / ``float``         a number (``repr``: the shortest text that reads back exactly)
``list`` / ndarray          a list ``( a b c )``; a dict inside a list is ``{ ... }``
``tuple``                   several tokens in one entry, no parentheses
                            (``div(rhoPhi,U) Gauss linearUpwind grad(U);``); a tuple
                            inside a list is spliced into it
``Dimensions([...])``       ``[0 1 -2 0 0 0 0]``
``Dimensioned(dims, v)``    ``[0 2 -1 0 0 0 0] 1e-06``
``Uniform(v)``              ``uniform 0`` / ``uniform (0 0 0)``
``Nonuniform(kind, v)``     ``nonuniform List<scalar> 3(1 2 3)``
``None`` as a value         a bare entry ``key;`` (e.g. ``$p_rgh;``)
``"#include"`` etc. keys    directives, written without the semicolon
==========================  ===========================================================

:func:`dumps` / :func:`write_foam_file` write; :func:`loads` / :func:`read_foam_file`
parse back into the same Python values (``parse(dump(x)) == x`` for data in the
canonical forms above: tuples of one token read back as that token, a list of
numbers read back as a list). Files that are one long list (polyMesh, boundaryData) are
:mod:`foamlists`'.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["Quoted", "Dimensions", "Dimensioned", "Uniform", "Nonuniform", "dumps", "loads", "foam_file_text",
           "write_foam_file", "read_foam_file", "FoamParseError"]

BANNER = ("/*--------------------------------*- C++ -*----------------------------------*\\\n"
          "  Written by tsunamicase_openfoam.foamdict for OpenFOAM v1912 (ESI)\n"
          "\\*---------------------------------------------------------------------------*/\n")


class Quoted(str):
    """A string always written in double quotes."""

    def __repr__(self) -> str:
        return f"Quoted({str.__repr__(self)})"


@dataclass(frozen=True)
class Dimensions:
    """A dimension set ``[kg m s K mol A cd]``."""

    exponents: tuple = (0, 0, 0, 0, 0, 0, 0)

    def __init__(self, exponents):
        object.__setattr__(self, "exponents", tuple(_num(e) for e in exponents))


@dataclass(frozen=True)
class Dimensioned:
    """A dimensioned value: ``[dims] value``."""

    dimensions: Dimensions
    value: Any

    def __init__(self, dimensions, value):
        d = dimensions if isinstance(dimensions, Dimensions) else Dimensions(dimensions)
        object.__setattr__(self, "dimensions", d)
        object.__setattr__(self, "value", _canon(value))


@dataclass(frozen=True)
class Uniform:
    """A uniform field value: ``uniform 0`` or ``uniform (0 0 0)``."""

    value: Any

    def __init__(self, value):
        object.__setattr__(self, "value", _canon(value))


@dataclass(frozen=True)
class Nonuniform:
    """A non-uniform field: ``nonuniform List<kind> N(...)`` (kind: scalar, vector, ...)."""

    kind: str
    values: Any = field(default=None)

    def __init__(self, kind, values):
        object.__setattr__(self, "kind", kind)
        object.__setattr__(self, "values", _canon(values))


class FoamParseError(ValueError):
    pass


def _num(x):
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, (int, np.integer)):
        return int(x)
    if isinstance(x, (float, np.floating)):
        return float(x)
    raise TypeError(f"not a number: {x!r}")


def _canon(v):
    """Values in canonical form: arrays become lists, numpy scalars Python numbers."""
    if isinstance(v, np.ndarray):
        return _canon(v.tolist())
    if isinstance(v, list):
        return [_canon(x) for x in v]
    if isinstance(v, tuple):
        return tuple(_canon(x) for x in v)
    if isinstance(v, np.generic):
        return v.item()
    return v


# ------------------------------------------------------------------ writing
_WORD_BAD = set(" \t\r\n\"';{}[]/\\")


def _is_word(s: str) -> bool:
    if not s or s[0] in "()" or any(c in _WORD_BAD for c in s):
        return False
    if _NUMBER.fullmatch(s) or s in ("true", "false"):
        return False  # would read back as a number / bool
    depth = 0
    for c in s:
        depth += (c == "(") - (c == ")")
        if depth < 0:
            return False
    return depth == 0


def _fmt_number(x) -> str:
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, int):
        return str(x)
    if not math.isfinite(x):
        raise ValueError(f"OpenFOAM dictionaries cannot hold {x!r}")
    return repr(float(x))


def _fmt_str(s: str) -> str:
    if isinstance(s, Quoted) or not _is_word(s):
        return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'
    return s


def _inline(v) -> str:
    """A value on one line (no dictionaries inside)."""
    v = _canon(v)
    if isinstance(v, (bool, int, float)):
        return _fmt_number(v)
    if isinstance(v, str):
        return _fmt_str(v)
    if isinstance(v, Dimensions):
        return "[" + " ".join(_fmt_number(e) for e in v.exponents) + "]"
    if isinstance(v, Dimensioned):
        return _inline(v.dimensions) + " " + _inline(v.value)
    if isinstance(v, Uniform):
        return "uniform " + _inline(v.value)
    if isinstance(v, Nonuniform):
        return f"nonuniform List<{v.kind}> {len(v.values)}" + _inline(list(v.values))
    if isinstance(v, tuple):
        return " ".join(_inline(x) for x in v)
    if isinstance(v, list):
        return "(" + " ".join(_inline(x) for x in v) + ")"
    raise TypeError(f"cannot write {type(v).__name__} {v!r} to an OpenFOAM dictionary")


def _has_dict(v) -> bool:
    if isinstance(v, dict):
        return True
    if isinstance(v, (list, tuple)):
        return any(_has_dict(x) for x in v)
    return False


def _list_lines(v: list, ind: str, out: list[str]) -> None:
    """A list over several lines: one item a line, dictionaries as blocks."""
    out.append(ind + "(")
    inner = ind + "    "
    for x in v:
        for y in (x if isinstance(x, tuple) else (x,)):
            if isinstance(y, dict):
                out.append(inner + "{")
                _dict_lines(y, inner + "    ", out)
                out.append(inner + "}")
            elif isinstance(y, list) and _has_dict(y):
                _list_lines(y, inner, out)
            else:
                out.append(inner + _inline(y))
    out.append(ind + ")")


def _key(k: str) -> str:
    if not isinstance(k, str):
        raise TypeError(f"dictionary keys must be strings, got {k!r}")
    return _fmt_str(k)


def _dict_lines(d: dict, ind: str, out: list[str]) -> None:
    for k, v in d.items():
        v = _canon(v)
        if isinstance(k, str) and k.startswith("#"):
            out.append(f"{ind}{k} {_inline(v)}")
            continue
        key = _key(k)
        if v is None:
            out.append(f"{ind}{key};")
        elif isinstance(v, dict):
            out.append(f"{ind}{key}")
            out.append(ind + "{")
            _dict_lines(v, ind + "    ", out)
            out.append(ind + "}")
        elif isinstance(v, list) and (_has_dict(v) or len(v) > 12):
            out.append(f"{ind}{key}")
            _list_lines(v, ind, out)
            out[-1] += ";"
        elif isinstance(v, tuple) and _has_dict(v):
            raise TypeError(f"{k}: a dictionary cannot sit inside a multi-token entry")
        else:
            out.append(f"{ind}{key:<15} {_inline(v)};")


def dumps(d: dict) -> str:
    """Dictionary text of ``d`` (no header)."""
    out: list[str] = []
    _dict_lines(d, "", out)
    return "\n".join(out) + "\n"


def foam_file_text(body: dict, cls: str, obj: str, location: str | None = None) -> str:
    header = {"version": 2.0, "format": "ascii", "class": cls}
    if location is not None:
        header["location"] = Quoted(location)
    header["object"] = obj
    return BANNER + dumps({"FoamFile": header}) + "\n" + dumps(body) + "\n// " + "*" * 73 + " //\n"


def write_foam_file(path, body: dict, cls: str = "dictionary", obj: str | None = None,
                    location: str | None = None) -> Path:
    """Write an OpenFOAM file with its FoamFile header; returns the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(foam_file_text(body, cls, obj or path.name, location))
    return path


# ------------------------------------------------------------------ parsing
_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?|inf|nan)")
_INT = re.compile(r"[-+]?\d+")


class _Tok:
    __slots__ = ("kind", "val", "pos")

    def __init__(self, kind, val, pos):
        self.kind, self.val, self.pos = kind, val, pos

    def __repr__(self):
        return f"{self.kind}:{self.val!r}"


def _tokenize(text: str) -> list[_Tok]:
    toks: list[_Tok] = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if c.isspace():
            i += 1
            continue
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j + 1
            continue
        if text.startswith("/*", i):
            j = text.find("*/", i + 2)
            if j < 0:
                raise FoamParseError(f"unterminated comment at offset {i}")
            i = j + 2
            continue
        if c in "{}()[];":
            toks.append(_Tok("punct", c, i))
            i += 1
            continue
        if c == '"':
            j, buf = i + 1, []
            while j < n and text[j] != '"':
                if text[j] == "\\" and j + 1 < n:
                    buf.append(text[j + 1])
                    j += 2
                    continue
                buf.append(text[j])
                j += 1
            if j >= n:
                raise FoamParseError(f"unterminated string at offset {i}")
            toks.append(_Tok("string", Quoted("".join(buf)), i))
            i = j + 1
            continue
        # a word: runs to whitespace or punctuation; balanced parentheses belong to it
        j, depth = i, 0
        while j < n:
            ch = text[j]
            if ch.isspace() or ch in '{};"[]':
                break
            if ch == "(":
                if j == i:
                    break
                depth += 1
            elif ch == ")":
                if depth == 0:
                    break
                depth -= 1
            elif ch == "/" and j + 1 < n and text[j + 1] in "/*":
                break
            j += 1
        word = text[i:j]
        if depth:  # a word glued to an unbalanced '(' ("3(1 2 3)"): split there
            k = word.index("(")
            word, j = word[:k], i + k
        if _INT.fullmatch(word) and j < n and text[j] in "({":
            toks.append(_Tok("count", int(word), i))  # N(...) a counted list, N{v} a uniform one
            i = j
            continue
        if _NUMBER.fullmatch(word):
            val: Any = int(word) if _INT.fullmatch(word) else float(word)
            toks.append(_Tok("number", val, i))
        elif word in ("true", "false"):
            toks.append(_Tok("bool", word == "true", i))
        else:
            toks.append(_Tok("word", word, i))
        i = j
    return toks


class _Parser:
    def __init__(self, text: str):
        self.text = text
        self.toks = _tokenize(text)
        self.i = 0

    def err(self, msg):
        pos = self.toks[self.i].pos if self.i < len(self.toks) else len(self.text)
        line = self.text.count("\n", 0, pos) + 1
        return FoamParseError(f"line {line}: {msg}")

    def peek(self):
        return self.toks[self.i] if self.i < len(self.toks) else None

    def next(self):
        t = self.peek()
        if t is None:
            raise self.err("unexpected end of input")
        self.i += 1
        return t

    def is_punct(self, t, c):
        return t is not None and t.kind == "punct" and t.val == c

    def dict_body(self, closing: str | None) -> dict:
        d: dict = {}
        while True:
            t = self.peek()
            if t is None:
                if closing is None:
                    return d
                raise self.err(f"missing '{closing}'")
            if self.is_punct(t, closing):
                self.i += 1
                return d
            if self.is_punct(t, ";"):
                self.i += 1
                continue
            kt = self.next()
            if kt.kind not in ("word", "string"):
                raise self.err(f"expected a keyword, got {kt.val!r}")
            key = kt.val
            if kt.kind == "word" and key.startswith("#"):
                d[key] = self.value()
                continue
            nt = self.peek()
            if self.is_punct(nt, "{"):
                self.i += 1
                d[key] = self.dict_body("}")
                continue
            vals = []
            while not self.is_punct(self.peek(), ";"):
                if self.peek() is None or self.is_punct(self.peek(), "}"):
                    raise self.err(f"entry '{key}' is missing its ';'")
                t = self.peek()
                nxt = self.toks[self.i + 1] if self.i + 1 < len(self.toks) else None
                if (t.kind == "number" and isinstance(t.val, int) and self.is_punct(nxt, "(")
                        and (not vals or (isinstance(vals[-1], str) and vals[-1].startswith("List<")))):
                    t.kind = "count"  # "N\n(" as OpenFOAM writes long lists
                vals.append(self.value())
            self.i += 1
            d[key] = _combine(vals)

    def value(self):
        t = self.next()
        if t.kind in ("number", "bool", "string"):
            return t.val
        if t.kind == "word":
            return t.val
        if t.kind == "count":
            nt = self.next()
            if self.is_punct(nt, "{"):
                v = self.value()
                if not self.is_punct(self.next(), "}"):
                    raise self.err("expected '}' closing a uniform list")
                return [v] * t.val
            if not self.is_punct(nt, "("):
                raise self.err("expected '(' after a list size")
            lst = self.list_body()
            if len(lst) != t.val:
                raise self.err(f"list says {t.val} items but holds {len(lst)}")
            return lst
        if t.kind == "punct":
            if t.val == "(":
                return self.list_body()
            if t.val == "[":
                vals = []
                while not self.is_punct(self.peek(), "]"):
                    vals.append(self.value())
                self.i += 1
                return Dimensions(vals)
            if t.val == "{":
                return self.dict_body("}")
        raise self.err(f"unexpected {t.val!r}")

    def list_body(self) -> list:
        out = []
        while not self.is_punct(self.peek(), ")"):
            if self.peek() is None:
                raise self.err("missing ')'")
            out.append(self.value())
        self.i += 1
        return out


def _combine(vals: list):
    if not vals:
        return None
    if vals[0] == "uniform" and len(vals) == 2:
        return Uniform(vals[1])
    if vals[0] == "nonuniform" and len(vals) == 3 and isinstance(vals[1], str) and vals[1].startswith("List<"):
        return Nonuniform(vals[1][5:-1], vals[2])
    if isinstance(vals[0], Dimensions) and len(vals) == 2:
        return Dimensioned(vals[0], vals[1])
    if len(vals) == 1:
        return vals[0]
    return tuple(vals)


def loads(text: str) -> dict:
    """Parse dictionary text (with or without a FoamFile header) into Python data."""
    return _Parser(text).dict_body(None)


def read_foam_file(path, header: bool = False) -> dict:
    """Parse an OpenFOAM dictionary file; the FoamFile header is dropped unless ``header``."""
    d = loads(Path(path).read_text())
    if not header:
        d.pop("FoamFile", None)
    return d
