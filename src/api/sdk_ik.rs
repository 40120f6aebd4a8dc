//! `POST /ExternalTools/{limb}/PositionKinematicsNode/IKService`: the Baxter SDK's IK service
//! (`baxter_core_msgs/SolvePositionIK`) in JSON, with the messages' own field names, so that a
//! lab script written for the robot's ROS service changes its transport and nothing else.
//! The request and answer types here only carry JSON; [`crate::sdk`] checks, solves and shapes.

use crate::api::wire::objects::objects_only;
use axum::extract::{Path, State};
use axum::response::{IntoResponse, Response};
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use crate::api::error::{ApiError, FieldError, Problem};
use crate::api::extract::{JsonObjectBytes, parse_json};
use crate::api::{AppState, run_blocking};
use crate::model::Side;
use crate::sdk;

/// ROS 1 `time`.
#[derive(Clone, Debug, Default, Deserialize, Serialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct RosTime {
    /// Seconds (ROS 2's `sec` is read too).
    #[serde(default, alias = "sec")]
    #[schema(minimum = 0)]
    pub secs: u32,
    /// Nanoseconds (ROS 2's `nanosec` is read too).
    #[serde(default, alias = "nanosec")]
    #[schema(minimum = 0)]
    pub nsecs: u32,
}

/// `std_msgs/Header`.
#[derive(Clone, Debug, Default, Deserialize, Serialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct RosHeader {
    /// Sequence number (not used).
    #[serde(default)]
    #[schema(minimum = 0)]
    pub seq: u32,
    /// Time stamp (not used).
    #[serde(default)]
    pub stamp: RosTime,
    /// The frame: `base` (`/base` and an empty id are read as `base`).
    #[serde(default)]
    #[schema(example = "base")]
    pub frame_id: String,
}

/// `geometry_msgs/Point` \[m\].
#[derive(Clone, Debug, Deserialize, Serialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct RosPoint {
    /// x \[m\].
    pub x: f64,
    /// y \[m\].
    pub y: f64,
    /// z \[m\].
    pub z: f64,
}

/// `geometry_msgs/Quaternion`, scalar last; within 1e-3 of unit length (it is normalised).
#[derive(Clone, Debug, Deserialize, Serialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct RosQuaternion {
    /// x.
    #[schema(minimum = -1.001, maximum = 1.001)]
    pub x: f64,
    /// y.
    #[schema(minimum = -1.001, maximum = 1.001)]
    pub y: f64,
    /// z.
    #[schema(minimum = -1.001, maximum = 1.001)]
    pub z: f64,
    /// w, the scalar part.
    #[schema(minimum = -1.001, maximum = 1.001)]
    pub w: f64,
}

/// `geometry_msgs/Pose`.
#[derive(Clone, Debug, Deserialize, Serialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct RosPose {
    /// Position of the endpoint \[m\].
    pub position: RosPoint,
    /// Orientation of the endpoint.
    pub orientation: RosQuaternion,
}

/// `geometry_msgs/PoseStamped`: the endpoint (`<limb>_gripper`) pose in `base`.
#[derive(Clone, Debug, Deserialize, Serialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct RosPoseStamped {
    /// The header (optional; `frame_id` defaults to `base`).
    #[serde(default)]
    pub header: RosHeader,
    /// The pose.
    pub pose: RosPose,
}

/// `sensor_msgs/JointState`: names and positions \[rad\].
#[derive(Clone, Debug, Default, Deserialize, Serialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct RosJointState {
    /// The header (not used).
    #[serde(default)]
    pub header: RosHeader,
    /// Full joint names (`left_s0` …), any order; other joints are ignored.
    #[schema(max_items = 64)]
    pub name: Vec<String>,
    /// Positions \[rad\], one per name.
    #[schema(max_items = 64)]
    pub position: Vec<f64>,
    /// Velocities (not used).
    #[serde(default)]
    #[schema(max_items = 64)]
    pub velocity: Vec<f64>,
    /// Efforts (not used).
    #[serde(default)]
    #[schema(max_items = 64)]
    pub effort: Vec<f64>,
}

