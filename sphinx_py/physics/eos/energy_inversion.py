"""The specific energy at which an EOS gives a pressure, where p is not linear in e (Tillotson's
hybrid region, the Mie-Grüneisen condensed-to-vapour blend): bisection on a bracket.  Used only to
set initial states from a deck's pressure, so plain Python over the EOS's Numba functions."""


def energy_by_bisection(pressure_at, p, lo, hi, iterations=200):
    """The e in [lo, hi] with pressure_at(e) = p, for pressure_at(lo) < p <= pressure_at(hi);
    where p(e) is not monotonic in the bracket, one root of it."""
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        if pressure_at(mid) < p:
            lo = mid
        else:
            hi = mid
        if hi - lo <= 1e-15 * max(abs(hi), 1e-30):
            break
    return 0.5 * (lo + hi)
