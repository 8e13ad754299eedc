"""Compile (and cache) the Numba kernels in one process, before tests or parallel runs.

Concurrent cache writes from several MPI ranks race (numba issues #7952, #10128), so the test
script imports this module once first; afterwards every process only loads the cache.

Importing it runs two steps of tiny scenes that reach every compiled variant the code has.  The
scene list is read from the registries and the deck models, not written out, so a new EOS,
strength or fracture model, SPH kernel or option value is warmed as soon as it is registered:
  - gas: every SPH kernel (physics/kernels/registry.py) in 1D, 2D and 3D, every geometry, both
    density methods, every viscosity switch and conductivity signal (config/schema.py);
  - every EOS (physics/eos/registry.py), from a library material that uses it (the tabular EOS
    from a small table of one, made here by physics/eos/tabulate.py);
  - every strength model and every fracture model (their registries), on a library material
    that carries the model's constants;
  - the solid force pass in every compiled variant (physics/solid/forces.py): 1D, 2D, r-z and
    3D, each value of physics.solid.gradient_correction, with and without artificial stress;
    the stress form and the viscosity switch (run-time flags of the pass) taken in turn; XSPH;
    physics.solid.pair_heating by_mass in the WS decks' variant only (r-z, strain_rate).
`python -m sphinx_py.warmup --list` prints the scenes, `--check` validates their decks only.
"""
from __future__ import annotations

import copy
import itertools
import sys
import tempfile
import typing
from pathlib import Path

from .config import schema
from .config.loader import validate
from .driver import run
from .materials import library
from .parallel.comm import Communicator
from .physics.eos.registry import EOS_MODULES
from .physics.fracture.registry import FRACTURE_MODULES, model_keys
from .physics.kernels.registry import KERNELS
from .physics.solid.deck import SolidDeck
from .physics.strength.registry import STRENGTH_MODULES


def options(model, name: str) -> tuple:
    """The values of a deck model's Literal field (every compiled variant of that option)."""
    return typing.get_args(model.model_fields[name].annotation)


def tiny_deck(ndim, geometry="planar", density="summation", out=".", material=None,
              physics=None, velocity=None, spacing=None):
    """A unit box of gas (or of `material`, a deck materials entry) with a wall, 3 steps."""
    box = {"shape": "box", "lower": ["0 cm"] * ndim, "upper": ["1 cm"] * ndim}
    body = {"name": "body", "material": "m", "region": box,
            "lattice": {"spacing": spacing or {1: "0.05 cm", 2: "0.1 cm", 3: "0.2 cm"}[ndim]}}
    if material is None:
        material = {"eos": {"type": "ideal_gas", "gamma": 1.4}}
        body.update(density="1 g/cm^3", pressure="1 Mbar")
    else:
        body.update(density=material.pop("_density"), pressure="0 GPa")
    if velocity is not None:
        body["velocity"] = [velocity] + ["0 km/s"] * (ndim - 1)
    return validate({
        "run": {"end_time": "1 us", "max_steps": 2, "output_dir": out, "progress": "off"},
        "domain": {"ndim": ndim, "geometry": geometry,
                   "walls": [{"axis": "x", "side": "high", "position": "1 cm"}]},
        "materials": {"m": material},
        "bodies": [body],
        "physics": {"density": density, **(physics or {})},
        "output": {"snapshots": False, "diagnostics": False},
    })


def _library_entry(test) -> str:
    """The first library material whose raw entry passes `test` (the library is the registry
    of constants: every model in it has a real material to warm on)."""
    for name in library.names():
        if test(library.material(name)):
            return name
    raise LookupError("no library material for a registered model: add one to library.yaml")


def _solid(name: str, **sections) -> dict:
    """A deck materials entry: library material `name` with deck sections, at its own rho0."""
    return {"library": name, **sections, "_density": library.material(name)["eos"]["rho0"]}


def gas_scenes():
    for kernel, ndim in itertools.product(KERNELS, (1, 2, 3)):
        yield f"gas {ndim}D {kernel}", dict(ndim=ndim, physics={"kernel": kernel})
    for geometry in options(schema.DomainDeck, "geometry"):
        ndim = 1 if geometry == "spherical" else 2
        yield f"gas {geometry}", dict(ndim=ndim, geometry=geometry)
    for density in options(schema.PhysicsDeck, "density"):
        yield f"gas density {density}", dict(ndim=2, density=density)
    for switch, signal in itertools.product(options(schema.ViscosityDeck, "switch"),
                                            options(schema.ConductivityDeck, "signal")):
        physics = {"viscosity": {"switch": switch},
                   "conductivity": {"alpha_u": 1.0, "signal": signal}}
        yield f"gas switch {switch}, conductivity {signal}", dict(ndim=2, physics=physics)


def eos_scenes(folder: Path):
    for name in EOS_MODULES:
        if name == "ideal_gas":
            continue   # every gas scene
        if name == "tabular":
            yield "eos tabular", dict(ndim=1, material=_tabular(folder))
            continue
        entry = _library_entry(lambda e, n=name: e.get("eos", {}).get("type") == n)
        yield f"eos {name} ({entry})", dict(ndim=1, material=_solid(entry), velocity="1 km/s")


