"""Pressure sensors: a transducer's face on a wall, as quadrature points, and its sampling rate.

A point probe reads the pressure field at one point at each output. A real transducer reads the
force on its face (Buchner's and Kleefsman's are about 9 mm across) divided by the face's area,
and its acquisition reports one value per sampling interval. ``requests.pressure[i].sensor`` gives
both: ``diameter`` (a disc on the face in 3-D, a segment across the wall in 2-D) and ``rate`` [Hz].
Here the face is laid out as points with weights (fractions of the face's area, summing to 1);
the solver reads them as it reads its face probes, after every step, and :class:`SensorRecorder`
averages them in time over each interval. docs/sph.md, "Sensors", says which reading compares with
an experiment.

The points lie in the face's tangent plane at about ``dp / 4`` apart (the SPH field varies on the
smoothing length h >= dp, so dp/4 resolves it), at most ``MAX_POINTS_PER_SIDE`` along a diameter.
On a curved face (a cylinder, a profile) the tangent plane leaves the face by d^2 / 8R: the face
must stay within ``SAG_SHARE`` of the diameter of it, or the sensor is refused.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

MAX_POINTS_PER_SIDE = 16  # quadrature points along a diameter, at most
SAG_SHARE = 0.05  # how far (share of the diameter) a face point may lie off a curved face


@dataclass
class Sensors:
    names: list[str] = field(default_factory=list)
    probe: list[int] = field(default_factory=list)  # the point probe at each sensor's centre (index)
    diameter: np.ndarray = field(default_factory=lambda: np.zeros(0))
    rate: float | None = None  # Hz, one for all sensors
    points: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))  # (M, dim) on the face
    normals: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))  # (M, dim) into the fluid
    owner: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))  # (M,) sensor index
    weight: np.ndarray = field(default_factory=lambda: np.zeros(0))  # (M,) share of the sensor's area

    def __len__(self) -> int:
        return len(self.names)


def tangents(normal: np.ndarray) -> list[np.ndarray]:
    """Unit vectors spanning the plane normal to ``normal`` (one in 2-D, two in 3-D)."""
    n = normal / np.linalg.norm(normal)
    if n.size == 2:
        return [np.array([-n[1], n[0]])]
    a = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    e1 = np.cross(n, a)
    e1 /= np.linalg.norm(e1)
    return [e1, np.cross(n, e1)]


def face_layout(centre: np.ndarray, normal: np.ndarray, diameter: float, dp: float) -> tuple[np.ndarray, np.ndarray]:
    """Points (M, dim) and area shares (M,) of a sensor's face: a segment's midpoints in 2-D, equal-area
    rings of a disc in 3-D."""
    spacing = max(0.25 * dp, diameter / MAX_POINTS_PER_SIDE)
    ts = tangents(normal)
    if centre.size == 2:
        n = max(3, math.ceil(diameter / spacing))
        s = (np.arange(n) + 0.5) / n * diameter - 0.5 * diameter
        return centre[None] + s[:, None] * ts[0][None], np.full(n, 1.0 / n)
    R = 0.5 * diameter
    nr = max(1, math.ceil(R / spacing))
    pts, wts = [], []
    for j in range(nr):
        r0, r1 = j * R / nr, (j + 1) * R / nr
        rj = math.sqrt(0.5 * (r0 * r0 + r1 * r1))  # splits the ring's area in two
        nt = max(4, round(2.0 * math.pi * rj / spacing))
        th = (np.arange(nt) + 0.5 * (j % 2)) * 2.0 * math.pi / nt
        ring = centre[None] + rj * (np.cos(th)[:, None] * ts[0][None] + np.sin(th)[:, None] * ts[1][None])
        pts.append(ring)
        wts.append(np.full(nt, (r1 * r1 - r0 * r0) / (R * R) / nt))
    return np.concatenate(pts), np.concatenate(wts)


class SensorRecorder:
    """A sensor's reading in time: each sample is the mean of the face-averaged pressure over the
    sampling interval that ends at it (an integrating acquisition: a box filter of the interval's
    width, which keeps the acoustic ringing between steps from aliasing into the samples).

    The face average is read after every step (the SPH plugin: ``Measurements.sensors``); the
    step values are joined linearly and integrated exactly over each interval (T_k-1, T_k], T_k = k /
    rate, so a step that spans sample times is split at them. Sample 0 is the reading at the run's
    start. The impulse of the samples equals the impulse of the step values: the averaging moves no load
    in time by more than one interval.
    """

    def __init__(self, n: int, rate: float):
        self.n, self.period = int(n), 1.0 / float(rate)
        self.k = 0  # the next sample's index: it is read at k * period
        self.t_last = math.nan
        self.p_last = np.zeros(self.n)
        self.acc = np.zeros(self.n)  # integral of p from (k - 1) * period to t_last

    def add(self, t: float, p: np.ndarray) -> list[tuple[float, np.ndarray]]:
        """Take the face averages ``p`` (n,) at time ``t``; returns the samples completed, (time, values)."""
        p = np.asarray(p, float)
        out = []
        if math.isnan(self.t_last):
            out.append((float(t), p.copy()))
            self.k = int(math.floor(t / self.period + 1e-9)) + 1
            self.t_last, self.p_last = float(t), p.copy()
            return out
        t0, p0, t1 = self.t_last, self.p_last, float(t)
        span = t1 - t0
        ta, pa = t0, p0
        while span > 0 and self.k * self.period <= t1 + 1e-9 * self.period:
            tk = min(self.k * self.period, t1)
            pk = p0 + (p - p0) * ((tk - t0) / span)  # on the step's straight line
            self.acc += 0.5 * (pa + pk) * (tk - ta)
            out.append((self.k * self.period, self.acc / self.period))
            self.acc = np.zeros(self.n)
            ta, pa = tk, pk
            self.k += 1
        self.acc += 0.5 * (pa + p) * (t1 - ta)
        self.t_last, self.p_last = t1, p.copy()
        return out

    def state(self) -> np.ndarray:
        return np.concatenate([[self.k, self.t_last], self.p_last, self.acc])

    def restore(self, a: np.ndarray) -> None:
        a = np.asarray(a, float)
        self.k, self.t_last = int(a[0]), float(a[1])
        self.p_last, self.acc = a[2:2 + self.n].copy(), a[2 + self.n:2 + 2 * self.n].copy()
