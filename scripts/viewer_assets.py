#!/usr/bin/env python3
"""Builds the viewer's robot assets from the Baxter description's COLLADA meshes.

Reads the URDF (src/model/baxter.urdf, the embedded model) and the meshes of a
baxter_description directory (BSD; the one this project was given sits at
../shared/reference/baxter_description beside the repository), and writes

  src/viewer/assets/robot/robot.glb   one glTF mesh per COLLADA file, decimated, in that
                                      file's own frame (metres), nodes named by the mesh key
  src/viewer/assets/robot/robot.json  every visual of the URDF: the frame it moves with
                                      ("base", "left:s0" ... "left:w2", "left:hand", same for
                                      right), its pose in that frame (4x4, row-major) and its
                                      geometry (a mesh key, or a box, cylinder or sphere)
  src/viewer/assets/robot/LICENSE     the description's licence

The frames are the API's: "<arm>:<joint>" is the joint's child link frame that POST /fk with
"links": true answers (named s0 ... w2, then hand), and "head" the head_pan joint's child link
frame (the head and screen turn in it; robot.json gives that joint's origin and axis, so that the
page places the frame at any head_pan). The gripper fingers are taken at 0.

The triangle budget (--budget, default 30,000; the issue's ceiling is 100,000) counts triangles
as drawn: a mesh used by both arms counts twice. 30,000 because software rendering (SwiftShader)
is bound by triangles, not pixels: a frame of the 95,000-triangle set took about twice as long as
one of 40,000, and 30,000 took about 7 ms less per slider move than 40,000 (halving the pixels
changed little); below that the torso's facets turn spiky. Offline; needs numpy, trimesh, pycollada and fast-simplification
(scripts/viewer_assets.requirements.txt). Run from the repository root:

  python3 scripts/viewer_assets.py --description ../shared/reference/baxter_description
"""

import argparse
import json
import math
import os
import shutil
import sys
import xml.etree.ElementTree as ET

import numpy as np
import trimesh
import fast_simplification

ARM_JOINTS = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"]
# Meshes that matter less to the eye: they get a smaller share of the budget.
WEIGHT = {"PEDESTAL": 0.3, "base_link": 1.6, "H0": 2.5, "H1": 1.5}
MIN_FACES = 200


def rpy_matrix(r, p, y):
    """Fixed-axis XYZ roll-pitch-yaw as in ROS: R = Rz(y) Ry(p) Rx(r)."""
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def origin_matrix(el):
    """The 4x4 pose of an URDF <origin> element (identity when absent)."""
    m = np.eye(4)
    if el is None:
        return m
    xyz = [float(v) for v in el.get("xyz", "0 0 0").split()]
    rpy = [float(v) for v in el.get("rpy", "0 0 0").split()]
    m[:3, :3] = rpy_matrix(*rpy)
    m[:3, 3] = xyz
    return m


def anchors(root):
    """Link name -> API frame name for the links that move on their own."""
    out = {}
    for arm in ("left", "right"):
        for j in root.findall("joint"):
            name = j.get("name")
            for k in ARM_JOINTS:
                if name == f"{arm}_{k}":
                    out[j.find("child").get("link")] = f"{arm}:{k}"
        hand = root.find(f"joint[@name='{arm}_hand_joint']")
        if hand is not None:
            out[hand.find("child").get("link")] = f"{arm}:hand"
    head = root.find("joint[@name='head_pan']")
    if head is not None:
        out[head.find("child").get("link")] = "head"
    return out


def link_placements(root):
    """Link name -> (frame, x_frame_link) for every link, walking up fixed chains."""
    parent = {}
    for j in root.findall("joint"):
        parent[j.find("child").get("link")] = (j.find("parent").get("link"), origin_matrix(j.find("origin")))
    moving = anchors(root)
    out = {}
    for link in root.findall("link"):
        name = link.get("name")
        x = np.eye(4)
        cur = name
        while cur not in moving and cur in parent:
            p, x_p_cur = parent[cur]
            x = x_p_cur @ x
            cur = p
        out[name] = (moving.get(cur, "base"), x)
    return out


def mesh_key(filename):
    return os.path.splitext(os.path.basename(filename))[0]


def load_mesh(path):
    scene = trimesh.load(path, force="scene")
    mesh = trimesh.util.concatenate(scene.dump())
    mesh.merge_vertices()
    return mesh


def decimate(mesh, target):
    faces = len(mesh.faces)
    if faces <= target:
        return mesh
    v, f = fast_simplification.simplify(
        np.asarray(mesh.vertices, dtype=np.float32), np.asarray(mesh.faces, dtype=np.int32), 1.0 - target / faces
    )
    out = trimesh.Trimesh(vertices=v, faces=f, process=True)
    out.remove_unreferenced_vertices()
    return out


