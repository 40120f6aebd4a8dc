"""The generated Python client (clients/python) against a running server.

Every operation of the OpenAPI document is called through the typed client, and each answer is
checked for content: poses, Jacobians and dynamics against the Pinocchio reference vectors of
tests/fixtures/vectors, IK solutions against FK, inverse problems against their forward ones.
`test_every_operation_is_exercised` fails when the document gains an operation that no test here
calls (or loses one that a test still claims), so a new endpoint needs a test before CI passes.

Run by scripts/client.sh, which starts the server and sets BAXTER_URL and BAXTER_TOKEN.
"""

import json
import os
import pathlib
import re
import subprocess
import sys

import pytest

from baxter_kinematics_client import AuthenticatedClient
from baxter_kinematics_client import models as m
from baxter_kinematics_client.api.collision import collision
from baxter_kinematics_client.api.dynamics import dynamics, simulate
from baxter_kinematics_client.api.kinematics import calibrate, fk, ik, jacobian, velocity, workspace
from baxter_kinematics_client.api.model import robot
from baxter_kinematics_client.api.operations import healthz, metrics, readyz
from baxter_kinematics_client.api.sdk import ik_service
from baxter_kinematics_client.api.streaming import ws
from baxter_kinematics_client.api.trajectories import plan, trajectory

REPO = pathlib.Path(__file__).resolve().parents[2]
VECTORS = REPO / "tests" / "fixtures" / "vectors"
JOINTS = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"]

# (METHOD, path) -> the test that exercises it; filled by @covers at import time.
COVERED: dict[tuple[str, str], str] = {}


def covers(method: str, path: str):
    def register(test):
        key = (method.upper(), path)
        assert key not in COVERED, f"{key} is claimed by {COVERED[key]} and {test.__name__}"
        COVERED[key] = test.__name__
        return test

    return register


@pytest.fixture(scope="session")
def client():
    url = os.environ.get("BAXTER_URL", "http://127.0.0.1:8080")
    token = os.environ.get("BAXTER_TOKEN", "")
    with AuthenticatedClient(base_url=url, token=token, raise_on_unexpected_status=True, timeout=60.0) as c:
        yield c


@pytest.fixture(scope="session")
def reference():
    """Pinocchio's reference samples, per arm."""
    return {arm: json.loads((VECTORS / f"baxter_{arm}_arm_ref.json").read_text())["samples"] for arm in ("left", "right")}


def ok(answer, cls):
    """The typed answer, or a failure that shows the problem+json the server sent."""
    assert not isinstance(answer, m.Problem), f"expected {cls.__name__}, got a problem: {answer.to_dict()}"
    assert isinstance(answer, cls), f"expected {cls.__name__}, got {type(answer).__name__}"
    return answer


def vec(joints_out) -> list[float]:
    """A JointsOut (keyed by short name) as a list in chain order."""
    return [getattr(joints_out, k) for k in JOINTS]


def close(a, b, tol, what=""):
    a, b = list(a), list(b)
    assert len(a) == len(b), f"{what}: lengths {len(a)} and {len(b)}"
    worst = max((abs(x - y) for x, y in zip(a, b)), default=0.0)
    assert worst <= tol, f"{what}: off by {worst:.3g} (tolerance {tol:g})\n  got      {a}\n  expected {b}"


def rotation_of(pose) -> list[float]:
    return [v for row in pose.rotation for v in row]


def quaternion_rotation(q) -> list[float]:
    x, y, z, w = q.x, q.y, q.z, q.w
    return [
        1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),
        2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
        2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y),
    ]  # fmt: skip


def matvec(a, x):
    return [sum(r[k] * x[k] for k in range(len(x))) for r in a]


def pose_in(pose) -> m.PoseIn:
    """An output pose as an IK target (position and quaternion)."""
    return m.PoseIn(
        position=m.Position(x=pose.position.x, y=pose.position.y, z=pose.position.z),
        orientation=m.Quaternion(x=pose.orientation.x, y=pose.orientation.y, z=pose.orientation.z, w=pose.orientation.w),
    )


def limits_of(client, arm):
    answer = ok(robot.sync(client=client), m.RobotResponse)
    arm_info = getattr(answer.arms, arm)
    return [(j.lower, j.upper) for j in arm_info.joints], [j.velocity for j in arm_info.joints]


