"""`sphinx-py study` (issue 18): the Pareto front and budget answers on made-up tables, the
study file's one-line errors, and a 2 x 2 shock-tube study run, interrupted and resumed."""
from __future__ import annotations

import csv
import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from sphinx_py.study import pareto
from sphinx_py.study.spec import StudyError, load_study

REPO = Path(__file__).resolve().parents[1]
NAN = math.nan


def row(name, cost, error, status="done", wall=None):
    return {"name": name, "status": status,
            "cost": None if status != "done" else {"core_seconds": cost,
                                                   "wall_seconds": cost if wall is None else wall},
            "errors": {"e": error}}


TABLE = [row("a", 1.0, 0.10), row("b", 2.0, 0.05), row("c", 2.0, 0.08),   # c: dominated by b
         row("d", 4.0, 0.05),                                            # d: dominated by b
         row("e", 8.0, 0.01), row("f", 8.0, 0.01),                       # tie: both on front
         row("x", NAN, NAN, status="failed"), row("y", 0.1, NAN, status="unstable"),
         row("z", 0.5, NAN)]                                             # finished, unmeasured


def test_pareto_front_ties_and_failed():
    assert pareto.pareto_front(TABLE, "core_seconds", "e") == ["a", "b", "e", "f"]
    assert pareto.pareto_front([row("x", 1, 1, status="failed")], "core_seconds", "e") == []


def test_budget_answers():
    assert pareto.cheapest_within(TABLE, "core_seconds", "e", 0.05) == "b"    # not d (dearer)
    assert pareto.cheapest_within(TABLE, "core_seconds", "e", 0.2) == "a"
    assert pareto.cheapest_within(TABLE, "core_seconds", "e", 0.01) == "e"    # tie: by name
    assert pareto.cheapest_within(TABLE, "core_seconds", "e", 0.001) is None
    assert pareto.most_accurate_within(TABLE, "e", 5.0) == "b"   # b and d tie: the cheaper
    assert pareto.most_accurate_within(TABLE, "e", 100.0) == "e"
    assert pareto.most_accurate_within(TABLE, "e", 0.5) is None  # y, z have no error
    # a cheap error tie, broken by cost rather than by name
    tied = [row("slow", 3.0, 0.02), row("fast", 1.0, 0.02, wall=1.0)]
    assert pareto.most_accurate_within(tied, "e", 10.0) == "fast"


def test_convergence_order():
    from sphinx_py.study.spec import Axis
    axis = Axis("res", ["bodies.0.lattice.spacing"], [["0.02 cm"], ["0.01 cm"], ["0.005 cm"]],
                ["h2", "h1", "h05"], "spacing")
    rows = [{"name": f"{lab}_{k}", "status": "done", "coords": {"res": lab, "k": k},
             "errors": {"e": c * h ** 2}} for k, c in (("a", 1.0), ("b", 3.0))
            for lab, h in (("h2", 0.02), ("h1", 0.01), ("h05", 0.005))]
    found = pareto.convergence_orders(rows, [axis], "e")
    assert len(found) == 2 and all(abs(g["order"] - 2.0) < 1e-9 for g in found)


def test_scalar_metric_against_finest_and_reference(tmp_path, monkeypatch):
    from sphinx_py.study import metrics
    study = load_study(_study(tmp_path, """
variants: [{name: coarse}, {name: fine}, {name: bad}, {name: finest_fails}]
metrics:
  - {name: r_fin, compare: shock_radius_sph, reference: finest}
  - {name: r_ref, compare: shock_radius_sph, reference: 0.5, relative: false}
"""))
    values = {"coarse": 0.45, "fine": 0.49}
    monkeypatch.setattr(metrics, "raw_value", lambda m, run_dir: values[Path(run_dir).parent.name])
    rows = [{"name": "coarse", "status": "done", "cost": {"particle_steps": 10}},
            {"name": "fine", "status": "done", "cost": {"particle_steps": 40}},
            {"name": "bad", "status": "unstable", "cost": None},
            {"name": "finest_fails", "status": "failed", "cost": None}]
    metrics.errors(study, rows)
    assert rows[0]["errors"]["r_fin"] == pytest.approx(0.04 / 0.49)
    assert rows[1]["errors"]["r_fin"] == 0.0          # the finest run itself
    assert rows[0]["errors"]["r_ref"] == pytest.approx(0.05)
    assert math.isnan(rows[2]["errors"]["r_fin"]) and math.isnan(rows[3]["errors"]["r_ref"])


def test_repeats_keep_the_fastest():
    from sphinx_py.study.runner import fastest
    first = {"wall_seconds": 2.0, "core_seconds": 4.0, "steps": 10}
    best = fastest(first, [{"wall_seconds": 1.5, "core_seconds": 3.0, "steps": 10},
                           {"wall_seconds": 1.8, "core_seconds": 3.6, "steps": 10}])
    assert best["wall_seconds"] == 1.5 and best["core_seconds"] == 3.0 and best["steps"] == 10
    assert best["wall_seconds_runs"] == [2.0, 1.5, 1.8]
    assert fastest(first, [None]) is None


