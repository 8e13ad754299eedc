"""sphinx_py/warmup.py reaches every registered model and compiled variant: its scene list is
read from the registries, and every scene's deck must validate (a scene that does not would be
skipped when warming, and its variant compiled later on all ranks at once)."""
import os
import subprocess
import sys
from pathlib import Path

import pytest

from sphinx_py.physics.eos.registry import EOS_MODULES
from sphinx_py.physics.fracture.registry import FRACTURE_MODULES
from sphinx_py.physics.kernels.registry import KERNELS
from sphinx_py.physics.solid.deck import SolidDeck
from sphinx_py.physics.strength.registry import STRENGTH_MODULES

REPO = Path(__file__).resolve().parents[1]


def warmup(option):
    done = subprocess.run([sys.executable, "-m", "sphinx_py.warmup", option], cwd=REPO,
                          env=dict(os.environ), capture_output=True, text=True, timeout=600)
    return done.returncode, done.stdout, done.stderr


@pytest.mark.unit
def test_every_registered_model_and_solid_variant_has_a_scene():
    code, out, err = warmup("--list")
    assert code == 0, err
    labels = out.splitlines()
    for name in KERNELS:
        assert any(label.startswith("gas") and name in label for label in labels), name
    for name in EOS_MODULES:
        assert name == "ideal_gas" or any(label.startswith(f"eos {name}") for label in labels)
    for name in STRENGTH_MODULES:
        assert any(label.startswith(f"strength {name}") for label in labels), name
    for name in FRACTURE_MODULES:
        assert any(label.startswith(f"fracture {name}") for label in labels), name
    corrections = SolidDeck.model_fields["gradient_correction"].annotation.__args__
    solid = [label for label in labels if label.startswith("solid ")]
    # the compiled variants of physics/solid/forces.py: 1D, 2D, r-z, 3D x gradient correction
    # x artificial stress, XSPH, and pair_heating by_mass in the WS decks' variant
    assert len(solid) == 4 * len(corrections) * 2 + 2
    assert any("by_mass" in label for label in solid)
    for shape in ("1d planar", "2d planar", "2d axisymmetric", "3d planar"):
        for correction in corrections:
            for art in ("", " art"):
                assert any(label.startswith(f"solid {shape} {correction} ")
                           and (" art " in label) == bool(art) for label in labels)
    # both run-time stress forms and viscosity switches are reached
    for value in ("density_product", "seed", "switch none", "switch morris_monaghan"):
        assert any(value in label for label in solid), value


@pytest.mark.unit
def test_every_warmup_scene_validates():
    code, out, err = warmup("--check")
    assert code == 0, out + err
