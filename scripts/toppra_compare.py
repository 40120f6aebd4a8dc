#!/usr/bin/env python3
"""Independent check of the time-optimal timing against toppra (PyPI, Pham & Pham 2018).

Reads the JSON written by `cargo run --release --example toppra_export`: the blended path's
exact segments (straight lines and circular blends), the limits, our durations and the
rigid-body model. For each case it builds the same path as a toppra geometric path, gives
toppra the same velocity, acceleration and (for the effort case) torque limits, the torques
coming from a rigid-body inverse dynamics written here in numpy from the exported model (the
recursive Newton-Euler algorithm in 3-vectors, checked first against our values), and compares
toppra's time-optimal duration with ours. Exit status 1 if they differ by more than 0.5 %.

    python3 scripts/toppra_compare.py target/toppra_case.json [--bench | --bench-only]

With --bench it also times (with --bench-only it only times) toppra on the effort-free case (the same path, 1000 grid points)
and prints the median, the anchor of the README's performance table.
"""
import json
import sys
import time

import numpy as np
import toppra as ta
import toppra.algorithm as algo
import toppra.constraint as constraint
from toppra.interpolator import AbstractGeometricPath

TOLERANCE = 5e-3


class BlendedPath(AbstractGeometricPath):
    """One piece of the blended path: lines and circular arcs, parameterised by arc length."""

    def __init__(self, piece):
        self.segments = piece["segments"]
        self.length = piece["length"]
        self.s0 = np.array([seg["s0"] for seg in self.segments])
        self._dof = len(self.segments[0].get("start", self.segments[0].get("center")))

    def __call__(self, path_positions, order=0):
        ss = np.atleast_1d(np.asarray(path_positions, dtype=float))
        idx = np.clip(np.searchsorted(self.s0, ss, side="right") - 1, 0, len(self.segments) - 1)
        out = np.zeros((len(ss), self._dof))
        for i in np.unique(idx):
            seg, mask = self.segments[i], idx == i
            u = ss[mask] - seg["s0"]
            if seg["kind"] == "linear":
                a, b = np.array(seg["start"]), np.array(seg["end"])
                d = (b - a) / seg["length"]
                if order == 0:
                    out[mask] = a + np.outer(np.clip(u, 0.0, seg["length"]), d)
                elif order == 1:
                    out[mask] = d
                continue
            c, x, y, r = np.array(seg["center"]), np.array(seg["x"]), np.array(seg["y"]), seg["radius"]
            cs, sn = np.cos(u / r)[:, None], np.sin(u / r)[:, None]
            if order == 0:
                out[mask] = c + r * (x * cs + y * sn)
            elif order == 1:
                out[mask] = -x * sn + y * cs
            else:
                out[mask] = -(x * cs + y * sn) / r
        return out if np.ndim(path_positions) else out[0]

    @property
    def dof(self):
        return self._dof

    @property
    def path_interval(self):
        return np.array([0.0, self.length])

    @property
    def waypoints(self):
        return None

    def gridpoints(self, n):
        """About n points, every segment boundary included (toppra only sees its grid)."""
        pts = [0.0]
        for seg in self.segments:
            k = max(2, int(np.ceil(n * seg["length"] / self.length)))
            pts.extend(seg["s0"] + seg["length"] * np.arange(1, k + 1) / k)
        pts[-1] = self.length
        return np.unique(np.array(pts))


class Rnea:
    """Recursive Newton-Euler inverse dynamics (Craig 2005, §6.5) in each joint's frame."""

    def __init__(self, model):
        self.R = [np.array(p["rotation"]) for p in model["placements"]]
        self.p = [np.array(p["translation"]) for p in model["placements"]]
        self.m = [b["mass"] for b in model["bodies"]]
        self.c = [np.array(b["com"]) for b in model["bodies"]]
        self.I = [np.array(b["inertia"]) for b in model["bodies"]]
        self.g = np.array(model["gravity"])

    def __call__(self, q, qd, qdd):
        n = len(self.m)
        z = np.array([0.0, 0.0, 1.0])
        w, dw, a = np.zeros(3), np.zeros(3), -self.g  # base: gravity as an upward acceleration
        rot, F, N = [], [], []
        for i in range(n):
            cq, sq = np.cos(q[i]), np.sin(q[i])
            Ri = self.R[i] @ np.array([[cq, -sq, 0.0], [sq, cq, 0.0], [0.0, 0.0, 1.0]])
            Rt = Ri.T
            a = Rt @ (a + np.cross(dw, self.p[i]) + np.cross(w, np.cross(w, self.p[i])))
            w_in = Rt @ w
            dw = Rt @ dw + np.cross(w_in, qd[i] * z) + qdd[i] * z
            w = w_in + qd[i] * z
            ac = a + np.cross(dw, self.c[i]) + np.cross(w, np.cross(w, self.c[i]))
            F.append(self.m[i] * ac)
            N.append(self.I[i] @ dw + np.cross(w, self.I[i] @ w))
            rot.append(Ri)
        tau = np.zeros(n)
        f, nm = np.zeros(3), np.zeros(3)
        for i in reversed(range(n)):
            if i + 1 < n:
                f_up, n_up, p_up = rot[i + 1] @ f, rot[i + 1] @ nm, self.p[i + 1]
            else:
                f_up, n_up, p_up = np.zeros(3), np.zeros(3), np.zeros(3)
            nm = N[i] + n_up + np.cross(self.c[i], F[i]) + np.cross(p_up, f_up)
            f = F[i] + f_up
            tau[i] = nm[2]
        return tau


