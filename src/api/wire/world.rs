//! The world around the robot, as requests give it: obstacles fixed in the base frame, objects
//! held in a hand, padding, allowed pairs and the head's pan ([`WorldOptions`], flattened into
//! every request that checks collisions), validated into a [`WorldInput`] whose
//! [`WorldInput::scene`] the checker runs on.

use crate::api::AppState;
use crate::api::error::{ApiError, Errors, FieldError};
use crate::api::wire::objects::objects_only;
use crate::api::wire::options::check;
use crate::api::wire::{AngleUnit, ArmName, JointInput, PoseIn, Position, Xyz, parse_pose};
use crate::collision::CollisionModel;
use crate::collision::query::{Attached, Obstacle, ObstacleShape, RobotState, Scene};
use crate::collision::shape::Shape;
use crate::math::{Se3, Vec3};
use crate::model::Side;
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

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
    /// `box`, `sphere`, `cylinder`, `capsule` or `plane` (obstacles only): a [`ShapeName`].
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
    /// Attached objects: the hand holding it, `left` or `right` (an [`ArmName`]).
    #[schema(schema_with = holding_arm_schema)]
    pub arm: Option<String>,
}

/// The shape of an obstacle or of an attached object (an attached object is not a plane). The
/// field stays a string in [`ObjectInput`], so that a wrong value is answered with its pointer
/// among the world's other errors; this enum gives its schema and its reading.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum ShapeName {
    /// A box of full side lengths `size`.
    Box,
    /// A sphere of `radius`.
    Sphere,
    /// A cylinder of `radius` and `length` along its z axis.
    Cylinder,
    /// A capsule: a cylinder of `radius` and `length` with a half-sphere at each end.
    Capsule,
    /// The solid half-space `normal · p ≤ offset` (obstacles only).
    Plane,
}

impl ShapeName {
    /// Every shape, in the order messages list them.
    pub const ALL: [ShapeName; 5] =
        [ShapeName::Box, ShapeName::Sphere, ShapeName::Cylinder, ShapeName::Capsule, ShapeName::Plane];

    /// Its JSON name.
    pub fn as_str(self) -> &'static str {
        match self {
            ShapeName::Box => "box",
            ShapeName::Sphere => "sphere",
            ShapeName::Cylinder => "cylinder",
            ShapeName::Capsule => "capsule",
            ShapeName::Plane => "plane",
        }
    }

    /// The shape of a JSON name.
    pub fn from_name(name: &str) -> Option<ShapeName> {
        ShapeName::ALL.into_iter().find(|s| s.as_str() == name)
    }

    /// The names of the shapes that `plane_ok` allows, for messages: "box, sphere, … or plane".
    fn expected(plane_ok: bool) -> String {
        let names: Vec<&str> = ShapeName::ALL
            .into_iter()
            .filter(|s| plane_ok || *s != ShapeName::Plane)
            .map(ShapeName::as_str)
            .collect();
        let (last, rest) = names.split_last().expect("at least one shape");
        format!("{} or {last}", rest.join(", "))
    }
}

fn shape_schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
    crate::api::wire::schema::described(
        <ShapeName as utoipa::PartialSchema>::schema(),
        "`box`, `sphere`, `cylinder`, `capsule` or `plane` (obstacles only).",
    )
}

fn holding_arm_schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
    crate::api::wire::schema::described(
        <ArmName as utoipa::PartialSchema>::schema(),
        "Attached objects: the hand holding it, `left` or `right`.",
    )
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
    /// [`locate_error`]: crate::api::wire::options::locate_error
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
    let expected = || ShapeName::expected(plane_ok);
    let name = match ShapeName::from_name(&o.shape) {
        Some(ShapeName::Plane) if !plane_ok => {
            let detail = format!("a plane cannot be held in a hand: expected {}", expected());
            errors.push(p("shape"), detail);
            return None;
        }
        Some(name) => name,
        None => {
            errors.push(p("shape"), format!("unknown shape '{}': expected {}", o.shape, expected()));
            return None;
        }
    };
    Some(match name {
        ShapeName::Sphere => ObstacleShape::Solid(Shape::Sphere {
            radius: finite_len(o.radius, &p("radius"), "radius", errors),
        }),
        ShapeName::Cylinder | ShapeName::Capsule => {
            let radius = finite_len(o.radius, &p("radius"), "radius", errors);
            let half_length = 0.5 * finite_len(o.length, &p("length"), "length", errors);
            ObstacleShape::Solid(if name == ShapeName::Cylinder {
                Shape::Cylinder { radius, half_length }
            } else {
                Shape::Capsule { radius, half_length }
            })
        }
        ShapeName::Box => match o.size {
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
        ShapeName::Plane => plane_of(o, pointer, errors),
    })
}

