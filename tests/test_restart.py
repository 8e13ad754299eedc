"""Checkpoint/restart through the command line, on 1, 2 and 3 MPI ranks.

Split runs (N steps, checkpoint, restart, the rest) must match an uninterrupted run: to the bit on
the same rank count, to 1e-12 of each field's scale across rank counts (to the bit in
deterministic mode).  Damaged checkpoints fall back to the previous one, a job killed mid-write
leaves a usable checkpoint, SIGTERM on one rank stops every rank with a checkpoint and status 75,
and deck changes that would alter the physics are refused.
"""
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from sphinx_py.config.loader import load_deck
from sphinx_py.config.restart import check_restart_changes
from sphinx_py.errors import DeckError

from command_line import MPIEXEC, REPO, final_state, run_sphinx

SEDOV = ["-P", "run.progress=off", "-P", "bodies.0.lattice.spacing=0.02 cm",
         "-P", "energy_deposition.0.region.radius=0.045 cm", "-P", "run.end_time=0.03 us",
         "-P", "run.snapshot_every=null"]

pytestmark = pytest.mark.regression


def sphinx(out, ranks, *args, deck="sedov_2d.yaml", timeout=300, check=True):
    return run_sphinx(REPO / "decks" / deck, [*SEDOV, "-P", f"run.output_dir={out}", *args],
                      ranks, timeout, check)


def split_run(tmp_path, name, writer_ranks, reader_ranks, *extra):
    out = tmp_path / name
    sphinx(out, writer_ranks, "-P", "run.max_steps=40", "-P", "checkpoint.every_steps=20", *extra)
    assert (out / "checkpoints" / "chk_00000040.h5").exists()
    done = sphinx(out, reader_ranks, "--restart", "latest", *extra)
    assert "restarting from" in done.stdout and "run.max_steps" in done.stdout
    return final_state(out)


def assert_close(a, b, rtol):
    for name in ("x", "v", "rho", "u", "h"):
        scale = np.max(np.abs(a[name]))
        assert np.max(np.abs(a[name] - b[name])) <= rtol * scale, name


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory):
    base = tmp_path_factory.mktemp("full")
    states = {}
    for ranks in (1, 2):
        sphinx(base / f"full{ranks}", ranks)
        states[ranks] = final_state(base / f"full{ranks}")
    sphinx(base / "det1", 1, "-P", "parallel.deterministic=true")
    states["det"] = final_state(base / "det1")
    return states


@pytest.mark.slow
@pytest.mark.parametrize("ranks", [1, 2])
def test_split_run_is_bit_identical_on_the_same_rank_count(tmp_path, uninterrupted, ranks):
    resumed = split_run(tmp_path, f"split{ranks}", ranks, ranks)
    for name, column in uninterrupted[ranks].items():
        assert np.array_equal(column, resumed[name]), name


@pytest.mark.slow
@pytest.mark.parametrize("writer, reader", [(2, 1), (1, 2), (2, 3)])
def test_restart_on_another_rank_count(tmp_path, uninterrupted, writer, reader):
    resumed = split_run(tmp_path, f"cross{writer}{reader}", writer, reader)
    assert np.array_equal(resumed["id"], uninterrupted[1]["id"])
    assert_close(uninterrupted[1], resumed, 1e-12)


@pytest.mark.slow
def test_restart_across_rank_counts_is_bitwise_in_deterministic_mode(tmp_path, uninterrupted):
    resumed = split_run(tmp_path, "det", 2, 3, "-P", "parallel.deterministic=true")
    for name in ("x", "v", "rho", "u", "h"):
        assert np.array_equal(uninterrupted["det"][name], resumed[name]), name


@pytest.mark.slow
def test_damaged_newest_checkpoint_falls_back_to_the_previous(tmp_path):
    out = tmp_path / "damaged"
    sphinx(out, 1, "-P", "run.max_steps=40", "-P", "checkpoint.every_steps=20")
    newest = out / "checkpoints" / "chk_00000040.h5"
    with open(newest, "r+b") as raw:
        raw.truncate(newest.stat().st_size // 3)
    done = sphinx(out, 1, "--restart", "latest")
    assert "chk_00000040.h5 is damaged" in done.stdout + done.stderr
    assert "restarting from" in done.stdout and "chk_00000020.h5" in done.stdout


def test_forbidden_deck_change_is_refused(tmp_path):
    out = tmp_path / "refused"
    sphinx(out, 1, "-P", "run.max_steps=20", "-P", "checkpoint.every_steps=20")
    done = sphinx(out, 1, "--restart", "latest", "-P", "physics.viscosity.alpha=0.5",
                  check=False)
    assert done.returncode == 2
    assert "physics.viscosity.alpha" in done.stderr and "cannot change on restart" in done.stderr
    assert "Traceback" not in done.stderr


def _rank_pids(marker: str) -> list[int]:
    """Python processes of a run, found by its unique output directory on the command line."""
    pids = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                cmdline = (entry / "cmdline").read_bytes().split(b"\0")
            except OSError:
                continue
            if cmdline and b"python" in Path(cmdline[0].decode(errors="ignore")).name.encode() \
                    and any(marker.encode() in part for part in cmdline):
                pids.append(int(entry.name))
    return pids


def _long_run(out, ranks, *extra):
    command = [sys.executable, "-m", "sphinx_py", str(REPO / "decks" / "sedov_2d.yaml"),
               "-P", "run.progress=off", "-P", "run.end_time=10 us", "-P", "run.snapshot_every=null",
               "-P", "bodies.0.lattice.spacing=0.01 cm", "-P", f"run.output_dir={out}", *extra]
    if ranks > 1:
        command = [MPIEXEC, "-n", str(ranks), *command]
    return subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            cwd=REPO)


