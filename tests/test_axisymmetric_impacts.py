"""Impacts and converging flows in 2D r-z (issue 9): bodies of revolution, finite state at 5 and
30 km/s, the cylindrical Noh problem on the axis, and the guards that stop a run whose state
has gone bad instead of letting it hang.

Reference numbers: the Noh (1987) cylindrical solution (post-shock density 16 rho0 for gamma 5/3,
shock radius t/3, analysis/noh.py); a sphere's volume 4/3 pi R^3; energy and axial momentum are
conserved by the scheme to truncation error (physics/axisymmetric.py, docs/physics.md)."""
import csv
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from sphinx_py.cli import main
from sphinx_py.config.loader import load_deck
from sphinx_py.io.snapshot import read_snapshot
from sphinx_py.neighbours.cell_list import NonFiniteGeometry, PairList
from sphinx_py.scene.build import build_bodies

REPO = Path(__file__).resolve().parents[1]
MPIEXEC = os.environ.get("MPIEXEC") or shutil.which("mpiexec.mpich") or shutil.which("mpiexec")

# Aluminium (Tillotson, Melosh 1989, Impact Cratering, table AII.3) with the library's
# 6061-T6 Johnson-Cook strength: the rod-onto-plate case of issue 9, at half its resolution.
ROD_ON_PLATE = """
run: {{end_time: {end} us, progress: 'off', output_dir: '{out}'}}
domain: {{ndim: 2, geometry: axisymmetric}}
materials:
  al:
    library: al_6061_t6
    eos: {{type: tillotson, rho0: 2.7 g/cm^3, a: 0.5, b: 1.63, A: 75.2 GPa, B: 65 GPa,
           alpha: 5, beta: 5, E0: 5 MJ/kg, E_iv: 3 MJ/kg, E_cv: 13.9 MJ/kg}}
    strength: {{type: johnson_cook}}
bodies:
  - {{name: projectile, material: al, region: {region}, lattice: {{spacing: {dx} cm}},
     density: 2.7 g/cm^3, velocity: [0 km/s, -{speed} km/s], specific_energy: 0 J/kg}}
  - {{name: plate, material: al, lattice: {{spacing: {dx_plate} cm}}, density: 2.7 g/cm^3,
     specific_energy: 0 J/kg,
     region: {{shape: plate, normal: y, position: -{thickness} cm, thickness: {thickness} cm,
              radius: {plate_radius} cm}}}}
physics: {{smoothing: {{eta: 1.3}}}}
"""
ROD = "{shape: cylinder, base: [0 cm, 0.0125 cm], radius: 0.2 cm, length: 0.4 cm}"
SPHERE = "{shape: sphere, centre: [0 cm, 0.5 cm], radius: 0.475 cm}"


def write_deck(tmp_path, name, **values):
    path = tmp_path / f"{name}.yaml"
    path.write_text(ROD_ON_PLATE.format(out=tmp_path / name, **values))
    return path


def history(run_dir):
    with open(Path(run_dir) / "diagnostics.csv") as f:
        return list(csv.DictReader(f))


@pytest.mark.unit
def test_sphere_on_the_axis_is_a_body_of_revolution(tmp_path, capsys):
    """A sphere centred on the axis keeps only r > 0, with positive ring masses whose sum is
    the sphere's mass, and the dry run reports it."""
    deck = load_deck(write_deck(tmp_path, "sphere", end=1, region=SPHERE, dx=0.025, speed=5,
                                dx_plate=0.0127, thickness=0.0381, plate_radius=2))
    arrays, counts = build_bodies(deck)
    sphere = slice(0, counts[0])
    r = arrays["x"][sphere, 0]
    assert r.min() == pytest.approx(0.0125) and np.all(arrays["m"] > 0)
    exact = 4.0 / 3.0 * math.pi * 0.475 ** 3 * 2.7
    assert abs(arrays["m"][sphere].sum() / exact - 1) < 0.02     # lattice staircase at 19 cells
    assert main([str(tmp_path / "sphere.yaml"), "--dry-run"]) == 0
    assert "(of revolution)" in capsys.readouterr().out


