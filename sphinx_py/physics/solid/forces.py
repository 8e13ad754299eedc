"""The solid force pass over a pair list: momentum (seed eq. 8) and energy (eq. 10) with the full
stress sigma = -P I + S (eq. 3), the velocity gradient whose symmetric and antisymmetric parts are
the strain rate (eq. 11) and rotation rate (eq. 14), the continuity rate, Monaghan's viscosity
(the gas pass's, physics/viscosity.py) and Monaghan's (2000) artificial stress.  XSPH is a pair
pass of its own (physics/solid/xsph.py).

With T_i = (S_i - P_i I)/rho_i^2 (the seed's eq. 8, `density_product` False) or
T_i = (S_i - P_i I)/(rho_i rho_j) (`density_product`, the default), the pair (i, j) adds
    dv_i/dt += m_j (T_i + T_j + f^n (R_i + R_j) - Pi_ij I) . grad_i W_ij   (and -m_i for j),
    du_i/dt += m_j (v_j - v_i) . (T_i + f^n (R_i + R_j)/2 - Pi_ij I/2) . grad_i W_ij,
so that sum m (v^2/2 + u) is conserved exactly in planar geometry either way; the continuity
rate is m_j v_ij . grad W times rho_i/rho_j in the density-product form, which keeps
du = (P/rho^2) drho.  Why the density product: with sigma_i/rho_i^2 a particle whose density has
fallen far below its neighbours' (a vaporised debris particle in contact with condensed metal)
pushes them with m_i sigma_i/rho_i^2 and is heated at the rate (P_i/rho_i^2) rho_j div v, both
without bound as rho_i -> 0; in the density-product form the push is V_i sigma_i/rho_j and the
heating (P_i/rho_i) div v (the volume-weighted divergence), so a density contrast amplifies
nothing (issue 9: a 30 km/s aluminium impact went non-finite this way, in planar geometry as in
r-z).  The same form is the standard choice of multi-phase SPH for large density ratios.
R_art holds Monaghan's artificial stress per particle, already divided by rho^2, and
f = W(r)/W(dp) is shape(r/h_ij)/art_w_spacing.  alpha_visc holds the viscosity switch's
per-particle alpha (physics/viscosity.py), the pair using its mean.

Pair heating (`physics.solid.pair_heating`).  The halves above give each particle of a pair half
the pair's dissipated energy, m_i m_j Pi_ij v_ij . grad W, so i's specific heating scales with
its partner's mass m_j.  With `by_mass` the halves become m_i/(m_i + m_j) for i and
m_j/(m_i + m_j) for j (planar masses; the shares still add up to one, so energy stays
conserved), and both gain m_i m_j/(m_i + m_j) Pi_ij v_ij . grad W per unit mass.  Why: in r-z
a ring from near the axis that is thrown far outward keeps its small ring mass, so its planar
mass falls as 1/r; in WS-12 the debris front's axis rings spread along the hull face with 1/40
of their hull neighbours' planar mass, and their half of the viscous work of those pairs took
them to 240-690 MJ/kg (the impact brings 50) and set the step (docs/impacts.md).

Gradient correction (physics/gradient_correction.py): "strain_rate" renormalises the velocity
gradient after the loop, L <- L M^-1; "linear"/"quadratic" use the least-squares operators B in
the T terms, g_i = w_hat B_i p((x_j - x_i)/h_i) for T_i and g_j = -w_hat B_j p((x_i - x_j)/h_j)
for T_j in place of grad_i W_ij = w_hat (x_j - x_i), w_hat = -W'/r; the velocity gradient is
(1/rho_i) sum_j m_j (v_j - v_i) (x) g_i and the continuity rate -rho_i tr L_i.  The viscosity and
artificial stress keep the plain gradient.  Either way forces and energies stay conservative.

Axisymmetric (r-z) geometry, x = (r, z): particle masses are ring masses 2 pi r rho dA and the
pair sums run over the r-z plane with the planar masses m' = m / (2 pi r), weighted so that the
pair force between two rings is antisymmetric and the hoop force does no net work;
physics/axisymmetric.py gives the equations, the weights and the treatment of the axis.  Stored
tensor components: physics/solid/layout.py.

Specialised loops (DESIGN.md rule 4, issue 12).  `stress_pass(...)` builds one compiled loop per
combination of the options that shape the loop (dimension, r-z, gradient mode, artificial
stress, pair heating): they are constants of a closure, which Numba freezes at compile time, so the k/l loops
have a constant trip count and unroll, a pair's vectors are scalars (`_pick`) rather than scratch
arrays, and i's sums stay in registers over i's run of pairs.  The stress form and the viscosity
switch stay run-time flags (one branch each, the same way for every pair of a run, so always
predicted): as compiled options they would make 128 variants of ~5 s CPU compile each, for
no measured gain.  Why no helper
that takes arrays inside the pair loop: each call of one costs the loop reference counting (an
earlier attempt ran 3-4x slower that way); helpers take and return scalars.  The variants are
cached on disk like any njit function (the closure's constants are part of Numba's cache key).
With fastmath off (SPHINX_PY_FASTMATH=0 at import, for bit comparisons only) every variant gives
the bits of the single loop it replaced (5dce30e); with fastmath on LLVM reassociates each
variant in its own way, so results differ from that loop at round-off (~1e-15 relative).
"""
from __future__ import annotations

