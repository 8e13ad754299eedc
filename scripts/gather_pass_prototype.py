"""Measurement of a formulation, not used by the code: the solid force pass as a gather.

    python scripts/gather_pass_prototype.py [calls]

Issue 17 target 2.  The shipped pass (physics/solid/forces.py) visits each stored pair once and
adds to both i and j; the writes to j are what keep LLVM from vectorising it.  Here the pass of
the bench problem taylor3d (3D, strain-rate correction, density-product form, no artificial
stress) is written the other way round: each owned particle sums over all its neighbours from a
full per-row list (CSR, built from the stored pairs by a stable counting sort), writing only its
own row, so that the loop over a row's neighbours vectorises (AVX2 gathers, 4 pairs at a time).
Every pair is then evaluated twice, once from each side.  The script checks that the two passes
agree (to ~1e-15 relative, summation order only), then times, on the same state after the bench
warm-up, alternately: the shipped pass, the gather pass, and the CSR build, in CPU ns per
stored pair.  Measured in docs/performance.md ("The solid force pass as a gather").

Two details decide whether LLVM vectorises the loop: row numbers as unsigned (Numba wraps
signed indices with a test per access) and the running max of |mu| as llvm.maxnum (Numba's
max() and a compare-and-select both leave a reduction LLVM does not recognise, and then the
whole loop stays scalar: 52 instead of 26 ns per stored pair).
"""
import math
import sys
import time

import numba as nb
import numpy as np
from llvmlite import ir
from numba.core import cgutils, types
from numba.extending import intrinsic

from sphinx_py.benchmark.measure import Scene
from sphinx_py.benchmark.problem import SIZES
from sphinx_py.benchmark.problems import PROBLEMS
from sphinx_py.parallel.comm import Communicator
from sphinx_py.physics.contrast_pairs import CONTRAST
from sphinx_py.physics.gradient_correction import renormalise
from sphinx_py.physics.kernels.registry import CUBIC_SPLINE
from sphinx_py.physics.solid.forces import stress_over_density


@intrinsic
def maxnum(typingctx, a, b):
    """llvm.maxnum.f64: a max that the loop vectoriser takes as a reduction."""
    def codegen(context, builder, signature, args):
        d = ir.DoubleType()
        fn = cgutils.get_or_insert_function(builder.module, ir.FunctionType(d, [d, d]),
                                            "llvm.maxnum.f64")
        return builder.call(fn, args)
    return types.float64(types.float64, types.float64), codegen


@nb.njit(cache=True)
def rows(pair_i, pair_j, n_owned):
    """Offsets and neighbours of the owned rows: each stored pair under i and under j (when
    owned), in pair order."""
    start = np.zeros(n_owned + 1, np.int64)
    for q in range(pair_i.size):
        if pair_i[q] < n_owned:
            start[pair_i[q] + 1] += 1
        if pair_j[q] < n_owned:
            start[pair_j[q] + 1] += 1
    for i in range(n_owned):
        start[i + 1] += start[i]
    fill = start[:-1].copy()
    nbr = np.empty(start[n_owned], np.int32)
    for q in range(pair_i.size):
        i, j = pair_i[q], pair_j[q]
        if i < n_owned:
            nbr[fill[i]] = j
            fill[i] += 1
        if j < n_owned:
            nbr[fill[j]] = i
            fill[j] += 1
    return start, nbr


