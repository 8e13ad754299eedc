"""Issue 16 on 2 ranks: the low-resolution thin bumper (decks/bumper_6p75.yaml, ~270 particles)
in deterministic mode gives the same debris numbers on 1 and 2 ranks (the same state bitwise,
docs/parallel.md; the cross-rank catalogue sums are added in another order, so to round-off),
and the live picture is drawn from the gathered subsample of both ranks; and each impact deck at
low resolution run on 3 ranks (oversubscribed on a 2-core machine, as in
tests/test_division_ranks.py), checkpointed and resumed on 2 and on 1, ends in the state of the
uninterrupted 1-rank run to the bit (issue 16: each deck on 1, 2 and 3 ranks, restarts across
rank counts)."""

import numpy as np
import pytest

from sphinx_py.analysis.debris_cli import analyse_run, snapshots_of
from sphinx_py.config.loader import load_deck
from sphinx_py.driver import run
from sphinx_py.parallel.comm import Communicator

from command_line import REPO, final_state, run_sphinx

DECK = REPO / "decks" / "bumper_6p75.yaml"
OPTIONS = ["bodies.0.lattice.spacing=0.038 cm", "bodies.1.lattice.spacing=0.0381 cm",
           "bodies.1.region.radius=1.0 cm", "run.end_time=0.6 us", "run.snapshot_every=0.3 us",
           "run.progress=off", "parallel.deterministic=true"]
NUMBERS = ("leading_edge_cm", "leading_edge_velocity_km_s", "max_speed_km_s", "axial_extent_cm",
           "radial_extent_cm", "cloud_mass_g", "shield_hole_diameter_cm")


@pytest.mark.mpi
@pytest.mark.parallel(2)
@pytest.mark.slow
def test_bumper_debris_on_two_ranks_equals_one(tmp_run_dir):
    comm = Communicator()
    serial_dir = tmp_run_dir / "serial"
    if comm.is_root:
        run(load_deck(DECK, OPTIONS + [f"run.output_dir={serial_dir}"]), Communicator.serial())
    comm.barrier()
    two_dir = tmp_run_dir / "two"
    run(load_deck(DECK, OPTIONS + [f"run.output_dir={two_dir}", "output.live_picture_every=10"]),
        comm)
    comm.barrier()
    if not comm.is_root:
        return
    one = analyse_run(snapshots_of(serial_dir))[-1]
    two = analyse_run(snapshots_of(two_dir))[-1]
    assert one["cloud_particles"] == two["cloud_particles"] > 0
    for key in NUMBERS:
        assert two[key] == pytest.approx(one[key], rel=1e-12, abs=1e-14), key
    for name, mass in one["mass_by_phase_g"].items():
        assert two["mass_by_phase_g"][name] == pytest.approx(mass, rel=1e-12, abs=1e-15)
    assert (two_dir / "live.png").stat().st_size > 1000
    assert not (serial_dir / "live.png").exists()


# Each impact deck at low resolution (two or three layers across the thin bodies, small plates):
# run on 2 ranks with a checkpoint half-way, resumed from it on 1 rank, the same state to the
# bit at the end (deterministic mode: docs/parallel.md); through the first contact, with
# strength, spall fracture, phases and the fragment catalogue.
LOW_WS = ["bodies.1.region.radius=1 cm", "bodies.2.lattice.spacing=0.08 cm",
          "bodies.2.region.radius=1 cm"]
LOW_DECKS = {
    "bumper_6p75": OPTIONS[:3],
    "ws12": ["bodies.0.lattice.spacing=0.0434 cm", "bodies.1.lattice.spacing=0.0434 cm", *LOW_WS],
    "ws11_flat": ["bodies.0.lattice.spacing=0.0477 cm", "bodies.1.lattice.spacing=0.0477 cm",
                  *LOW_WS],
    "ws11_cupped": ["bodies.0.lattice.spacing=0.0477 cm", "bodies.1.lattice.spacing=0.0477 cm",
                    *LOW_WS],
}


def settings(out, options):
    return [*options, f"run.output_dir={out}", "run.progress=off", "parallel.deterministic=true",
            "run.max_steps=16"]


def sphinx(deck, out, ranks, options, *args):
    items = []
    for item in settings(out, options):
        items += ["-P", item]
    return run_sphinx(REPO / "decks" / f"{deck}.yaml", [*args, *items], ranks)


def assert_same_state(a, b):
    assert np.array_equal(a["id"], b["id"])
    for name in ("x", "v", "rho", "u", "h", "S", "damage", "phase", "fragment_id"):
        if name in a:
            assert np.array_equal(a[name], b[name]), name


@pytest.mark.slow
@pytest.mark.parametrize("deck", sorted(LOW_DECKS))
def test_deck_on_one_two_and_three_ranks_and_restarts_across_them(tmp_path, deck):
    """The same 16 steps on 1 rank (in this process), on 3 ranks with a checkpoint at step 8,
    and from that checkpoint on 2 ranks and on 1 (in this process): one state to the bit.  Two
    launches per deck (the in-process runs cost no start-up), through the first contact."""
    options = LOW_DECKS[deck]
    path = REPO / "decks" / f"{deck}.yaml"
    one, three = tmp_path / "one", tmp_path / "three"
    on_two, on_one = tmp_path / "three_then_two", tmp_path / "three_then_one"
    run(load_deck(path, settings(one, options)), Communicator.serial())
    sphinx(deck, three, 3, options, "-P", "checkpoint.every_steps=8")
    checkpoint = three / "checkpoints" / "chk_00000008.h5"
    assert checkpoint.exists()
    done = sphinx(deck, on_two, 2, options, "--restart", str(checkpoint))
    assert "restarting from" in done.stdout
    run(load_deck(path, settings(on_one, options)), Communicator.serial(),
        restart=str(checkpoint))
    reference = final_state(one)
    assert float(np.max(reference["rho"])) > 2.703 * 1.01   # the first contact has compressed
    for other in (three, on_two, on_one):
        assert_same_state(reference, final_state(other))
