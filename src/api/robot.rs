//! `GET /robot`: the loaded model, and `GET /healthz`, `GET /readyz`.

use axum::Json;
use axum::extract::State;
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::AppState;
use super::error::ApiError;
use super::wire::{AngleUnit, PoseOut, Position};
use crate::model::dh::{DhRow, EXACT_TABLE, PAPER_TABLE};
use crate::model::{Arm, JOINT_NAMES, N_JOINTS};

/// One joint of an arm.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct JointInfo {
    /// Short name (`s0` …).
    pub name: String,
    /// Full ROS name (`left_s0` …).
    pub full_name: String,
    /// Lowest position \[rad\].
    pub lower: f64,
    /// Highest position \[rad\].
    pub upper: f64,
    /// Speed limit \[rad/s\].
    pub velocity: f64,
    /// Torque limit \[N·m\].
    pub effort: f64,
}

/// The mass properties of one moving body (the joint's child link with every rigidly attached
/// link merged in), in the joint's frame.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct LinkMass {
    /// The joint that moves the body.
    pub joint: String,
    /// Mass \[kg\].
    pub mass: f64,
    /// Centre of mass in the joint frame \[m\].
    pub center_of_mass: Position,
    /// Inertia about the centre of mass, joint-frame axes \[kg·m²\], row-major.
    pub inertia: [[f64; 3]; 3],
}

/// Named fixed frames of an arm, in the base frame.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct ArmFrames {
    /// The `<arm>_arm_mount` link.
    pub arm_mount: PoseOut,
    /// DH frame 0: the S0 joint frame at S0 = 0.
    pub shoulder: PoseOut,
    /// The hand frame in the W2 joint frame.
    pub hand_in_w2: PoseOut,
}

/// One arm of the model.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct ArmInfo {
    /// Joints in chain order with their limits.
    pub joints: Vec<JointInfo>,
    /// Name of the hand link in the URDF.
    pub hand_link: String,
    /// Fixed frames, in the base frame (angles in rad).
    pub frames: ArmFrames,
    /// The moving bodies' mass properties.
    pub links: Vec<LinkMass>,
    /// Total moving mass \[kg\].
    pub total_mass: f64,
}

/// One row of a standard DH table: `A = Rz(q + theta_offset) · Tz(d) · Tx(a) · Rx(alpha)`.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct DhRowInfo {
    /// The joint.
    pub joint: String,
    /// Joint-angle offset \[rad\].
    pub theta_offset: f64,
    /// Offset along the previous z \[m\].
    pub d: f64,
    /// Length along the new x \[m\].
    pub a: f64,
    /// Twist about the new x \[rad\].
    pub alpha: f64,
}

/// The DH tables (frame 0 = the shoulder frame, frame 7 = the hand).
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct DhTables {
    /// The seed paper's table, sign-corrected, with its own lengths (`"model": "dh"`).
    pub paper: Vec<DhRowInfo>,
    /// The exact table of the URDF geometry (reproduces `"model": "urdf"` to ~1e-11).
    pub exact: Vec<DhRowInfo>,
}

/// Both arms.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct Arms {
    /// The left arm.
    pub left: ArmInfo,
    /// The right arm.
    pub right: ArmInfo,
}

/// The units of `/robot`.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct RobotUnits {
    /// Lengths, positions, DH `d` and `a`: `"m"`.
    pub length: String,
    /// Joint limits, DH angles, rpy: `"rad"`.
    pub angle: String,
    /// Joint velocity limits: `"rad/s"`.
    pub velocity: String,
    /// Effort limits: `"N·m"`.
    pub effort: String,
    /// Masses: `"kg"`.
    pub mass: String,
    /// Inertia tensors (about the centre of mass, in the joint frame): `"kg·m²"`.
    pub inertia: String,
}

/// The robot model the service computes with.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct RobotResponse {
    /// The URDF's robot name.
    pub name: String,
    /// `embedded` or the file name given with `--urdf`.
    pub source: String,
    /// Joint names in chain order.
    pub joint_names: Vec<String>,
    /// The base frame of poses with `frame: "base"`.
    pub base_frame: String,
    /// The units of every number below. Numbers are given to 12 significant digits, so values
    /// read from the URDF come back with the URDF's own decimals (`0.00086`, not
    /// `0.0008599999999999999`), and merged or derived values to far better than its precision.
    pub units: RobotUnits,
    /// Both arms.
    pub arms: Arms,
    /// The DH tables, the same for both arms (each from its own shoulder frame).
    pub dh: DhTables,
    /// The collision model: each link's shapes, and the pairs never checked.
    pub collision: CollisionInfo,
}