/// The `SolvePositionIK` request.
#[derive(Clone, Debug, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
#[schema(example = json!({
    "pose_stamp": [{
        "header": {"seq": 0, "stamp": {"secs": 0, "nsecs": 0}, "frame_id": "base"},
        "pose": {
            "position": {"x": 0.657579481614, "y": 0.851981417433, "z": 0.0388352386502},
            "orientation": {"x": -0.366894936773, "y": 0.885980397775, "z": 0.108155782462, "w": 0.262162481772}
        }
    }],
    "seed_angles": [],
    "seed_mode": 0
}))]
pub struct SolvePositionIkRequest {
    /// Endpoint poses to solve for (at least one; at most the server's batch cap).
    #[schema(min_items = 1)]
    pub pose_stamp: Vec<RosPoseStamped>,
    /// Optional: none, or one seed per pose (every joint of the limb).
    #[serde(default)]
    pub seed_angles: Vec<RosJointState>,
    /// 0 `SEED_AUTO` (default: the user seed if given, then the service's own), 1 `SEED_USER`
    /// (the user seed only), 2 `SEED_CURRENT` and 3 `SEED_NS_MAP` (act as `SEED_AUTO`: a
    /// stateless service has no current joint state and no null-space map).
    #[serde(default)]
    #[schema(minimum = 0, maximum = 3)]
    pub seed_mode: u8,
}

/// The `SolvePositionIK` answer.
#[derive(Clone, Debug, Serialize, ToSchema)]
pub struct SolvePositionIkResponse {
    /// `joints[i]`: the solution for `pose_stamp[i]`, full joint names in chain order (all
    /// positions 0 when invalid).
    pub joints: Vec<RosJointState>,
    /// `isValid[i]`: whether `joints[i]` is a solution.
    #[serde(rename = "isValid")]
    pub is_valid: Vec<bool>,
    /// `result_type[i]`: 0 `RESULT_INVALID`, 1 a solution from the user seed, 3 from the
    /// service's own seed (the middle of the joint ranges, then random restarts).
    pub result_type: Vec<u8>,
}

/// The limb of the route.
#[derive(Clone, Copy, Debug, Deserialize, ToSchema)]
#[serde(rename_all = "lowercase")]
pub enum Limb {
    /// The left arm.
    Left,
    /// The right arm.
    Right,
}

/// The Baxter SDK's IK service, `SolvePositionIK`.
#[utoipa::path(
    post,
    path = "/ExternalTools/{limb}/PositionKinematicsNode/IKService",
    tag = "sdk",
    summary = "The Baxter SDK's IK service (SolvePositionIK).",
    description = "The robot's ROS service `ExternalTools/<limb>/PositionKinematicsNode/IKService` \
(`baxter_core_msgs/SolvePositionIK`) in JSON, field names as in the messages: `pose_stamp` \
(PoseStamped list, `header.frame_id` `base`, the endpoint `<limb>_gripper` 0.1577 m past the hand), \
`seed_angles` (JointState list, optional), `seed_mode` (0 auto, 1 user, 2 current, 3 null-space map; \
2 and 3 act as auto here, the service being stateless). Answers `joints` (JointState list with full \
joint names), `isValid` and `result_type` (0 invalid, 1 solved from the user seed, 3 from the \
service's own seed). Each pose has a 50 ms budget over its seeds.",
    params(("limb" = inline(Limb), Path, description = "`left` or `right`")),
    request_body = SolvePositionIkRequest,
    responses(
        (status = 200, description = "One answer per pose (an unreachable pose is `isValid: false`)", body = SolvePositionIkResponse),
        (status = 400, description = "Malformed JSON", body = Problem, content_type = "application/problem+json"),
        (status = 404, description = "No such limb", body = Problem, content_type = "application/problem+json"),
        (status = 413, description = "Body too large", body = Problem, content_type = "application/problem+json"),
        (status = 415, description = "Not JSON", body = Problem, content_type = "application/problem+json"),
        (status = 422, description = "Invalid request (frame, quaternion, seeds, seed_mode, batch cap)", body = Problem, content_type = "application/problem+json"),
    ),
)]
pub async fn ik_service(
    State(state): State<AppState>,
    Path(limb): Path<String>,
    JsonObjectBytes(body): JsonObjectBytes,
) -> Response {
    match serve(state, &limb, &body).await {
        Ok(r) => axum::Json(r).into_response(),
        Err(e) => e.into_response(),
    }
}

