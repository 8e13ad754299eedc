"""Axisymmetric (r-z) geometry: the ring weights of the pair sums, the hoop terms, and what
happens at the symmetry axis.

The continuum equations (Wilkins 1964), x = (r, z), sigma = -P I + S:
    rho dv/dt = (1/r) div(r sigma) - sigma_tt / r e_r,
    du/dt = (sigma : grad v) / rho + sigma_tt v_r / (rho r),       eps_tt = v_r / r.
Particle masses are ring masses m = 2 pi r rho dA; the pair sums run over the r-z plane with the
planar masses m' = m / (2 pi r) and discretise (1/r) div(r sigma) compatibly with the energy
equation, so that the pair force between rings i and j is antisymmetric,
    F_ij = 2 pi m'_i m'_j [r_i T_i + r_j T_j + r_ij X_ij] . grad_i W_ij,
(T the stress over density of physics/solid/forces.py, X the viscosity and artificial stress), and the
hoop force -sigma_tt/(rho r) e_r does no work beyond the hoop term of du.  Axial momentum is
conserved to round-off, the axis ghosts included (below); total energy except for the
one-sided pairs with axis ghosts (and the time step's own error).

The axis (issue 9).  The axis mirror ghosts (boundaries/mirror.py, r -> -r) complete the sums
next to the axis.  r sigma is odd in r, so the stress terms use the signed radius of a ghost:
that extension makes the pair sum reproduce (1/r) d(r sigma_rr)/dr, whose sigma_rr / r part the
explicit hoop term cancels for a uniform stress.  The viscosity and the artificial stress are
not smooth fields but pair repulsions: with the signed radius, r_ij = (r_i + r_j)/2 of a particle
and the mirror of a neighbour farther out is negative, which turned the repulsion between
approaching particles into an attraction and pulled a converging flow into the axis (the cold-gas
implosion had negative energies on the axis row within 5 steps, and NaN by step 26).  They act
with r_ij = (|r_i| + |r_j|)/2, as across a planar mirror wall: a particle approaching the axis is
slowed by its own mirror image, which the signed form left out altogether (r_ij = 0).
The hoop strain rate of the deviatoric stress update is blended into its limit on the axis,
    eps_tt = w v_r / r + (1 - w) dv_r/dr,   w = min(r/h, 1)
(L'Hopital: v_r is odd in r, so v_r/r -> dv_r/dr), so that particle noise divided by a small r
does not drive S_rr - S_tt; the limit axisymmetric SPH codes take at the axis (García-Senz,
Relaño, Cabezón & Bravo 2009, MNRAS 392, 346, treat the near-axis hoop terms in the same spirit).
A particle that crosses the axis is reflected to r > 0 (boundaries/mirror.py).

Axial momentum at the axis.  A ghost pair (i, j') has its mirror, (j, i'), in the pair list,
and with the sum form r_i T_i + r_j' T_j' the two get the same axial force, not opposite ones
(z and the zz components are even under the mirror, r and the rz components odd): the axis
ghosts were a source of axial momentum wherever the neighbourhood of the axis is not uniform
in z, e.g. -5e-4 of it in 1 us where a disc meets a plate of twice its spacing on the axis, and
-1.25e-3 for WS-11 (docs/impacts.md, "Conservation at contacts").  The axial component of an
axis-ghost pair is therefore taken in the difference form r_j' T_j' - r_i T_i, which the mirror
pair returns with the opposite sign, so that the ghost pairs' axial forces cancel pairwise; it
also gives a ring no axial force from its own mirror, as symmetry requires.  It is as
consistent a gradient of r sigma as the sum form (the difference form is the one exact for a
constant), and next to the axis it came out closer to the interior: in a flat disc-on-plate
impact the first row's axial velocity departs from the 8th row's by 0.028 cm/us rms
(0.045 max) at 0.05 us, against 0.036 (0.068) with the sum form (impact at 1.05 cm/us).  The
radial component keeps the sum form: radial momentum is not conserved in r-z anyway, and the
hoop term balances it for a uniform stress.
"""
import numba as nb


@nb.njit(cache=True, inline="always")
def ring_weights(ri, rj):
    """(r_j/r_i, r_i/r_j, r_ij/r_i, r_ij/r_j): the weights of T_j in a_i, of T_i in a_j, and of
    the viscosity and artificial stress in a_i and a_j (module docstring)."""
    r_pair = 0.5 * (abs(ri) + abs(rj))
    return rj / ri, ri / rj, r_pair / ri, r_pair / rj


@nb.njit(cache=True, inline="always")
def hoop_strain_rate(r, h, v_r, dvr_dr):
    """eps_tt = w v_r / r + (1 - w) dv_r/dr with w = min(r/h, 1): finite on the axis."""
    w = min(max(r, 0.0) / h, 1.0)
    return v_r / max(r, h) + (1.0 - w) * dvr_dr


@nb.njit(cache=True)
def add_hoop_terms(x, v, rho, p, S, n_owned, a, du, drho):
    """The hoop force, its work and the hoop part of the continuity rate of the owned particles;
    S holds (rr, zz, rz), sigma_tt = -(S_rr + S_zz) - P."""
    for i in range(n_owned):
        r = max(x[i, 0], 1e-300)
        vr = v[i, 0]
        sigma_tt = -(S[i, 0] + S[i, 1]) - p[i]
        inv = 1.0 / (rho[i] * r)
        a[i, 0] -= sigma_tt * inv
        du[i] += sigma_tt * vr * inv
        drho[i] -= rho[i] * vr / r
