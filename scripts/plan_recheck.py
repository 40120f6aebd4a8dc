#!/usr/bin/env python3
"""Re-checks the motions that `POST /plan` answers with Pinocchio + coal, independently of the server.

  python3 scripts/plan_recheck.py --mbm PROBLEMS.json [--limit N] [--families A,B] [--server URL]

PROBLEMS.json is what `scripts/plan_scenes.py mbm` writes: a list of
{"family", "index", "start": [14], "goal": [14], "obstacles": [...]} (both arms, left s0..w2 then
right; obstacles as the API takes them, in the base frame). For each problem:

1. The grasp: the goal's fingers close around a can. `POST /collision` at the goal names the
   obstacles touching a gripper; each is allowed against every link of that gripper (the links at
   and below `<side>_hand_link` in the URDF that have collision geometry, as `GET /robot` names
   them).
2. `POST /plan` (both arms, `seed` = the problem's index). A 422 at `/start` or `/goal` (in
   collision on the server's geometry) is counted as skipped.
3. A solved answer is re-checked with Pinocchio + coal on the URDF's collision geometry (the
   SRDF's disabled pairs removed, and the pairs that cannot move relative to each other: the
   fingers are held at 0, as the server holds them) and the obstacles as coal shapes, against every
   link moved by a joint (not the torso, pedestal and head spheres fixed to the base, as the
   server), minus `allowed_pairs`. Checked: every sample of `positions` and configurations linearly
   interpolated between consecutive samples so that no joint moves more than `--step` rad
   (default 0.01) between two checks.
4. coal sees a mesh as its surface: a link wholly inside the torso or pedestal mesh is free to it.
   Each link checked against those meshes is also given an inside test (its shape's centre, by the
   parity of three rays cast on the mesh's triangles, the majority wins); such a link is reported as
   `inside`, apart from coal's contacts, and counts as a collision.

The start and the goal are checked too (with the same allowed pairs): a pair that coal finds in
contact there although the server accepted them, or that the server names in a 422 although coal
finds it free, is a disagreement on the geometry, printed apart.

Output: per family, problems, skipped, solved, timeout, the median and p95 wall time of `/plan`,
the answers with any contact found by coal (the first few with pair, time and depth), and the
geometry disagreements. The exit status is 1 when any solved answer collides, else 0. `--json FILE`
writes every problem's record.
"""
import argparse
import atexit
import json
import math
import os
import shutil
import statistics
import sys
import tempfile
import time
import urllib.error
import urllib.request
import xml.etree.ElementTree as ET

import coal
import numpy as np
import pinocchio as pin

ARM_JOINTS = [f"{s}_{j}" for s in ("left", "right") for j in ("s0", "s1", "e0", "e1", "w0", "w1", "w2")]
REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# What the server embeds: the URDF of src/model, the SRDF and the torso and pedestal collision
# meshes of assets/baxter_description (example-robot-data 6.0.0's baxter_description).
DEFAULT_URDF = os.path.join(REPO, "src", "model", "baxter.urdf")
DEFAULT_DESCRIPTION = os.path.join(REPO, "assets", "baxter_description")
MESH_PACKAGE = "example-robot-data/robots/baxter_description"  # the URDF's package:// prefix


# ---------------------------------------------------------------------------------------------
# HTTP


def post(server, path, body, timeout=120.0):
    """POSTs `body` as JSON; answers (status, parsed JSON body)."""
    req = urllib.request.Request(server + path, data=json.dumps(body).encode(),
                                 headers={"content-type": "application/json"})
    try:
        with urllib.request.urlopen(req, timeout=timeout) as r:
            return r.status, json.load(r)
    except urllib.error.HTTPError as e:
        raw = e.read()
        try:
            return e.code, json.loads(raw)
        except ValueError:
            return e.code, {"detail": raw.decode(errors="replace")}


def get(server, path):
    with urllib.request.urlopen(server + path, timeout=30) as r:
        return json.load(r)


def arm_vector(x):
    """An arm's 7 joint values, from a list or from a {s0, ..., w2} object."""
    if isinstance(x, dict):
        return [x[j] for j in ("s0", "s1", "e0", "e1", "w0", "w1", "w2")]
    return list(x)


