"""Numba explicit finite-element plugin (shells and beams) for structural response."""
__version__ = "0.1.0"
