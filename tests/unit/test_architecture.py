"""The architecture's rules, checked on the source: the core imports no plugin, no file outgrows one
idea, the SPH kernels write nothing twice, a plugin has one name, benchmarks do not import tests."""

from __future__ import annotations

import ast
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
PLUGIN_PACKAGES = set(PYPROJECT["tool"]["setuptools"]["package-dir"]) - {"tsunamicase"}
MAX_LINES = 500


def imported_modules(path: Path) -> set[str]:
    """Every module a file imports, at the top or inside a function (``import a.b``, ``from a import b``,
    ``importlib.import_module("a")`` with a literal name)."""
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            out.add(node.module)
        elif (isinstance(node, ast.Call) and getattr(node.func, "attr", "") == "import_module" and node.args
              and isinstance(node.args[0], ast.Constant) and isinstance(node.args[0].value, str)):
            out.add(node.args[0].value)
    return out


def test_the_plugin_packages_are_known():
    assert PLUGIN_PACKAGES == {"tsunamicase_sph", "tsunamicase_fem", "tsunamicase_openfoam",
                               "tsunamicase_design_codes"}


@pytest.mark.parametrize("path", sorted((ROOT / "tsunamicase").rglob("*.py")), ids=lambda p: p.name)
def test_the_core_imports_no_plugin(path):
    bad = {m for m in imported_modules(path) if m.split(".")[0] in PLUGIN_PACKAGES}
    assert not bad, f"{path.relative_to(ROOT)} imports {sorted(bad)}"


def test_the_rule_sees_a_lazy_import(tmp_path):
    f = tmp_path / "x.py"
    f.write_text("def f():\n    from tsunamicase_sph.driver import SPHRun\n    import importlib\n"
                 "    importlib.import_module('tsunamicase_fem.plugin')\n")
    assert {"tsunamicase_sph.driver", "tsunamicase_fem.plugin"} <= imported_modules(f)


def source_files():
    for top in ("tsunamicase", "plugins", "benchmarks", "docs"):
        yield from sorted((ROOT / top).rglob("*.py"))


def test_no_file_outside_tests_over_500_lines():
    long = {str(p.relative_to(ROOT)): n for p in source_files() if (n := len(p.read_text().splitlines())) > MAX_LINES}
    assert not long, long


def test_benchmarks_do_not_import_tests():
    bad = {str(p.relative_to(ROOT)) for p in (ROOT / "benchmarks").rglob("*.py")
           if any(m.split(".")[0] == "tests" for m in imported_modules(p))}
    assert not bad, bad


def test_no_scripts_or_tables_among_the_docs_figures():
    assert not [p.name for p in (ROOT / "docs" / "figures").iterdir() if p.suffix in (".py", ".csv")]


def _code_lines(path: Path) -> list[tuple[int, str]]:
    """(line number, text with white space folded) of the lines that carry code: no blank lines,
    comments, lone brackets or imports (as the project's duplicates tool reads them)."""
    out = []
    for i, line in enumerate(path.read_text().splitlines(), 1):
        s = " ".join(line.split())
        if not s or s.startswith("#") or s in (")", "]", "}", "):", "),") or s.startswith(("import ", "from ")):
            continue
        out.append((i, s))
    return out


def repeated_blocks(paths, n: int = 6) -> list[tuple[str, str]]:
    seen: dict[tuple[str, ...], str] = {}
    found = []
    for p in paths:
        lines = _code_lines(p)
        for k in range(len(lines) - n + 1):
            key = tuple(s for _, s in lines[k:k + n])
            where = f"{p.name}:{lines[k][0]}"
            if key in seen and not seen[key].startswith(p.name + ":" + str(lines[k][0])):
                found.append((seen[key], where))
            seen.setdefault(key, where)
    return found


def test_no_six_line_block_twice_in_the_sph_kernels():
    found = repeated_blocks(sorted((ROOT / "plugins" / "sph" / "kernels").glob("*.py")))
    assert not found, found


def test_the_block_check_finds_a_copy(tmp_path):
    body = "".join(f"x{i} = {i}\n" for i in range(6))
    (tmp_path / "a.py").write_text(body)
    (tmp_path / "b.py").write_text("y = 1\n" + body)
    assert repeated_blocks([tmp_path / "a.py", tmp_path / "b.py"])


def test_one_name_per_plugin():
    """Entry point, manifest name and package are one word: ``N``, ``N``, ``tsunamicase_N``."""
    eps = PYPROJECT["project"]["entry-points"]["tsunamicase.plugins"]
    dirs = PYPROJECT["tool"]["setuptools"]["package-dir"]
    for name, target in eps.items():
        package = target.split(":")[0].split(".")[0]
        assert package == f"tsunamicase_{name}", (name, target)
        manifest = tomllib.loads((ROOT / dirs[package] / "manifest.toml").read_text())
        assert manifest["name"] == name and manifest["class"] == target