# --- operations -----------------------------------------------------------------------------


@covers("GET", "/healthz")
def test_healthz(client):
    assert ok(healthz.sync(client=client), m.Health).status == "ok"


@covers("GET", "/readyz")
def test_readyz(client):
    assert ok(readyz.sync(client=client), m.Health).status == "ok"


@covers("GET", "/metrics")
def test_metrics_count_the_requests_made(client, reference):
    def fk_count(text):
        found = re.search(r'^http_requests_total\{method="POST",route="/fk",status="200"\} (\d+)$', text, re.M)
        return int(found.group(1)) if found else 0

    before = fk_count(metrics.sync(client=client))
    for _ in range(3):
        ok(fk.sync(client=client, body=m.FkRequest(joints=reference["left"][0]["q"])), m.FkSingleResponse)
    text = metrics.sync(client=client)
    assert isinstance(text, str) and "# TYPE http_requests_total counter" in text
    assert fk_count(text) == before + 3


# --- the model ------------------------------------------------------------------------------


@covers("GET", "/robot")
def test_robot_describes_both_arms(client, reference):
    answer = ok(robot.sync(client=client), m.RobotResponse)
    assert answer.joint_names == JOINTS
    assert answer.base_frame == "base"
    for arm in ("left", "right"):
        joints = getattr(answer.arms, arm).joints
        assert [j.name for j in joints] == JOINTS
        assert [j.full_name for j in joints] == [f"{arm}_{k}" for k in JOINTS]
        assert all(j.lower < j.upper and j.velocity > 0 and j.effort > 0 for j in joints)
        # Every reference sample was drawn inside these limits.
        for s in reference[arm][:20]:
            assert all(j.lower <= v <= j.upper for j, v in zip(joints, s["q"]))
    assert [r.joint for r in answer.dh.paper] == JOINTS
    assert len(answer.dh.exact) == 7
    # The seed paper's table: 270.35 mm from the shoulder to S1 and 69 mm offsets (its lengths).
    assert answer.dh.paper[0].d == pytest.approx(0.27035) and answer.dh.paper[0].a == pytest.approx(0.069)


# --- collision ------------------------------------------------------------------------------


@covers("POST", "/collision")
def test_collision_agrees_with_the_reference(client):
    """The whole robot's self-collision against Pinocchio + coal (tests/fixtures/vectors/collision.json)."""
    samples = json.loads((VECTORS / "collision.json").read_text())["samples"]
    for s in samples[3:13]:
        body = m.CollisionRequest.from_dict({"joints": {"left": s["left"], "right": s["right"]}, "distances": True})
        answer = collision.sync(client=client, body=body)
        assert not isinstance(answer, m.Problem), answer.to_dict()
        got = answer.to_dict()
        assert got["in_collision"] == s["in_collision"], (s, got)
        pairs = {"|".join(sorted((c["a"], c["b"]))) for c in got["colliding"]}
        assert pairs == {"|".join(sorted(p.split("|"))) for p in s["colliding"]}, (pairs, s["colliding"])
        if not s["in_collision"]:
            assert abs(got["min_distance"] - s["min_distance"]) <= 1e-3, (got["min_distance"], s["min_distance"])
    # The SDK's tucked pose collides on the URDF's collision geometry; a batch answers in order.
    tucked = {"left": [-1.0, -2.07, 3.0, 2.55, 0.0, 0.01, 0.0], "right": [1.0, -2.07, -3.0, 2.55, -0.0, 0.01, 0.0]}
    batch = collision.sync(client=client, body=m.CollisionRequest.from_dict({"configurations": [tucked, {}]}))
    assert not isinstance(batch, m.Problem), batch.to_dict()
    results = batch.to_dict()["results"]
    assert [r["in_collision"] for r in results] == [True, False], results


# --- kinematics -----------------------------------------------------------------------------