def joints(q14):
    return {"left": list(q14[:7]), "right": list(q14[7:])}


# ---------------------------------------------------------------------------------------------
# Geometry (Pinocchio + coal)


def obstacle_shape(o):
    """The coal shape of an API obstacle, in its own frame: boxes by full side lengths, cylinders
    and capsules along z by full length."""
    s = o["shape"]
    if s == "box":
        z = o["size"]
        return coal.Box(z["x"], z["y"], z["z"])  # coal.Box takes full side lengths
    if s == "cylinder":
        return coal.Cylinder(o["radius"], o["length"])
    if s == "capsule":
        return coal.Capsule(o["radius"], o["length"])
    if s == "sphere":
        return coal.Sphere(o["radius"])
    raise ValueError(f"obstacle {o.get('name')!r}: shape {s!r} is not supported by this check")


def obstacle_pose(o):
    """The obstacle's pose in the base frame (the world frame of the Pinocchio model: the URDF's
    root link is `base`)."""
    p = o.get("pose", {})
    t = p.get("position", {})
    r = p.get("orientation", {"x": 0, "y": 0, "z": 0, "w": 1})
    quat = pin.Quaternion(r.get("w", 1.0), r.get("x", 0.0), r.get("y", 0.0), r.get("z", 0.0))
    quat.normalize()
    return pin.SE3(quat.matrix(), np.array([t.get("x", 0.0), t.get("y", 0.0), t.get("z", 0.0)]))


def ray_parity(points_world, tri_world, d):
    """Per point, whether a ray from it along `d` crosses the triangles (T x 3 x 3, world frame) an
    odd number of times (Moller-Trumbore)."""
    v0, e1, e2 = tri_world[:, 0], tri_world[:, 1] - tri_world[:, 0], tri_world[:, 2] - tri_world[:, 0]
    pvec = np.cross(d, e2)                        # T x 3
    det = np.einsum("ij,ij->i", e1, pvec)         # T
    ok = np.abs(det) > 1e-12
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    tvec = points_world[:, None, :] - v0[None]    # P x T x 3
    u = np.einsum("ptj,tj->pt", tvec, pvec) * inv
    qvec = np.cross(tvec, e1[None])
    v = np.einsum("j,ptj->pt", d, qvec) * inv
    t = np.einsum("tj,ptj->pt", e2, qvec) * inv
    hit = ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 0)
    return hit.sum(axis=1) % 2 == 1


def ray_parity_inside(points_world, tri_world, dirs):
    """Whether each point is inside the closed triangle mesh: the parity along three rays; where they
    disagree (the torso mesh is not watertight everywhere), the majority of all of `dirs` (9)."""
    votes = np.array([ray_parity(points_world, tri_world, d) for d in dirs[:3]])
    inside = votes.sum(axis=0) >= 2
    split = np.flatnonzero(votes.any(axis=0) & ~votes.all(axis=0))
    if len(split):
        more = np.array([ray_parity(points_world[split], tri_world, d) for d in dirs[3:]])
        inside[split] = (votes[:, split].sum(axis=0) + more.sum(axis=0)) * 2 > len(dirs)
    return inside


