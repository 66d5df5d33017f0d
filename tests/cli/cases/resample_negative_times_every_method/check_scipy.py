#!/usr/bin/python3
# Checks this case's expected output (stdout) against scipy 1.10 (scipy.spatial.transform Slerp
# and RotationSpline, scipy.interpolate CubicSpline) and numpy, for keys at negative times:
#   slerp            Slerp(times, keys)
#   cubic            RotationSpline(times, keys), and its body rates RotationSpline(t, 1)
#   nlerp            normalise((1 - u) q_i + u q_i+1), q_i+1's sign chosen against q_i (numpy)
#   channels:linear  numpy.interp of each of yaw, pitch, roll, then Rotation.from_euler('ZYX')
#   channels:cubic   CubicSpline(times, angles, bc_type='natural'), then from_euler('ZYX')
#   squad, bezier, cubic:symmetric (no outside reference): the same keys shifted by +2 s (times 0,
#                    1, 3, 5) sampled at the shifted times give the same rotations: only the
#                    first key's time moves. Their positive-time curves are the resample_uniform_*
#                    cases'.
# Usage, from the repo root: /usr/bin/python3 tests/cli/cases/resample_negative_times_every_method/check_scipy.py build
import os
import subprocess
import sys

import numpy as np
from scipy.interpolate import CubicSpline
from scipy.spatial.transform import Rotation, RotationSpline, Slerp

here = os.path.dirname(os.path.abspath(__file__))
rotconv = os.path.join(os.path.abspath(sys.argv[1]), "rotconv")
keys = np.loadtxt(os.path.join(here, "keys.txt"))
times, angles = keys[:, 0], keys[:, 1:]
rotations = Rotation.from_euler("ZYX", angles, degrees=True)


def blocks(text):
    out, name = {}, None
    for line in text.splitlines():
        if line.startswith("# "):
            name = line[2:]
            out[name] = []
        else:
            out[name].append([float(x) for x in line.split()])
    return {k: np.array(v) for k, v in out.items()}


def canonical(q):  # scalar first, w >= 0
    q = np.asarray(q)[:, [3, 0, 1, 2]]
    return q * np.where(q[:, :1] < 0, -1, 1)


def nlerp(t):
    qs = rotations.as_quat()
    for k in range(1, len(qs)):
        if np.dot(qs[k], qs[k - 1]) < 0:
            qs[k] = -qs[k]
    out = []
    for x in t:
        i = min(np.searchsorted(times, x, side="right") - 1, len(times) - 2)
        u = (x - times[i]) / (times[i + 1] - times[i])
        q = (1 - u) * qs[i] + u * qs[i + 1]
        out.append(q / np.linalg.norm(q))
    return canonical(out)


def reference(method, t):
    if method == "slerp":
        return canonical(Slerp(times, rotations)(t).as_quat())
    if method == "cubic":
        return canonical(RotationSpline(times, rotations)(t).as_quat())
    if method == "nlerp":
        return nlerp(t)
    if method == "channels:linear":
        a = np.column_stack([np.interp(t, times, angles[:, j]) for j in range(3)])
        return canonical(Rotation.from_euler("ZYX", a, degrees=True).as_quat())
    if method == "channels:cubic":
        a = CubicSpline(times, angles, bc_type="natural", axis=0)(t)
        return canonical(Rotation.from_euler("ZYX", a, degrees=True).as_quat())
    return None


def run(args, keys_text):
    return subprocess.run([rotconv] + args, input=keys_text, capture_output=True, text=True, check=True).stdout


with open(os.path.join(here, "stdout")) as f:
    expected = blocks(f.read())
shifted_keys = "".join(f"{t + 2:g} {a:g} {b:g} {c:g}\n" for t, (a, b, c) in zip(times, angles))
worst, failures = 0.0, 0
for name, rows in expected.items():
    if name.startswith("cubic --fps 2, body rates"):
        w = np.degrees(RotationSpline(times, rotations)(rows[:, 0], 1))
        err = np.max(np.abs(rows[:, 1:] - w))
        print(f"{name}: {len(rows)} samples, worst {err:.2e} deg/s against RotationSpline(t, 1)")
        failures += err > 1e-8
        continue
    method, *sampling = name.split()
    ref = reference(method, rows[:, 0])
    if ref is None:  # shifted by +2: the same rotations at the shifted times
        s = list(sampling)
        if s[0] == "--times":
            s[1] = ",".join(f"{float(x) + 2:g}" for x in s[1].split(","))
        shifted = blocks("# x\n" + run(["resample", "-f", "ypr", "-t", "quat", "--method", method] + s, shifted_keys))["x"]
        err = np.max(np.abs(shifted[:, 1:] - rows[:, 1:])) + np.max(np.abs(shifted[:, 0] - 2 - rows[:, 0]))
        what = "the keys shifted by +2"
    else:
        # Up to sign (none of these is near a half turn) and scipy's own rounding.
        err = np.max(np.abs(ref - rows[:, 1:]))
        what = "scipy" if method not in ("nlerp",) else "numpy"
    worst = max(worst, err)
    failures += err > 1e-9
    print(f"{name}: {len(rows)} samples at {' '.join(f'{x:g}' for x in rows[:, 0])}: worst {err:.2e} against {what}")
print(f"worst {worst:.2e}; {'all agree' if failures == 0 else f'{failures} blocks disagree'}")
sys.exit(1 if failures else 0)