import math
import os

import numba as nb
import numpy as np

from ..axisymmetric import add_hoop_terms, ring_weights
from ..contrast_pairs import across
from ..gradient_correction import renormalise
from ..kernels.registry import kernel_scales, pair_derivative, shape
from ..viscosity import monaghan_pair
from .layout import (AXISYMMETRIC, deviator_component, planar_masses, symmetric_component,
                     symmetric_slot)

# the shipped setting; "0" compiles the pass without fast-math, which makes it bit-identical to
# the loop it replaced: a switch for comparisons, to be used with a NUMBA_CACHE_DIR of its own
# (Numba's cache key does not include the fast-math flag)
FASTMATH = os.environ.get("SPHINX_PY_FASTMATH", "1") != "0"

# the gradient modes of physics.solid.gradient_correction, as compile-time codes
PLAIN, STRAIN_RATE, LINEAR, QUADRATIC = 0, 1, 2, 3
MODES = {"off": PLAIN, "strain_rate": STRAIN_RATE, "linear": LINEAR, "quadratic": QUADRATIC}


@nb.njit(cache=True, inline="always")
def _pick(k, c0, c1, c2):
    """Component k of the vector (c0, c1, c2): with k a constant of an unrolled loop this folds
    to one register, so a pair's vectors need no scratch array."""
    if k == 0:
        return c0
    if k == 1:
        return c1
    return c2


@nb.njit(cache=True, inline="always")
def _dot(ndim, a0, a1, a2, b0, b1, b2):
    """a . b over the first ndim components, summed in order (the bits of a loop from 0.0)."""
    if ndim == 1:
        return a0 * b0
    if ndim == 2:
        return a0 * b0 + a1 * b1
    return a0 * b0 + a1 * b1 + a2 * b2


@nb.njit(cache=True, inline="always")
def _store(a, du, drho, mu_max, i, ndim, a0, a1, a2, du_i, drho_i, mu_i):
    """Row i's sums back from registers (once per run of i's pairs, not per pair)."""
    a[i, 0] = a0
    if ndim > 1:
        a[i, 1] = a1
    if ndim > 2:
        a[i, 2] = a2
    du[i] = du_i
    drho[i] = drho_i
    mu_max[i] = mu_i


@nb.njit(cache=True, inline="always")
def _load_tensor(A, i, ndim):
    """Row i of an (n, ndim, ndim) array as nine scalars, row-major, zeros beyond ndim."""
    z = 0.0
    if ndim == 1:
        return A[i, 0, 0], z, z, z, z, z, z, z, z
    if ndim == 2:
        return A[i, 0, 0], A[i, 0, 1], z, A[i, 1, 0], A[i, 1, 1], z, z, z, z
    return (A[i, 0, 0], A[i, 0, 1], A[i, 0, 2], A[i, 1, 0], A[i, 1, 1], A[i, 1, 2],
            A[i, 2, 0], A[i, 2, 1], A[i, 2, 2])


@nb.njit(cache=True, inline="always")
def _store_tensor(A, i, ndim, t00, t01, t02, t10, t11, t12, t20, t21, t22):
    """The inverse of `_load_tensor`."""
    A[i, 0, 0] = t00
    if ndim > 1:
        A[i, 0, 1] = t01
        A[i, 1, 0] = t10
        A[i, 1, 1] = t11
    if ndim > 2:
        A[i, 0, 2] = t02
        A[i, 1, 2] = t12
        A[i, 2, 0] = t20
        A[i, 2, 1] = t21
        A[i, 2, 2] = t22


