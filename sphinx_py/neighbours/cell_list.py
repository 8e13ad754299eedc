"""Neighbour pairs by cell lists over owned + ghost particles, with variable smoothing lengths.

A pair (i, j) is listed once when |x_i - x_j| < support * max(h_i, h_j), the gather-scatter
criterion that the symmetrised kernel of physics/hydro.py needs; pairs of two ghosts are left
out (no owned particle needs them).  Each particle searches the cells within its own reach
support * h_i, so cells are sized by the median h and a few particles with a large h (the hot,
rarefied centre of a blast) cost only their own search, not a coarse grid for everyone.  The
grid is dense but capped at about four cells per particle: sparse scenes get larger cells.
A pair found from both sides is kept once, from its lower index.
"""
from __future__ import annotations

import numba as nb
import numpy as np


@nb.njit(cache=True, inline="always")
def _cell(x, lower, side, dims):
    """Cell index of one coordinate along one axis (the last cell takes the upper edge)."""
    return min(int((x - lower) / side), dims - 1)


@nb.njit(cache=True)
def _fill_pairs(x, h, n_owned, support, side, common_reach, max_cells, pair_i, pair_j):
    n, ndim = x.shape
    capacity = pair_i.size
    if n == 0:
        return 0, 0
    lower = np.empty(ndim)
    upper = np.empty(ndim)
    for k in range(ndim):
        lower[k] = x[0, k]
        upper[k] = x[0, k]
    for i in range(n):
        if not np.isfinite(h[i]) or h[i] <= 0.0:
            return -1 - i, 0
        for k in range(ndim):
            if not np.isfinite(x[i, k]):
                return -1 - i, 0
            lower[k] = min(lower[k], x[i, k])
            upper[k] = max(upper[k], x[i, k])
    if not np.isfinite(side) or side <= 0.0:
        return -1 - n, 0
    # a dense grid of at most max_cells cells: sparse scenes get larger cells, never a huge grid;
    # each pass grows the cells by at least 1.25, so a finite extent ends this in a few passes
    dims = np.empty(ndim, np.int64)
    while True:
        cells = 1.0  # counted in floating point: a far outlier must not overflow int64
        for k in range(ndim):
            cells *= (upper[k] - lower[k]) / side + 1.0
        if cells <= max_cells:
            break
        side *= max(1.25, (cells / max_cells) ** (1.0 / ndim))
    total = 1
    for k in range(ndim):
        dims[k] = int((upper[k] - lower[k]) / side) + 1
        total *= dims[k]
    keys = np.empty(n, np.int64)
    counts = np.zeros(total + 1, np.int64)
    for i in range(n):
        key = 0
        for k in range(ndim - 1, -1, -1):
            key = key * dims[k] + _cell(x[i, k], lower[k], side, dims[k])
        keys[i] = key
        counts[key + 1] += 1
    for c in range(total):
        counts[c + 1] += counts[c]
    start = counts[:-1].copy()
    order = np.empty(n, np.int64)
    for i in range(n):
        order[start[keys[i]]] = i
        start[keys[i]] += 1
    # positions and reaches copied into cell order: the candidate loop then reads memory in
    # sequence, whatever the order of the particles themselves
    xs = np.empty((n, ndim))
    reach = np.empty(n)
    owned = np.empty(n, np.bool_)
    slot = keys   # the keys are done with: reused as each row's place in cell order
    for s in range(n):
        i = order[s]
        slot[i] = s
        reach[s] = support * h[i]
        owned[s] = i < n_owned
        for k in range(ndim):
            xs[s, k] = x[i, k]
    low = np.empty(ndim, np.int64)
    high = np.empty(ndim, np.int64)
    cell = np.empty(ndim, np.int64)
    cs = np.empty(ndim, np.int64)
    count = 0
    # Particles are visited in row order, not cell order: a particle's pairs come out together
    # and in row order, so that when the rows follow a space-filling curve (driver.py,
    # parallel/migrate.py) the pair passes sweep memory nearly in sequence, i and j alike.
    # Which pairs each particle takes depends on its cell-order index s only, not on when it is
    # visited, so the pair set is the same as in a cell-order sweep.
    for here in range(n):
        s = slot[here]
        reach_s = reach[s]
        for k in range(ndim):   # s's cell, by the arithmetic of its key above
            cs[k] = _cell(xs[s, k], lower[k], side, dims[k])
        # Particles within the common reach look only forward (cell-sorted order): each pair of
        # two such particles is then tested once.  A particle with a larger reach searches all
        # around and takes every pair it is part of (with another large one, the larger reach
        # takes it, ties to the lower index), so nothing is missed and nothing counted twice.
        large = reach_s > common_reach
        span = int(max(reach_s, common_reach) / side)
        if span * side < max(reach_s, common_reach):
            span += 1
        own_row = 0
        for k in range(ndim):
            low[k] = max(cs[k] - span, 0)
            high[k] = min(cs[k] + span, dims[k] - 1)
            cell[k] = low[k]
        for k in range(ndim - 1, 0, -1):
            own_row = own_row * dims[k] + cs[k]
        # Cells along axis 0 are consecutive keys, so each row of the search box is one
        # contiguous run of cell-sorted particles; the odometer walks the other axes in key order.
        while True:
            row = 0
            for k in range(ndim - 1, 0, -1):
                row = row * dims[k] + cell[k]
            first, last = counts[row * dims[0] + low[0]], counts[row * dims[0] + high[0] + 1]
            if not large:
                if row < own_row:
                    first = last
                elif row == own_row:
                    first = max(first, s + 1)
            for t in range(first, last):
                if t == s or not (owned[s] or owned[t]):
                    continue
                reach_t = reach[t]
                t_large = reach_t > common_reach
                if t_large and (not large or reach_t > reach_s or (reach_t == reach_s and t < s)):
                    continue  # t's own search takes this pair
                limit = max(reach_s, reach_t)
                r2 = 0.0
                for k in range(ndim):
                    d = xs[s, k] - xs[t, k]
                    r2 += d * d
                if r2 >= limit * limit:
                    continue
                if count < capacity:
                    pair_i[count] = here
                    pair_j[count] = order[t]
                count += 1
            k = 1
            while k < ndim:
                cell[k] += 1
                if cell[k] <= high[k]:
                    break
                cell[k] = low[k]
                k += 1
            if k >= ndim:
                break
    return count, total


