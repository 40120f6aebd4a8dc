#!/usr/bin/env python3
"""The Baxter SDK's inverse kinematics example, moved from ROS to this service's HTTP API.

On the robot, the SDK's `ik_service_client.py` calls the ROS service
`ExternalTools/<limb>/PositionKinematicsNode/IKService` (baxter_core_msgs/SolvePositionIK) with
one PoseStamped in the `base` frame. This script sends the same request, in the same shape, as
JSON to `POST /ExternalTools/<limb>/PositionKinematicsNode/IKService` and reads the answer as the
SDK script does: `result_type[0]` says which seed gave the solution (0: none), `joints[0]` holds
full joint names and positions, ready for `Limb.move_to_joint_positions`.

What changed from the ROS script: `rospy.ServiceProxy(ns, SolvePositionIK)` became an HTTP POST
(standard library only), the request and response messages are JSON objects with the messages'
field names, and `result_type` is a list of numbers (rospy gave a byte string to unpack).

    python3 examples/sdk_ik_client.py --limb left [--url http://127.0.0.1:8080] [--token T]

Exit status 0 when a valid solution was found, 1 otherwise.
"""

import argparse
import json
import sys
import time
import urllib.error
import urllib.request

# The SDK's constants (baxter_core_msgs/SolvePositionIK).
SEED_AUTO, SEED_USER, SEED_CURRENT, SEED_NS_MAP = 0, 1, 2, 3
RESULT_INVALID = 0

# The poses of the SDK example, one per limb: the gripper endpoint in the base frame.
POSES = {
    "left": {
        "position": {"x": 0.657579481614, "y": 0.851981417433, "z": 0.0388352386502},
        "orientation": {"x": -0.366894936773, "y": 0.885980397775, "z": 0.108155782462, "w": 0.262162481772},
    },
    "right": {
        "position": {"x": 0.656982770038, "y": -0.852598021641, "z": 0.0388609422173},
        "orientation": {"x": 0.367048116303, "y": 0.885911751787, "z": -0.108908281936, "w": 0.261868353356},
    },
}


def header(frame_id):
    """A std_msgs/Header stamped now."""
    now = time.time()
    return {"seq": 0, "stamp": {"secs": int(now), "nsecs": int((now % 1) * 1e9)}, "frame_id": frame_id}


def solve_position_ik(url, limb, request, token=None):
    """Calls the SDK-shaped IK service; returns the response object."""
    ns = f"/ExternalTools/{limb}/PositionKinematicsNode/IKService"
    headers = {"content-type": "application/json"}
    if token:
        headers["authorization"] = f"Bearer {token}"
    req = urllib.request.Request(url.rstrip("/") + ns, data=json.dumps(request).encode(), headers=headers)
    with urllib.request.urlopen(req, timeout=10) as answer:
        return json.load(answer)


def ik_test(url, limb, token=None):
    request = {
        "pose_stamp": [{"header": header("base"), "pose": POSES[limb]}],
        "seed_angles": [],
        "seed_mode": SEED_AUTO,
    }
    print(f"Requesting IK solution for limb {limb}")
    print("IK pose:", json.dumps(POSES[limb]))
    try:
        resp = solve_position_ik(url, limb, request, token)
    except urllib.error.HTTPError as e:
        print(f"Service call failed: HTTP {e.code}: {e.read().decode(errors='replace')}", file=sys.stderr)
        return 1
    except urllib.error.URLError as e:
        print(f"Service call failed: {e.reason}", file=sys.stderr)
        return 1

    # result_type[i] is the kind of seed that gave a valid solution for pose i, or RESULT_INVALID.
    seed_kind = resp["result_type"][0]
    if seed_kind != RESULT_INVALID:
        seed_str = {
            SEED_USER: "User Provided Seed",
            SEED_CURRENT: "Current Joint Angles",
            SEED_NS_MAP: "Nullspace Setpoints",
        }.get(seed_kind, "None")
        print(f"SUCCESS - Valid Joint Solution Found from Seed Type: {seed_str}")
        # Formatted as the SDK's Limb API takes joint positions: {name: angle}.
        limb_joints = dict(zip(resp["joints"][0]["name"], resp["joints"][0]["position"]))
        print("IK Joint Solution:", json.dumps(limb_joints))
        return 0
    print("INVALID POSE - No Valid Joint Solution Found.")
    return 1


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("-l", "--limb", choices=["left", "right"], required=True, help="the limb to test")
    parser.add_argument("--url", default="http://127.0.0.1:8080", help="the service (default %(default)s)")
    parser.add_argument("--token", default=None, help="bearer token, when the server requires one")
    args = parser.parse_args()
    return ik_test(args.url, args.limb, args.token)


if __name__ == "__main__":
    sys.exit(main())