@covers("POST", "/fk")
def test_fk_matches_the_reference_poses(client, reference):
    for arm in ("left", "right"):
        samples = reference[arm][:5]
        for s in samples:
            answer = ok(fk.sync(client=client, body=m.FkRequest(arm=m.ArmSelection(arm), joints=s["q"], links=True)), m.FkSingleResponse)
            t = s["T_torso_hand"]
            p = answer.pose.position
            close([p.x, p.y, p.z], [t[0][3], t[1][3], t[2][3]], 1e-9, f"{arm} hand position")
            close(rotation_of(answer.pose), [t[r][c] for r in range(3) for c in range(3)], 1e-9, f"{arm} hand rotation")
            close(quaternion_rotation(answer.pose.orientation), rotation_of(answer.pose), 1e-9, "quaternion vs rotation")
            assert [link.name for link in answer.links] == JOINTS + ["hand"]
            hand = answer.links[-1].pose.position
            close([hand.x, hand.y, hand.z], [p.x, p.y, p.z], 1e-12, "links: hand")
        # A batch answers every configuration in order, as the single requests do.
        batch = ok(fk.sync(client=client, body=m.FkRequest(arm=m.ArmSelection(arm), configurations=[s["q"] for s in samples])), m.FkBatchResponse)
        assert len(batch.results) == len(samples)
        for s, r in zip(samples, batch.results):
            t = s["T_torso_hand"]
            close([r.pose.position.x, r.pose.position.y, r.pose.position.z], [t[0][3], t[1][3], t[2][3]], 1e-9, "batch")


@covers("POST", "/ik")
def test_ik_solutions_reach_the_target(client, reference):
    limits, _ = limits_of(client, "left")
    for s in reference["left"][:4]:
        target = ok(fk.sync(client=client, body=m.FkRequest(joints=s["q"])), m.FkSingleResponse).pose
        answer = ok(ik.sync(client=client, body=m.IkRequest(target=pose_in(target), solutions=2)), m.IkSingleResponse)
        assert answer.status == m.IkStatusName.SOLVED, answer.to_dict()
        assert 1 <= len(answer.solutions) <= 2
        for sol in answer.solutions:
            q = vec(sol.joints)
            assert all(lo - 1e-9 <= v <= hi + 1e-9 for (lo, hi), v in zip(limits, q))
            assert sol.position_error <= 1e-6 and sol.orientation_error <= 1e-6
            reached = ok(fk.sync(client=client, body=m.FkRequest(joints=q)), m.FkSingleResponse).pose
            close([reached.position.x, reached.position.y, reached.position.z],
                  [target.position.x, target.position.y, target.position.z], 1e-6, "FK(IK) position")
            close(rotation_of(reached), rotation_of(target), 1e-5, "FK(IK) rotation")
        distances = [sol.distance_from_seed for sol in answer.solutions]
        assert distances == sorted(distances)
    # Out of reach: HTTP 200 with no solution and the closest pose reached.
    far = m.PoseIn(position=m.Position(x=3.0, y=3.0, z=3.0), rpy=m.Rpy(roll=0.0, pitch=0.0, yaw=0.0))
    answer = ok(ik.sync(client=client, body=m.IkRequest(target=far)), m.IkSingleResponse)
    assert answer.status in (m.IkStatusName.NO_SOLUTION, m.IkStatusName.TIMEOUT)
    assert answer.solutions == []
    assert answer.closest.position_error > 1.0


@covers("POST", "/jacobian")
def test_jacobian_matches_the_reference(client, reference):
    for arm in ("left", "right"):
        for s in reference[arm][:3]:
            answer = ok(jacobian.sync(client=client, body=m.JacobianRequest(arm=m.ArmSelection(arm), joints=s["q"])),
                        m.JacobianSingleResponse)
            assert len(answer.jacobian) == 6 and all(len(row) == 7 for row in answer.jacobian)
            close([v for row in answer.jacobian for v in row], [v for row in s["J_hand_lwa"] for v in row], 1e-9,
                  f"{arm} Jacobian")
            assert answer.rank == 6
            sv = answer.singular_values
            assert sv == sorted(sv, reverse=True) and sv[-1] > 0


