"""Solid EOS (sphinx_py/physics/eos/mie_gruneisen.py, tillotson.py): the Mie-Grüneisen EOS returns
the Hugoniot on the Hugoniot, c0 at rest, round-trips p -> e -> p and is continuous across its
tension branch; Tillotson is continuous across rho = rho0, e = E_iv and e = E_cv and follows its
cold compression curve; both sound speeds agree with finite differences of p(rho, e)."""

import math

import numpy as np
import pytest
from pydantic import ValidationError

from sphinx_py.config.loader import validate
from sphinx_py.physics.eos import mie_gruneisen as mg
from sphinx_py.physics.eos import tillotson as tl
from sphinx_py.physics.eos.registry import EOS_MODULES, module_for
from sphinx_py.physics.materials import MaterialSet
from sphinx_py.plan import build_plan

pytestmark = pytest.mark.unit

# Steinberg (1991) constants of three Hugoniots (see sphinx_py/materials/library.yaml).
MG_DECKS = {
    "al_6061_t6": dict(rho0="2.703 g/cm^3", c0="5.24 km/s", s=1.40, gamma0=1.97),
    "ofhc_copper": dict(rho0="8.93 g/cm^3", c0="3.94 km/s", s=1.489, gamma0=2.02),
    "tungsten_alloy": dict(rho0="18.167 g/cm^3", c0="4.03 km/s", s=1.237, gamma0=1.67),
}
# Benz & Asphaug (1999) Tillotson constants.
TILLOTSON_DECKS = {
    "basalt": dict(rho0="2.7 g/cm^3", a=0.5, b=1.5, A="26.7 GPa", B="26.7 GPa", alpha=5.0, beta=5.0,
                   E0="487 MJ/kg", E_iv="4.72 MJ/kg", E_cv="18.2 MJ/kg"),
    "ice": dict(rho0="0.917 g/cm^3", a=0.3, b=0.1, A="9.47 GPa", B="9.47 GPa", alpha=10.0, beta=5.0,
                E0="10 MJ/kg", E_iv="0.773 MJ/kg", E_cv="3.04 MJ/kg"),
}


def mg_params(name, **extra):
    return mg.parameters(mg.MieGruneisenDeck(type="mie_gruneisen", **MG_DECKS[name], **extra))


def tl_params(name, **extra):
    return tl.parameters(tl.TillotsonDeck(type="tillotson", **TILLOTSON_DECKS[name], **extra))


def fd_sound_speed(module, rho, e, params):
    """c from central differences of p(rho, e): c^2 = dp/drho|e + p/rho^2 dp/de|rho."""
    def p(r, u):
        return module.pressure_sound_speed(r, u, params)[0]
    hr, he = 1e-6 * rho, 1e-6 * max(abs(e), 1e-4)
    dp_drho = (p(rho + hr, e) - p(rho - hr, e)) / (2 * hr)
    dp_de = (p(rho, e + he) - p(rho, e - he)) / (2 * he)
    return math.sqrt(dp_drho + p(rho, e) * dp_de / rho**2)


# --------------------------------------------------------------------------- Mie-Grüneisen

@pytest.mark.parametrize("name", sorted(MG_DECKS))
def test_mie_gruneisen_on_the_hugoniot(name):
    """On (up, Us = c0 + s up): rho = rho0 Us/(Us - up), e_H = up^2/2 -> p = rho0 Us up (1e-12)."""
    params = mg_params(name)
    rho0, c0, s = params[mg.RHO0], params[mg.C0], params[mg.S]
    for up in np.geomspace(0.005, 2.0, 40):          # 50 m/s to 20 km/s
        us = c0 + s * up
        rho = rho0 * us / (us - up)
        assert s * (1 - rho0 / rho) < 1 - mg.HUGONIOT_MARGIN   # below the cap: the true Hugoniot
        p, _ = mg.pressure_sound_speed(rho, 0.5 * up * up, params)
        assert p == pytest.approx(rho0 * us * up, rel=1e-12, abs=0.0)


@pytest.mark.parametrize("name", sorted(MG_DECKS))
def test_mie_gruneisen_sound_speed_at_rest_is_c0(name):
    params = mg_params(name)
    p, c = mg.pressure_sound_speed(params[mg.RHO0], 0.0, params)
    assert p == 0.0
    assert c == pytest.approx(params[mg.C0], rel=1e-14)


