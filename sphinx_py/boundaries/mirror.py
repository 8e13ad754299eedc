"""Reflecting walls by ghost (mirror) particles (Stellingwerf 1989, boundary-condition tests).

Every particle within reach of a wall gets a mirror image: x' = 2c - x along the wall's axis,
the normal velocity reversed, every scalar copied.  Walls are applied one after another to owned
and earlier ghosts alike, so a corner of two walls gets the doubly mirrored images it needs.
A ghost is stored as (origin, sign, offset): x_g = sign * x_origin + offset, v_g = sign * v_origin.
"""
from __future__ import annotations

import numpy as np

from ..fields import GHOST, TENSOR_AXES

AXIS = {"x": 0, "y": 1, "z": 2}


class Wall:
    def __init__(self, axis: int, position: float, low: bool):
        self.axis, self.position, self.low = axis, position, low

    @classmethod
    def from_deck(cls, wall):
        return cls(AXIS[wall.axis], wall.position, wall.side == "low")


def walls_for(deck) -> list[Wall]:
    walls = [Wall.from_deck(w) for w in deck.domain.walls]
    if deck.domain.geometry in ("spherical", "axisymmetric"):
        walls.insert(0, Wall(0, 0.0, True))  # the centre / the axis reflects: r -> -r
    return walls


def reflect(sign: np.ndarray, offset: np.ndarray, wall: Wall) -> None:
    """Follow the transforms x -> sign * x + offset (one, or rows of them) by the mirror in
    `wall`, x' = 2c - x along its axis, in place.  The code's one mirror arithmetic: the ghosts
    are built with it and the deterministic pair order (parallel/ordering.py) recognises a
    ghost's transform by comparing bits with a table made with it."""
    sign[..., wall.axis] *= -1.0
    offset[..., wall.axis] = 2.0 * wall.position - offset[..., wall.axis]


def image_transforms(walls: list[Wall], ndim: int):
    """(mask, sign, offset) of the image in every non-empty subset of `walls` (bit w of mask:
    walls[w]), the walls applied in list order as MirrorGhosts.build applies them."""
    for mask in range(1, 2 ** len(walls)):
        sign, offset = np.ones(ndim), np.zeros(ndim)
        for w, wall in enumerate(walls):
            if mask >> w & 1:
                reflect(sign, offset, wall)
        yield mask, sign, offset


def tensor_signs(sign: np.ndarray, kind: str) -> np.ndarray:
    """Mirror signs of the stored components of a tensor field: component (a, b, ...) of a
    ghost is sign_a sign_b ... times its origin's (an off-diagonal component flips across a
    wall)."""
    axes = TENSOR_AXES[kind][sign.shape[1]]
    return np.stack([np.prod(sign[:, list(component)], axis=1) for component in axes], axis=1)


class MirrorGhosts:
    """The wall ghosts of one step, refreshed from their origins between passes (a ghost
    source, boundaries/ghost_source.py)."""

    pairs_shared = False   # a pair with a wall ghost is computed on this rank only

    def __init__(self, walls: list[Wall], ndim: int):
        self.walls, self.ndim = walls, ndim
        self.origin = np.zeros(0, np.int64)
        self.sign = np.ones((0, ndim))
        self.offset = np.zeros((0, ndim))

    def build(self, x_base: np.ndarray, reach: float) -> int:
        """Find the ghosts of the rows placed so far (owned and halo); returns their number."""
        origin = np.zeros(0, np.int64)
        sign = np.ones((0, self.ndim))
        offset = np.zeros((0, self.ndim))
        for wall in self.walls:
            # each wall images the base rows (whose transform is the identity: no arrays of
            # it, most rows are far from every wall), then the ghosts of the walls before it
            near_base = np.flatnonzero(np.abs(x_base[:, wall.axis] - wall.position) < reach)
            x_axis = sign[:, wall.axis] * x_base[origin, wall.axis] + offset[:, wall.axis]
            near = np.abs(x_axis - wall.position) < reach
            new_sign = np.concatenate([np.ones((len(near_base), self.ndim)), sign[near]])
            new_offset = np.concatenate([np.zeros((len(near_base), self.ndim)), offset[near]])
            reflect(new_sign, new_offset, wall)
            origin = np.concatenate([origin, near_base, origin[near]])
            sign = np.concatenate([sign, new_sign])
            offset = np.concatenate([offset, new_offset])
        self.origin, self.sign, self.offset = origin, sign, offset
        return len(self.origin)

    def place(self, particles, start: int) -> None:
        """Write ghost rows [start, start + count): the fields the packages declare GHOST
        (sphinx_py/fields.py), as the halo sends them: rates, half-step values and owned-only
        bookkeeping (e.g. the flaw table) are never read on a ghost."""
        for name in particles.names_with(GHOST):
            self._mirror(particles, name, start)
        particles.x[start:start + len(self.origin)] += self.offset

    def refresh(self, particles, start: int, names: tuple) -> None:
        for name in names:
            self._mirror(particles, name, start)

    def _mirror(self, particles, name: str, start: int) -> None:
        """Ghost rows of one field from their origins: scalars and plain multi-column fields
        (e.g. the flaw indices of physics/fracture/) copied, vectors and tensors with the signs
        of the mirror (positions still without the wall offset)."""
        stop = start + len(self.origin)
        column = getattr(particles, name)
        kind = particles.spec[name].shape
        if kind in TENSOR_AXES:
            column[start:stop] = tensor_signs(self.sign, kind) * column[self.origin]
        elif kind == "ndim":
            column[start:stop] = self.sign * column[self.origin]
        else:
            column[start:stop] = column[self.origin]


def reflect_escapees(x: np.ndarray, v: np.ndarray, walls: list[Wall]) -> None:
    """A particle that stepped through a wall is put back as its mirror image."""
    for wall in walls:
        k = wall.axis
        beyond = x[:, k] < wall.position if wall.low else x[:, k] > wall.position
        if np.any(beyond):
            x[beyond, k] = 2.0 * wall.position - x[beyond, k]
            v[beyond, k] = -v[beyond, k]