def _wait_for(path_glob, directory, timeout=120):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if list(Path(directory).glob(path_glob)):
            return
        time.sleep(0.05)
    raise AssertionError(f"nothing matched {path_glob} in {directory}")


@pytest.mark.slow
def test_sigterm_to_one_rank_checkpoints_and_stops_all(tmp_path):
    out = tmp_path / "sigterm"
    job = _long_run(out, 2)
    _wait_for("diagnostics.csv", out)
    time.sleep(1.0)
    pids = _rank_pids(str(out))
    assert len(pids) == 2, pids
    os.kill(pids[1], signal.SIGTERM)
    stdout, stderr = job.communicate(timeout=120)
    assert job.returncode == 75, stdout + stderr
    assert "stopped early (SIGTERM)" in stdout
    assert len(list((out / "checkpoints").glob("chk_*.h5"))) == 1


def test_stop_file_and_wall_clock_limit(tmp_path):
    out = tmp_path / "stopfile"
    job = _long_run(out, 1)
    _wait_for("diagnostics.csv", out)
    (out / "STOP").write_text("")
    stdout, stderr = job.communicate(timeout=120)
    assert job.returncode == 75 and "STOP file" in stdout, stdout + stderr
    assert not (out / "STOP").exists()
    done = subprocess.run([sys.executable, "-m", "sphinx_py", str(REPO / "decks" / "sedov_2d.yaml"),
                           "-P", "run.progress=off", "-P", "run.end_time=10 us",
                           "-P", f"run.output_dir={tmp_path / 'wall'}", "--max-wall-time", "2 s"],
                          capture_output=True, text=True, timeout=300, cwd=REPO)
    assert done.returncode == 75 and "wall-clock limit" in done.stdout, done.stdout + done.stderr


@pytest.mark.slow
def test_kill_during_checkpoint_writes_leaves_a_usable_checkpoint(tmp_path):
    """SIGKILL at random moments of a run that checkpoints every step (most of its time is
    spent writing them); every time, the newest complete checkpoint must restart the run."""
    rng = np.random.default_rng(7)
    out = tmp_path / "killed"
    for attempt in range(3):
        job = _long_run(out, 1, "-P", "checkpoint.every_steps=1", "-P", "checkpoint.keep=2",
                        "--restart", "auto")
        _wait_for("checkpoints/chk_*.h5", out)
        time.sleep(float(rng.uniform(0.2, 1.0)))
        job.kill()
        job.wait(timeout=60)
    assert list((out / "checkpoints").glob("chk_*.h5"))
    done = subprocess.run([sys.executable, "-m", "sphinx_py", str(REPO / "decks" / "sedov_2d.yaml"),
                           "-P", "run.progress=off", "-P", "bodies.0.lattice.spacing=0.01 cm",
                           "-P", f"run.output_dir={out}", "-P", "run.end_time=10 us",
                           "-P", "run.snapshot_every=null", "-P", "run.max_steps=5",
                           "--restart", "latest"], capture_output=True, text=True, timeout=300,
                          cwd=REPO)
    assert "restarting from" in done.stdout, done.stdout + done.stderr
    assert done.returncode == 0, done.stderr


def test_checkpoint_from_before_a_new_key_restarts_with_its_default():
    """A checkpoint written before a deck key existed (5dce30e had no integrator.dt_collapse
    and no division section) has no such key: left at its default it is not a change; a new
    physics section is refused; a stop threshold may be relaxed (a run the dt-collapse guard
    stopped can go on)."""
    sedov = REPO / "decks" / "sedov_2d.yaml"
    deck = load_deck(sedov)
    old = deck.model_dump(mode="json")
    del old["integrator"]["dt_collapse"]
    del old["division"]
    text = yaml.safe_dump(old, sort_keys=False)
    assert check_restart_changes(text, deck) == []
    with pytest.raises(DeckError, match="division"):
        check_restart_changes(text, load_deck(sedov, ["division.every=5"]))
    relaxed = check_restart_changes(text, load_deck(sedov, ["integrator.dt_collapse=0.001"]))
    assert relaxed == ["integrator.dt_collapse: 0.01 -> 0.001"]


def test_checkpoint_from_before_the_expanded_branch_keeps_the_linear_form():
    """A checkpoint from before Mie-Grueneisen's `expansion` key (0b92b9f) ran the linear
    expanded form: continuing it under today's default (the Tillotson-like fade) would change
    its physics mid-run, so that is refused, naming the key; set to the linear form it goes on."""
    ws12 = REPO / "decks" / "ws12.yaml"
    deck = load_deck(ws12)
    old = deck.model_dump(mode="json")
    for material in old["materials"].values():
        del material["eos"]["expansion"]
    text = yaml.safe_dump(old, sort_keys=False)
    with pytest.raises(DeckError, match=r"materials\.al2219\.eos\.expansion\.alpha"):
        check_restart_changes(text, deck)
    linear = [f"materials.{name}.eos.expansion={{alpha: 0, beta: 0}}" for name in old["materials"]]
    assert check_restart_changes(text, load_deck(ws12, linear)) == []