@pytest.mark.parametrize("name", sorted(MG_DECKS))
@pytest.mark.parametrize("compression, energy", [
    (1.3, 0.0), (1.3, 0.05), (1.05, 0.002), (0.97, 0.0), (0.9, 0.01), (1.0, 0.03), (1.7, 0.2)])
def test_mie_gruneisen_sound_speed_matches_derivatives(name, compression, energy):
    params = mg_params(name)
    rho = compression * params[mg.RHO0]
    _, c = mg.pressure_sound_speed(rho, energy, params)
    assert c == pytest.approx(fd_sound_speed(mg, rho, energy, params), rel=1e-6)


@pytest.mark.parametrize("name", sorted(MG_DECKS))
def test_mie_gruneisen_round_trip_p_e_p(name):
    params = mg_params(name)
    rho0 = params[mg.RHO0]
    for ratio in (0.85, 0.97, 1.0, 1.02, 1.2, 1.6):
        rho = ratio * rho0
        for p in (-0.01, 0.0, 1e-6, 0.01, 0.3, 2.0):
            e = mg.specific_energy_from_pressure(rho, p, params)
            p_back, _ = mg.pressure_sound_speed(rho, e, params)
            assert p_back == pytest.approx(p, rel=1e-12, abs=1e-15)


def test_mie_gruneisen_gamma0_zero_is_a_mechanical_bulk_law():
    """Gamma0 = 0 (issue 11): p = f(rho), the Us-up Hugoniot itself, independent of e; the sound
    speed is sqrt(df/drho) (c0 at rest); an initial pressure cannot be set through e (e = 0)."""
    params = mg.parameters(mg.MieGruneisenDeck(type="mie_gruneisen", **dict(
        MG_DECKS["ofhc_copper"], gamma0=0.0)))
    rho0, c0, s = params[mg.RHO0], params[mg.C0], params[mg.S]
    up = 0.05
    us = c0 + s * up
    rho = rho0 * us / (us - up)
    for e in (0.0, 0.01, 1.0):
        p, _ = mg.pressure_sound_speed(rho, e, params)
        assert p == pytest.approx(rho0 * us * up, rel=1e-12)   # Hugoniot: p = rho0 Us up
    assert mg.pressure_sound_speed(rho0, 0.5, params) == pytest.approx((0.0, c0), rel=1e-14)
    assert mg.specific_energy_from_pressure(rho, 0.3, params) == 0.0
    with pytest.raises(ValidationError):
        mg.MieGruneisenDeck(type="mie_gruneisen", **dict(MG_DECKS["ofhc_copper"], gamma0=-0.1))


@pytest.mark.parametrize("name", sorted(MG_DECKS))
@pytest.mark.parametrize("energy", [0.0, 0.01, 0.3])
def test_mie_gruneisen_tension_branch_continuous_at_mu_zero(name, energy):
    params = mg_params(name)
    rho0 = params[mg.RHO0]
    below = mg.pressure_sound_speed(rho0 * (1 - 1e-13), energy, params)
    above = mg.pressure_sound_speed(rho0 * (1 + 1e-13), energy, params)
    bulk_modulus = params[mg.RHO0] * params[mg.C0] ** 2          # the pressure scale at p ~ 0
    assert abs(above[0] - below[0]) <= 1e-10 * max(abs(below[0]), bulk_modulus)
    assert above[1] == pytest.approx(below[1], rel=1e-10)
    # The two branches also have the same slope there: dp/drho|e = c0^2 on both sides.
    f_t, df_t = mg.cold_part(rho0 * (1 - 1e-12), params)   # C1, not C2: probe close to rho0
    f_c, df_c = mg.cold_part(rho0 * (1 + 1e-12), params)
    assert df_t == pytest.approx(df_c, rel=1e-8)
    assert df_t == pytest.approx(params[mg.C0] ** 2, rel=1e-8)


