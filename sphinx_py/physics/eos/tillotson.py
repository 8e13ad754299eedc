"""Tillotson (1962) equation of state for hypervelocity impact, in the form of Melosh (1989,
"Impact Cratering", appendix II) and Benz & Asphaug (1999, Icarus 142, 5).

With eta = rho/rho0, mu = eta - 1, z = rho0/rho - 1 and omega = e/(E0 eta^2) + 1:

  condensed (compressed rho >= rho0, or cold expanded rho < rho0 with e <= E_iv):
      p_c = (a + b/omega) rho e + A mu + B mu^2                                          (T-1)
  hot expanded (rho < rho0, e >= E_cv):
      p_e = a rho e + [b rho e / omega + A mu exp(-beta z)] exp(-alpha z^2)               (T-2)
  partial vaporisation (rho < rho0, E_iv < e < E_cv), a blend of the two forms:
      p = w(s) p_e + (1 - w(s)) p_c,   s = (e - E_iv) / (E_cv - E_iv),   w = s^2 (3 - 2 s)  (T-3)

The hybrid region: Melosh (1989) and Benz & Asphaug (1999) interpolate linearly in e, w = s.
That p is continuous, but dp/de jumps by (p_e - p_c)/(E_cv - E_iv) at both ends, so the sound
speed c^2 = dp/drho + (p/rho^2) dp/de jumps too; in strongly expanded states p_e - p_c is of
order A and the jump can flip c^2 from positive to negative across E_iv.  Brundage (2013,
"Implementation of Tillotson equation of state for hypervelocity impact of metals, geologic
materials, and liquids", Procedia Engineering 58) discusses these hybrid-region
discontinuities and smooth alternatives.  Here w is the cubic smoothstep, w(0) = 0, w(1) = 1,
w'(0) = w'(1) = 0: p and both of its first derivatives are continuous at E_iv and E_cv, and
(T-3) is still a convex combination of p_c and p_e.

Continuity: at rho = rho0 (mu = z = 0) p_c = p_e = (a + b/omega) rho0 e and the rho-derivatives
of (T-1) and (T-2) agree too (the terms of exp(-beta z) and exp(-alpha z^2) that differ vanish
with mu and z), so p is C1 across rho = rho0 for every e; with the smoothstep blend p is C1 in
(rho, e) everywhere (at e = 0, where omega is frozen at 1 below, the terms of d(b/omega) carry a
factor e, so the first derivatives match there too).

Sound speed: c^2 = dp/drho|e + (p/rho^2) dp/de|rho from the analytic derivatives of (T-1)-(T-3)
(including the w'(s)(p_e - p_c)/(E_cv - E_iv) term of the blend), floored at
(CS_FLOOR_FRACTION sqrt(A/rho0))^2: real in every regime.  The floor acts only where the
physical c^2 is negative, in cold material stretched beyond its spinodal (p < 0, dp/drho < 0),
which the fracture models hold at their tensile limit.

Negative energies (numerical undershoot only; the reference state is e = 0 at rho0): omega is held
at 1 for e < 0, which keeps (T-1)/(T-2) finite (omega -> 0 would be a pole) and continuous at e = 0.

Tension hook: as for Mie-Grüneisen, `evaluate` writes the raw pressure (the cold expanded branch
goes negative); `p_min` is stored at P_MIN for the fracture model's `tensile_limited`.

params layout (code units: g/cm^3, Mbar, cm^2/us^2):
    [RHO0, A_SMALL, B_SMALL, A_BULK, B_BULK, ALPHA, BETA, E0, E_IV, E_CV, P_MIN, CS_MIN]
"""
from typing import Literal, Optional

import numba as nb
import numpy as np
from pydantic import BaseModel, ConfigDict, Field, model_validator

from ...config.quantity import Density, Pressure, SpecificEnergy
from .energy_inversion import energy_by_bisection
from .mie_gruneisen import tensile_limited  # noqa: F401  (the same hook for both solid EOS)

