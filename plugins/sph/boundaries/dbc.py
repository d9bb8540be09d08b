"""DBC (Crespo et al. 2007, DualSPHysics' classic boundary): boundary particles whose density
evolves by the continuity equation (``kernels/continuity.py``) and is kept >= rho0; the rate
kernel and the integrator do all of it, so this variant changes nothing of the defaults."""
from __future__ import annotations

from . import Boundary


class DBC(Boundary):
    name = "dbc"
    description = "density by continuity (DualSPHysics' classic DBC)"