class Checker:
    """The robot's collision model from the URDF + SRDF, with the obstacles of one problem added."""

    def __init__(self, urdf=DEFAULT_URDF, description=DEFAULT_DESCRIPTION):
        srdf = os.path.join(description, "srdf", "baxter_manipulation.srdf")
        # package://example-robot-data/robots/baxter_description/... resolves under a folder that
        # holds that path: a link to the description.
        self._pkg = tempfile.mkdtemp(prefix="plan_recheck_")
        atexit.register(shutil.rmtree, self._pkg, True)  # removes the link, not what it names
        os.makedirs(os.path.join(self._pkg, os.path.dirname(MESH_PACKAGE)))
        os.symlink(os.path.abspath(description), os.path.join(self._pkg, MESH_PACKAGE))
        self.urdf, self.srdf = urdf, srdf
        self.model = pin.buildModelFromUrdf(urdf)
        self.cmodel = pin.buildGeomFromUrdf(self.model, urdf, pin.GeometryType.COLLISION, package_dirs=[self._pkg])
        m, g = self.model, self.cmodel
        g.addAllCollisionPairs()
        pin.removeCollisionPairs(m, g, srdf)

        def body(j):  # the fingers are held at 0: a finger moves with its arm's w2
            n = m.names[j]
            if "finger" in n:
                return m.getJointId(("left" if n.startswith("l_") else "right") + "_w2")
            return j

        for k in reversed(range(len(g.collisionPairs))):
            pr = g.collisionPairs[k]
            if body(g.geometryObjects[pr.first].parentJoint) == body(g.geometryObjects[pr.second].parentJoint):
                g.removeCollisionPair(pr)
        self.link_of = [m.frames[o.parentFrame].name for o in g.geometryObjects]
        self.self_pairs = {tuple(sorted((self.link_of[p.first], self.link_of[p.second]))) for p in g.collisionPairs}
        self.moving = [i for i, o in enumerate(g.geometryObjects) if o.parentJoint != 0]
        self.q_index = [m.idx_qs[m.getJointId(n)] for n in ARM_JOINTS]
        self.data = m.createData()
        # The fixed meshes, in the world frame, for the inside test.
        self.meshes = {}
        for i, o in enumerate(g.geometryObjects):
            if isinstance(o.geometry, coal.BVHModelBase) and o.parentJoint == 0:
                geo = o.geometry
                v = np.array([geo.vertex(k) for k in range(geo.num_vertices)])
                tri = np.array([[geo.tri_indices(k)[a] for a in range(3)] for k in range(geo.num_tris)])
                pl = o.placement  # parent joint is the universe: the placement is in the world frame
                vw = v @ pl.rotation.T + pl.translation
                self.meshes[i] = (vw[tri], vw.min(axis=0), vw.max(axis=0))
        # Links checked against a fixed mesh (the pairs that stay after the SRDF).
        self.inside_pairs = [(p.first, p.second) if p.second in self.meshes else (p.second, p.first)
                             for p in g.collisionPairs if p.first in self.meshes or p.second in self.meshes]
        rng = np.random.default_rng(7)
        d = rng.normal(size=(9, 3))
        self.ray_dirs = d / np.linalg.norm(d, axis=1, keepdims=True)

    def gripper_links(self, side):
        """The links at and below `<side>_hand_link` that have collision geometry."""
        root = ET.parse(self.urdf).getroot()
        children = {}
        for j in root.findall("joint"):
            children.setdefault(j.find("parent").get("link"), []).append(j.find("child").get("link"))
        out, todo = [], [f"{side}_hand_link"]
        while todo:
            link = todo.pop()
            out.append(link)
            todo += children.get(link, [])
        have = set(self.link_of)
        return [link for link in out if link in have]

    def q(self, q14):
        q = pin.neutral(self.model)
        q[self.q_index] = q14
        return q

    def world(self, obstacles, allowed_pairs):
        """A geometry model and data with the obstacles (fixed to the universe) against every moving
        geometry, minus the allowed pairs."""
        g = self.cmodel.copy()
        allowed = {frozenset(p) for p in allowed_pairs}
        names = list(self.link_of)
        for o in obstacles:
            gi = g.addGeometryObject(pin.GeometryObject(o["name"], 0, 0, obstacle_pose(o), obstacle_shape(o)))
            names.append(o["name"])
            for i in self.moving:
                if frozenset((names[i], o["name"])) not in allowed:
                    g.addCollisionPair(pin.CollisionPair(i, gi))
        # allowed_pairs may name two robot links too
        for k in reversed(range(len(g.collisionPairs))):
            pr = g.collisionPairs[k]
            if pr.second < len(self.link_of) and frozenset((names[pr.first], names[pr.second])) in allowed:
                g.removeCollisionPair(pr)
        return World(self, g, names)


