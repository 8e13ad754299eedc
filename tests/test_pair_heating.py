"""physics.solid.pair_heating (physics/solid/forces.py, 'Pair heating'): the viscous work of a
pair shared half and half or by mass.  A contact problem of unequal masses: a row of light
particles driven at 1 cm/us into a row of particles 40 times heavier (the mass ratio of the
WS-12 debris rings at the hull face, docs/impacts.md), no pressure and no deviator, so that all
the heating is the viscosity's.  Either way the pair sums conserve total energy exactly; with
`by_mass` a pair heats both its particles alike per unit mass, with `half` the light one by the
heavy one's mass.  Planar and r-z (ring weights)."""
import numpy as np
import pytest

from sphinx_py.physics.kernels.registry import CUBIC_SPLINE, sigma
from sphinx_py.physics.solid.forces import PLAIN, STRAIN_RATE, stress_pass

RATIO = 40.0


def contact(rz: bool):
    """Two columns of 6: light ones at x0 = 1.0 moving at +1 toward heavy ones at x0 = 1.1 at
    rest (x0 the radius in r-z, off the axis so that no ghost is needed)."""
    z = np.arange(6) * 0.1
    x = np.concatenate([np.stack([np.full(6, 1.0), z], 1), np.stack([np.full(6, 1.1), z], 1)])
    n = x.shape[0]
    planar = np.concatenate([np.full(6, 1.0 / RATIO), np.ones(6)])   # planar masses
    m = planar * 2 * np.pi * x[:, 0] if rz else planar
    v = np.zeros((n, 2))
    v[:6, 0] = 1.0
    rho = np.concatenate([np.full(6, 0.1), np.ones(6)])
    state = dict(x=x, v=v, m=m, rho=rho, p=np.zeros(n), cs=np.full(n, 0.5), h=np.full(n, 0.13),
                 S=np.zeros((n, 3)))
    d = np.linalg.norm(x[:, None, :] - x[None, :, :], axis=2)
    i, j = np.nonzero(np.triu(d < 0.26, 1))
    return state, i.astype(np.int64), j.astype(np.int64)


def rates(rz, mass_split, s, pi, pj):
    n = s["x"].shape[0]
    a, du, drho, mu, L = (np.zeros((n, 2)), np.zeros(n), np.zeros(n), np.zeros(n),
                          np.zeros((n, 2, 2)))
    stress_pass(2, rz, STRAIN_RATE if rz else PLAIN, False, mass_split)(
        s["x"], s["v"], s["m"], s["rho"], s["p"], s["cs"], s["h"], s["S"], np.zeros((0, 3)),
        np.zeros(0), np.zeros((0, 2)), n, pi, pj, CUBIC_SPLINE, sigma("cubic_spline", 2), 1.0,
        2.0, 0.01, 4.0, 0.5, True, a, du, drho, mu, L)
    return a, du


@pytest.mark.unit
@pytest.mark.parametrize("rz", [False, True])
def test_pair_heating_conserves_energy_and_shares_by_mass(rz):
    s, pi, pj = contact(rz)
    heating = {}
    for split in (False, True):
        a, du = rates(rz, split, s, pi, pj)
        power = s["m"] * (du + np.sum(s["v"] * a, axis=1))   # d/dt of m (u + v^2/2)
        scale = np.sum(s["m"] * np.abs(du))
        assert scale > 0.0 and np.all(du >= 0.0)
        assert abs(power.sum()) < 1e-13 * scale
        heating[split] = du
    light, heavy = slice(0, 6), slice(6, 12)
    # the same viscous work either way (the momentum terms do not change), shared differently
    total = {k: np.sum(s["m"] * du) for k, du in heating.items()}
    assert total[True] == pytest.approx(total[False], rel=1e-12)
    # each heating pair joins a light and a heavy particle; in r-z each side's share carries
    # its ring weight r_pair/r, whose ratio is r_heavy/r_light = 1.1 here
    ring = 1.1 if rz else 1.0
    # half and half: the light particles heated RATIO times faster per unit mass
    ratio_half = heating[False][light].sum() / heating[False][heavy].sum()
    assert ratio_half == pytest.approx(RATIO * ring, rel=1e-9)
    # by mass: alike per unit mass
    ratio_mass = heating[True][light].sum() / heating[True][heavy].sum()
    assert ratio_mass == pytest.approx(ring, rel=1e-9)
