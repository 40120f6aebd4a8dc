//! `POST /collision`: is the whole robot (both arms, head, torso, pedestal) in collision, with
//! itself, with obstacles and with the objects its hands hold; optionally the distances. Single
//! (`joints`) or batch (`configurations`). The checker is [`crate::collision`].

use crate::api::wire::objects::objects_only;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::AppState;
use super::endpoint::{Endpoint, Reply};
use super::error::{ApiError, Errors, FieldError};
use super::wire::envelope::{Answer, Head, Names, Problems};
use super::wire::joints::BothArms;
use super::wire::options::check;
use super::wire::{
    AngleUnit, BothArmsName, CommonOptions, JointInput, PoseIn, Position, Takes, Units, Xyz, parse_pose,
};
use crate::collision::query::{
    Attached, DistanceReport, Obstacle, ObstacleShape, PairHit, RobotState, Scene, Scratch,
};
use crate::collision::shape::Shape;
use crate::collision::{CollisionModel, untucked};
use crate::math::{Se3, Vec3};
use crate::model::{Robot, Side};

/// Most obstacles in one request.
pub const MAX_OBSTACLES: usize = 64;
/// Most attached objects in one request.
pub const MAX_ATTACHED: usize = 8;
/// Most allowed pairs in one request.
pub const MAX_ALLOWED_PAIRS: usize = 1024;
/// Largest padding, clearance or distance threshold \[m\].
pub const MAX_LENGTH: f64 = 10.0;

/// An obstacle (base frame) or an attached object (hand frame, with `arm`).
#[derive(Clone, Debug, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
#[schema(example = json!({"name": "table", "shape": "plane", "normal": {"x": 0, "y": 0, "z": 1}, "offset": -0.2}))]
pub struct ObjectInput {
    /// Its name in answers (unique, and not a link's name).
    #[schema(min_length = 1, max_length = 128)]
    pub name: String,
    /// `box`, `sphere`, `cylinder`, `capsule` or `plane` (obstacles only).
    #[schema(schema_with = shape_schema)]
    pub shape: String,
    /// Full side lengths of a box \[m\].
    pub size: Option<Xyz>,
    /// Radius of a sphere, cylinder or capsule \[m\].
    pub radius: Option<f64>,
    /// Length of a cylinder, or of a capsule's flat part, along the shape's z axis \[m\].
    pub length: Option<f64>,
    /// A plane's outward normal (base frame): the half-space `normal · p ≤ offset` is solid.
    pub normal: Option<Xyz>,
    /// A plane's offset \[m\] along the unit normal.
    pub offset: Option<f64>,
    /// The shape's pose (obstacle: base frame; attached: hand frame), a pose input whose
    /// orientation may be left out (then the frame's axes); default the origin.
    pub pose: Option<PoseIn>,
    /// Attached objects: the hand holding it, `left` or `right`.
    #[schema(schema_with = holding_arm_schema)]
    pub arm: Option<String>,
}

fn shape_schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
    super::wire::schema::string_enum(
        &["box", "sphere", "cylinder", "capsule", "plane"],
        "`box`, `sphere`, `cylinder`, `capsule` or `plane` (obstacles only).",
    )
}

fn holding_arm_schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
    super::wire::schema::string_enum(
        &["left", "right"],
        "Attached objects: the hand holding it, `left` or `right`.",
    )
}

