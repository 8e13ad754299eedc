"""Materials of a scene: each material's EOS module and packed constants, evaluated per material."""
from __future__ import annotations

import numpy as np

from . import thermal
from .eos.registry import module_for


def eos_parameters(material) -> np.ndarray:
    """The material's packed EOS constants, with what its EOS takes from the thermal section:
    the boiling plateau, where an expanded Mie-Grüneisen state turns from condensed to vapour."""
    eos = module_for(material.eos)
    params = eos.parameters(material.eos)
    attach = getattr(eos, "with_vaporisation_plateau", None)
    section = getattr(material, "thermal", None)
    if attach is not None and section is not None:
        plateau = thermal.parameters(section)
        params = attach(params, material.eos, plateau[thermal.E_VAP_START], plateau[thermal.E_VAP_END])
    return params


class MaterialSet:
    def __init__(self, plan):
        """From the plan's materials (plan.py: (name, section) in material-id order)."""
        self.entries = []
        for mat_id, (name, material) in enumerate(plan.materials):
            eos = module_for(material.eos)
            self.entries.append((mat_id, name, eos, eos_parameters(material)))

    def update_pressure(self, particles) -> None:
        """p and c_s of the owned particles from their rho and u."""
        n = particles.n_owned
        mat = particles.mat[:n]
        for mat_id, _, eos, params in self.entries:
            index = (np.arange(n) if len(self.entries) == 1
                     else np.flatnonzero(mat == mat_id))
            eos.evaluate(particles.rho, particles.u, params, index, particles.p, particles.cs)

    def set_energy_from_pressure(self, particles, pressure, mask) -> None:
        n = particles.n_owned
        mat = particles.mat[:n]
        for mat_id, _, eos, params in self.entries:
            for i in np.flatnonzero(mask & (mat == mat_id)):
                particles.u[i] = eos.specific_energy_from_pressure(particles.rho[i], pressure[i],
                                                                   params)
