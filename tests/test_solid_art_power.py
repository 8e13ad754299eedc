"""The artificial stress's f^n in the solid force pass (physics/solid/forces._power): two
squarings for the usual n = 4, pow otherwise (issue 17: the pow call was a quarter of the pass).
Reference: Python's own ** on the same numbers."""
import numpy as np

from sphinx_py.physics.solid.forces import _power


def test_power_is_f_to_the_n():
    rng = np.random.default_rng(7)
    for f in np.concatenate([rng.uniform(0.0, 2.0, 200), [0.0, 1.0, 1e-80, 3.7e5]]):
        got = _power(f, 4.0)
        assert abs(got - f ** 4) <= 4e-16 * f ** 4          # squarings: round-off of pow's
        assert _power(f, 2.5) == f ** 2.5                    # any other n: pow itself
        assert _power(f, 3.0) == f ** 3.0