/// A collision request.
#[derive(Debug, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
#[schema(example = json!({"joints": {"left": [0, -0.55, 0, 0.75, 0, 1.26, 0]}, "distances": true}))]
pub struct CollisionRequest {
    /// The common options: `arm` only `both` (the default: the whole robot is checked),
    /// `angle_unit` (joints and `head_pan`), `check_limits`; no `frame` (obstacles are in the
    /// base frame, attached objects in their hand's), `model` or `tool`.
    #[serde(flatten)]
    pub common: CommonOptions,
    /// One configuration: both arms' joints; an arm left out of `{"left", "right"}` is at the
    /// Baxter SDK's untucked pose (`{}`: both arms untucked).
    #[schema(value_type = Option<BothArms>)]
    pub joints: Option<JointInput>,
    /// A batch of configurations; the answer has `results` in the same order.
    #[schema(value_type = Option<Vec<BothArms>>)]
    pub configurations: Option<Vec<JointInput>>,
    /// The world: `head_pan`, `obstacles`, `attached`, `padding`.
    #[serde(flatten)]
    pub world: WorldOptions,
    /// Pairs not checked in this request: link, obstacle or attached-object names.
    #[serde(default)]
    pub allowed_pairs: Vec<[String; 2]>,
    /// Also the minimum distance, the closest pair and the near pairs (default false).
    #[serde(default)]
    pub distances: bool,
    /// Near pairs are those closer than this \[m\] (default 0.05).
    pub distance_threshold: Option<f64>,
    /// Yes/no answers only (default false): each configuration's check stops at its first
    /// contact, `colliding` is left empty, and a batch runs on every core. Not with `distances`.
    #[serde(default)]
    pub first_contact_only: bool,
}

/// The world around the arms, flattened into every request that checks collisions
/// (`/collision`, `/ik`, `/workspace`, `/trajectory`, `/simulate`); `other_arm` and
/// `allowed_pairs` stay in the requests that take them.
#[derive(Clone, Debug, Default, Deserialize, ToSchema)]
pub struct WorldOptions {
    /// The head's pan angle (angle unit; default 0).
    pub head_pan: Option<f64>,
    /// Obstacles fixed in the base frame (at most 64), checked against the moving links and
    /// attached objects.
    #[serde(default)]
    pub obstacles: Vec<ObjectInput>,
    /// Objects held in a hand (at most 8), checked against everything but their own gripper.
    #[serde(default)]
    pub attached: Vec<ObjectInput>,
    /// Growth of every robot shape \[m\] (default 0, at most 10).
    pub padding: Option<f64>,
}

impl WorldOptions {
    /// Finds which option of the world (or of a motion's collision check) failed to
    /// deserialise in a body that failed at its root, as [`locate_error`] does for the common
    /// options: a flattened block is read without its path.
    ///
    /// [`locate_error`]: super::wire::options::locate_error
    pub fn locate_error(body: &serde_json::Value) -> Option<FieldError> {
        body.as_object()?.iter().find_map(|(key, v)| match key.as_str() {
            "head_pan" | "padding" => check::<Option<f64>>(key, v),
            "obstacles" | "attached" => check::<Vec<ObjectInput>>(key, v),
            "other_arm" => check::<Option<JointInput>>(key, v),
            "allowed_pairs" => check::<Vec<[String; 2]>>(key, v),
            "check_collisions" => check::<bool>(key, v),
            "on_collision" => check::<Option<String>>(key, v),
            _ => None,
        })
    }

    /// The options given, by pointer.
    pub fn given(&self) -> impl Iterator<Item = &'static str> {
        [
            ("/head_pan", self.head_pan.is_some()),
            ("/obstacles", !self.obstacles.is_empty()),
            ("/attached", !self.attached.is_empty()),
            ("/padding", self.padding.is_some()),
        ]
        .into_iter()
        .filter_map(|(p, g)| g.then_some(p))
    }

    /// Validates the world (with the request's `allowed_pairs`) and the rest of the robot: with
    /// `moving: Some((side, other_arm))` the other arm at `other_arm` (default, and both arms
    /// without it: the SDK's untucked pose), the head at `head_pan`. Errors point below the
    /// request's root.
    pub fn validate(
        &self,
        state: &AppState,
        moving: Option<(Side, Option<&JointInput>)>,
        allowed_pairs: &[[String; 2]],
        unit: AngleUnit,
        check_limits: bool,
        errors: &mut Errors,
    ) -> (WorldInput, RobotState) {
        let world = WorldInput::validate(
            &state.collision,
            &self.obstacles,
            &self.attached,
            self.padding,
            allowed_pairs,
            unit,
            errors,
        );
        let mut rest = RobotState::default();
        if let Some((side, Some(q))) = moving {
            let other = match side {
                Side::Left => Side::Right,
                Side::Right => Side::Left,
            };
            if let Some(v) =
                errors.take(q.positions(|| "/other_arm".into(), state.robot.arm(other), unit, check_limits))
            {
                *rest.arm_mut(other) = v;
            }
        }
        if let Some(v) = head_pan_rad(self.head_pan, unit, errors) {
            rest.head_pan = v;
        }
        (world, rest)
    }
}

