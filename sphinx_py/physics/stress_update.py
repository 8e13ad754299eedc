"""Per-particle solid mechanics: the Jaumann stress rate (seed eq. 12), the von Mises limit
(eqs. 15-17) as a radial return with its plastic strain and plastic work, and the leapfrog
updates of the deviatoric stress.  Component layout as in physics/solid/layout.py.

Eq. 12:  dS/dt = 2 G (eps_dot - tr(eps_dot)/3 I) + S R^T + R S   (R antisymmetric: = R S - S R)
with eps_dot and R the symmetric and antisymmetric parts of the SPH velocity gradient (eqs. 11,
14), plus in r-z geometry the hoop strain rate eps_tt = v_r / r.

Eqs. 15-17:  J = S:S/2, f = min(sqrt(Y^2 / (3 J)), 1), S <- f S.  The plastic part of the step is
(Wilkins 1964, radial return)  d eps_p = (sqrt(3 J) - Y) / (3 G)  (the equivalent plastic strain
increment), and the plastic work per unit mass  d w_p = Y d eps_p / rho.  The energy equation
(eq. 10) already holds all of the stress work, plastic dissipation included; w_p is kept so that
the temperature can leave the stored (1 - chi) part of it out (physics/strength/set.py).
"""
from __future__ import annotations

import math

import numba as nb
import numpy as np

from .axisymmetric import hoop_strain_rate
from .solid import AXISYMMETRIC


@nb.njit(cache=True, inline="always")
def _full_deviator(S, i, ndim, out):
    """3x3 deviator of particle i from its stored components."""
    for k in range(3):
        for l in range(3):
            out[k, l] = 0.0
    if ndim == 1:
        out[0, 0] = S[i, 0]
        out[1, 1] = -0.5 * S[i, 0]
        out[2, 2] = -0.5 * S[i, 0]
    elif ndim == 2:
        out[0, 0] = S[i, 0]
        out[1, 1] = S[i, 1]
        out[2, 2] = -(S[i, 0] + S[i, 1])
        out[0, 1] = out[1, 0] = S[i, 2]
    else:
        out[0, 0] = S[i, 0]
        out[1, 1] = S[i, 1]
        out[2, 2] = -(S[i, 0] + S[i, 1])
        out[0, 1] = out[1, 0] = S[i, 2]
        out[0, 2] = out[2, 0] = S[i, 3]
        out[1, 2] = out[2, 1] = S[i, 4]


@nb.njit(cache=True, inline="always")
def second_invariant(S, i, ndim):
    """J = S:S / 2 of particle i (eq. 16), derived components included."""
    if ndim == 1:
        return 0.75 * S[i, 0] * S[i, 0]
    s00, s11 = S[i, 0], S[i, 1]
    s22 = -(s00 + s11)
    off = S[i, 2] * S[i, 2]
    if ndim == 3:
        off += S[i, 3] * S[i, 3] + S[i, 4] * S[i, 4]
    return 0.5 * (s00 * s00 + s11 * s11 + s22 * s22) + off


@nb.njit(cache=True)
def jaumann_rate(S, grad_v, x, v, h, G, geometry, n_owned, dS, eps_rate):
    """dS/dt of eq. 12 for the owned particles, and the von Mises equivalent strain rate
    sqrt(2/3 e:e) of the deviatoric strain rate e (used by rate-dependent models)."""
    ndim = x.shape[1]
    L = np.zeros((3, 3))
    Sf = np.zeros((3, 3))
    out = np.zeros((3, 3))
    for i in range(n_owned):
        for k in range(3):
            for l in range(3):
                L[k, l] = 0.0
        for k in range(ndim):
            for l in range(ndim):
                L[k, l] = grad_v[i, k, l]
        if geometry == AXISYMMETRIC:
            # hoop strain rate v_r / r, blended into dv_r/dr within h of the axis (the same
            # eps_tt as the density and energy rates: physics/axisymmetric.py)
            L[2, 2] = hoop_strain_rate(x[i, 0], h[i], v[i, 0], L[0, 0])
        trace = L[0, 0] + L[1, 1] + L[2, 2]
        _full_deviator(S, i, ndim, Sf)
        two_g = 2.0 * G[i]
        e2 = 0.0
        for k in range(3):
            for l in range(3):
                e = 0.5 * (L[k, l] + L[l, k])
                if k == l:
                    e -= trace / 3.0
                e2 += e * e
                rot = 0.0
                for c in range(3):
                    # (R S - S R)_kl with R = (L - L^T)/2
                    rot += 0.5 * (L[k, c] - L[c, k]) * Sf[c, l] - Sf[k, c] * 0.5 * (L[c, l] - L[l, c])
                out[k, l] = two_g * e + rot
        eps_rate[i] = math.sqrt(2.0 / 3.0 * e2)
        dS[i, 0] = out[0, 0]
        if ndim >= 2:
            dS[i, 1] = out[1, 1]
            dS[i, 2] = out[0, 1]
        if ndim == 3:
            dS[i, 3] = out[0, 2]
            dS[i, 4] = out[1, 2]


