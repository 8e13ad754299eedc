"""Axial momentum of the r-z solid pass with the axis mirror ghosts (physics/axisymmetric.py,
"Axial momentum at the axis"): on random rings next to the axis, with their mirror images as
boundaries/mirror.py makes them (r -> -r, v_r -> -v_r, S_rz -> -S_rz) and pairs listed in both
orders (owned-ghost and ghost-owned, as the cell list emits them), the owned particles' axial
forces sum to zero at round-off.  The sum form r_i T_i + r_j T_j of an axis-ghost pair, used
before, gave a pair and its mirror the same axial force instead of opposite ones: ~1e-2 of the
total axial force here, 5e-4 of the axial momentum of a 2x-spacing disc-on-plate impact in
1 us (docs/impacts.md, "Conservation at contacts")."""
import numpy as np
import pytest

from sphinx_py.physics.kernels.registry import CUBIC_SPLINE, sigma
from sphinx_py.physics.solid.forces import STRAIN_RATE, stress_pass


def rings_and_mirrors(n=60, seed=4):
    """Owned rings at r in (0, 1.5), z in (0, 3), two spacings' worth of h; their mirrors."""
    rng = np.random.default_rng(seed)
    x = np.column_stack([rng.uniform(0.02, 1.5, n), rng.uniform(0.0, 3.0, n)])
    h = np.where(rng.random(n) < 0.5, 0.25, 0.5)        # two bodies' spacings, 2x apart
    own = dict(x=x, v=rng.normal(size=(n, 2)), m=2 * np.pi * x[:, 0] * rng.uniform(0.8, 1.2, n),
               rho=rng.uniform(0.9, 1.1, n), p=rng.normal(size=n), cs=rng.uniform(1, 2, n), h=h,
               S=rng.normal(size=(n, 3)) * 0.3)
    ghost = {name: value.copy() for name, value in own.items()}
    ghost["x"][:, 0] *= -1.0
    ghost["v"][:, 0] *= -1.0
    ghost["S"][:, 2] *= -1.0                             # S_rz is odd in r
    state = {name: np.concatenate([own[name], ghost[name]]) for name in own}
    xs, hs = state["x"], state["h"]
    d = np.linalg.norm(xs[:, None, :] - xs[None, :, :], axis=2)
    near = d < 2.0 * np.maximum(hs[:, None], hs[None, :])
    pairs = [(i, j) for i in range(n) for j in range(i + 1, n) if near[i, j]]
    for i in range(n):                                   # each ring with each mirror, itself too
        for j in range(n, 2 * n):
            if near[i, j]:
                pairs.append((i, j) if rng.random() < 0.5 else (j, i))
    pi, pj = (np.array(column, dtype=np.int64) for column in zip(*pairs))
    return state, n, pi, pj


@pytest.mark.unit
def test_axis_ghost_pairs_keep_axial_momentum():
    """The impact decks' variant (r-z, renormalised strain rate); the pair terms do not depend
    on the gradient mode below the operators' (tests/test_solid_variants.py)."""
    s, n, pi, pj = rings_and_mirrors()
    total = s["x"].shape[0]
    assert np.any(pi >= n) and np.any(pj >= n)          # both orders of the axis-ghost pairs
    a, du, drho, mu = np.zeros((total, 2)), np.zeros(total), np.zeros(total), np.zeros(total)
    L = np.zeros((total, 2, 2))
    stress_pass(2, True, STRAIN_RATE, False)(
        s["x"], s["v"], s["m"], s["rho"], s["p"], s["cs"], s["h"], s["S"], np.zeros((0, 3)),
        np.zeros(0), np.zeros((0, 2)), n, pi, pj, CUBIC_SPLINE, sigma("cubic_spline", 2), 1.0,
        2.0, 0.01, 4.0, 0.5, True, a, du, drho, mu, L)
    force = s["m"][:n] * a[:n, 1]
    assert np.abs(force).sum() > 0 and np.any(mu[:n] > 0)
    assert abs(force.sum()) < 1e-12 * np.abs(force).sum()
