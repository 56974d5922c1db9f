#!/usr/bin/python3
"""Health of a 2D dam-break run at every written time: all values finite, no
fluid particle beyond a wall face (x in [0, L], y >= 0 for the tank of
etc/caseDicts/damBreak2D), fluid densities within 10% of rho0."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checkVTK import read_field  # noqa: E402

L, RHO0 = 0.4572, 1000.0


def main(case):
    times = sorted((d for d in os.listdir(case) if os.path.isdir(os.path.join(case, d, "particles"))), key=float)
    worst = 0.0
    for t in times:
        p = os.path.join(case, t, "particles")
        x, u, rho = (read_field(os.path.join(p, f)) for f in ("positions", "U", "rho"))
        fluid = read_field(os.path.join(p, "type"))[:, 0] == 0
        assert np.isfinite(x).all() and np.isfinite(u).all() and np.isfinite(rho).all(), f"{t}: non-finite values"
        xf = x[fluid]
        assert (xf[:, 0] >= 0).all() and (xf[:, 0] <= L).all() and (xf[:, 1] >= 0).all(), \
            f"{t}: a fluid particle crossed a wall face: x in [{xf[:, 0].min()}, {xf[:, 0].max()}], y min {xf[:, 1].min()}"
        dev = np.abs(rho[fluid, 0] / RHO0 - 1).max()
        assert dev <= 0.10, f"{t}: fluid density {dev:.3f} from rho0"
        worst = max(worst, dev)
    print(f"{len(times)} times: finite, inside the tank, max |rho/rho0 - 1| = {worst:.4f}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
