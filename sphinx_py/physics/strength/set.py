"""The strength passes of one scene: which materials have strength, their packed constants, and
the calls that integrate/rates.py and integrate/leapfrog.py make (only when the scene's plan
has the strength package, plan.py; its fields are physics/strength/fields.py).

Per rate evaluation (after the EOS):  temperature and phase from the thermal energy ->
shear modulus G and yield stress Y of each material's model -> melt removes strength -> the
predicted stress is kept inside the yield surface (eqs. 15-17) -> the artificial stress tensor
(optional, integrate/rates.py) -> the signal speed becomes the longitudinal sound speed; after
the force pass: the
Jaumann rate (eq. 12).  Per step: the deviator is integrated like u (leapfrog), and the von Mises
return at the end of the step accumulates the plastic strain and plastic work.

Temperature: T(u_thermal) with u_thermal = u - J/(2 G rho) - (1 - chi) w_p, i.e. the specific
energy less the elastic shear energy and the stored (not heating) part of the plastic work, chi
being the Taylor-Quinney fraction.  It comes from the material's thermal model when one exists
(physics/thermal.py: temperature_and_phase(u, params, index, T_out, phase_out)), else from the
strength section's specific_heat, T = T_ref + u_thermal / c_v (T = T_ref without one).
"""
from __future__ import annotations

import numpy as np

from .. import stress_update as su
from ..eos.registry import module_for as eos_module_for
from ..fracture.set import FractureSet
from .base import CHI, CV, T_REF
from .registry import module_for

SOLID, LIQUID, VAPOUR = 0, 1, 2


def _cohesion_limit(material) -> float:
    """The density below which the material's EOS has no cohesion (0: none): an expanded
    Mie-Grüneisen solid past the spinodal of its damped cold term (eos/mie_gruneisen.py)."""
    eos = eos_module_for(material.eos)
    limit = getattr(eos, "cohesion_limit", None)
    return 0.0 if limit is None else float(limit(eos.parameters(material.eos)))


def _thermal_model(material):
    """(module, params) of the material's thermal model, or None (fallback temperature)."""
    section = getattr(material, "thermal", None)
    if section is None:
        return None
    try:
        from .. import thermal
    except ImportError:
        return None
    return thermal, thermal.parameters(section)