@covers("POST", "/velocity")
def test_velocity_forward_and_inverse_agree_with_the_jacobian(client, reference):
    s = reference["left"][1]
    twist = ok(velocity.sync(client=client, body=m.VelocityRequest(joints=s["q"], joint_velocities=s["qd"])),
               m.VelocitySingleResponse).twist
    expected = matvec(s["J_hand_lwa"], s["qd"])
    close([twist.linear.x, twist.linear.y, twist.linear.z, twist.angular.x, twist.angular.y, twist.angular.z],
          expected, 1e-9, "forward twist = J qd")
    wanted = m.TwistDto(linear=m.Xyz(x=0.05, y=-0.02, z=0.01), angular=m.Xyz(x=0.0, y=0.1, z=0.0))
    inverse = ok(velocity.sync(client=client, body=m.VelocityRequest(joints=s["q"], twist=wanted)), m.VelocitySingleResponse)
    qd = vec(inverse.joint_velocities)
    close(matvec(s["J_hand_lwa"], qd), [0.05, -0.02, 0.01, 0.0, 0.1, 0.0], 1e-6, "J (inverse joint velocities)")
    a = inverse.achieved_twist
    close([a.linear.x, a.linear.y, a.linear.z, a.angular.x, a.angular.y, a.angular.z], [0.05, -0.02, 0.01, 0.0, 0.1, 0.0],
          1e-6, "achieved twist")


@covers("POST", "/workspace")
def test_workspace_sampling_is_reproducible_and_holds_reached_points(client, reference):
    body = m.WorkspaceRequest(samples=20000, seed=3, query=[m.Position(x=3.0, y=0.0, z=0.0)])
    first = ok(workspace.sync(client=client, body=body), m.WorkspaceResponse)
    again = ok(workspace.sync(client=client, body=body), m.WorkspaceResponse)
    assert first.status == m.WorkspaceStatus.COMPLETE and first.samples == 20000
    assert first.to_dict() == again.to_dict(), "the same seed gives the same answer"
    box = first.bounding_box
    assert box.min_.x < box.max_.x and box.min_.y < box.max_.y and box.min_.z < box.max_.z
    assert first.volume > 0.1  # m³: Baxter's arm sweeps roughly a metre-sized region
    assert first.query[0].reachable is False  # 3 m away is out of reach
    # A hand position FK gives lies in the sampled box (inflated by one voxel edge).
    edge = 0.1
    for s in reference["left"][:10]:
        t = s["T_torso_hand"]
        p = [t[0][3], t[1][3], t[2][3]]
        assert box.min_.x - edge <= p[0] <= box.max_.x + edge
        assert box.min_.y - edge <= p[1] <= box.max_.y + edge
        assert box.min_.z - edge <= p[2] <= box.max_.z + edge


# --- dynamics and motion --------------------------------------------------------------------


@covers("POST", "/dynamics")
def test_dynamics_match_the_reference(client, reference):
    for s in reference["left"][:3]:
        inverse = ok(dynamics.sync(client=client, body=m.DynamicsRequest(
            joints=s["q"], joint_velocities=s["qd"], joint_accelerations=s["qdd"],
            include=[m.IncludeTerm.GRAVITY_TORQUES, m.IncludeTerm.MASS_MATRIX])), m.DynamicsSingleResponse)
        close(vec(inverse.torques), s["tau_rnea"], 1e-8, "RNEA torques")
        close(vec(inverse.gravity_torques), s["g"], 1e-8, "gravity torques")
        close([v for row in inverse.mass_matrix for v in row], [v for row in s["M"] for v in row], 1e-8, "mass matrix")
        forward = ok(dynamics.sync(client=client, body=m.DynamicsRequest(
            joints=s["q"], joint_velocities=s["qd"], torques=s["tau_in"])), m.DynamicsSingleResponse)
        got, want = vec(forward.joint_accelerations), s["qdd_aba"]
        close([g / max(1.0, abs(w)) for g, w in zip(got, want)], [w / max(1.0, abs(w)) for w in want], 1e-7, "ABA")