/// The head's pan \[rad\] given in `unit`, if given (finite, within ±10 rad; else an error at
/// `/head_pan` and `None`).
pub fn head_pan_rad(head_pan: Option<f64>, unit: AngleUnit, errors: &mut Errors) -> Option<f64> {
    match head_pan.map(|v| unit.to_rad(v)) {
        Some(v) if v.is_finite() && v.abs() <= 10.0 => Some(v),
        Some(_) => {
            errors.push("/head_pan", "head_pan must be finite, within ±10 rad");
            None
        }
        None => None,
    }
}

/// A pair in contact.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct ContactOut {
    /// First party (link, obstacle or attached-object name).
    pub a: String,
    /// Second party.
    pub b: String,
    /// Penetration depth of the padded shapes \[m\].
    pub depth: Option<f64>,
}

impl ContactOut {
    /// Each pair of `hits`, named as in `scene`.
    pub fn of(scene: &Scene, hits: &[PairHit]) -> Vec<ContactOut> {
        let name = |p| scene.name(p).to_string();
        hits.iter().map(|h| ContactOut { a: name(h.a), b: name(h.b), depth: h.depth }).collect()
    }
}

/// The pairs in contact, with their depths, of the robot at `state`.
pub fn contacts_at(scene: &Scene, scratch: &mut Scratch, state: &RobotState) -> Vec<ContactOut> {
    scene.update(scratch, state);
    let mut hits = Vec::new();
    scene.colliding(scratch, true, &mut hits);
    ContactOut::of(scene, &hits)
}

/// The closest pair.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct ClosestOut {
    /// First party.
    pub a: String,
    /// Second party.
    pub b: String,
    /// The point of `a` nearest `b` (base frame) \[m\].
    #[schema(min_items = 3, max_items = 3)]
    pub point_a: [f64; 3],
    /// The point of `b` nearest `a` \[m\].
    #[schema(min_items = 3, max_items = 3)]
    pub point_b: [f64; 3],
    /// Signed distance of the padded shapes \[m\].
    pub distance: f64,
}

/// A near pair.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct PairOut {
    /// First party.
    pub a: String,
    /// Second party.
    pub b: String,
    /// Signed distance \[m\].
    pub distance: f64,
}

/// The answer for one configuration.
#[serde_with::skip_serializing_none]
#[derive(Debug, Default, Serialize, Deserialize, ToSchema)]
pub struct CollisionResult {
    /// Whether any checked pair is in contact.
    pub in_collision: bool,
    /// Every pair in contact.
    pub colliding: Vec<ContactOut>,
    /// With `distances`: the minimum signed distance \[m\] (negative: a penetration depth).
    pub min_distance: Option<f64>,
    /// With `distances`: the closest pair and its witness points.
    pub closest: Option<ClosestOut>,
    /// With `distances`: every pair closer than `distance_threshold`.
    pub pairs: Option<Vec<PairOut>>,
}

/// What every collision answer echoes.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct CollisionHead {
    /// Always `both`.
    pub arm: BothArmsName,
    /// Units.
    pub units: Units,
    /// Link pairs and obstacle pairs checked.
    pub checked_pairs: usize,
}

