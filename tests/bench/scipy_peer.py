"""The peer in the benchmark: euler ZYX (degrees) to w x y z quaternions, as fast as scipy goes.

numpy.loadtxt for the input, one vectorised Rotation call, and a single %-format of the whole
array for the output (the fastest of the scripts we tried).
"""
import sys

import numpy as np
from scipy.spatial.transform import Rotation

angles = np.loadtxt(sys.stdin, ndmin=2)
q = Rotation.from_euler("ZYX", angles, degrees=True).as_quat()[:, [3, 0, 1, 2]]
q[q[:, 0] < 0] *= -1
sys.stdout.write(("%.15g %.15g %.15g %.15g\n" * len(q)) % tuple(q.ravel()))
