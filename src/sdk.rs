//! The Baxter SDK's inverse kinematics service, `SolvePositionIK`, in plain Rust values.
//!
//! Lab scripts written against the Baxter SDK call the robot's ROS service
//! `ExternalTools/<limb>/PositionKinematicsNode/IKService` (type `baxter_core_msgs/SolvePositionIK`):
//!
//! ```text
//! geometry_msgs/PoseStamped[] pose_stamp     # endpoint poses, header.frame_id "base"
//! sensor_msgs/JointState[]    seed_angles    # optional, one seed per pose (name[] + position[])
//! uint8 SEED_AUTO=0  SEED_USER=1  SEED_CURRENT=2  SEED_NS_MAP=3
//! uint8 seed_mode                            # 0: try the seed types in turn; else only that one
//! ---
//! sensor_msgs/JointState[] joints            # joints[i]: the solution for pose_stamp[i]
//! bool[] isValid
//! uint8 RESULT_INVALID=0
//! uint8[] result_type                        # the seed type that succeeded, or RESULT_INVALID
//! ```
//!
//! This module is the service's core: [`solve`] takes the request as plain values, checks it
//! (every problem with the JSON Pointer of its field), solves each pose with the numeric IK
//! solver and shapes the answer as the SDK does. The HTTP layer only moves JSON in and out.
//!
//! What differs from the robot's own service, because this one is stateless:
//! - `SEED_CURRENT` (2) and `SEED_NS_MAP` (3) act as `SEED_AUTO` (0): there is no current joint
//!   state to seed from, and no null-space posture map.
//! - With `SEED_AUTO`, a pose's user seed is tried first (a success reports `SEED_USER`), then the
//!   service's own seed, the middle of every joint range followed by deterministic random
//!   restarts (a success reports `SEED_NS_MAP`, the SDK's kind for a seed the service picks from
//!   its own posture table). `SEED_USER` tries the user seed only, and needs one for every pose.
//! - The endpoint is the SDK's: `<limb>_gripper`, [`P_HAND_ENDPOINT_Z`] along the hand's z axis
//!   (the URDF's electric-gripper base and tip joints), the frame the robot's
//!   `endpoint_state` reports.
//! - An invalid result's `joints[i]` has the full joint names and seven zeros as positions,
//!   as the robot answers; check `result_type[i]` (or `isValid[i]`) first.

use std::time::{Duration, Instant};

use crate::kinematics::ik::{IkProblem, IkStatus, numeric};
use crate::math::{Se3, Vec3, rotation_from_quaternion_xyzw};
use crate::model::{Arm, JointVector, N_JOINTS};

/// `seed_mode`: try the seed types in turn until one gives a valid solution.
pub const SEED_AUTO: u8 = 0;
/// `seed_mode` and `result_type`: the seed given in `seed_angles`.
pub const SEED_USER: u8 = 1;
/// `seed_mode`: the robot's current joint angles (here: acts as [`SEED_AUTO`]).
pub const SEED_CURRENT: u8 = 2;
/// `seed_mode` and `result_type`: the service's own seed (the robot: its null-space map).
pub const SEED_NS_MAP: u8 = 3;
/// `result_type`: no valid solution.
pub const RESULT_INVALID: u8 = 0;

/// The SDK endpoint (`<limb>_gripper`) along the hand frame's z axis \[m\]: the URDF's
/// `<limb>_gripper_base_joint` (0.025 m) plus its `<limb>_endpoint` joint (0.1327 m).
pub const P_HAND_ENDPOINT_Z: f64 = 0.025 + 0.1327;

/// Time budget of each pose's solve, over all its seeds \[ms\].
pub const POSE_BUDGET_MS: u64 = 50;

/// A seed value outside its joint's limits by at most this much is clamped into them (a joint
/// state read from the robot sits a hair outside now and then); further out is an error \[rad\].
pub const SEED_LIMIT_SLACK: f64 = 0.05;

/// ROS 1 `time`: seconds and nanoseconds.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Time {
    /// Whole seconds.
    pub secs: u32,
    /// Nanoseconds past `secs`.
    pub nsecs: u32,
}

/// `std_msgs/Header`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Header {
    /// Sequence number.
    pub seq: u32,
    /// Time stamp.
    pub stamp: Time,
    /// The frame the data is in.
    pub frame_id: String,
}

