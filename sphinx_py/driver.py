"""The whole pipeline on one page: deck -> particles -> steps -> snapshots and diagnostics."""
from __future__ import annotations

import json
import time as clock
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from .boundaries.mirror import MirrorGhosts
from .diagnostics.conservation import DiagnosticsFile, totals
from .diagnostics.progress import Progress
from .diagnostics.timers import Timers
from .integrate.leapfrog import Leapfrog
from .integrate.rates import Rates
from .integrate.timestep import TimeStepControl
from .io.restart import Checkpointer, Resume, restore_particles
from .io.restart import load as load_resume
from .io import run_directory as run_directory_files
from .io.snapshot import write_snapshot
from .analysis.fragments_run import RunFragments
from .analysis.live_picture import LivePicture
from .io.run_summary import write as write_run_summary
from .parallel.decompose import Decomposition
from .parallel.division_ids import DaughterIds
from .parallel.halo import HaloExchange
from .parallel.migrate import morton_order
from .parallel.ordering import DeterministicPairOrder
from .parallel.packing import take_rows
from .parallel.stop import StopRequest
from .particles import Particles
from .physics.strength.set import StrengthSet
from .plan import Plan, build_plan
from .diagnostics.energy_watch import EnergyWatch
from .diagnostics.floors import Floors
from .diagnostics.jump_watch import JumpWatch
from .diagnostics.state_check import StateCheck
from .physics.materials import MaterialSet
from .physics.division.divide import DivisionPass
from .errors import SceneError
from .scene.build import build_bodies, check_not_empty, deposition_mask
from .scene.checks import check_scene
from .memory import check_fits, return_large_blocks


@dataclass
class RunSummary:
    run_dir: Path
    steps: int
    time: float
    particles: int
    wall_seconds: float
    pair_interactions: int     # computed on all ranks (a halo pair counts on both of its ranks)
    parallel: dict | None = None   # decomposition report: imbalance, timers (None on one rank)
    stopped: str | None = None     # why the run stopped early (signal, STOP file, wall clock)
    checkpoints: list = field(default_factory=list)


def run_directory(deck) -> Path:
    return Path(deck.run.output_dir or Path("runs") / deck.run.name)


def resolved_deck_text(deck) -> str:
    return yaml.safe_dump(deck.model_dump(mode="json"), sort_keys=False)


def build_particles(deck, comm, decomposition=None,
                    plan: Plan | None = None) -> tuple[Particles, np.ndarray]:
    """Scene: this rank's particles of every body, with the energy deposits added; the fields
    are those of the plan's packages (plan.py; built from the deck when not given).

    On several ranks each rank builds only the lattice points of its first-guess box, then the
    particles are re-partitioned by RCB and migrated (parallel/decompose.py); ids are lattice
    ids either way, so they do not depend on the rank count."""
    plan = plan or build_plan(deck)
    check_fits(deck, comm, plan)  # refuse, before allocating, a scene that cannot fit in memory
    if decomposition is None and comm.size > 1:
        decomposition = Decomposition(deck.parallel, deck.domain.ndim, comm)
    clip = (decomposition.build_clip(deck.bodies, deck.domain)
            if decomposition is not None else None)
    arrays, counts = build_bodies(deck, clip=clip)
    check_not_empty(deck, [comm.sum_int(c) for c in counts])
    for k, deposit in enumerate(deck.energy_deposition):
        inside = deposition_mask(deposit, arrays["x"])
        # correctly rounded, so the deposit is the same to the last bit on any rank count
        mass = float(comm.exact_sum([arrays["m"][inside]])[0])
        if mass == 0.0:
            raise SceneError(f"energy_deposition[{k}].region", "holds no particle")
        arrays["u"][inside] += deposit.energy / mass
        arrays["pressure"][inside] = np.nan  # keep the deposit when u is matched to pressure
    check_scene(deck, arrays, counts, comm)  # overlaps, walls, deposits (scene/checks.py)
    if decomposition is not None:
        arrays = decomposition.set_up(arrays)   # migrated to their owners, then Z-ordered
    elif len(arrays["x"]) > 1:
        # rows along the Z-curve on one rank too (parallel/migrate.py): in lattice order a
        # particle's partners along the last axis are a whole layer of rows away, and the
        # cost per particle-step grew with N as the fields outgrew the caches (issue 17)
        order = morton_order(arrays["x"])
        arrays = {name: take_rows(column, order) for name, column in arrays.items()}
    particles = Particles(plan.ndim, plan.fields, len(arrays["id"]))
    particles.set_owned(arrays)
    return particles, arrays["pressure"]


