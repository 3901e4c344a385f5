"""PNPOLY vectorized with NumPy, the usual array idiom, in the adapter's batch
form: every case of a batch in one call.
    polyaudit audit --plugin-exec "python3 examples/python/pnpoly_numpy.py" """
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bindings", "python"))
from polyaudit_adapter import plugin, run  # noqa: E402


@plugin(kind="point-in-polygon", name="numpy-pnpoly", policy="any", batch=True)
def pnpoly(polygons, points):  # (N, n, 2), (N, 2)
    xi, yi = polygons[:, :, 0], polygons[:, :, 1]
    xj, yj = np.roll(xi, 1, axis=1), np.roll(yi, 1, axis=1)
    x, y = points[:, :1], points[:, 1:]
    with np.errstate(all="ignore"):  # overflow to inf, 0 / 0: as PNPOLY in C
        crosses = ((yi > y) != (yj > y)) & (x < (xj - xi) * (y - yi) / (yj - yi) + xi)
    return np.count_nonzero(crosses, axis=1) % 2


run()
