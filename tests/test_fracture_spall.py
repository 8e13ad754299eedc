"""Fracture layer 1-2 (issue 13): spall strength (`floor`, `fail`) and maximum void fraction.

References: the seed ("FRACTURE AND FRAGMENTATION MODELS": a spall strength limits the tension,
a maximum void fraction measured by the density); pyKO's fracture rule (-P > pfrac and
rho < nrhomin rho0) for the `both` combination.  Kernels on hand-made states, the deck schema
and library merge, the fields a scene allocates, and the 1D spall deck (decks/spall_al_1d.yaml)
with its snapshots and a bitwise restart.
"""
from pathlib import Path

import numpy as np
import pytest

from sphinx_py.config import units
from sphinx_py.config.loader import DeckError, load_deck
from sphinx_py.driver import run
from sphinx_py.io.snapshot import read_snapshot
from sphinx_py.materials import library
from sphinx_py.parallel.comm import Communicator
from sphinx_py.plan import build_plan
from sphinx_py.physics.fracture import spall, void_fraction
from sphinx_py.physics.fracture.set import degrade_failed

DECKS = Path(__file__).resolve().parents[1] / "decks"
GPA = units.to_code("1 GPa", units.PRESSURE)


def spall_params(mode, strength=0.6 * GPA):
    return spall.parameters(spall.SpallDeck(model="spall", spall_strength=f"{strength / GPA} GPa",
                                            mode=mode), 2.7)


@pytest.mark.unit
def test_spall_floor_never_below_minus_spall_strength():
    p = np.linspace(-3.0, 3.0, 61) * GPA
    raw = p.copy()
    spall.apply(p, np.full(p.size, 2.7), spall_params("floor"), np.arange(p.size), np.zeros(0))
    assert p.min() == pytest.approx(-0.6 * GPA, rel=1e-15)
    assert np.array_equal(p[raw >= -0.6 * GPA], raw[raw >= -0.6 * GPA])   # untouched above it


@pytest.mark.unit
def test_spall_fail_marks_and_failed_carry_compression_only():
    p = np.array([-1.0, -0.5, 0.2, -0.7]) * GPA
    damage = np.zeros(4)
    spall.apply(p, np.full(4, 2.7), spall_params("fail"), np.arange(4), damage)
    assert damage.tolist() == [1.0, 0.0, 0.0, 1.0]
    S = np.ones((4, 3))
    p2 = p.copy()
    p2[3] = 0.4 * GPA       # a failed particle in compression later
    degrade_failed(p2, S, damage, 4)
    assert p2.tolist() == [0.0, -0.5 * GPA, 0.2 * GPA, 0.4 * GPA]   # compression still acts
    assert S[0].tolist() == [0, 0, 0] and S[3].tolist() == [0, 0, 0]
    assert S[1].tolist() == [1, 1, 1] and S[2].tolist() == [1, 1, 1]   # intact: unchanged
    # failure is for good: back in tension, no re-marking can undo it
    spall.apply(np.zeros(4), np.full(4, 2.7), spall_params("fail"), np.arange(4), damage)
    assert damage.tolist() == [1.0, 0.0, 0.0, 1.0]


def void_params(**kw):
    return void_fraction.parameters(void_fraction.VoidFractionDeck(model="void_fraction", **kw),
                                    2.7)


@pytest.mark.unit
@pytest.mark.parametrize("kw, expected", [
    # states: (rho, p): void+tension, void in compression, dense+strong tension, dense+weak
    ({"max_void_fraction": 0.1}, [1, 0, 0, 0]),
    ({"max_void_fraction": 0.1, "spall_strength": "0.5 GPa"}, [1, 0, 1, 0]),    # either
    ({"max_void_fraction": 0.1, "spall_strength": "0.5 GPa", "combine": "both"}, [0, 0, 0, 0]),
    ({"max_void_fraction": 0.1, "spall_strength": "0.05 GPa", "combine": "both"}, [1, 0, 0, 0]),
])
def test_void_criterion_fails_only_when_its_condition_holds(kw, expected):
    rho = np.array([2.40, 2.40, 2.70, 2.70])      # limit 0.9 x 2.7 = 2.43
    p = np.array([-0.1, 0.1, -1.0, -0.01]) * GPA
    damage = np.zeros(4)
    void_fraction.apply(p, rho, void_params(**kw), np.arange(4), damage)
    assert damage.tolist() == expected


@pytest.mark.unit
def test_both_holds_intact_tension_at_the_spall_strength_until_the_void_limit():
    rho = np.array([2.70, 2.40])                  # dense; below the 2.43 limit
    p = np.array([-1.0, -1.0]) * GPA
    damage = np.zeros(2)
    void_fraction.apply(p, rho, void_params(max_void_fraction=0.1, spall_strength="0.5 GPa",
                                            combine="both"), np.arange(2), damage)
    assert damage.tolist() == [0.0, 1.0]
    assert p[0] == pytest.approx(-0.5 * GPA)     # floored while intact
    assert p[1] == -1.0 * GPA                     # failed: set.py then removes the tension


@pytest.mark.unit
def test_combine_without_spall_strength_is_refused():
    with pytest.raises(ValueError, match="combine needs a spall_strength"):
        void_fraction.VoidFractionDeck(model="void_fraction", max_void_fraction=0.1, combine="both")


