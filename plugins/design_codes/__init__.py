"""The design-codes plugin: semi-empirical tsunami load formulas evaluated from the simulated bore.

``formulas`` is the public API of the formulas (``CODES``, ``evaluate``, ``BoreProperties``,
``extract_bore``); ``plugin`` the runner-facing plugin; ``options`` the case's request.
"""
__version__ = "0.1.0"