/// A plane obstacle's normal (unit, base frame) and offset \[m\].
fn plane_of(o: &ObjectInput, pointer: &str, errors: &mut Errors) -> ObstacleShape {
    let p = |f: &str| format!("{pointer}/{f}");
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
            let side = match o.arm.as_deref().map(|name| (name, ArmName::from_name(name))) {
                Some((_, Some(arm))) => arm.into(),
                Some((other, None)) => {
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

    /// The scene. Names were checked by [`WorldInput::validate`], so this cannot fail unless
    /// validation and the checker disagree: then the request fails closed, a 500 logged with the
    /// reason, never a scene without the request's obstacles (which would answer "free").
    pub fn scene<'m>(&self, model: &'m CollisionModel) -> Result<Scene<'m>, ApiError> {
        Scene::with_world(model, self.padding, self.obstacles.clone(), self.attached.clone(), &self.allowed)
            .map_err(|e| {
                tracing::error!(error = ?e, "a validated world could not be built into a collision scene");
                ApiError::internal()
            })
    }
}

objects_only!(ObjectInput);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shapes_schema_lists_every_name_the_reader_takes() {
        let names = |schema: utoipa::openapi::RefOr<utoipa::openapi::schema::Schema>| {
            let json = serde_json::to_value(schema).unwrap();
            (json["enum"].clone(), json["description"].clone())
        };
        let (listed, description) = names(shape_schema());
        assert_eq!(listed, serde_json::json!(ShapeName::ALL.map(ShapeName::as_str)));
        assert!(description.as_str().unwrap().starts_with("`box`"), "{description}");
        for s in ShapeName::ALL {
            assert_eq!(ShapeName::from_name(s.as_str()), Some(s));
            assert_eq!(serde_json::to_value(s).unwrap(), s.as_str());
        }
        assert_eq!(ShapeName::from_name("cone"), None);
        assert_eq!(ShapeName::expected(true), "box, sphere, cylinder, capsule or plane");
        assert_eq!(ShapeName::expected(false), "box, sphere, cylinder or capsule");
        let (arms, _) = names(holding_arm_schema());
        assert_eq!(arms, serde_json::json!(["left", "right"]));
        for a in ["left", "right"] {
            assert_eq!(ArmName::from_name(a).map(|a| serde_json::to_value(a).unwrap()), Some(a.into()));
        }
        assert_eq!(ArmName::from_name("both"), None);
    }

    #[test]
    fn wrong_shapes_and_arms_are_said_at_their_pointers() {
        let model = CollisionModel::embedded();
        let object = |name: &str, shape: &str, arm: Option<&str>| ObjectInput {
            name: name.into(),
            shape: shape.into(),
            size: None,
            radius: Some(0.1),
            length: Some(0.1),
            normal: None,
            offset: None,
            pose: None,
            arm: arm.map(Into::into),
        };
        let obstacles = [object("cone", "cone", None), object("ball", "sphere", Some("left"))];
        let attached = [
            object("sheet", "plane", Some("left")),
            object("cup", "cylinder", Some("middle")),
            object("pen", "capsule", None),
        ];
        let mut errors = Errors::default();
        let world =
            WorldInput::validate(&model, &obstacles, &attached, None, &[], AngleUnit::Rad, &mut errors);
        let said: Vec<(&str, &str)> =
            errors.0.iter().map(|e| (e.pointer.as_str(), e.detail.as_str())).collect();
        assert_eq!(
            said,
            [
                (
                    "/obstacles/0/shape",
                    "unknown shape 'cone': expected box, sphere, cylinder, capsule or plane"
                ),
                ("/obstacles/1/arm", "an obstacle is fixed in the base frame; `arm` is for attached objects"),
                (
                    "/attached/0/shape",
                    "a plane cannot be held in a hand: expected box, sphere, cylinder or capsule"
                ),
                ("/attached/1/arm", "unknown arm 'middle': expected left or right"),
                ("/attached/2/arm", "an attached object needs the arm holding it"),
            ]
        );
        // Every object whose shape was read is in the world, with the arm it names.
        assert_eq!(world.obstacles.len(), 1);
        assert_eq!(world.attached.len(), 2);
    }

    #[test]
    fn a_world_the_checker_cannot_build_fails_closed_with_a_500() {
        let model = CollisionModel::embedded();
        // Validation would refuse this name; built by hand, it stands for validation and the
        // checker disagreeing.
        let world =
            WorldInput { allowed: vec![("left_hand".into(), "no such thing".into())], ..Default::default() };
        let Err(e) = world.scene(&model) else { panic!("no scene without the request's world") };
        assert_eq!(e.status.as_u16(), 500);
        let ok =
            WorldInput { allowed: vec![("left_wrist".into(), "right_wrist".into())], ..Default::default() };
        assert!(ok.scene(&model).is_ok());
    }
}
