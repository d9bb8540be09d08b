"""Linear wave theory's dispersion relation, shared by the paddle theory, the wave checks and the
OpenFOAM inlet."""

from __future__ import annotations

import math


def dispersion_k(period: float, depth: float, g: float = 9.81) -> float:
    """Wavenumber k [rad m-1] of linear waves: omega^2 = g k tanh(k h), by Newton iteration to
    round-off (the OpenFOAM plugin's stream-function solution starts from it)."""
    w2 = (2 * math.pi / period) ** 2
    k = w2 / g / math.sqrt(math.tanh(w2 * depth / g))  # Eckart's approximation as a start
    for _ in range(60):
        th = math.tanh(k * depth)
        e = math.exp(-2.0 * k * depth)
        f = g * k * th - w2
        df = g * th + g * k * depth * 4.0 * e / (1.0 + e) ** 2  # sech^2, no overflow in deep water
        dk = f / df
        k -= dk
        if abs(dk) < 1e-15 * k:
            break
    return float(k)
