"""What a written OpenFOAM case holds for the runner and the parser (``tsunamicase.json`` beside it)."""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path


@dataclass
class CaseInfo:
    """What the runner and the parser need to know about a written case."""

    dim: int
    thickness: float | None
    h: float
    mesh_kind: str
    t_end: float
    output_interval: float
    rho_water: float
    rho_air: float
    g: float
    probes: list[dict] = field(default_factory=list)  # per scene probe: name, samples [(fo, col, w)], z
    gauges: list[dict] = field(default_factory=list)  # per gauge: name, col, z_loc, still_level
    surfaces: list[dict] = field(default_factory=list)  # per surface label: how its force is formed
    sensors: list[dict] = field(default_factory=list)  # per scene sensor: name, samples [(fo, col, w)] over its face
    sensor_rate: float | None = None  # Hz
    front: dict | None = None  # surge-front sampling: axis, along (per column), start
    n_cells: int = 0
    wave: dict | None = None  # the inlet wave: patch, x, kind, model (and why), height, period, depth

    def save(self, case_dir: Path) -> None:
        (Path(case_dir) / "tsunamicase.json").write_text(json.dumps(asdict(self), indent=1))

    @classmethod
    def load(cls, case_dir: Path) -> "CaseInfo":
        return cls(**json.loads((Path(case_dir) / "tsunamicase.json").read_text()))
