"""From a case's ``Response`` to an assembled FE model with its supports (the mesh, sections and
node sets come from :mod:`tsunamicase_fem.layout`)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .assembly import Model, build_model
from .bcs import fixed_mask, named_sets
from .layout import build_mesh, supports_of


@dataclass
class FEModel:
    model: Model
    node_sets: dict[str, np.ndarray]
    description: str


def build(resp, opts=None, base_dir: Path | None = None) -> FEModel:
    """Assemble the model of ``resp`` with the explicit rotary-inertia scaling of ``opts``."""
    drill = opts.drilling_stiffness if opts is not None else 1e-3
    rot = opts.rotary_inertia_scale if opts is not None else 1.0
    mesh, shell, beams, extra, desc = build_mesh(resp, base_dir)
    model = build_model(mesh, shell, beams, drill_alpha=drill, rot_scale=rot)
    sets = named_sets(mesh.nodes, extra)
    model.fixed = fixed_mask(model.ndof, mesh.nodes, supports_of(resp), sets)
    return FEModel(model, sets, desc)
