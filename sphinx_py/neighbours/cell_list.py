"""Neighbour pairs by cell lists over owned + ghost particles, with variable smoothing lengths.

A pair (i, j) is listed once when |x_i - x_j| < support * max(h_i, h_j), the gather-scatter
criterion that the symmetrised kernel of physics/hydro.py needs; pairs of two ghosts are left
out (no owned particle needs them).  Each particle searches the cells within its own reach
support * h_i, so cells are sized by the median h and a few particles with a large h (the hot,
rarefied centre of a blast) cost only their own search, not a coarse grid for everyone.  The
grid is dense but capped at about four cells per particle: sparse scenes get larger cells.
A pair found from both sides is kept once, from its lower index.

The candidate loop is most of the cost (3D: some 3 candidates per stored pair, in runs of about
5 along a row of cells), so it is kept short: positions one array per axis, no branch on the
test (each candidate is written at the end of the list, which moves on only if it passes),
unsigned indices (no negative-index wraparound), and the rare cases (a particle beyond the common
reach, a list that is full) in loops of their own.  Rows of cells that lie wholly beyond the
reach are skipped.  None of this changes which pairs are listed or their order.  Not done, as
measured slower: trimming the cells at a row's ends beyond the reach (a quarter fewer
candidates in 3D, but on a lattice every run had the same length, which the branch predictor
learns, and trimmed runs do not), and a vectorised test followed by a compaction (runs too short).
"""
from __future__ import annotations

import numba as nb
import numpy as np


# Row indices of a pair in 4 bytes each: the pair list is the largest array of a 3D run (some
# 40 stored pairs a particle), and a rank holds far fewer than 2^31 rows.
PAIR_INDEX = np.int32


OWNED, SMALL = np.uint8(1), np.uint8(2)   # a candidate's flags in _fill_pairs: owned, within
                                          # the common reach


@nb.njit(cache=True, inline="always")
def _cell(x, lower, side, dims):
    """Cell index of one coordinate along one axis (the last cell takes the upper edge)."""
    return min(int((x - lower) / side), dims - 1)


@nb.njit(cache=True, inline="always")
def _gap2(c, c_s, lower, side, x_s):
    """Squared gap along one axis between x_s (in cell c_s) and cell c, 0 for c_s itself."""
    if c < c_s:
        g = x_s - (lower + (c + 1) * side)
    elif c > c_s:
        g = (lower + c * side) - x_s
    else:
        return 0.0
    return g * g if g > 0.0 else 0.0


