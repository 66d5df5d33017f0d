#!/usr/bin/python3
"""Generate the reference rates of the cubic spline from scipy's RotationSpline.

Run from the repo root:  /usr/bin/python3 tests/data/gen_rates.py
Writes rates_spline.txt next to this script (fixed seeds: the same bytes again with the same
scipy and numpy). The layout and helpers are gen_reference.py's (see README.md here).
"""

import numpy as np
from scipy.spatial.transform import Rotation, RotationSpline

import gen_reference as ref

ref.SCRIPT = "tests/data/gen_rates.py"


def gen_rates_spline():
    rng = np.random.default_rng(1015)
    out = []
    # (keys, smallest and largest step in radians, smallest and largest time step): uneven
    # spacing throughout, from gentle motion to steps of 2 rad and time steps 40 times apart.
    for n, a0, a1, h0, h1 in [(2, 0.5, 1.5, 0.3, 1.0), (4, 0.05, 0.3, 0.05, 2.0), (7, 0.3, 1.5, 0.1, 2.0),
                              (10, 0.5, 2.0, 0.05, 2.0), (12, 0.01, 0.1, 0.02, 0.8)]:
        keys = ref.random_walk_keys(rng, n, a0, a1)
        for j in range(2, n, 3):  # a few keys in the opposite hemisphere
            keys[j] = -keys[j]
        keys = [np.asarray(q) / np.linalg.norm(q) for q in keys]
        t0 = float(rng.uniform(-1.0, 1.0))
        times = list(t0 + np.concatenate([[0.0], np.cumsum(rng.uniform(h0, h1, size=n - 1))]))
        spline = RotationSpline(times, Rotation.from_quat(keys))
        out += ref.key_lines(times, keys)
        queries = ref.query_times(rng, times, 60)
        rots = spline(queries)
        rates = spline(queries, 1)
        accs = spline(queries, 2)
        out.append("queries %d" % len(queries))
        for t, rot, w, a in zip(queries, rots, rates, accs):
            out.append(ref.line(t, *ref.quat_of(rot), *w, *a))
    return ref.write(
        "rates_spline.txt",
        "'keys N', N lines 't qw qx qy qz', 'queries M', M lines "
        "'t qw qx qy qz Wx Wy Wz dWx dWy dWz'",
        ["5 key sets (2 to 12 keys, steps 0.01 to 2 rad, time steps 0.02 to 2, uneven) for",
         "scipy.spatial.transform.RotationSpline(times, rotations). Keys written as given",
         "(NOT canonical). Query lines: rotation (canonical), spline(t, 1) and spline(t, 2):",
         "the body angular rate W (R^T dR/dt = [W]x) and its derivative, in radians per time",
         "unit (squared), at every key time and at random times."],
        out)


if __name__ == "__main__":
    name, lines, size = gen_rates_spline()
    print("wrote %s: %d lines, %d bytes" % (name, lines, size))
