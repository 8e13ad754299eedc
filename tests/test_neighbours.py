"""Cell-list pairs against brute force: the same set, each pair once, no ghost-ghost pairs.

A pair (i, j) qualifies when |x_i - x_j| < support * max(h_i, h_j) and at least one of i, j is
owned (index < n_owned).
"""

import numpy as np
import pytest
from scipy.spatial import cKDTree

from sphinx_py.neighbours.cell_list import PairList, brute_force_pairs

pytestmark = pytest.mark.pairwise

SUPPORT = 2.0


def cell_list_pairs(x, h, n_owned, support=SUPPORT, capacity=16):
    """The pair list as a set of sorted tuples, after checking it holds no pair twice."""
    pair_i, pair_j = PairList(capacity).build(np.ascontiguousarray(x, float),
                                              np.ascontiguousarray(h, float), n_owned, support)
    assert len(pair_i) == len(pair_j)
    pairs = [(min(a, b), max(a, b)) for a, b in zip(pair_i.tolist(), pair_j.tolist())]
    assert all(a != b for a, b in pairs), "self pair"
    found = set(pairs)
    assert len(found) == len(pairs), f"{len(pairs) - len(found)} duplicate pairs"
    n = len(x)
    assert all(0 <= a < n and 0 <= b < n for a, b in found)
    assert all(a < n_owned or b < n_owned for a, b in found), "ghost-ghost pair"
    return found


def assert_same_pairs(found, reference):
    missing, extra = reference - found, found - reference
    assert not missing and not extra, (
        f"{len(missing)} missing (e.g. {sorted(missing)[:5]}), "
        f"{len(extra)} extra (e.g. {sorted(extra)[:5]}) of {len(reference)}")


def check(x, h, n_owned=None, support=SUPPORT):
    n_owned = len(x) if n_owned is None else n_owned
    reference = brute_force_pairs(np.asarray(x, float), np.asarray(h, float), n_owned, support)
    found = cell_list_pairs(x, h, n_owned, support)
    assert_same_pairs(found, reference)
    return found


def pair_keys(pair_i, pair_j, n):
    """Unordered pairs as sorted int64 keys min * n + max (duplicates kept)."""
    a, b = np.minimum(pair_i, pair_j), np.maximum(pair_i, pair_j)
    return np.sort(a.astype(np.int64) * n + b)


def kdtree_pair_keys(x, h, n_owned, support=SUPPORT):
    """Reference for large N: each particle's ball of its own reach from a k-d tree (a pair
    qualifies if either particle reaches the other), then the strict criterion."""
    n = len(x)
    tree = cKDTree(x)
    balls = tree.query_ball_point(x, r=support * h, return_sorted=False)
    lengths = np.array([len(b) for b in balls])
    i = np.repeat(np.arange(n), lengths)
    j = np.concatenate([np.asarray(b, np.int64) for b in balls])
    keep = i != j
    i, j = i[keep], j[keep]
    r2 = np.sum((x[i] - x[j]) ** 2, axis=1)
    reach = support * np.maximum(h[i], h[j])
    keep = (r2 < reach * reach) & ((i < n_owned) | (j < n_owned))
    return np.unique(pair_keys(i[keep], j[keep], n))


def test_brute_force_reference_itself():
    # 1D: 0 -- 1 -- 2.5 with h = 0.6, 0.6, 1.0: reaches 1.2, 1.2, 2.0
    x = np.array([[0.0], [1.0], [2.5]])
    h = np.array([0.6, 0.6, 1.0])
    assert brute_force_pairs(x, h, 3, SUPPORT) == {(0, 1), (1, 2)}   # |0-2| = 2.5 >= 2.0
    assert brute_force_pairs(x, h, 1, SUPPORT) == {(0, 1)}           # (1, 2) is ghost-ghost