NAME = "tillotson"

RHO0, A_SMALL, B_SMALL, A_BULK, B_BULK, ALPHA, BETA, E0, E_IV, E_CV, P_MIN, CS_MIN = range(12)
N_PARAMS = 12

CS_FLOOR_FRACTION = 0.01    # c >= 0.01 sqrt(A/rho0)


class TillotsonDeck(BaseModel):
    model_config = ConfigDict(extra="forbid")
    type: Literal["tillotson"]
    rho0: Density = Field(gt=0, description="reference density")
    a: float = Field(ge=0, description="Tillotson a (dimensionless)")
    b: float = Field(ge=0, description="Tillotson b (dimensionless)")
    A: Pressure = Field(gt=0, description="Tillotson A (~ bulk modulus), e.g. '26.7 GPa'")
    B: Pressure = Field(description="Tillotson B (non-linear compression term)")
    alpha: float = Field(ge=0, description="Tillotson alpha (dimensionless)")
    beta: float = Field(ge=0, description="Tillotson beta (dimensionless)")
    E0: SpecificEnergy = Field(gt=0, description="Tillotson E0, e.g. '487 MJ/kg'")
    E_iv: SpecificEnergy = Field(gt=0, description="energy of incipient vaporisation")
    E_cv: SpecificEnergy = Field(gt=0, description="energy of complete vaporisation (> E_iv)")
    p_min: Optional[Pressure] = Field(
        None, le=0, description="most negative pressure the material holds (minus the spall strength); "
        "stored for the fracture model, never applied by the EOS itself; default: no limit")

    @model_validator(mode="after")
    def _vaporisation_order(self):
        if not self.E_cv > self.E_iv:
            raise ValueError("E_cv (complete vaporisation) must be larger than E_iv (incipient)")
        if not self.a + self.b > 0:
            raise ValueError("a + b must be positive (the Grüneisen-like energy term)")
        return self


DECK_MODEL = TillotsonDeck


def parameters(deck: TillotsonDeck) -> np.ndarray:
    params = np.empty(N_PARAMS)
    params[RHO0], params[A_SMALL], params[B_SMALL] = deck.rho0, deck.a, deck.b
    params[A_BULK], params[B_BULK] = deck.A, deck.B
    params[ALPHA], params[BETA] = deck.alpha, deck.beta
    params[E0], params[E_IV], params[E_CV] = deck.E0, deck.E_iv, deck.E_cv
    params[P_MIN] = -np.inf if deck.p_min is None else deck.p_min
    params[CS_MIN] = CS_FLOOR_FRACTION * np.sqrt(deck.A / deck.rho0)
    return params


@nb.njit(cache=True)
def _omega(rho, e, params):
    """(b/omega, d(b/omega)/de, d(b/omega)/drho) with omega = e/(E0 eta^2) + 1, held at 1 for e < 0."""
    b = params[B_SMALL]
    if e <= 0.0:
        return b, 0.0, 0.0
    eta = rho / params[RHO0]
    x = 1.0 / (params[E0] * eta * eta)      # d omega / de
    omega = e * x + 1.0
    g = b / omega
    dg_de = -b * x / (omega * omega)
    dg_drho = 2.0 * b * e * x / (omega * omega * rho)   # d omega/drho = -2 e x / rho
    return g, dg_de, dg_drho


@nb.njit(cache=True)
def condensed(rho, e, params):
    """(p_c, dp_c/drho|e, dp_c/de|rho) of (T-1)."""
    rho0 = params[RHO0]
    mu = rho / rho0 - 1.0
    g, dg_de, dg_drho = _omega(rho, e, params)
    a = params[A_SMALL]
    p = (a + g) * rho * e + params[A_BULK] * mu + params[B_BULK] * mu * mu
    dp_drho = (a + g) * e + dg_drho * rho * e + (params[A_BULK] + 2.0 * params[B_BULK] * mu) / rho0
    dp_de = (a + g) * rho + dg_de * rho * e
    return p, dp_drho, dp_de