@nb.njit(cache=True)
def _fill_pairs(x, h, n_owned, support, side, common_reach, max_cells, pair_i, pair_j):
    n, ndim = x.shape
    capacity = pair_i.size
    if n == 0:
        return 0, 0
    # the grid has three axes whatever ndim: the missing ones are one cell wide, so a single
    # pair of row loops below serves 1D, 2D and 3D
    lower = np.zeros(3)
    upper = np.zeros(3)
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
    dims = np.ones(3, np.int64)
    while True:
        cells = 1.0  # counted in floating point: a far outlier must not overflow int64
        for k in range(ndim):
            cells *= (upper[k] - lower[k]) / side + 1.0
        if cells <= max_cells:
            break
        side *= max(1.25, (cells / max_cells) ** (1.0 / ndim))
    total = 1
    scale = 0.0
    for k in range(ndim):
        dims[k] = int((upper[k] - lower[k]) / side) + 1
        total *= dims[k]
        scale = max(scale, abs(lower[k]), abs(upper[k]))
    keys = np.empty(n, np.int64)
    # counts[c] ends as the first cell-sorted place of cell c (and counts[total] = n): each
    # cell counted two places up, summed, then each placement moves its cell's start one up
    counts = np.zeros(total + 2, np.int64)
    for i in range(n):
        key = 0
        for k in range(ndim - 1, -1, -1):
            key = key * dims[k] + _cell(x[i, k], lower[k], side, dims[k])
        keys[i] = key
        counts[key + 2] += 1
    for c in range(total):
        counts[c + 2] += counts[c + 1]
    order = np.empty(n, PAIR_INDEX)
    for i in range(n):
        order[counts[keys[i] + 1]] = i
        counts[keys[i] + 1] += 1
    # positions (one contiguous array per axis), reaches and flags in cell order: the candidate
    # loop then reads memory in sequence, whatever the order of the particles
    xs = np.empty((ndim, n))
    reach = np.empty(n)
    flags = np.empty(n, np.uint8)   # OWNED | SMALL (within the common reach)
    slot = keys   # the keys are done with: reused as each row's place in cell order
    for s in range(n):
        i = order[s]
        slot[i] = s
        reach[s] = support * h[i]
        flags[s] = (OWNED if i < n_owned else 0) | (SMALL if reach[s] <= common_reach else 0)
        for k in range(ndim):
            xs[k, s] = x[i, k]
    x_0, x_1, x_2 = xs[0], xs[min(1, ndim - 1)], xs[min(2, ndim - 1)]
    dims_x, dims_y, dims_z = dims[0], dims[1], dims[2]
    count = 0
    # Particles are visited in row order, not cell order: a particle's pairs come out together
    # and in row order, so that when the rows follow a space-filling curve (driver.py,
    # parallel/migrate.py) the pair passes sweep memory nearly in sequence, i and j alike.
    # Which pairs each particle takes depends on its cell-order index s only, not on when it is
    # visited, so the pair set is the same as in a cell-order sweep.
    for here in range(n):
        s = slot[here]
        reach_s = reach[s]
        owned_s = (flags[s] & OWNED) != 0
        # in the hot loop below, the flags a candidate needs: within the common reach (a larger
        # one takes the pair in its own search), and owned if s is not
        want = SMALL if owned_s else SMALL | OWNED
        s_x, s_y, s_z = x_0[s], x_1[s], x_2[s]   # s_y, s_z unused below 2D, 3D
        cx = _cell(s_x, lower[0], side, dims_x)   # s's cell, by the arithmetic of its key
        cy = _cell(s_y, lower[1], side, dims_y) if ndim > 1 else 0
        cz = _cell(s_z, lower[2], side, dims_z) if ndim > 2 else 0
        # Particles within the common reach look only forward (cell-sorted order): each pair of
        # two such particles is then tested once.  A particle with a larger reach searches all
        # around and takes every pair it is part of (with another large one, the larger reach
        # takes it, ties to the lower index), so nothing is missed and nothing counted twice.
        large = reach_s > common_reach
        outer = max(reach_s, common_reach)   # no pair s takes is longer
        span = int(outer / side)
        if span * side < outer:
            span += 1
        x_low, x_high = max(cx - span, 0), min(cx + span, dims_x - 1)
        y_low, y_high = max(cy - span, 0), min(cy + span, dims_y - 1)
        z_low, z_high = max(cz - span, 0), min(cz + span, dims_z - 1)
        # a row of cells whose gap to s exceeds outer holds no pair: skipped.  The margin is far
        # above the rounding of the cell edges, so no row with a pair is ever skipped
        wide = outer * (1.0 + 1e-9) + 1e-12 * scale
        wide2 = wide * wide
        own_row = cz * dims_y + cy
        first_count = count
        # Cells along x are consecutive keys, so each row (y, z) of the search box is one
        # contiguous run of cell-sorted particles; rows are walked in key order.  Forward only:
        # rows before s's own start after s (a row below in z, or before in y on s's z).
        for z in range(z_low if large else cz, z_high + 1):
            gap2_z = _gap2(z, cz, lower[2], side, s_z)
            for y in range(y_low if large or z > cz else cy, y_high + 1):
                if gap2_z + _gap2(y, cy, lower[1], side, s_y) >= wide2:
                    continue
                row = z * dims_y + y
                base = np.uint64(row * dims_x)
                first = counts[base + np.uint64(x_low)]
                last = counts[base + np.uint64(x_high + 1)]
                if not large and row == own_row:
                    first = max(first, s + 1)
                if large:
                    count = _large_run(s, first, last, xs, reach, flags, order, pair_j, count)
                elif count + (last - first) <= capacity:
                    # the hot loop: no branch on the test (a third of the candidates pass):
                    # each candidate is written at count, which moves on if it passes; unsigned
                    # indices spare the negative-index wraparound.  One loop per dimension: a
                    # single loop with `if ndim > 1` terms (which the filter in verlet.py uses)
                    # measured 2-8% slower here in 2D, this being the search's hot loop
                    a, b = np.uint64(first), np.uint64(last)
                    if ndim == 3:
                        for t in range(a, b):
                            reach_t = reach[t]
                            limit = max(reach_s, reach_t)
                            d_x = s_x - x_0[t]
                            d_y = s_y - x_1[t]
                            d_z = s_z - x_2[t]
                            r2 = d_x * d_x + d_y * d_y + d_z * d_z
                            pair_j[np.uint64(count)] = order[t]
                            count += (r2 < limit * limit) & ((flags[t] & want) == want)
                    elif ndim == 2:
                        for t in range(a, b):
                            reach_t = reach[t]
                            limit = max(reach_s, reach_t)
                            d_x = s_x - x_0[t]
                            d_y = s_y - x_1[t]
                            r2 = d_x * d_x + d_y * d_y
                            pair_j[np.uint64(count)] = order[t]
                            count += (r2 < limit * limit) & ((flags[t] & want) == want)
                    else:
                        for t in range(a, b):
                            reach_t = reach[t]
                            limit = max(reach_s, reach_t)
                            d_x = s_x - x_0[t]
                            r2 = d_x * d_x
                            pair_j[np.uint64(count)] = order[t]
                            count += (r2 < limit * limit) & ((flags[t] & want) == want)
                else:   # the list is full: count on, the caller grows it and searches again
                    for t in range(first, last):
                        reach_t = reach[t]
                        if (flags[t] & want) != want:
                            continue
                        limit = max(reach_s, reach_t)
                        r2 = 0.0
                        for k in range(ndim):
                            d = xs[k, s] - xs[k, t]
                            r2 += d * d
                        if r2 < limit * limit:
                            if count < capacity:
                                pair_j[count] = order[t]
                            count += 1
        for p in range(first_count, min(count, capacity)):
            pair_i[p] = here
    return count, total