@pytest.mark.parametrize("ndim", [1, 2, 3])
@pytest.mark.parametrize("seed", [0, 1])
def test_random_points_strongly_variable_h(ndim, seed):
    rng = np.random.default_rng(100 * ndim + seed)
    n = {1: 300, 2: 600, 3: 800}[ndim]
    x = rng.random((n, ndim))
    dx = n ** (-1.0 / ndim)
    h = 0.6 * dx * 10.0 ** rng.random(n)          # a factor 10 between the smallest and largest
    found = check(x, h)
    assert len(found) > 5 * n                       # a real test: many pairs, many not found


@pytest.mark.parametrize("ndim", [1, 2, 3])
def test_few_large_h_among_many_small(ndim):
    """A hot, rarefied blast centre: a few particles whose reach is 30 times the others'."""
    rng = np.random.default_rng(7 + ndim)
    n = 500
    x = rng.random((n, ndim))
    h = np.full(n, 0.4 * n ** (-1.0 / ndim))
    big = rng.choice(n, 5, replace=False)
    h[big] *= 30.0
    found = check(x, h)
    for b in big:   # each large particle reaches many small ones beyond their own reach
        assert sum(1 for pair in found if b in pair) > 20


@pytest.mark.parametrize("ndim", [1, 2, 3])
def test_large_reaches_among_owned_and_ghost_rows(ndim):
    """Particles with h 5-20 times the others' search all around (their own loop); among ghost
    rows too, where a large ghost takes only its owned partners, and with ties of large reaches
    (every third large one shares its h with another)."""
    rng = np.random.default_rng(40 + ndim)
    n = 700
    x = rng.random((n, ndim))
    h = np.full(n, 0.6 * n ** (-1.0 / ndim))
    big = rng.choice(n, 12, replace=False)
    h[big] *= rng.uniform(5.0, 20.0, len(big))
    h[big[::3]] = h[big[1::3]][: len(big[::3])]
    for n_owned in (n, 450, 1):
        found = check(x, h, n_owned)
        owned_big = [b for b in big if b < n_owned]
        for b in owned_big:   # a real test: each large owned particle has many pairs
            assert sum(1 for pair in found if b in pair) > 10