/// `geometry_msgs/PoseStamped`: an endpoint pose in `header.frame_id`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PoseStamped {
    /// The header; `frame_id` must be `base` (`/base` and an empty id are read as `base`).
    pub header: Header,
    /// Position of the endpoint \[m\].
    pub p_base_endpoint: [f64; 3],
    /// Orientation of the endpoint, quaternion `[x, y, z, w]` (scalar last).
    pub q_base_endpoint_xyzw: [f64; 4],
}

/// `sensor_msgs/JointState`: joint names with their positions (velocities and efforts are
/// carried but not used).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct JointState {
    /// The header.
    pub header: Header,
    /// Full joint names (`left_s0` …), any order.
    pub name: Vec<String>,
    /// Positions \[rad\], one per name.
    pub position: Vec<f64>,
    /// Velocities \[rad/s\] (may be empty).
    pub velocity: Vec<f64>,
    /// Efforts \[N·m\] (may be empty).
    pub effort: Vec<f64>,
}

/// `SolvePositionIK` request.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SolvePositionIkRequest {
    /// Endpoint poses to solve for.
    pub pose_stamp: Vec<PoseStamped>,
    /// Empty, or one seed per pose.
    pub seed_angles: Vec<JointState>,
    /// [`SEED_AUTO`], [`SEED_USER`], [`SEED_CURRENT`] or [`SEED_NS_MAP`].
    pub seed_mode: u8,
}

/// `SolvePositionIK` response.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SolvePositionIkResponse {
    /// `joints[i]`: the solution for `pose_stamp[i]` (full names, seven positions).
    pub joints: Vec<JointState>,
    /// `isValid[i]`: whether `joints[i]` is a solution.
    pub is_valid: Vec<bool>,
    /// `result_type[i]`: the seed type that gave the solution, or [`RESULT_INVALID`].
    pub result_type: Vec<u8>,
}

/// One thing wrong with a request: a JSON Pointer into it and what is wrong.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FieldProblem {
    /// JSON Pointer of the field (`/pose_stamp/0/header/frame_id`).
    pub pointer: String,
    /// What is wrong, for a person.
    pub detail: String,
}

impl FieldProblem {
    fn new(pointer: impl Into<String>, detail: impl Into<String>) -> Self {
        Self { pointer: pointer.into(), detail: detail.into() }
    }
}

/// One seed to try for a pose, and the `result_type` a success with it reports.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SeedAttempt {
    /// The seed \[rad\], inside the limits.
    pub seed: JointVector,
    /// [`SEED_USER`] or [`SEED_NS_MAP`].
    pub result_type: u8,
}

/// One pose of a checked request: its target and the seeds to try, in order.
#[derive(Clone, Debug, PartialEq)]
pub struct PosePlan {
    /// The endpoint target in the base frame.
    pub x_base_endpoint: Se3,
    /// Seeds in the order they are tried (one or two).
    pub attempts: Vec<SeedAttempt>,
}

/// The endpoint (`<limb>_gripper`) in the hand frame.
pub fn x_hand_endpoint() -> Se3 {
    Se3::from_translation(Vec3::new(0.0, 0.0, P_HAND_ENDPOINT_Z))
}

/// Checks `request` for `arm` and turns each pose into a [`PosePlan`]. At most `max_poses`
/// poses. Every problem found is returned, each with its pointer.
pub fn plan(
    arm: &Arm,
    request: &SolvePositionIkRequest,
    max_poses: usize,
) -> Result<Vec<PosePlan>, Vec<FieldProblem>> {
    let mut problems = Vec::new();
    let n = request.pose_stamp.len();
    if n == 0 {
        problems.push(FieldProblem::new("/pose_stamp", "at least one pose is needed"));
    } else if n > max_poses {
        problems.push(FieldProblem::new(
            "/pose_stamp",
            format!("{n} poses is more than the server's batch cap of {max_poses}"),
        ));
    }
    if request.seed_mode > SEED_NS_MAP {
        problems.push(FieldProblem::new(
            "/seed_mode",
            format!(
                "seed_mode {} is not one of 0 (SEED_AUTO), 1 (SEED_USER), 2 (SEED_CURRENT), 3 (SEED_NS_MAP)",
                request.seed_mode
            ),
        ));
    }
    let seeds = request.seed_angles.len();
    if seeds != 0 && seeds != n {
        problems.push(FieldProblem::new(
            "/seed_angles",
            format!("give one seed per pose ({n}) or none, not {seeds}"),
        ));
    }
    if request.seed_mode == SEED_USER && seeds == 0 {
        problems
            .push(FieldProblem::new("/seed_angles", "seed_mode 1 (SEED_USER) needs a seed for every pose"));
    }
    if !problems.is_empty() {
        return Err(problems);
    }

    let service_seed = arm.mid_range();
    let mut plans = Vec::with_capacity(n);
    for (i, pose) in request.pose_stamp.iter().enumerate() {
        let target = target_of(pose, &format!("/pose_stamp/{i}"), &mut problems);
        let user = request
            .seed_angles
            .get(i)
            .and_then(|s| seed_of(arm, s, &format!("/seed_angles/{i}"), &mut problems));
        let mut attempts = Vec::with_capacity(2);
        if let Some(seed) = user {
            attempts.push(SeedAttempt { seed, result_type: SEED_USER });
        }
        if request.seed_mode != SEED_USER {
            attempts.push(SeedAttempt { seed: service_seed, result_type: SEED_NS_MAP });
        }
        if let Some(x_base_endpoint) = target {
            plans.push(PosePlan { x_base_endpoint, attempts });
        }
    }
    if problems.is_empty() { Ok(plans) } else { Err(problems) }
}