class World:
    def __init__(self, checker, g, names):
        self.c, self.g, self.names = checker, g, names
        self.gd = pin.GeometryData(g)
        for r in self.gd.collisionRequests:
            r.enable_contact = True
        kept = {(min(p.first, p.second), max(p.first, p.second)) for p in g.collisionPairs}
        self.inside_pairs = [(x, y) for x, y in checker.inside_pairs if (min(x, y), max(x, y)) in kept]

    def min_distance(self, q14):
        """coal's smallest distance [m] over the checked pairs at one configuration, and its pair
        (meshes as surfaces: negative in contact, positive for a link inside a mesh)."""
        c = self.c
        pin.computeDistances(c.model, c.data, self.g, self.gd, c.q(q14))
        d = [r.min_distance for r in self.gd.distanceResults]
        k = int(np.argmin(d))
        pr = self.g.collisionPairs[k]
        return d[k], (self.names[pr.first], self.names[pr.second])

    def contacts(self, q14):
        """Pairs in contact at one configuration: [(link_a, link_b, depth_m, kind)], kind 'coal'
        (coal's contact, depth its penetration, the deepest of the link's shapes) or 'inside' (a
        shape's centre inside a fixed mesh, coal finding no contact; depth nan)."""
        c, g, gd = self.c, self.g, self.gd
        q = c.q(q14)
        hit = pin.computeCollisions(c.model, c.data, g, gd, q, False)
        out, touched = [], set()
        if hit:
            for k, res in enumerate(gd.collisionResults):
                if res.isCollision():
                    pr = g.collisionPairs[k]
                    d = pin.computeDistance(g, gd, k).min_distance
                    out.append((self.names[pr.first], self.names[pr.second], max(0.0, -d), "coal"))
                    touched.add((min(pr.first, pr.second), max(pr.first, pr.second)))
        if self.inside_pairs:
            pts, which = [], []
            for link, mesh in self.inside_pairs:
                if (min(link, mesh), max(link, mesh)) in touched:
                    continue
                p = gd.oMg[link].translation
                _, lo, hi = c.meshes[mesh]
                if np.all(p >= lo) and np.all(p <= hi):
                    pts.append(p.copy())
                    which.append((link, mesh))
            for mesh in {m for _, m in which}:
                idx = [i for i, (_, m) in enumerate(which) if m == mesh]
                inside = ray_parity_inside(np.array([pts[i] for i in idx]), c.meshes[mesh][0], c.ray_dirs)
                for i, ins in zip(idx, inside):
                    if ins:
                        link, _ = which[i]
                        out.append((self.names[link], self.names[mesh], float("nan"), "inside"))
        merged = {}  # one entry per link pair (a finger has two boxes): the deepest
        for x, y, d, kind in out:
            key = (x, y, kind)
            merged[key] = max(merged.get(key, d), d) if kind == "coal" else d
        return [(x, y, d, kind) for (x, y, kind), d in merged.items()]


def dense(positions, times, step):
    """The samples and configurations between them, linear, no joint moving more than `step` rad
    between two: yields (time_s, q14)."""
    for i in range(len(positions) - 1):
        a, b = positions[i], positions[i + 1]
        n = max(1, math.ceil(float(np.max(np.abs(b - a))) / step))
        for k in range(n):
            yield times[i] + (times[i + 1] - times[i]) * k / n, a + (b - a) * (k / n)
    yield times[-1], positions[-1]


# ---------------------------------------------------------------------------------------------


def percentile(xs, p):
    if not xs:
        return float("nan")
    xs = sorted(xs)
    k = (len(xs) - 1) * p
    lo, hi = math.floor(k), math.ceil(k)
    return xs[lo] + (xs[hi] - xs[lo]) * (k - lo)


def server_pairs(answer):
    """The pairs a 422 names (problem+json `errors` / `colliding`), as a set of frozensets."""
    out = set()

    def walk(x):
        if isinstance(x, dict):
            if "a" in x and "b" in x and isinstance(x["a"], str):
                out.add(frozenset((x["a"], x["b"])))
            for v in x.values():
                walk(v)
        elif isinstance(x, list):
            for v in x:
                walk(v)

    walk(answer)
    return out


