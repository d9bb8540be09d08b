"""Plain numpy references of the SPH kernels (brute force O(N^2)) and the small particle clouds the
kernel tests run them on."""
from __future__ import annotations

import numpy as np

from tsunamicase_sph.kernels import CellGrid, kernel_alpha, tait_B


def ref_kernel(kind, dim, h, r):
    a = kernel_alpha(kind, dim, h)
    q = np.asarray(r, float) / h
    if kind == "wendland":
        w = np.where(q < 2, a * (1 - q / 2) ** 4 * (2 * q + 1), 0.0)
        dw = np.where(q < 2, -5 * a * q * (1 - q / 2) ** 3 / h, 0.0)
    else:
        w = np.where(q < 1, a * (1 - 1.5 * q**2 + 0.75 * q**3),
                     np.where(q < 2, a * 0.25 * (2 - q) ** 3, 0.0))
        dw = np.where(q < 1, a * (-3 * q + 2.25 * q**2) / h,
                      np.where(q < 2, -0.75 * a * (2 - q) ** 2 / h, 0.0))
    return w, dw


def pair_geometry(pos, pax=None, period=None, h=None):
    d = pos[:, None, :] - pos[None, :, :]
    if pax is not None:
        d[..., pax] -= period * np.floor(d[..., pax] / period + 0.5)
    r2 = (d**2).sum(-1)
    return d, r2