/// The target pose of one `PoseStamped`, or its problems.
fn target_of(pose: &PoseStamped, at: &str, problems: &mut Vec<FieldProblem>) -> Option<Se3> {
    let before = problems.len();
    let frame = pose.header.frame_id.as_str();
    if !matches!(frame, "base" | "/base" | "") {
        problems.push(FieldProblem::new(
            format!("{at}/header/frame_id"),
            format!("poses must be in the robot's `base` frame, not `{frame}`"),
        ));
    }
    for (axis, v) in ["x", "y", "z"].iter().zip(pose.p_base_endpoint) {
        if !v.is_finite() {
            problems.push(FieldProblem::new(format!("{at}/pose/position/{axis}"), "must be a finite number"));
        }
    }
    let q = pose.q_base_endpoint_xyzw;
    let norm = q.iter().map(|c| c * c).sum::<f64>().sqrt();
    if !norm.is_finite() || (norm - 1.0).abs() > 1e-3 {
        problems.push(FieldProblem::new(
            format!("{at}/pose/orientation"),
            format!("the quaternion's length is {norm}, not within 1e-3 of 1"),
        ));
    }
    if problems.len() != before {
        return None;
    }
    let unit = q.map(|c| c / norm);
    Some(Se3::new(rotation_from_quaternion_xyzw(unit), Vec3::from(pose.p_base_endpoint)))
}

/// The seed of one `JointState` in chain order, or its problems. Names of other joints (the
/// other arm, the head, the grippers) are ignored.
fn seed_of(arm: &Arm, state: &JointState, at: &str, problems: &mut Vec<FieldProblem>) -> Option<JointVector> {
    if state.name.len() != state.position.len() {
        problems.push(FieldProblem::new(
            format!("{at}/position"),
            format!("{} positions for {} names", state.position.len(), state.name.len()),
        ));
        return None;
    }
    let before = problems.len();
    let mut q: [Option<f64>; N_JOINTS] = [None; N_JOINTS];
    for (j, (name, &value)) in state.name.iter().zip(&state.position).enumerate() {
        let Some(k) = arm.joint_names.iter().position(|n| n == name) else { continue };
        let limit = &arm.limits[k];
        if q[k].is_some() {
            problems.push(FieldProblem::new(format!("{at}/name/{j}"), format!("`{name}` is given twice")));
        } else if !value.is_finite() {
            problems.push(FieldProblem::new(format!("{at}/position/{j}"), "must be a finite number"));
        } else if value < limit.lower - SEED_LIMIT_SLACK || value > limit.upper + SEED_LIMIT_SLACK {
            problems.push(FieldProblem::new(
                format!("{at}/position/{j}"),
                format!("{name} = {value} rad is outside its limits [{}, {}]", limit.lower, limit.upper),
            ));
        }
        q[k] = Some(value.clamp(limit.lower, limit.upper));
    }
    let missing: Vec<&str> =
        (0..N_JOINTS).filter(|&k| q[k].is_none()).map(|k| arm.joint_names[k].as_str()).collect();
    if !missing.is_empty() {
        problems.push(FieldProblem::new(
            format!("{at}/name"),
            format!("a seed names every joint of the limb; missing: {}", missing.join(", ")),
        ));
    }
    if problems.len() != before {
        return None;
    }
    Some(std::array::from_fn(|k| q[k].unwrap_or_default()))
}