@nb.njit(cache=True)
def expanded(rho, e, params):
    """(p_e, dp_e/drho|e, dp_e/de|rho) of (T-2)."""
    rho0 = params[RHO0]
    mu = rho / rho0 - 1.0
    z = rho0 / rho - 1.0
    dz_drho = -rho0 / (rho * rho)
    ea = np.exp(-params[ALPHA] * z * z)
    eb = np.exp(-params[BETA] * z)
    g, dg_de, dg_drho = _omega(rho, e, params)
    a = params[A_SMALL]
    big_a = params[A_BULK]
    inner = g * rho * e + big_a * mu * eb
    p = a * rho * e + inner * ea
    d_inner_drho = g * e + dg_drho * rho * e + big_a * eb / rho0 \
        - big_a * mu * eb * params[BETA] * dz_drho
    dp_drho = a * e + d_inner_drho * ea - inner * ea * 2.0 * params[ALPHA] * z * dz_drho
    dp_de = a * rho + (g * rho + dg_de * rho * e) * ea
    return p, dp_drho, dp_de


@nb.njit(cache=True)
def pressure_derivatives(rho, e, params):
    """(p, dp/drho|e, dp/de|rho) with the regime selection (T-1)-(T-3)."""
    if rho >= params[RHO0] or e <= params[E_IV]:
        return condensed(rho, e, params)
    if e >= params[E_CV]:
        return expanded(rho, e, params)
    p_c, dpr_c, dpe_c = condensed(rho, e, params)
    p_e, dpr_e, dpe_e = expanded(rho, e, params)
    width = params[E_CV] - params[E_IV]
    s = (e - params[E_IV]) / width
    w = s * s * (3.0 - 2.0 * s)          # smoothstep: C1 at both ends of the hybrid region
    dw_de = 6.0 * s * (1.0 - s) / width
    p = w * p_e + (1.0 - w) * p_c
    dp_drho = w * dpr_e + (1.0 - w) * dpr_c
    dp_de = w * dpe_e + (1.0 - w) * dpe_c + dw_de * (p_e - p_c)
    return p, dp_drho, dp_de


@nb.njit(cache=True)
def pressure_sound_speed(rho, e, params):
    """(p, c) at density rho and specific internal energy e; p is the raw pressure."""
    p, dp_drho, dp_de = pressure_derivatives(rho, e, params)
    c2 = dp_drho + p * dp_de / (rho * rho)
    c_min = params[CS_MIN]
    if not c2 > c_min * c_min:
        c2 = c_min * c_min
    return p, np.sqrt(c2)


def specific_energy_from_pressure(rho: float, p: float, params: np.ndarray) -> float:
    """The e with p(rho, e) = p. Below p(rho, 0) the condensed form with omega = 1 is linear in e
    and is inverted exactly (e < 0); above it, bisection (p rises with e at fixed rho)."""
    rho = float(rho)
    lo, hi = 0.0, max(params[E_CV], 1e-12)
    p_lo = pressure_derivatives(rho, lo, params)[0]
    if p <= p_lo:
        return (p - p_lo) / ((params[A_SMALL] + params[B_SMALL]) * rho)
    while pressure_derivatives(rho, hi, params)[0] < p:
        hi *= 2.0
        if hi > 1e6 * params[E_CV]:
            raise ValueError(f"Tillotson: no specific energy gives p = {p!r} at rho = {rho!r}")
    return energy_by_bisection(lambda e: pressure_derivatives(rho, e, params)[0], p, lo, hi)


@nb.njit(cache=True)
def evaluate(rho, u, params, index, p_out, cs_out):
    for k in range(index.size):
        i = index[k]
        p, c = pressure_sound_speed(rho[i], u[i], params)
        p_out[i] = p
        cs_out[i] = c