def color_of(visual, materials):
    mat = visual.find("material")
    if mat is None:
        return [0.6, 0.6, 0.6, 1.0]
    c = mat.find("color")
    if c is None:
        c = materials.get(mat.get("name"))
    if c is None:
        return [0.6, 0.6, 0.6, 1.0]
    return [float(v) for v in c.get("rgba").split()]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--description", required=True, help="baxter_description directory (meshes/, LICENSE)")
    ap.add_argument("--urdf", default="src/model/baxter.urdf")
    ap.add_argument("--out", default="src/viewer/assets/robot")
    ap.add_argument("--budget", type=int, default=30_000, help="triangles drawn in all")
    args = ap.parse_args()

    root = ET.parse(args.urdf).getroot()
    materials = {m.get("name"): m.find("color") for m in root.findall("material")}
    placements = link_placements(root)

    visuals = []
    uses = {}
    files = {}
    for link in root.findall("link"):
        name = link.get("name")
        frame, x_frame_link = placements[name]
        for vis in link.findall("visual"):
            x_frame_visual = x_frame_link @ origin_matrix(vis.find("origin"))
            geom = vis.find("geometry")[0]
            item = {
                "link": name,
                "frame": frame,
                "x_frame_visual": [round(float(v), 9) for v in x_frame_visual.flatten()],
                "color": color_of(vis, materials),
            }
            if geom.tag == "mesh":
                rel = geom.get("filename").split("/meshes/", 1)[1]
                key = mesh_key(rel)
                files[key] = rel
                uses[key] = uses.get(key, 0) + 1
                item["geometry"] = {"type": "mesh", "mesh": key}
            elif geom.tag == "box":
                item["geometry"] = {"type": "box", "size": [float(v) for v in geom.get("size").split()]}
            elif geom.tag == "cylinder":
                item["geometry"] = {
                    "type": "cylinder",
                    "radius": float(geom.get("radius")),
                    "length": float(geom.get("length")),
                }
            elif geom.tag == "sphere":
                r = float(geom.get("radius"))
                if r < 0.002:  # markers of the collision-only head spheres: nothing to see
                    continue
                item["geometry"] = {"type": "sphere", "radius": r}
            else:
                continue
            visuals.append(item)

    meshes = {k: load_mesh(os.path.join(args.description, "meshes", rel)) for k, rel in sorted(files.items())}
    shipped = sum(len(m.faces) * uses[k] for k, m in meshes.items())
    # One ratio for all, found by bisection so that the drawn total meets the budget.
    lo, hi = 0.0, 1.0
    for _ in range(40):
        mid = (lo + hi) / 2
        drawn = sum(
            max(MIN_FACES, int(len(m.faces) * mid * WEIGHT.get(k, 1.0))) * uses[k] for k, m in meshes.items()
        )
        lo, hi = (mid, hi) if drawn <= args.budget else (lo, mid)
    # Decimation lands near, not on, each target: shrink the ratio until the total fits.
    for _ in range(20):
        scene = trimesh.Scene()
        drawn = 0
        report = []
        for k, m in meshes.items():
            d = decimate(m, max(MIN_FACES, int(len(m.faces) * lo * WEIGHT.get(k, 1.0))))
            drawn += len(d.faces) * uses[k]
            scene.add_geometry(d, geom_name=k, node_name=k)
            report.append(f"{k:28s} {len(m.faces):6d} -> {len(d.faces):6d} triangles, drawn x{uses[k]}")
        if drawn <= args.budget:
            break
        lo *= 0.97
    print("\n".join(report))
    print(f"triangles drawn: {shipped} as shipped -> {drawn} (budget {args.budget})")
    if drawn > args.budget:
        sys.exit(f"over budget: {drawn} > {args.budget}")

    os.makedirs(args.out, exist_ok=True)
    glb = trimesh.exchange.gltf.export_glb(scene, include_normals=False)
    with open(os.path.join(args.out, "robot.glb"), "wb") as f:
        f.write(glb)
    # Links with collision shapes but no visual (the collision model names them in its answers)
    # are drawn by the nearest ancestor that has one, through fixed joints in the same frame.
    parent = {j.find("child").get("link"): j.find("parent").get("link") for j in root.findall("joint")}
    seen = {v["link"] for v in visuals}
    aliases = {}
    for link in root.findall("link"):
        name = link.get("name")
        if name in seen or link.find("collision") is None:
            continue
        cur = name
        while cur in parent and cur not in seen:
            cur = parent[cur]
        if cur in seen:
            aliases[name] = cur
    manifest = {
        "source": "baxter_description (Rethink Robotics, BSD; see LICENSE)",
        "frames": "base, <arm>:s0 ... <arm>:w2 (the joint's child link frame), <arm>:hand, head",
        "matrix_layout": "row-major 4x4, x_frame_visual: the visual's pose in its frame, metres",
        "triangles_drawn": drawn,
        "visuals": visuals,
        "aliases": aliases,
    }
    head = root.find("joint[@name='head_pan']")
    if head is not None:
        # The head frame in the base frame is x_base_parent · x_parent_joint · Rot(axis, head_pan).
        parent_frame, x_base_parent = placements[head.find("parent").get("link")]
        x_base_joint = x_base_parent @ origin_matrix(head.find("origin"))
        limit = head.find("limit")
        manifest["head"] = {
            "joint": "head_pan",
            "frame": parent_frame,
            "x_frame_joint": [round(float(v), 9) for v in x_base_joint.flatten()],
            "axis": [float(v) for v in head.find("axis").get("xyz").split()],
            "lower": float(limit.get("lower")),
            "upper": float(limit.get("upper")),
        }
    with open(os.path.join(args.out, "robot.json"), "w") as f:
        json.dump(manifest, f, indent=1)
        f.write("\n")
    shutil.copyfile(os.path.join(args.description, "LICENSE"), os.path.join(args.out, "LICENSE"))
    print(f"robot.glb {len(glb)} bytes, {len(visuals)} visuals")


if __name__ == "__main__":
    main()
