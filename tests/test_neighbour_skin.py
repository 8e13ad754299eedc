"""The kept pair list with a skin (neighbours/verlet.py, integrate/rates.py).

The pairs it hands to the sums must be exactly the set of a fresh search on the current
positions while its completeness test passes, and it must notice when that test fails.  On a
3D strength scene (the taylor3d benchmark rod, with walls, artificial stress and XSPH, set moving
fast so that lists are rebuilt several times): deterministic mode gives the same bits with and
without a skin, and the same bits on 2 ranks as on 1; the default mode agrees to round-off.
"""
import numpy as np
import pytest

from sphinx_py.driver import set_up
from sphinx_py.benchmark.strength_problems import taylor3d_raw
from sphinx_py.config.loader import validate
from sphinx_py.neighbours.cell_list import PairList
from sphinx_py.neighbours.verlet import VerletPairs
from sphinx_py.parallel.comm import Communicator

SUPPORT = 2.0


class _Rows:
    """The few members of Particles that VerletPairs reads."""

    def __init__(self, x, h):
        self.x, self.h = x, h
        self.n_owned, self.n_ghost = len(x), 0
        self.id = np.arange(len(x))


def _pair_set(pair_i, pair_j):
    return {(min(a, b), max(a, b)) for a, b in zip(pair_i.tolist(), pair_j.tolist())}


def test_kept_pairs_are_the_fresh_set_until_the_test_fails():
    rng = np.random.default_rng(5)
    n, skin = 3000, 0.2
    x = rng.uniform(0.0, 1.0, (n, 3))
    h = rng.uniform(0.03, 0.05, n)
    rows, comm = _Rows(x.copy(), h.copy()), Communicator.serial()
    verlet = VerletPairs(skin)
    assert not verlet.still_complete(rows, SUPPORT, comm)   # nothing built yet
    built = PairList()
    cand = built.build(rows.x, verlet.grow * rows.h, n, SUPPORT)
    verlet.keep(rows, *cand)
    moves = 0
    while verlet.still_complete(rows, SUPPORT, comm):
        fresh = _pair_set(*PairList().build(rows.x, rows.h, n, SUPPORT))
        assert _pair_set(*verlet.active(rows.x, rows.h, SUPPORT)) == fresh
        rows.x += rng.normal(scale=3e-4, size=(n, 3))
        rows.h *= rng.uniform(0.999, 1.002, n)
        moves += 1
    assert moves >= 3
    # the margin a step may use: 2 max d <= support min(h_b (1 + skin) - h)
    d = np.sqrt(((rows.x - x) ** 2).sum(axis=1)).max()
    assert 2 * d > SUPPORT * np.min(h * verlet.grow - rows.h)
    rows.id = rows.id[::-1].copy()   # a reordering always rebuilds
    verlet.keep(rows, *cand)
    rows.id = np.arange(n)
    assert not verlet.still_complete(rows, SUPPORT, comm)


@pytest.mark.parametrize("ndim", [1, 2, 3])
def test_kept_pairs_filter_to_the_brute_force_set_in_every_dimension(ndim):
    """The filter's loop per dimension, with ghost rows and a few large reaches: after a move
    within the skin, the kept pairs are brute_force_pairs of the new positions (no ghost-ghost
    pair, each pair once)."""
    from sphinx_py.neighbours.cell_list import brute_force_pairs
    rng = np.random.default_rng(20 + ndim)
    n, n_owned, skin = 600, 450, 0.2
    x = rng.random((n, ndim))
    h = np.full(n, 0.7 * n ** (-1.0 / ndim)) * rng.uniform(1.0, 1.3, n)
    h[rng.choice(n, 6, replace=False)] *= 8.0
    verlet = VerletPairs(skin)
    cand = PairList().build(x, verlet.grow * h, n_owned, SUPPORT)
    moved = x + rng.normal(scale=0.02 * h.min(), size=x.shape)
    kept = verlet_filter(verlet, cand, moved, h)
    assert len(kept) == len(set(kept)) and len(kept) < len(cand[0])
    assert set(kept) == brute_force_pairs(moved, h, n_owned, SUPPORT)


def verlet_filter(verlet, cand, x, h):
    rows = _Rows(x, h)
    verlet.keep(rows, *cand)
    pair_i, pair_j = verlet.active(x, h, SUPPORT)
    return [(min(a, b), max(a, b)) for a, b in zip(pair_i.tolist(), pair_j.tolist())]


def _rod(skin, deterministic, comm=None, steps=14):
    """taylor3d at about 1,000 particles, at 3 km/s onto its wall, a few steps."""
    raw = taylor3d_raw(1.0 / 64.0)
    raw["bodies"][0]["velocity"] = ["0 m/s", "0 m/s", "-3 km/s"]
    raw["physics"]["solid"] = {"artificial_stress": {"epsilon": 0.3}, "xsph": 0.5}
    raw["physics"]["smoothing"]["neighbour_skin"] = skin
    raw["parallel"] = {"deterministic": deterministic}
    comm = comm or Communicator()
    sim = set_up(validate(raw), comm)
    sim.integrator.start(sim.particles, sim.initial_pressure, sim.rates.materials)
    for _ in range(steps):
        sim.integrator.step(sim.particles, sim.control.next(sim.particles, np.inf))
    p = sim.particles
    names = ("id", "x", "v", "rho", "u", "h", "S")
    parts = comm.allgather({k: p.owned(k).copy() for k in names})
    state = {k: np.concatenate([q[k] for q in parts]) for k in names}
    order = np.argsort(state["id"])
    verlet = sim.rates.verlet
    return ({k: v[order] for k, v in state.items()},
            (verlet.builds, verlet.reuses) if verlet is not None else None)


@pytest.fixture(scope="module")
def no_skin():
    return {det: _rod(0.0, det)[0] for det in (True, False)}


@pytest.mark.slow
def test_deterministic_mode_gives_the_same_bits_with_a_skin(no_skin):
    state, (builds, reuses) = _rod(0.15, True)
    assert builds >= 2 and reuses >= 2, (builds, reuses)
    for name, column in no_skin[True].items():
        assert np.array_equal(column, state[name]), name


@pytest.mark.slow
def test_default_mode_agrees_to_round_off_with_a_skin(no_skin):
    state, (builds, reuses) = _rod(0.15, False)
    assert builds >= 2 and reuses >= 2, (builds, reuses)
    for name, column in no_skin[False].items():
        scale = np.abs(column).max()
        assert np.abs(column - state[name]).max() <= 1e-11 * scale, name


@pytest.mark.mpi
@pytest.mark.parallel(2)
def test_deterministic_skin_is_the_same_on_two_ranks():
    """Both ranks run the 2-rank scene with a skin, then each alone the 1-rank one without."""
    two, (builds, reuses) = _rod(0.15, True)
    assert builds >= 2 and reuses >= 2, (builds, reuses)
    one, _ = _rod(0.0, True, Communicator.serial())
    for name, column in one.items():
        assert np.array_equal(column, two[name]), name