class StrengthSet:
    def __init__(self, plan):
        self.ndim = plan.ndim
        self.geometry = plan.geometry
        self.xsph = plan.solid.xsph
        self.entries = []
        self.cohesion_limits = {}
        self.single = len(plan.materials) == 1  # every particle is of the one material
        for mat_id, (name, material) in enumerate(plan.materials):
            section = getattr(material, "strength", None)
            if section is None:
                continue
            module = module_for(section)
            self.entries.append((mat_id, name, module, module.parameters(section),
                                 _thermal_model(material)))
            # an expanded solid past its EOS's cohesion limit is a fluid: no G, Y, S.  Without
            # this, a shocked particle that expands as a gas cools below its melt energy (the
            # thermal phase sees no vapour dome) and keeps G: c_L = sqrt(4 G / 3 rho) reached
            # 26 km/s at 0.02 rho0 in WS-12 and set the step (docs/impacts.md)
            self.cohesion_limits[mat_id] = _cohesion_limit(material)
        self.fixed = plan.fixed
        # tensile limit, failure and damage (physics/fracture/), only when a material asks
        self.fracture = FractureSet(plan) if plan.fracture else None
        # a material expanded past its cohesion limit has separated: failed, if it can fail
        self.failure = self.fracture is not None and self.fracture.failure
        self._no_damage = np.zeros(0)
        self._scratch = np.zeros(0)
        # materials whose rate term reads the plastic, not the total, strain rate (Johnson &
        # Cook 1983 eq. 1: the equivalent plastic strain rate): eps_rate is then, after each
        # step, the step's plastic strain increment over dt, read by the next evaluation
        materials = dict(plan.materials)
        self.plastic_rate = [mat_id for mat_id, name, *_ in self.entries
                             if getattr(materials[name].strength, "strain_rate", "total")
                             == "plastic"]

    # ------------------------------------------------------------------ per evaluation ---
    def _index(self, particles, mat_id):
        n = particles.n_owned
        if self.single:
            return np.arange(n)
        return np.flatnonzero(particles.mat[:n] == mat_id)

    def after_eos(self, particles) -> None:
        """T, phase, G and Y of the owned particles; melt; S inside the yield surface; the
        fracture limits; cs -> longitudinal sound speed."""
        p = particles
        n = p.n_owned
        p.G[:n] = 0.0
        p.Y[:n] = 0.0
        # materials without strength keep G = Y = 0, so the limit below keeps their S = 0
        elastic = self._elastic_energy(p, n)
        for mat_id, _, module, params, thermal in self.entries:
            index = self._index(p, mat_id)
            u_thermal = p.u[:n] - elastic - (1.0 - params[CHI]) * p.w_p[:n]
            if thermal is not None:
                thermal[0].temperature_and_phase(u_thermal, thermal[1], index, p.T, p.phase)
            else:
                cv = params[CV]
                p.T[index] = params[T_REF] + (u_thermal[index] / cv if cv > 0.0 else 0.0)
                p.phase[index] = SOLID
            module.shear_and_yield(p.rho, p.p, p.T, p.eps_p, p.eps_rate, params, index, p.G, p.Y)
            if thermal is None:
                melted = index[p.G[index] <= 0.0]
                p.phase[melted] = LIQUID
            if self.cohesion_limits[mat_id] > 0.0:   # after the phase: expansion is no melt
                su.remove_strength_below(p.S, p.G, p.Y, p.rho, self.cohesion_limits[mat_id], index,
                                         p.damage if self.failure else self._no_damage)
        su.remove_strength(p.S, p.G, p.Y, p.phase, n, LIQUID)
        su.von_mises_limit(p.S, p.G, p.Y, p.rho, n, False, p.eps_p, p.w_p)
        if self.fracture is not None:   # degraded P and S, before the ghost refresh
            self.fracture.apply(p)
        su.longitudinal_sound_speed(p.cs, p.G, p.rho, n)

    def _elastic_energy(self, p, n):
        if self._scratch.size < n:
            self._scratch = np.zeros(int(1.25 * n) + 16)
        out = self._scratch[:n]
        # G of the previous evaluation (zero before the first): the elastic energy is small
        # next to u wherever it matters for the temperature
        su.elastic_energy(p.S, p.G, p.rho, n, out)
        return out

    def rates(self, particles, grad_v) -> None:
        p = particles
        if self.fixed:  # clamped particles keep their velocity and energy
            held = p.fixed[:p.n_owned] != 0
            p.a[:p.n_owned][held] = 0.0
            p.du[:p.n_owned][held] = 0.0
            if self.xsph > 0.0:
                p.v_xsph[:p.n_owned][held] = 0.0
        if self.fracture is not None:   # the intact deviator evolves (physics/fracture/set.py)
            self.fracture.restore(p)
        su.jaumann_rate(p.S, grad_v, p.x, p.v, p.h, p.G, self.geometry, p.n_owned, p.dS, p.eps_rate)

    # ----------------------------------------------------------------------- per step ---
    def predict(self, particles, dt: float) -> None:
        """After the leapfrog's kick-drift: S^(n+1/2) and the predicted S*."""
        p = particles
        su.stress_kick_drift(p.S, p.S_half, p.dS, dt, p.n_owned)

    def correct(self, particles, dt: float) -> None:
        """After the final kick: S^(n+1), then the radial return with plastic accounting."""
        p = particles
        n = p.n_owned
        su.stress_kick(p.S, p.S_half, p.dS, dt, n)
        su.remove_strength(p.S, p.G, p.Y, p.phase, n, LIQUID)
        before = p.eps_p[:n].copy() if self.plastic_rate else None
        su.von_mises_limit(p.S, p.G, p.Y, p.rho, n, True, p.eps_p, p.w_p)
        if self.fracture is not None:
            self.fracture.after_step(p, dt)
        for mat_id in self.plastic_rate:
            index = self._index(p, mat_id)
            p.eps_rate[index] = (p.eps_p[index] - before[index]) / dt
