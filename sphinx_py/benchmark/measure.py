"""Measurement of one benchmark problem with the real pipeline objects of driver.py.

The scene is built and started by `driver.set_up`, the function `driver.run` uses (plan,
particles, materials, ghost sources, Rates, Leapfrog, time step control, and under MPI the
decomposition, halo exchange and migration); the step loop is the driver's (time step,
leapfrog step, finiteness check) without snapshots, diagnostics and the per-step state guard.
After the warm-up steps the owned state is saved, and every repeat, the stage breakdown and the
profile start again from that same state, so each repeat does exactly the same work and the
spread of the repeats is machine noise only.

The stage breakdown is read from the run's own timers (diagnostics/timers.py: Rates and
Leapfrog time their stages) over one extra pass; what they do not cover is "integrator/other".
"""
from __future__ import annotations

import cProfile
import io
import math
import os
import pstats
import resource
import time
from dataclasses import dataclass, field

import numpy as np

from .. import driver as pipeline

# Stages of the breakdown, in pipeline order, and the timers (diagnostics/timers.py) of each;
# the last stage is the remainder of the step.
STAGES = ("ghosts", "pair search", "density", "EOS", "strength", "forces", "time step",
          "migration", "division", "integrator/other")
OTHER = STAGES[-1]
STAGE_TIMERS = {"ghosts": ("rates.ghosts", "rates.refresh"), "pair search": ("rates.pairs",),
                "density": ("rates.density",), "EOS": ("rates.eos",),
                "strength": ("rates.strength",), "forces": ("rates.forces",),
                "time step": ("step.timestep",), "migration": ("step.migrate",),
                "division": ("step.division",)}

BYTES_PER_STORED_PAIR = 8    # pair_i and pair_j, int32 each (neighbours/cell_list.PairList)


@dataclass
class Measurement:
    name: str
    particles: int
    ghosts: float                 # mean ghost rows per step (wall mirrors, halo copies)
    cores: int
    warmup_steps: int
    steps: int
    repeats: int
    startup_seconds: float        # scene build + first rates (compile or cache load)
    warmup_seconds: float
    walls: list                   # seconds for the timed steps, one entry per repeat
    cpus: list                    # CPU seconds of this process (rank 0) for the same steps
    pairs_per_step: float         # stored pairs, mean over the timed steps
    stage_seconds: dict           # stage -> seconds per step (one pass with probes)
    probed_step_seconds: float    # the step time of that pass
    missing_probes: list
    bytes: dict
    developed: dict
    dt_mean: float
    peak_rss_mib: float
    profile_text: str | None = None
    extra: dict = field(default_factory=dict)

    @property
    def wall_median(self) -> float:
        return float(np.median(self.walls))

    @property
    def per_step(self) -> dict:
        w = np.asarray(self.walls) / self.steps
        return {"median": float(np.median(w)), "min": float(w.min()), "max": float(w.max()),
                "all": [float(v) for v in w]}

    @property
    def cpu_per_step(self) -> float:
        return float(np.median(self.cpus)) / self.steps

    @property
    def cpu_utilisation(self) -> float:
        """CPU time over wall time of the timed steps: 1 on an idle machine, lower when other
        processes took the core away (then the CPU-time rate is the better estimate)."""
        return float(np.median(np.asarray(self.cpus) / np.asarray(self.walls)))

    @property
    def particle_steps_per_core(self) -> float:
        return self.particles * self.steps / self.wall_median / self.cores

    @property
    def pairs_per_core(self) -> float:
        return self.pairs_per_step * self.steps / self.wall_median / self.cores


def expected_stages(scene) -> set:
    """The stages this scene runs (a continuity density has no density pass, a gas no
    strength pass, one rank no migration)."""
    plan = scene.plan
    expected = set(STAGES[:-1])
    if not plan.summation:
        expected.discard("density")
    if plan.solid is None:
        expected.discard("strength")
    if scene.decomposition is None:
        expected.discard("migration")
    if scene.division is None:
        expected.discard("division")
    return expected


