"""Tabular equation of state: p, c_s and T interpolated on a (density, specific energy) grid read
from a table file (physics/eos/table_file.py: text or HDF5 in a SESAME-301-like layout; made from
any built-in EOS by `sphinx-py tabulate`, from SESAME/ANEOS by the user; docs/tabular_eos.md).

Interpolation: bilinear in (rho, e) on the table's cell,
    f(rho, e) = (1-t)(1-s) f_ij + t(1-s) f_i+1,j + (1-t)s f_i,j+1 + ts f_i+1,j+1,
    t = (rho - rho_i)/(rho_i+1 - rho_i), s = (e - e_j)/(e_j+1 - e_j),
for p, c_s and T alike.  Why bilinear: it is a convex combination of the four corner values, so
the interpolated sound speed is positive wherever the table's is (the reader refuses c_s <= 0),
and it is monotone along each axis wherever the table is (no overshoot: a pressure that rises
with e at fixed rho in the table rises in the interpolant, which the p -> e inversion below
relies on).  It is second order, |error| <= (drho^2 |p_rhorho| + de^2 |p_ee|)/8, for any
table of a C1 EOS with bounded second derivatives (tests/test_tabular_eos.py measures the order
on tabulated Tillotson and Mie-Grüneisen).  Higher-order (bicubic) schemes overshoot at the
phase kinks and can make c^2 < 0; the cost of second order is a finer table.

Outside the table: rho and e are clamped to the table's range (the value at the nearest edge).
The generator's default range covers 1e-3 to 5 rho0 and -10 to 1000 MJ/kg (70 km/s impacts
reach a few hundred MJ/kg); a run that leaves the table reads constant p and c_s there.

Tension hook: as for the other solid EOS, `evaluate` writes the raw pressure and `p_min` is kept at
P_MIN for the fracture model's `tensile_limited`.

params layout (code units): [RHO0, P_MIN, NR, NE, HAS_T, then the NR densities, the NE energies,
and the NR*NE pressures, sound speeds, temperatures (density fastest)].
"""
from __future__ import annotations

from pathlib import Path
from typing import Literal, Optional

import numba as nb
import numpy as np
from pydantic import BaseModel, ConfigDict, Field, model_validator

from ...config.quantity import Density, Pressure
from . import table_file
from .energy_inversion import energy_by_bisection
from .mie_gruneisen import tensile_limited  # noqa: F401  (the same hook for every solid EOS)

NAME = "tabular"

RHO0, P_MIN, NR, NE, HAS_T = range(5)
HEADER = 5

_CACHE: dict = {}


def load_table(path: str) -> table_file.Table:
    """The table at `path`, read once per process (keyed by path, size and mtime)."""
    p = Path(path)
    stat = p.stat() if p.is_file() else None
    key = (str(p.resolve()), stat.st_size, stat.st_mtime_ns) if stat else None
    if key is None or key not in _CACHE:
        table = table_file.read(p)
        if key is None:
            return table
        _CACHE.clear()          # one table per material at most; keep memory bounded
        _CACHE[key] = table
    return _CACHE[key]


class TabularDeck(BaseModel):
    model_config = ConfigDict(extra="forbid")
    type: Literal["tabular"]
    file: str = Field(description="table file (.txt/.tab text or .h5 HDF5, docs/tabular_eos.md); "
                      "a relative path is taken from the working directory")
    rho0: Optional[Density] = Field(
        None, gt=0, description="reference density; default: the table's rho0 (none for a gas table)")
    p_min: Optional[Pressure] = Field(
        None, le=0, description="most negative pressure the material holds (minus the spall strength); "
        "stored for the fracture model, never applied by the EOS itself; default: no limit")

    @model_validator(mode="after")
    def _read_table(self):
        try:
            table = load_table(self.file)
        except (table_file.TableError, OSError) as err:
            raise ValueError(str(err)) from None
        # the resolved deck (echoed into the run directory) names the file a restart will read
        self.file = str(Path(self.file).resolve())
        if self.rho0 is None and table.rho0 > 0:
            self.rho0 = table.rho0      # g/cm^3 is the code density unit
        return self


DECK_MODEL = TabularDeck