@pytest.mark.parametrize("name", sorted(MG_DECKS))
def test_mie_gruneisen_hugoniot_singularity_is_capped(name):
    """Past s eta = 1 - margin the EOS is continued by its tangent: finite, monotone, no NaN."""
    params = mg_params(name)
    rho0, s = params[mg.RHO0], params[mg.S]
    eta_max = params[mg.ETA_MAX]
    assert eta_max == pytest.approx((1 - mg.HUGONIOT_MARGIN) / s)
    assert mg.cold_part(rho0 / (1 - eta_max), params)[1] > 0
    rho_cap = rho0 / (1 - eta_max)
    p_lo = mg.pressure_sound_speed(rho_cap * (1 - 1e-12), 0.0, params)
    p_hi = mg.pressure_sound_speed(rho_cap * (1 + 1e-12), 0.0, params)
    assert p_hi[0] == pytest.approx(p_lo[0], rel=1e-9)
    assert p_hi[1] == pytest.approx(p_lo[1], rel=1e-6)
    rho_singular = rho0 * s / (s - 1)                  # where 1 - s eta = 0
    rhos = np.concatenate([np.linspace(rho0, 3 * rho_singular, 400), [1e3 * rho0, 1e8 * rho0]])
    ps, cs = [], []
    for rho in rhos:
        p, c = mg.pressure_sound_speed(rho, 0.1, params)
        ps.append(p)
        cs.append(c)
    assert np.all(np.isfinite(ps)) and np.all(np.isfinite(cs))
    assert np.all(np.diff(ps) > 0)


def test_mie_gruneisen_sound_speed_floor_in_deep_tension():
    """Cold material stretched past the spinodal of the damped cold term (below 0.78 rho0 at the
    defaults) is in tension with dp/drho < 0: c is the floor. The linear form (alpha = beta = 0)
    stays in tension at any expansion and is floored there too."""
    params = mg_params("ofhc_copper")
    for rho in (0.7 * 8.93, 0.6 * 8.93):
        p, c = mg.pressure_sound_speed(rho, 0.0, params)
        assert math.isfinite(p) and p < 0
        assert c == pytest.approx(mg.CS_FLOOR_FRACTION * params[mg.C0])
    linear = mg_params("ofhc_copper", expansion={"alpha": 0, "beta": 0})
    for rho in (0.5, 1e-3, 1e-9):                      # stretched far below rho0 = 8.93
        p, c = mg.pressure_sound_speed(rho, 0.01, linear)
        assert math.isfinite(p) and p < 0
        assert c == pytest.approx(mg.CS_FLOOR_FRACTION * linear[mg.C0])


def test_tensile_limit_hook():
    params = mg_params("al_6061_t6", p_min="-6 kbar")
    assert params[mg.P_MIN] == pytest.approx(-0.006)
    assert mg_params("al_6061_t6")[mg.P_MIN] == -np.inf
    assert mg.tensile_limited(-0.01, params[mg.P_MIN]) == pytest.approx(-0.006)
    assert mg.tensile_limited(0.02, params[mg.P_MIN]) == 0.02
    assert mg.tensile_limited(-1e9, -np.inf) == -1e9
    # evaluate writes the raw pressure: the limit is the fracture model's to apply
    rho = np.array([0.9 * 2.703])
    p, c = np.zeros(1), np.zeros(1)
    mg.evaluate(rho, np.zeros(1), params, np.arange(1), p, c)
    assert p[0] < params[mg.P_MIN]


def test_mie_gruneisen_evaluate_matches_scalar_on_index_only():
    params = mg_params("ofhc_copper")
    rng = np.random.default_rng(3)
    rho = params[mg.RHO0] * rng.uniform(0.8, 1.5, 50)
    u = rng.uniform(0.0, 0.1, 50)
    index = np.arange(0, 50, 3)
    p, c = np.full(50, -7.0), np.full(50, -7.0)
    mg.evaluate(rho, u, params, index, p, c)
    for i in range(50):
        if i in index:
            assert (p[i], c[i]) == mg.pressure_sound_speed(rho[i], u[i], params)
        else:
            assert p[i] == -7.0 and c[i] == -7.0


def test_mie_gruneisen_deck_units_and_errors():
    deck = mg.MieGruneisenDeck(type="mie_gruneisen", rho0="2.70 g/cm^3", c0="5.35 km/s", s=1.34,
                               gamma0=2.0)
    assert (deck.rho0, deck.c0) == (pytest.approx(2.70), pytest.approx(0.535))
    with pytest.raises(ValidationError, match="missing unit"):
        mg.MieGruneisenDeck(type="mie_gruneisen", rho0=2.7, c0="5.35 km/s", s=1.34, gamma0=2.0)
    with pytest.raises(ValidationError, match="rho0"):
        mg.MieGruneisenDeck(type="mie_gruneisen", rho0="5.35 km/s", c0="5.35 km/s", s=1.34, gamma0=2)
    with pytest.raises(ValidationError):
        mg.MieGruneisenDeck(type="mie_gruneisen", rho0="2.7 g/cm^3", c0="5.35 km/s", s=1.34,
                            gamma0=2.0, p_min="6 kbar")          # a tensile limit is negative
    with pytest.raises(ValidationError, match="Extra inputs"):
        mg.MieGruneisenDeck(type="mie_gruneisen", rho0="2.7 g/cm^3", c0="5.35 km/s", s=1.34,
                            gamma0=2.0, gamma=2.0)