def stage_seconds(timers) -> dict:
    """Seconds by stage from the timers' totals."""
    seconds = timers.seconds
    return {stage: sum(seconds.get(name, 0.0) for name in names)
            for stage, names in STAGE_TIMERS.items()}


class Scene:
    """One problem set up by the driver's own `set_up`, with the driver's step loop."""

    def __init__(self, deck, comm):
        self.comm = comm
        sim = pipeline.set_up(deck, comm)
        sim.integrator.guard = None   # the driver's loop checks the state once per step below
        self.plan, self.timers = sim.plan, sim.timers
        self.decomposition = sim.decomposition
        self.particles, self.rates = sim.particles, sim.rates
        self.integrator, self.control = sim.integrator, sim.control
        self.integrator.start(self.particles, sim.initial_pressure, self.rates.materials)
        self.division = pipeline.division_pass(sim, comm)   # physics/division/, or None
        if self.division is not None:
            self.division.start(self.particles)
        self.t, self.step = 0.0, 0

    def run(self, steps: int) -> dict:
        """The driver's loop body `steps` times (no snapshot, no diagnostics row)."""
        p, rates, comm = self.particles, self.rates, self.comm
        pairs = ghosts = 0
        dt_sum = 0.0
        for _ in range(steps):
            if self.division is not None and self.division.due(self.step):   # as driver.py
                with self.timers.timed("step.division"):
                    if self.division(p, self.step, rates.pair_i, rates.pair_j):
                        rates.pair_i = rates.pair_j = None
            with self.timers.timed("step.timestep"):
                dt = self.control.next(p, math.inf)
            self.integrator.step(p, dt)
            self.t, self.step = self.t + dt, self.step + 1
            pairs += rates.pair_count
            ghosts += p.n_ghost
            dt_sum += dt
            pipeline.check_finite(p, comm, self.step, self.t)
        return {"pairs": pairs, "ghosts": ghosts, "dt": dt_sum}

    def unique_pairs(self) -> int:
        """Global unique pairs of the last evaluation (a halo pair is computed on two ranks)."""
        shared = self.rates.shared_pair_count() if hasattr(self.rates, "shared_pair_count") else 0
        return self.comm.sum_int(2 * self.rates.pair_count - shared) // 2

    def save(self) -> dict:
        p = self.particles
        state = {"owned": {name: p.owned(name).copy() for name in p.fields()},
                 "previous": self.control.previous, "t": self.t, "step": self.step}
        if self.decomposition is not None:
            # step counter, rebalance flags and the RCB tree: each repeat re-balances alike
            state["decomposition"] = {k: v for k, v in vars(self.decomposition).items()
                                      if k == "tree" or isinstance(v, (bool, int, float))}
            census = self.decomposition.census   # grows with the daughters' ids
            state["census"] = (census.expected.copy(), census.initial_ids.copy())
        if self.division is not None:
            state["division"] = self.division.state()
        return state

    def restore(self, state: dict) -> None:
        self.particles.set_owned(state["owned"])
        self.control.previous = state["previous"]
        self.t, self.step = state["t"], state["step"]
        for key, value in state.get("decomposition", {}).items():
            setattr(self.decomposition, key, value)
        if "census" in state:
            census = self.decomposition.census
            census.expected, census.initial_ids = (a.copy() for a in state["census"])
        if self.division is not None:
            self.division.restore(state["division"])

    def timed(self, steps: int) -> tuple[float, dict]:
        """Wall seconds of `steps` steps, the slowest rank's; counts["cpu"] is the CPU time
        of this rank's process over the same steps."""
        self.comm.barrier()
        started, cpu = time.perf_counter(), time.process_time()
        counts = self.run(steps)
        elapsed = time.perf_counter() - started
        counts["cpu"] = time.process_time() - cpu
        return self.comm.max(elapsed), counts