def parameters(deck: TabularDeck) -> np.ndarray:
    table = load_table(deck.file)
    nr, ne = len(table.density), len(table.energy)
    params = np.empty(HEADER + nr + ne + 3 * nr * ne)
    params[RHO0] = deck.rho0 if deck.rho0 is not None else 0.0
    params[P_MIN] = -np.inf if deck.p_min is None else deck.p_min
    params[NR], params[NE] = nr, ne
    params[HAS_T] = 1.0 if table.temperature is not None else 0.0
    k = HEADER
    params[k:k + nr] = table.density
    k += nr
    params[k:k + ne] = table.energy * table_file.ENERGY_TO_CODE
    k += ne
    size = nr * ne
    params[k:k + size] = table.pressure.ravel() * table_file.PRESSURE_TO_CODE
    params[k + size:k + 2 * size] = table.sound_speed.ravel() * table_file.SPEED_TO_CODE
    params[k + 2 * size:k + 3 * size] = (table.temperature.ravel() if table.temperature is not None
                                         else np.nan)
    return params


@nb.njit(cache=True)
def _cell(axis_start, n, x, params):
    """(index i, fraction t) with x clamped into the axis params[axis_start: axis_start + n]."""
    lo = params[axis_start]
    hi = params[axis_start + n - 1]
    if not x > lo:          # also a NaN: the state guard reports it, the EOS stays finite
        return 0, 0.0
    if x >= hi:
        return n - 2, 1.0
    a, b = 0, n - 1          # bisection: params[a] <= x < params[b]
    while b - a > 1:
        m = (a + b) // 2
        if params[axis_start + m] <= x:
            a = m
        else:
            b = m
    x0 = params[axis_start + a]
    return a, (x - x0) / (params[axis_start + a + 1] - x0)


@nb.njit(cache=True)
def _bilinear(start, nr, i, j, t, s, params):
    k = start + j * nr + i
    return ((1.0 - s) * ((1.0 - t) * params[k] + t * params[k + 1])
            + s * ((1.0 - t) * params[k + nr] + t * params[k + nr + 1]))


@nb.njit(cache=True)
def _locate(rho, e, params):
    nr = int(params[NR])
    ne = int(params[NE])
    i, t = _cell(HEADER, nr, rho, params)
    j, s = _cell(HEADER + nr, ne, e, params)
    return nr, ne, i, j, t, s


@nb.njit(cache=True)
def pressure_sound_speed(rho, e, params):
    """(p, c) at density rho and specific internal energy e, bilinear in the table's cell."""
    nr, ne, i, j, t, s = _locate(rho, e, params)
    start = HEADER + nr + ne
    size = nr * ne
    return (_bilinear(start, nr, i, j, t, s, params),
            _bilinear(start + size, nr, i, j, t, s, params))


@nb.njit(cache=True)
def temperature(rho, e, params):
    """T (K) at (rho, e), bilinear; NaN when the table has no temperature."""
    nr, ne, i, j, t, s = _locate(rho, e, params)
    if params[HAS_T] == 0.0:
        return np.nan
    return _bilinear(HEADER + nr + ne + 2 * nr * ne, nr, i, j, t, s, params)


@nb.njit(cache=True)
def evaluate(rho, u, params, index, p_out, cs_out):
    for k in range(index.size):
        i = index[k]
        p, c = pressure_sound_speed(rho[i], u[i], params)
        p_out[i] = p
        cs_out[i] = c


@nb.njit(cache=True)
def evaluate_temperature(rho, u, params, index, t_out):
    for k in range(index.size):
        i = index[k]
        t_out[i] = temperature(rho[i], u[i], params)


def specific_energy_from_pressure(rho: float, p: float, params: np.ndarray) -> float:
    """The e with p(rho, e) = p by bisection over the table's energy range (the interpolant
    is monotone in e wherever the table is); a pressure outside the range of p(rho, e) at this
    density is an error naming both."""
    nr, ne = int(params[NR]), int(params[NE])
    lo = params[HEADER + nr]
    hi = params[HEADER + nr + ne - 1]
    p_lo = pressure_sound_speed(float(rho), lo, params)[0]
    p_hi = pressure_sound_speed(float(rho), hi, params)[0]
    if not p_lo <= p <= p_hi:
        raise ValueError(f"tabular EOS: the pressure {p / table_file.PRESSURE_TO_CODE:g} GPa is "
                         f"outside the table's range {p_lo / table_file.PRESSURE_TO_CODE:g} to "
                         f"{p_hi / table_file.PRESSURE_TO_CODE:g} GPa at rho = {rho:g} g/cm^3")
    return energy_by_bisection(lambda e: pressure_sound_speed(float(rho), e, params)[0], p, lo, hi)