def snapshot_metadata(deck) -> dict:
    meta = {"geometry": deck.domain.geometry, "deck": resolved_deck_text(deck)}
    if deck.verification is not None:
        meta["verification"] = json.dumps(verification_in_code_units(deck.verification))
    return meta


def verification_in_code_units(verification) -> dict:
    """The exact-solution parameters as plain floats (the keys analysis/compare.py reads)."""
    v = verification
    if v.exact == "riemann":
        return {"exact": "riemann", "gamma": v.gamma, "x_interface": v.interface,
                "rho_left": v.left.density, "u_left": v.left.velocity, "p_left": v.left.pressure,
                "rho_right": v.right.density, "u_right": v.right.velocity,
                "p_right": v.right.pressure, "window": v.window}
    common = {"exact": v.exact, "gamma": v.gamma, "rho0": v.density, "symmetry": v.symmetry,
              "centre": v.centre, "window": v.window}
    if v.exact == "noh":
        return {**common, "u0": v.speed, "p0": v.pressure}
    return {**common, "energy": v.energy}


def output_times(deck) -> list[float]:
    end, every = deck.run.end_time, deck.run.snapshot_every
    if every is None:
        return [end]
    count = int(np.floor(end / every * (1 + 1e-12)))
    times = [every * k for k in range(1, count + 1)]
    if not times or times[-1] < end * (1 - 1e-12):
        times.append(end)
    return times


@dataclass
class Simulation:
    particles: Particles
    initial_pressure: np.ndarray
    rates: Rates
    integrator: Leapfrog
    control: TimeStepControl
    decomposition: Decomposition | None
    guard: StateCheck
    plan: Plan | None = None
    strength: StrengthSet | None = None   # physics/strength/ (with its fracture pass)
    timers: Timers = field(default_factory=Timers)   # the run's one set (diagnostics/timers.py)


def set_up(deck, comm, resume: Resume | None = None, plan: Plan | None = None) -> Simulation:
    """Particles and the objects that step them; on several ranks with the decomposition, the
    halo (placed before the wall mirrors, so walls mirror halo ghosts too) and migration.  The
    plan (plan.py) is built once, by the run or here, and every stage takes it (or its own
    deck section)."""
    plan, timers = plan or build_plan(deck), Timers()
    return_large_blocks()   # a step's scratch arrays go back to the system (memory.py)
    decomposition = new_decomposition(deck, comm, timers, resume) if comm.size > 1 else None
    if resume is None:
        particles, initial_pressure = build_particles(deck, comm, decomposition, plan)
    else:
        particles = resumed_particles(deck, comm, decomposition, resume, plan)
        initial_pressure = None
    walls = list(plan.walls)
    sources = [MirrorGhosts(walls, plan.ndim)]
    if decomposition is not None:
        sources.insert(0, HaloExchange(comm, timers))
    pair_order = DeterministicPairOrder(walls, plan.ndim) if plan.deterministic else None
    strength = StrengthSet(plan) if plan.has("strength") else None
    rates = Rates(plan, MaterialSet(plan), sources, comm, strength=strength,
                  pair_order=pair_order, timers=timers)
    if strength is not None and strength.fracture is not None:
        # flaws and volumes of the damage models (physics/fracture/)
        strength.fracture.set_up(particles, comm, fresh=resume is None)
    migrate = decomposition.attach(rates) if decomposition is not None else None
    guard = StateCheck(comm, plan.material_names)
    integrator = Leapfrog(plan, rates, strength, migrate=migrate, guard=guard, timers=timers)
    return Simulation(particles, initial_pressure, rates, integrator,
                      TimeStepControl(plan, comm), decomposition, guard, plan, strength, timers)


