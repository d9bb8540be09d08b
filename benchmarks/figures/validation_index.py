"""docs/validation/index.md from docs/validation/results.toml, the file the verification tests read
their tolerances from: the first screen is the table of every target.

    python benchmarks/figures/validation_index.py          # writes docs/validation/index.md
    python benchmarks/figures/validation_index.py --check  # exit 1 when index.md is not what it would write
"""

from __future__ import annotations

import argparse
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
DIR = ROOT / "docs" / "validation"
PAGES = {
    "dam_breaks.md": "dam breaks: the surge front, the tank at rest, the wall pressure (Buchner), Kleefsman's box",
    "waves.md": "waves: the solitary wave, regular waves from the piston, run-up on a 1:19.85 beach",
    "bores_on_structures.md": "bores on structures: the cube on land (orientation, aisles), the Linton wall flume",
    "openfoam.md": "OpenFOAM on the same scenes: the wall pressure, SPH beside interFoam, the recurve seawall",
    "structures.md": "structures (FE): plates, the cantilever, the timber wall and house under SPH and CCH loads",
}
STATE = {"pass": "passes in CI", "xfail": "known gap (xfail in CI)", "beyond_ci": "beyond CI (TSUNAMICASE_BEYOND_CI=1)",
         "open": "no test yet"}


def _tol(v) -> str:
    if isinstance(v, list):
        return f"{v[0]:g} to {v[1]:g}"
    if isinstance(v, float) and v < 1:
        return f"±{100 * v:g} %"
    return str(v)


def render(rows: list[dict]) -> str:
    out = ["# Validation", "",
           "Every target the verification tests check, with the value their run gives and the tolerance they",
           "assert. The tests read the tolerances from `docs/validation/results.toml`; this table is generated",
           "from that file (`python benchmarks/figures/validation_index.py`), so it shows what CI checks. The",
           "pages below hold the measurements behind each row, finer resolutions and the commands.", "",
           "| case | reference | metric | measured | tolerance | state | date | page |",
           "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        out.append(f"| `{r['case']}` | {r['reference']} | {r['metric']} | {r['measured']} | {_tol(r['tolerance'])} | "
                   f"{STATE[r['state']]} | {r['date']} | [{r['page'][:-3]}]({r['page']}) |")
    out += ["", "## Pages", ""]
    out += [f"- [{name[:-3]}]({name}): {what}" for name, what in PAGES.items()]
    out += ["", "Throughput (what each run costs) is in `benchmarks/RESULTS.md`.", ""]
    return "\n".join(out)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true", help="compare with docs/validation/index.md instead of writing")
    a = ap.parse_args()
    rows = tomllib.loads((DIR / "results.toml").read_text())["row"]
    text = render(rows)
    index = DIR / "index.md"
    if a.check:
        if not index.is_file() or index.read_text() != text:
            print(f"{index} is not what {Path(__file__).name} writes from results.toml: rerun it", file=sys.stderr)
            return 1
        return 0
    index.write_text(text)
    print(f"wrote {index} ({len(rows)} rows)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