@pytest.mark.slow
@pytest.mark.parametrize("speed", [5, 30])
def test_rod_onto_plate_stays_finite_and_conservative(tmp_path, speed):
    """Issue 9's rod onto a 0.3 cm plate, to 0.5 us: before the axis treatment and the
    density-product stress form, 30 km/s went non-finite at the axis (and 5 km/s with summation
    density); now the state stays finite and the total energy within 1e-3 (measured 2e-4)."""
    path = write_deck(tmp_path, f"rod{speed}", end=0.5, region=ROD, dx=0.025, speed=speed,
                      dx_plate=0.025, thickness=0.3, plate_radius=1)
    assert main([str(path)]) == 0
    rows = history(tmp_path / f"rod{speed}")
    drift = float(rows[-1]["total"]) / float(rows[0]["total"]) - 1
    assert abs(drift) < 1e-3, drift
    axial = float(rows[-1]["momentum_y"]) / float(rows[0]["momentum_y"]) - 1
    assert abs(axial) < 1e-3, axial
    _, snap = read_snapshot(tmp_path / f"rod{speed}" / "snapshots" / "latest.h5")
    assert np.all(np.isfinite(snap["x"])) and np.all(snap["rho"] > 0) and np.all(snap["h"] > 0)
    assert np.all(snap["x"][:, 0] >= 0)


@pytest.mark.slow
def test_sphere_onto_thin_plate(tmp_path):
    """The seed's bumper geometry (0.475 cm sphere, 0.0381 cm sheet) at 6.75 km/s, coarse, to
    2 us: finite, energy within 1e-3 (measured 5e-5)."""
    path = write_deck(tmp_path, "bumper", end=2, region=SPHERE, dx=0.025, speed=6.75,
                      dx_plate=0.0127, thickness=0.0381, plate_radius=2)
    assert main([str(path)]) == 0
    rows = history(tmp_path / "bumper")
    assert abs(float(rows[-1]["total"]) / float(rows[0]["total"]) - 1) < 1e-3


@pytest.mark.slow
@pytest.mark.accuracy
def test_cylindrical_noh_in_rz(tmp_path):
    """decks/noh_rz.yaml (80 x 8 particles) to t = 0.6: the converging flow onto the axis runs to
    the end with the plateau within 5% of the exact 16 (Noh 1987) and the shock within 5% of
    r = 0.2 (measured: 15.24 and 0.207)."""
    from sphinx_py.analysis.compare import compare_snapshot
    out = tmp_path / "noh"
    assert main([str(REPO / "decks" / "noh_rz.yaml"), "-P", f"run.output_dir={out}",
                 "-P", "run.progress=off"]) == 0
    result = compare_snapshot(out / "snapshots" / "latest.h5")
    assert result.post_shock_density_exact == pytest.approx(16.0)
    assert abs(result.post_shock_density_rel_error) < 0.05, result
    assert abs(result.shock_radius_rel_error) < 0.05, result


@pytest.mark.unit
@pytest.mark.timeout(60)
def test_pair_search_refuses_non_finite_positions():
    """A NaN coordinate once made the cell-size loop of the pair search run for ever."""
    x = np.random.default_rng(1).random((50, 2))
    h = np.full(50, 0.1)
    x[17, 1] = np.nan
    with pytest.raises(NonFiniteGeometry) as err:
        PairList().build(x, h, 50, 2.0)
    assert err.value.row == 17
    x[17, 1] = 0.5
    h[3] = 0.0
    with pytest.raises(NonFiniteGeometry):
        PairList().build(x, h, 50, 2.0)


@pytest.mark.unit
def test_energy_drift_beyond_the_tolerance_stops_the_run(tmp_path, capsys):
    path = write_deck(tmp_path, "drift", end=0.2, region=ROD, dx=0.05, speed=5, dx_plate=0.05,
                      thickness=0.3, plate_radius=0.5)
    assert main([str(path), "-P", "integrator.energy_tolerance=1e-9"]) == 3
    message = capsys.readouterr().err
    assert "integrator.energy_tolerance" in message and "id " in message
    assert (tmp_path / "drift" / "snapshots" / "snap_0000.h5").exists()


INJECT_NAN_H = r'''
import sys
from sphinx_py.integrate import leapfrog
real_step = leapfrog.Leapfrog.step

def step(self, particles, dt):
    self.steps = getattr(self, "steps", 0) + 1
    if self.steps == 3 and self.rates.comm.rank == 1:
        particles.h[0] = float("nan")      # after the h update: the guard must see it
        real_guard = self.guard
        self.guard = lambda p: (p.h.__setitem__(0, float("nan")), real_guard(p))
    return real_step(self, particles, dt)

leapfrog.Leapfrog.step = step
from sphinx_py.cli import main
sys.exit(main(sys.argv[1:]))
'''


@pytest.mark.slow
@pytest.mark.regression
@pytest.mark.timeout(180)
def test_nan_h_on_one_rank_stops_both_ranks_in_that_step(tmp_path):
    """An injected NaN smoothing length on rank 1 of 2: both ranks stop in the same step with
    exit status 3, the message names the particle, its rank and the field, and the first
    snapshot is intact."""
    script = tmp_path / "inject.py"
    script.write_text(INJECT_NAN_H)
    out = tmp_path / "run"
    done = subprocess.run(
        [MPIEXEC, "-n", "2", sys.executable, str(script), str(REPO / "decks" / "closed_box_2d.yaml"),
         "-P", "run.progress=off", "-P", f"run.output_dir={out}",
         "-P", "bodies.0.lattice.spacing=0.025 cm"],
        cwd=REPO, capture_output=True, text=True, timeout=150)
    assert done.returncode == 3, done.stderr
    assert "step 3" in done.stderr and "rank 1" in done.stderr
    assert "smoothing length" in done.stderr
    assert read_snapshot(out / "snapshots" / "snap_0000.h5")[1]["x"].shape[0] > 0


