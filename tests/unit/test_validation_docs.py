"""docs/validation/: the index's table is what results.toml gives, every row names a test that exists
and reads its tolerance there, and every page the index links is there."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

from tests.helpers.targets import rows

ROOT = Path(__file__).resolve().parents[2]


def test_the_index_is_generated_from_results():
    res = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "figures" / "validation_index.py"), "--check"],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr


def test_every_row_names_a_test_that_reads_it():
    for rid, row in rows().items():
        path, _, name = row["test"].partition("::")
        source = (ROOT / path).read_text()
        assert re.search(rf"^def {re.escape(name.split('[')[0])}\(", source, re.M), (rid, row["test"])
        assert f'"{rid}"' in source, f"{path} does not read the target {rid}"
        assert (ROOT / "docs" / "validation" / row["page"]).is_file(), (rid, row["page"])
        assert row["state"] in ("pass", "xfail", "beyond_ci", "open"), rid


def test_the_pages_links_resolve():
    index = (ROOT / "docs" / "validation" / "index.md").read_text()
    for target in re.findall(r"\]\(([\w.]+\.md)\)", index):
        assert (ROOT / "docs" / "validation" / target).is_file(), target