@covers("POST", "/trajectory")
def test_trajectory_goes_through_its_waypoints_within_limits(client):
    a = [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0]
    b = [0.6, -0.3, 0.2, 1.2, -0.4, 1.0, 0.5]
    _, velocity_limits = limits_of(client, "left")
    answer = ok(trajectory.sync(client=client, body=m.TrajectoryRequest(waypoints=[a, b], dt=0.01)), m.TrajectoryResponse)
    close(vec(answer.positions[0]), a, 1e-12, "start")
    close(vec(answer.positions[-1]), b, 1e-9, "end")
    close(vec(answer.velocities[0]), [0.0] * 7, 1e-9, "starts at rest")
    close(vec(answer.velocities[-1]), [0.0] * 7, 1e-9, "ends at rest")
    assert answer.times[0] == 0.0 and answer.times[-1] == pytest.approx(answer.duration)
    assert all(t1 > t0 for t0, t1 in zip(answer.times, answer.times[1:]))
    assert answer.waypoint_times[-1] == pytest.approx(answer.duration)
    assert answer.within_limits is True
    for sample in answer.velocities:
        assert all(abs(v) <= lim * (1 + 1e-9) for v, lim in zip(vec(sample), velocity_limits))
    assert max(abs(v) for v in vec(answer.peak_velocity)) > 0


@covers("POST", "/plan")
def test_plan_goes_around_a_post_and_every_sample_is_free(client):
    start = [-0.3, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0]
    goal = [0.9, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0]
    post = {"name": "post", "shape": "box", "size": {"x": 0.12, "y": 0.12, "z": 0.7},
            "pose": {"position": {"x": 0.44, "y": 0.97, "z": 0.22}}}
    body = m.PlanRequest.from_dict({"arm": "left", "start": start, "goal": goal, "obstacles": [post], "seed": 1})
    answer = plan.sync(client=client, body=body)
    assert answer is not None and not isinstance(answer, m.Problem), answer
    d = answer.to_dict()
    assert d["status"] == "solved", d
    assert d["path_length"] > max(abs(a - b) for a, b in zip(start, goal))
    positions = d["positions"]  # the timed motion's samples, keyed by joint (untyped: flattened in)
    row = lambda p: [p[k] for k in JOINTS] if isinstance(p, dict) else list(p)
    close(row(positions[0]), start, 1e-9, "start")
    close(row(positions[-1]), goal, 1e-9, "goal")
    assert len(d["times"]) == len(positions) and d["within_limits"] is True
    # Every sample is free: the collision endpoint says so too.
    check = m.CollisionRequest.from_dict({"configurations": [{"left": row(p)} for p in positions], "obstacles": [post]})
    checked = collision.sync(client=client, body=check)
    assert not isinstance(checked, m.Problem), checked.to_dict()
    results = checked.to_dict()["results"]
    assert len(results) == len(positions) and not any(r["in_collision"] for r in results), results


@covers("POST", "/simulate")
def test_simulation_holds_still_under_gravity_compensation_and_falls_without(client):
    q = [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0]
    held = ok(simulate.sync(client=client, body=m.SimulateRequest(
        joints=q, duration=0.2, control=m.ControlName.GRAVITY_COMPENSATION)), m.SimulateResponse)
    assert held.integrator == "rk4" and held.times[-1] == pytest.approx(0.2)
    close(vec(held.positions[-1]), q, 1e-6, "gravity compensation holds the arm")
    close(vec(held.velocities[-1]), [0.0] * 7, 1e-5, "at rest")
    free = ok(simulate.sync(client=client, body=m.SimulateRequest(
        joints=q, duration=0.2, control=m.ControlName.NONE)), m.SimulateResponse)
    moved = max(abs(x - y) for x, y in zip(vec(free.positions[-1]), q))
    assert moved > 1e-3, "without torques the arm falls"
    # No friction and no torque: the energy is conserved by RK4 to a small drift.
    assert max(free.energy) - min(free.energy) < 1e-3 * max(1.0, abs(free.energy[0]))


