"""Mie-Grüneisen equation of state with a linear Us = c0 + s up Hugoniot as the reference curve.

Compression (mu = rho/rho0 - 1 >= 0), with eta = 1 - rho0/rho the volumetric compression:

    p_H(eta) = rho0 c0^2 eta / (1 - s eta)^2             principal Hugoniot (from rest, e0 = 0)
    e_H(eta) = p_H eta / (2 rho0)                          Rankine-Hugoniot energy on it
    p        = p_H + Gamma rho (e - e_H),  Gamma rho = Gamma0 rho0
             = p_H (1 - Gamma0 eta / 2) + Gamma0 rho0 e                                  (MG-1)

(Meyers 1994, "Dynamic Behavior of Materials", ch. 4: Rankine-Hugoniot jump conditions and the
Mie-Grüneisen EOS referred to the Hugoniot, with Gamma/V = Gamma0/V0 held constant; the form used by
Libersky et al. 1993 and Benz & Asphaug 1994.)

Expansion (mu < 0): the Hugoniot has no meaning there. Holding Gamma rho = Gamma0 rho0 and the
linear cold term rho0 c0^2 mu down to rho -> 0 (the old form, MG-2 below with alpha = beta = 0)
makes an expanded hot particle a gas with an effective Gamma = Gamma0 rho0/rho: at rho0/93 and
161 MJ/kg aluminium gets 782 GPa (Gamma ~ 180), and the cold term tends to -rho0 c0^2 (a vapour
in tension). The expanded branch follows Tillotson's (Tillotson 1962, GA-3216; Melosh 1989,
"Impact Cratering", app. II): with z = rho0/rho - 1 >= 0,

    p = rho0 c0^2 mu exp(-beta z) w + G(rho) e                                           (MG-2)
    G(rho) = Gamma rho = Gamma0 rho0 w + Gamma_gas rho (1 - w),   w = exp(-alpha z^2)

This is Tillotson's hot expanded form a rho e + [b rho e/omega + A mu exp(-beta z)] exp(-alpha z^2)
with A = rho0 c0^2, a = Gamma_gas and the b term replaced by the Grüneisen term Gamma0 rho0 e, so
that at rho0 it is MG-1's (Gamma0 rho0 e, and dG/drho = 0).
- The cold (elastic) term keeps its slope c0^2 at rho0 and fades with expansion. With beta = 0 it
  is K mu (1 - alpha z^2 + ...): the linear form to second order in strain. Its tension peaks at
  the spinodal (beta + 2 alpha z) z (1 + z) = 1: rho = 0.78 rho0, 0.148 rho0 c0^2 (11 GPa for
  6061-T6). That lies far beyond the spall strengths of the decks (0.28-0.6 GPa). At 0.6 GPa the
  cold curve is within 3e-4 of the linear one.
- Tillotson's exp(-beta z) (beta = 5 for Al) is kept as an option, default beta = 0. It softens
  the tension by beta |mu| and the tangent modulus by 2 beta |mu| (10 % at 1 % strain), twice what
  a metal's B' = dK/dP ~ 4 s - 1 gives. In the steel bar of tests/test_fracture_bar.py it raised
  the Grady-Kipp fragment counts from 17/31/62/102 to 22/42/80/174 (exponent 0.78 -> 0.87).
  Tillotson applies it only to hot expanded states, whose cold term is negligible anyway.
- The thermal coefficient G blends from Gamma0 rho0 (value and dG/drho = 0 at rho0, as the
  compressed branch) to a gas Gamma_gas rho: p/(rho e) -> Gamma_gas as rho -> 0. The vapour state
  above gives 2.3 GPa.
Defaults gamma_gas = 0.5, alpha = 5: Tillotson's a and alpha, which aluminium, iron and basalt
share in Melosh (1989) table AII.3 and Benz & Asphaug (1999) (the library's `aluminium_tillotson`,
`iron_tillotson`, `basalt`). `expansion: {alpha: 0, beta: 0}` gives the old linear form
p = rho0 c0^2 mu + Gamma0 rho0 e bit for bit (pyKO's MGR form; spall_pyko_test9).
Condensed, hybrid and vapour (Tillotson's energy split): the fade above describes a vapour. An
expanded state below the incipient vaporisation energy E_iv is a stretched solid or liquid, which
keeps its cohesion: it takes the linear form p = rho0 c0^2 mu + Gamma0 rho0 e (its tension held by
the fracture model), above the complete vaporisation energy E_cv it takes MG-2, and between them p
is linear in e, as in Tillotson's hybrid region. E_iv and E_cv default to the boiling plateau of
the material's `thermal` section (physics/thermal.py; 2.6 and 13.5 MJ/kg for 6061-T6, against
Tillotson's 3.0 and 13.9 for aluminium in Melosh 1989 table AII.3), so the EOS and the debris
analysis's phases agree; a material without a thermal section and without the deck's
`expansion.incipient_vaporisation` / `complete_vaporisation` takes MG-2 at every energy. Without
the split, a bumper particle molten at 0.8 MJ/kg and stretched to 0.5 rho0 is a gas at +0.3 GPa
instead of a liquid in tension; the thin-bumper deck then expanded its molten projectile to
1e-6 g/cm^3 and stopped at 3.6 us.
At mu = 0 both branches give p = Gamma0 rho0 e and dp/drho|e = c0^2, dp/de = Gamma0 rho0,
so pressure and bulk sound speed are continuous (C1) across the branch point for every e.

Sound speed (isentropic): c^2 = dp/drho|e + (p / rho^2) dp/de|rho, with dp/de|rho = G(rho) and
dp/drho|e = df/drho + e dG/drho from the exact derivatives; floored at (CS_FLOOR_FRACTION c0)^2,
which acts in cold material stretched past the spinodal (dp/drho < 0), and catches any 0/0 of
rho -> 0 (rho^2 underflows below 1e-154 g/cm^3): c is never NaN for rho > 0 and finite e.

Hugoniot singularity: p_H diverges as s eta -> 1 (rho -> rho0 s/(s-1)). Beyond
eta_max = (1 - HUGONIOT_MARGIN) min(1/s, 1) the energy-independent part f = p_H (1 - Gamma0 eta/2)
is continued by its tangent at eta_max (slope at least rho0 c0^2; f and df/deta continuous for
every tabulated metal), so p stays finite and increasing in rho, and c finite, for any rho > 0:
never NaN. Reaching eta_max means compressions far outside what a linear Us-up fit describes.

Tension hook: `evaluate` writes the raw (possibly negative) pressure. The deck's `p_min` (default
-inf, no limit) is stored in the params array at P_MIN; the fracture model applies it with the
pure function `tensile_limited(p, p_min)`.

params layout (code units: g/cm^3, cm/us, Mbar):
    [RHO0, C0, S, GAMMA0, P_MIN, ETA_MAX, CS_MIN, GAMMA_GAS, ALPHA, BETA, E_IV, E_CV]
"""
from typing import Literal, Optional