@nb.njit(cache=True)
def von_mises_limit(S, G, Y, rho, n_owned, account, eps_p, w_p):
    """Eqs. 15-17 on the owned particles.  With `account`, the step's plastic strain and
    specific plastic work are added to eps_p and w_p (once per step, at its end)."""
    ndim = 1 if S.shape[1] == 1 else (2 if S.shape[1] == 3 else 3)
    ncomp = S.shape[1]
    for i in range(n_owned):
        J = second_invariant(S, i, ndim)
        y = max(Y[i], 0.0)
        if 3.0 * J <= y * y:
            continue
        equivalent = math.sqrt(3.0 * J)
        f = y / equivalent
        for c in range(ncomp):
            S[i, c] *= f
        if account and G[i] > 0.0:
            increment = (equivalent - y) / (3.0 * G[i])
            eps_p[i] += increment
            w_p[i] += y * increment / rho[i]


@nb.njit(cache=True)
def stress_kick_drift(S, S_half, dS, dt, n_owned):
    """S^(n+1/2) = S^n + dt/2 dS^n; predicted S* = S^(n+1/2) + dt/2 dS^n (as u in leapfrog.py)."""
    half = 0.5 * dt
    for i in range(n_owned):
        for c in range(S.shape[1]):
            S_half[i, c] = S[i, c] + half * dS[i, c]
            S[i, c] = S_half[i, c] + half * dS[i, c]


@nb.njit(cache=True)
def stress_kick(S, S_half, dS, dt, n_owned):
    """S^(n+1) = S^(n+1/2) + dt/2 dS^(n+1)."""
    half = 0.5 * dt
    for i in range(n_owned):
        for c in range(S.shape[1]):
            S[i, c] = S_half[i, c] + half * dS[i, c]


@nb.njit(cache=True)
def elastic_energy(S, G, rho, n_owned, out):
    """Specific elastic shear energy J / (2 G rho) (part of u, not of the thermal energy)."""
    ndim = 1 if S.shape[1] == 1 else (2 if S.shape[1] == 3 else 3)
    for i in range(n_owned):
        out[i] = second_invariant(S, i, ndim) / (2.0 * G[i] * rho[i]) if G[i] > 0.0 else 0.0


@nb.njit(cache=True)
def longitudinal_sound_speed(cs, G, rho, n_owned):
    """c_L = sqrt(c_bulk^2 + 4/3 G / rho): the signal speed of a solid (Courant, viscosity)."""
    for i in range(n_owned):
        cs[i] = math.sqrt(cs[i] * cs[i] + 4.0 / 3.0 * G[i] / rho[i])


@nb.njit(cache=True)
def remove_strength_below(S, G, Y, rho, rho_limit, index, damage):
    """No shear below the EOS's cohesion limit (mie_gruneisen.cohesion_limit): S = 0, G = Y = 0
    where rho < rho_limit, as remove_strength does for a melt; the particle has separated, so it
    is failed too (damage = 1) when the material has a damage field (damage.size > 0)."""
    failing = damage.size > 0
    for k in range(index.size):
        i = index[k]
        if rho[i] < rho_limit:
            if failing:
                damage[i] = 1.0
            G[i] = 0.0
            Y[i] = 0.0
            for c in range(S.shape[1]):
                S[i, c] = 0.0


@nb.njit(cache=True)
def remove_strength(S, G, Y, phase, n_owned, liquid):
    """Melt removes strength: S = 0, G = Y = 0 where phase >= liquid."""
    for i in range(n_owned):
        if phase[i] >= liquid:
            G[i] = 0.0
            Y[i] = 0.0
            for c in range(S.shape[1]):
                S[i, c] = 0.0
