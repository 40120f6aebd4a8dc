#!/usr/bin/env python3
"""A plain SciPy least-squares fit of the same calibration problem that
`cargo run --release --example calibrate_bench` times over HTTP.

It reads the file the example writes (the request, the nominal geometry, the parameters the
service estimates, held-out poses with their true positions), fits the same parameters with
`scipy.optimize.least_squares` (trust-region reflective, its default finite-difference Jacobian,
NumPy forward kinematics vectorised over the measurements), and prints the median time and the
held-out error.

    python3 -m venv target/venv-calibrate && target/venv-calibrate/bin/pip install numpy scipy
    target/venv-calibrate/bin/python scripts/calibrate_scipy.py [target/calibrate_bench.json] [--rounds 5]
"""

import json
import sys
import time

import numpy as np
from scipy.optimize import least_squares
from scipy.spatial.transform import Rotation

JOINTS = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"]
AXES = ["x", "y", "z", "rx", "ry", "rz"]


def mat(flat):
    return np.array(flat, dtype=float).reshape(4, 4)


def rz(q):
    """Batch of rotations about z as 4x4 matrices, q: (n,)."""
    c, s = np.cos(q), np.sin(q)
    m = np.zeros((len(q), 4, 4))
    m[:, 0, 0], m[:, 0, 1], m[:, 1, 0], m[:, 1, 1] = c, -s, s, c
    m[:, 2, 2] = m[:, 3, 3] = 1.0
    return m


class Model:
    def __init__(self, nominal, names):
        self.mount = mat(nominal["x_base_mount"])
        self.parents = [mat(x) for x in nominal["x_parent_joint"]]
        self.hand = mat(nominal["x_w2_hand"])
        self.names = names

    def unpack(self, x):
        mount = self.mount.copy()
        parents = [p.copy() for p in self.parents]
        hand = self.hand.copy()
        offsets = np.zeros(7)
        point = np.zeros(3)
        rot = {}
        for name, v in zip(self.names, x):
            parts = name.split("_")
            if parts[1] == "offset":
                offsets[JOINTS.index(parts[0])] = v
            elif parts[0] == "point":
                point[AXES.index(parts[1])] = v
            elif parts[0] == "hand":
                hand[AXES.index(parts[1]), 3] += v
            else:
                target = ("mount", None) if parts[0] == "mount" else ("joint", JOINTS.index(parts[0]))
                a = AXES.index(parts[-1])
                m = mount if target[0] == "mount" else parents[target[1]]
                if a < 3:
                    m[a, 3] += v
                else:
                    rot.setdefault(target, np.zeros(3))[a - 3] = v
        for (kind, k), w in rot.items():
            m = mount if kind == "mount" else parents[k]
            m[:3, :3] = Rotation.from_rotvec(w).as_matrix() @ m[:3, :3]
        return mount, parents, hand, offsets, point

    def predict(self, x, q):
        mount, parents, hand, offsets, point = self.unpack(x)
        t = np.broadcast_to(mount @ parents[0], (len(q), 4, 4))
        for k in range(7):
            if k > 0:
                t = t @ parents[k]
            t = t @ rz(q[:, k] + offsets[k])
        t = t @ hand
        return t[:, :3, :3] @ point + t[:, :3, 3]


def main():
    path = "target/calibrate_bench.json"
    rounds = 5
    args = sys.argv[1:]
    while args:
        a = args.pop(0)
        if a == "--rounds":
            rounds = int(args.pop(0))
        else:
            path = a
    data = json.load(open(path))
    names = data["estimated"]
    model = Model(data["nominal"], names)
    ms = data["request"]["measurements"]
    q = np.array([m["joints"] for m in ms], dtype=float)
    p = np.array([[m["position"][k] for k in "xyz"] for m in ms], dtype=float)
    qt = np.array([m["joints"] for m in data["held_out"]], dtype=float)
    pt = np.array([[m["position"][k] for k in "xyz"] for m in data["held_out"]], dtype=float)

    def residual(x):
        return (model.predict(x, q) - p).ravel()

    x0 = np.zeros(len(names))
    times = []
    for _ in range(rounds):
        t0 = time.perf_counter()
        sol = least_squares(residual, x0, method="trf", x_scale="jac")
        times.append((time.perf_counter() - t0) * 1e3)
    def rms(x):
        return np.sqrt(np.mean(np.sum((model.predict(x, qt) - pt) ** 2, axis=1)))
    print(f"scipy.optimize.least_squares (trf, 2-point finite differences): {len(names)} parameters, "
          f"{len(ms)} measurements, {sol.nfev} evaluations")
    print(f"held-out RMS error: nominal {rms(x0) * 1e3:.4f} mm, calibrated {rms(sol.x) * 1e3:.4f} mm")
    print(f"fit: median {np.median(times):.2f} ms over {rounds} rounds")


if __name__ == "__main__":
    main()