import numba as nb
import numpy as np
from pydantic import BaseModel, ConfigDict, Field, model_validator

from ...config.quantity import Density, Pressure, SpecificEnergy, Velocity
from .energy_inversion import energy_by_bisection

NAME = "mie_gruneisen"

RHO0, C0, S, GAMMA0, P_MIN, ETA_MAX, CS_MIN, GAMMA_GAS, ALPHA, BETA, E_IV, E_CV = range(12)
N_PARAMS = 12

HUGONIOT_MARGIN = 0.05      # eta_max = (1 - margin)/s: 1 - s eta never drops below 0.05
CS_FLOOR_FRACTION = 0.01    # c >= 0.01 c0
GAMMA_GAS_DEFAULT = 0.5     # Tillotson a of Al, Fe, basalt (Melosh 1989 table AII.3)
Z_MAX = 1e90                # z = rho0/rho - 1 held below this: alpha z^2 stays finite (0 * inf
                            # is NaN at alpha = 0); w and D are 0 (or 1 at alpha, beta = 0) there


class ExpansionDeck(BaseModel):
    """The expanded branch rho < rho0 (MG-2), defaults Tillotson's a and alpha of Al, Fe, basalt.

    Melosh (1989) table AII.3; Benz & Asphaug (1999).  {alpha: 0, beta: 0}: the linear form."""
    model_config = ConfigDict(extra="forbid")
    gamma_gas: Optional[float] = Field(
        None, ge=0, description="Grüneisen parameter of the fully expanded state, p -> gamma_gas "
        "rho e as rho -> 0 (Tillotson a); default 0.5, or 0 when gamma0 = 0 (a mechanical law stays one)")
    alpha: float = Field(5.0, ge=0, description="decay exp(-alpha (rho0/rho - 1)^2) of Gamma0 rho0 "
                         "towards gamma_gas rho and of the cold tension rho0 c0^2 mu (Tillotson alpha); "
                         "0 with beta 0: the linear form")
    beta: float = Field(0.0, ge=0, description="extra decay of the cold tension, "
                        "exp(-beta (rho0/rho - 1)) (Tillotson's beta, 5 for Al); 0: only exp(-alpha z^2), "
                        "the linear form to second order in strain")
    incipient_vaporisation: Optional[SpecificEnergy] = Field(
        None, description="specific energy below which an expanded state is condensed (the linear "
        "form, with cohesion); Tillotson's E_iv. Default: the start of the boiling plateau of the "
        "material's `thermal` section; without one, every expanded state takes the gas form")
    complete_vaporisation: Optional[SpecificEnergy] = Field(
        None, description="specific energy above which an expanded state is a vapour (the faded "
        "form); between the two the pressure is interpolated linearly in e (Tillotson's E_cv). "
        "Default: the end of the material's boiling plateau")

    @model_validator(mode="after")
    def _ordered(self):
        iv, cv = self.incipient_vaporisation, self.complete_vaporisation
        if (iv is None) != (cv is None):
            raise ValueError("set both incipient_vaporisation and complete_vaporisation, or neither")
        if iv is not None and not cv > iv:
            raise ValueError(f"complete_vaporisation ({cv}) must be above incipient_vaporisation ({iv})")
        return self