def developed_state(scene, origin, spacing) -> dict:
    """How far the blast or the waves have gone: the front is the farthest particle from the
    origin moving at more than 1% of the largest speed."""
    p, comm = scene.particles, scene.comm
    n = p.n_owned
    speed = np.linalg.norm(p.v[:n], axis=1)
    vmax = comm.max(float(speed.max()) if n else 0.0)
    moving = speed > 0.01 * vmax
    distance = np.linalg.norm(p.x[:n] - np.asarray(origin), axis=1)
    front = comm.max(float(distance[moving].max()) if np.any(moving) else 0.0)
    total = comm.sum_int(n)
    return {"time_us": scene.t, "steps": scene.step,
            "front_spacings": front / spacing,
            "moving_fraction": comm.sum_int(int(moving.sum())) / max(total, 1),
            "max_density": comm.max(float(p.rho[:n].max()) if n else 0.0),
            "max_speed": vmax}


def profile_steps(scene, state, steps, top=15) -> str:
    scene.restore(state)
    profiler = cProfile.Profile()
    profiler.enable()
    scene.run(steps)
    profiler.disable()
    text = io.StringIO()
    stats = pstats.Stats(profiler, stream=text)
    stats.sort_stats("tottime").print_stats(top)
    return text.getvalue()


def measure(problem, size, comm, repeat=3, steps=None, warmup=None, profile=False) -> Measurement:
    deck = problem.deck(size)
    steps = size.steps if steps is None else steps
    warmup = size.warmup if warmup is None else warmup
    comm.barrier()
    load_before = os.getloadavg()[0]
    started = time.perf_counter()
    scene = Scene(deck, comm)
    startup = comm.max(time.perf_counter() - started)
    warm_wall, _ = scene.timed(warmup)
    developed = developed_state(scene, problem.origin, problem.spacing_of(size.scale))
    state = scene.save()

    walls, cpus, pair_counts = [], [], []
    for _ in range(repeat):
        scene.restore(state)
        wall, counts = scene.timed(steps)
        walls.append(wall)
        cpus.append(counts["cpu"])
        pair_counts.append(counts)
    particles = comm.sum_int(scene.particles.n_owned)
    pairs_per_step = comm.sum_int(pair_counts[0]["pairs"]) / steps
    ghosts = comm.sum_int(pair_counts[0]["ghosts"]) / steps

    scene.restore(state)
    unique_pairs = scene.unique_pairs()
    scene.timers.reset()
    probed_wall, _ = scene.timed(steps)
    local = stage_seconds(scene.timers)
    by_stage = {stage: comm.max(local[stage]) / steps for stage in STAGES[:-1]}
    probed_step = probed_wall / steps
    by_stage[OTHER] = max(probed_step - sum(by_stage.values()), 0.0)
    missing = [f"stage '{stage}' never timed" for stage in STAGES[:-1]
               if stage in expected_stages(scene) and local[stage] == 0.0]

    p = scene.particles
    n_owned = max(p.n_owned, 1)
    rows_per_owned = 1.0 + ghosts / max(particles, 1)
    memory = {
        "fields": float(p.nbytes_per_particle()),
        "pairs": BYTES_PER_STORED_PAIR * pairs_per_step / max(particles, 1),
        "search_temporaries": scene.rates.pairs.temporary_bytes / n_owned,
        "ghost_rows": p.nbytes_per_ghost_row() * (rows_per_owned - 1.0),
    }
    memory["total"] = sum(memory.values())
    memory["pair_capacity"] = BYTES_PER_STORED_PAIR * scene.rates.pairs.pair_i.size / n_owned

    text = profile_steps(scene, state, steps) if profile else None
    rss = comm.max(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0)
    return Measurement(
        name=problem.name, particles=particles, ghosts=ghosts, cores=comm.size,
        warmup_steps=warmup, steps=steps, repeats=repeat, startup_seconds=startup,
        warmup_seconds=warm_wall, walls=walls, cpus=cpus, pairs_per_step=pairs_per_step,
        stage_seconds=by_stage, probed_step_seconds=probed_step, missing_probes=missing,
        bytes=memory, developed=developed, dt_mean=pair_counts[0]["dt"] / steps,
        peak_rss_mib=rss, profile_text=text,
        extra={"unique_pairs_last_step": unique_pairs,
               "load_average": [load_before, os.getloadavg()[0]],
               "pairs_identical_across_repeats": len({c["pairs"] for c in pair_counts}) == 1})