def new_decomposition(deck, comm, timers, resume: Resume | None) -> Decomposition:
    """A fresh decomposition, or on the rank count that wrote the checkpoint the one it saved."""
    saved = resume.state.get("decomposition") if resume and resume.same_layout else None
    if saved is None:
        return Decomposition(deck.parallel, deck.domain.ndim, comm, timers)
    return Decomposition.from_state(deck.parallel, deck.domain.ndim, comm, saved,
                                    resume.columns["id"], timers)


def resumed_particles(deck, comm, decomposition, resume: Resume,
                      plan: Plan | None = None) -> Particles:
    """The checkpoint's particles: as they were on the same rank count, re-decomposed else."""
    columns = resume.columns
    if decomposition is not None and decomposition.census is None:   # not restored as it was
        columns = decomposition.set_up(columns)
    plan = plan or build_plan(deck)
    particles = Particles(plan.ndim, plan.fields, len(columns["id"]))
    restore_particles(particles, columns)
    return particles


def run(deck, comm, restart: str | None = None) -> RunSummary:
    """The whole run.  An error raised on every rank at once (deck, scene, numerical, census)
    leaves here on every rank for the CLI to report; an error on one rank only ends all ranks
    through MPI_Abort (Communicator.stop_on_error), never a hang."""
    try:
        return _run(deck, comm, restart)
    except BaseException as err:
        comm.stop_on_error(err)
        raise


