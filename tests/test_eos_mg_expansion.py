"""The Mie-Grüneisen expanded branch (sphinx_py/physics/eos/mie_gruneisen.py, MG-2): C1 at rho0,
a gas in the limit rho -> 0 (p/(rho e) -> gamma_gas, Tillotson's a rho e), the vapour state that
collapsed WS-12 (docs/impacts.md) at a few GPa instead of 782, a sound speed that is the isentrope's
dp/drho, never NaN, and the old linear form bit for bit at alpha = beta = 0.  The compressed branch
does not depend on the expansion options."""

import math

import numpy as np
import pytest
from pydantic import ValidationError

from sphinx_py.materials.library import material
from sphinx_py.physics.eos import mie_gruneisen as mg

pytestmark = pytest.mark.unit

# Steinberg (1991) constants, as sphinx_py/materials/library.yaml (al_6061_t6, ofhc_copper).
DECKS = {
    "al_6061_t6": dict(rho0="2.703 g/cm^3", c0="5.24 km/s", s=1.40, gamma0=1.97),
    "ofhc_copper": dict(rho0="8.93 g/cm^3", c0="3.94 km/s", s=1.489, gamma0=2.02),
}
LINEAR = {"alpha": 0, "beta": 0}


def params_of(name, **extra):
    return mg.parameters(mg.MieGruneisenDeck(type="mie_gruneisen", **{**DECKS[name], **extra}))


def p_of(rho, e, params):
    return mg.pressure_sound_speed(rho, e, params)[0]


@pytest.mark.parametrize("name", sorted(DECKS))
@pytest.mark.parametrize("energy", [0.0, 0.01, 0.3, 3.0])
def test_expanded_branch_is_c1_at_rho0(name, energy):
    """p, c and the one-sided slopes dp/drho|e, dp/de|rho agree across rho0 (defaults)."""
    params = params_of(name)
    rho0 = params[mg.RHO0]
    eps = 1e-13
    below = mg.pressure_sound_speed(rho0 * (1 - eps), energy, params)
    above = mg.pressure_sound_speed(rho0 * (1 + eps), energy, params)
    scale = rho0 * params[mg.C0] ** 2
    assert abs(above[0] - below[0]) <= 1e-10 * max(abs(below[0]), scale)
    assert above[1] == pytest.approx(below[1], rel=1e-10)

    def one_sided(sign, h=1e-6 * rho0):
        """dp/drho|e inside one branch: forward differences, Richardson-extrapolated (O(h^2))."""
        p0 = p_of(rho0 * (1 - 1e-15) if sign < 0 else rho0, energy, params)
        s1 = (p_of(rho0 + sign * h, energy, params) - p0) / (sign * h)
        s2 = (p_of(rho0 + sign * h / 2, energy, params) - p0) / (sign * h / 2)
        return 2 * s2 - s1

    slope_below, slope_above = one_sided(-1), one_sided(+1)
    assert slope_below == pytest.approx(slope_above, rel=1e-5)
    g_below, dg_below = mg.thermal_coefficient(rho0 * (1 - 1e-9), params)
    assert g_below == pytest.approx(params[mg.GAMMA0] * rho0, rel=1e-12)
    assert abs(dg_below) < 1e-6 * params[mg.GAMMA0]
    assert mg.cold_part(rho0 * (1 - 1e-9), params)[1] == pytest.approx(params[mg.C0] ** 2, rel=1e-7)


@pytest.mark.parametrize("gamma_gas", [None, 0.4, 2.0 / 3.0])
def test_gas_limit(gamma_gas):
    """p/(rho e) -> gamma_gas and c^2 -> gamma_gas (gamma_gas + 1) e (a Gamma-law gas) as rho -> 0."""
    expansion = {} if gamma_gas is None else {"gamma_gas": gamma_gas}
    params = params_of("al_6061_t6", expansion=expansion)
    expected = 0.5 if gamma_gas is None else gamma_gas      # default: Tillotson a of aluminium
    rho0 = params[mg.RHO0]
    for ratio in (1e-2, 1e-4, 1e-8, 1e-12):
        for e in (0.01, 1.0, 100.0):
            rho = ratio * rho0
            p, c = mg.pressure_sound_speed(rho, e, params)
            assert p / (rho * e) == pytest.approx(expected, rel=1e-12)
            assert c * c == pytest.approx(expected * (expected + 1) * e, rel=1e-10)