impl Head for CollisionHead {
    const ANSWER: &'static str = "CollisionResponse";
}

/// The answer: the echo, then one configuration's result fields (with `joints`) or `results`
/// in the order of `configurations`.
pub type CollisionResponse = Answer<CollisionHead, CollisionResult>;

super::endpoint::post_handler! {
    /// Self-collision and obstacles of the whole robot.
    ///
    /// Both arms (an omitted arm at the SDK's untucked pose), the head at `head_pan`, obstacles,
    /// attached objects, `padding`, `allowed_pairs`; with `distances`, the minimum distance, the
    /// closest pair with witness points and the pairs under `distance_threshold`.
    collision: CollisionOp, "/collision", tag "collision", body CollisionRequest,
    ok (status = 200, description = "Collision answer (or answers)", body = CollisionResponse),
    invalid "Invalid request (limits, shapes, sizes, names, caps)"
}

/// A world validated from a request (shared by every endpoint that checks collisions).
#[derive(Clone, Debug, Default)]
pub struct WorldInput {
    /// Obstacles.
    pub obstacles: Vec<Obstacle>,
    /// Attached objects.
    pub attached: Vec<Attached>,
    /// Padding \[m\].
    pub padding: f64,
    /// Allowed pairs.
    pub allowed: Vec<(String, String)>,
}

fn finite_len(v: Option<f64>, pointer: &str, what: &str, errors: &mut Errors) -> f64 {
    match v {
        Some(x) if x.is_finite() && x > 0.0 && x <= MAX_LENGTH => x,
        Some(x) => {
            errors.push(pointer, format!("{what} must be positive and at most {MAX_LENGTH} m (got {x})"));
            1.0
        }
        None => {
            errors.push(pointer, format!("{what} is required"));
            1.0
        }
    }
}

/// A shape's pose at `pointer`: a pose input (rpy in `unit`) whose orientation may be left out,
/// within 1000 m of the origin; the identity when not given.
fn pose_of(p: &Option<PoseIn>, pointer: &str, unit: AngleUnit, errors: &mut Errors) -> Se3 {
    let Some(p) = p else { return Se3::identity() };
    let mut p = p.clone();
    if !p.position.to_vec().iter().all(|v| v.is_finite() && v.abs() <= 1e3) {
        errors.push(format!("{pointer}/position"), "a position needs finite coordinates within 1000 m");
        // The orientation is still checked, once.
        p.position = Position::from_vec(&Vec3::zeros());
    }
    if p.orientation.is_none() && p.rotation.is_none() && p.rpy.is_none() {
        return Se3::new(crate::math::Mat3::identity(), p.position.to_vec());
    }
    errors.take(parse_pose(&p, pointer, unit)).unwrap_or_else(Se3::identity)
}

