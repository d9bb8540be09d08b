"""Record the OpenFOAM output the parser tests read: run wallbed.yaml with interFoam and keep
tsunamicase.json and postProcessing/ (without the forces' moment.dat) under wallbed/. Run from the project root:
    .venv/bin/python tests/data/openfoam/record.py
"""
import shutil
import tempfile
from pathlib import Path

from tsunamicase.caseio import load_case
from tsunamicase.scene import resolve
from tsunamicase_openfoam import casewriter as cw
from tsunamicase_openfoam import sampling
from tsunamicase_openfoam.runner import run_solver, run_tool

HERE = Path(__file__).parent


def main():
    scene = resolve(load_case(HERE / "wallbed.yaml"))
    with tempfile.TemporaryDirectory() as tmp:
        case = Path(tmp) / "case"
        info, grid = cw.write_case(scene, case, {})
        cw.write_fields_for_mesh(case)
        info = sampling.write_functions(scene, case, {}, info, grid)
        run_tool(case, "setFields")
        out = run_solver(case, 1, t_end=scene.t_end)
        print(out.status, round(out.wall_time_s, 2), "s")
        dest = HERE / "wallbed"
        shutil.rmtree(dest, ignore_errors=True)
        dest.mkdir()
        shutil.copy(case / "tsunamicase.json", dest)
        shutil.copytree(case / "postProcessing", dest / "postProcessing", ignore=shutil.ignore_patterns("moment.dat"))
        (dest / "n_steps.txt").write_text(str(open(case / "log.interFoam").read().count("\nTime = ")) + "\n")


if __name__ == "__main__":
    main()
