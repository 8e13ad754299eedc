"""A pair list kept over several evaluations (a Verlet list with a skin).

The cell search (cell_list.py) runs with every reach support * h_i widened by the factor
1 + skin; the candidate pairs it lists are kept, with the positions and smoothing lengths of that
build, while no pair can have come within its kernel support without being a candidate.  Each
evaluation then filters the candidates with the search's own test, |x_i - x_j| < support *
max(h_i, h_j), in the same floating-point arithmetic, so the pair SET is exactly the one a fresh
search would return; only its order differs (the deterministic order of parallel/ordering.py is
taken once at the build and the filter keeps it, so deterministic runs do not change by a bit).

When is the list still complete?  A candidate is every pair with r_b < support max(h_b,i,
h_b,j) (1 + skin) at the build.  A pair within support now has r_b <= r + d_i + d_j (d: the
displacements since the build), and max(h_b (1 + skin)) - max(h) >= min over the pair of the
margin m = h_b (1 + skin) - h.  So the list is complete while 2 max d <= support min m over all
particles of all ranks (one allreduce).  Halo and wall ghosts are the same particles, moved by
the same displacements (a mirror is an isometry), and were chosen out to the widened reach, so
they are covered too; a change of the owned rows (migration, a reordering, a restart) or of the
ghost count always rebuilds.
"""
from __future__ import annotations

import numba as nb
import numpy as np

from .cell_list import PAIR_INDEX


@nb.njit(cache=True)
def _active_pairs(x, h, support, cand_i, cand_j, out_i, out_j):
    """Candidates within support * max(h_i, h_j): the test of cell_list._fill_pairs, bit for bit
    (the squared difference does not depend on the sign of x_i - x_j).  As there, no branch on
    the test (each candidate is written at count, which moves on if it passes: count <= p, so
    out_i needs only the candidates' length), and unsigned indices; ndim is the same
    for the whole loop, which LLVM compiles once per dimension."""
    ndim = x.shape[1]
    if out_i.size < cand_i.size or out_j.size < cand_i.size:
        raise ValueError("active pair storage shorter than the candidates")
    count = 0
    for p in range(cand_i.size):
        a, b = cand_i[p], cand_j[p]
        i, j = np.uint64(a), np.uint64(b)
        limit = max(support * h[i], support * h[j])
        d_x = x[i, 0] - x[j, 0]
        r2 = d_x * d_x
        if ndim > 1:
            d_y = x[i, 1] - x[j, 1]
            r2 += d_y * d_y
        if ndim > 2:
            d_z = x[i, 2] - x[j, 2]
            r2 += d_z * d_z
        out_i[np.uint64(count)] = a
        out_j[np.uint64(count)] = b
        count += r2 < limit * limit
    return count


@nb.njit(cache=True)
def _drift(x, x_build, h, h_build, n, grow):
    """(largest displacement since the build, smallest margin h_build * grow - h) of rows < n."""
    ndim = x.shape[1]
    d2_max = 0.0
    margin = np.inf
    for i in range(n):
        d2 = 0.0
        for k in range(ndim):
            d = x[i, k] - x_build[i, k]
            d2 += d * d
        d2_max = max(d2_max, d2)
        margin = min(margin, h_build[i] * grow - h[i])
    return np.sqrt(d2_max), margin


class VerletPairs:
    """Candidates and the state of their build; `skin` is the relative widening of the reach."""

    def __init__(self, skin: float):
        if not skin > 0.0:
            raise ValueError(f"a kept pair list needs a skin > 0, got {skin}")
        self.skin = float(skin)
        self.grow = 1.0 + self.skin
        self.cand_i = self.cand_j = None
        self.active_i = np.empty(0, PAIR_INDEX)
        self.active_j = np.empty(0, PAIR_INDEX)
        self._ids = None
        self._x = self._h = None
        self._rows = (-1, -1)
        self.builds = self.reuses = 0

    def invalidate(self) -> None:
        self._ids = None

    def still_complete(self, particles, support: float, comm) -> bool:
        """Collective: True on every rank iff the kept list holds every pair on every rank."""
        n = particles.n_owned
        stale = (self._ids is None or self._rows != (n, particles.n_ghost)
                 or not np.array_equal(self._ids, particles.id[:n]))
        d_max, margin = 0.0, np.inf
        if not stale:
            d_max, margin = _drift(particles.x, self._x, particles.h, self._h, n, self.grow)
        worst = comm.allreduce_array(np.array([1.0 if stale else 0.0, d_max, -margin]), "max")
        return bool(worst[0] == 0.0 and 2.0 * worst[1] <= support * -worst[2])

    def keep(self, particles, cand_i, cand_j) -> None:
        """The candidates of a build (already in their final order), and its state."""
        n = particles.n_owned
        # the search's own buffers: nothing writes them before the next build
        self.cand_i, self.cand_j = cand_i, cand_j
        self._ids = particles.id[:n].copy()
        self._x = particles.x[:n].copy()
        self._h = particles.h[:n].copy()
        self._rows = (n, particles.n_ghost)
        if self.active_i.size < cand_i.size:
            self.active_i = np.empty(cand_i.size, PAIR_INDEX)
            self.active_j = np.empty(cand_i.size, PAIR_INDEX)
        self.builds += 1

    def active(self, x, h, support: float):
        count = _active_pairs(x, h, support, self.cand_i, self.cand_j, self.active_i,
                              self.active_j)
        return self.active_i[:count], self.active_j[:count]

    @property
    def nbytes(self) -> int:
        """Kept arrays: candidates and active pairs (8 B a pair each), build positions and h."""
        rows = 0 if self._x is None else self._x.size + self._h.size + self._ids.size
        pairs = self.active_i.size + (0 if self.cand_i is None else self.cand_i.size)
        return 2 * self.active_i.itemsize * pairs + 8 * rows
