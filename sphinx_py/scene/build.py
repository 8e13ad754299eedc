"""Scene building: bodies of the deck -> the particles this rank owns.

Masses come from the lattice volume per point (shell volumes in 1D spherical geometry), specific
energies from the body's pressure through its material's EOS, and energy deposits (Sedov) are
spread over the mass inside their region.  Global ids are body offset + lattice index, so they do
not depend on how many ranks build the scene.
"""
from __future__ import annotations

import math

import numpy as np

from ..config.schema import Deck
from ..errors import SceneError
from ..physics.eos.registry import module_for
from ..physics.materials import eos_parameters
from .lattice import fill, spherical_shells
from .regions import registry as regions
from .velocities import cantilever_velocity, initial_velocity, rotation_velocity


def material_ids(deck: Deck) -> dict[str, int]:
    return {name: k for k, name in enumerate(deck.materials)}


def build_bodies(deck: Deck, clip=None) -> tuple[dict, list[int]]:
    """Owned-particle arrays for every body (restricted to `clip` = (lower, upper) if given),
    and the number of particles of each body built here."""
    ndim, spherical = deck.domain.ndim, deck.domain.geometry == "spherical"
    mat_ids = material_ids(deck)
    parts, id_offset = [], 0
    for k, body in enumerate(deck.bodies):
        spacing = body.lattice.spacing
        if spherical:
            lattice = spherical_shells(body.region, spacing, clip)
            r = lattice.positions[:, 0]
            dr = lattice.volume
            mass = body.density * 4.0 * math.pi * (r * r * dr + dr ** 3 / 12.0)
        else:
            lattice = fill(body.region, body.lattice.type, spacing, ndim, clip, deck.domain.geometry)
            mass = np.full(len(lattice.index), body.density * lattice.volume)
            if deck.domain.geometry == "axisymmetric":  # ring masses 2 pi r rho dA
                mass *= 2.0 * math.pi * lattice.positions[:, 0]
        n = len(lattice.index)
        material = deck.materials[body.material]
        eos = module_for(material.eos)
        params = eos_parameters(material)
        u0 = (body.specific_energy if body.specific_energy is not None
              else eos.specific_energy_from_pressure(body.density, body.pressure, params))
        velocity = np.zeros((n, ndim))
        if body.velocity is not None:
            velocity[:] = initial_velocity(body.velocity, lattice.positions)
        if getattr(body, "rotation", None) is not None:
            velocity += rotation_velocity(body.rotation, lattice.positions)
        if getattr(body, "bending_mode", None) is not None:
            velocity += cantilever_velocity(body.bending_mode, lattice.positions)
        h = deck.physics.smoothing.eta * lattice.volume ** (1.0 / ndim)
        parts.append({
            "id": id_offset + lattice.index, "mat": np.full(n, mat_ids[body.material], np.int32),
            "m": mass, "x": lattice.positions, "v": velocity, "rho": np.full(n, body.density),
            "u": np.full(n, u0), "h": np.full(n, h),
            "pressure": np.full(n, np.nan if body.pressure is None else body.pressure),
            "fixed": np.full(n, 1 if getattr(body, "fixed", False) else 0, np.int8),
        })
        id_offset += lattice.span
    counts = [len(p["id"]) for p in parts]
    return {name: np.concatenate([p[name] for p in parts]) for name in parts[0]}, counts


def check_not_empty(deck: Deck, counts: list[int]) -> None:
    """Called with the global particle count of each body."""
    for k, count in enumerate(counts):
        if count == 0:
            region = deck.bodies[k].region
            if deck.domain.geometry == "axisymmetric" and _outside_half_plane(region):
                raise SceneError(f"bodies[{k}].region", f"body '{deck.bodies[k].name}' lies at "
                                 "r < 0: in r-z geometry a body is a body of revolution and "
                                 "only r >= 0 exists (x is the radius)")
            raise SceneError(f"bodies[{k}]", f"body '{deck.bodies[k].name}' holds no particle: "
                             "its region is smaller than its lattice spacing")


def _outside_half_plane(region) -> bool:
    return regions.bounds(region, 2, "axisymmetric")[1][0] <= 0.0


def deposition_mask(deposit, x: np.ndarray) -> np.ndarray:
    return regions.contains(deposit.region, x, x.shape[1], "planar")
