"""The OpenFOAM dictionary serializer and parser: round trips, and OpenFOAM's own reading.

The foamDictionary tests need Debian's openfoam (``interFoam`` on PATH); they are
skipped with a reason otherwise.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess

import numpy as np
import pytest

from tsunamicase_openfoam.foamdict import (Dimensioned, Dimensions, FoamParseError, Nonuniform, Quoted, Uniform,
                                           dumps, foam_file_text, loads, read_foam_file, write_foam_file)
from tsunamicase_openfoam.foamlists import read_list_file
from tsunamicase_openfoam import casewriter

openfoam = pytest.mark.openfoam
needs_foam = pytest.mark.skipif(shutil.which("interFoam") is None or shutil.which("foamDictionary") is None,
                                reason="OpenFOAM not on PATH (apt-get install openfoam)")

SAMPLE = {
    "application": "interFoam",
    "endTime": 1.5,
    "deltaT": 1e-4,
    "nSteps": 3,
    "adjustTimeStep": True,
    "runTimeModifiable": False,
    "dims": Dimensions([0, 1, -2, 0, 0, 0, 0]),
    "nu": Dimensioned([0, 2, -1, 0, 0, 0, 0], 1e-6),
    "internalField": Uniform([0.0, 0.0, -9.81]),
    "p0": Uniform(0),
    "values": Nonuniform("scalar", [1.0, 2.5, -3.0]),
    "list": [1, 2.5, "word", Quoted("a string/with slash"), [0, 1]],
    "div(rhoPhi,U)": ("Gauss", "linearUpwind", "grad(U)"),
    Quoted("alpha.water.*"): {"nAlphaCorr": 2, "MULESCorr": True},
    "p_rghFinal": {"$p_rgh": None, "relTol": 0},
    "regions": ["boxToCell", {"box": ([0, -1, 0], [1.2, 1, 0.6]),
                              "fieldValues": ["volScalarFieldValue", "alpha.water", 1]}],
    "functions": {"pressure_tank_xmax": {"type": "patchProbes", "libs": [Quoted("libsampling.so")],
                                         "patch": "tank_xmax", "fields": ["p"],
                                         "probeLocations": [[3.22, 0.0, 0.14], [3.22, 0.0, 0.18]]}},
    "long": list(range(30)),
}


def test_round_trip_sample():
    assert loads(dumps(SAMPLE)) == SAMPLE


def test_round_trip_keeps_types():
    back = loads(dumps(SAMPLE))
    assert isinstance(back["nSteps"], int) and isinstance(back["endTime"], float)
    assert back["adjustTimeStep"] is True and back["runTimeModifiable"] is False
    assert isinstance(back["list"][3], Quoted)
    key = next(k for k in back if k == "alpha.water.*")
    assert isinstance(key, Quoted), "a regex key must stay quoted"
    assert isinstance(back["internalField"], Uniform) and back["internalField"].value == [0.0, 0.0, -9.81]


@pytest.mark.parametrize("value", [0.1, 1e-6, -3.25e-12, 123456789.0, 1.0, 2, -7, 1e300])
def test_numbers_round_trip_exactly(value):
    assert loads(dumps({"x": value}))["x"] == value


def test_numpy_values_become_lists():
    d = {"v": np.array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]), "s": np.float64(0.5), "i": np.int64(4)}
    assert loads(dumps(d)) == {"v": [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]], "s": 0.5, "i": 4}


def test_strings_that_are_not_words_are_quoted():
    text = dumps({"a": "two words", "b": "true", "c": "1.5", "d": "grad(U)", "e": "$var"})
    assert '"two words"' in text and '"true"' in text and '"1.5"' in text
    assert "grad(U);" in text and "$var;" in text
    assert loads(text) == {"a": "two words", "b": "true", "c": "1.5", "d": "grad(U)", "e": "$var"}


def test_header_and_file(tmp_path):
    p = write_foam_file(tmp_path / "system" / "fvSolution", SAMPLE, obj="fvSolution", location="system")
    d = read_foam_file(p, header=True)
    assert d.pop("FoamFile") == {"version": 2.0, "format": "ascii", "class": "dictionary",
                                 "location": "system", "object": "fvSolution"}
    assert d == SAMPLE


def test_parses_openfoam_style_text():
    text = """
    /* a block comment */
    FoamFile { version 2.0; format ascii; class volScalarField; object p; }
    // a line comment
    dimensions      [1 -1 -2 0 0 0 0];
    internalField   nonuniform List<scalar>
    3
    (
    1
    2.5
    -1e-3
    );
    boundaryField
    {
        leftWall  { type fixedFluxPressure; value uniform 0; }
        "(front|back)" { type empty; }
        blocks ( hex (0 1 2 3 4 5 6 7) (23 8 1) simpleGrading (1 1 1) );
        faces 2{0};
    }
    """
    d = loads(text)
    assert d["dimensions"] == Dimensions([1, -1, -2, 0, 0, 0, 0])
    assert d["internalField"] == Nonuniform("scalar", [1, 2.5, -1e-3])
    b = d["boundaryField"]
    assert b["leftWall"] == {"type": "fixedFluxPressure", "value": Uniform(0)}
    assert b["(front|back)"] == {"type": "empty"}
    assert b["blocks"] == ["hex", [0, 1, 2, 3, 4, 5, 6, 7], [23, 8, 1], "simpleGrading", [1, 1, 1]]
    assert b["faces"] == [0, 0]


def test_parse_errors_name_the_line():
    with pytest.raises(FoamParseError, match="line 3: entry 'b'"):
        loads("a 1;\nb 2\n}")
    with pytest.raises(FoamParseError):
        loads("a (1 2;")


def test_writer_refuses_what_openfoam_cannot_hold():
    with pytest.raises(ValueError):
        dumps({"x": float("nan")})
    with pytest.raises(TypeError):
        dumps({"x": object()})


def test_list_file_round_trip(tmp_path):
    from tsunamicase_openfoam.mesh import write_polymesh

    mesh = {"points": np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1],
                                [0, 1, 1]], float) * 0.5,
            "faces": np.array([[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [0, 4, 7, 3]]),
            "owner": np.zeros(6, int), "neighbour": np.zeros(0, int), "n_cells": 1}
    write_polymesh(tmp_path, mesh, {"walls": {"type": "wall", "nFaces": 6, "startFace": 0}})
    d = tmp_path / "constant" / "polyMesh"
    assert np.array_equal(read_list_file(d / "points")[1], mesh["points"])
    assert np.array_equal(read_list_file(d / "faces")[1], mesh["faces"])
    assert np.array_equal(read_list_file(d / "owner")[1], mesh["owner"])
    assert len(read_list_file(d / "neighbour")[1]) == 0


def test_header_text_has_foamfile():
    t = foam_file_text({"a": 1}, "dictionary", "controlDict", "system")
    assert "FoamFile" in t and 'location        "system";' in t


# ------------------------------------------------------------------ OpenFOAM reads what we write
def _foam_value(path, entry):
    env = dict(os.environ)
    env.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    r = subprocess.run(["foamDictionary", "-entry", entry, "-value", str(path)], capture_output=True, text=True,
                       env=env, timeout=60)
    assert r.returncode == 0, r.stdout + r.stderr
    out = r.stdout.strip()  # foamDictionary pads brackets: "( 0 0 -9.81 )"
    return re.sub(r"([(\[])\s+", r"\1", re.sub(r"\s+([)\]])", r"\1", out))


@openfoam
@needs_foam
def test_foamdictionary_reads_our_output(tmp_path):
    p = write_foam_file(tmp_path / "dict", SAMPLE)
    assert float(_foam_value(p, "endTime")) == 1.5
    assert float(_foam_value(p, "deltaT")) == 1e-4
    assert _foam_value(p, "adjustTimeStep") == "true"
    assert _foam_value(p, "nu") == "[0 2 -1 0 0 0 0] 1e-06"
    assert _foam_value(p, "internalField") == "uniform (0 0 -9.81)"
    assert _foam_value(p, "div(rhoPhi,U)") == "Gauss linearUpwind grad(U)"
    assert _foam_value(p, '"alpha.water.*"/nAlphaCorr') == "2"
    assert _foam_value(p, "functions/pressure_tank_xmax/patch") == "tank_xmax"
    # words stay words, a string with a slash stays quoted, nested lists stay lists
    assert _foam_value(p, "list") == '(1 2.5 word "a string/with slash" (0 1))'


@openfoam
@needs_foam
def test_our_parser_reads_foamdictionary_output(tmp_path):
    """foamDictionary rewrites our file in its own formatting; we parse it back to the same data."""
    src = write_foam_file(tmp_path / "fvSolution", casewriter.fv_solution(), obj="fvSolution", location="system")
    env = dict(os.environ)
    env.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    r = subprocess.run(["foamDictionary", str(src)], capture_output=True, text=True, env=env, timeout=60)
    assert r.returncode == 0, r.stderr
    back = loads(r.stdout)
    back.pop("FoamFile", None)
    expected = casewriter.fv_solution()
    fin = expected["solvers"]["p_rghFinal"]
    fin.pop("$p_rgh")  # foamDictionary expands the macro
    expected["solvers"]["p_rghFinal"] = {**expected["solvers"]["p_rgh"], **fin}
    assert back == expected
