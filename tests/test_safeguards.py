"""The safeguards of issue 19, each named in its message when it acts:

- a time step below integrator.dt_min, or below integrator.dt_collapse of the largest step so
  far, names the particle, rank, material, position, h, sound speed and the limiting criterion
  (Courant, viscosity, force, density/h rate);
- per-material density and specific-energy floors (materials.<name>.floors, with units) act and
  say so, naming the material, the step and the first particle;
- a speed or energy that jumps by orders of magnitude in one step stops the run, naming the
  particle, before it is non-finite (diagnostics/jump_watch.py);
- injected faults (NaN energy, negative density, zero h; a speed jump) on rank 1 of 2 stop both
  ranks within the step, exit status 3, naming the particle and the rank, with the earlier
  snapshot and checkpoints intact.
"""
import os
import shutil
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np
import pytest

from sphinx_py.cli import main
from sphinx_py.diagnostics.jump_watch import JUMP, first_jump
from sphinx_py.integrate.timestep import CRITERIA, time_step_limits
from sphinx_py.io.snapshot import read_snapshot

REPO = Path(__file__).resolve().parents[1]
MPIEXEC = os.environ.get("MPIEXEC") or shutil.which("mpiexec.mpich") or shutil.which("mpiexec")
SOD = str(REPO / "decks" / "sod.yaml")


@pytest.mark.unit
def test_viscosity_is_named_when_the_viscous_signal_dominates():
    n = 3
    h, cs, mu, a = np.full(n, 0.01), np.full(n, 0.5), np.zeros(n), np.zeros((n, 1))
    rho, drho = np.ones(n), np.zeros(n)
    mu[1] = 5.0                         # 1.2 beta mu = 12 >> c = 0.5
    dt, row, criterion = time_step_limits(h, cs, mu, a, rho, drho, n, 0.3, 1.0, 2.0, 0.25,
                                          np.zeros(n, np.int32), np.full(1, -np.inf))
    assert row == 1 and CRITERIA[criterion].startswith("viscosity")
    assert dt == pytest.approx(0.3 * 0.01 / (0.5 + 1.2 * (0.5 + 2.0 * 5.0)))
    mu[1] = 0.0
    dt, row, criterion = time_step_limits(h, cs, mu, a, rho, drho, n, 0.3, 1.0, 2.0, 0.25,
                                          np.zeros(n, np.int32), np.full(1, -np.inf))
    assert CRITERIA[criterion].startswith("Courant (sound")


@pytest.mark.unit
def test_dt_collapse_message_names_particle_rank_material_and_criterion(tmp_path, capsys):
    code = main([SOD, "-P", f"run.output_dir={tmp_path}", "-P", "run.progress=off",
                 "-P", "integrator.dt_min=1 us"])
    err = capsys.readouterr().err
    assert code == 3, err
    for words in ("fell below integrator.dt_min", "particle id", "(rank 0, material gas)",
                  "h = ", "sound speed", "density", "limit"):
        assert words in err, (words, err)
    assert any(c.split(" (")[0] in err for c in CRITERIA)


@pytest.mark.unit
def test_a_step_fallen_below_dt_collapse_of_the_largest_stops_naming_the_particle(tmp_path,
                                                                                   capsys):
    # Sod's step shrinks by a few percent as its shock forms: with dt_collapse 0.99 that is a
    # "collapse" (the default 0.01 asks for a hundredfold fall: the WS-12 hull-face runaway)
    code = main([SOD, "-P", f"run.output_dir={tmp_path}", "-P", "run.progress=off",
                 "-P", "integrator.dt_collapse=0.99"])
    err = capsys.readouterr().err
    assert code == 3, err
    for words in ("fell below integrator.dt_collapse = 0.99 of the largest step so far",
                  "particle id", "(rank 0, material gas)", "sound speed", "limit"):
        assert words in err, (words, err)


@pytest.mark.unit
def test_the_dt_collapse_reference_is_checkpointed(tmp_path, capsys):
    """A restart compares with the largest step of the whole run, not of its own first steps."""
    import csv
    from sphinx_py.io.checkpoint import read_checkpoint
    from sphinx_py.parallel.comm import Communicator
    code = main([SOD, "-P", f"run.output_dir={tmp_path}", "-P", "run.progress=off",
                 "-P", "run.max_steps=6", "-P", "checkpoint.every_steps=6"])
    assert code == 0, capsys.readouterr().err
    [path] = sorted((tmp_path / "checkpoints").glob("*.h5"))
    _, state, _ = read_checkpoint(path, Communicator.serial())
    with open(tmp_path / "diagnostics.csv") as f:
        steps = [float(row["dt"]) for row in csv.DictReader(f)][1:]
    assert state["dt_largest"] >= max(steps) > 0.0