/// One collision shape of a link, as the URDF gives it.
#[serde_with::skip_serializing_none]
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct ShapeInfo {
    /// `sphere`, `cylinder` (along the shape's z), `capsule`, `box` or `mesh`.
    pub shape: String,
    /// Sphere, cylinder, capsule \[m\].
    pub radius: Option<f64>,
    /// Cylinder: full length; capsule: length of its flat part \[m\].
    pub length: Option<f64>,
    /// Box: full side lengths \[m\].
    pub size: Option<Position>,
    /// Mesh: the URDF's file name (checked as its triangles, inside solid, with its convex
    /// pieces as the broad phase).
    pub mesh: Option<String>,
    /// Mesh: number of convex pieces.
    pub pieces: Option<usize>,
    /// The shape in its link's `frame`.
    pub pose: PoseOut,
}

/// A link with collision geometry.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct CollisionLinkInfo {
    /// The URDF link name.
    pub name: String,
    /// The frame its shapes are placed in: `base` (fixed), `head` (the head link, turned by
    /// `head_pan`), or an arm joint's full name (`left_s0` … `right_w2`: that joint's child-link
    /// frame, as `POST /fk` with `"links": true` answers it).
    pub frame: String,
    /// Its shapes.
    pub shapes: Vec<ShapeInfo>,
}

/// A link pair never checked.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct DisabledPair {
    /// Link name.
    pub a: String,
    /// Link name.
    pub b: String,
    /// `rigid` (they move together) or the SRDF's reason (`Adjacent`, `Never`, …).
    pub reason: String,
}

/// The collision model of the whole robot.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct CollisionInfo {
    /// `embedded` or the files it was read from.
    pub source: String,
    /// Every link with collision geometry, in URDF order.
    pub links: Vec<CollisionLinkInfo>,
    /// Number of link pairs checked.
    pub checked_pairs: usize,
    /// The pairs never checked (SRDF `disable_collisions`, and pairs that cannot move
    /// relative to each other).
    pub disabled_pairs: Vec<DisabledPair>,
}

/// A pose with every number to 12 significant digits (see [`tidy`]), and below 1e-12 (rounding
/// of composed transforms) as 0.
fn tidy_pose(mut p: PoseOut) -> PoseOut {
    let tidy = |x: f64| if x.abs() < 1e-12 { 0.0 } else { tidy(x) };
    for v in [&mut p.position.x, &mut p.position.y, &mut p.position.z] {
        *v = tidy(*v);
    }
    for v in [&mut p.orientation.x, &mut p.orientation.y, &mut p.orientation.z, &mut p.orientation.w] {
        *v = tidy(*v);
    }
    for row in p.rotation.iter_mut() {
        for v in row.iter_mut() {
            *v = tidy(*v);
        }
    }
    for v in [&mut p.rpy.roll, &mut p.rpy.pitch, &mut p.rpy.yaw] {
        *v = tidy(*v);
    }
    p
}

fn collision_info(model: &crate::collision::CollisionModel, robot: &crate::model::Robot) -> CollisionInfo {
    use crate::collision::{Body, DisabledReason, Geometry};
    let rad = AngleUnit::Rad;
    let links = model
        .links
        .iter()
        .map(|l| {
            let frame = match l.body {
                Body::Static => "base".to_string(),
                Body::Head => "head".to_string(),
                Body::Arm(side, k) => robot.arm(side).joint_names[k].clone(),
            };
            let shapes = l
                .info
                .iter()
                .map(|i| {
                    let pose = tidy_pose(PoseOut::from_se3(&(l.x_body_link * i.x_link_shape), rad));
                    let mut s = ShapeInfo {
                        shape: String::new(),
                        radius: None,
                        length: None,
                        size: None,
                        mesh: None,
                        pieces: None,
                        pose,
                    };
                    match &i.geometry {
                        Geometry::Sphere { radius } => {
                            (s.shape, s.radius) = ("sphere".into(), Some(tidy(*radius)))
                        }
                        Geometry::Cylinder { radius, length } => {
                            (s.shape, s.radius, s.length) =
                                ("cylinder".into(), Some(tidy(*radius)), Some(tidy(*length)))
                        }
                        Geometry::Capsule { radius, length } => {
                            (s.shape, s.radius, s.length) =
                                ("capsule".into(), Some(tidy(*radius)), Some(tidy(*length)))
                        }
                        Geometry::Box { size } => {
                            (s.shape, s.size) = (
                                "box".into(),
                                Some(Position { x: tidy(size[0]), y: tidy(size[1]), z: tidy(size[2]) }),
                            )
                        }
                        Geometry::Mesh { filename, pieces, .. } => {
                            (s.shape, s.mesh, s.pieces) =
                                ("mesh".into(), Some(filename.clone()), Some(*pieces))
                        }
                    }
                    s
                })
                .collect();
            CollisionLinkInfo { name: l.name.clone(), frame, shapes }
        })
        .collect();
    let disabled_pairs = model
        .disabled
        .iter()
        .map(|(a, b, why)| DisabledPair {
            a: a.clone(),
            b: b.clone(),
            reason: match why {
                DisabledReason::Srdf(r) => r.clone(),
                DisabledReason::Rigid => "rigid".into(),
            },
        })
        .collect();
    CollisionInfo { source: model.source.clone(), links, checked_pairs: model.pairs.len(), disabled_pairs }
}