def _tabular(folder: Path) -> dict:
    """A small table of a library EOS, and the material that reads it."""
    from .physics.eos import tabulate

    entry = _library_entry(lambda e: e.get("eos", {}).get("type") != "ideal_gas")
    path = folder / "warmup_table.h5"
    if not path.exists():
        tabulate.main(["--library", entry, "-o", str(path), "--nrho", "24", "--ne", "24"])
    rho0 = library.material(entry)["eos"]["rho0"]
    return {"eos": {"type": "tabular", "file": str(path)}, "_density": rho0}


def strength_scenes():
    for name in STRENGTH_MODULES:
        entry = _library_entry(lambda e, n=name: n in (e.get("strength") or {}))
        yield f"strength {name} ({entry})", dict(
            ndim=2, material=_solid(entry, strength={"type": name}), velocity="0.2 km/s")


def fracture_scenes():
    for name in FRACTURE_MODULES:
        needed = {k for k in model_keys(name) if k != "model"}
        entry = _library_entry(lambda e, need=needed: bool(need & set(e.get("fracture") or {})))
        fracture = {"model": name}
        if name == "void_fraction":
            fracture["max_void_fraction"] = 0.3   # no library constant: a model parameter
        yield f"fracture {name} ({entry})", dict(
            ndim=2, material=_solid(entry, strength={"type": "elastic_plastic"},
                                    fracture=fracture), velocity="0.5 km/s")


SOLID_SHAPES = ((1, "planar"), (2, "planar"), (2, "axisymmetric"), (3, "planar"))


def solid_scenes():
    """Every compiled variant of the solid force pass (physics/solid/forces.py stress_pass:
    dimension and geometry x gradient correction x artificial stress; physics/solid/passes.py
    picks one), the run-time stress forms and viscosity switches in turn, and XSPH."""
    entry = _library_entry(lambda e: "elastic_plastic" in (e.get("strength") or {}))
    forms = options(SolidDeck, "stress_form")
    switches = options(schema.ViscosityDeck, "switch")
    for n, ((ndim, geometry), correction, art) in enumerate(itertools.product(
            SOLID_SHAPES, options(SolidDeck, "gradient_correction"), (False, True))):
        form, switch = forms[(n // 2) % len(forms)], switches[(n // 4) % len(switches)]
        solid = {"gradient_correction": correction, "stress_form": form}
        if art:
            solid["artificial_stress"] = {}
        yield (f"solid {ndim}d {geometry} {correction} {form}{' art' if art else ''} switch "
               f"{switch}",
               dict(ndim=ndim, geometry=geometry, velocity="0.2 km/s",
                    material=_solid(entry, strength={"type": "elastic_plastic"}),
                    physics={"solid": solid, "viscosity": {"switch": switch}}))
    yield "solid xsph", dict(ndim=2, velocity="0.2 km/s",
                             material=_solid(entry, strength={"type": "elastic_plastic"}),
                             physics={"solid": {"xsph": 0.5}})
    # pair_heating by_mass is a compiled option too; warmed only in the combination of the
    # decks that use it (r-z, strain_rate, no artificial stress: the WS decks), not in all 32
    yield ("solid 2d axisymmetric strain_rate pair_heating by_mass",
           dict(ndim=2, geometry="axisymmetric", velocity="0.2 km/s",
                material=_solid(entry, strength={"type": "elastic_plastic"}),
                physics={"solid": {"gradient_correction": "strain_rate",
                                   "pair_heating": "by_mass"}}))


def scenes(folder: Path):
    yield from gas_scenes()
    yield from eos_scenes(folder)
    yield from strength_scenes()
    yield from fracture_scenes()
    yield from solid_scenes()


def warm(log=None) -> list[str]:
    """Run every scene; returns the labels of those that failed.  A failed scene is reported on
    stderr and skipped, not raised: warming is an optimisation, and the tests or the run that
    needs that variant will meet (and report) the same error themselves."""
    comm = Communicator()
    failed = []
    with tempfile.TemporaryDirectory() as out:
        for label, scene in scenes(Path(out)):
            if log:
                log(label)
            try:
                run(tiny_deck(out=out, **copy.deepcopy(scene)), comm)
            except Exception as err:   # noqa: BLE001  (see the docstring)
                failed.append(label)
                if comm.is_root:
                    print(f"warmup: scene '{label}' failed: {type(err).__name__}: {err}",
                          file=sys.stderr)
    return failed


def check() -> int:
    """`--check`: every scene's deck validates (no run); 1 and the reasons if one does not."""
    bad = 0
    with tempfile.TemporaryDirectory() as folder:
        for label, scene in scenes(Path(folder)):
            try:
                tiny_deck(out=folder, **copy.deepcopy(scene))
            except Exception as err:   # noqa: BLE001
                bad += 1
                print(f"{label}: {type(err).__name__}: {err}")
    return 1 if bad else 0


if __name__ == "__main__" and {"--list", "--check"} & set(sys.argv[1:]):
    if "--check" in sys.argv[1:]:
        sys.exit(check())
    with tempfile.TemporaryDirectory() as folder:
        for label, _ in scenes(Path(folder)):
            print(label)
else:
    warm()