fn shape_of(o: &ObjectInput, pointer: &str, plane_ok: bool, errors: &mut Errors) -> Option<ObstacleShape> {
    let p = |f: &str| format!("{pointer}/{f}");
    Some(match o.shape.as_str() {
        "sphere" => ObstacleShape::Solid(Shape::Sphere {
            radius: finite_len(o.radius, &p("radius"), "radius", errors),
        }),
        "cylinder" | "capsule" => {
            let radius = finite_len(o.radius, &p("radius"), "radius", errors);
            let half_length = 0.5 * finite_len(o.length, &p("length"), "length", errors);
            ObstacleShape::Solid(if o.shape == "cylinder" {
                Shape::Cylinder { radius, half_length }
            } else {
                Shape::Capsule { radius, half_length }
            })
        }
        "box" => match o.size {
            Some(s) => {
                let half = [("x", s.x), ("y", s.y), ("z", s.z)].map(|(k, v)| {
                    0.5 * finite_len(Some(v), &format!("{pointer}/size/{k}"), "a box side", errors)
                });
                ObstacleShape::Solid(Shape::Box { half })
            }
            None => {
                errors.push(p("size"), "a box needs size {x, y, z}");
                return None;
            }
        },
        "plane" if plane_ok => {
            let n = o.normal.map(|n| Vec3::new(n.x, n.y, n.z));
            let normal = match n {
                Some(n) if n.iter().all(|v| v.is_finite()) && n.norm() > 1e-9 => n.normalize(),
                Some(_) => {
                    errors.push(p("normal"), "a plane's normal must be finite and not zero");
                    Vec3::z()
                }
                None => {
                    errors.push(p("normal"), "a plane needs a normal {x, y, z}");
                    Vec3::z()
                }
            };
            let offset = match o.offset {
                Some(v) if v.is_finite() && v.abs() <= 1e3 => v,
                Some(_) => {
                    errors.push(p("offset"), "a plane's offset must be finite, within 1000 m");
                    0.0
                }
                None => 0.0,
            };
            ObstacleShape::Plane { normal, offset }
        }
        other => {
            let allowed = if plane_ok {
                "box, sphere, cylinder, capsule or plane"
            } else {
                "box, sphere, cylinder or capsule"
            };
            errors.push(p("shape"), format!("unknown shape '{other}': expected {allowed}"));
            return None;
        }
    })
}

impl WorldInput {
    /// Validates obstacles, attached objects, padding and allowed pairs; errors point below
    /// the request's root.
    pub fn validate(
        model: &CollisionModel,
        obstacles: &[ObjectInput],
        attached: &[ObjectInput],
        padding: Option<f64>,
        allowed_pairs: &[[String; 2]],
        unit: AngleUnit,
        errors: &mut Errors,
    ) -> WorldInput {
        let mut w = WorldInput::default();
        if obstacles.len() > MAX_OBSTACLES {
            errors.push("/obstacles", format!("at most {MAX_OBSTACLES} obstacles (got {})", obstacles.len()));
        }
        if attached.len() > MAX_ATTACHED {
            errors.push(
                "/attached",
                format!("at most {MAX_ATTACHED} attached objects (got {})", attached.len()),
            );
        }
        if allowed_pairs.len() > MAX_ALLOWED_PAIRS {
            errors.push("/allowed_pairs", format!("at most {MAX_ALLOWED_PAIRS} pairs"));
        }
        let mut names: Vec<&str> = Vec::new();
        let check_name = |names: &[&str], name: &'static str, i: usize, n: &str, errors: &mut Errors| {
            let pointer = format!("/{name}/{i}/name");
            if n.is_empty() || n.len() > 128 {
                errors.push(pointer, "a name of 1 to 128 characters is required");
            } else if model.link_index(n).is_some() {
                errors.push(pointer, format!("'{n}' is a link's name"));
            } else if names.contains(&n) {
                errors.push(pointer, format!("the name '{n}' is used twice"));
            }
        };
        for (i, o) in obstacles.iter().take(MAX_OBSTACLES).enumerate() {
            check_name(&names, "obstacles", i, &o.name, errors);
            names.push(&o.name);
            let pointer = format!("/obstacles/{i}");
            if o.arm.is_some() {
                errors.push(
                    format!("{pointer}/arm"),
                    "an obstacle is fixed in the base frame; `arm` is for attached objects",
                );
            }
            let x = pose_of(&o.pose, &format!("{pointer}/pose"), unit, errors);
            if let Some(shape) = shape_of(o, &pointer, true, errors) {
                w.obstacles.push(Obstacle { name: o.name.clone(), shape, x_base_obstacle: x });
            }
        }
        for (i, o) in attached.iter().take(MAX_ATTACHED).enumerate() {
            check_name(&names, "attached", i, &o.name, errors);
            names.push(&o.name);
            let pointer = format!("/attached/{i}");
            let side = match o.arm.as_deref() {
                Some("left") => Side::Left,
                Some("right") => Side::Right,
                Some(other) => {
                    errors.push(
                        format!("{pointer}/arm"),
                        format!("unknown arm '{other}': expected left or right"),
                    );
                    Side::Left
                }
                None => {
                    errors.push(format!("{pointer}/arm"), "an attached object needs the arm holding it");
                    Side::Left
                }
            };
            let x = pose_of(&o.pose, &format!("{pointer}/pose"), unit, errors);
            if let Some(ObstacleShape::Solid(shape)) = shape_of(o, &pointer, false, errors) {
                w.attached.push(Attached { name: o.name.clone(), side, shape, x_hand_object: x });
            }
        }
        w.padding = match padding {
            None => 0.0,
            Some(p) if p.is_finite() && (0.0..=MAX_LENGTH).contains(&p) => p,
            Some(p) => {
                errors.push("/padding", format!("padding must be between 0 and {MAX_LENGTH} m (got {p})"));
                0.0
            }
        };
        for (i, [a, b]) in allowed_pairs.iter().take(MAX_ALLOWED_PAIRS).enumerate() {
            for (j, n) in [a, b].into_iter().enumerate() {
                if model.link_index(n).is_none() && !names.contains(&n.as_str()) {
                    errors.push(
                        format!("/allowed_pairs/{i}/{j}"),
                        format!("'{n}' is neither a link with collision geometry nor an obstacle or attached object"),
                    );
                }
            }
            w.allowed.push((a.clone(), b.clone()));
        }
        w
    }

    /// The scene (names were checked by [`WorldInput::validate`]).
    pub fn scene<'m>(&self, model: &'m CollisionModel) -> Scene<'m> {
        Scene::with_world(model, self.padding, self.obstacles.clone(), self.attached.clone(), &self.allowed)
            .unwrap_or_else(|_| Scene::new(model))
    }
}

