"""Numba weakly-compressible SPH plugin (DualSPHysics formulation)."""
__version__ = "0.1.0"
