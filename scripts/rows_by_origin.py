"""Axial velocity of a plate's particles by the row they started in (docs/impacts.md, "The WS-12
front"): the rows nearest the plate's rear face, off the axis (0.2 < r < 0.6 cm: mean) and on it
(r < 0.03 cm: max), in the last snapshot of a 2D run with the impact along +y.  The rows come
from the ids and positions of snap_0000, so a particle's origin is known wherever it has flown.

    python scripts/rows_by_origin.py RUN_DIR [--body-rear-cm 0.127] [--rows 5]
"""
import argparse
from pathlib import Path

import h5py
import numpy as np

KM_S = 10.0   # 1 cm/us


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run", type=Path)
    ap.add_argument("--body-rear-cm", type=float, default=0.127, help="rear face of the plate (WS-12's shield)")
    ap.add_argument("--rows", type=int, default=5)
    args = ap.parse_args()
    snaps = sorted((args.run / "snapshots").glob("snap_*.h5"))
    with h5py.File(snaps[0], "r") as f:
        id0, x0 = np.asarray(f["particles/id"]), np.asarray(f["particles/x"])
        v0 = np.asarray(f["particles/v"])[:, 1]
    with h5py.File(snaps[-1], "r") as f:
        ids, v, u = (np.asarray(f[f"particles/{k}"]) for k in ("id", "v", "u"))
        time = float(f.attrs["time"])
    start = np.argsort(id0)[np.searchsorted(id0, ids, sorter=np.argsort(id0))]
    z0, r0 = x0[start, 1], np.abs(x0[start, 0])
    plate = (v0[start] == 0.0) & (z0 < args.body_rear_cm)     # the resting plate, not the hull
    print(f"t = {time:.3f} us; rows from the rear face: v_z off the axis (mean) / on it (max) [km/s], "
          "e off the axis [MJ/kg]")
    for row in np.unique(np.round(z0[plate], 6))[::-1][:args.rows]:
        mine = plate & (np.abs(z0 - row) < 1e-5)
        off, on = mine & (r0 > 0.2) & (r0 < 0.6), mine & (r0 < 0.03)
        print(f"  z0 = {row:.5f} cm: {KM_S * v[off, 1].mean():.3f} / {KM_S * v[on, 1].max():.3f}, "
              f"e {100 * u[off].mean():.2f}")


if __name__ == "__main__":
    main()