@pytest.mark.parametrize("ndim", [1, 2, 3])
def test_lattice_far_from_the_origin(ndim):
    """Dyadic lattice 2^20 away from the origin: distances of exactly the reach stay exact, and
    rows of cells beyond the reach are skipped with a margin that holds at large coordinates."""
    steps = {1: 30, 2: 14, 3: 8}[ndim]
    grid = np.stack(np.meshgrid(*[np.arange(steps)] * ndim, indexing="ij"), -1).reshape(-1, ndim)
    x = grid * 0.125 + 2.0 ** 20
    h = np.full(len(x), 0.375)
    h[::3] = 0.75
    found = check(x, h, len(x) * 2 // 3)
    assert len(found) > 5 * len(x)


def test_pair_order_does_not_depend_on_the_starting_capacity():
    """A full list counts on and is searched again in larger storage: the pairs and their order
    are those of a list that had room from the start."""
    rng = np.random.default_rng(13)
    x = rng.random((2000, 3))
    h = 0.6 * 2000 ** (-1.0 / 3.0) * 10.0 ** (0.5 * rng.random(2000))
    roomy = [a.copy() for a in PairList(10 ** 6).build(x, h, 1500, SUPPORT)]
    for capacity in (1, 1000, len(roomy[0]) - 1, len(roomy[0])):
        tight = PairList(capacity).build(x, h, 1500, SUPPORT)
        assert np.array_equal(tight[0], roomy[0]) and np.array_equal(tight[1], roomy[1])


@pytest.mark.parametrize("ndim", [1, 2, 3])
def test_clustered_points_with_far_outliers(ndim):
    """Sparse space: two dense clusters and outliers hundreds of cluster sizes away."""
    rng = np.random.default_rng(ndim)
    cluster_a = rng.normal(size=(150, ndim)) * 0.01
    cluster_b = 3.0 + rng.normal(size=(150, ndim)) * 0.01
    outliers = rng.normal(size=(12, ndim)) * 100.0
    outliers[1] = outliers[0] + 0.001                 # a pair of outliers next to each other
    x = np.concatenate([cluster_a, outliers, cluster_b])
    h = np.full(len(x), 0.002) * 10.0 ** rng.random(len(x))
    h[150:162] = 0.01                                 # outliers: reach 0.02, still far from all
    found = check(x, h)
    assert (150, 151) in found


def test_far_outlier_does_not_overflow_the_cell_grid():
    # Two neighbours with h = 10 um and a third particle 15 m away (a fragment of a debris cloud).
    x = np.array([[0.0, 0.0, 0.0], [1e-3, 0.0, 0.0], [1500.0, 1500.0, 1500.0]])
    h = np.full(3, 1e-3)
    assert cell_list_pairs(x, h, 3) == {(0, 1)}


@pytest.mark.parametrize("ndim", [1, 2, 3])
@pytest.mark.parametrize("two_h", [False, True])
def test_particles_exactly_on_cell_boundaries(ndim, two_h):
    """Dyadic coordinates on a grid of 1/8 of the reach (cells of the reach, or 1/2, 1/3, ...
    of it, have faces through grid points); every distance is exact, so distances of exactly
    the reach (excluded: the criterion is strict) are exact too."""
    steps = {1: 24, 2: 14, 3: 8}[ndim]
    grid = np.stack(np.meshgrid(*[np.arange(steps)] * ndim, indexing="ij"), -1).reshape(-1, ndim)
    x = grid * 0.125
    h = np.full(len(x), 0.375)            # reach 0.75 = 6 grid steps
    if two_h:
        h[::3] = 0.75                     # reach 1.5 = 12 grid steps
    found = check(x, h)
    # a pair at exactly the reach along an axis is not a pair; one grid step less is
    i0 = 0
    far = int(np.flatnonzero(np.all(grid == [6] + [0] * (ndim - 1), axis=1))[0])
    near = int(np.flatnonzero(np.all(grid == [5] + [0] * (ndim - 1), axis=1))[0])
    assert (i0, near) in found
    assert ((i0, far) in found) == two_h  # h[0] = 0.75 when two_h


@pytest.mark.parametrize("ndim", [1, 2, 3])
def test_ghost_rows_make_no_ghost_ghost_pairs(ndim):
    rng = np.random.default_rng(30 + ndim)
    n = 400
    x = rng.random((n, ndim))
    h = 0.7 * n ** (-1.0 / ndim) * 10.0 ** rng.random(n)
    for n_owned in (n, 250, 1, 0):
        found = check(x, h, n_owned)
        if n_owned == 0:
            assert found == set()
    # Ghosts interleaved in space with owned particles: the owned-ghost pairs are all there.
    everything = brute_force_pairs(x, h, n, SUPPORT)
    owned_or_mixed = {p for p in everything if p[0] < 250}
    assert cell_list_pairs(x, h, 250) == owned_or_mixed


def test_ghosts_outside_the_owned_box():
    """Mirror ghosts across a wall at x = 0 (the usual layout: owned first, then ghosts)."""
    rng = np.random.default_rng(5)
    owned = rng.random((300, 2))
    ghosts = owned[owned[:, 0] < 0.1] * [-1.0, 1.0]
    x = np.concatenate([owned, ghosts])
    h = np.full(len(x), 0.03)
    found = check(x, h, len(owned))
    assert any(b >= len(owned) for _, b in found)


@pytest.mark.parametrize("ndim", [1, 2, 3])
def test_single_particle(ndim):
    x = np.full((1, ndim), 0.5)
    assert cell_list_pairs(x, np.array([0.1]), 1) == set()


@pytest.mark.parametrize("ndim", [1, 2, 3])
def test_two_coincident_particles(ndim):
    x = np.full((2, ndim), 0.25)
    assert cell_list_pairs(x, np.array([0.1, 0.1]), 2) == {(0, 1)}
    assert cell_list_pairs(x, np.array([0.1, 0.1]), 1) == {(0, 1)}


@pytest.mark.parametrize("ndim", [1, 2, 3])
def test_all_particles_coincident_and_one_apart(ndim):
    x = np.zeros((6, ndim))
    x[5, 0] = 10.0
    found = check(x, np.full(6, 0.5))
    assert found == {(a, b) for a in range(5) for b in range(a + 1, 5)}


def test_no_particles():
    pair_i, pair_j = PairList().build(np.zeros((0, 3)), np.zeros(0), 0, SUPPORT)
    assert len(pair_i) == len(pair_j) == 0


def test_pair_list_is_reusable_and_grows():
    rng = np.random.default_rng(11)
    pairs = PairList(capacity=4)
    x_small = rng.random((50, 2))
    first = {tuple(sorted(p)) for p in zip(*[a.tolist() for a in
                                             pairs.build(x_small, np.full(50, 0.05), 50, SUPPORT)])}
    assert first == brute_force_pairs(x_small, np.full(50, 0.05), 50, SUPPORT)
    x_big = rng.random((500, 2))
    h_big = np.full(500, 0.08)
    pair_i, pair_j = pairs.build(x_big, h_big, 500, SUPPORT)
    assert pairs.count == len(pair_i) > 4
    found = {(min(a, b), max(a, b)) for a, b in zip(pair_i.tolist(), pair_j.tolist())}
    assert found == brute_force_pairs(x_big, h_big, 500, SUPPORT)
    # and back to a smaller problem in the grown storage
    pair_i, _ = pairs.build(x_small, np.full(50, 0.05), 50, SUPPORT)
    assert len(pair_i) == len(first)


def test_support_other_than_two():
    rng = np.random.default_rng(12)
    x = rng.random((300, 3))
    h = 0.05 * 10.0 ** rng.random(300)
    check(x, h, support=3.0)
    check(x, h, support=1.0)


@pytest.mark.slow
def test_large_3d_against_kdtree():
    rng = np.random.default_rng(2024)
    n = 20_000
    x = rng.random((n, 3))
    x[: n // 4] *= 0.3                         # a denser corner
    # a factor 10 in h, most particles near the small end (as around a blast)
    h = 0.35 * n ** (-1.0 / 3.0) * 10.0 ** (rng.random(n) ** 3)
    n_owned = 17_000                           # the last rows are ghosts
    reference = kdtree_pair_keys(x, h, n_owned)
    pair_i, pair_j = PairList(1024).build(x, h, n_owned, SUPPORT)
    found = pair_keys(pair_i, pair_j, n)
    assert len(reference) > 10 * n
    assert np.all(pair_i != pair_j)
    assert np.all(np.diff(found) > 0), "duplicate pairs"
    assert np.all((pair_i < n_owned) | (pair_j < n_owned)), "ghost-ghost pair"
    assert len(found) == len(reference)
    assert np.array_equal(found, reference)


@pytest.mark.unit
@pytest.mark.parametrize("ndim", [1, 2, 3])
def test_the_common_reach_spans_exactly_its_cells(ndim):
    """The search's span (as _fill_pairs computes it) is CELLS_PER_REACH cells for every reach:
    a span of one more cell finds the same pairs at twice the cost in 3D."""
    from sphinx_py.neighbours.cell_list import CELLS_PER_REACH, cell_side
    for reach in np.random.default_rng(7).uniform(1e-4, 10.0, 20000):
        side = cell_side(reach, ndim)
        span = int(reach / side)
        if span * side < reach:
            span += 1
        assert span == CELLS_PER_REACH[ndim], reach
