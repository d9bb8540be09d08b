"""OpenFOAM interFoam reference plugin."""
__version__ = "0.1.0"
