"""The Mie-Grüneisen expanded branch between condensed and vapour (physics/eos/mie_gruneisen.py,
`_expanded_pressure`): below the incipient vaporisation energy E_iv an expanded state keeps the
linear form and its cohesion (a molten bumper particle at 0.8 MJ/kg is in tension, not a gas);
above E_cv it is the faded, gas-like MG-2; between them p is linear in e (Tillotson 1962; Melosh
1989 app. II).  E_iv and E_cv come from the material's thermal boiling plateau
(physics/thermal.py) unless the deck sets them."""

import math

import numpy as np
import pytest
from pydantic import ValidationError

from sphinx_py.config.schema import MaterialDeck
from sphinx_py.materials.library import material
from sphinx_py.physics import thermal
from sphinx_py.physics.eos import mie_gruneisen as mg
from sphinx_py.physics.materials import eos_parameters

pytestmark = pytest.mark.unit

MJ_PER_KG = 0.01                      # code units: 1 cm^2/us^2 = 100 MJ/kg


def library_material(name, **eos):
    entry = material(name)
    return MaterialDeck.model_validate({"eos": {**entry["eos"], **eos}, "thermal": entry["thermal"]})


def gated(e_iv=2.6 * MJ_PER_KG, e_cv=13.5 * MJ_PER_KG, **expansion):
    deck = mg.MieGruneisenDeck(type="mie_gruneisen", rho0="2.703 g/cm^3", c0="5.24 km/s", s=1.40,
                               gamma0=1.97, expansion={"incipient_vaporisation": f"{e_iv * 100} MJ/kg",
                                                       "complete_vaporisation": f"{e_cv * 100} MJ/kg",
                                                       **expansion})
    return mg.parameters(deck)


def branches(params):
    """(linear form, ungated MG-2) parameter sets with the same constants."""
    linear = params.copy()
    linear[mg.ALPHA] = linear[mg.BETA] = 0.0
    vapour = params.copy()
    vapour[mg.E_IV] = vapour[mg.E_CV] = -np.inf
    return linear, vapour


def test_the_plateau_comes_from_the_thermal_section():
    mat = library_material("al_6061_t6")
    params = eos_parameters(mat)
    plateau = thermal.parameters(mat.thermal)
    assert params[mg.E_IV] == plateau[thermal.E_VAP_START]
    assert params[mg.E_CV] == plateau[thermal.E_VAP_END]
    # 2.6 and 13.5 MJ/kg: close to Tillotson's E_iv = 3.0, E_cv = 13.9 MJ/kg for aluminium
    # (Melosh 1989, table AII.3), though computed from c_p, T_vap and the latent heats alone.
    assert 2.0 < params[mg.E_IV] / MJ_PER_KG < 3.5 and 12.0 < params[mg.E_CV] / MJ_PER_KG < 15.0
    bare = mg.parameters(mat.eos)                 # the EOS alone knows no plateau: all vapour
    assert bare[mg.E_IV] == -np.inf


def test_deck_values_win_over_the_thermal_plateau():
    mat = library_material("al_6061_t6", expansion={"incipient_vaporisation": "3.0 MJ/kg",
                                                    "complete_vaporisation": "13.9 MJ/kg"})
    params = eos_parameters(mat)
    assert params[mg.E_IV] == pytest.approx(3.0 * MJ_PER_KG)
    assert params[mg.E_CV] == pytest.approx(13.9 * MJ_PER_KG)


def test_condensed_and_vapour_states_are_their_branches_bit_for_bit():
    params = gated()
    linear, vapour = branches(params)
    rho0 = params[mg.RHO0]
    for ratio in (0.999, 0.9, 0.5, 0.05, 1e-6):
        rho = ratio * rho0
        for e in (-0.01, 0.0, 0.008, params[mg.E_IV]):
            assert mg.pressure_sound_speed(rho, e, params) == mg.pressure_sound_speed(rho, e, linear)
        for e in (params[mg.E_CV], 0.5, 1.61, 1e3):
            assert mg.pressure_sound_speed(rho, e, params) == mg.pressure_sound_speed(rho, e, vapour)


