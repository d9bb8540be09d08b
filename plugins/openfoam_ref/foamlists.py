"""Files whose body is one long counted list (polyMesh points, faces, owner, neighbour; the inlet's
boundaryData), read and written with numpy rather than the dictionary parser of :mod:`foamdict`."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import numpy as np

from .foamdict import FoamParseError, _fmt_number, loads

_COMMENTS = re.compile(r"//[^\n]*|/\*.*?\*/", re.S)


def _split_header(text: str) -> tuple[dict, str]:
    text = _COMMENTS.sub(" ", text)
    m = re.search(r"\bFoamFile\s*\{", text)
    if not m:
        return {}, text
    end = text.index("}", m.end())
    return loads(text[m.start():end + 1])["FoamFile"], text[end + 1:]


def read_list_file(path) -> tuple[dict, Any]:
    """Read an ASCII file whose body is one counted list (``points``, ``faces``, ``owner``,
    ``neighbour``) with numpy: returns (header, data). Labels come back as an int array,
    vectors as an (N, 3) float array, faces as a list of int arrays (an (N, k) array when
    every face has k points)."""
    header, body = _split_header(Path(path).read_text())
    m = re.search(r"(\d+)\s*\(", body)
    if not m:
        raise FoamParseError(f"{path}: no counted list found")
    n = int(m.group(1))
    inner = body[m.end():body.rindex(")")]
    cls = str(header.get("class", ""))
    if n == 0:
        return header, np.zeros((0, 3) if "vector" in cls else 0)
    if "face" in cls:
        nums = np.array(inner.replace("(", " ").replace(")", " ").split(), dtype=np.int64)
        sizes = []
        i, out = 0, []
        while i < len(nums):
            k = int(nums[i])
            out.append(nums[i + 1:i + 1 + k])
            sizes.append(k)
            i += k + 1
        if len(out) != n:
            raise FoamParseError(f"{path}: expected {n} faces, read {len(out)}")
        if len(set(sizes)) == 1:
            return header, np.array(out)
        return header, out
    if "vector" in cls:
        vals = np.array(inner.replace("(", " ").replace(")", " ").split(), dtype=float)
        return header, vals.reshape(n, 3)
    vals = np.array(inner.split(), dtype=np.int64 if "label" in cls else float)
    if len(vals) != n:
        raise FoamParseError(f"{path}: expected {n} values, read {len(vals)}")
    return header, vals


def write_raw_list(path, values) -> None:
    """A counted list with no FoamFile header: what ``timeVaryingMappedFixedValue`` reads from
    ``constant/boundaryData/<patch>/points`` and ``.../<time>/<field>`` (v1912 refuses a header
    there). ``values``: N scalars or an (N, 3) array of vectors; numbers as :func:`dumps` writes them."""
    a = np.asarray(values, float)
    if a.ndim == 1:
        rows = [_fmt_number(float(x)) for x in a]
    elif a.ndim == 2 and a.shape[1] == 3:
        rows = ["(" + " ".join(_fmt_number(float(x)) for x in r) + ")" for r in a]
    else:
        raise ValueError(f"write_raw_list: expected N scalars or (N, 3) vectors, got shape {a.shape}")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(f"{len(rows)}\n(\n" + "\n".join(rows) + "\n)\n")


def read_raw_list(path) -> np.ndarray:
    """Read a counted list written by :func:`write_raw_list` (or OpenFOAM's own headerless
    boundaryData files, counted or not): N scalars, or an (N, 3) array when the entries are
    vectors."""
    text = _COMMENTS.sub(" ", Path(path).read_text()).strip()
    m = re.match(r"(\d+)?\s*\(", text)
    if not m:
        raise FoamParseError(f"{path}: no list found")
    inner = text[m.end():text.rindex(")")]
    vec = "(" in inner
    vals = np.array(inner.replace("(", " ").replace(")", " ").split(), dtype=float)
    out = vals.reshape(-1, 3) if vec else vals
    if m.group(1) is not None and len(out) != int(m.group(1)):
        raise FoamParseError(f"{path}: expected {m.group(1)} entries, read {len(out)}")
    return out
