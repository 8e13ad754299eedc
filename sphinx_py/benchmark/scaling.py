"""Strong scaling of the decomposed code: the same problem on 1 and 2 (or more) ranks.

    python -m sphinx_py.benchmark.scaling [--ranks 1 2] [--steps 20] [--repeats 3] [--problems 2d 3d]

Each (problem, rank count) is a fresh `mpiexec -n N` run of this module's worker, which builds
the scene exactly as driver.run does (driver.set_up), takes the initial rates and `--warmup`
steps (Numba cache load, first migration, buffers grown), then times `--steps` steps between
two barriers.  Within a repeat the rank counts alternate, so a busy spell of the (shared)
machine hits them alike.  Printed per rank count:

  s/step, min      median and fastest seconds per step over the repeats
  effic., eff.min  parallel efficiency T_1 / (N T_N) from the medians and from the minima
  cpu/st, eff.cpu  CPU seconds per step of the busiest rank, and the efficiency from those
                   (MPI waits spin, so they count; time the machine gave to other jobs does not)
  indep, eff.ind   N independent one-rank runs of 1/N of the problem at the same time (no
                   MPI between them but a barrier that lines up the timed windows): what the
                   cores and memory deliver to N concurrent processes here: the ideal T_N
                   (seconds per step, scaled to exactly 1/N of the particles), and the
                   decomposed run's efficiency against it
  halo/own         halo ghosts / owned particles, all ranks
  MPI, layer       time in MPI calls (comm.*, waits for slower ranks included) and in the whole
                   parallel layer (plus halo selection, packing, migration, reordering), as a
                   fraction of the step, busiest rank
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

DECKS = Path(__file__).resolve().parents[2] / "decks"
# deck, lattice spacing [cm], dimension.  >= 200,000 particles in 2D (hexagonal, 239,330) and
# >= 100,000 in 3D (fcc, 108,000); "oblique" is the seed's 3D oblique impact (59,700 particles,
# strength, contact from the first step: issue 17's target 5)
PROBLEMS = {"2d": ("sedov_2d.yaml", 0.0022, 2), "3d": ("sedov_3d.yaml", 0.0235, 3),
            "oblique": ("oblique_60deg.yaml", 0.053333, 3)}
# How a problem is cut to 1/2 for the independent runs when a coarser lattice would change it:
# the oblique plate is three lattice layers thick, so it keeps its lattice and loses the half
# y < 0 of its width (the scene is symmetric in y; the projectile, 5% of the particles, stays
# whole).  Costs are compared per particle, so the copy need not be exactly half.
HALVES = {"oblique": ["bodies.1.region.lower=[-5.2 cm, 0 cm, -0.16 cm]"]}
QUIET = ["run.progress=off", "output.snapshots=false", "output.diagnostics=false"]


def raise_priority(nice: int) -> None:
    """Scheduling priority of this process against other jobs on a shared machine.  With
    autogroup scheduling (Linux' default for desktop-style kernels) plain nice values act only
    within a session, and mpiexec starts every rank in a session of its own, so the autogroup's
    nice value is what counts; negative values need root.  Opt-in (--priority)."""
    try:
        Path("/proc/self/autogroup").write_text(str(nice))
    except OSError:
        try:
            os.nice(nice)
        except OSError:
            pass


def worker(problem: str, scale: float, steps: int, warmup: int, out: str,
           independent: bool = False, priority: int | None = None) -> None:
    """One measured run; `independent`: every rank runs its own one-rank copy (COMM_SELF) and
    the world communicator only lines up the timed windows."""
    if priority is not None:
        raise_priority(priority)
    from ..config.loader import load_deck
    from ..driver import check_finite, set_up
    from ..parallel.comm import Communicator

    world = Communicator()
    comm = Communicator.serial() if independent else world
    deck_file, spacing, ndim = PROBLEMS[problem]
    if scale == 0.5 and problem in HALVES:
        resize = HALVES[problem]
    else:   # scale < 1: fewer particles, same physics
        resize = [f"bodies.0.lattice.spacing={spacing * scale ** (-1.0 / ndim)!r} cm"]
    with tempfile.TemporaryDirectory() as tmp:
        deck = load_deck(DECKS / deck_file, QUIET + resize + [f"run.output_dir={tmp}"])
        sim = set_up(deck, comm)
        p, control, integrator = sim.particles, sim.control, sim.integrator
        integrator.start(p, sim.initial_pressure, sim.rates.materials)
        t = 0.0
        for _ in range(warmup):
            dt = control.next(p, np.inf)
            integrator.step(p, dt)
            t += dt
        # the parallel layer's share of the run's timers (the pipeline's rates.*/step.* too
        # live there, diagnostics/timers.py)
        timers = sim.timers if sim.decomposition is not None else None
        before = timers.parallel_seconds() if timers else {}
        world.barrier()
        start, cpu = time.perf_counter(), time.process_time()
        for step in range(steps):
            dt = control.next(p, np.inf)
            integrator.step(p, dt)
            t += dt
            check_finite(p, comm, step, t)
        cpu = time.process_time() - cpu
        mine = time.perf_counter() - start
        world.barrier()
        elapsed = time.perf_counter() - start if not independent else mine
    seconds = {k: v - before.get(k, 0.0)
               for k, v in (timers.parallel_seconds().items() if timers else [])}
    halo = sim.rates.ghost_sources[0] if sim.decomposition is not None else None
    row = {"rank": comm.rank, "cpu": cpu, "owned": p.n_owned, "halo": halo.count if halo else 0,
           "ghosts": p.n_ghost, "pairs": sim.rates.pair_count, "seconds": seconds,
           "imbalance": sim.decomposition.imbalance if sim.decomposition else 1.0,
           "neighbours": len(halo.neighbours) if halo else 0}
    if independent:   # one result per copy: its own particles and time
        results = world.allgather({"elapsed": elapsed, "steps": steps, "ranks": [row]})
    else:
        results = [{"elapsed": elapsed, "steps": steps, "ranks": comm.allgather(row)}]
    if world.is_root:
        Path(out).write_text(json.dumps(results))


PRIORITY = None   # set by --priority: passed on to every worker


def _run(problem, ranks, scale, steps, warmup, independent=False):
    mpiexec = os.environ.get("MPIEXEC", "mpiexec")
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "result.json"
        command = [mpiexec, "-n", str(ranks), sys.executable, "-m", "sphinx_py.benchmark.scaling",
                   "--worker", problem, "--scale", repr(scale), "--steps", str(steps),
                   "--warmup", str(warmup), "--out", str(out)]
        command += ["--independent"] if independent else []
        command += [] if PRIORITY is None else ["--priority", str(PRIORITY)]
        subprocess.run(command, check=True)
        return [summarise(r) for r in json.loads(out.read_text())]


def measure(problem, ranks, steps, warmup) -> dict:
    """One decomposed run on `ranks` ranks."""
    return _run(problem, ranks, 1.0, steps, warmup)[0]


def measure_independent(problem, copies, steps, warmup) -> dict:
    """`copies` one-rank runs of 1/copies of the problem at the same time (timed windows
    lined up by a barrier, no other MPI); seconds per step of the slowest per particle."""
    results = _run(problem, copies, 1.0 / copies, steps, warmup, independent=True)
    slowest = max(results, key=lambda r: r["per_step"] / r["particles"])
    return {"per_particle": slowest["per_step"] / slowest["particles"],
            "cpu_per_particle": slowest["cpu_per_step"] / slowest["particles"]}


def summarise(result) -> dict:
    steps, rows = result["steps"], result["ranks"]
    per_step = result["elapsed"] / steps
    owned = sum(r["owned"] for r in rows)
    comm_time = max(sum(v for k, v in r["seconds"].items() if k.startswith("comm.")) for r in rows)
    layer = max(sum(r["seconds"].values()) for r in rows)
    return {"per_step": per_step, "particles": owned,
            "cpu_per_step": max(r["cpu"] for r in rows) / steps,
            "halo_fraction": sum(r["halo"] for r in rows) / max(owned, 1),
            "comm_fraction": comm_time / steps / per_step,
            "layer_fraction": layer / steps / per_step,
            "imbalance": rows[0]["imbalance"]}


def _median(values):
    values = sorted(values)
    return values[len(values) // 2]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m sphinx_py.benchmark.scaling")
    parser.add_argument("--problems", nargs="+", default=["2d", "3d"], choices=sorted(PROBLEMS))
    parser.add_argument("--ranks", nargs="+", type=int, default=[1, 2])
    parser.add_argument("--steps", type=int, default=20)
    parser.add_argument("--warmup", type=int, default=3)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--worker", choices=sorted(PROBLEMS))
    parser.add_argument("--scale", type=float, default=1.0)
    parser.add_argument("--out")
    parser.add_argument("--independent", action="store_true")
    parser.add_argument("--priority", type=int, help=(
        "nice value for the measured processes (e.g. -10, needs root): on a shared machine the "
        "other jobs then take less of the cores during the timed steps"))
    args = parser.parse_args(argv)
    if args.worker:
        worker(args.worker, args.scale, args.steps, args.warmup, args.out, args.independent,
               args.priority)
        return 0
    global PRIORITY
    PRIORITY = args.priority
    print(f"load average before: {os.getloadavg()[0]:.2f} ({os.cpu_count()} cores, shared)"
          + ("" if PRIORITY is None else f"; measured processes at priority {PRIORITY}"))
    print(f"{'problem':7s} {'particles':>9s} {'ranks':>5s} {'s/step':>7s} {'min':>6s} "
          f"{'effic.':>6s} {'eff.min':>7s} {'cpu/st':>6s} {'eff.cpu':>7s} {'indep':>6s} "
          f"{'eff.ind':>7s} {'halo/own':>8s} {'MPI':>5s} {'layer':>5s} {'imbal.':>6s}")
    for problem in args.problems:
        runs = {ranks: [] for ranks in args.ranks}
        indep = {ranks: [] for ranks in args.ranks if ranks > 1}
        for _ in range(args.repeats):
            for ranks in args.ranks:
                runs[ranks].append(measure(problem, ranks, args.steps, args.warmup))
                if ranks > 1:
                    indep[ranks].append(measure_independent(problem, ranks, args.steps,
                                                            args.warmup))
        base = None
        for ranks in args.ranks:
            median = _median(r["per_step"] for r in runs[ranks])
            fastest = min(r["per_step"] for r in runs[ranks])
            cpu = _median(r["cpu_per_step"] for r in runs[ranks])
            typical = min(runs[ranks], key=lambda r: abs(r["per_step"] - median))
            if base is None:
                base = (median * ranks, fastest * ranks, cpu * ranks)
            if ranks in indep:
                # the ideal T_N: each of N concurrent processes doing 1/N of the particles
                alone = (_median(r["per_particle"] for r in indep[ranks])
                         * typical["particles"] / ranks)
                indep_text = f"{alone:>6.3f} {100 * alone / median:>6.1f}%"
            else:
                indep_text = f"{'':>6s} {'':>7s}"
            print(f"{problem:7s} {typical['particles']:>9d} {ranks:>5d} {median:>7.3f} "
                  f"{fastest:>6.3f} {100 * base[0] / (ranks * median):>5.1f}% "
                  f"{100 * base[1] / (ranks * fastest):>6.1f}% {cpu:>6.3f} "
                  f"{100 * base[2] / (ranks * cpu):>6.1f}% {indep_text} "
                  f"{100 * typical['halo_fraction']:>7.2f}% "
                  f"{100 * typical['comm_fraction']:>4.1f}% "
                  f"{100 * typical['layer_fraction']:>4.1f}% {typical['imbalance']:>6.3f}",
                  flush=True)
    print(f"load average after: {os.getloadavg()[0]:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
