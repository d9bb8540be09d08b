"""Waves at an inlet for interFoam (ESI v1912): the wave model for a case's wave maker.

OpenFOAM v1912 generates waves with the boundary conditions ``waveVelocity`` (U) and
``waveAlpha`` (alpha.water) on an inlet patch, driven by ``constant/waveProperties``
(``libwaveModels``, IH-Cantabria's implementation: Higuera, Lara & Losada 2013).
The SPH plugin moves a piston paddle instead; the OpenFOAM domain starts at the
paddle's rest position x0 and its ``inlet`` patch imposes there the wave the paddle
is meant to make, with the model's own active absorption (``activeAbsorption``: the
inlet velocity is corrected by (eta_target - eta_measured) sqrt(g/h), so waves
reflected by the structure leave through the inlet instead of being re-reflected).

* ``wave.regular_piston`` -> a regular wave of the case's H, T at depth h (the
  paddle's target wave). The model follows the wave's nonlinearity
  (:func:`choose_regular_model`): second-order Stokes (``StokesII``) while the Ursell
  number U = H L^2 / h^3 is below 8 pi^2 / 3 (~26: beyond it the second harmonic
  makes a secondary crest in the trough) and the wave is far from breaking; otherwise
  ``streamFunction`` with the coefficients of Fenton's Fourier approximation
  (Rienecker & Fenton 1981; Fenton 1988), solved by
  :func:`streamfunction.stream_function`,
  which is accurate from deep to shallow water up to the highest wave; its ``uMean``
  is shifted so that the inlet's mean volume flux, as v1912 evaluates it, is zero
  (:func:`inlet_mean_flux`). A wave higher than the highest steady wave of its period
  and depth gets the highest one Fenton's method reaches (a warning). v1912's
  ``cnoidal`` is not chosen: its velocity carries a mean current that drains the
  domain. ``solver.openfoam.wave_model`` forces a model.
* ``wave.solitary_piston`` -> v1912's solitary models (``Boussinesq``, ``Grimshaw``,
  ``McCowan``) are broken in this build (their base class reads ``waveAngle`` before
  setting it), so the inlet imposes the SPH paddle's own forcing instead: its velocity
  U(t) (Goring's depth-averaged velocity of the target wave) over the wet faces and the
  level h U / (c - U), through ``timeVaryingMappedFixedValue``
  (:func:`solitary_inlet_series`).

Every dictionary is Python data for :mod:`foamdict`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from tsunamicase.dispersion import dispersion_k

from .streamfunction import StreamFunctionWave, breaking_height, stream_function

REGULAR_MODELS = ("StokesI", "StokesII", "StokesV", "cnoidal", "streamFunction")
GORING_INLET = "goringInlet"  # our solitary inlet (timeVaryingMappedFixedValue), not a v1912 wave model
SOLITARY_MODELS = ("Boussinesq", "Grimshaw", "McCowan")
URSELL_STOKES_II = 8.0 * math.pi ** 2 / 3.0  # ~26.3: no secondary crest below it
STOKES_MAX_H_FRACTION = 0.5  # StokesII only up to half the breaking height


def ursell(height: float, period: float, depth: float, g: float = 9.81) -> float:
    """U = H L^2 / h^3 with the linear wavelength L."""
    L = 2 * math.pi / dispersion_k(period, depth, g)
    return height * L ** 2 / depth ** 3


def choose_regular_model(height: float, period: float, depth: float, g: float = 9.81):
    """(v1912 wave model, why, the stream-function solution or None) for a regular wave H, T in depth h.

    1. ``StokesII`` while U = H L^2 / h^3 < 8 pi^2 / 3 and H < H_break / 2;
    2. else ``streamFunction`` (Fenton's Fourier method, :func:`stream_function`);
    3. when no steady wave of that height exists (higher than the highest wave of that
       period and depth: Fenton's method finds none), ``streamFunction`` of the highest
       steady wave it reaches. Not v1912's ``cnoidal``, the one model that accepts any
       height: its velocity carries a mean current -c (eta^2 + etaMS^2) / h^2 (etaMS is
       the mean square of eta, squared again) that drains the domain (-6.5 m2/s for
       H 4.5 m, T 7 s, h 6.5 m; docs/openfoam.md).
    """
    U = ursell(height, period, depth, g)
    hb = breaking_height(period, depth, g)
    if U < URSELL_STOKES_II and height < STOKES_MAX_H_FRACTION * hb:
        return "StokesII", (f"Ursell number {U:.3g} < 8 pi^2/3 = {URSELL_STOKES_II:.3g} and H = {height:.3g} m "
                            f"< {STOKES_MAX_H_FRACTION:g} H_break ({hb:.3g} m): second-order Stokes"), None
    sf = stream_function(height, period, depth, g, cap=True)
    if sf.info["capped_from"] is not None:
        return "streamFunction", (f"Ursell number {U:.3g}; H = {height:.4g} m is higher than the highest steady wave "
                                  f"of T = {period:.4g} s in h = {depth:.4g} m (Fenton's Fourier method reaches "
                                  f"H = {sf.height:.4g} m with {sf.n} terms; Williams 1981): the inlet makes that "
                                  "highest steady wave (stream function)"), sf
    return "streamFunction", (f"Ursell number {U:.3g}, H / H_break = {height / hb:.2f} (H_break {hb:.3g} m): "
                              f"beyond second-order Stokes; Fenton's Fourier (stream-function) solution, "
                              f"{sf.n} terms"), sf


def inlet_mean_flux(sf: "StreamFunctionWave", n_phase: int = 360, n_z: int = 200) -> float:
    """Mean volume flux per width [m2 s-1] into the domain over a period, as v1912 evaluates the
    streamFunction velocity at the inlet: faces above the still level take the velocity at the
    still level (``waveModel::setPaddlePropeties``), which cuts the crest's flux."""
    th = np.linspace(0.0, 2 * math.pi, n_phase, endpoint=False)
    q = np.empty(n_phase)
    for i, t in enumerate(th):
        z = np.linspace(0.0, sf.depth + float(sf.eta(t)), n_z)
        u, _ = sf.velocity(np.full(n_z, t), np.minimum(z, sf.depth))
        q[i] = np.trapezoid(u, z)
    return float(q.mean())


# ------------------------------------------------------------------ waveProperties
@dataclass
class InletWave:
    """What the inlet patch gets: the waveProperties entry and a description of the choice."""

    model: str
    reason: str
    entry: dict  # the patch's dictionary in constant/waveProperties
    target_height: float
    depth: float
    period: float | None
    info: dict = field(default_factory=dict)


def inlet_wave(wave, g: float, x0: float, options: dict, alpha: str = "alpha.water") -> InletWave:
    """The ``waveProperties`` entry of the inlet patch for a case's ``wave`` block.

    Raises ValueError (with the YAML key first: ``key: message``) for what cannot be written.
    """
    kind, w = wave.kind, wave.spec
    forced = options.get("wave_model") or "auto"
    absorb = bool(options.get("wave_absorption", True))
    base = {"alpha": alpha, "waveModel": None, "nPaddle": 1, "waveHeight": float(w.height), "waveAngle": 0.0}
    if kind == "regular_piston":
        H, T, h = float(w.height), float(w.period), float(w.depth)
        sf = None
        if forced == "auto":
            model, reason, sf = choose_regular_model(H, T, h, g)
        elif forced in REGULAR_MODELS:
            model, reason = forced, "forced by solver.openfoam.wave_model"
        else:
            raise ValueError(f"solver.openfoam.wave_model: {forced!r} is not a regular-wave model of v1912 "
                             f"({', '.join(REGULAR_MODELS)}, or auto)")
        k = dispersion_k(T, h, g)
        entry = dict(base, waveModel=model, rampTime=float(w.ramp * T), activeAbsorption=absorb, wavePeriod=T)
        info = {"ursell": ursell(H, T, h, g), "break_height": breaking_height(T, h, g),
                "linear_wavelength": 2 * math.pi / k}
        kk = k
        if model == "streamFunction":
            sf = sf or stream_function(H, T, h, g, cap=True)
            kk = sf.k
            # zero mean flux through the inlet as v1912 evaluates it (a closed flume keeps its water): the
            # uniform part c - uMean of the velocity makes up for the crest flux cut at the still level
            q = inlet_mean_flux(sf)
            entry.update(waveHeight=float(sf.height), uMean=float(sf.ubar + q / h), waveLength=float(sf.wavelength),
                         Bjs=[float(b) for b in sf.B], Ejs=[float(e) for e in sf.E])
            info.update(inlet_flux_uncorrected=q, uMean_theory=float(sf.ubar))
            if sf.info["capped_from"] is not None:
                H = float(sf.height)
                if forced != "auto":
                    reason += (f"; H = {sf.info['capped_from']:.4g} m is higher than the highest steady wave: the "
                               f"inlet makes the highest one found, H = {H:.4g} m")
            info.update(stream_function_terms=sf.n, wavelength=sf.wavelength, celerity=sf.celerity,
                        crest=float(sf.eta(0.0)), trough=float(sf.eta(math.pi)),
                        **{f"sf_{a}": b for a, b in sf.info.items()})
        if model != "cnoidal":
            # crest at x0 when the piston velocity peaks (t = 0 mod T): theta = k x - omega t + phase = -omega t
            # at x = x0 (the piston's progressive wave is in phase with its velocity). v1912's cnoidal has no phase.
            entry["wavePhase"] = float(math.remainder(-kk * x0, 2 * math.pi)) + 0.0  # + 0.0: no "-0"
        if w.start > 0:
            raise ValueError(f"wave.{kind}.start: the v1912 inlet ramps its wave up from t = 0; a delayed start "
                             f"({w.start} s) is not written for OpenFOAM")
        return InletWave(model, reason, entry, H, h, T, info)
    if kind == "solitary_piston":
        # v1912's solitary models (Boussinesq, Grimshaw, McCowan) cannot be used in this build: the
        # solitaryWaveModel constructor computes its x0 from waveAngle before reading it (undefined
        # behaviour): Boussinesq and McCowan stop with SIGSEGV / SIGFPE (the v1912 tutorial
        # waves/solitary too), Grimshaw runs with x0 = 4.7e-310. The inlet instead imposes the SPH
        # paddle's own forcing at x0 through timeVaryingMappedFixedValue: :func:`solitary_inlet_series`.
        if forced != "auto":
            raise ValueError(f"solver.openfoam.wave_model: {forced!r}: v1912's solitary wave models are broken in "
                             "this build (docs/openfoam.md, Waves); leave it auto")
        H, h = float(w.height), float(w.depth)
        c = math.sqrt(g * (H + h))
        reason = ("solitary wave: the Goring paddle's velocity U(t) over the depth and the level h U / (c - U) at x0 "
                  "(timeVaryingMappedFixedValue; v1912's solitary models are broken in this build)")
        return InletWave(GORING_INLET, reason, {}, H, h, None, {"celerity": c})
    raise ValueError(f"wave.{kind}: not written for OpenFOAM (the v1912 inlet makes regular_piston and "
                     "solitary_piston waves only)")


def solitary_inlet_series(motion, height: float, depth: float, g: float, t_end: float, dt: float):
    """(times, U, eta) at the inlet for a Goring solitary wave: the paddle's velocity U(t) (the
    depth-averaged velocity of the target wave, Goring 1978: U = c eta / (h + eta)) and the level
    that goes with it, eta = h U / (c - U), c = sqrt(g (h + H)). Sampled every ``dt`` while the
    paddle moves, then one still entry beyond ``t_end`` (the mapped boundary condition
    interpolates linearly in time)."""
    c = math.sqrt(g * (height + depth))
    t_move = float(motion.t[-1])
    n = int(math.ceil(min(t_move, t_end) / dt))
    t = np.linspace(0.0, n * dt, n + 1)
    U = np.interp(t, motion.t, motion.u, right=0.0)
    U = np.clip(U, 0.0, 0.9 * c)
    eta = depth * U / (c - U)
    t = np.append(t, max(t_end, t[-1]) + 1.0)
    return t, np.append(U, 0.0), np.append(eta, 0.0)


def wave_properties(patch: str, inlet: InletWave, depth_ref: float) -> dict:
    """The body of constant/waveProperties: one entry for the inlet patch."""
    entry = dict(inlet.entry)
    entry["waterDepthRef"] = float(depth_ref)
    return {patch: entry}
