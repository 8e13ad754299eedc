"""The benchmark command runs end to end and writes complete, sane JSON (no timing assertions:
performance is measured by `sphinx-py bench`, never asserted by a test)."""
import json
import math

import pytest

from sphinx_py.benchmark.measure import STAGES
from sphinx_py.benchmark.problems import PROBLEMS, SIZES
from sphinx_py.benchmark.run import main
from sphinx_py.scene.build import build_bodies

POSITIVE = ("particles", "steps", "wall_per_step_seconds", "wall_per_step_min_seconds",
            "wall_per_step_max_seconds", "particle_steps_per_second_per_core",
            "pair_interactions_per_second_per_core", "pairs_per_step", "neighbours_per_particle",
            "bytes_per_particle", "probed_step_seconds", "cores_used", "dt_mean_us",
            "cpu_per_step_seconds", "cpu_utilisation", "particle_steps_per_cpu_second_per_core")


def _positive_finite(value):
    return isinstance(value, (int, float)) and math.isfinite(value) and value > 0


@pytest.mark.unit
def test_sedov2d_tiny_json(tmp_path, capsys):
    out = tmp_path / "bench.json"
    assert main(["sedov2d", "--size", "tiny", "--repeat", "1", "--json", str(out)]) == 0
    doc = json.loads(out.read_text())
    assert doc["size"] == "tiny" and doc["repeat"] == 1
    (record,) = doc["problems"]
    assert record["name"] == "sedov2d" and record["ndim"] == 2
    for key in POSITIVE:
        assert _positive_finite(record[key]), (key, record[key])
    assert record["particles"] < 10_000  # tiny means a few thousand
    assert len(record["wall_seconds"]) == 1
    memory = record["bytes_per_particle_breakdown"]
    for key in ("fields", "pairs", "search_temporaries", "total"):
        assert _positive_finite(memory[key]), (key, memory[key])
    assert memory["total"] >= memory["fields"] + memory["pairs"]
    stages = record["stage_seconds_per_step"]
    assert set(stages) == set(STAGES)
    assert all(math.isfinite(v) and v >= 0 for v in stages.values())
    for stage in ("pair search", "density", "forces"):
        assert stages[stage] > 0, stage
    assert record["missing_probes"] == []
    assert record["status"] in ("PASS", "BELOW")
    assert record["target_particle_steps_per_second_per_core"] == 1.0e6
    assert record["pairs_identical_across_repeats"] is True
    text = capsys.readouterr().out
    assert "sedov2d" in text and "M" in text and ("PASS" in text or "BELOW" in text)


@pytest.mark.unit
def test_every_problem_deck_validates():
    for problem in PROBLEMS.values():
        for size in SIZES.values():
            deck = problem.deck(size)
            assert deck.domain.ndim == problem.ndim
            assert deck.physics.kernel == problem.kernel


@pytest.mark.unit
def test_default_sizes_are_large_enough():
    """The default problems are the ones the performance targets are quoted for."""
    minimum = {"sedov2d": 50_000, "sedov3d": 50_000, "sedov2d-wendland": 50_000,
               "sedov2d-division": 50_000, "tube1d": 20_000, "taylor2d": 50_000, "taylor3d": 50_000,
               "taylor2d-quadratic": 50_000, "taylor2d-spall": 50_000, "taylor2d-damage": 50_000}
    for name, problem in PROBLEMS.items():
        deck = problem.deck(SIZES["default"])
        assert sum(build_bodies(deck)[1]) >= minimum[name], name
    assert PROBLEMS["sedov2d-wendland"].deck(SIZES["default"]).physics.smoothing.eta == 1.6
    assert PROBLEMS["sedov2d"].deck(SIZES["default"]).bodies[0].lattice.type == "hexagonal"


@pytest.mark.slow
@pytest.mark.unit
def test_list_and_unknown_problem(capsys):
    assert main(["--list"]) == 0
    listed = capsys.readouterr().out
    assert all(name in listed for name in PROBLEMS)
    assert main(["no-such-problem"]) == 2


@pytest.mark.unit
def test_scaling_worker_steps_a_small_problem(tmp_path):
    """scripts/scaling.sh's worker (here in-process, one rank) times steps and writes its row."""
    from sphinx_py.benchmark import scaling
    out = tmp_path / "row.json"
    scaling.worker("2d", 0.01, steps=2, warmup=1, out=str(out))
    (result,) = json.loads(out.read_text())
    (row,) = result["ranks"]
    assert result["steps"] == 2 and result["elapsed"] > 0
    assert 1000 < row["owned"] < 5000 and row["pairs"] > row["owned"]


@pytest.mark.unit
def test_scaling_halves_of_the_oblique_deck_validate():
    """The independent half of the oblique problem keeps the lattice and halves the plate."""
    from sphinx_py.benchmark.scaling import DECKS, HALVES, PROBLEMS, QUIET
    from sphinx_py.config.loader import load_deck
    deck = load_deck(DECKS / PROBLEMS["oblique"][0], QUIET + HALVES["oblique"])
    plate = deck.bodies[1].region
    assert plate.lower[1] == 0.0 and plate.upper[1] > 3.0