CELLS_PER_REACH = {1: 2.0, 2: 2.0, 3: 3.0}


def cell_side(common_reach: float, ndim: int) -> float:
    """A hair wider than reach / k, so that k cells span the common reach: in 3D, (reach / 3) * 3
    rounds below the reach for about one reach in twelve, and the search box of every particle
    then grew from 7^3 to 9^3 cells, doubling the search's cost at the particle counts that fell
    that way (benchmark/per_n.py: 3e5 particles of taylor3d)."""
    return common_reach / CELLS_PER_REACH[ndim] * (1.0 + 1e-12)


class NonFiniteGeometry(ValueError):
    """A row with a NaN/inf coordinate or a non-positive smoothing length reached the pair
    search (the integrator's state check should have stopped the run before)."""

    def __init__(self, row: int):
        self.row = row
        super().__init__(f"row {row} has a non-finite position or a non-positive or non-finite "
                         "smoothing length: no neighbour search is possible")


# Row indices of a pair in 4 bytes each: the pair list is the largest array of a 3D run (some
# 40 stored pairs a particle), and a rank holds far fewer than 2^31 rows.
PAIR_INDEX = np.int32


class PairList:
    """Reusable pair storage; grows when a step needs more pairs than before."""

    def __init__(self, capacity: int = 1024):
        self.pair_i = np.empty(capacity, PAIR_INDEX)
        self.pair_j = np.empty(capacity, PAIR_INDEX)
        self.count = 0
        self.temporary_bytes = 0

    def build(self, x: np.ndarray, h: np.ndarray, n_owned: int, support: float):
        if len(h) == 0:
            self.count = 0
            return self.pair_i[:0], self.pair_j[:0]
        # Cells are a fraction of the typical reach (fewer candidates per found pair, measured
        # best: 1/2 in 1D and 2D, 1/3 in 3D); particles with a much larger h search more cells.
        ndim = x.shape[1]
        if len(h) >= 2 ** 31:
            raise ValueError(f"{len(h)} rows on one rank: pair indices are 32-bit, use more ranks")
        # the common reach covers 90% of the particles, so only the rest search all around
        common_reach = support * float(np.percentile(h, 90))
        side = cell_side(common_reach, ndim)
        max_cells = 4 * len(h) + 64
        while True:
            count, cells = _fill_pairs(x, h, n_owned, support, side, common_reach, max_cells,
                                       self.pair_i, self.pair_j)
            if count < 0:
                raise NonFiniteGeometry(-1 - count)
            if count <= self.pair_i.size:
                break
            self.pair_i = np.empty(int(1.2 * count) + 64, PAIR_INDEX)
            self.pair_j = np.empty_like(self.pair_i)
        self.count = count
        # what _fill_pairs allocates: per row the positions in cell order, keys (reused as
        # the rows' places), order, reach (8 B each) and the owned flag; per grid cell the
        # counts and starts
        self.temporary_bytes = len(h) * (8 * ndim + 25) + 16 * cells
        return self.pair_i[:count], self.pair_j[:count]


def brute_force_pairs(x: np.ndarray, h: np.ndarray, n_owned: int, support: float) -> set:
    """Reference for the tests: every qualifying pair, as a set of sorted tuples."""
    n = len(x)
    d = np.linalg.norm(x[:, None, :] - x[None, :, :], axis=2)
    reach = support * np.maximum(h[:, None], h[None, :])
    i, j = np.nonzero(np.triu(d < reach, k=1))
    keep = (i < n_owned) | (j < n_owned)
    return {(int(a), int(b)) for a, b in zip(i[keep], j[keep]) if a < n and b < n}
