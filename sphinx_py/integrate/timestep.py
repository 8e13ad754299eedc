"""Global time step: Courant, force and density-rate limits of every particle, growth limit,
output times.  A step below `integrator.dt_min`, or below `integrator.dt_collapse` times the
largest step of the run so far, stops the run naming the particle that set it (a collapse by
orders of magnitude is one runaway particle, not the flow: in the low-resolution WS-12 an
expanded debris particle at the hull face whose Mie-Grueneisen sound speed ran away,
docs/extremes.md 'Hull contact')."""
from __future__ import annotations

import math

import numba as nb
import numpy as np

from ..errors import NumericalError

# the limiting criterion of a particle, as time_step_limits reports it
CRITERIA = ("Courant (sound speed)", "force (|a|)",
            "density rate (|drho/dt| / rho = ndim |dh/dt| / h: the h rate)",
            "viscosity (Courant with the viscous signal 1.2 beta max|mu_ij| dominant)")


@nb.njit(cache=True)
def time_step_limits(h, cs, mu_max, a, rho, drho, n_owned, cfl, alpha, beta, force_factor, mat,
                     rho_vacuum):
    """(dt, row, criterion): the smallest over the owned particles of
        the viscous Courant condition cfl h / (c + 1.2 (alpha c + beta max|mu_ij|))
            (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30, 543, eq. 10.2),
        the force condition force_factor sqrt(h / |a|),
        the density-rate condition cfl rho / |drho/dt|: no particle's volume changes by more
            than a fraction ~cfl in one step (a cold expanding debris particle has no sound
            speed to limit it, and its continuity density would otherwise be extrapolated
            far beyond the rate it was computed at), except for near-vacuum particles
            (rho <= rho_vacuum[mat], at or below: a density floor there counts): one at ~1e-5
            rho0 whose neighbours have flown apart (h held at its cap) sees them by volumes
            m_j/rho_j far larger than its kernel's, so its relative rate runs away (WS-12 at
            10.8 us: 2.5e-5 g/cm^3, the step 1/100 of its largest) while its pressure,
            ~gamma_gas rho e, moves nothing; the exp update keeps its rho > 0,
    with the row and the criterion (an index into CRITERIA) that set it; row -1 when no
    particle limits the step.  The Courant limit is reported as "viscosity" when the
    approach-speed part 1.2 beta mu of its signal speed exceeds the sound-speed part
    c (1 + 1.2 alpha)."""
    ndim = a.shape[1]
    dt = np.inf
    row = -1
    criterion = -1
    for i in range(n_owned):
        signal = cs[i] + 1.2 * (alpha * cs[i] + beta * mu_max[i])
        if signal > 0.0:
            limit = cfl * h[i] / signal
            if limit < dt:
                viscous = 1.2 * beta * mu_max[i] > signal - 1.2 * beta * mu_max[i]
                dt, row, criterion = limit, i, (3 if viscous else 0)
        a2 = 0.0
        for k in range(ndim):
            a2 += a[i, k] * a[i, k]
        if a2 > 0.0:
            limit = force_factor * math.sqrt(h[i] / math.sqrt(a2))
            if limit < dt:
                dt, row, criterion = limit, i, 1
        rate = abs(drho[i])
        if rate > 0.0 and rho[i] > rho_vacuum[mat[i]]:
            limit = cfl * rho[i] / rate
            if limit < dt:
                dt, row, criterion = limit, i, 2
    return dt, row, criterion


def vacuum_densities(plan) -> np.ndarray:
    """Per material, the density at or below which a particle is near-vacuum for the step:
    ratio * rho0 of its EOS, and -inf (none) for materials without an EOS rho0 (gases) or when
    the deck sets no ratio."""
    ratio = plan.integrator.vacuum_density_ratio
    rho0 = [getattr(material.eos, "rho0", None) for _, material in plan.materials]
    return np.array([-np.inf if r is None or ratio is None else ratio * r for r in rho0],
                    np.float64)