@pytest.mark.unit
def test_floors_act_and_say_so(tmp_path, capsys):
    """The Sod low-pressure side starts at 200 MJ/kg (0.1 Mbar / (0.4 x 0.125 g/cm^3)) and
    0.125 g/cm^3, the high-pressure side at 250 MJ/kg: floors of 220 MJ/kg and 0.2 g/cm^3 raise
    the 44 low-side particles at the first step and the log names both floors (the energy they
    add is a real source: the energy guard is off here)."""
    code = main([SOD, "-P", f"run.output_dir={tmp_path}", "-P", "run.progress=off",
                 "-P", "run.end_time=0.01 us", "-P", "integrator.energy_tolerance=null",
                 "-P", "materials.gas.floors={specific_energy: 220 MJ/kg, density: 0.2 g/cm^3}"])
    err = capsys.readouterr().err
    assert code == 0, err
    assert "step 1: the specific-energy floor of material gas (2.2 cm^2/us^2) acted on 44 " in err
    assert "step 1: the density floor of material gas (0.2 g/cm^3) acted on 44 " in err
    assert "energy added" in err
    _, snap = read_snapshot(tmp_path / "snapshots" / "latest.h5")
    assert snap["u"].min() >= 2.2 and snap["rho"].min() >= 0.2


@pytest.mark.unit
def test_floor_keys_carry_units(tmp_path, capsys):
    code = main([SOD, "--dry-run", "-P", f"run.output_dir={tmp_path}",
                 "-P", "materials.gas.floors={density: 1e-6}"])
    assert code == 2
    assert "materials.gas.floors.density" in capsys.readouterr().err


@pytest.mark.unit
def test_first_jump_finds_the_runaway_and_ignores_hard_but_physical_kicks():
    ids = np.array([5, 3, 9])
    order = np.argsort(ids)
    speed = np.array([0.0, 1.0, 0.5])
    u = np.array([0.0, 0.1, 0.2])
    v = np.array([[1.9], [1.0], [0.5]])         # id 5 from rest to 1.9 cm/us: fine (scale 1)
    new_u = u.copy()
    args = (ids[order], order, speed, u)
    assert first_jump(*args, ids, v, new_u, 3, 1.0, JUMP)[0] == -1
    v[2, 0] = 200.0                              # id 9: 0.5 -> 200 cm/us, > 100 (0.5 + 1)
    assert first_jump(*args, ids, v, new_u, 3, 1.0, JUMP)[:2] == (2, 0)
    v[2, 0] = 0.5
    new_u[1] = 1e3                               # id 3: 0.1 -> 1e3 cm^2/us^2
    row, kind, old, new = first_jump(*args, ids, v, new_u, 3, 1.0, JUMP)
    assert (row, kind, old, new) == (1, 1, 0.1, 1e3)
    # a particle that arrived by migration (id 7) is not compared
    assert first_jump(*args, np.array([7]), np.array([[1e9]]), np.array([0.0]), 1, 1.0,
                      JUMP)[0] == -1


INJECT = r'''
import os, sys
from sphinx_py.integrate import leapfrog
mode = os.environ["SPHINX_G_FAULT"]
real_step = leapfrog.Leapfrog.step

def step(self, particles, dt):
    self.steps = getattr(self, "steps", 0) + 1
    if self.steps == 4 and self.rates.comm.rank == 1 and mode != "jump":
        real_guard = self.guard
        def guard(p):     # the state the step produced, as the guard sees it
            if mode == "nan_u":
                p.u[0] = float("nan")
            elif mode == "negative_rho":
                p.rho[0] = -1.0
            elif mode == "zero_h":
                p.h[0] = 0.0
            return real_guard(p)
        self.guard = guard
    result = real_step(self, particles, dt)
    if self.steps == 4 and self.rates.comm.rank == 1 and mode == "jump":
        particles.v[0] *= 1e4          # a runaway: finite, but four orders of magnitude up
        particles.v[0] += 1e3
    return result

leapfrog.Leapfrog.step = step
from sphinx_py.cli import main
sys.exit(main(sys.argv[1:]))
'''

FAULTS = {"nan_u": "specific energy", "negative_rho": "density", "zero_h": "smoothing length",
          "jump": "its speed jumped"}


@pytest.mark.regression
@pytest.mark.timeout(300)
@pytest.mark.parametrize("mode", sorted(FAULTS))
def test_injected_fault_on_one_rank_stops_both_ranks_in_that_step(tmp_path, mode):
    script = tmp_path / "inject.py"
    script.write_text(INJECT)
    out = tmp_path / "run"
    done = subprocess.run(
        [MPIEXEC, "-n", "2", sys.executable, str(script), str(REPO / "decks" / "closed_box_2d.yaml"),
         "-P", "run.progress=off", "-P", f"run.output_dir={out}",
         "-P", "bodies.0.lattice.spacing=0.025 cm", "-P", "checkpoint.every_steps=2"],
        cwd=REPO, capture_output=True, text=True, timeout=240,
        env={**os.environ, "SPHINX_G_FAULT": mode})
    assert done.returncode == 3, done.stderr
    assert "step 4" in done.stderr and "rank 1" in done.stderr and "particle id" in done.stderr
    assert FAULTS[mode] in done.stderr
    assert read_snapshot(out / "snapshots" / "snap_0000.h5")[1]["x"].shape[0] > 0
    checkpoints = sorted((out / "checkpoints").glob("*.h5"))
    assert checkpoints, list(out.iterdir())
    for path in checkpoints:                     # steps 2 (and not 4): complete and readable
        with h5py.File(path, "r") as f:
            assert f["particles"]["id"].shape[0] > 0