/// The validated request.
pub struct CollisionProblems {
    model: std::sync::Arc<CollisionModel>,
    world: WorldInput,
    unit: AngleUnit,
    states: Problems<RobotState>,
    distances: bool,
    threshold: f64,
    first_contact_only: bool,
}

/// `POST /collision` as an [`Endpoint`].
pub struct CollisionOp;

/// The robot's state of both arms' joints `joints` at `pointer` (an arm not given is at its
/// untucked pose, as are both with `{}`), the head at `head_pan` \[rad\]. The pointer is built
/// only when an error needs it.
fn arms_state(
    robot: &Robot,
    joints: &JointInput,
    head_pan: f64,
    pointer: impl FnOnce() -> String,
    unit: AngleUnit,
    check: bool,
) -> Result<RobotState, Vec<FieldError>> {
    let mut s = RobotState { head_pan, ..RobotState::default() };
    *s.arm_mut(Side::Left) = untucked(Side::Left);
    *s.arm_mut(Side::Right) = untucked(Side::Right);
    if matches!(joints, JointInput::Json(serde_json::Value::Object(m)) if m.is_empty()) {
        return Ok(s);
    }
    let b = joints.both_positions(pointer, robot, unit, check)?;
    for (side, q) in [(Side::Left, b.left), (Side::Right, b.right)] {
        if let Some(q) = q {
            *s.arm_mut(side) = q;
        }
    }
    Ok(s)
}

impl Endpoint for CollisionOp {
    const TAKES: Takes = Takes::WHOLE_ROBOT;
    type Request = CollisionRequest;
    type Valid = CollisionProblems;