class MieGruneisenDeck(BaseModel):
    model_config = ConfigDict(extra="forbid")
    type: Literal["mie_gruneisen"]
    rho0: Density = Field(gt=0, description="reference density of the Hugoniot, e.g. '2.70 g/cm^3'")
    c0: Velocity = Field(gt=0, description="bulk sound speed, intercept of Us = c0 + s up, e.g. '5.35 km/s'")
    s: float = Field(ge=0, description="slope of Us = c0 + s up")
    gamma0: float = Field(ge=0, description="Grüneisen parameter at rho0 (Gamma rho = Gamma0 rho0); "
                          "0: a purely mechanical bulk law p = f(rho), as FEM references use")
    p_min: Optional[Pressure] = Field(
        None, le=0, description="most negative pressure the material holds (minus the spall strength); "
        "stored for the fracture model, never applied by the EOS itself; default: no limit")
    expansion: ExpansionDeck = Field(
        ExpansionDeck(), description="expanded states rho < rho0: the cold tension "
        "fades and Gamma rho falls to a gas value (Tillotson's expanded form); "
        "{alpha: 0, beta: 0}: the linear form p = rho0 c0^2 mu + Gamma0 rho0 e")


DECK_MODEL = MieGruneisenDeck
# What a deck without a key got before the key existed (config/restart.py): the checkpoint of a
# run from before the expanded branch (0b92b9f) has no `expansion`, and ran the linear form, not
# today's default; restarting it under the default would change its physics mid-run.
BEFORE_KEYS = {"expansion": {"alpha": 0.0, "beta": 0.0}}


def parameters(deck: MieGruneisenDeck) -> np.ndarray:
    params = np.empty(N_PARAMS)
    params[RHO0], params[C0], params[S], params[GAMMA0] = deck.rho0, deck.c0, deck.s, deck.gamma0
    params[P_MIN] = -np.inf if deck.p_min is None else deck.p_min
    params[ETA_MAX] = (1.0 - HUGONIOT_MARGIN) * (min(1.0 / deck.s, 1.0) if deck.s > 0 else 1.0)
    params[CS_MIN] = CS_FLOOR_FRACTION * deck.c0
    expansion = deck.expansion
    gamma_gas = expansion.gamma_gas
    if gamma_gas is None:
        gamma_gas = GAMMA_GAS_DEFAULT if deck.gamma0 > 0 else 0.0
    params[GAMMA_GAS], params[ALPHA], params[BETA] = gamma_gas, expansion.alpha, expansion.beta
    if expansion.incipient_vaporisation is None:    # every expanded state a gas, until
        params[E_IV] = params[E_CV] = -np.inf       # with_vaporisation_plateau says otherwise
    else:
        params[E_IV] = expansion.incipient_vaporisation
        params[E_CV] = expansion.complete_vaporisation
    return params


def with_vaporisation_plateau(params: np.ndarray, deck: MieGruneisenDeck, e_start: float,
                              e_end: float) -> np.ndarray:
    """params with E_iv, E_cv taken from a thermal model's boiling plateau [e_start, e_end],
    unless the deck set them.  The EOS then calls condensed exactly the states the phase code
    (physics/thermal.py) calls solid or liquid, and a vapour what it calls vapour."""
    if deck.expansion.incipient_vaporisation is None and e_end > e_start:
        params = params.copy()
        params[E_IV], params[E_CV] = e_start, e_end
    return params