@covers("POST", "/calibrate")
def test_calibration_recovers_encoder_offsets_and_its_patch_moves_fk(client):
    import random

    rnd = random.Random(5)
    bounds, _ = limits_of(client, "left")
    true_offsets = [0.0015, -0.0010, 0.0008, -0.0012, 0.0005, -0.0007, 0.0004]
    marker = {"x": 0.02, "y": -0.01, "z": 0.06}
    tool = m.PoseIn(position=m.Position(**marker), orientation=m.Quaternion(x=0.0, y=0.0, z=0.0, w=1.0))
    measurements = []
    for _ in range(40):
        q = [lo + 0.1 * (hi - lo) + 0.8 * (hi - lo) * rnd.random() for lo, hi in bounds]
        actual = [a + d for a, d in zip(q, true_offsets)]
        pose = ok(fk.sync(client=client, body=m.FkRequest(joints=actual, tool=tool)), m.FkSingleResponse).pose
        measurements.append({"joints": q, "position": {"x": pose.position.x, "y": pose.position.y, "z": pose.position.z}})
    body = m.CalibrateRequest.from_dict({"arm": "left", "measurements": measurements, "point": marker})
    answer = ok(calibrate.sync(client=client, body=body), m.CalibrateResponse).to_dict()
    found = {p["name"]: p["value"] for p in answer["parameters"]}
    close([found[f"{k}_offset"] for k in JOINTS], true_offsets, 1e-6, "the encoder offsets found")
    assert answer["residual_rms"]["after"] < 1e-7 < answer["residual_rms"]["before"], answer["residual_rms"]
    # The calibrated arm, sent back as `calibration`, predicts the measured positions.
    for meas in measurements[:5]:
        fk_body = m.FkRequest.from_dict({"joints": meas["joints"], "tool": tool.to_dict(), "calibration": answer["model_patch"]})
        pose = ok(fk.sync(client=client, body=fk_body), m.FkSingleResponse).pose
        p = meas["position"]
        close([pose.position.x, pose.position.y, pose.position.z], [p["x"], p["y"], p["z"]], 1e-7, "FK of the calibrated arm")


# --- streaming and the SDK's shape ------------------------------------------------------------


@covers("GET", "/ws")
def test_ws_stream_answers_every_op_in_order_and_tracks_ik(client, reference):
    import websocket  # websocket-client (PyPI)

    # Through the typed client, a plain GET is not an upgrade: a 400 problem.
    plain = ws.sync_detailed(client=client)
    assert plain.status_code == 400 and isinstance(plain.parsed, m.Problem)
    assert "WebSocket" in plain.parsed.detail
    url = os.environ.get("BAXTER_URL", "http://127.0.0.1:8080").replace("http://", "ws://") + "/ws"
    token = os.environ.get("BAXTER_TOKEN", "")
    stream = websocket.create_connection(url, header=[f"Authorization: Bearer {token}"] if token else [], timeout=30)
    try:
        s = reference["left"][0]
        t = s["T_torso_hand"]
        messages = [
            {"id": 1, "op": "fk", "body": {"joints": s["q"]}},
            {"id": "j", "op": "jacobian", "body": {"joints": s["q"]}},
            {"id": 3, "op": "dynamics", "body": {"joints": s["q"], "joint_velocities": s["qd"], "joint_accelerations": s["qdd"]}},
            {"id": 4, "op": "nope", "body": {}},
        ]
        for msg in messages:  # pipelined: all sent before any answer is read
            stream.send(json.dumps(msg))
        answers = [json.loads(stream.recv()) for _ in messages]
        assert [a["id"] for a in answers] == [1, "j", 3, 4]
        assert [a["status"] for a in answers] == [200, 200, 200, 422]
        p = answers[0]["body"]["pose"]["position"]
        close([p["x"], p["y"], p["z"]], [t[0][3], t[1][3], t[2][3]], 1e-9, "ws fk")
        close([v for row in answers[1]["body"]["jacobian"] for v in row], [v for row in s["J_hand_lwa"] for v in row], 1e-9, "ws jacobian")
        close([answers[2]["body"]["torques"][k] for k in JOINTS], s["tau_rnea"], 1e-8, "ws dynamics")
        assert answers[3]["body"]["errors"][0]["pointer"] == "/op"
        # Tracking: targets 1 mm apart, no seed given; each solution starts from the previous one.
        stream.send(json.dumps({"id": "c", "op": "fk", "body": {"joints": [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0]}}))
        centre = json.loads(stream.recv())["body"]["pose"]
        previous = None
        for i in range(20):
            target = {"position": dict(centre["position"], z=centre["position"]["z"] + 0.001 * i), "orientation": centre["orientation"]}
            stream.send(json.dumps({"id": i, "op": "ik", "body": {"target": target}}))
            answer = json.loads(stream.recv())
            assert answer["id"] == i and answer["body"]["status"] == "solved", answer
            q = [answer["body"]["solutions"][0]["joints"][k] for k in JOINTS]
            if previous is not None:
                assert max(abs(a - b) for a, b in zip(q, previous)) < 0.05, "tracking: no jump"
            previous = q
    finally:
        stream.close()