def local_time_step(particles, integrator, viscosity, rho_vacuum):
    """This rank's (dt, row, criterion) of time_step_limits for the deck's integrator and
    viscosity sections; rho_vacuum: vacuum_densities of the plan."""
    p = particles
    return time_step_limits(p.h, p.cs, p.mu_max, p.a, p.rho, p.drho, p.n_owned,
                            integrator.cfl, viscosity.alpha, viscosity.beta,
                            integrator.force_factor, p.mat, rho_vacuum)


class TimeStepControl:
    def __init__(self, plan, comm):
        """From the plan's integrator and viscosity sections (plan.py)."""
        self.integrator = plan.integrator
        self.viscosity = plan.viscosity
        self.material_names = list(plan.material_names)
        self.rho_vacuum = vacuum_densities(plan)
        self.comm = comm
        self.previous = plan.integrator.dt_initial
        self.largest = 0.0   # the largest step of the run so far (checkpointed by driver.py)

    def next(self, particles, time_left: float) -> float:
        cfg = self.integrator
        local, row, criterion = local_time_step(particles, cfg, self.viscosity, self.rho_vacuum)
        dt = self.comm.min(local)
        if self.previous is not None:
            dt = min(dt, cfg.dt_growth * self.previous)
        if cfg.dt_max is not None:
            dt = min(dt, cfg.dt_max)
        if not math.isfinite(dt):
            raise NumericalError("no particle limits the time step (no sound speed, no force): "
                                 "set integrator.dt_max")
        if dt < cfg.dt_min and dt < time_left:
            raise NumericalError(self._collapse_message(
                particles, dt, local, row, criterion,
                f"fell below integrator.dt_min = {cfg.dt_min:.3e} us"))
        # dt is global (the collective min), so largest is the same on every rank
        self.largest = max(self.largest, dt)
        collapse = cfg.dt_collapse
        if collapse is not None and dt < collapse * self.largest and dt < time_left:
            raise NumericalError(self._collapse_message(
                particles, dt, local, row, criterion,
                f"fell below integrator.dt_collapse = {collapse:g} of the largest step so far "
                f"({self.largest:.3e} us)"))
        self.previous = dt
        # land exactly on the next output time, without leaving a sliver step behind
        if dt >= time_left:
            dt = time_left
        elif dt > 0.5 * time_left:
            dt = 0.5 * time_left
        return dt

    def _collapse_message(self, particles, dt, local, row, criterion, limit) -> str:
        """Collective (every rank is here, dt being global): which particle set the step."""
        p = particles
        ndim = p.ndim
        report = np.full(10 + ndim, -1.0)
        report[0] = local
        if row >= 0:
            report[1:5] = (p.id[row], p.mat[row], criterion, p.h[row])
            report[5] = p.cs[row]
            report[6:9] = (p.rho[row], np.sqrt(np.sum(p.a[row] ** 2)), p.mu_max[row])
            report[9] = p.u[row]
            report[10:] = p.x[row]
        gathered = self.comm.allgather_array(report)
        rank = int(np.argmin(gathered[:, 0]))
        values = gathered[rank]
        head = f"time step {dt:.3e} us {limit}"
        if values[1] < 0:
            return head + "; the flow is too violent for this resolution"
        pid, mat, crit = int(values[1]), int(values[2]), int(values[3])
        material = self.material_names[mat] if 0 <= mat < len(self.material_names) else mat
        position = ", ".join(f"{c:.6g}" for c in values[10:])
        return (f"{head}: set by particle id {pid} (rank {rank}, material {material}) at "
                f"({position}) cm, h = {values[4]:.3g} cm, sound speed {values[5]:.3g} cm/us, "
                f"density {values[6]:.3g} g/cm^3, specific energy {values[9]:.3g} cm^2/us^2, "
                f"|a| = {values[7]:.3g} cm/us^2, max mu "
                f"{values[8]:.3g} cm/us, "
                f"by the {CRITERIA[crit]} limit; the flow is too violent for this resolution or "
                "this particle is collapsing (a smaller integrator.cfl, physics.smoothing.h_min "
                "or more viscosity may help)")