/// Solves one planned pose: each seed in turn, within [`POSE_BUDGET_MS`] overall. The joint
/// solution and the `result_type` of the seed that gave it, or `None`.
pub fn solve_pose(arm: &Arm, plan: &PosePlan) -> Option<(JointVector, u8)> {
    let deadline = Instant::now() + Duration::from_millis(POSE_BUDGET_MS);
    let x_hand_endpoint = x_hand_endpoint();
    for attempt in &plan.attempts {
        let mut problem = IkProblem::new(&arm.limits, plan.x_base_endpoint, deadline);
        problem.x_hand_tool = Some(x_hand_endpoint);
        problem.seed = attempt.seed;
        let outcome = numeric::solve(&arm.urdf_chain, &arm.limits, &problem);
        if outcome.status == IkStatus::Solved
            && let Some(best) = outcome.solutions.first()
        {
            return Some((best.joints, attempt.result_type));
        }
        if Instant::now() >= deadline {
            break;
        }
    }
    None
}

/// The SDK-shaped answer for each pose's result, in order.
pub fn response(arm: &Arm, results: &[Option<(JointVector, u8)>]) -> SolvePositionIkResponse {
    let mut out = SolvePositionIkResponse::default();
    for result in results {
        let (q, kind) = result.unwrap_or(([0.0; N_JOINTS], RESULT_INVALID));
        out.joints.push(JointState {
            header: Header::default(),
            name: arm.joint_names.to_vec(),
            position: q.to_vec(),
            velocity: Vec::new(),
            effort: Vec::new(),
        });
        out.is_valid.push(kind != RESULT_INVALID);
        out.result_type.push(kind);
    }
    out
}