@pytest.mark.unit
def test_deck_library_merge_and_fields():
    deck = load_deck(DECKS / "spall_al_1d.yaml")
    section = deck.materials["al6061"].fracture
    assert section.model == "spall" and section.mode == "fail"
    assert section.spall_strength == pytest.approx(0.6 * GPA)      # the library's (seed) 6 kbar
    assert "damage" in build_plan(deck).fields
    floor = load_deck(DECKS / "spall_al_1d.yaml", ["materials.al6061.fracture.mode=floor"])
    assert "damage" not in build_plan(floor).fields                 # a floor keeps no state
    plain = load_deck(DECKS / "plate_impact_al_1d.yaml")
    assert set(build_plan(plain).fields).isdisjoint(
        {"damage", "S_intact", "flaws"})
    # the resolved deck loads back to itself
    from sphinx_py.config.schema import Deck
    assert Deck.model_validate(deck.model_dump(mode="json")) == deck


@pytest.mark.unit
def test_library_merges_only_the_chosen_models_constants():
    raw = {"library": "al_6061_t6", "strength": {"type": "elastic_plastic"},
           "fracture": {"model": "void_fraction", "max_void_fraction": 0.1}}
    out = library.expand_library_references({"materials": {"a": raw}})["materials"]["a"]
    assert out["fracture"]["spall_strength"] == "6 kbar"        # void_fraction takes one too
    raw["fracture"] = {"model": "spall", "mode": "floor"}
    out = library.expand_library_references({"materials": {"a": raw}})["materials"]["a"]
    assert out["fracture"] == {"spall_strength": "6 kbar", "model": "spall", "mode": "floor"}


@pytest.mark.unit
def test_fracture_without_strength_is_refused():
    with pytest.raises(DeckError, match="fracture needs a strength section"):
        load_deck(DECKS / "spall_al_1d.yaml", ["materials.al6061.strength=null"])


# half the deck's resolution (150 particles), for the CI time
COARSE = ["bodies.0.lattice.spacing=0.002 cm", "bodies.1.lattice.spacing=0.002 cm"]


def _run(out, *overrides):
    deck = load_deck(DECKS / "spall_al_1d.yaml", [f"run.output_dir={out}", "run.progress=off",
                                                  *COARSE, *overrides])
    return run(deck, Communicator.serial())


def _final(out):
    _, c = read_snapshot(Path(out) / "snapshots" / "latest.h5")
    order = np.argsort(c["id"])
    return {k: v[order] for k, v in c.items()}


@pytest.mark.slow
@pytest.mark.regression
def test_spall_deck_fails_inside_the_target_and_failed_particles_hold_no_tension(tmp_path):
    """The release waves cross 1 mm from the target's back face (x = 0.1 cm): the failed
    particles lie in the target around that plane, carry P >= 0 and S = 0, the rest of the
    target holds its tension inside -p_spall, and the spalled layer flies off."""
    _run(tmp_path / "fail")
    c = _final(tmp_path / "fail")
    failed = c["damage"] == 1.0
    X0 = 0.002 * (c["id"] - 50) + 0.001        # initial position of the target's lattice
    assert 5 <= failed.sum() <= 40
    assert np.all(c["id"][failed] >= 50)                          # target only
    assert 0.06 < np.median(X0[failed]) < 0.14                    # around the crossing plane
    assert np.all(c["p"][failed] >= 0.0) and np.all(c["S"][failed] == 0.0)
    assert np.all(c["damage"][~failed] == 0.0)
    back = c["id"] >= 125
    assert c["v"][back, 0].mean() > 0.04          # the spalled layer: ~ 2 u_p = 0.5 km/s
    # with the floor the material never fails and its pressure stays >= -p_spall
    _run(tmp_path / "floor", "materials.al6061.fracture.mode=floor", "run.end_time=0.9 us")
    floor = _final(tmp_path / "floor")
    assert "damage" not in floor
    assert floor["p"].min() >= -0.6 * GPA * (1 + 1e-12)


@pytest.mark.slow
@pytest.mark.regression
def test_spall_restart_continues_bitwise(tmp_path):
    common = ["run.end_time=0.9 us", "run.snapshot_every=null"]
    _run(tmp_path / "whole", *common, "run.max_steps=1300")
    _run(tmp_path / "split", *common, "run.max_steps=1000", "checkpoint.every_steps=1000")
    deck = load_deck(DECKS / "spall_al_1d.yaml", [f"run.output_dir={tmp_path / 'split'}",
                                                  "run.progress=off", *COARSE, *common,
                                                  "run.max_steps=1300"])
    run(deck, Communicator.serial(), restart="latest")
    a, b = _final(tmp_path / "whole"), _final(tmp_path / "split")
    assert a["damage"].sum() > 0
    for name in a:
        assert np.array_equal(a[name], b[name]), name


@pytest.mark.unit
def test_per_material_h_max_ratio_overrides_the_global_upper_ratio():
    from sphinx_py.integrate.leapfrog import smoothing_densities
    deck = load_deck(DECKS / "spall_al_1d.yaml", ["materials.al6061.h_max_ratio=1.25"])
    low, high = smoothing_densities(build_plan(deck))
    rho0 = deck.materials["al6061"].eos.rho0
    assert low[0] == pytest.approx(rho0 / 1.25) and high[0] == pytest.approx(rho0 / 0.2)
    low, _ = smoothing_densities(build_plan(load_deck(DECKS / "spall_al_1d.yaml")))
    assert low[0] == pytest.approx(rho0 / 2.0)                  # physics.smoothing.h_ratios