@nb.njit(cache=True, fastmath=True, error_model="numpy")
def gather(x, v, m, rho, p, cs, h, S, start, nbr, n_owned, sigma, alpha, beta, epsilon,
           a, du, drho, mu_max, grad_v):
    """The equations of forces.py's 3D strain-rate density-product variant (cubic spline,
    no switch, no artificial stress), each owned row summing over its neighbours."""
    n = x.shape[0]
    T = np.empty((n, 6))   # symmetric slots: 00, 11, 22, 01, 02, 12 (layout.symmetric_slot)
    stress_over_density(S, p, rho, 3, True, T)
    inv_h = 1.0 / h
    inv_rho = 1.0 / rho
    M = np.zeros((n, 3, 3))
    for i in range(n_owned):
        xi0, xi1, xi2 = x[i, 0], x[i, 1], x[i, 2]
        vi0, vi1, vi2 = v[i, 0], v[i, 1], v[i, 2]
        T0, T1, T2, T3, T4, T5 = T[i, 0], T[i, 1], T[i, 2], T[i, 3], T[i, 4], T[i, 5]
        rhoi, rri, hi, ihi, csi = rho[i], inv_rho[i], h[i], inv_h[i], cs[i]
        ni = 0.5 * sigma * ihi * ihi * ihi * ihi
        A0 = A1 = A2 = DU = DR = MU = 0.0
        L00 = L01 = L02 = L10 = L11 = L12 = L20 = L21 = L22 = 0.0
        M00 = M01 = M02 = M10 = M11 = M12 = M20 = M21 = M22 = 0.0
        for k in range(start[i], start[i + 1]):
            j = np.uint32(nbr[k])
            d0, d1, d2 = xi0 - x[j, 0], xi1 - x[j, 1], xi2 - x[j, 2]
            w0, w1, w2 = v[j, 0] - vi0, v[j, 1] - vi1, v[j, 2] - vi2
            r2 = d0 * d0 + d1 * d1 + d2 * d2
            vdotr = -(w0 * d0 + w1 * d1 + w2 * d2)
            r = math.sqrt(r2)
            ihj = inv_h[j]
            nj = 0.5 * sigma * ihj * ihj * ihj * ihj
            # the cubic spline's derivative without a branch: 3 (1-q)_+^2 - 3/4 (2-q)_+^2
            ti_, ui_ = max(2.0 - r * ihi, 0.0), max(1.0 - r * ihi, 0.0)
            tj_, uj_ = max(2.0 - r * ihj, 0.0), max(1.0 - r * ihj, 0.0)
            dw = (ni * (3.0 * ui_ * ui_ - 0.75 * ti_ * ti_)
                  + nj * (3.0 * uj_ * uj_ - 0.75 * tj_ * tj_))
            scale = dw / r
            g0, g1, g2 = scale * d0, scale * d1, scale * d2
            hij = 0.5 * (hi + h[j])
            rhoj = rho[j]
            mu = hij * vdotr / (r2 + epsilon * hij * hij)
            visc = (-alpha * 0.5 * (csi + cs[j]) * mu + beta * mu * mu) / (0.5 * (rhoi + rhoj))
            approaching = vdotr < 0.0
            visc = visc if approaching else 0.0
            mu = -mu if approaching else 0.0
            rrj = inv_rho[j]
            contrast = rhoi > CONTRAST * rhoj or rhoj > CONTRAST * rhoi
            ci = min(rri, rrj) if contrast else rrj
            cj = min(rri, rrj) if contrast else rri
            U0, U1, U2, U3, U4, U5 = T[j, 0], T[j, 1], T[j, 2], T[j, 3], T[j, 4], T[j, 5]
            ti0 = (T0 * g0 + T3 * g1 + T4 * g2) * ci
            ti1 = (T3 * g0 + T1 * g1 + T5 * g2) * ci
            ti2 = (T4 * g0 + T5 * g1 + T2 * g2) * ci
            tj0 = (U0 * g0 + U3 * g1 + U4 * g2) * cj
            tj1 = (U3 * g0 + U1 * g1 + U5 * g2) * cj
            tj2 = (U4 * g0 + U5 * g1 + U2 * g2) * cj
            e0, e1, e2 = -visc * g0, -visc * g1, -visc * g2
            mj = m[j]
            A0 += mj * (ti0 + tj0 + e0)
            A1 += mj * (ti1 + tj1 + e1)
            A2 += mj * (ti2 + tj2 + e2)
            DU += mj * (w0 * (ti0 + 0.5 * e0) + w1 * (ti1 + 0.5 * e1) + w2 * (ti2 + 0.5 * e2))
            DR += mj * -(w0 * g0 + w1 * g1 + w2 * g2) * rhoi * ci
            MU = maxnum(MU, mu)
            vi = mj * ci
            L00 += vi * w0 * g0
            L01 += vi * w0 * g1
            L02 += vi * w0 * g2
            L10 += vi * w1 * g0
            L11 += vi * w1 * g1
            L12 += vi * w1 * g2
            L20 += vi * w2 * g0
            L21 += vi * w2 * g1
            L22 += vi * w2 * g2
            M00 -= vi * d0 * g0
            M01 -= vi * d0 * g1
            M02 -= vi * d0 * g2
            M10 -= vi * d1 * g0
            M11 -= vi * d1 * g1
            M12 -= vi * d1 * g2
            M20 -= vi * d2 * g0
            M21 -= vi * d2 * g1
            M22 -= vi * d2 * g2
        a[i, 0], a[i, 1], a[i, 2] = A0, A1, A2
        du[i], drho[i], mu_max[i] = DU, DR, MU
        grad_v[i, 0, 0], grad_v[i, 0, 1], grad_v[i, 0, 2] = L00, L01, L02
        grad_v[i, 1, 0], grad_v[i, 1, 1], grad_v[i, 1, 2] = L10, L11, L12
        grad_v[i, 2, 0], grad_v[i, 2, 1], grad_v[i, 2, 2] = L20, L21, L22
        M[i, 0, 0], M[i, 0, 1], M[i, 0, 2] = M00, M01, M02
        M[i, 1, 0], M[i, 1, 1], M[i, 1, 2] = M10, M11, M12
        M[i, 2, 0], M[i, 2, 1], M[i, 2, 2] = M20, M21, M22
    renormalise(grad_v, M, n_owned, 3)


