#!/usr/bin/python3
"""Generate the reference data of the form euler:unreal (Unreal Engine's FRotator).

Run from the repo root:  /usr/bin/python3 tests/data/gen_unreal.py
Writes unreal.txt next to this script. Each case is a FRotator's roll, pitch and yaw (degrees)
and the quaternion of Epic's FRotator::Quaternion() (Engine/Source/Runtime/Core/Private/Math/
UnrealMath.cpp; shared/REFERENCES.md, "Third release"), with s and c the sines and cosines of
half the angles:

    X =  cr sp sy - sr cp cy
    Y = -cr sp cy - sr cp sy
    Z =  cr cp sy - sr sp cy
    W =  cr cp cy + sr sp sy

The formula is evaluated in 50-digit decimal arithmetic (sin and cos by their Taylor series,
pi to 60 digits) from the double angles as written, and rounded once to doubles: each
component is the correctly rounded value of Epic's formula. Two cross-checks, asserted here:
the same formula in doubles (as the engine's C++ computes it) agrees to 1e-15 (6.1e-16 at
worst, where pi/360 times an angle up to 720 degrees rounds), and scipy's
Rotation.from_euler("ZYX", [yaw, -pitch, -roll], degrees=True), the identity shared/CLI.md
states, to 1e-15 (up to the quaternion's sign). Fixed seeds make the output the same bytes for
the same Python (and numpy) versions. See README.md in this folder.
"""

import math
import os
import platform
import sys
from decimal import Decimal, getcontext

import numpy as np
import scipy
from scipy.spatial.transform import Rotation

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from gen_reference import line  # noqa: E402  (the shared number format)

SCRIPT = "tests/data/gen_unreal.py"

getcontext().prec = 50
PI = Decimal("3.141592653589793238462643383279502884197169399375105820974944592307816406286")


def sin_cos(x):
    """sin and cos of a Decimal x (|x| <= 4) by their Taylor series, to the context's precision."""
    eps = Decimal(10) ** -(getcontext().prec + 2)
    s, c = Decimal(0), Decimal(0)
    term = Decimal(1)  # x^n / n!
    n = 0
    while True:
        if n % 4 == 0:
            c += term
        elif n % 4 == 1:
            s += term
        elif n % 4 == 2:
            c -= term
        else:
            s -= term
        n += 1
        term = term * x / n
        if abs(term) < eps and n > 4:
            return s, c


def half(deg):
    """sin and cos of half an angle given in degrees (a double, taken exactly), in Decimal.

    The angle is first reduced by whole turns (exactly, in Decimal) so the series converges fast;
    half of a whole turn is a half turn, which flips both signs.
    """
    d = Decimal(deg)  # exact: every double is a finite decimal
    turns = (d / 360).to_integral_value()
    r = d - 360 * turns
    s, c = sin_cos(r * PI / 360)
    if int(turns) % 2:
        s, c = -s, -c
    return s, c


def epic_exact(roll, pitch, yaw):
    """FRotator(pitch, yaw, roll).Quaternion() in 50 digits, rounded to doubles: (x, y, z, w)."""
    sr, cr = half(roll)
    sp, cp = half(pitch)
    sy, cy = half(yaw)
    x = cr * sp * sy - sr * cp * cy
    y = -cr * sp * cy - sr * cp * sy
    z = cr * cp * sy - sr * sp * cy
    w = cr * cp * cy + sr * sp * sy
    return [float(v) for v in (x, y, z, w)]


def epic_double(roll, pitch, yaw):
    """The same formula in doubles, as the engine's C++ evaluates it."""
    k = math.pi / 360  # DEG_TO_RAD * DIVIDE_BY_2
    sp, cp = math.sin(pitch * k), math.cos(pitch * k)
    sy, cy = math.sin(yaw * k), math.cos(yaw * k)
    sr, cr = math.sin(roll * k), math.cos(roll * k)
    return [cr * sp * sy - sr * cp * cy, -cr * sp * cy - sr * cp * sy, cr * cp * sy - sr * sp * cy,
            cr * cp * cy + sr * sp * sy]


def sign_distance(a, b):
    """max |a - b| componentwise, for the nearer of b and -b."""
    return min(max(abs(u - v) for u, v in zip(a, b)), max(abs(u + v) for u, v in zip(a, b)))