@nb.njit(cache=True, inline="always")
def _basis(c, ndim, p0, p1, p2, s0, s1, s2, s3, s4, s5):
    """Component c of the least-squares basis (gradient_correction.basis): the ndim linear
    terms p, then the products s (0,0), (0,1), ..., a <= b."""
    if c < ndim:
        return _pick(c, p0, p1, p2)
    c -= ndim
    if c < 3:
        return _pick(c, s0, s1, s2)
    return _pick(c - 3, s3, s4, s5)


@nb.njit(cache=True, inline="always")
def _products(ndim, p0, p1, p2):
    """The quadratic terms p_a p_b, a <= b, in the order of gradient_correction.basis."""
    if ndim == 1:
        return p0 * p0, 0.0, 0.0, 0.0, 0.0, 0.0
    if ndim == 2:
        return p0 * p0, p0 * p1, p1 * p1, 0.0, 0.0, 0.0
    return p0 * p0, p0 * p1, p0 * p2, p1 * p1, p1 * p2, p2 * p2


@nb.njit(cache=True, inline="always")
def _power(f, n):
    """f^n of the artificial stress: two squarings for the usual n = 4 (the deck default and
    every bundled deck's), pow otherwise.  The pow call cost 14-16 ns per pair, a quarter of
    the 2D and 3D passes with artificial stress (issue 17, docs/performance.md); the squarings
    round differently from pow (at the last bit of f^n).  n is the same for every pair, so the
    test is always predicted."""
    if n == 4.0:
        f2 = f * f
        return f2 * f2
    return f ** n


@nb.njit(cache=True, fastmath=FASTMATH)
def stress_over_density(S, p, rho, ndim, density_product, T):
    """T_i = (S_i - P_i I)/rho_i^2, or /rho_i in the density-product form (then /rho_j per pair),
    of every row, by its symmetric components (layout.symmetric_slot's order: 6 numbers
    in 3D rather than 9, a quarter less of the force pass's largest scratch array, issue 17)."""
    for i in range(rho.size):
        inv_rho2 = 1.0 / rho[i] if density_product else 1.0 / (rho[i] * rho[i])
        for k in range(ndim):
            for l in range(k, ndim):
                T[i, symmetric_slot(k, l, ndim)] = deviator_component(S, i, k, l, ndim) * inv_rho2
            T[i, k] -= p[i] * inv_rho2


@nb.njit(cache=True, fastmath=FASTMATH)
def full_symmetric(R_art, ndim, R):
    """The stored artificial stress of every row as a full ndim x ndim tensor."""
    for i in range(R.shape[0]):
        for k in range(ndim):
            for l in range(ndim):
                R[i, k, l] = symmetric_component(R_art, i, k, l, ndim)


_VARIANTS: dict = {}


def stress_pass(ndim: int, rz: bool, mode: int, art: bool, split: bool = False):
    """The compiled force pass of one combination of options (built once, then cached here and
    on disk); its arguments are those of `_make`'s kernel.  `split`: the pair heating by mass
    (a compiled option, so that the default variant is the loop as it was, bit for bit)."""
    key = (int(ndim), bool(rz), int(mode), bool(art), bool(split), FASTMATH)
    if key not in _VARIANTS:
        _VARIANTS[key] = _make(*key)
    return _VARIANTS[key]


def variant_keys():
    """The option tuples compiled so far in this process (for warmup's report and the tests)."""
    return sorted(_VARIANTS)