    fn validate(req: Self::Request, state: &AppState, _: Option<&str>) -> Result<Self::Valid, ApiError> {
        let mut errors = Errors::default();
        let c = req.common.validate(Self::TAKES, &mut errors);
        let problems =
            Problems::select(req.joints, req.configurations, Names::JOINTS, state.limits.max_batch)?;
        let model = state.collision.clone();
        let (world, rest) =
            req.world.validate(state, None, &req.allowed_pairs, c.unit, c.check_limits, &mut errors);
        let head_pan = rest.head_pan;
        let threshold = match req.distance_threshold {
            None => 0.05,
            Some(t) if t.is_finite() && (0.0..=MAX_LENGTH).contains(&t) => t,
            Some(t) => {
                errors.push("/distance_threshold", format!("must be between 0 and {MAX_LENGTH} m (got {t})"));
                0.05
            }
        };
        let states = problems.validate(&mut errors, |pointer, joints| {
            arms_state(&state.robot, &joints, head_pan, || pointer.get(), c.unit, c.check_limits)
        });
        if req.first_contact_only && req.distances {
            errors.push("/first_contact_only", "first_contact_only answers yes or no: not with distances");
        }
        errors.finish()?;
        Ok(CollisionProblems {
            model,
            world,
            unit: c.unit,
            states,
            distances: req.distances,
            threshold,
            first_contact_only: req.first_contact_only,
        })
    }

    fn heavy(v: &Self::Valid) -> bool {
        v.states.len() >= super::endpoint::BLOCKING_BATCH || v.distances && v.states.len() > 4
    }

    fn answer(v: Self::Valid) -> Result<Reply, ApiError> {
        let scene = v.world.scene(&v.model);
        if v.first_contact_only {
            // The broad phase and the first contact end each check; both cores share the batch.
            let hits = crate::collision::batch_in_collision(&scene, &v.states.items, 0.0);
            let results =
                hits.into_iter().map(|in_collision| CollisionResult { in_collision, ..Default::default() });
            return Self::reply(&v, &scene, results.collect());
        }
        let one =
            |scratch: &mut Scratch, hits: &mut Vec<PairHit>, report: &mut DistanceReport, s: &RobotState| {
                scene.update(scratch, s);
                let name = |p| scene.name(p).to_string();
                if v.distances {
                    scene.distances(scratch, v.threshold, report);
                    CollisionResult {
                        in_collision: !report.colliding.is_empty(),
                        colliding: ContactOut::of(&scene, &report.colliding),
                        min_distance: report.closest.map(|c| c.distance),
                        closest: report.closest.map(|c| ClosestOut {
                            a: name(c.a),
                            b: name(c.b),
                            point_a: c.point_a,
                            point_b: c.point_b,
                            distance: c.distance,
                        }),
                        pairs: Some(
                            report
                                .near
                                .iter()
                                .map(|p| PairOut { a: name(p.a), b: name(p.b), distance: p.distance })
                                .collect(),
                        ),
                    }
                } else {
                    // Without distances, one configuration: its pairs with their depths. A batch:
                    // the yes/no answer, its first pair only is cheap; the pairs without depths.
                    scene.colliding(scratch, !v.states.is_batch, hits);
                    CollisionResult {
                        in_collision: !hits.is_empty(),
                        colliding: ContactOut::of(&scene, hits),
                        ..Default::default()
                    }
                }
            };
        let results: Vec<CollisionResult> = v
            .states
            .items
            .par_chunks(256)
            .flat_map_iter(|chunk| {
                let mut scratch = Scratch::new(&v.model);
                let (mut hits, mut report) = (Vec::new(), DistanceReport::default());
                chunk.iter().map(|s| one(&mut scratch, &mut hits, &mut report, s)).collect::<Vec<_>>()
            })
            .collect();
        Self::reply(&v, &scene, results)
    }
}

impl CollisionOp {
    fn reply(v: &CollisionProblems, scene: &Scene, results: Vec<CollisionResult>) -> Result<Reply, ApiError> {
        let checked_pairs = scene.checked_pairs();
        let units = Units::new(v.unit);
        let head = CollisionHead { arm: BothArmsName::Both, units, checked_pairs };
        let answer = CollisionResponse { head, body: v.states.answer(results)? };
        Reply::json(&answer)
    }
}

objects_only!(ObjectInput);