def crosscheck(a, world, start, goal, obstacles, allowed):
    """Compares coal with `POST /collision` pair by pair at configurations on the straight line from
    the start to the goal (mostly in collision with the shelves): answers counts and disagreements
    deeper than the tolerance."""
    out = {"configurations": 0, "contacts_both": 0, "depth_diff_max": 0.0, "marginal": 0, "disagree": []}
    for k in range(1, a.crosscheck + 1):
        q = start + (goal - start) * k / (a.crosscheck + 1)
        s, col = post(a.server, "/collision", {"joints": joints(q), "obstacles": obstacles, "allowed_pairs": allowed})
        if s != 200:
            out["disagree"].append({"at": k, "error": col})
            continue
        out["configurations"] += 1
        srv = {frozenset((c["a"], c["b"])): c["depth"] for c in col["colliding"]}
        ours = {}
        for x, y, d, kind in world.contacts(q):
            ours[frozenset((x, y))] = (d, kind)
        for pr in set(srv) | set(ours):
            if pr in srv and pr in ours:
                out["contacts_both"] += 1
                if ours[pr][1] == "coal":
                    out["depth_diff_max"] = max(out["depth_diff_max"], abs(srv[pr] - ours[pr][0]))
                continue
            depth = srv[pr] if pr in srv else ours[pr][0]
            if depth <= a.tolerance:  # an inside verdict has no depth (nan): never marginal
                out["marginal"] += 1
                continue
            out["disagree"].append({"at": k, "pair": sorted(pr), "by": "server only" if pr in srv else
                                    f"coal only ({ours[pr][1]})", "depth": depth})
    return out