def ref_rates(pos, vel, rho, press, mass, kind, *, dim, kk, h, rho0, c0, g, alpha, sps, nu, dp,
              diffusion, delta, gamma, xsph, pax=None, period=None, visc_bound=1.0, tensile=None, riemann=None):
    n = len(pos)
    d, r2 = pair_geometry(pos, pax, period)
    r = np.sqrt(r2)
    eye = np.eye(n, dtype=bool)
    inside = (r2 < (2 * h) ** 2) & ~eye
    fluid = kind == 0
    w, dw = ref_kernel(kk, dim, h, r)
    with np.errstate(divide="ignore", invalid="ignore"):
        f = np.where(inside, dw / np.where(r > 0, r, 1), 0.0)
    w = np.where(inside, w, 0.0)
    # continuity: every pair (boundary-boundary pairs count through their relative velocity);
    # forces and the rest: boundary a interacts with fluid b only
    f_all = f
    pair = inside & (fluid[:, None] | fluid[None, :])
    f = np.where(pair, f, 0.0)
    w = np.where(pair, w, 0.0)
    grad = f[..., None] * d                       # grad_a W_ab
    dv = vel[:, None, :] - vel[None, :, :]
    dot = (dv * d).sum(-1)
    eta2 = 0.01 * h * h
    mb = mass[None, :]
    drho = (mb * dot * f_all).sum(1)
    mu = np.where(inside, np.abs(h * dot / (r2 + eta2)), 0.0).max(1)
    pr = press / rho**2
    pab = pr[:, None] + pr[None, :]
    vf = np.where(fluid, 1.0, visc_bound)[None, :]  # the viscous terms' factor for a boundary b
    if tensile is not None:
        # Monaghan (2000): + (R_a + R_b) (W/W(dp))^4, R = eps |P|/rho^2 where P < 0
        R = tensile * np.maximum(-pr, 0.0)
        pab = pab + (R[:, None] + R[None, :]) * (w / ref_kernel(kk, dim, h, np.array(dp))[0]) ** 4
    if alpha is not None:
        rbar = 0.5 * (rho[:, None] + rho[None, :])
        pab = pab + vf * np.where(dot < 0, -alpha * c0 * h * dot / (r2 + eta2) / rbar, 0.0)
    if riemann is not None:  # Zhang, Hu & Adams (2017): 2 P* / (rho_a rho_b) in place of P_a/rho_a^2 + P_b/rho_b^2
        eta, hydrostatic = riemann
        with np.errstate(divide="ignore", invalid="ignore"):
            du = np.where(inside, -dot / np.where(r > 0, r, 1), 0.0)
        beta = np.minimum(np.maximum(eta * du, 0.0), c0)
        ra_rb = rho[:, None] + rho[None, :]
        pstar = 0.5 * (press[:, None] + press[None, :]) + 0.25 * beta * ra_rb * du
        pab = pab - (pr[:, None] + pr[None, :]) + 2 * pstar / (rho[:, None] * rho[None, :])
        dP = press[None, :] - press[:, None] - (rho0 * abs(g[-1]) * d[..., -1] if hydrostatic else 0.0)
        flux = rho[:, None] * (mass / rho)[None, :] * f_all * (dot - 2 * dP * r / (ra_rb * c0))
        drho = np.where(fluid, flux.sum(1), drho)
    acc = -(mb[..., None] * pab[..., None] * grad).sum(1)
    ff = fluid[:, None] & fluid[None, :]
    if sps:
        lam = vf * mb * 4 * nu * f * r2 / ((r2 + eta2) * (rho[:, None] + rho[None, :]))
        acc += (lam[..., None] * dv).sum(1)
        vol = mass / rho
        # velocity gradient gv[a, i, j] = sum_b V_b (v_b - v_a)_i dW/dx_j
        gv = np.einsum("b,abi,abj->aij", vol, -dv, grad * inside[..., None])
        gv[~fluid] = 0.0
        S = 0.5 * (gv + np.swapaxes(gv, 1, 2))
        ss = 2 * (S**2).sum((1, 2))                 # = prr
        smag = (0.12 * dp) ** 2
        blin = (2 / 3) * 0.0066 * dp**2
        nut = smag * np.sqrt(ss)
        div = np.trace(gv, axis1=1, axis2=2)
        iso = -((2 / 3) * nut * div + blin * ss)
        tau = (2 * nut[:, None, None] * S + iso[:, None, None] * np.eye(dim)) / rho[:, None, None]
        tau[~fluid] = 0.0
        tsum = tau[:, None] + tau[None, :]
        acc += np.einsum("ab,abij,abj->ai", mb * ff, tsum, grad)
    acc[~fluid] = 0.0
    acc[fluid] += g
    if diffusion is not None:
        vb = (mass / rho)[None, :]
        rdot = f * r2
        if diffusion == "molteni":
            term = 2 * delta * h * c0 * vb * (rho[:, None] - rho[None, :]) * rdot / (r2 + eta2)
        else:
            zab = d[..., -1]
            if diffusion == "fourtakas_pair":
                # the hydrostatic difference rho_b - rho_a at the pair's mean density (kernels/diffusion.py)
                rh = rho0 * abs(g[-1]) / c0 ** 2 * zab * (0.5 * (rho[:, None] + rho[None, :]) / rho0) ** (1 - gamma)
            else:
                B = tait_B(rho0, c0, gamma)
                rh = rho0 * ((1 + rho0 * abs(g[-1]) * zab / B) ** (1 / gamma) - 1)
            term = -2 * delta * h * c0 * vb * ((rho[None, :] - rho[:, None]) - rh) * rdot / (r2 + eta2)
        drho += np.where(ff, term, 0.0).sum(1)
    xs = None
    if xsph is not None:
        wf = np.where(ff, mb * w / (0.5 * (rho[:, None] + rho[None, :])), 0.0)
        xs = xsph * (wf[..., None] * (-dv)).sum(1)
        xs[~fluid] = 0.0
    return acc, drho, mu, xs


def random_cloud(dim, n=200, dp=0.01, pax=None, seed=0):
    """A jittered lattice block of particles with a boundary layer at the bottom."""
    rng = np.random.default_rng(seed)
    side = int(round(n ** (1 / dim)))
    axes = [np.arange(side) * dp for _ in range(dim)]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, dim)
    pos = grid + rng.uniform(-0.2, 0.2, grid.shape) * dp
    n = len(pos)
    kind = np.zeros(n, np.int8)
    kind[grid[:, -1] < 1.5 * dp] = 1
    vel = rng.normal(0, 0.3, (n, dim))
    vel[kind == 1] = rng.normal(0, 0.05, (int((kind == 1).sum()), dim))
    rho = 1000.0 * (1 + rng.uniform(-0.01, 0.01, n))
    mass = 1000.0 * dp**dim * (1 + rng.uniform(-0.05, 0.05, n))
    return pos, vel, rho, mass, kind, side * dp


def sorted_system(pos, h, lo, hi, pax=None, period=None, *arrays):
    grid = CellGrid(lo, hi, h, periodic_axis=pax, period=period)
    cl = grid.build(pos)
    out = [a[cl.perm] for a in (pos,) + arrays]
    return grid, cl, out


# ----------------------------------------------------------------------------- smoothing
