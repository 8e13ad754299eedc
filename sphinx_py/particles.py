"""Structure-of-arrays particle storage holding only the fields a scene needs.

Rows [0, n_owned) are the particles this rank owns; rows [n_owned, n) are ghosts (wall mirrors
now, halo copies from other ranks under MPI).  Each field lives in a buffer with spare capacity,
so that the ghost count can change every step without reallocating.
"""
from __future__ import annotations

import numpy as np

from .fields import GHOST, RATE, TENSOR_AXES, TENSOR_COMPONENTS, FieldSpec, components, names_with

# The field declarations live with the packages that use them (sphinx_py/fields.py,
# physics/packages.py); a scene's fields are its plan's (plan.py).
__all__ = ["Particles", "FieldSpec", "TENSOR_AXES", "TENSOR_COMPONENTS", "components"]


class Particles:
    """`spec` is name -> FieldSpec: a plan's `fields` (plan.py), or any dict of declarations;
    a bare (dtype, shape) pair is short for FieldSpec(name, dtype, shape) with the default
    roles (checkpointed, sent to ghosts), for scratch particle sets outside a scene."""

    def __init__(self, ndim: int, spec, n_owned: int):
        self.ndim = ndim
        self.spec = {name: s if isinstance(s, FieldSpec) else FieldSpec(name, *s)
                     for name, s in dict(spec).items()}
        self.n_owned = n_owned
        self.n = n_owned
        self._buffers = {}
        self._capacity = 0
        self._reserve(n_owned)

    @property
    def n_ghost(self) -> int:
        return self.n - self.n_owned

    def fields(self):
        return tuple(self.spec)

    def names_with(self, role: str) -> tuple:
        """The fields with a role of sphinx_py/fields.py (GHOST, REFRESHED, SNAPSHOT, ...)."""
        return names_with(self.spec, role)

    def _shape(self, name, rows):
        return self.spec[name].array_shape(rows, self.ndim)

    def _reserve(self, rows: int) -> None:
        if rows <= self._capacity and self._buffers:
            return
        capacity = max(rows, int(1.25 * self._capacity) + 16)
        for name, spec in self.spec.items():
            fresh = np.zeros(self._shape(name, capacity), dtype=spec.dtype)
            if name in self._buffers:
                # the ghost rows placed so far are kept only where a ghost carries the field:
                # the others (rates, half steps, owned bookkeeping) are never read on a ghost,
                # and rows never written stay unmapped (memory.return_large_blocks)
                keep = self.n if spec.has(GHOST) else self.n_owned
                fresh[:keep] = self._buffers[name][:keep]
            self._buffers[name] = fresh   # the old buffer goes now, one field at a time
        self._capacity = capacity

    def set_ghost_count(self, n_ghost: int) -> None:
        self._reserve(self.n_owned + n_ghost)
        self.n = self.n_owned + n_ghost

    def set_owned(self, arrays: dict) -> None:
        """Replace the owned rows (all fields given or zeroed); ghosts are dropped."""
        n_owned = len(next(iter(arrays.values())))
        self.n = self.n_owned = 0
        self._reserve(n_owned)
        self.n = self.n_owned = n_owned
        for name in self.spec:
            self._buffers[name][:n_owned] = arrays[name] if name in arrays else 0

    def __getattr__(self, name):
        buffers = self.__dict__.get("_buffers")
        if buffers is not None and name in buffers:
            return buffers[name][:self.n]
        raise AttributeError(name)

    def owned(self, name: str) -> np.ndarray:
        return self._buffers[name][:self.n_owned]

    def nbytes_per_particle(self) -> int:
        return sum(np.dtype(spec.dtype).itemsize * spec.components(self.ndim)
                   for spec in self.spec.values())

    def nbytes_per_ghost_row(self) -> int:
        """What a ghost row occupies once written: the fields a ghost carries (GHOST) and the
        rates (the pair passes write theirs for every row; all rates counted); the rest of a
        ghost row is never written (_reserve), so its pages are never resident
        (memory.return_large_blocks)."""
        return sum(np.dtype(spec.dtype).itemsize * spec.components(self.ndim)
                   for spec in self.spec.values() if spec.has(GHOST) or spec.has(RATE))
