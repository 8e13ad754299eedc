"""What the stored arrays of the solid passes mean: geometry codes, planar masses, and the
components of the stress deviator and of symmetric tensors (particles.TENSOR_AXES).

Stored deviator components: 1D (xx) with yy = zz = -xx/2 (uniaxial strain); 2D (xx, yy, xy) with
zz = -(xx + yy) (plane strain; in r-z geometry (rr, zz, rz) with the hoop component
theta-theta = -(rr + zz)); 3D (xx, yy, xy, xz, yz) with zz = -(xx + yy).  Symmetric tensors (the
artificial stress) store every component: 1D (xx), 2D (xx, yy, xy), 3D (xx, yy, zz, xy, xz, yz).
"""
from __future__ import annotations

import math

import numba as nb

from ..geometry import AXISYMMETRIC, GEOMETRY_CODES, PLANAR, SPHERICAL  # noqa: F401 (re-exported)

TWO_PI = 2.0 * math.pi


@nb.njit(cache=True, inline="always")
def planar_mass(m, r, geometry):
    if geometry == AXISYMMETRIC:
        return m / (TWO_PI * max(abs(r), 1e-300))
    return m


@nb.njit(cache=True)
def planar_masses(m, x, geometry, out):
    """m' of every row: ring masses over 2 pi |r| in r-z geometry, else the masses themselves."""
    for i in range(m.size):
        out[i] = planar_mass(m[i], x[i, 0], geometry)
    return out


@nb.njit(cache=True, inline="always")
def deviator_component(S, i, a, b, ndim):
    """Component (a, b) of particle i's deviator in the simulation plane/space (a, b < ndim)."""
    if ndim == 1:
        return S[i, 0]
    if a == b:
        if a == 2:
            return -(S[i, 0] + S[i, 1])
        return S[i, a]
    lo, hi = min(a, b), max(a, b)
    if lo == 0 and hi == 1:
        return S[i, 2]
    if lo == 0:
        return S[i, 3]
    return S[i, 4]


@nb.njit(cache=True, inline="always")
def symmetric_slot(a, b, ndim):
    """Column of component (a, b) of a stored symmetric tensor: the diagonal, then (0, 1),
    (0, 2), (1, 2) in 3D; the diagonal, then (0, 1) in 2D."""
    if a == b:
        return a
    if ndim < 3:
        return 2
    lo, hi = min(a, b), max(a, b)
    if lo == 0:
        return 3 if hi == 1 else 4
    return 5


@nb.njit(cache=True, inline="always")
def symmetric_component(R, i, a, b, ndim):
    return R[i, symmetric_slot(a, b, ndim)]
