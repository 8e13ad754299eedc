"""Decks a physicist can write without a calculator (issue 11): one reference temperature per
material, Celsius in a deck, per-depth deposit energies, and deck-reference defaults printed in
the unit their text uses."""
import copy
from pathlib import Path

import pytest
import yaml

from sphinx_py.config import reference
from sphinx_py.config.loader import DeckError, validate
from sphinx_py.config.schema import Deck

pytestmark = pytest.mark.unit
DECKS = Path(__file__).resolve().parents[1] / "decks"


def deck_dict(name):
    return yaml.safe_load((DECKS / name).read_text())


def copper_with(**strength):
    raw = deck_dict("taylor_anvil_copper_rz.yaml")
    raw["materials"]["copper"]["strength"].update(strength)
    return raw


def temperatures(deck):
    material = deck.materials["copper"]
    return (material.thermal.reference_temperature, material.strength.reference_temperature,
            material.strength.room_temperature)


def test_one_reference_temperature_by_default():
    assert temperatures(validate(copper_with())) == (298.0, 298.0, 298.0)


@pytest.mark.parametrize("key", ["reference_temperature", "room_temperature"])
def test_setting_one_reference_temperature_sets_all(key):
    deck = validate(copper_with(**{key: "21 degC"}))
    assert temperatures(deck) == pytest.approx((294.15,) * 3, rel=1e-15)
    assert validate(deck.model_dump(mode="json")) == deck          # the resolved deck reloads


def test_disagreeing_reference_temperatures_are_an_error():
    with pytest.raises(DeckError, match="reference temperatures disagree"):
        validate(copper_with(room_temperature="294 K", reference_temperature="300 K"))


def test_celsius_temperature_in_a_deck():
    deck = validate(copper_with(melt_temperature="1083 °C"))
    assert deck.materials["copper"].strength.melt_temperature == pytest.approx(1356.15)


@pytest.mark.parametrize("energy, ok", [("1e5 J/cm", True), ("1e5 J", True),
                                        ("1e5 J/cm^2", False)])
def test_two_dimensional_deposit_is_per_depth(energy, ok):
    raw = deck_dict("sedov_2d.yaml")
    raw["energy_deposition"][0]["energy"] = energy
    if ok:
        assert validate(copy.deepcopy(raw)).energy_deposition[0].energy == pytest.approx(1.0)
    else:
        with pytest.raises(DeckError, match="energy per area; a 2D planar deposit takes an "
                                            "energy or an energy per length"):
            validate(raw)


def test_three_dimensional_deposit_refuses_energy_per_length():
    raw = deck_dict("sedov_3d.yaml")
    raw["energy_deposition"][0]["energy"] = "1e5 J/cm"
    with pytest.raises(DeckError, match="3D planar deposit takes an energy$"):
        validate(raw)


def test_deck_reference_defaults_in_the_unit_of_the_text():
    text = reference.render()
    rate = next(line for line in text.splitlines() if line.startswith("| `reference_strain_rate`"))
    assert "`1 1/s`" in rate and "1e-06" not in rate
    dt_min = next(line for line in text.splitlines() if line.startswith("| `dt_min`"))
    assert "`1e-12 us`" in dt_min
    assert Deck.model_fields["physics"].default.smoothing.eta == 1.2


@pytest.mark.unit
def test_unquoted_on_off_yes_no_are_words_as_in_yaml_1_2(tmp_path):
    """YAML 1.1 reads off/on/yes/no as booleans; a deck's word-valued keys take them as words
    (`gradient_correction: off` was refused as "False"), and true/false stay booleans."""
    from sphinx_py.config.deck_file import parse
    from sphinx_py.config.loader import load_deck
    assert parse("a: off\nb: on\nc: yes\nd: no\ne: true\nf: False", "text") == \
        {"a": "off", "b": "on", "c": "yes", "d": "no", "e": True, "f": False}
    source = (DECKS / "taylor_anvil_epp_rz.yaml").read_text()
    deck_path = tmp_path / "deck.yaml"
    deck_path.write_text(source.replace("physics:\n", "physics:\n  solid: {gradient_correction: off}\n", 1)
                         .replace("run:\n", "run:\n  progress: off\n", 1))
    deck = load_deck(deck_path)
    assert deck.physics.solid.gradient_correction == "off" and deck.run.progress == "off"
