"""Fuzz the case reader: seeded mutations of the shipped cases through ``validate`` and, where it
accepts them, the first SPH step.

    python benchmarks/fuzz_cases.py --n 1000 --seed 0 [--first-step] [--max-memory 1.5e9]

Each mutation takes one shipped case and changes one or two key paths: drops a key, puts a value of
another type there (null, a boolean, a string, a list, a mapping), sets a number to 0, a negative,
a huge or a tiny value, or scales it by 1e-6 to 1e6. ``validate`` runs in-process through the CLI.
What is counted: tracebacks (an exception other than the CLI's exit), validate calls past 60 s,
refusals that name no key, and, with ``--first-step``, accepted cases whose first SPH step fails
(a case whose estimated memory exceeds ``--max-memory`` is counted as too large to step here, not
run; validate's own estimate is what decides); a case without an SPH step (the FE cases) is run
whole.
Exit 1 when any traceback, slow validate or failed first step is found. Results: docs/robustness.md.
"""

from __future__ import annotations

import argparse
import copy
import random
import signal
import sys
import tempfile
import time
import traceback
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
CASES = sorted((ROOT / "cases").glob("*.yaml"))
VALUES = [None, True, False, "", "x", [], {}, [1.0], {"a": 1}, 0, -1, 1e300, -1e300, 1e-300, 3, 0.5]


