"""The deck: one typed pydantic section per stage, all `extra="forbid"`, quantities with units.

Every section is frozen; `Deck.model_dump(mode="json")` is the resolved deck (defaults filled in,
quantities in code units) and loads back to the same Deck.
"""
from __future__ import annotations

from typing import Annotated, Literal, Optional, Union

from pydantic import (BaseModel, ConfigDict, Discriminator, Field, PrivateAttr, Tag,
                      field_validator, model_validator)

from ..analysis.fragments_deck import FragmentsDeck
from ..physics.division.deck import DivisionDeck
from ..physics.eos.registry import EosDeck
from ..diagnostics.floors import FloorsDeck
from ..physics.fracture.registry import FractureDeck
from ..physics.solid import SolidDeck
from ..physics.strength.registry import StrengthDeck
from ..scene.regions.registry import RegionDeck
from ..scene.regions.sphere import SphereRegion
from ..scene.velocities import (CantileverModeDeck, LinearVelocityDeck, RadialVelocityDeck,
                                RotationDeck, velocity_kind)
from ..physics.thermal import ThermalDeck, reconcile_reference_temperatures
from ..physics.viscosity import SWITCHES, ConductivityDeck
from ..physics.kernels.registry import KERNELS
from . import units
from .quantity import (Density, Energy, Length, LengthVector, Pressure, QuantityOf,
                       SpecificEnergy, Time, Velocity, VelocityVector)

KernelName = Literal[tuple(KERNELS)]
AXES = ("x", "y", "z")