def test_pressure_is_continuous_in_energy_and_linear_between():
    params = gated()
    e_iv, e_cv = params[mg.E_IV], params[mg.E_CV]
    linear, vapour = branches(params)
    for ratio in (0.95, 0.5, 0.1, 1e-3):
        rho = ratio * params[mg.RHO0]
        for edge in (e_iv, e_cv):
            below = mg.pressure_sound_speed(rho, edge * (1 - 1e-12), params)[0]
            above = mg.pressure_sound_speed(rho, edge * (1 + 1e-12), params)[0]
            assert above == pytest.approx(below, rel=1e-9, abs=1e-12)
        e = 0.25 * e_iv + 0.75 * e_cv
        p = mg.pressure_sound_speed(rho, e, params)[0]
        p_c = mg.pressure_sound_speed(rho, e, linear)[0]
        p_v = mg.pressure_sound_speed(rho, e, vapour)[0]
        assert p == pytest.approx(0.25 * p_c + 0.75 * p_v, rel=1e-12, abs=1e-15)


def test_sound_speed_in_the_hybrid_region_is_the_isentropes_slope():
    """c^2 = dp/drho|e + p/rho^2 dp/de|rho, checked against finite differences of p."""
    params = gated()
    rho = 0.6 * params[mg.RHO0]
    e = 0.5 * (params[mg.E_IV] + params[mg.E_CV])
    p, c = mg.pressure_sound_speed(rho, e, params)
    d_rho, d_e = 1e-7 * rho, 1e-7 * e
    dp_drho = (mg.pressure_sound_speed(rho + d_rho, e, params)[0]
               - mg.pressure_sound_speed(rho - d_rho, e, params)[0]) / (2 * d_rho)
    dp_de = (mg.pressure_sound_speed(rho, e + d_e, params)[0]
             - mg.pressure_sound_speed(rho, e - d_e, params)[0]) / (2 * d_e)
    c2 = dp_drho + p / rho ** 2 * dp_de
    assert c2 > 0
    assert c == pytest.approx(math.sqrt(c2), rel=1e-5)


def test_molten_bumper_particle_is_cohesive_and_the_ws12_vapour_a_gas():
    """The two states that decided the branch (docs/impacts.md): a bumper particle molten at
    0.8 MJ/kg and expanded to 0.5 rho0 is condensed (in tension, held by the spall model), where
    the ungated fade made it a gas at +0.3 GPa; the WS-12 hull-face vapour at 0.029 g/cm^3 and
    161 MJ/kg stays a gas of a few GPa (the linear form gave 782 GPa)."""
    params = eos_parameters(library_material("al_6061_t6"))
    _, vapour = branches(params)
    rho0 = params[mg.RHO0]
    assert mg.pressure_sound_speed(0.5 * rho0, 0.8 * MJ_PER_KG, params)[0] < 0.0
    assert mg.pressure_sound_speed(0.5 * rho0, 0.8 * MJ_PER_KG, vapour)[0] > 0.0
    p_gpa = 100.0 * mg.pressure_sound_speed(0.029, 161 * MJ_PER_KG, params)[0]
    assert 1.0 < p_gpa < 5.0


def test_energy_from_pressure_inverts_every_branch():
    params = gated()
    rho0 = params[mg.RHO0]
    for ratio in (0.9, 0.5, 0.1):
        rho = ratio * rho0
        for e in (0.0, 0.008, 0.05, 0.1, 0.2, 1.0):
            p = mg.pressure_sound_speed(rho, e, params)[0]
            found = mg.specific_energy_from_pressure(rho, p, params)
            # p is quadratic in e across the hybrid region, so the energy may be another root
            assert mg.pressure_sound_speed(rho, found, params)[0] == pytest.approx(p, rel=1e-9,
                                                                                   abs=1e-12)
            if e <= params[mg.E_IV] or e >= params[mg.E_CV]:
                assert found == pytest.approx(e, rel=1e-9, abs=1e-12)


def test_never_nan_across_the_plateau():
    params = gated()
    rho0 = params[mg.RHO0]
    for rho in np.concatenate([[1e-300, 1e-12 * rho0], rho0 * np.geomspace(1e-9, 0.999, 60)]):
        for e in (-1.0, 0.0, 0.02, 0.05, 0.13, 0.14, 1.0, 1e6):
            p, c = mg.pressure_sound_speed(rho, e, params)
            assert math.isfinite(p) and not math.isnan(c) and c >= params[mg.CS_MIN], (rho, e)


def test_plateau_deck_errors():
    with pytest.raises(ValidationError, match="or neither"):
        mg.MieGruneisenDeck(type="mie_gruneisen", rho0="2.7 g/cm^3", c0="5.2 km/s", s=1.4, gamma0=2.0,
                            expansion={"incipient_vaporisation": "3 MJ/kg"})
    with pytest.raises(ValidationError, match="must be above"):
        gated(e_iv=0.14, e_cv=0.03)