def paths(node, prefix=()):
    """Every key path of a YAML tree (mapping keys and list indices)."""
    out = []
    if isinstance(node, dict):
        for k, v in node.items():
            out.append(prefix + (k,))
            out += paths(v, prefix + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            out.append(prefix + (i,))
            out += paths(v, prefix + (i,))
    return out


def mutate(raw, rng: random.Random):
    raw = copy.deepcopy(raw)
    what = []
    for _ in range(rng.choice([1, 1, 2])):
        ps = paths(raw)
        if not ps:
            break
        p = rng.choice(ps)
        parent = raw
        for k in p[:-1]:
            parent = parent[k]
        last = p[-1]
        cur = parent[last]
        op = rng.choice(["drop", "retype", "scale", "scale", "zero", "extreme"])
        if op == "drop":
            del parent[last]
        elif op == "retype":
            parent[last] = copy.deepcopy(rng.choice(VALUES))
        elif isinstance(cur, (int, float)) and not isinstance(cur, bool):
            if op == "scale":
                parent[last] = cur * 10 ** rng.uniform(-6, 6)
            elif op == "zero":
                parent[last] = 0 if rng.random() < 0.5 else -abs(cur or 1)
            else:
                parent[last] = rng.choice([1e300, -1e300, 1e-300, 1e9])
        else:
            parent[last] = copy.deepcopy(rng.choice(VALUES))
        what.append(f"{op} {'.'.join(map(str, p))}")
    return raw, "; ".join(what)


class Slow(Exception):
    pass


def _alarm(signum, frame):
    raise Slow()


def first_step(path: Path, max_memory: float) -> str:
    """'ok' (the first SPH step), 'too large', 'ok other' (a plan without SPH, run whole) or the failure."""
    import numpy as np

    from tsunamicase.caseio import load_case
    from tsunamicase.plugin_api import RunContext
    from tsunamicase.registry import discover
    from tsunamicase.runner import check_run

    loaded = load_case(path)
    scene, plan, _ = check_run(loaded)
    step = plan.step("sph")
    if step is None:  # an FE-only case (modes, a pulse): its whole plan is seconds, run it
        from tsunamicase.runner import run_case

        with tempfile.TemporaryDirectory() as tmp:
            out = run_case(loaded, Path(tmp) / "run", quiet=True, progress=False)
        return "ok other" if out.exit_code == 0 else f"other plugin: {out.statuses} {out.messages}"
    est = discover()["sph"].estimate_run(scene, frozenset(step.effects), loaded.spec.solver.sph.model_dump())
    if float(est["memory_bytes"]) > max_memory or est["wall_s"] > 1e6:
        return "too large"
    from tsunamicase_sph.driver import SPHRun

    with tempfile.TemporaryDirectory() as tmp:
        ctx = RunContext(out_dir=Path(tmp), options=loaded.spec.solver.sph.model_dump())
        run = SPHRun(scene, frozenset(step.effects), ctx.options, ctx)
        run.integrator.step(run.state)
        st = run.state
        if not (np.isfinite(st.pos).all() and np.isfinite(st.rho).all()):
            return "non-finite after the first step"
    return "ok"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=1000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--first-step", action="store_true", help="run the first SPH step of each accepted case")
    ap.add_argument("--max-memory", type=float, default=1.5e9, help="step only cases estimated under this [B]")
    ap.add_argument("--timeout", type=float, default=60.0)
    ap.add_argument("--start", type=int, default=0, help="replay: make the first mutations but skip them")
    ap.add_argument("--verbose", action="store_true", help="name each mutation before it runs")
    a = ap.parse_args(argv)

    from typer.testing import CliRunner

    from tsunamicase.cli import app

    runner = CliRunner()
    rng = random.Random(a.seed)
    bases = {p.name: yaml.safe_load(p.read_text()) for p in CASES}
    counts = {"accepted": 0, "refused": 0, "traceback": 0, "slow": 0, "unnamed": 0, "step ok": 0,
              "step too large": 0, "step failed": 0, "fe run ok": 0}
    worst, worst_what, bad = 0.0, "", []
    signal.signal(signal.SIGALRM, _alarm)
    with tempfile.TemporaryDirectory() as tmp:
        (Path(tmp) / "data").symlink_to(ROOT / "data")
        for i in range(a.n):
            name = rng.choice(sorted(bases))
            raw, what = mutate(bases[name], rng)
            if i < a.start:
                continue
            if a.verbose:
                print(f"#{i} {name} [{what}]", file=sys.stderr, flush=True)
            p = Path(tmp) / "cases" / name  # beside a copy of data/ so relative paths resolve as shipped
            p.parent.mkdir(exist_ok=True)
            p.write_text(yaml.safe_dump(raw, sort_keys=False))
            t0 = time.perf_counter()
            signal.setitimer(signal.ITIMER_REAL, a.timeout)
            try:
                res = runner.invoke(app, ["validate", str(p)])
            except Slow:
                counts["slow"] += 1
                bad.append((i, name, what, "validate past the timeout"))
                continue
            finally:
                signal.setitimer(signal.ITIMER_REAL, 0)
            if time.perf_counter() - t0 > worst:
                worst, worst_what = time.perf_counter() - t0, f"{name} [{what}]"
            exc = res.exception
            if exc is not None and not isinstance(exc, SystemExit):
                counts["traceback"] += 1
                bad.append((i, name, what, "".join(traceback.format_exception(exc))[-600:]))
                continue
            if res.exit_code == 0:
                counts["accepted"] += 1
                if a.first_step:
                    try:
                        r = first_step(p, a.max_memory)
                    except Exception as e:  # the point of the fuzz: any failure is reported
                        r = f"failed: {type(e).__name__}: {e}"
                    key = {"ok": "step ok", "too large": "step too large", "ok other": "fe run ok"}.get(
                        r, "step failed")
                    counts[key] += 1
                    if key == "step failed":
                        bad.append((i, name, what, r))
            else:
                counts["refused"] += 1
                first = (res.output.strip().splitlines() or [""])[0]
                if ":" not in first:
                    counts["unnamed"] += 1
                    bad.append((i, name, what, f"refusal names no key: {first}"))
            if (i + 1) % 100 == 0:
                print(f"{i + 1}/{a.n}: {counts}", file=sys.stderr, flush=True)
    print(f"mutations: {a.n} (seed {a.seed}); slowest validate {worst:.2f} s: {worst_what}")
    for k, v in counts.items():
        print(f"  {k:<15} {v}")
    for i, name, what, why in bad[:40]:
        print(f"- #{i} {name} [{what}]: {why}")
    return 1 if counts["traceback"] or counts["slow"] or counts["step failed"] else 0


if __name__ == "__main__":
    sys.exit(main())