def cases(rng):
    """(label, roll, pitch, yaw) in degrees."""
    out = []
    # Random FRotators in the output ranges (pitch in (-90, 90), roll and yaw in (-180, 180]),
    # which convert back to themselves.
    for _ in range(200):
        out.append(("random", rng.uniform(-180, 180), rng.uniform(-90, 90), rng.uniform(-180, 180)))
    # Random angles anywhere: beyond the ranges, several turns.
    for _ in range(60):
        out.append(("wide", rng.uniform(-720, 720), rng.uniform(-720, 720), rng.uniform(-720, 720)))
    # Gimbal lock: pitch at +-90 exactly and +-90 -+ tiny offsets (inside the range).
    for p in (90.0, -90.0):
        for offset, kind in ((0.0, "lock"), (1e-12, "near1e-12"), (1e-9, "near1e-9"), (1e-6, "near1e-6"),
                             (1e-3, "near1e-3")):
            pitch = p - math.copysign(offset, p)
            for _ in range(8):
                out.append((kind, rng.uniform(-180, 180), pitch, rng.uniform(-180, 180)))
            # Past +-90 too (out of range on input: another set of angles comes back).
            if offset:
                out.append(("past" + kind[4:], rng.uniform(-180, 180), p + math.copysign(offset, p),
                            rng.uniform(-180, 180)))
    # Every triple of the grid {-180, -90, 0, 90, 180}: half turns, zeros, quarter turns.
    grid = (-180.0, -90.0, 0.0, 90.0, 180.0)
    for r in grid:
        for p in grid:
            for y in grid:
                out.append(("grid", r, p, y))
    # One angle alone, the others zero (nose up, turn right, roll right: each sign checked).
    for a in (30.0, -30.0, 179.999999, -179.999999, 1e-10, -1e-10):
        out.append(("single", a, 0.0, 0.0))
        out.append(("single", 0.0, a if abs(a) < 90 else 0.0, 0.0))
        out.append(("single", 0.0, 0.0, a))
    # Angles at +-180 with others random.
    for _ in range(6):
        out.append(("half_turn", 180.0, rng.uniform(-90, 90), rng.uniform(-180, 180)))
        out.append(("half_turn", -180.0, rng.uniform(-90, 90), rng.uniform(-180, 180)))
        out.append(("half_turn", rng.uniform(-180, 180), rng.uniform(-90, 90), 180.0))
        out.append(("half_turn", rng.uniform(-180, 180), rng.uniform(-90, 90), -180.0))
    return out


def main():
    rng = np.random.default_rng(20260505)
    out = ["# rotconv reference data: unreal.txt",
           "# generated by %s with python %s (decimal, 50 digits); cross-checked against scipy %s, numpy %s"
           % (SCRIPT, platform.python_version(), scipy.__version__, np.__version__),
           "# Epic's FRotator::Quaternion() of (roll, pitch, yaw) in degrees, each component correctly",
           "# rounded, scalar first and canonical (w >= 0; w = 0: the first non-zero of x, y, z positive)",
           "# columns: label roll pitch yaw qw qx qy qz"]
    worst_double = worst_scipy = 0.0
    for label, r, p, y in cases(rng):
        r, p, y = float(r) + 0.0, float(p) + 0.0, float(y) + 0.0
        x, qy, z, w = epic_exact(r, p, y)
        worst_double = max(worst_double, sign_distance([x, qy, z, w], epic_double(r, p, y)))
        sx, sy, sz, sw = Rotation.from_euler("ZYX", [y, -p, -r], degrees=True).as_quat()
        worst_scipy = max(worst_scipy, sign_distance([x, qy, z, w], [sx, sy, sz, sw]))
        q = [w, x, qy, z]
        first = next((v for v in q if v != 0.0), 0.0)
        if first < 0:
            q = [-v for v in q]
        out.append(line(label, r, p, y, *[v + 0.0 for v in q]))
    assert worst_double <= 1e-15, worst_double
    assert worst_scipy <= 1e-15, worst_scipy
    path = os.path.join(HERE, "unreal.txt")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")
    print("%s: %d lines (double formula within %.2g, scipy within %.2g)"
          % (path, len(out), worst_double, worst_scipy))


if __name__ == "__main__":
    main()