def random_selfcheck(a, checker):
    """Compares coal with `POST /collision` pair by pair at uniform random configurations of both
    arms without obstacles (self-collision: arms, body, head), and prints the figures."""
    w = checker.world([], [])
    m = checker.model
    lo = np.array([m.lowerPositionLimit[i] for i in checker.q_index])
    hi = np.array([m.upperPositionLimit[i] for i in checker.q_index])
    rng = np.random.default_rng(3)
    both = inside = marginal = 0
    depth_diff = {"primitive": (0.0, None), "mesh": (0.0, None)}
    dis = []
    for n in range(a.random_selfcheck):
        q = lo + (hi - lo) * rng.random(14)
        ours = {frozenset((x, y)): (d, k) for x, y, d, k in w.contacts(q)}
        _, col = post(a.server, "/collision", {"joints": joints(q)})
        srv = {frozenset((c["a"], c["b"])): c["depth"] for c in col["colliding"]}
        for pr in set(srv) | set(ours):
            if pr in srv and pr in ours:
                both += 1
                if ours[pr][1] == "inside":
                    inside += 1
                    continue
                kind = "mesh" if pr & {"torso", "pedestal"} else "primitive"
                diff = abs(srv[pr] - ours[pr][0])
                if diff > depth_diff[kind][0]:
                    depth_diff[kind] = (diff, (n, sorted(pr), srv[pr], ours[pr][0]))
                continue
            depth = srv[pr] if pr in srv else ours[pr][0]
            if depth <= a.tolerance:
                marginal += 1
                continue
            dis.append((n, sorted(pr), "server only" if pr in srv else f"coal only ({ours[pr][1]})", depth, q))
    print(f"# self-collision at {a.random_selfcheck} random configurations (seed 3): {both} pairs in contact "
          f"for both ({inside} of them a link inside a mesh by the parity test, in contact for the server), "
          f"{marginal} for one alone within {a.tolerance * 1000:g} mm, {len(dis)} disagreements")
    for kind, (diff, ex) in depth_diff.items():
        if ex:
            print(f"#   largest depth difference, {kind} pairs: {diff * 1000:.3f} mm (configuration {ex[0]}, "
                  f"{ex[1][0]} - {ex[1][1]}: server {ex[2] * 1000:.3f} mm, coal {ex[3] * 1000:.3f} mm)")
    for n, pr, by, depth, q in dis[:2 * a.show]:
        print(f"#   configuration {n}: {pr[0]} - {pr[1]}: {by}, depth {depth * 1000:.2f} mm; "
              f"q = {json.dumps([round(x, 6) for x in q.tolist()])}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--mbm", required=True, help="problems as scripts/plan_scenes.py mbm writes them")
    ap.add_argument("--limit", type=int, default=None, help="at most N problems per family")
    ap.add_argument("--families", default=None, help="comma-separated family names (or substrings)")
    ap.add_argument("--server", default="http://127.0.0.1:8090")
    ap.add_argument("--timeout-ms", type=int, default=None, help="the plan's timeout_ms (default: the server's)")
    ap.add_argument("--step", type=float, default=0.01, help="largest joint motion between two checks [rad]")
    ap.add_argument("--urdf", default=DEFAULT_URDF, help="the robot (default: the one the server embeds)")
    ap.add_argument("--description", default=DEFAULT_DESCRIPTION,
                    help="folder with srdf/baxter_manipulation.srdf and the meshes/ the URDF's "
                         "package://example-robot-data/robots/baxter_description/ paths name")
    ap.add_argument("--crosscheck", type=int, default=8,
                    help="configurations on the straight line start-goal compared pair by pair with POST /collision")
    ap.add_argument("--tolerance", type=float, default=1e-4,
                    help="depth [m] below which a contact that one side alone finds is marginal, not a disagreement")
    ap.add_argument("--control", action="store_true",
                    help="re-check the answers without the allowed pairs: each must then collide at its end "
                         "(the fingers around the can), a control that the check finds contacts")
    ap.add_argument("--distances", action="store_true",
                    help="also coal's smallest distance over each answer's samples (about 2 ms a sample), "
                         "beside the answer's clearance")
    ap.add_argument("--random-selfcheck", type=int, default=0, metavar="N",
                    help="first compare coal with POST /collision at N random configurations, no obstacles")
    ap.add_argument("--show", type=int, default=5, help="colliding answers listed per family")
    ap.add_argument("--json", default=None, help="write every problem's record to this file")
    a = ap.parse_args()

    with open(a.mbm) as f:
        problems = json.load(f)
    fams = [f.strip() for f in a.families.split(",")] if a.families else None
    chosen, per = [], {}
    for p in sorted(problems, key=lambda p: (p["family"], p["index"])):
        if fams and not any(f == p["family"] or f in p["family"] for f in fams):
            continue
        if a.limit is not None and per.get(p["family"], 0) >= a.limit:
            continue
        per[p["family"]] = per.get(p["family"], 0) + 1
        chosen.append(p)

    t0 = time.time()
    checker = Checker(a.urdf, a.description)
    robot = get(a.server, "/robot")
    server_links = {link["name"] for link in robot["collision"]["links"]}
    grippers = {s: [x for x in checker.gripper_links(s) if x in server_links] for s in ("left", "right")}
    gripper_side = {x: s for s, xs in grippers.items() for x in xs}
    # The self pairs: ours against the server's (all pairs of links with shapes, minus its disabled).
    disabled = {frozenset((d["a"], d["b"])) for d in robot["collision"]["disabled_pairs"]}
    links = sorted(server_links)
    server_self = {frozenset((x, y)) for i, x in enumerate(links) for y in links[i + 1:]} - disabled
    ours_self = {frozenset(p) for p in checker.self_pairs}
    print(f"# pinocchio {pin.__version__}, coal {coal.__version__}; {checker.urdf}; "
          f"{len(checker.self_pairs)} self link pairs (server: {robot['collision'].get('checked_pairs')}), "
          f"{len(ours_self ^ server_self)} differing; grippers: {grippers['left']} / {grippers['right']}; "
          f"step {a.step} rad; loaded in {time.time() - t0:.1f} s")
    for pr in sorted(map(sorted, ours_self ^ server_self)):
        print(f"#   self pair only in {'coal' if frozenset(pr) in ours_self else 'server'}: {pr[0]} - {pr[1]}")

    if a.random_selfcheck:
        random_selfcheck(a, checker)

    records = []
    for n, p in enumerate(chosen):
        rec = {"family": p["family"], "index": p["index"]}
        records.append(rec)
        start, goal, obstacles = np.array(p["start"], float), np.array(p["goal"], float), p["obstacles"]
        # The grasp: obstacles touching a gripper at the goal, allowed against that whole gripper.
        s, col = post(a.server, "/collision", {"joints": joints(goal), "obstacles": obstacles})
        if s != 200:
            rec.update(status="collision_error", detail=col)
            continue
        obstacle_names = {o["name"] for o in obstacles}
        allowed = set()
        for c in col.get("colliding", []):
            for link, other in ((c["a"], c["b"]), (c["b"], c["a"])):
                if link in gripper_side and other in obstacle_names:
                    allowed |= {(x, other) for x in grippers[gripper_side[link]]}
        allowed = sorted(map(list, allowed))
        rec["allowed_pairs"] = allowed
        body = {"arm": "both", "start": joints(start), "goal": joints(goal), "obstacles": obstacles,
                "allowed_pairs": allowed, "seed": p["index"]}
        if a.timeout_ms is not None:
            body["timeout_ms"] = a.timeout_ms
        t = time.perf_counter()
        s, ans = post(a.server, "/plan", body)
        rec["wall_s"] = time.perf_counter() - t
        world = checker.world(obstacles, allowed)
        # The geometry at the start and the goal, both sides' verdicts.
        ends = {"start": world.contacts(start), "goal": world.contacts(goal)}
        path_world = checker.world(obstacles, []) if a.control else world
        rec["crosscheck"] = crosscheck(a, world, start, goal, obstacles, allowed)
        if s == 422:
            where = json.dumps(ans)
            rec["status"] = "skipped"
            rec["skipped_at"] = [w for w in ("/start", "/goal") if f'"{w}' in where] or ["?"]
            named = server_pairs(ans)
            rec["server_pairs"] = sorted(map(sorted, named))
            coal_at = {w.strip("/"): {frozenset(c[:2]) for c in ends[w.strip("/")]}
                       for w in rec["skipped_at"] if w != "?"}
            rec["disagree"] = [{"at": w, "pair": sorted(pr), "by": "server only"}
                               for w, prs in coal_at.items() for pr in named if pr not in prs]
            if not named:
                rec["server_detail"] = ans
            continue
        if s != 200:
            rec.update(status=f"http_{s}", detail=ans)
            continue
        rec["status"] = ans["status"]
        rec["planning_time_ms"] = ans.get("planning_time_ms", {}).get("total")
        rec["disagree"] = [{"at": w, "pair": [x, y], "depth": d, "kind": k, "by": "coal only"}
                           for w, cs in ends.items() for x, y, d, k in cs]
        if ans["status"] != "solved":
            continue
        pos = np.array([arm_vector(x["left"]) + arm_vector(x["right"]) for x in ans["positions"]], float)
        times = ans.get("times") or [i * ans["dt"] for i in range(len(pos))]
        rec.update(samples=len(pos), waypoints=len(ans.get("waypoints", [])), dt=ans.get("dt"),
                   duration=ans.get("duration"), clearance=ans.get("clearance"))
        rec["start_error"] = float(np.max(np.abs(pos[0] - start)))
        rec["goal_error"] = float(np.max(np.abs(pos[-1] - goal)))
        checks, hits = 0, []
        tc = time.perf_counter()
        for tt, q in dense(pos, times, a.step):
            checks += 1
            for x, y, d, k in path_world.contacts(q):
                hits.append({"t": tt, "pair": [x, y], "depth": d, "kind": k})
        if a.distances:
            dmin = min((world.min_distance(q) + (tt,) for tt, q in zip(times, pos)), key=lambda x: x[0])
            rec["coal_min_distance"] = {"distance": dmin[0], "pair": list(dmin[1]), "t": dmin[2]}
        rec["check_s"] = time.perf_counter() - tc
        rec["checks"] = checks
        rec["contacts"] = hits
        print(f"  {p['family']} {p['index']}: {rec['status']} {rec['wall_s']:.2f} s, {len(pos)} samples, "
              f"{checks} checks, {len(hits)} contacts", file=sys.stderr)

    # Report.
    bad_total = 0
    for fam in sorted({r["family"] for r in records}):
        rs = [r for r in records if r["family"] == fam]
        planned = [r for r in rs if r.get("status") in ("solved", "timeout", "no_solution")]
        solved = [r for r in rs if r.get("status") == "solved"]
        walls = [r["wall_s"] for r in planned]
        bad = [r for r in solved if r["contacts"]]
        bad_total += len(bad)
        def n_kind(kind, bad=bad):
            return sum(any(h["kind"] == kind for h in r["contacts"]) for r in bad)

        other = [r for r in rs if r.get("status") not in ("solved", "timeout", "no_solution", "skipped")]
        print(f"\n{fam}: {len(rs)} problems, {sum(r.get('status') == 'skipped' for r in rs)} skipped "
              f"(start or goal in collision at the server), {len(solved)} solved, "
              f"{sum(r.get('status') == 'timeout' for r in rs)} timeout, "
              f"{sum(r.get('status') == 'no_solution' for r in rs)} no_solution, {len(other)} errors; "
              f"wall median {statistics.median(walls) if walls else float('nan'):.3f} s, "
              f"p95 {percentile(walls, 0.95):.3f} s; "
              f"{sum(r['checks'] for r in solved)} configurations checked; "
              f"{len(bad)} answers with contact (coal: {n_kind('coal')}, inside a fixed mesh: {n_kind('inside')})")
        for r in bad[:a.show]:
            first = {}
            for h in r["contacts"]:
                key = (tuple(h["pair"]), h["kind"])
                if key not in first:
                    first[key] = h
                else:
                    first[key]["depth"] = max(first[key]["depth"], h["depth"])
            print(f"  index {r['index']}: " + "; ".join(
                f"{k[0][0]} - {k[0][1]} ({k[1]}) first at t = {h['t']:.3f} s, depth up to {h['depth'] * 1000:.2f} mm"
                for k, h in list(first.items())[:6]))
        for r in other[:a.show]:
            print(f"  index {r['index']}: {r.get('status')}: {json.dumps(r.get('detail'))[:300]}")
        dm = [r for r in solved if "coal_min_distance" in r]
        if dm:
            lo = min(dm, key=lambda r: r["coal_min_distance"]["distance"])
            print(f"  coal's smallest distance over each answer's samples: median "
                  f"{statistics.median(r['coal_min_distance']['distance'] for r in dm) * 1000:.3f} mm, least "
                  f"{lo['coal_min_distance']['distance'] * 1000:.3f} mm (index {lo['index']}, "
                  f"{' - '.join(lo['coal_min_distance']['pair'])}, t = {lo['coal_min_distance']['t']:.2f} s; "
                  f"its clearance {lo['clearance'] * 1000:.3f} mm); the answers' clearance: median "
                  f"{statistics.median(r['clearance'] for r in dm) * 1000:.3f} mm, least "
                  f"{min(r['clearance'] for r in dm) * 1000:.3f} mm")
        cc = [r["crosscheck"] for r in rs if "crosscheck" in r]
        if cc and sum(c["configurations"] for c in cc):
            cd = [(r, d) for r in rs for d in r.get("crosscheck", {}).get("disagree", [])]
            print(f"  cross-check with POST /collision on the straight lines start-goal: "
                  f"{sum(c['configurations'] for c in cc)} configurations, "
                  f"{sum(c['contacts_both'] for c in cc)} contacts found by both (depths within "
                  f"{max(c['depth_diff_max'] for c in cc) * 1000:.3f} mm), "
                  f"{sum(c['marginal'] for c in cc)} by one alone within {a.tolerance * 1000:g} mm, "
                  f"{len(cd)} disagreements")
            for r, d in cd[:2 * a.show]:
                print(f"    index {r['index']} line point {d['at']}: {d.get('pair')}: {d.get('by')}, "
                      f"depth {d.get('depth', float('nan')) * 1000:.3f} mm {d.get('error', '')}")
        dis = [(r, d) for r in rs for d in r.get("disagree", [])]
        if dis:
            print(f"  geometry disagreements at start/goal ({len(dis)}):")
            for r, d in dis[:2 * a.show]:
                extra = f", depth {d['depth'] * 1000:.2f} mm ({d['kind']})" if "depth" in d else ""
                print(f"    index {r['index']} {d['at']}: {d['pair'][0]} - {d['pair'][1]}: {d['by']}{extra}")
        for r in rs:
            if r.get("status") == "skipped" and "server_detail" in r:
                print(f"  index {r['index']} skipped, no pair named: {json.dumps(r['server_detail'])[:200]}")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(records, f, indent=1, default=float)
    print(f"\n{bad_total} solved answers with a contact; {time.time() - t0:.0f} s in all")
    return 1 if bad_total else 0


if __name__ == "__main__":
    sys.exit(main())