def test_registry_knows_the_solid_eos():
    assert {"ideal_gas", "mie_gruneisen", "tillotson"} <= set(EOS_MODULES)
    for module in EOS_MODULES.values():
        for attr in ("NAME", "DECK_MODEL", "parameters", "specific_energy_from_pressure", "evaluate"):
            assert hasattr(module, attr), (module.NAME, attr)


DECK_SOLID = {
    "run": {"end_time": "1 us"},
    "domain": {"ndim": 1},
    "materials": {
        "al": {"eos": {"type": "mie_gruneisen", "rho0": "2.703 g/cm^3", "c0": "5.24 km/s", "s": 1.4,
                       "gamma0": 1.97}},
        "rock": {"eos": {"type": "tillotson", **TILLOTSON_DECKS["basalt"]}},
    },
    "bodies": [
        {"name": "plate", "material": "al", "region": {"shape": "line", "lower": "0 cm", "upper": "1 cm"},
         "lattice": {"spacing": "0.1 cm"}, "density": "2.8 g/cm^3", "pressure": "1 GPa"},
        {"name": "rock", "material": "rock", "region": {"shape": "line", "lower": "2 cm", "upper": "3 cm"},
         "lattice": {"spacing": "0.1 cm"}, "density": "2.7 g/cm^3", "pressure": "0 GPa"},
    ],
}


def test_solid_eos_in_a_deck_and_material_set():
    """A deck selects the EOS by `type`; MaterialSet sets e from p and evaluates p back."""
    deck = validate(DECK_SOLID)
    assert module_for(deck.materials["al"].eos) is mg
    assert module_for(deck.materials["rock"].eos) is tl

    class Particles:
        n_owned = 4
        mat = np.array([0, 0, 1, 1])
        rho = np.array([2.8, 2.9, 2.7, 2.9])
        u = np.zeros(4)
        p = np.zeros(4)
        cs = np.zeros(4)

    target = np.array([0.01, 0.02, 0.0, 0.05])
    materials = MaterialSet(build_plan(deck))
    materials.set_energy_from_pressure(Particles, target, np.ones(4, dtype=bool))
    materials.update_pressure(Particles)
    np.testing.assert_allclose(Particles.p, target, rtol=1e-12, atol=1e-15)
    assert np.all(Particles.cs > 0)


# --------------------------------------------------------------------------- Tillotson

@pytest.mark.parametrize("name", sorted(TILLOTSON_DECKS))
def test_tillotson_cold_compression_curve(name):
    """At e = 0: p = A mu + B mu^2 for rho >= rho0 (and p = 0 at rho0)."""
    params = tl_params(name)
    rho0, big_a, big_b = params[tl.RHO0], params[tl.A_BULK], params[tl.B_BULK]
    assert tl.pressure_sound_speed(rho0, 0.0, params)[0] == 0.0
    for ratio in (1.0, 1.01, 1.2, 1.5, 2.0, 3.0):
        mu = ratio - 1
        p, _ = tl.pressure_sound_speed(ratio * rho0, 0.0, params)
        assert p == pytest.approx(big_a * mu + big_b * mu * mu, rel=1e-14, abs=1e-16)


@pytest.mark.parametrize("name", sorted(TILLOTSON_DECKS))
def test_tillotson_sound_speed_at_rest(name):
    params = tl_params(name)
    _, c = tl.pressure_sound_speed(params[tl.RHO0], 0.0, params)
    assert c == pytest.approx(math.sqrt(params[tl.A_BULK] / params[tl.RHO0]), rel=1e-14)


def _energies(params):
    e_iv, e_cv = params[tl.E_IV], params[tl.E_CV]
    return {"cold": 0.5 * e_iv, "partial": 0.5 * (e_iv + e_cv), "hot": 2.0 * e_cv}