def _run(deck, comm, restart) -> RunSummary:
    run_dir = run_directory(deck)
    # nothing is written before the deck, the restart and the scene are accepted
    plan = build_plan(deck)   # the run's one plan: the restart's memory check and every stage
    resume = load_resume(restart, deck, plan, run_dir, comm)
    run_directory_files.check(deck, run_dir, comm, restart, resume)
    sim = set_up(deck, comm, resume, plan)
    division = division_pass(sim, comm)   # None unless the deck has division:
    run_directory_files.create(deck, run_dir, comm, resume, resolved_deck_text(deck))
    particles, rates, integrator = sim.particles, sim.rates, sim.integrator
    control, decomposition = sim.control, sim.decomposition
    meta = snapshot_metadata(deck)
    diagnostics = DiagnosticsFile(run_dir / "diagnostics.csv", comm, deck.output.diagnostics,
                                  append=resume is not None,
                                  after_step=None if resume is None else resume.state["step"])
    checkpointer = Checkpointer(deck.checkpoint, run_dir, comm, resolved_deck_text(deck))
    wall_limit = deck.checkpoint.max_wall_time
    stop = StopRequest(comm, run_dir, None if wall_limit is None else wall_limit * 1e-6)
    progress = Progress(deck.run.progress, deck.run.end_time, comm)
    exact = deck.parallel.deterministic
    fragments = RunFragments.for_deck(deck)   # None unless output.fragments asks for it
    live = LivePicture.for_deck(deck, comm, run_dir)   # None unless output.live_picture_every

    def snapshot(number):
        if deck.output.snapshots:
            # p and c_s of the final u, for the file only: the run goes on with those of its last
            # rate evaluation (the longitudinal c_s with strength), so that output times do not
            # change the next time step
            kept = particles.p.copy(), particles.cs.copy()
            rates.materials.update_pressure(particles)
            if sim.strength is not None and sim.strength.fracture is not None:
                # the tensile limits (physics/fracture/), state unchanged
                sim.strength.fracture.apply(particles, mark=False)
            path = run_dir / "snapshots" / f"snap_{number:04d}.h5"
            found = fragments.at_snapshot(particles, comm, t, step) if fragments else {}
            write_snapshot(path, particles, comm, t, step, meta, **found)
            if fragments:
                fragments.write_csv(path, comm)
            particles.p[:], particles.cs[:] = kept

    def record():
        if not deck.output.diagnostics:   # the same on every rank: no reductions at all
            return
        # unique pairs: a halo pair is computed on both of its ranks, so it counts half on each
        pairs = rates.pair_count - 0.5 * rates.shared_pair_count()
        imbalance = decomposition.imbalance if decomposition is not None else 1.0
        row = totals(particles, comm, exact, pairs)
        row["created"] = division.take_created() if division is not None else 0
        diagnostics.record(step, t, dt, row, None, imbalance)

    def checkpoint(number):
        checkpointer.write(particles, {
            "step": step, "time": t, "dt": dt, "dt_previous": control.previous,
            "dt_largest": control.largest,
            "next_output": number, "pairs": pair_total, "rng": None,
            "decomposition": decomposition.state() if decomposition is not None else None,
            "energy": energy.state(),
            "division": division.state() if division is not None else None})

    started = clock.perf_counter()
    if resume is None:
        t, step, dt, pair_total, first_output = 0.0, 0, 0.0, 0, 1
        integrator.start(particles, sim.initial_pressure, rates.materials)
        if division is not None:
            division.start(particles)
        energy = EnergyWatch(sim.plan, comm, particles)
        snapshot(0)
        record()
    else:
        state = resume.state
        t, step, dt, pair_total = state["time"], state["step"], state["dt"], state["pairs"]
        control.previous, first_output = state["dt_previous"], state["next_output"]
        control.largest = state.get("dt_largest", 0.0)   # the dt_collapse reference
        rates.rebuild_pairs(particles)  # the last pair list: load weights for a rebalance
        energy = EnergyWatch(sim.plan, comm, particles, state.get("energy"))
        if division is not None:
            division.restore(state["division"])
    # the floors and the jump guard (diagnostics/floors.py, jump_watch.py)
    floors, jumps = Floors(sim.plan, comm), JumpWatch(comm, sim.plan.material_names, particles)
    stopped = None
    try:
        for number, t_out in enumerate(output_times(deck), start=1):
            if number < first_output:
                continue
            while t < t_out * (1 - 1e-12) and step < deck.run.max_steps:
                if division is not None and division.due(step):
                    # before the time step, so that it respects the daughters' h
                    with sim.timers.timed("step.division"):
                        if division(particles, step, rates.pair_i, rates.pair_j):
                            rates.pair_i = rates.pair_j = None   # rows changed: stale
                with sim.timers.timed("step.timestep"):
                    dt = control.next(particles, t_out - t)
                sim.guard.at(step + 1, t + dt)
                jumps.before(particles)
                integrator.step(particles, dt)
                floors(particles, step + 1)
                t, step = (t_out if dt == t_out - t else t + dt), step + 1
                pair_total += rates.pair_count
                check_finite(particles, comm, step, t, sim.plan.material_names)
                jumps.after(particles, step, t)   # the runaway, before its energy
                energy(particles, step, t)
                if step % deck.run.diagnostics_every == 0:
                    record()
                progress.update(step, t, dt)
                if live is not None:
                    live(particles, step, t)
                stopped = stop.reason()
                if stopped or checkpointer.due(step):
                    checkpoint(number)
                if stopped:
                    break
            if stopped:
                break
            snapshot(number)
            if step >= deck.run.max_steps:
                break
    finally:
        diagnostics.close()
        stop.close()
    progress.finish(step, t, dt)
    if fragments and not deck.output.snapshots:   # the catalogue on demand, at the end
        fragments.write_final(particles, comm, t, step, run_dir)
    summary = RunSummary(run_dir, step, t, comm.sum_int(particles.n_owned),
                         clock.perf_counter() - started, comm.sum_int(pair_total),
                         decomposition.report() if decomposition is not None else None,
                         stopped=stopped, checkpoints=checkpointer.written)
    write_run_summary(summary, comm)   # run_summary.json: the run's cost (io/run_summary.py)
    return summary


def division_pass(sim: Simulation, comm):
    """The particle-division pass of the deck's division section (physics/division/), with
    the id allocator that keeps the decomposition's census (parallel/division_ids.py)."""
    if sim.plan is None or sim.plan.division is None:
        return None
    return DivisionPass(sim.plan, sim.plan.division, comm, DaughterIds(comm, sim.decomposition))


def check_finite(particles, comm, step, t, material_names=()) -> None:
    """The end-of-step state check (collective; diagnostics/state_check.py)."""
    check = StateCheck(comm, material_names)
    check.at(step, t)
    check(particles)