@pytest.mark.unit
def test_radial_and_linear_initial_velocities(tmp_path):
    """`velocity: {radial: ...}` about a point or an axis, and `{rate: ...}` along an axis."""
    from sphinx_py.scene.velocities import initial_velocity
    deck = load_deck(REPO / "decks" / "noh_rz.yaml", [f"run.output_dir={tmp_path}"])
    v = initial_velocity(deck.bodies[0].velocity, np.array([[0.3, 0.05], [0.01, 0.09]]))
    assert np.allclose(v, [[-1.0, 0.0], [-1.0, 0.0]])          # toward the axis, not a point
    point = load_deck(REPO / "decks" / "noh_rz.yaml", [
        f"run.output_dir={tmp_path}", "bodies.0.velocity={radial: 2 cm/us, centre: [0 cm, 0 cm]}"])
    v = initial_velocity(point.bodies[0].velocity, np.array([[3.0, 4.0], [0.0, 0.0]]))
    assert np.allclose(v, [[1.2, 1.6], [0.0, 0.0]])            # diverging; at rest on the centre
    linear = load_deck(REPO / "decks" / "noh_rz.yaml", [
        f"run.output_dir={tmp_path}",
        "bodies.0.velocity={rate: 1e4 1/s, along: y, origin: 0.05 cm}"])
    v = initial_velocity(linear.bodies[0].velocity, np.array([[0.2, 0.1], [0.2, 0.0]]))
    assert np.allclose(v[:, 1], [1e-2 * 0.05, -1e-2 * 0.05]) and np.all(v[:, 0] == 0)


@pytest.mark.unit
@pytest.mark.parametrize("override, key", [
    ("bodies.0.velocity={radial: -1 cm/us, centre: [0.1 cm, 0 cm]}", "bodies[0].velocity.centre"),
    ("bodies.0.velocity={radial: -1 cm/us, centre: [0 cm]}", "bodies[0].velocity.centre"),
    ("bodies.0.velocity={rate: 1 1/s, along: z}", "bodies[0].velocity.along"),
    ("bodies.0.velocity=5 cm/us", "bodies[0].velocity")])
def test_bad_initial_velocity_names_the_key(tmp_path, capsys, override, key):
    assert main([str(REPO / "decks" / "noh_rz.yaml"), "--dry-run", "-P", override,
                 "-P", f"run.output_dir={tmp_path}"]) == 2
    assert key in capsys.readouterr().err


@pytest.mark.unit
def test_time_step_collapse_names_the_particle_and_the_criterion():
    """The density-rate limit of an expanding particle sets the step, and the report says so."""
    from sphinx_py.integrate.timestep import CRITERIA, time_step_limits
    n = 4
    h, cs, mu, a = np.full(n, 0.01), np.full(n, 0.5), np.zeros(n), np.zeros((n, 2))
    rho, drho = np.full(n, 2.7), np.zeros(n)
    drho[2] = -2.7e6                       # a volume doubling every 1e-6 us
    dt, row, criterion = time_step_limits(h, cs, mu, a, rho, drho, n, 0.3, 1.0, 2.0, 0.25,
                                          np.zeros(n, np.int32), np.full(1, -np.inf))
    assert row == 2 and CRITERIA[criterion].startswith("density rate")
    assert dt == pytest.approx(0.3 * 2.7 / 2.7e6)


@pytest.mark.slow
@pytest.mark.regression
@pytest.mark.timeout(240)
def test_rz_impact_on_two_ranks(tmp_path):
    """The 30 km/s rod onto the plate on 2 ranks (the axis mirrors meet the halo): finite, the
    same energy bound as on one rank."""
    path = write_deck(tmp_path, "rod2", end=0.3, region=ROD, dx=0.025, speed=30, dx_plate=0.025,
                      thickness=0.3, plate_radius=1)
    done = subprocess.run([MPIEXEC, "-n", "2", sys.executable, "-m", "sphinx_py", str(path)],
                          cwd=REPO, capture_output=True, text=True, timeout=200)
    assert done.returncode == 0, done.stderr
    rows = history(tmp_path / "rod2")
    assert abs(float(rows[-1]["total"]) / float(rows[0]["total"]) - 1) < 1e-3
