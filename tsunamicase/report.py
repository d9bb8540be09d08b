"""``tsunamicase report RUN``: one Markdown (and HTML) page of a run: what ran and where, the plan,
the summary, the comparison with the records the case names, and the figures.

It reads only the run directory (plan.json, the result files and figures/); a comparison with the
case's ``references:`` is drawn into figures/ as ``compare`` does.
"""

from __future__ import annotations

import html
import json
from pathlib import Path

from .compare import case_references, compare, table_markdown, write_outputs
from .results import RunDir, read_dataset
from .summary import summarize

META = (("run_date", "date (UTC)"), ("run_host", "host"), ("run_platform", "platform"),
        ("run_command", "command"), ("run_git_commit", "tsunamicase commit"),
        ("version_tsunamicase", "tsunamicase"), ("version_python", "Python"), ("version_numpy", "numpy"),
        ("version_numba", "numba"), ("version_xarray", "xarray"))


def _plan_lines(plan: dict) -> list[str]:
    out = ["| effect | provider | because |", "|---|---|---|"]
    out += [f"| `{e['effect']}` | {e['provider']} | {e['reason']} |" for e in plan.get("effects", [])]
    out += ["", "Steps: " + " → ".join(s["plugin"] for s in plan.get("steps", []))]
    out += [f"- note: {n}" for n in plan.get("notes", [])]
    return out


def build(run_dir: Path) -> tuple[str, list[Path]]:
    """The report's Markdown text and the figures it shows (paths inside the run directory)."""
    rd = RunDir(Path(run_dir))
    datasets = {name: read_dataset(p) for name, p in rd.results().items()}
    if not datasets:
        raise FileNotFoundError(f"{rd.root} holds no result file (<plugin>.nc): is it a run directory?")
    first = next(iter(datasets.values())).attrs
    lines = [f"# {first.get('case_name', rd.root.name)}: run report", ""]
    desc = ""
    try:
        import yaml

        desc = (yaml.safe_load(first.get("case_yaml", "")) or {}).get("description", "")
    except Exception:  # a report is still worth writing without the description
        pass
    if desc:
        lines += [desc, ""]
    lines += ["| | |", "|---|---|"]
    lines += [f"| {label} | {first[k]} |" for k, label in META if first.get(k)]
    lines += [f"| case sha256 | `{first.get('case_sha256', '')[:16]}` |", ""]
    if rd.plan_json.is_file():
        lines += ["## Plan", ""] + _plan_lines(json.loads(rd.plan_json.read_text())) + [""]
    statuses = {n: ds.attrs.get("status", "?") for n, ds in datasets.items()}
    lines += ["## Summary", "", "```"] + summarize(datasets, statuses)[1:] + ["```", ""]
    figs = []
    refs = case_references(rd.root)
    if refs:
        cmp = compare([rd.root], refs)
        table = [ln for ln in table_markdown(cmp).splitlines() if not ln.startswith("# ")]  # its own title
        lines += ["## Comparison with the case's references", ""] + table + [""]
        figs += [p for p in write_outputs(cmp, rd.root, figures=True) if p.suffix == ".png"]
    figs = sorted(set(figs) | set(rd.figures.glob("*.png"))) if rd.figures.is_dir() else figs
    if figs:
        lines += ["## Figures", ""]
        lines += [f"![{p.stem}]({p.relative_to(rd.root).as_posix()})" for p in figs]
        lines += [""]
    return "\n".join(lines), figs


def to_html(md: str, title: str) -> str:
    """A self-contained HTML page of the report's Markdown (tables, code blocks, images, headings)."""
    body, in_code, table = [], False, []

    def flush_table():
        if table:
            rows = [r.strip().strip("|").split("|") for r in table if not set(r.strip()) <= set("|-: ")]
            body.append("<table>" + "".join("<tr>" + "".join(f"<td>{html.escape(c.strip())}</td>" for c in r)
                                            + "</tr>" for r in rows) + "</table>")
            table.clear()

    for line in md.splitlines():
        if line.startswith("```"):
            flush_table()
            body.append("</pre>" if in_code else "<pre>")
            in_code = not in_code
        elif in_code:
            body.append(html.escape(line))
        elif line.startswith("|"):
            table.append(line)
        else:
            flush_table()
            if line.startswith("#"):
                n = len(line) - len(line.lstrip("#"))
                body.append(f"<h{n}>{html.escape(line[n:].strip())}</h{n}>")
            elif line.startswith("![") and "](" in line:
                alt, src = line[2:].split("](", 1)
                body.append(f'<p><img src="{html.escape(src.rstrip(")"))}" alt="{html.escape(alt)}" '
                            'style="max-width:100%"></p>')
            elif line.strip():
                body.append(f"<p>{html.escape(line)}</p>")
    flush_table()
    style = ("body{font-family:sans-serif;max-width:60em;margin:auto}table{border-collapse:collapse}"
             "td{border:1px solid #ccc;padding:2px 6px}pre{background:#f6f6f6;padding:6px}")
    return (f"<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{html.escape(title)}</title>"
            f"<style>{style}</style></head><body>\n" + "\n".join(body) + "\n</body></html>\n")


def write_report(run_dir: Path) -> tuple[Path, Path]:
    md, _ = build(run_dir)
    rd = RunDir(Path(run_dir))
    md_path, html_path = rd.root / "report.md", rd.root / "report.html"
    rd.write_text(md_path, md)
    rd.write_text(html_path, to_html(md, md.splitlines()[0].lstrip("# ")))
    return md_path, html_path