@pytest.mark.parametrize("name", sorted(TILLOTSON_DECKS))
@pytest.mark.parametrize("regime", ["cold", "partial", "hot"])
def test_tillotson_continuous_across_rho0(name, regime):
    params = tl_params(name)
    rho0 = params[tl.RHO0]
    e = _energies(params)[regime]
    # the two forms agree exactly in their formulas at rho = rho0 (mu = z = 0)
    assert tl.expanded(rho0, e, params)[0] == pytest.approx(tl.condensed(rho0, e, params)[0], rel=1e-14)
    below = tl.pressure_sound_speed(rho0 * (1 - 1e-13), e, params)[0]
    above = tl.pressure_sound_speed(rho0 * (1 + 1e-13), e, params)[0]
    assert abs(above - below) <= 1e-10 * abs(above)


@pytest.mark.parametrize("name", sorted(TILLOTSON_DECKS))
@pytest.mark.parametrize("ratio", [0.3, 0.6, 0.8, 0.95, 0.999])
@pytest.mark.parametrize("edge", [tl.E_IV, tl.E_CV])
def test_tillotson_continuous_across_vaporisation_energies(name, ratio, edge):
    params = tl_params(name)
    rho = ratio * params[tl.RHO0]
    e = params[edge]
    below = tl.pressure_sound_speed(rho, e * (1 - 1e-13), params)[0]
    above = tl.pressure_sound_speed(rho, e * (1 + 1e-13), params)[0]
    exact = (tl.condensed if edge == tl.E_IV else tl.expanded)(rho, e, params)[0]
    assert abs(above - below) <= 1e-10 * abs(exact)
    assert below == pytest.approx(exact, rel=1e-10)


@pytest.mark.parametrize("name", sorted(TILLOTSON_DECKS))
@pytest.mark.parametrize("ratio, regime", [
    (1.3, "cold"), (1.3, "hot"), (0.9, "cold"), (0.9, "partial"), (0.9, "hot"), (0.5, "hot"),
    (0.5, "partial"), (2.0, "partial")])
def test_tillotson_sound_speed_matches_derivatives(name, ratio, regime):
    params = tl_params(name)
    rho = ratio * params[tl.RHO0]
    e = _energies(params)[regime]
    p, c = tl.pressure_sound_speed(rho, e, params)
    if c > tl.CS_FLOOR_FRACTION * math.sqrt(params[tl.A_BULK] / params[tl.RHO0]) * 1.0001:
        assert c == pytest.approx(fd_sound_speed(tl, rho, e, params), rel=1e-5)


@pytest.mark.parametrize("name", sorted(TILLOTSON_DECKS))
def test_tillotson_round_trip_p_e_p(name):
    params = tl_params(name)
    rho0 = params[tl.RHO0]
    for ratio in (0.9, 1.0, 1.1, 1.5):
        for p in (0.0, 0.01, 0.1, 1.0):
            e = tl.specific_energy_from_pressure(ratio * rho0, p, params)
            p_back, _ = tl.pressure_sound_speed(ratio * rho0, e, params)
            assert p_back == pytest.approx(p, rel=1e-10, abs=1e-13)
    # compressed material at zero pressure needs e < 0 (exact inversion of the linear branch)
    e = tl.specific_energy_from_pressure(1.2 * rho0, 0.0, params)
    assert e < 0
    assert tl.pressure_sound_speed(1.2 * rho0, e, params)[0] == pytest.approx(0.0, abs=1e-14)


@pytest.mark.parametrize("name", sorted(TILLOTSON_DECKS))
def test_tillotson_finite_at_extremes(name):
    params = tl_params(name)
    rho0 = params[tl.RHO0]
    for rho in (1e-12 * rho0, 1e-4 * rho0, 0.1 * rho0, 10 * rho0):
        for e in (-0.5 * params[tl.E_IV], 0.0, params[tl.E_IV], 100 * params[tl.E_CV]):
            p, c = tl.pressure_sound_speed(rho, e, params)
            assert math.isfinite(p) and math.isfinite(c) and c > 0


def test_tillotson_deck_validation():
    good = dict(TILLOTSON_DECKS["basalt"])
    deck = tl.TillotsonDeck(type="tillotson", **good)
    assert deck.A == pytest.approx(0.267) and deck.E0 == pytest.approx(4.87)   # Mbar, cm^2/us^2
    with pytest.raises(ValidationError, match="E_cv"):
        tl.TillotsonDeck(type="tillotson", **{**good, "E_cv": "4 MJ/kg"})
    with pytest.raises(ValidationError, match="specific energy"):
        tl.TillotsonDeck(type="tillotson", **{**good, "E0": "487 GPa"})