def _study(tmp_path, text):
    path = tmp_path / "s.yaml"
    path.write_text(f"base: {REPO / 'decks' / 'shock_tube_90.yaml'}\n" + text)
    return path


@pytest.mark.parametrize("text, message", [
    ("metrics: [{l1: rho}]\naxes: [{key: physics.smoothing.eta}]\n",
     "axes[0].values: required key is missing"),
    ("metrics: [{l1: rhoo}]\naxes: [{key: physics.smoothing.eta, values: [1.2]}]\n",
     "metrics[0].l1 = 'rhoo': must be one of rho, v, p, u"),
    ("metrics: [{taylor: length}]\naxes: [{key: a.b, values: [1]}]\n",
     "metrics[0].reference: a scalar needs a reference"),
    ("metrics: [{l1: rho}]\nvariants: [{name: v, ranks: 0}]\n",
     "variants[0].ranks = 0: the rank count must be a whole number >= 1"),
    ("metrics: [{l1: rho}]\naxes: [{keys: [a.b, c.d], values: [[1, 2]]}]\n",
     "axes[0].name: an axis of several keys needs a name"),
    ("metrics: [{l1: rho}]\naxis: []\n", "axis: unknown key"),
    ("metrics: [{l1: rho}]\ncost: money\naxes: [{key: a.b, values: [1]}]\n",
     "cost = 'money': must be one of"),
])
def test_study_file_errors(tmp_path, text, message):
    with pytest.raises(StudyError) as err:
        load_study(_study(tmp_path, text))
    assert str(err.value).startswith(message)
    assert "\n" not in str(err.value)


def test_study_product_and_variants(tmp_path):
    study = load_study(_study(tmp_path, """
axes:
  - {key: physics.smoothing.eta, values: [1.2, 1.5]}
  - {name: res, keys: [bodies.0.lattice.spacing, bodies.1.lattice.spacing],
     values: [[0.01 cm, 0.04 cm], [0.005 cm, 0.02 cm]], resolution: spacing}
variants: [{name: two, set: {physics.kernel: wendland_c2}, ranks: 2}]
metrics: [{l1: rho}]
"""))
    names = [v.name for v in study.variants]
    assert names == ["eta=1.2_res=0", "eta=1.2_res=1", "eta=1.5_res=0", "eta=1.5_res=1", "two"]
    assert study.variants[-1].ranks == 2 and study.variants[0].ranks == 1
    assert study.variants[0].overrides["bodies.1.lattice.spacing"] == "0.04 cm"


STUDY = """
output_dir: {out}
cost: pair_interactions
set: {{run.snapshot_every: 0.2 us}}
axes:
  - {{key: physics.smoothing.eta, values: [1.2, 1.5]}}
  - {{key: physics.viscosity.alpha, values: [0.5, 1.0]}}
variants:
  - {{name: broken, set: {{physics.smoothing.eta: -1}}}}
metrics:
  - {{name: L1_rho, l1: rho}}
  - {{name: L1_p, l1: p}}
"""


def _cli(*args):
    return [sys.executable, "-m", "sphinx_py", "study", *map(str, args)]