def duration_of(instance, path):
    out = instance.compute_parameterization(0, 0)
    sd = out[1]
    if sd is None:
        return None
    grid = instance.problem_data.gridpoints if hasattr(instance, "problem_data") else instance.gridpoints
    sd = np.asarray(sd)
    ds = np.diff(grid)
    return float(np.sum(2.0 * ds / (sd[1:] + sd[:-1])))


def toppra_duration(case, rnea, n_grid):
    vel = np.array(case["velocity"])
    acc = np.array(case["acceleration"])
    total = 0.0
    length = sum(p["length"] for p in case["pieces"])
    for piece in case["pieces"]:
        path = BlendedPath(piece)
        cons = [
            constraint.JointVelocityConstraint(np.column_stack([-vel, vel])),
            constraint.JointAccelerationConstraint(
                np.column_stack([-acc, acc]), discretization_scheme=constraint.DiscretizationType.Interpolation
            ),
        ]
        if case["effort"] is not None:
            eff = np.array(case["effort"])
            cons.append(
                constraint.JointTorqueConstraint(
                    rnea, np.column_stack([-eff, eff]), np.zeros(len(eff)),
                    discretization_scheme=constraint.DiscretizationType.Interpolation,
                )
            )
        grid = path.gridpoints(max(10, int(n_grid * piece["length"] / length)))
        instance = algo.TOPPRA(cons, path, gridpoints=grid, solver_wrapper="seidel")
        d = duration_of(instance, path)
        if d is None:
            raise RuntimeError(f"toppra found no parameterization for {case['name']}")
        total += d
    return total


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    data = json.load(open(args[0] if args else "target/toppra_case.json"))
    rnea = Rnea(data["model"])
    worst = 0.0
    for chk in data["rnea_checks"]:
        tau = rnea(np.array(chk["q"]), np.array(chk["v"]), np.array(chk["a"]))
        worst = max(worst, float(np.max(np.abs(tau - np.array(chk["tau"])))))
    print(f"numpy RNEA vs ours: largest difference {worst:.2e} N·m")
    ok = worst < 1e-9
    for case in [] if "--bench-only" in sys.argv else data["cases"]:
        ours = case["duration"]
        theirs = toppra_duration(case, rnea, 2000)
        rel = theirs / ours - 1.0
        good = abs(rel) <= TOLERANCE
        ok &= good
        print(f"{case['name']}: ours ({case['method']}) {ours:.6f} s, toppra {theirs:.6f} s, "
              f"difference {100 * rel:+.3f} % ({'ok' if good else 'TOO LARGE'})")
    if "--bench" in sys.argv or "--bench-only" in sys.argv:
        case = data["cases"][0]
        path = BlendedPath(case["pieces"][0])
        vel, acc = np.array(case["velocity"]), np.array(case["acceleration"])
        grid = path.gridpoints(1000)
        times = []
        for _ in range(15):
            t0 = time.perf_counter()
            cons = [
                constraint.JointVelocityConstraint(np.column_stack([-vel, vel])),
                constraint.JointAccelerationConstraint(np.column_stack([-acc, acc])),
            ]
            instance = algo.TOPPRA(cons, path, gridpoints=grid, solver_wrapper="seidel")
            instance.compute_parameterization(0, 0)
            times.append(time.perf_counter() - t0)
        print(f"toppra bench (velocity + acceleration, {len(grid)} grid points): median "
              f"{1e3 * float(np.median(times)):.2f} ms over {len(times)} runs")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
