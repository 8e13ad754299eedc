"""The plan of a scene: everything the stages need to know about the deck's physics, decoded
once, frozen.

    deck --build_plan--> Plan --> Particles (plan.fields), Rates, Leapfrog, StrengthSet,
                                  FractureSet, memory estimate, warm-up

The plan holds the active packages (physics/packages.py) and their fields, the one geometry
code (physics/geometry.py), the walls, the kernel (id, normalisation, support), the density
method, the decoded options of the solid pass (gradient_correction, stress_form, artificial
stress, XSPH) and the deck sections that several stages read as they are (smoothing,
viscosity, integrator, materials).  No stage decodes a deck string again; a stage takes the
plan (or its own deck section), not the deck.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace
from types import MappingProxyType
from typing import Any, Optional

from .boundaries.mirror import walls_for
from .physics import packages as package_registry
from .physics import viscosity
from .physics.geometry import GEOMETRY_CODES
from .physics.kernels import registry as kernels


@dataclass(frozen=True)
class KernelPlan:
    name: str
    kid: int          # the integer the compiled kernels branch on
    sigma: float      # normalisation in the scene's dimension
    support: float    # in units of h


@dataclass(frozen=True)
class SolidPlan:
    """The stress-tensor force pass (physics/solid/): strength scenes and every r-z scene."""
    gradient_correction: str        # the deck string, for reports
    strain_rate_correction: bool    # "strain_rate": the velocity gradient renormalised
    operators: bool                 # "linear"/"quadratic": least-squares operators everywhere
    quadratic: bool
    density_product: bool           # stress_form
    artificial_stress: Any          # physics/solid/deck.py ArtificialStressDeck or None
    art_w_spacing: float            # W(dp) / (sigma/h^d) at the lattice spacing dp = h / eta
    xsph: float
    mass_split: bool = False        # pair_heating "by_mass"


@dataclass(frozen=True)
class Plan:
    ndim: int
    geometry: int                   # physics/geometry.py code
    geometry_name: str
    walls: tuple                    # boundaries/mirror.py Wall, axis/centre first
    kernel: KernelPlan
    density: str                    # "summation" or "continuity"
    summation: bool
    grad_h: bool                    # Omega factors: summation density, evolving h, gas pass
    smoothing: Any                  # config/schema.py SmoothingDeck
    viscosity: Any                  # ViscosityDeck
    viscosity_switch: bool
    conduction: int                 # physics/viscosity.py conductivity code
    alpha_u: float
    solid: Optional[SolidPlan]      # None: the gas pass (physics/hydro.py)
    strength: bool                  # some material has a strength model
    fixed: bool                     # some body is clamped
    fracture: bool                  # some material has a fracture section
    materials: tuple                # (name, material section) in material-id order
    deterministic: bool
    integrator: Any                 # IntegratorDeck: the time step and the energy guard
    packages: tuple = ()            # names of the active packages
    fields: Any = None              # name -> FieldSpec of the scene (read-only mapping)
    division: Any = None            # physics/division/deck.py DivisionDeck, or None (off)

    def has(self, package: str) -> bool:
        return package in self.packages

    @property
    def material_names(self) -> tuple:
        """Material names by material id, for the messages that name a particle's material."""
        return tuple(name for name, _ in self.materials)


def has_strength(deck) -> bool:
    return any(getattr(m, "strength", None) is not None for m in deck.materials.values())


# A planar scene whose bodies' particle masses differ by more than this factor runs the solid
# pass's density-product form even without strength (docs/extremes.md, 'Density contrast'): in
# the gas pass (the seed's P_i/rho_i^2 + P_j/rho_j^2, continuity m_j v_ij . grad W) the light
# particle at a contact takes its heavy neighbour's mass as its own and expands without bound.
# Measured on the 1D gas | Tillotson-aluminium contact of decks/extremes/gas_fluid_ratio_1e4_1d
# (1 GPa gas, equal spacing): the gas pass holds mass ratios 2 and 4 and stops at 6.75, 10,
# 100 and 1e4; the density-product form holds them all.  Every bundled gas deck has equal masses.
MASS_CONTRAST = 4.0


def particle_mass_contrast(deck) -> float:
    """Largest / smallest particle mass of the deck's bodies, density x spacing^d (by their
    logarithms: the deck validators call this before the spacing is checked to be usable)."""
    logs = [math.log(body.density) + deck.domain.ndim * math.log(body.lattice.spacing)
            for body in deck.bodies]
    return math.exp(min(max(logs) - min(logs), 700.0)) if logs else 1.0


def needs_solid_pass(deck) -> bool:
    """The stress-tensor force pass runs when a material has strength, in r-z geometry always
    (physics/solid/forces.py holds the hoop terms), and in a planar scene whose particle masses differ
    by more than MASS_CONTRAST (its density-product form; with no strength the deviator is
    zero, as in an r-z gas scene).  A 1D spherical scene keeps the gas pass, which alone has
    the spherical terms."""
    return (has_strength(deck) or deck.domain.geometry == "axisymmetric"
            or (deck.domain.geometry == "planar"
                and particle_mass_contrast(deck) > MASS_CONTRAST * (1.0 + 1e-9)))


def build_plan(deck) -> Plan:
    physics, ndim = deck.physics, deck.domain.ndim
    kernel = KernelPlan(physics.kernel, kernels.kernel_id(physics.kernel),
                        kernels.sigma(physics.kernel, ndim), kernels.support(physics.kernel))
    solid = None
    if needs_solid_pass(deck):
        options = physics.solid
        mode = options.gradient_correction
        eta = physics.smoothing.eta
        solid = SolidPlan(
            gradient_correction=mode, strain_rate_correction=mode == "strain_rate",
            operators=mode in ("linear", "quadratic"), quadratic=mode == "quadratic",
            density_product=options.stress_form == "density_product",
            artificial_stress=options.artificial_stress,
            art_w_spacing=float(kernels.KERNELS[physics.kernel].shape(1.0 / eta, ndim)),
            xsph=options.xsph, mass_split=options.pair_heating == "by_mass")
    summation = physics.density == "summation"
    geometry = GEOMETRY_CODES[deck.domain.geometry]
    plan = Plan(
        ndim=ndim, geometry=geometry, geometry_name=deck.domain.geometry,
        walls=tuple(walls_for(deck)), kernel=kernel, density=physics.density,
        summation=summation, grad_h=summation and physics.smoothing.evolve and solid is None,
        smoothing=physics.smoothing, viscosity=physics.viscosity,
        viscosity_switch=physics.viscosity.switch != "none",
        conduction=viscosity.conductivity_code(physics.conductivity),
        alpha_u=physics.conductivity.alpha_u, solid=solid, strength=has_strength(deck),
        division=getattr(deck, "division", None),   # particle division (physics/division/)
        fixed=any(getattr(b, "fixed", False) for b in deck.bodies),
        fracture=any(getattr(m, "fracture", None) is not None
                     for m in deck.materials.values()),
        materials=tuple(deck.materials.items()), deterministic=deck.parallel.deterministic,
        integrator=deck.integrator)
    active = package_registry.active_packages(plan)
    fields = package_registry.scene_fields(plan, active)
    return replace(plan, packages=tuple(p.NAME for p in active),
                   fields=MappingProxyType(fields))