@pytest.mark.slow
def test_study_runs_interrupts_and_resumes(tmp_path):
    out = tmp_path / "out"
    path = _study(tmp_path, STUDY.format(out=out))
    variants = out / "variants"
    # interrupt: one variant at a time; stop the study once the first is recorded
    proc = subprocess.Popen(_cli(path, "--jobs", 1, "--no-warmup"), cwd=tmp_path,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while not list(variants.glob("*/result.json")) and time.monotonic() < deadline:
        time.sleep(0.05)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=30)
    assert proc.returncode == 130, err
    first = {p.parent.name for p in variants.glob("*/result.json")}
    assert len(first) >= 1
    # resume: only the rest runs
    done = subprocess.run(_cli(path, "--jobs", 2, "--no-warmup", "--budget", 1.0, "--time", 1e6),
                          cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    started = {line.split()[2] for line in done.stdout.splitlines()
               if line.startswith("study: start")}
    names = {"eta=1.2_alpha=0.5", "eta=1.2_alpha=1.0", "eta=1.5_alpha=0.5",
             "eta=1.5_alpha=1.0", "broken"}
    assert started == names - first
    # the table, the front, the plot, the answers
    table = list(csv.DictReader(open(out / "results.csv")))
    assert {r["variant"] for r in table} == names
    by = {r["variant"]: r for r in table}
    assert by["broken"]["status"] == "failed" and "physics.smoothing.eta" in by["broken"]["message"]
    assert (out / "front.png").stat().st_size > 1000
    rows = [{"name": r["variant"], "status": r["status"],
             "cost": {"pair_interactions": float(r["pair_interactions"])} if r["status"] == "done"
             else None, "errors": {"L1_rho": float(r["L1_rho"] or "nan")}} for r in table]
    front = pareto.pareto_front(rows, "pair_interactions", "L1_rho")
    assert front and "broken" not in front
    assert {r["variant"] for r in table if r["on_front"] == "1"} == set(front)
    md = (out / "results.md").read_text()
    assert "Pareto front" in md and ", ".join(front) in md and "--budget 1" in md
    assert "the cheapest variant" in done.stdout and "the most accurate variant" in done.stdout
    for name in names - {"broken"}:
        assert 0 < float(by[name]["L1_rho"]) < 0.2
        # the cost figures are the run's own: its diagnostics table
        run = variants / name / "run"
        diag = list(csv.DictReader(open(run / "diagnostics.csv")))
        steps = int(diag[-1]["step"])
        assert int(by[name]["steps"]) == steps
        assert int(by[name]["pair_interactions"]) == sum(int(d["pairs"]) for d in diag[1:])
        assert int(by[name]["particle_steps"]) == steps * int(diag[-1]["n_particles"])
        assert float(by[name]["core_seconds"]) == pytest.approx(float(by[name]["wall_seconds"]))
        assert float(by[name]["peak_rss_mib"]) > 10
    # a third call runs nothing
    again = subprocess.run(_cli(path, "--no-warmup"), cwd=tmp_path, capture_output=True,
                           text=True, timeout=60)
    assert again.returncode == 0 and "study: start" not in again.stdout


def test_shipped_studies_load():
    for path in sorted((REPO / "studies").glob("*.yaml")):
        study = load_study(path)
        assert study.variants and study.metrics, path


def test_cli_reports_a_bad_study_in_one_line(tmp_path, capsys):
    from sphinx_py.cli import main
    path = _study(tmp_path, "metrics: [{l1: rho}]\naxes: [{key: a.b, values: [1], resolution: grid}]\n")
    assert main(["study", str(path)]) == 2
    err = capsys.readouterr().err.strip()
    assert err == (f"error: study {path}: axes[0].resolution = 'grid': must be 'spacing' or "
                   "'count'")


def test_failed_and_unstable_are_recorded_and_not_rerun(tmp_path, monkeypatch):
    from sphinx_py.study import runner
    study = load_study(_study(tmp_path, f"""
output_dir: {tmp_path / 'out'}
variants: [{{name: blows_up}}, {{name: crashes}}]
metrics: [{{l1: rho}}]
"""))
    codes = {"blows_up": "print('error: step 12: rho < 0 on particle 7', file=sys.stderr); "
                         "sys.exit(3)",
             "crashes": "sys.exit(5)"}
    monkeypatch.setattr(runner, "command", lambda s, v, repeat=0:
                        [sys.executable, "-c", "import sys; " + codes[v.name]])
    ran = runner.Runner(study, jobs=2, warmup=False, log=lambda _: None).run()
    assert sorted(ran) == ["blows_up", "crashes"]
    first = runner.read_result(study, study.variants[0])
    assert (first["status"], first["exit_status"]) == ("unstable", 3)
    assert first["message"] == "error: step 12: rho < 0 on particle 7"
    second = runner.read_result(study, study.variants[1])
    assert (second["status"], second["message"]) == ("failed", "exit status 5")
    assert runner.Runner(study, warmup=False, log=lambda _: None).run() == []
    again = runner.Runner(study, warmup=False, retry_failed=True, log=lambda _: None).run()
    assert sorted(again) == ["blows_up", "crashes"]


def test_a_stop_signal_while_a_variant_starts_stops_that_variant_too(tmp_path, monkeypatch):
    """SIGTERM arriving between a child's start and its entry in the running table (the race
    that once left an orphan writing into the run directory a resumed study then refused): the
    study ends with the signal, and the child just started is stopped with it, not left running."""
    from sphinx_py.study import runner
    study = load_study(_study(tmp_path, f"""
output_dir: {tmp_path / 'out'}
variants: [{{name: sleeper}}]
metrics: [{{l1: rho}}]
"""))
    monkeypatch.setattr(runner, "command", lambda s, v, repeat=0:
                        [sys.executable, "-c", "import time; time.sleep(60)"])
    started = []
    real_popen = subprocess.Popen

    def popen_then_signal(*args, **kwargs):
        proc = real_popen(*args, **kwargs)
        started.append(proc)
        os.kill(os.getpid(), signal.SIGTERM)   # delivered before Popen returns to _start
        return proc

    monkeypatch.setattr(runner.subprocess, "Popen", popen_then_signal)
    with pytest.raises(KeyboardInterrupt):
        runner.Runner(study, warmup=False, log=lambda _: None).run()
    assert len(started) == 1
    assert started[0].poll() is not None       # stopped and reaped, not an orphan
    assert runner.read_result(study, study.variants[0]) is None   # a resumed study reruns it
