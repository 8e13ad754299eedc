"""The solid force pass of one scene: the compiled variant of physics/solid/forces.py chosen once
from the plan, the arrays of the options that are off made once, and the call per rate
evaluation (then XSPH's own pass, physics/solid/xsph.py, when it is on)."""
from __future__ import annotations

import numpy as np

from .forces import MODES, stress_pass
from .layout import AXISYMMETRIC
from .xsph import xsph_velocity

# the decoded options of the solid pass, by the names of plan.py's SolidPlan
OPTIONS = ("gradient_correction", "density_product", "artificial_stress", "art_w_spacing",
           "xsph", "mass_split")


class SolidForces:
    """Eqs. 8 and 10 with sigma = -P I + S, the continuity rate and the velocity gradient
    (eqs. 11, 14), for one scene: `geometry` a physics/solid/layout.py code, `kid`/`sigma` the
    kernel, `viscosity` the physics.viscosity deck section and `switch` whether its switch is
    on; the solid options as decoded once (OPTIONS): `gradient_correction` the mode (off,
    strain_rate, linear, quadratic), `density_product` the stress form, `artificial_stress` its
    deck section or None, `art_w_spacing` the kernel's shape at the lattice spacing, `xsph` its
    epsilon (0: off), `mass_split` the pair heating by mass (physics.solid.pair_heating)."""

    def __init__(self, *, ndim: int, geometry: int, kid: int, sigma: float, viscosity,
                 switch: bool, gradient_correction: str, density_product: bool,
                 artificial_stress, art_w_spacing: float, xsph: float,
                 mass_split: bool = False):
        self.geometry = geometry
        self.switch = switch
        self.operators = MODES[gradient_correction] >= MODES["linear"]
        self.art = artificial_stress
        self.xsph = xsph
        self.kid, self.sigma = kid, sigma
        self.kernel = stress_pass(ndim, geometry == AXISYMMETRIC, MODES[gradient_correction],
                                  artificial_stress is not None, mass_split)
        self.constants = (kid, sigma, viscosity.alpha, viscosity.beta, viscosity.epsilon,
                          artificial_stress.exponent if artificial_stress is not None else 0.0,
                          art_w_spacing, density_product)
        self._none_1 = np.zeros(0)
        self._none_2 = np.zeros((0, ndim))

    @classmethod
    def for_plan(cls, plan) -> "SolidForces":
        """From a scene's plan (plan.py), whose `solid` section holds the OPTIONS."""
        return cls(ndim=plan.ndim, geometry=plan.geometry, kid=plan.kernel.kid,
                   sigma=plan.kernel.sigma, viscosity=plan.viscosity,
                   switch=plan.viscosity_switch,
                   **{name: getattr(plan.solid, name) for name in OPTIONS})

    def __call__(self, p, S, pair_i, pair_j, grad_v) -> None:
        """a, du, drho and mu_max of the owned rows of the Particles p, and grad_v, with the
        stress deviator S (rows as p's); v_xsph too when XSPH is on."""
        none_1, none_2 = self._none_1, self._none_2
        self.kernel(p.x, p.v, p.m, p.rho, p.p, p.cs, p.h, S,
                    p.R_art if self.art is not None else none_2,
                    p.alpha_visc if self.switch else none_1,
                    p.grad_corr if self.operators else none_2, p.n_owned, pair_i, pair_j,
                    *self.constants, p.a, p.du, p.drho, p.mu_max, grad_v)
        if self.xsph > 0.0:
            xsph_velocity(p.x, p.v, p.m, p.rho, p.h, pair_i, pair_j, self.kid, self.sigma,
                          self.geometry, self.xsph, p.v_xsph)