@nb.njit(cache=True)
def _large_run(s, first, last, xs, reach, flags, order, pair_j, count):
    """The pairs of a particle beyond the common reach in one run of candidates t: all but
    those a larger-reach t (ties: the lower index) takes in its own search.  Up to a tenth of
    the particles take this loop (a blast's hot centre), so it is branch-free too."""
    ndim = xs.shape[0]
    reach_s, flags_s, u_s = reach[s], flags[s], np.uint64(s)
    if count + (last - first) > pair_j.size:   # the list is full: count on, store what fits
        for t in range(first, last):
            if t == s or not ((flags_s | flags[t]) & OWNED):
                continue
            reach_t = reach[t]
            if not (flags[t] & SMALL) and (reach_t > reach_s or (reach_t == reach_s and t < s)):
                continue  # t's own search takes this pair
            limit = max(reach_s, reach_t)
            r2 = 0.0
            for k in range(ndim):
                d = xs[k, s] - xs[k, t]
                r2 += d * d
            if r2 < limit * limit:
                if count < pair_j.size:
                    pair_j[count] = order[t]
                count += 1
        return count
    for t in range(np.uint64(first), np.uint64(last)):
        reach_t, flags_t = reach[t], flags[t]
        limit = max(reach_s, reach_t)
        r2 = 0.0
        for k in range(ndim):
            d = xs[k, u_s] - xs[k, t]
            r2 += d * d
        # s takes the pair unless t is large too with a larger reach (ties: the lower index)
        mine = (((flags_t & SMALL) != 0) | (reach_t < reach_s)
                | ((reach_t == reach_s) & (t > u_s)))
        pair_j[np.uint64(count)] = order[t]
        count += ((r2 < limit * limit) & mine & (t != u_s)
                  & (((flags_s | flags_t) & OWNED) != 0))
    return count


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
        # the rows' places) and reach (8 B each), order (4 B) and the flags (1 B); per grid
        # cell its start (8 B)
        self.temporary_bytes = len(h) * (8 * ndim + 21) + 8 * (cells + 2)
        return self.pair_i[:count], self.pair_j[:count]


def brute_force_pairs(x: np.ndarray, h: np.ndarray, n_owned: int, support: float) -> set:
    """Reference for the tests: every qualifying pair, as a set of sorted tuples."""
    n = len(x)
    d = np.linalg.norm(x[:, None, :] - x[None, :, :], axis=2)
    reach = support * np.maximum(h[:, None], h[None, :])
    i, j = np.nonzero(np.triu(d < reach, k=1))
    keep = (i < n_owned) | (j < n_owned)
    return {(int(a), int(b)) for a, b in zip(i[keep], j[keep]) if a < n and b < n}