def test_the_ws12_vapour_state_is_a_gas():
    """The shield particle that collapsed WS-12 with the linear form (docs/impacts.md: 0.029 g/cm^3,
    161 MJ/kg, 782 GPa, c = 2,238 km/s) is a gas at 0.5 rho e = 2.33 GPa, c = 11 km/s."""
    eos = material("al_6061_t6")["eos"]
    params = mg.parameters(mg.MieGruneisenDeck(**eos))
    rho, e = 0.029, 1.61                                     # g/cm^3, cm^2/us^2 (161 MJ/kg)
    p, c = mg.pressure_sound_speed(rho, e, params)
    assert p == pytest.approx(0.5 * rho * e, rel=1e-9)       # Mbar: 2.33 GPa
    assert 0.01 < p < 0.05
    assert c == pytest.approx(math.sqrt(0.75 * e), rel=1e-9)
    old_p, old_c = mg.pressure_sound_speed(rho, e, mg.parameters(mg.MieGruneisenDeck(**eos, expansion=LINEAR)))
    assert old_p == pytest.approx(7.82, rel=5e-3)            # ~782 GPa (the docs' state is rounded)
    assert old_c > 100 * c


@pytest.mark.parametrize("name", sorted(DECKS))
@pytest.mark.parametrize("ratio, energy", [
    (0.97, 0.0), (0.9, 0.01), (0.8, 0.1), (0.5, 0.3), (0.2, 1.0), (0.05, 2.0), (1e-3, 1.6)])
def test_expanded_sound_speed_is_the_isentropes_slope(name, ratio, energy):
    """Thermodynamic consistency: c^2 from the exact derivatives equals dp/drho along the isentrope
    de = p/rho^2 drho (integrated by RK4 a short way either side; 2nd-order central difference)."""
    params = params_of(name)
    rho = ratio * params[mg.RHO0]
    _, c = mg.pressure_sound_speed(rho, energy, params)
    if c <= 1.0001 * params[mg.CS_MIN]:
        pytest.skip("past the spinodal: c is the floor, not a slope")

    def along_isentrope(d_rho, steps=20):
        r, e = rho, energy
        dr = d_rho / steps
        for _ in range(steps):
            k1 = p_of(r, e, params) / r**2
            k2 = p_of(r + dr / 2, e + dr / 2 * k1, params) / (r + dr / 2) ** 2
            k3 = p_of(r + dr / 2, e + dr / 2 * k2, params) / (r + dr / 2) ** 2
            k4 = p_of(r + dr, e + dr * k3, params) / (r + dr) ** 2
            e += dr * (k1 + 2 * k2 + 2 * k3 + k4) / 6
            r += dr
        return p_of(r, e, params)

    h = 1e-5 * rho
    slope = (along_isentrope(h) - along_isentrope(-h)) / (2 * h)
    assert c * c == pytest.approx(slope, rel=1e-6)


def test_never_nan_on_a_wide_grid():
    """p finite and c finite and >= the floor for rho from 1e-300 g/cm^3 to 1e8 rho0, e from
    -10 (undershoot) to 1e6 cm^2/us^2.  The linear form's c = sqrt(p Gamma0 rho0)/rho grows without
    bound as rho -> 0 (its pathology): finite down to 1e-12 rho0, +inf (never NaN) where rho^2
    underflows."""
    for extra in ({}, {"expansion": {"gamma_gas": 0.0}}, {"expansion": LINEAR}):
        params = params_of("al_6061_t6", **extra)
        rho0 = params[mg.RHO0]
        rhos = np.concatenate([[1e-300, 1e-160, 1e-12 * rho0], rho0 * np.geomspace(1e-9, 1e8, 120)])
        for rho in rhos:
            for e in (-10.0, -1e-3, 0.0, 1e-9, 0.05, 1.6, 1e3, 1e6):
                p, c = mg.pressure_sound_speed(rho, e, params)
                assert math.isfinite(p) and not math.isnan(c), (rho, e, extra)
                assert c >= params[mg.CS_MIN]
                if extra != {"expansion": LINEAR} or rho >= 1e-12 * rho0:
                    assert math.isfinite(c), (rho, e, extra)


def test_linear_form_bit_for_bit():
    """expansion {alpha: 0, beta: 0} is the old MG-2: p = rho0 c0^2 mu + Gamma0 rho0 e and
    c^2 = c0^2 + p Gamma0 rho0/rho^2, to the last bit (the same operations in the same order)."""
    params = params_of("al_6061_t6", expansion=LINEAR)
    rho0, c0 = params[mg.RHO0], params[mg.C0]
    k = params[mg.GAMMA0] * rho0
    for ratio in (0.999, 0.9, 0.5, 1e-2, 1e-6):
        for e in (-0.01, 0.0, 0.02, 1.6):
            rho = ratio * rho0
            p_old = rho0 * c0 * c0 * (rho / rho0 - 1.0) + k * e
            c2 = c0 * c0 + p_old * k / (rho * rho)
            c2 = c2 if c2 > params[mg.CS_MIN] ** 2 else params[mg.CS_MIN] ** 2
            assert mg.pressure_sound_speed(rho, e, params) == (p_old, math.sqrt(c2))