/// `x` to 12 significant digits: the float noise of parsing and merging removed.
fn tidy(x: f64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    format!("{x:.11e}").parse().unwrap_or(x)
}

fn arm_info(arm: &Arm) -> ArmInfo {
    let rad = AngleUnit::Rad;
    ArmInfo {
        joints: (0..N_JOINTS)
            .map(|k| JointInfo {
                name: JOINT_NAMES[k].to_string(),
                full_name: arm.joint_names[k].clone(),
                lower: tidy(arm.limits[k].lower),
                upper: tidy(arm.limits[k].upper),
                velocity: tidy(arm.limits[k].velocity),
                effort: tidy(arm.limits[k].effort),
            })
            .collect(),
        hand_link: arm.hand_link.clone(),
        frames: ArmFrames {
            arm_mount: PoseOut::from_se3(&arm.x_base_mount, rad),
            shoulder: PoseOut::from_se3(&arm.x_base_shoulder(), rad),
            hand_in_w2: PoseOut::from_se3(&arm.urdf_chain.x_w2_hand, rad),
        },
        links: (0..N_JOINTS)
            .map(|k| {
                let b = &arm.bodies[k];
                LinkMass {
                    joint: arm.joint_names[k].clone(),
                    mass: tidy(b.mass),
                    center_of_mass: Position::from_vec(&b.com_in_joint.map(tidy)),
                    inertia: std::array::from_fn(|i| {
                        std::array::from_fn(|j| tidy(b.inertia_about_com[(i, j)]))
                    }),
                }
            })
            .collect(),
        total_mass: tidy(arm.total_mass()),
    }
}

fn table(rows: &[DhRow; N_JOINTS]) -> Vec<DhRowInfo> {
    rows.iter()
        .zip(JOINT_NAMES)
        .map(|(r, j)| DhRowInfo {
            joint: j.to_string(),
            theta_offset: r.theta_offset,
            d: tidy(r.d),
            a: tidy(r.a),
            alpha: r.alpha,
        })
        .collect()
}

/// The robot model.
///
/// Joint names and limits (position, velocity, effort), fixed frames, link masses and inertias,
/// both DH tables, and the collision model (each link's shapes, the pairs never checked).
#[utoipa::path(get, path = "/robot", tag = "model", responses((status = 200, description = "The model", body = RobotResponse)))]
pub async fn robot(State(state): State<AppState>) -> Json<RobotResponse> {
    let r = &state.robot;
    Json(RobotResponse {
        name: r.name.clone(),
        source: r.source.clone(),
        joint_names: JOINT_NAMES.iter().map(|s| s.to_string()).collect(),
        base_frame: "base".to_string(),
        units: RobotUnits {
            length: "m".into(),
            angle: "rad".into(),
            velocity: "rad/s".into(),
            effort: "N·m".into(),
            mass: "kg".into(),
            inertia: "kg·m²".into(),
        },
        arms: Arms { left: arm_info(&r.left), right: arm_info(&r.right) },
        dh: DhTables { paper: table(&PAPER_TABLE), exact: table(&EXACT_TABLE) },
        collision: collision_info(&state.collision, r),
    })
}

/// A health answer.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct Health {
    /// `ok`.
    #[schema(example = "ok")]
    pub status: String,
}

/// Liveness: the process answers.
#[utoipa::path(get, path = "/healthz", tag = "operations", responses((status = 200, description = "Alive", body = Health)))]
pub async fn healthz() -> Json<Health> {
    Json(Health { status: "ok".into() })
}

/// Readiness: the model is loaded and its self-check passed.
#[utoipa::path(
    get,
    path = "/readyz",
    tag = "operations",
    responses(
        (status = 200, description = "Ready", body = Health),
        (status = 503, description = "Not ready", body = super::error::Problem, content_type = "application/problem+json"),
    )
)]
pub async fn readyz(State(state): State<AppState>) -> Result<Json<Health>, ApiError> {
    if state.ready.load(std::sync::atomic::Ordering::Relaxed) {
        Ok(Json(Health { status: "ok".into() }))
    } else {
        Err(ApiError::from_status(
            axum::http::StatusCode::SERVICE_UNAVAILABLE,
            "the model self-check has not passed",
        ))
    }
}