def endpoint_pose(client, limb, joints):
    """FK of an SDK answer's joints at the SDK endpoint (0.1577 m past the hand)."""
    tool = m.PoseIn(position=m.Position(x=0.0, y=0.0, z=0.1577), orientation=m.Quaternion(x=0.0, y=0.0, z=0.0, w=1.0))
    named = dict(zip(joints.name, joints.position))
    q = [named[f"{limb}_{k}"] for k in JOINTS]
    return ok(fk.sync(client=client, body=m.FkRequest(arm=m.ArmSelection(limb), joints=q, tool=tool)), m.FkSingleResponse).pose


@covers("POST", "/ExternalTools/{limb}/PositionKinematicsNode/IKService")
def test_sdk_ik_service_solves_the_sdk_examples(client):
    poses = {
        "left": ((0.657579481614, 0.851981417433, 0.0388352386502), (-0.366894936773, 0.885980397775, 0.108155782462, 0.262162481772)),
        "right": ((0.656982770038, -0.852598021641, 0.0388609422173), (0.367048116303, 0.885911751787, -0.108908281936, 0.261868353356)),
    }
    for limb, (p, q) in poses.items():
        far = m.RosPoseStamped(header=m.RosHeader(frame_id="base"), pose=m.RosPose(
            position=m.RosPoint(x=3.0, y=3.0, z=3.0), orientation=m.RosQuaternion(x=0.0, y=0.0, z=0.0, w=1.0)))
        body = m.SolvePositionIkRequest(pose_stamp=[
            m.RosPoseStamped(header=m.RosHeader(frame_id="base"), pose=m.RosPose(
                position=m.RosPoint(x=p[0], y=p[1], z=p[2]), orientation=m.RosQuaternion(x=q[0], y=q[1], z=q[2], w=q[3]))),
            far,
        ], seed_mode=0)
        answer = ok(ik_service.sync(m.IkServiceLimb(limb), client=client, body=body), m.SolvePositionIkResponse)
        assert answer.is_valid == [True, False] and answer.result_type == [3, 0]
        assert answer.joints[0].name == [f"{limb}_{k}" for k in JOINTS]
        reached = endpoint_pose(client, limb, answer.joints[0])
        close([reached.position.x, reached.position.y, reached.position.z], list(p), 1e-6, f"{limb}: FK of the SDK answer")
    # The SDK example script, moved to HTTP, runs against the service as it ran against the robot.
    url = os.environ.get("BAXTER_URL", "http://127.0.0.1:8080")
    script = REPO / "examples" / "sdk_ik_client.py"
    run = subprocess.run([sys.executable, str(script), "--limb", "left", "--url", url, "--token", os.environ.get("BAXTER_TOKEN", "")],
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "SUCCESS - Valid Joint Solution Found from Seed Type: Nullspace Setpoints" in run.stdout
    solution = json.loads(run.stdout.split("IK Joint Solution:", 1)[1].strip().splitlines()[0])
    state = m.RosJointState(name=list(solution), position=list(solution.values()))
    reached = endpoint_pose(client, "left", state)
    close([reached.position.x, reached.position.y, reached.position.z], list(poses["left"][0]), 1e-6, "the example's solution")


# --- the document ---------------------------------------------------------------------------


def test_every_operation_is_exercised(client):
    served = client.get_httpx_client().get("/openapi.json")
    assert served.status_code == 200
    doc = served.json()
    committed = json.loads((REPO / "openapi" / "openapi.json").read_text())
    assert doc == committed, "the served document differs from openapi/openapi.json"
    operations = {(method.upper(), path) for path, item in doc["paths"].items() for method in item
                  if method in ("get", "post", "put", "patch", "delete")}
    missing = sorted(operations - COVERED.keys())
    stale = sorted(COVERED.keys() - operations)
    assert not missing, f"operations of the document that no test calls through the client: {missing}"
    assert not stale, f"tests claim operations the document no longer has: {stale}"