class Section(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class RunDeck(Section):
    name: Optional[str] = Field(None, description="run name; default: the deck file name")
    output_dir: Optional[str] = Field(None, description="default runs/<name>")
    end_time: Time = Field(gt=0, description="simulated time at which the run ends")
    max_steps: int = Field(10_000_000, ge=1, description="stop after this many steps")
    snapshot_every: Optional[Time] = Field(None, gt=0, description="default: first and last only")
    diagnostics_every: int = Field(1, ge=1, description="steps between diagnostics rows")
    progress: Literal["auto", "bar", "lines", "off"] = Field(
        "auto", description="progress display on rank 0; auto: a bar on a terminal, else lines")

    @field_validator("progress", mode="before")
    @classmethod
    def _yaml_off(cls, value):
        if isinstance(value, bool):
            return "auto" if value else "off"
        return {"on": "auto", "yes": "auto", "no": "off"}.get(value, value)


class WallDeck(Section):
    axis: Literal["x", "y", "z"] = Field(description="axis normal to the wall")
    side: Literal["low", "high"] = Field(
        description="low: the wall bounds the material from below (material at larger x)")
    position: Length
    kind: Literal["reflecting"] = "reflecting"


class DomainDeck(Section):
    ndim: Literal[1, 2, 3]
    geometry: Literal["planar", "spherical", "axisymmetric"] = Field(
        "planar", description="spherical: 1D in radius, the centre reflects; axisymmetric: 2D "
        "r-z (x = r >= 0, y = z), ring masses, hoop terms, the axis reflects")
    walls: list[WallDeck] = Field([], description="reflecting walls (ghost mirror particles)")


class MaterialDeck(Section):
    eos: EosDeck
    strength: Optional[StrengthDeck] = Field(
        None, description="strength model (physics/strength/): elastic_plastic, johnson_cook, "
        "steinberg_guinan; none: a fluid")
    thermal: Optional[ThermalDeck] = Field(
        None, description="temperature/phase from internal energy (needed by strength models with T)")
    fracture: Optional[FractureDeck] = Field(
        None, description="fracture model (physics/fracture/, docs/fracture.md): spall, "
        "void_fraction; needs strength; none: no tensile limit")
    h_max_ratio: Optional[float] = Field(
        None, ge=1.0, description="this material's upper limit on h growth, h_max / h(rho0) "
        "(solid EOS only): overrides the upper of physics.smoothing.h_ratios; smaller is more "
        "brittle (the seed's variable smoothing-length knob, docs/fracture.md)")
    floors: Optional[FloorsDeck] = Field(
        None, description="density and specific-energy floors of this material, reported when "
        "they act (diagnostics/floors.py); default none: the guards stop a run that goes bad")
    library: Optional[str] = Field(
        None, description="materials-library entry the constants were taken from (sphinx_py/materials); "
        "informational once expanded: the constants shown are the ones used")

    @model_validator(mode="after")
    def _fracture_needs_strength(self):
        if self.fracture is not None and self.strength is None:
            raise ValueError("fracture needs a strength section (the fracture pass degrades the "
                             "stress of the solid pass)")
        if self.fracture is not None and getattr(self.eos, "rho0", None) is None:
            raise ValueError("fracture needs a solid EOS (one with rho0)")
        if self.h_max_ratio is not None and getattr(self.eos, "rho0", None) is None:
            raise ValueError("h_max_ratio needs a solid EOS (one with rho0)")
        return self

    @model_validator(mode="after")
    def _one_reference_temperature(self):
        for section, model in reconcile_reference_temperatures(self):
            object.__setattr__(self, section, model)   # frozen: filled in once, at load
        return self


class LatticeDeck(Section):
    type: Literal["cubic", "hexagonal"] = Field(
        "cubic", description="hexagonal: triangular rows in 2D, face-centred cubic in 3D")
    spacing: Length = Field(gt=0, description="particle spacing (nearest-neighbour distance)")


class BodyDeck(Section):
    name: str = Field(description="unique body name")
    material: str = Field(description="a key of `materials`")
    region: RegionDeck = Field(description=(
        "line (1D), box, sphere (a shell with inner_radius), cylinder (rod, tube; any axis in "
        "3D), plate, cupped_disc, or transformed (any of them rotated and/or translated): "
        "scene/regions/"))
    lattice: LatticeDeck
    density: Density = Field(gt=0)
    velocity: Optional[Annotated[Union[Annotated[VelocityVector, Tag("Vector")],
                                       Annotated[RadialVelocityDeck, Tag("Radial")],
                                       Annotated[LinearVelocityDeck, Tag("Linear")]],
                                 Discriminator(velocity_kind)]] = Field(
        None, description="a uniform vector ([0 km/s, -5 km/s]), a radial field ({radial: "
        "-1 cm/us, centre: [...], axis: ...}) or a linear profile ({rate: 1e4 1/s, along: x, "
        "...}); default: at rest")
    rotation: Optional[RotationDeck] = Field(None, description="rigid spin added to the velocity")
    bending_mode: Optional[CantileverModeDeck] = Field(
        None, description="first cantilever bending mode added to the velocity (elastic plate test)")
    pressure: Optional[Pressure] = Field(
        None, ge=0, description="initial pressure (u follows from the EOS at the SPH density)")
    specific_energy: Optional[SpecificEnergy] = Field(
        None, ge=0, description="initial specific internal energy, instead of pressure")
    fixed: bool = Field(False, description=(
        "a clamp: the body's particles keep their initial velocity (their stress still "
        "evolves); only with strength of materials"))

    @model_validator(mode="after")
    def _one_thermal_state(self):
        if (self.pressure is None) == (self.specific_energy is None):
            raise ValueError("give exactly one of 'pressure' and 'specific_energy'")
        return self


# A planar 2D run is per cm of depth and a planar 1D run per cm^2 of cross-section (masses and
# energies alike), so a deposit there may be written as what it is, J/cm or J/cm^2.
DEPOSIT_ENERGY_DIMS = (units.ENERGY, units.ENERGY_PER_LENGTH, units.ENERGY_PER_AREA)


def deposit_energy_dimension(ndim: int, geometry: str):
    """What a deposit's energy means: per length in planar 2D, per area in planar 1D, else total."""
    if geometry == "planar" and ndim < 3:
        return (units.ENERGY_PER_AREA, units.ENERGY_PER_LENGTH)[ndim - 1]
    return units.ENERGY


class DepositionDeck(Section):
    region: SphereRegion
    energy: QuantityOf(*DEPOSIT_ENERGY_DIMS) = Field(gt=0, description=(
        "total energy in 3D, r-z and 1D spherical; per cm of depth in 2D planar (`1e5 J/cm`; "
        "`J` is read as J per cm), per cm^2 in 1D planar (`J/cm^2`)"))
    _energy_dim: tuple = PrivateAttr(units.ENERGY)

    @model_validator(mode="wrap")
    @classmethod
    def _record_energy_dimension(cls, data, handler):
        deck = handler(data)
        if isinstance(data, dict) and isinstance(data.get("energy"), str):
            deck._energy_dim = units.to_code_any(data["energy"], DEPOSIT_ENERGY_DIMS)[1]
        return deck

    def check_energy_dimension(self, ndim: int, geometry: str) -> None:
        want = deposit_energy_dimension(ndim, geometry)
        if self._energy_dim not in (units.ENERGY, want):
            raise ValueError(
                f"energy_deposition: the energy is an {units.dimension_name(self._energy_dim)}; "
                f"a {ndim}D {geometry} deposit takes an energy"
                + ("" if want == units.ENERGY else f" or an {units.dimension_name(want)}"))


class ViscosityDeck(Section):
    alpha: float = Field(1.0, ge=0, description="linear (bulk) artificial viscosity coefficient")
    beta: float = Field(2.0, ge=0, description="quadratic (von Neumann-Richtmyer) coefficient")
    epsilon: float = Field(0.01, gt=0, description="softening of mu_ij near r = 0, in units of h^2")
    switch: Literal[SWITCHES] = Field("morris_monaghan", description=(
        "morris_monaghan: a per-particle alpha between alpha_min and alpha (Morris & Monaghan "
        "1997), beta scaled alike; none: alpha and beta everywhere (physics/viscosity.py); "
        "the default in gas scenes, none in scenes with strength or r-z unless the deck sets it"))
    alpha_min: float = Field(0.1, ge=0, description="floor of the switch's alpha")
    decay: float = Field(0.1, gt=0, le=1.0, description=(
        "l of the switch's decay time h/(l c) (Morris & Monaghan 1997: 0.1-0.2)"))

    @model_validator(mode="after")
    def _switch_needs_alpha(self):
        if self.switch != "none" and not self.alpha > self.alpha_min:
            raise ValueError("the viscosity switch needs alpha (its maximum) above alpha_min")
        return self


class SmoothingDeck(Section):
    eta: float = Field(1.2, gt=0.5, le=4.0, description=(
        "h = eta (m/rho)^(1/d); default 1.2, but 1.0 for the cubic spline in 1D, where h = dx "
        "makes the lattice sums of W exact (docs/physics.md)"))
    evolve: bool = Field(True, description="false: h stays at its initial value")
    h_min: Optional[Length] = Field(None, gt=0, description="lower limit on h")
    h_max: Optional[Length] = Field(None, gt=0, description="upper limit on h")
    h_ratios: tuple[float, float] = Field((0.2, 2.0), description=(
        "for materials with a reference density (solid EOS): h stays between these multiples "
        "of the particle's h at that density (LS-DYNA *CONTROL_SPH HMIN, HMAX defaults); the "
        "upper one is the brittleness knob of the seed's variable smoothing length: an expanding "
        "particle's kernel grows to at most that multiple, so debris separates into fragments "
        "instead of gathering the whole cloud into its kernel"))
    neighbour_skin: Optional[float] = Field(None, ge=0, le=1.0, description=(
        "relative widening of the pair search's reach support * h (a Verlet skin), so that "
        "its pair list is kept over the following steps until some particle has moved (or "
        "grown its h) by too much (neighbours/verlet.py); the pairs summed are exactly those "
        "of a fresh search.  0: a fresh search every evaluation; null (default): 0.15 in deterministic mode, "
        "where a kept list changes no bit, else 0, which keeps a restart bit-identical to the "
        "uninterrupted run (a kept list changes the summation order, hence the last bits)"))

    @field_validator("h_ratios")
    @classmethod
    def _ordered_ratios(cls, value):
        low, high = value
        if not (0.0 < low <= 1.0 <= high):
            raise ValueError(f"need 0 < low <= 1 <= high, got {list(value)}")
        return value


class PhysicsDeck(Section):
    kernel: KernelName = Field("cubic_spline", description="smoothing kernel (W4 cubic spline or Wendland C4)")
    density: Literal["summation", "continuity"] = Field(
        "summation", description="summation: seed eq. 7; continuity: integrate drho/dt; "
        "default summation for gases, continuity when a material has a solid EOS (a summation "
        "density falls at free surfaces, which a solid EOS turns into tension)")
    viscosity: ViscosityDeck = ViscosityDeck()
    conductivity: ConductivityDeck = Field(ConductivityDeck(), description=(
        "artificial conductivity of the specific energy (Price 2008); off by default"))
    smoothing: SmoothingDeck = SmoothingDeck()
    solid: SolidDeck = Field(SolidDeck(), description="options of the strength passes "
                             "(artificial stress, XSPH); used only when a material has strength")


class IntegratorDeck(Section):
    scheme: Literal["leapfrog"] = "leapfrog"
    cfl: float = Field(0.3, gt=0, le=1.0, description="Courant number of the viscous signal speed")
    force_factor: float = Field(0.25, gt=0, le=1.0, description="dt <= f sqrt(h/|a|)")
    dt_growth: float = Field(1.25, ge=1.0, description="largest ratio of successive steps")
    dt_initial: Optional[Time] = Field(None, gt=0, description="first step (needed for cold gas)")
    dt_max: Optional[Time] = Field(None, gt=0, description="upper limit on the step")
    dt_min: Time = Field(1e-12, gt=0, description="a step below this stops the run")
    dt_collapse: Optional[float] = Field(1e-2, gt=0, lt=1, description=(
        "a step below this fraction of the largest step of the run so far (kept across "
        "restarts) stops the run (exit 3), naming the particle that set it and its criterion: "
        "a hundredfold collapse is a runaway particle, not the flow; null: no check"))
    vacuum_density_ratio: Optional[float] = Field(1e-4, gt=0, lt=1, description=(
        "a particle below this fraction of its material's EOS rho0 is near-vacuum: its density "
        "rate does not limit the step (its Courant and force limits still do); its continuity "
        "density is advanced exactly (exp) and its pressure is ~0 (docs/impacts.md, WS-12); "
        "null: every particle's density rate limits"))
    energy_tolerance: Optional[float] = Field(1e-2, gt=0, description=(
        "the run stops (exit 3) when the total energy (kinetic + internal) has drifted by more "
        "than this fraction of its initial value, naming the particles that carry the most "
        "energy; null: no check (it is off anyway where a clamped body does work)"))


class CheckpointDeck(Section):
    every_steps: Optional[int] = Field(None, ge=1, description="checkpoint every N steps")
    every_wall: Optional[Time] = Field(None, gt=0, description="checkpoint every so much wall-clock time, e.g. `30 min`")
    keep: int = Field(3, ge=1, description="complete checkpoints kept (older ones are deleted)")
    directory: Optional[str] = Field(None, description="default <run directory>/checkpoints")
    max_wall_time: Optional[Time] = Field(
        None, gt=0, description="checkpoint and stop (exit 75) after this wall-clock time, e.g. `23.5 h`")


class OutputDeck(Section):
    snapshots: bool = Field(True, description="HDF5 snapshots in <run>/snapshots/")
    diagnostics: bool = Field(True, description="per-step totals in <run>/diagnostics.csv")
    fragments: FragmentsDeck = Field(FragmentsDeck(), description=(
        "fragment catalogue (friends-of-friends across ranks) at every snapshot, docs/fragments.md"))
    live_picture_every: Optional[int] = Field(None, ge=1, description=(
        "re-render <run>/live.png, the particles of the current state (grey scale by density, "
        "r-z mirrored), every this many steps: root draws a subsample of at most 20,000 "
        "particles (analysis/live_picture.py, docs/impacts.md); default none"))


class RiemannState(Section):
    density: Density = Field(gt=0)
    velocity: Velocity = 0.0
    pressure: Pressure = Field(ge=0)


class RiemannVerification(Section):
    exact: Literal["riemann"]
    gamma: float = Field(gt=1)
    left: RiemannState
    right: RiemannState
    interface: Length
    window: Optional[tuple[Length, Length]] = None


class NohVerification(Section):
    exact: Literal["noh"]
    gamma: float = Field(gt=1)
    density: Density = Field(gt=0)
    speed: Velocity = Field(gt=0, description="inflow speed toward the centre")
    pressure: Pressure = Field(0.0, ge=0)
    symmetry: Literal["planar", "cylindrical", "spherical"]
    centre: LengthVector
    window: Optional[tuple[Length, Length]] = None


class SedovVerification(Section):
    exact: Literal["sedov"]
    gamma: float = Field(gt=1)
    density: Density = Field(gt=0)
    energy: Energy = Field(gt=0)
    symmetry: Literal["planar", "cylindrical", "spherical"]
    centre: LengthVector
    window: Optional[tuple[Length, Length]] = None


Verification = Annotated[Union[RiemannVerification, NohVerification, SedovVerification],
                         Field(discriminator="exact")]


class ParallelDeck(Section):
    rebalance_threshold: float = Field(
        1.2, gt=1.0, description="re-partition when the load imbalance (max/mean) exceeds this")
    rebalance_every: int = Field(
        10, ge=1, description="fewest steps between two re-partitions")
    reorder_every: int = Field(
        20, ge=1, description="steps between Z-curve reorderings of the owned particles")
    deterministic: bool = Field(
        False, description="bit-identical results on any rank count (sorted pair sums; slower)")


class Deck(Section):
    run: RunDeck
    domain: DomainDeck
    materials: dict[str, MaterialDeck] = Field(min_length=1)
    bodies: list[BodyDeck] = Field(min_length=1)
    energy_deposition: list[DepositionDeck] = []
    physics: PhysicsDeck = PhysicsDeck()
    integrator: IntegratorDeck = IntegratorDeck()
    output: OutputDeck = OutputDeck()
    checkpoint: CheckpointDeck = CheckpointDeck()
    parallel: ParallelDeck = ParallelDeck()
    verification: Optional[Verification] = None
    division: Optional[DivisionDeck] = Field(None, description=(
        "particle division in thinning regions (off unless given), docs/division.md"))

    @model_validator(mode="after")
    def _division_materials_exist(self):
        unknown = [m for m in (self.division.materials or ()) if m not in self.materials] \
            if self.division is not None else []
        if unknown:
            raise ValueError(f"division.materials: unknown material {unknown[0]!r} (the deck "
                             f"has {', '.join(self.materials)})")
        return self

    @model_validator(mode="after")
    def _deposit_energy_fits_geometry(self):
        for deposit in self.energy_deposition:
            deposit.check_energy_dimension(self.domain.ndim, self.domain.geometry)
        return self

    @model_validator(mode="after")
    def _dissipation_options_of_the_gas_pass(self):
        from ..plan import needs_solid_pass   # which force pass the scene runs
        viscosity, conductivity = self.physics.viscosity, self.physics.conductivity
        if not needs_solid_pass(self):
            return self
        if conductivity.alpha_u > 0.0:
            raise ValueError("physics.conductivity applies to gas scenes only: the solid pass "
                             "(strength, r-z) does not read it yet")
        # the switch is a choice in the solid pass (off by default: a hypervelocity shock in
        # a solid arrives too suddenly for alpha to grow in time)
        if viscosity.switch != "none" and "switch" not in viscosity.model_fields_set:
            physics = self.physics.model_copy(
                update={"viscosity": viscosity.model_copy(update={"switch": "none"})})
            object.__setattr__(self, "physics", physics)   # frozen: filled in once, at load
        return self

    @model_validator(mode="after")
    def _defaults_of_solid_scenes(self):
        # Summation density falls at a free surface (half a kernel of neighbours): a gas there
        # just expands, but a solid EOS turns the deficit into tension of order its bulk modulus,
        # which tears the surface apart within steps (issue 9).  Solid scenes therefore
        # integrate the density unless the deck asks for summation.
        solid_eos = any(getattr(m.eos, "rho0", None) is not None for m in self.materials.values())
        physics = self.physics
        if "density" not in physics.model_fields_set and solid_eos:
            physics = physics.model_copy(update={"density": "continuity"})
        # the density-product pair stress is for solids (physics/solid/forces.py); a gas in r-z keeps
        # the seed's form, as the planar gas pass has it (with the density product the r-z Noh
        # implosion lost its energy balance at the axis)
        if "stress_form" not in physics.solid.model_fields_set and not solid_eos:
            physics = physics.model_copy(
                update={"solid": physics.solid.model_copy(update={"stress_form": "seed"})})
        object.__setattr__(self, "physics", physics)   # frozen: filled in once, at load
        return self

    @model_validator(mode="after")
    def _eta_default_per_dimension(self):
        # In 1D the cubic spline with h = dx sums to exactly 1/dx on a lattice (cardinal
        # B-spline partition of unity); at eta = 1.2 the summation density is 0.18% high
        # everywhere, a bias that no resolution removes (docs/verification.md, Sod).
        smoothing = self.physics.smoothing
        if (self.domain.ndim == 1 and self.physics.kernel == "cubic_spline"
                and "eta" not in smoothing.model_fields_set):
            physics = self.physics.model_copy(
                update={"smoothing": smoothing.model_copy(update={"eta": 1.0})})
            object.__setattr__(self, "physics", physics)   # frozen: filled in once, at load
        return self