def cohesion_limit(params: np.ndarray) -> float:
    """The density below which the expanded material has no cohesion: the spinodal of MG-2's cold
    term, where d/drho [mu exp(-beta z - alpha z^2)] = 0, i.e. (beta + 2 alpha z) z (1 + z) = 1
    (0.78 rho0 at the defaults).  Below it the cold bulk modulus is negative, so no intact solid
    exists there and the strength set treats the particle as a fluid (physics/strength/set.py).
    0 for the linear form (alpha = beta = 0): it has no spinodal."""
    alpha, beta = params[ALPHA], params[BETA]
    if alpha <= 0.0 and beta <= 0.0:
        return 0.0
    lo, hi = 0.0, 1.0
    while (beta + 2.0 * alpha * hi) * hi * (1.0 + hi) < 1.0:
        hi *= 2.0
    for _ in range(200):                  # bisection: the left side grows monotonically in z
        mid = 0.5 * (lo + hi)
        if (beta + 2.0 * alpha * mid) * mid * (1.0 + mid) < 1.0:
            lo = mid
        else:
            hi = mid
    return params[RHO0] / (1.0 + 0.5 * (lo + hi))


@nb.njit(cache=True)
def tensile_limited(p, p_min):
    """The pressure the material can carry: max(p, p_min) (p_min < 0 is minus the spall strength)."""
    return p if p > p_min else p_min


@nb.njit(cache=True)
def hugoniot_pressure(eta, params):
    """(p_H, dp_H/deta) of the linear-Us-up Hugoniot at compression eta = 1 - rho0/rho, for
    0 <= eta < 1/s (the caller keeps eta <= ETA_MAX)."""
    k = params[RHO0] * params[C0] * params[C0]
    s = params[S]
    d = 1.0 - s * eta
    return k * eta / (d * d), k * (1.0 + s * eta) / (d * d * d)


@nb.njit(cache=True)
def _compressed_part(eta, params):
    """(f, df/deta) of f = p_H (1 - Gamma0 eta / 2) for 0 <= eta <= ETA_MAX."""
    p_h, dp_h = hugoniot_pressure(eta, params)
    half_g = 0.5 * params[GAMMA0]
    return p_h * (1.0 - half_g * eta), dp_h * (1.0 - half_g * eta) - p_h * half_g


@nb.njit(cache=True)
def _compressed_cold(rho, params):
    """(f, df/drho) of the energy-independent part for rho >= rho0 (MG-1, tangent past ETA_MAX)."""
    rho0 = params[RHO0]
    c0 = params[C0]
    eta = 1.0 - rho0 / rho
    eta_max = params[ETA_MAX]
    if eta <= eta_max:
        f, df_deta = _compressed_part(eta, params)
    else:
        f_m, df_m = _compressed_part(eta_max, params)
        df_deta = max(df_m, rho0 * c0 * c0)
        f = f_m + df_deta * (eta - eta_max)
    return f, df_deta * rho0 / (rho * rho)


@nb.njit(cache=True)
def _expanded(rho, params):
    """(f, df/drho, G, dG/drho) of MG-2 for rho < rho0: p = f + G e.  At alpha = beta = 0 the
    factors are exactly 1 and the added terms exactly 0, so the linear form comes out bit for bit."""
    rho0 = params[RHO0]
    c0 = params[C0]
    q = rho0 / rho
    z = min(q - 1.0, Z_MAX)
    q = z + 1.0
    mu = rho / rho0 - 1.0
    w = np.exp(-params[ALPHA] * z * z)                     # Tillotson's exp(-alpha z^2)
    damp = np.exp(-params[BETA] * z) * w                   # the cold tension fades with it
    f = rho0 * c0 * c0 * mu * damp
    # d/drho [mu exp(-beta z - alpha z^2)] = exp(..) (1/rho0 + (beta + 2 alpha z) mu rho0/rho^2)
    df = c0 * c0 * damp * (1.0 + (params[BETA] + 2.0 * params[ALPHA] * z) * mu * q * q)
    k = params[GAMMA0] * rho0
    g_gas = params[GAMMA_GAS]
    g = k * w + g_gas * rho * (1.0 - w)
    # dw/drho = 2 alpha z w rho0/rho^2, written (2 alpha z w q)/rho: alpha = 0 gives exactly 0
    dg = g_gas * (1.0 - w) + (k - g_gas * rho) * (2.0 * params[ALPHA] * z * w * q) / rho
    return f, df, g, dg


