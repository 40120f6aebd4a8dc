"""Writes planning problems as `POST /plan` takes them, for `cargo run --release --example plan_bench`.

  python3 scripts/plan_scenes.py mbm PROBLEMS_JSON OUT.json [FROM TO]
      MotionBenchMaker's Baxter bookshelf problems (the problems.json that VAMP's source package
      makes from resources/baxter/problems.tar.bz2 with its problem_tar_to_pkl_json.py), index in
      [FROM, TO) of each family (default 300-600; the ones below 300 are kept for acceptance).
      Boxes by full side lengths, cylinders along z, poses with a quaternion (x, y, z, w), all in the
      base frame; 14 joints, left s0..w2 then right.

Each problem: {"family", "index", "start": [14], "goal": [14], "obstacles": [...]}. The goal's fingers
close around a can: the benchmark allows that can against that gripper (it finds which by /collision
at the goal)."""
import json
import sys


def pose(o):
    p, q = o["position"], o.get("orientation_quat_xyzw") or [0, 0, 0, 1]
    return {"position": {"x": p[0], "y": p[1], "z": p[2]},
            "orientation": {"x": q[0], "y": q[1], "z": q[2], "w": q[3]}}


def obstacles(p):
    out = []
    for o in p.get("box", []):
        h = o["half_extents"]
        out.append({"name": o["name"], "shape": "box", "size": {"x": 2 * h[0], "y": 2 * h[1], "z": 2 * h[2]},
                    "pose": pose(o)})
    for o in p.get("cylinder", []):
        out.append({"name": o["name"], "shape": "cylinder", "radius": o["radius"], "length": o["length"],
                    "pose": pose(o)})
    for o in p.get("sphere", []):
        out.append({"name": o["name"], "shape": "sphere", "radius": o["radius"], "pose": pose(o)})
    return out


def mbm(src, dst, lo=300, hi=600):
    data = json.load(open(src))["problems"]
    rows = []
    for fam, probs in data.items():
        for p in probs:
            if lo <= p["index"] < hi and p["valid"]:
                rows.append({"family": fam, "index": p["index"], "start": p["start"], "goal": p["goals"][0],
                             "obstacles": obstacles(p)})
    json.dump(rows, open(dst, "w"))
    print(f"{len(rows)} problems written to {dst}")


if __name__ == "__main__":
    if sys.argv[1] == "mbm":
        rng = (int(sys.argv[4]), int(sys.argv[5])) if len(sys.argv) > 5 else (300, 600)
        mbm(sys.argv[2], sys.argv[3], *rng)
    else:
        sys.exit(__doc__)