def main():
    calls = int(sys.argv[1]) if len(sys.argv) > 1 else 8
    scene = Scene(PROBLEMS["taylor3d"].deck(SIZES["small"]), Communicator())
    scene.run(SIZES["small"].warmup)
    rates, p = scene.rates, scene.particles
    pi, pj, no = rates.pair_i, rates.pair_j, p.n_owned
    shipped = rates.solid_forces
    kid, sigma, alpha, beta, epsilon, _, _, density_product = shipped.constants[:8]
    assert kid == CUBIC_SPLINE and density_product and shipped.art is None and not shipped.switch
    rates._solid_forces(p, pi, pj)
    reference = (p.a[:no].copy(), p.du[:no].copy(), p.drho[:no].copy(),
                 p.mu_max[:no].copy(), rates._grad_v[:no].copy())
    start, nbr = rows(pi, pj, no)
    out = (np.zeros((p.n, 3)), np.zeros(p.n), np.zeros(p.n), np.zeros(p.n),
           np.zeros((p.n, 3, 3)))
    args = (p.x, p.v, p.m, p.rho, p.p, p.cs, p.h, rates._deviator(p), start, nbr, no, sigma,
            alpha, beta, epsilon) + out
    gather(*args)
    for name, ref, got in zip(("a", "du", "drho", "mu_max", "grad_v"), reference, out):
        print(f"{name}: max |difference| / max |shipped| = "
              f"{float(np.abs(got[:no] - ref).max() / np.abs(ref).max()):.1e}")
    per_pair = 1e9 / (len(pi) * calls)
    for _ in range(3):
        t0 = time.process_time()
        for _ in range(calls):
            rates._solid_forces(p, pi, pj)
        t1 = time.process_time()
        for _ in range(calls):
            gather(*args)
        t2 = time.process_time()
        for _ in range(calls):
            rows(pi, pj, no)
        t3 = time.process_time()
        print(f"CPU ns per stored pair: shipped pass {(t1 - t0) * per_pair:.1f}, gather "
              f"{(t2 - t1) * per_pair:.1f}, CSR build {(t3 - t2) * per_pair:.1f} "
              f"({len(pi)} stored pairs, {no} owned particles)")


if __name__ == "__main__":
    main()
