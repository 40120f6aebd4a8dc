"""The generated Python client (clients/python) against a running server.

Every operation of the OpenAPI document is called through the typed client, and each answer is
checked for content: poses, Jacobians and dynamics against the Pinocchio reference vectors of
tests/fixtures/vectors, IK solutions against FK, inverse problems against their forward ones.
`test_every_operation_is_exercised` fails when the document gains an operation that no test here
calls (or loses one that a test still claims), so a new endpoint needs a test before CI passes.

Run by scripts/client.sh, which starts the server and sets BAXTER_URL and BAXTER_TOKEN.
"""

import json
import math
import os
import pathlib
import re

import pytest

from baxter_kinematics_client import AuthenticatedClient
from baxter_kinematics_client import models as m
from baxter_kinematics_client.api.dynamics import dynamics, simulate
from baxter_kinematics_client.api.kinematics import fk, ik, jacobian, velocity, workspace
from baxter_kinematics_client.api.model import robot
from baxter_kinematics_client.api.operations import healthz, metrics, readyz
from baxter_kinematics_client.api.trajectories import trajectory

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
        ok(fk.sync(client=client, body=m.FkRequest(joints=reference["left"][0]["q"])), m.FkResponse)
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


# --- kinematics -----------------------------------------------------------------------------


@covers("POST", "/fk")
def test_fk_matches_the_reference_poses(client, reference):
    for arm in ("left", "right"):
        samples = reference[arm][:5]
        for s in samples:
            answer = ok(fk.sync(client=client, body=m.FkRequest(arm=m.ArmName(arm), joints=s["q"], links=True)), m.FkResponse)
            t = s["T_torso_hand"]
            p = answer.pose.position
            close([p.x, p.y, p.z], [t[0][3], t[1][3], t[2][3]], 1e-9, f"{arm} hand position")
            close(rotation_of(answer.pose), [t[r][c] for r in range(3) for c in range(3)], 1e-9, f"{arm} hand rotation")
            close(quaternion_rotation(answer.pose.orientation), rotation_of(answer.pose), 1e-9, "quaternion vs rotation")
            assert [link.name for link in answer.links] == JOINTS + ["hand"]
            hand = answer.links[-1].pose.position
            close([hand.x, hand.y, hand.z], [p.x, p.y, p.z], 1e-12, "links: hand")
        # A batch answers every configuration in order, as the single requests do.
        batch = ok(fk.sync(client=client, body=m.FkRequest(arm=m.ArmName(arm), configurations=[s["q"] for s in samples])), m.FkResponse)
        assert len(batch.results) == len(samples)
        for s, r in zip(samples, batch.results):
            t = s["T_torso_hand"]
            close([r.pose.position.x, r.pose.position.y, r.pose.position.z], [t[0][3], t[1][3], t[2][3]], 1e-9, "batch")


@covers("POST", "/ik")
def test_ik_solutions_reach_the_target(client, reference):
    limits, _ = limits_of(client, "left")
    for s in reference["left"][:4]:
        target = ok(fk.sync(client=client, body=m.FkRequest(joints=s["q"])), m.FkResponse).pose
        answer = ok(ik.sync(client=client, body=m.IkRequest(target=pose_in(target), solutions=2)), m.IkResponse)
        assert answer.status == m.IkStatusName.SOLVED, answer.to_dict()
        assert 1 <= len(answer.solutions) <= 2
        for sol in answer.solutions:
            q = vec(sol.joints)
            assert all(lo - 1e-9 <= v <= hi + 1e-9 for (lo, hi), v in zip(limits, q))
            assert sol.position_error <= 1e-6 and sol.orientation_error <= 1e-6
            reached = ok(fk.sync(client=client, body=m.FkRequest(joints=q)), m.FkResponse).pose
            close([reached.position.x, reached.position.y, reached.position.z],
                  [target.position.x, target.position.y, target.position.z], 1e-6, "FK(IK) position")
            close(rotation_of(reached), rotation_of(target), 1e-5, "FK(IK) rotation")
        distances = [sol.distance_from_seed for sol in answer.solutions]
        assert distances == sorted(distances)
    # Out of reach: HTTP 200 with no solution and the closest pose reached.
    far = m.PoseIn(position=m.Position(x=3.0, y=3.0, z=3.0), rpy=m.Rpy(roll=0.0, pitch=0.0, yaw=0.0))
    answer = ok(ik.sync(client=client, body=m.IkRequest(target=far)), m.IkResponse)
    assert answer.status in (m.IkStatusName.NO_SOLUTION, m.IkStatusName.TIMEOUT)
    assert answer.solutions == []
    assert answer.closest.position_error > 1.0


@covers("POST", "/jacobian")
def test_jacobian_matches_the_reference(client, reference):
    for arm in ("left", "right"):
        for s in reference[arm][:3]:
            answer = ok(jacobian.sync(client=client, body=m.JacobianRequest(arm=m.ArmName(arm), joints=s["q"])),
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
            include=[m.IncludeTerm.GRAVITY_TORQUES, m.IncludeTerm.MASS_MATRIX])), m.DynamicsResponse)
        close(vec(inverse.torques), s["tau_rnea"], 1e-8, "RNEA torques")
        close(vec(inverse.gravity_torques), s["g"], 1e-8, "gravity torques")
        close([v for row in inverse.mass_matrix for v in row], [v for row in s["M"] for v in row], 1e-8, "mass matrix")
        forward = ok(dynamics.sync(client=client, body=m.DynamicsRequest(
            joints=s["q"], joint_velocities=s["qd"], torques=s["tau_in"])), m.DynamicsResponse)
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