async fn serve(state: AppState, limb: &str, body: &[u8]) -> Result<SolvePositionIkResponse, ApiError> {
    let side = match limb {
        "left" => Side::Left,
        "right" => Side::Right,
        _ => {
            let mut e =
                ApiError::not_found(&format!("/ExternalTools/{limb}/PositionKinematicsNode/IKService"));
            let hint = match limb.to_ascii_lowercase().as_str() {
                l @ ("left" | "right") => format!("; the limb is written in lower case: \"{l}\""),
                _ => String::new(),
            };
            e.detail = format!(
                "{}: there is no limb \"{limb}\"; the limb is \"left\" or \"right\" \
                 (POST /ExternalTools/left/PositionKinematicsNode/IKService){hint}",
                e.detail
            );
            return Err(e);
        }
    };
    let req: SolvePositionIkRequest =
        parse_json(body).map_err(crate::api::known_fields::explain::<SolvePositionIkRequest>)?;
    let request = to_core(&req);
    let max = state.limits.max_batch;
    let plans = sdk::plan(state.robot.arm(side), &request, max).map_err(invalid)?;
    let robot = state.robot.clone();
    let answer = run_blocking(move || {
        let arm = robot.arm(side);
        let results: Vec<_> = if plans.len() == 1 {
            vec![sdk::solve_pose(arm, &plans[0])]
        } else {
            use rayon::prelude::*;
            plans.par_iter().map(|p| sdk::solve_pose(arm, p)).collect()
        };
        sdk::response(arm, &results)
    })
    .await?;
    Ok(from_core(answer))
}

fn invalid(problems: Vec<sdk::FieldProblem>) -> ApiError {
    ApiError::invalid(problems.into_iter().map(|p| FieldError::new(p.pointer, p.detail)).collect())
}

fn header_to_core(h: &RosHeader) -> sdk::Header {
    sdk::Header {
        seq: h.seq,
        stamp: sdk::Time { secs: h.stamp.secs, nsecs: h.stamp.nsecs },
        frame_id: h.frame_id.clone(),
    }
}

fn to_core(req: &SolvePositionIkRequest) -> sdk::SolvePositionIkRequest {
    sdk::SolvePositionIkRequest {
        pose_stamp: req
            .pose_stamp
            .iter()
            .map(|p| sdk::PoseStamped {
                header: header_to_core(&p.header),
                p_base_endpoint: [p.pose.position.x, p.pose.position.y, p.pose.position.z],
                q_base_endpoint_xyzw: [
                    p.pose.orientation.x,
                    p.pose.orientation.y,
                    p.pose.orientation.z,
                    p.pose.orientation.w,
                ],
            })
            .collect(),
        seed_angles: req
            .seed_angles
            .iter()
            .map(|s| sdk::JointState {
                header: header_to_core(&s.header),
                name: s.name.clone(),
                position: s.position.clone(),
                velocity: s.velocity.clone(),
                effort: s.effort.clone(),
            })
            .collect(),
        seed_mode: req.seed_mode,
    }
}

fn from_core(resp: sdk::SolvePositionIkResponse) -> SolvePositionIkResponse {
    SolvePositionIkResponse {
        joints: resp
            .joints
            .into_iter()
            .map(|j| RosJointState {
                header: RosHeader {
                    seq: j.header.seq,
                    stamp: RosTime { secs: j.header.stamp.secs, nsecs: j.header.stamp.nsecs },
                    frame_id: j.header.frame_id,
                },
                name: j.name,
                position: j.position,
                velocity: j.velocity,
                effort: j.effort,
            })
            .collect(),
        is_valid: resp.is_valid,
        result_type: resp.result_type,
    }
}

objects_only!(; serialize: RosTime, RosHeader, RosPoint, RosQuaternion, RosPose, RosPoseStamped, RosJointState);
