"""integrator.vacuum_density_ratio (sphinx_py/integrate/timestep.py): a particle below that
fraction of its material's EOS rho0 does not limit the step by its density rate; its Courant and
force limits still apply, and particles of materials without an EOS rho0 (gases) always count."""
import numpy as np
import pytest

from sphinx_py.config.loader import validate
from sphinx_py.integrate.timestep import CRITERIA, time_step_limits, vacuum_densities
from sphinx_py.plan import build_plan

pytestmark = pytest.mark.unit


def deck(**integrator):
    return validate({
        "run": {"end_time": "1 us"}, "domain": {"ndim": 1},
        "materials": {"gas": {"eos": {"type": "ideal_gas", "gamma": 1.4}},
                      "al": {"eos": {"type": "mie_gruneisen", "rho0": "2.7 g/cm^3", "c0": "5.35 km/s",
                                     "s": 1.34, "gamma0": 2.0}}},
        "bodies": [{"name": "g", "material": "gas", "region": {"shape": "line", "lower": "0 cm", "upper": "1 cm"},
                    "lattice": {"spacing": "0.1 cm"}, "density": "1 g/cm^3", "pressure": "1 GPa"},
                   {"name": "a", "material": "al", "region": {"shape": "line", "lower": "2 cm", "upper": "3 cm"},
                    "lattice": {"spacing": "0.1 cm"}, "density": "2.7 g/cm^3", "pressure": "0 GPa"}],
        "integrator": integrator})


def test_near_vacuum_density_rate_does_not_limit_the_step():
    rho_vacuum = vacuum_densities(build_plan(deck()))
    assert list(rho_vacuum) == [-np.inf, pytest.approx(2.7e-4)]      # gas: no rho0, always counts
    assert list(vacuum_densities(build_plan(deck(vacuum_density_ratio=None)))) == [-np.inf] * 2
    n = 3
    h, cs, mu, a = np.full(n, 0.01), np.full(n, 0.5), np.zeros(n), np.zeros((n, 1))
    rho = np.array([2.7, 1e-5, 1e-5])
    mat = np.array([1, 1, 0])
    drho = np.array([0.0, -1e-5 * 1e4, 0.0])                         # a 1e4 /us relative rate
    none = np.full(2, -np.inf)
    dt, row, criterion = time_step_limits(h, cs, mu, a, rho, drho, n, 0.3, 1.0, 2.0, 0.25, mat, none)
    assert row == 1 and CRITERIA[criterion].startswith("density rate")
    dt, row, criterion = time_step_limits(h, cs, mu, a, rho, drho, n, 0.3, 1.0, 2.0, 0.25, mat,
                                          rho_vacuum)
    assert CRITERIA[criterion].startswith("Courant") and dt == pytest.approx(0.3 * 0.01 / (0.5 * 2.2))
    drho[2] = -1e-5 * 1e4                                             # the gas particle counts
    dt, row, criterion = time_step_limits(h, cs, mu, a, rho, drho, n, 0.3, 1.0, 2.0, 0.25, mat,
                                          rho_vacuum)
    assert row == 2 and CRITERIA[criterion].startswith("density rate")