/// The whole service: checks `request`, solves every pose, answers in the SDK's shape.
pub fn solve(
    arm: &Arm,
    request: &SolvePositionIkRequest,
    max_poses: usize,
) -> Result<SolvePositionIkResponse, Vec<FieldProblem>> {
    let plans = plan(arm, request, max_poses)?;
    let results: Vec<_> = plans.iter().map(|p| solve_pose(arm, p)).collect();
    Ok(response(arm, &results))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::fk::hand_pose;
    use crate::model::{Robot, Side};

    /// The left-limb pose of the SDK's `ik_service_client.py` example.
    fn sdk_left_pose() -> PoseStamped {
        PoseStamped {
            header: Header { frame_id: "base".into(), ..Header::default() },
            p_base_endpoint: [0.657579481614, 0.851981417433, 0.0388352386502],
            q_base_endpoint_xyzw: [-0.366894936773, 0.885980397775, 0.108155782462, 0.262162481772],
        }
    }

    fn endpoint_of(arm: &Arm, q: &JointVector) -> Se3 {
        hand_pose(&arm.urdf_chain, q) * x_hand_endpoint()
    }

    #[test]
    fn the_sdk_example_is_solved_at_its_endpoint() {
        let robot = Robot::embedded();
        let arm = robot.arm(Side::Left);
        let req = SolvePositionIkRequest { pose_stamp: vec![sdk_left_pose()], ..Default::default() };
        let resp = solve(arm, &req, 10).unwrap();
        assert_eq!(resp.is_valid, vec![true]);
        assert_eq!(resp.result_type, vec![SEED_NS_MAP]);
        assert_eq!(resp.joints[0].name[3], "left_e1");
        let q: JointVector = resp.joints[0].position.clone().try_into().unwrap();
        let x = endpoint_of(arm, &q);
        let target = [0.657579481614, 0.851981417433, 0.0388352386502];
        assert!((x.translation - Vec3::from(target)).norm() < 1e-5, "{:?}", x.translation);
    }

    #[test]
    fn a_user_seed_is_reported_and_names_are_mapped_in_any_order() {
        let robot = Robot::embedded();
        let arm = robot.arm(Side::Right);
        let q0: JointVector = [0.3, -0.4, 0.2, 1.2, -0.3, 0.8, 0.1];
        let x = endpoint_of(arm, &q0);
        let quat = x.quaternion_xyzw();
        let pose = PoseStamped {
            header: Header { frame_id: "base".into(), ..Header::default() },
            p_base_endpoint: x.translation.into(),
            q_base_endpoint_xyzw: quat,
        };
        // The seed lists the joints backwards, with the head's joint mixed in.
        let mut name: Vec<String> = arm.joint_names.iter().rev().cloned().collect();
        let mut position: Vec<f64> = q0.iter().rev().map(|v| v + 0.01).collect();
        name.push("head_pan".into());
        position.push(0.0);
        let seed = JointState { name, position, ..Default::default() };
        let req =
            SolvePositionIkRequest { pose_stamp: vec![pose], seed_angles: vec![seed], seed_mode: SEED_USER };
        let resp = solve(arm, &req, 10).unwrap();
        assert_eq!(resp.result_type, vec![SEED_USER]);
        let q: Vec<f64> = resp.joints[0].position.clone();
        // Started 0.01 rad away, the solver ends at the nearby solution.
        for k in 0..N_JOINTS {
            assert!((q[k] - q0[k]).abs() < 0.05, "joint {k}: {} vs {}", q[k], q0[k]);
        }
    }

    #[test]
    fn an_unreachable_pose_is_invalid_with_names_and_zeros() {
        let robot = Robot::embedded();
        let arm = robot.arm(Side::Left);
        let mut far = sdk_left_pose();
        far.p_base_endpoint = [3.0, 3.0, 3.0];
        let req = SolvePositionIkRequest { pose_stamp: vec![sdk_left_pose(), far], ..Default::default() };
        let resp = solve(arm, &req, 10).unwrap();
        assert_eq!(resp.is_valid, vec![true, false]);
        assert_eq!(resp.result_type[1], RESULT_INVALID);
        assert_eq!(resp.joints[1].name.len(), N_JOINTS);
        assert_eq!(resp.joints[1].position, vec![0.0; N_JOINTS]);
    }

    #[test]
    fn every_problem_is_reported_with_its_pointer() {
        let robot = Robot::embedded();
        let arm = robot.arm(Side::Left);
        let mut bad = sdk_left_pose();
        bad.header.frame_id = "world".into();
        bad.q_base_endpoint_xyzw = [0.0, 0.0, 0.0, 0.5];
        let seed = JointState {
            name: vec!["left_s0".into(), "left_s0".into(), "left_e1".into()],
            position: vec![0.0, 0.0, 9.0],
            ..Default::default()
        };
        let req = SolvePositionIkRequest { pose_stamp: vec![bad], seed_angles: vec![seed], seed_mode: 0 };
        let problems = plan(arm, &req, 10).unwrap_err();
        let pointers: Vec<&str> = problems.iter().map(|p| p.pointer.as_str()).collect();
        assert_eq!(
            pointers,
            [
                "/pose_stamp/0/header/frame_id",
                "/pose_stamp/0/pose/orientation",
                "/seed_angles/0/name/1",
                "/seed_angles/0/position/2",
                "/seed_angles/0/name"
            ]
        );

        let req = SolvePositionIkRequest { pose_stamp: vec![], seed_angles: vec![], seed_mode: 7 };
        let pointers: Vec<String> = plan(arm, &req, 10).unwrap_err().into_iter().map(|p| p.pointer).collect();
        assert_eq!(pointers, ["/pose_stamp", "/seed_mode"]);

        let req = SolvePositionIkRequest {
            pose_stamp: vec![sdk_left_pose(); 3],
            seed_angles: vec![],
            seed_mode: SEED_USER,
        };
        let problems = plan(arm, &req, 2).unwrap_err();
        assert_eq!(problems.len(), 2);
        assert!(problems[0].detail.contains("batch cap of 2"));
        assert!(problems[1].detail.contains("SEED_USER"));
    }

    #[test]
    fn seed_modes_2_and_3_act_as_auto() {
        let robot = Robot::embedded();
        let arm = robot.arm(Side::Left);
        let seed = JointState {
            name: arm.joint_names.to_vec(),
            position: arm.mid_range().to_vec(),
            ..Default::default()
        };
        for mode in [SEED_AUTO, SEED_CURRENT, SEED_NS_MAP] {
            let req = SolvePositionIkRequest {
                pose_stamp: vec![sdk_left_pose()],
                seed_angles: vec![seed.clone()],
                seed_mode: mode,
            };
            let plans = plan(arm, &req, 10).unwrap();
            let kinds: Vec<u8> = plans[0].attempts.iter().map(|a| a.result_type).collect();
            assert_eq!(kinds, [SEED_USER, SEED_NS_MAP], "mode {mode}");
        }
    }
}