def _make(NDIM, RZ, MODE, ART, SPLIT, FAST):
    """Build the pair loop for constant options (module docstring; capital names are frozen)."""
    OPS = MODE >= LINEAR
    RENORM = MODE == STRAIN_RATE
    SIZE = NDIM + (NDIM * (NDIM + 1) // 2 if MODE == QUADRATIC else 0)

    @nb.njit(cache=True, fastmath=FAST)
    def kernel(x, v, m, rho, p, cs, h, S, R_art, alpha_visc, B, n_owned, pair_i, pair_j, kid,
               sigma, alpha, beta, epsilon, art_exponent, art_w_spacing, density_product, a, du,
               drho, mu_max, grad_v):
        """Accelerations (eq. 8), energy rates (eq. 10), continuity rates, max |mu_ij| and the
        velocity gradient L^ab = sum_j m_j/rho_j (v_j^a - v_i^a) dW_ij/dx_i^b (eqs. 11, 14) of
        the owned particles; R_art and B are read only when their option is on, alpha_visc
        (the switch) when it is not empty.  SPLIT shares the pair work of the viscosity and
        artificial stress by mass rather than half and half (module docstring)."""
        n = x.shape[0]
        inv_h, norm = kernel_scales(h, sigma, NDIM)
        if RZ:
            mp = np.empty(n)
            planar_masses(m, x, AXISYMMETRIC, mp)
        else:
            mp = m   # planar masses are the masses: no copy
        T = np.empty((n, NDIM * (NDIM + 1) // 2))
        DP = density_product
        SWITCH = alpha_visc.size > 0
        stress_over_density(S, p, rho, NDIM, DP, T)
        R = np.empty((n if ART else 0, NDIM, NDIM))
        if ART:
            full_symmetric(R_art, NDIM, R)
        M = np.zeros((n if RENORM else 0, NDIM, NDIM))
        a[:, :] = 0.0
        du[:] = 0.0
        drho[:] = 0.0
        mu_max[:] = 0.0
        grad_v[:, :, :] = 0.0
        # i's sums in registers over each run of pairs with the same i (the cell list emits
        # a particle's pairs together): loaded when a run starts and stored when it ends, the
        # same additions in the same order (j != i, so no pair of the run touches row i)
        cur = -1
        ai0 = ai1 = ai2 = du_i = drho_i = mu_i = 0.0
        L00 = L01 = L02 = L10 = L11 = L12 = L20 = L21 = L22 = 0.0   # grad_v of i
        M00 = M01 = M02 = M10 = M11 = M12 = M20 = M21 = M22 = 0.0   # M of i
        for q in range(pair_i.size):
            # unsigned rows: Numba wraps a negative signed index round, a test and a select at
            # each of the pair's ~40 array accesses, and row numbers are never negative
            i, j = np.uint32(pair_i[q]), np.uint32(pair_j[q])
            if i != cur:
                if cur >= 0:
                    _store(a, du, drho, mu_max, cur, NDIM, ai0, ai1, ai2, du_i, drho_i, mu_i)
                    _store_tensor(grad_v, cur, NDIM, L00, L01, L02, L10, L11, L12, L20, L21,
                                  L22)
                    if RENORM:
                        _store_tensor(M, cur, NDIM, M00, M01, M02, M10, M11, M12, M20, M21,
                                      M22)
                cur = i
                ai0 = a[i, 0]
                ai1 = a[i, 1] if NDIM > 1 else 0.0
                ai2 = a[i, 2] if NDIM > 2 else 0.0
                du_i, drho_i, mu_i = du[i], drho[i], mu_max[i]
                L00, L01, L02, L10, L11, L12, L20, L21, L22 = _load_tensor(grad_v, i, NDIM)
                if RENORM:
                    M00, M01, M02, M10, M11, M12, M20, M21, M22 = _load_tensor(M, i, NDIM)
            # the pair's vectors as scalars: d = x_i - x_j, w = v_j - v_i
            d0 = x[i, 0] - x[j, 0]
            d1 = x[i, 1] - x[j, 1] if NDIM > 1 else 0.0
            d2 = x[i, 2] - x[j, 2] if NDIM > 2 else 0.0
            r2 = _dot(NDIM, d0, d1, d2, d0, d1, d2)
            if r2 == 0.0:
                continue
            w0 = v[j, 0] - v[i, 0]
            w1 = v[j, 1] - v[i, 1] if NDIM > 1 else 0.0
            w2 = v[j, 2] - v[i, 2] if NDIM > 2 else 0.0
            vdotr = -_dot(NDIM, w0, w1, w2, d0, d1, d2)   # v_ij . x_ij
            r = math.sqrt(r2)
            dw = pair_derivative(kid, norm[i], inv_h[i], norm[j], inv_h[j], r, NDIM)
            scale = dw / r
            g0 = scale * d0
            g1 = scale * d1
            g2 = scale * d2
            # the gradients that the T_i and T_j terms see: g itself, or the operators'
            gi0, gi1, gi2 = g0, g1, g2
            gj0, gj1, gj2 = g0, g1, g2
            if OPS:
                o0 = x[j, 0] - x[i, 0]
                o1 = x[j, 1] - x[i, 1] if NDIM > 1 else 0.0
                o2 = x[j, 2] - x[i, 2] if NDIM > 2 else 0.0
                pi0, pi1, pi2 = o0 * inv_h[i], o1 * inv_h[i], o2 * inv_h[i]
                mh = -inv_h[j]
                pj0, pj1, pj2 = o0 * mh, o1 * mh, o2 * mh
                si0, si1, si2, si3, si4, si5 = _products(NDIM, pi0, pi1, pi2)
                sj0, sj1, sj2, sj3, sj4, sj5 = _products(NDIM, pj0, pj1, pj2)
                for k in range(NDIM):
                    ci = 0.0
                    cj = 0.0
                    for c in range(SIZE):
                        ci += B[i, k * SIZE + c] * _basis(c, NDIM, pi0, pi1, pi2, si0, si1,
                                                          si2, si3, si4, si5)
                        cj += B[j, k * SIZE + c] * _basis(c, NDIM, pj0, pj1, pj2, sj0, sj1,
                                                          sj2, sj3, sj4, sj5)
                    if k == 0:
                        gi0, gj0 = -scale * ci, scale * cj
                    elif k == 1:
                        gi1, gj1 = -scale * ci, scale * cj
                    else:
                        gi2, gj2 = -scale * ci, scale * cj
            hij = 0.5 * (h[i] + h[j])
            visc, mu = monaghan_pair(alpha, beta, epsilon, hij, 0.5 * (cs[i] + cs[j]),
                                     0.5 * (rho[i] + rho[j]), vdotr, r2, SWITCH,
                                     alpha_visc[i] if SWITCH else 0.0,
                                     alpha_visc[j] if SWITCH else 0.0)
            fn = 0.0
            if ART:
                fn = _power(shape(kid, r / hij, NDIM) / art_w_spacing, art_exponent)
            # i's and j's shares of the pair work of the viscosity and artificial stress:
            # half each, or by (planar) mass, so that both are heated alike per unit mass
            share_i = share_j = 0.5
            if SPLIT:
                share_i = mp[i] / (mp[i] + mp[j])
                share_j = 1.0 - share_i   # the shares add up to one: no second division
            # r-z ring weights: the pair force between rings i and j is
            # 2 pi m'_i m'_j [r_i T_i + r_j T_j + r_ij X] . grad W, X the viscosity and
            # artificial stress, with signed r (an axis ghost has r < 0)
            wi_j = 1.0
            wj_i = 1.0
            xi = 1.0
            xj = 1.0
            if RZ:
                wi_j, wj_i, xi, xj = ring_weights(x[i, 0], x[j, 0])
            # T_i . g_i, T_j . g_j and (R_i + R_j) . g once per pair; the rest from them
            vgrad = 0.0
            work_i = 0.0
            work_j = 0.0
            # across a density contrast the dense particle sees the thin one by its mass
            # (physics/contrast_pairs.py; a branch, so that every other pair keeps its bits)
            contrast = DP and across(rho[i], rho[j])
            x_pair = max(rho[i], rho[j])
            fa0 = fa1 = fa2 = fb0 = fb1 = fb2 = 0.0
            for k in range(NDIM):
                gk = _pick(k, g0, g1, g2)
                wk = _pick(k, w0, w1, w2)
                vgrad -= wk * gk
                ti = 0.0
                tj = 0.0
                for l in range(NDIM):
                    ti += T[i, symmetric_slot(k, l, NDIM)] * _pick(l, gi0, gi1, gi2)
                    tj += T[j, symmetric_slot(k, l, NDIM)] * _pick(l, gj0, gj1, gj2)
                if contrast:
                    ti /= x_pair
                    tj /= x_pair
                elif DP:
                    ti /= rho[j]
                    tj /= rho[i]
                extra = -visc * gk
                if ART:
                    for l in range(NDIM):
                        extra += fn * (R[i, k, l] + R[j, k, l]) * _pick(l, g0, g1, g2)
                if RZ and k == 1 and (x[i, 0] < 0.0 or x[j, 0] < 0.0):
                    # the axial force of an axis-ghost pair in the difference form
                    # r_j T_j - r_i T_i, which the mirror pair (j, i') returns with the opposite
                    # sign: axial momentum is exact (physics/axisymmetric.py, "Axial momentum")
                    fa = wi_j * tj - ti + xi * extra
                    fb = wj_i * ti - tj + xj * extra   # g is odd in (i, j): the same form
                    work_i += wk * (ti + share_i * xi * extra)
                    work_j += wk * (tj + share_j * xj * extra)
                elif RZ:
                    fa = ti + wi_j * tj + xi * extra
                    fb = wj_i * ti + tj + xj * extra
                    work_i += wk * (ti + share_i * xi * extra)
                    work_j += wk * (tj + share_j * xj * extra)
                else:   # the weights are 1: the same bits without the multiplies
                    fa = ti + tj + extra
                    fb = fa
                    work_i += wk * (ti + share_i * extra)
                    work_j += wk * (tj + share_j * extra)
                if k == 0:
                    fa0, fb0 = fa, fb
                elif k == 1:
                    fa1, fb1 = fa, fb
                else:
                    fa2, fb2 = fa, fb
            mi, mj = mp[i], mp[j]
            # the writes last, so that no store stands between the reads of the pair
            mu_i = max(mu_i, mu)   # mu is 0 for a receding pair
            mu_max[j] = max(mu_max[j], mu)
            ai0 += mj * fa0
            ai1 += mj * fa1
            ai2 += mj * fa2
            for k in range(NDIM):
                a[j, k] -= mi * _pick(k, fb0, fb1, fb2)
            du_i += mj * work_i
            du[j] += mi * work_j
            if contrast:
                drho_i += mj * vgrad * rho[i] / x_pair
                drho[j] += mi * vgrad * rho[j] / x_pair
            elif DP:
                drho_i += mj * vgrad * rho[i] / rho[j]
                drho[j] += mi * vgrad * rho[j] / rho[i]
            else:
                drho_i += mj * vgrad
                drho[j] += mi * vgrad
            if OPS and not DP:
                vi = mj / rho[i]
                vj = mi / rho[j]
            elif contrast:
                vi = mj / x_pair
                vj = mi / x_pair
            else:
                vi = mj / rho[j]
                vj = mi / rho[i]
            # i's terms (components past ndim are never stored, and compile away)
            L00 += vi * w0 * gi0
            L01 += vi * w0 * gi1
            L02 += vi * w0 * gi2
            L10 += vi * w1 * gi0
            L11 += vi * w1 * gi1
            L12 += vi * w1 * gi2
            L20 += vi * w2 * gi0
            L21 += vi * w2 * gi1
            L22 += vi * w2 * gi2
            for k in range(NDIM):
                wk = _pick(k, w0, w1, w2)
                for l in range(NDIM):
                    grad_v[j, k, l] += vj * wk * _pick(l, gj0, gj1, gj2)
            if RENORM:   # M_i with x_j - x_i = -d
                e0, e1, e2 = -d0, -d1, -d2
                M00 += vi * e0 * g0
                M01 += vi * e0 * g1
                M02 += vi * e0 * g2
                M10 += vi * e1 * g0
                M11 += vi * e1 * g1
                M12 += vi * e1 * g2
                M20 += vi * e2 * g0
                M21 += vi * e2 * g1
                M22 += vi * e2 * g2
                for k in range(NDIM):
                    ek = _pick(k, e0, e1, e2)
                    for l in range(NDIM):
                        M[j, k, l] += vj * ek * _pick(l, g0, g1, g2)
        if cur >= 0:
            _store(a, du, drho, mu_max, cur, NDIM, ai0, ai1, ai2, du_i, drho_i, mu_i)
            _store_tensor(grad_v, cur, NDIM, L00, L01, L02, L10, L11, L12, L20, L21, L22)
            if RENORM:
                _store_tensor(M, cur, NDIM, M00, M01, M02, M10, M11, M12, M20, M21, M22)
        if RENORM:
            renormalise(grad_v, M, n_owned, NDIM)
        if OPS:
            for i in range(n_owned):
                divergence = 0.0
                for k in range(NDIM):
                    divergence += grad_v[i, k, k]
                drho[i] = -rho[i] * divergence
        if RZ:
            add_hoop_terms(x, v, rho, p, S, n_owned, a, du, drho)

    return kernel