def test_compressed_branch_does_not_see_the_expansion_options():
    default, linear = params_of("ofhc_copper"), params_of("ofhc_copper", expansion=LINEAR)
    rho0 = default[mg.RHO0]
    for ratio in (1.0, 1.0 + 1e-12, 1.1, 1.6, 3.0, 100.0):
        for e in (-0.01, 0.0, 0.3, 10.0):
            assert (mg.pressure_sound_speed(ratio * rho0, e, default)
                    == mg.pressure_sound_speed(ratio * rho0, e, linear))


def spinodal_ratio(alpha, beta):
    """rho/rho0 where (beta + 2 alpha z) z (1 + z) = 1, by Newton on z (independent of the module)."""
    z = 0.3
    for _ in range(60):
        g = (beta + 2 * alpha * z) * z * (1 + z) - 1
        dg = 2 * alpha * z * (1 + z) + (beta + 2 * alpha * z) * (1 + 2 * z)
        z -= g / dg
    return 1 / (1 + z)


@pytest.mark.parametrize("beta", [0.0, 5.0])
def test_peak_tension_and_decks_spall_strengths(beta):
    """The damped cold curve's tension peaks at the spinodal (beta + 2 alpha z) z (1 + z) = 1:
    0.78 rho0 and 0.148 rho0 c0^2 (11 GPa for 6061-T6) at the defaults, beyond the decks' spall
    strengths (0.28-0.6 GPa), where it is the linear curve to second order in strain (3e-4 at
    0.6 GPa); Tillotson's beta = 5 softens it by beta |mu| there (4 %, |mu| = 8.1e-3)."""
    params = params_of("al_6061_t6", expansion={"beta": beta})
    linear = params_of("al_6061_t6", expansion=LINEAR)
    rho0, k = params[mg.RHO0], params[mg.RHO0] * params[mg.C0] ** 2
    rhos = rho0 * np.linspace(0.6, 1.0, 40001)
    ps = np.array([p_of(r, 0.0, params) for r in rhos])
    i = np.argmin(ps)
    assert rhos[i] / rho0 == pytest.approx(spinodal_ratio(5.0, beta), abs=2e-5)
    if beta == 0.0:
        assert -ps[i] / k == pytest.approx(0.1478, abs=5e-4)
    rho_spall = rho0 * (1 - 0.006 / k)                       # 0.6 GPa on the linear curve
    mu = rho_spall / rho0 - 1
    assert p_of(rho_spall, 0.0, params) / p_of(rho_spall, 0.0, linear) == pytest.approx(
        1 + beta * mu, abs=5e-4)


def test_expansion_deck_errors():
    with pytest.raises(ValidationError, match="alpha"):
        params_of("al_6061_t6", expansion={"alpha": -1})
    with pytest.raises(ValidationError, match="Extra inputs"):
        params_of("al_6061_t6", expansion={"a": 0.5})
    mech = params_of("al_6061_t6", gamma0=0.0)               # a mechanical law stays one
    assert mech[mg.GAMMA_GAS] == 0.0
    assert p_of(0.5 * mech[mg.RHO0], 1.0, mech) == p_of(0.5 * mech[mg.RHO0], 0.0, mech)


@pytest.mark.parametrize("expansion", [{}, {"beta": 5.0}, {"alpha": 0.0, "beta": 5.0}])
def test_cohesion_limit_is_the_cold_spinodal(expansion):
    """mie_gruneisen.cohesion_limit (below it the strength set removes G, Y, S) is where the damped
    cold term's slope changes sign (0.78 rho0 at the defaults); the linear form has none."""
    params = params_of("al_6061_t6", expansion=expansion)
    rho_s = mg.cohesion_limit(params)
    ratio = spinodal_ratio(params[mg.ALPHA], params[mg.BETA])
    assert rho_s / params[mg.RHO0] == pytest.approx(ratio, rel=1e-12)
    assert mg.cold_part(rho_s * (1 + 1e-6), params)[1] > 0 > mg.cold_part(rho_s * (1 - 1e-6), params)[1]
    assert mg.cohesion_limit(params_of("al_6061_t6", expansion=LINEAR)) == 0.0


def test_no_shear_below_the_cohesion_limit():
    from sphinx_py.physics import stress_update as su
    rho = np.array([2.7, 2.0, 0.05, 2.2])
    G, Y = np.full(4, 0.27), np.full(4, 0.003)
    S = np.ones((4, 3))
    damage = np.zeros(4)
    su.remove_strength_below(S, G, Y, rho, 2.3, np.array([0, 1, 2]), damage)
    assert list(G) == [0.27, 0.0, 0.0, 0.27] and list(Y) == [0.003, 0.0, 0.0, 0.003]
    assert S[1].sum() == S[2].sum() == 0.0 and S[0].sum() == S[3].sum() == 3.0
    assert list(damage) == [0.0, 1.0, 1.0, 0.0]                 # separated: failed
    su.remove_strength_below(S, G, Y, rho, 2.3, np.array([3]), np.zeros(0))   # no damage field