@nb.njit(cache=True)
def _expanded_pressure(rho, e, params):
    """(p, dp/drho|e, dp/de|rho) for rho < rho0.  Condensed (e <= E_iv): the linear form, whose
    cold term keeps the liquid's cohesion; vapour (e >= E_cv): MG-2; between, p linear in e
    (Tillotson's hybrid region, Melosh 1989 app. II), so p is continuous in e across both ends."""
    rho0 = params[RHO0]
    c0 = params[C0]
    e_iv = params[E_IV]
    e_cv = params[E_CV]
    k = params[GAMMA0] * rho0
    p_c = rho0 * c0 * c0 * (rho / rho0 - 1.0) + k * e
    if e <= e_iv:
        return p_c, c0 * c0, k
    f, df, g, dg = _expanded(rho, params)
    p_v = f + g * e
    if e >= e_cv:
        return p_v, df + dg * e, g
    x = (e - e_iv) / (e_cv - e_iv)
    p = x * p_v + (1.0 - x) * p_c
    dp_drho = x * (df + dg * e) + (1.0 - x) * c0 * c0
    dp_de = x * g + (1.0 - x) * k + (p_v - p_c) / (e_cv - e_iv)
    return p, dp_drho, dp_de


@nb.njit(cache=True)
def cold_part(rho, params):
    """(f, df/drho) with p = f(rho) + G(rho) e: the energy-independent part of the EOS."""
    if rho >= params[RHO0]:
        return _compressed_cold(rho, params)
    f, df, _, _ = _expanded(rho, params)
    return f, df


@nb.njit(cache=True)
def thermal_coefficient(rho, params):
    """(G, dG/drho) with G = Gamma rho = dp/de|rho: Gamma0 rho0 for rho >= rho0, MG-2 below."""
    if rho >= params[RHO0]:
        return params[GAMMA0] * params[RHO0], 0.0
    _, _, g, dg = _expanded(rho, params)
    return g, dg


@nb.njit(cache=True, error_model="numpy")    # rho^2 underflows below 1e-154: 0/0 -> NaN -> floor
def pressure_sound_speed(rho, e, params):
    """(p, c) at density rho and specific internal energy e (MG-1 / MG-2); p is the raw pressure."""
    c_min = params[CS_MIN]
    if rho >= params[RHO0]:
        k = params[GAMMA0] * params[RHO0]
        f, df = _compressed_cold(rho, params)
        p = f + k * e
        c2 = df + p * k / (rho * rho)
    else:
        p, dp_drho, dp_de = _expanded_pressure(rho, e, params)
        c2 = dp_drho + p * dp_de / (rho * rho)
    if not c2 > c_min * c_min:
        c2 = c_min * c_min
    return p, np.sqrt(c2)


def specific_energy_from_pressure(rho: float, p: float, params: np.ndarray) -> float:
    """An e with p(rho, e) = p.  p is linear in e on each branch: exact on the compressed, the
    condensed and the vapour branch; across the hybrid region between them p is quadratic in e,
    and bisection finds one root.  Where
    G(rho) = 0 (Gamma0 = 0 at rho >= rho0) the pressure does not depend on e: it is f(rho)
    whatever the deck asks, and e starts at 0."""
    rho = float(rho)
    if rho >= params[RHO0] or params[E_IV] == -np.inf:
        g, _ = thermal_coefficient(rho, params)
        if g == 0.0:
            return 0.0
        f, _ = cold_part(rho, params)
        return (p - f) / g
    k = params[GAMMA0] * params[RHO0]
    if k == 0.0:
        return 0.0
    e = (p - params[RHO0] * params[C0] ** 2 * (rho / params[RHO0] - 1.0)) / k
    if e <= params[E_IV]:
        return e
    lo, hi = params[E_IV], params[E_CV]
    if _expanded_pressure(rho, hi, params)[0] <= p:   # at or past complete vaporisation
        f, _, g, _ = _expanded(rho, params)
        return (p - f) / g if g > 0.0 else hi
    return energy_by_bisection(lambda e: _expanded_pressure(rho, e, params)[0], p, lo, hi)


@nb.njit(cache=True)
def evaluate(rho, u, params, index, p_out, cs_out):
    for k in range(index.size):
        i = index[k]
        p, c = pressure_sound_speed(rho[i], u[i], params)
        p_out[i] = p
        cs_out[i] = c
