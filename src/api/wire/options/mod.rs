//! The one block of common options, `arm`, `frame`, `model`, `angle_unit`, `check_limits` and
//! `tool`, flattened (`#[serde(flatten)]`) into every request type and its OpenAPI schema, and
//! validated once into [`Common`].
//!
//! Adding a common option: a field in [`CommonOptions`], its validated value in [`Common`]
//! (filled in [`CommonOptions::validate`]), its type in [`locate_error`], and a flag in
//! [`Takes`] when some endpoints do not use it. Nothing else changes.

pub mod patch;

use crate::api::wire::objects::objects_only;
use serde::{Deserialize, Serialize};
use serde_json::Value;
use utoipa::ToSchema;

use super::pointer::{from_path, join};
use super::pose::{PoseIn, parse_pose};
pub use super::units::{AngleUnit, Units};
use super::words::serde_detail;
use crate::api::error::{Errors, FieldError};
use crate::math::Se3;
use crate::model::{Frame, KinematicModel, Side};

/// `true`: the serde default of options that are on unless switched off (`check_limits` …).
pub fn yes() -> bool {
    true
}

/// Which arm a request is for (`both`: see [`ArmSelection`]); answers echo it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum ArmName {
    /// The left arm (default).
    #[default]
    Left,
    /// The right arm.
    Right,
}

impl ArmName {
    /// The arm of a JSON name (`left`, `right`), for a field read as a string so that a wrong
    /// value is answered with the field's own message.
    pub fn from_name(name: &str) -> Option<ArmName> {
        match name {
            "left" => Some(ArmName::Left),
            "right" => Some(ArmName::Right),
            _ => None,
        }
    }
}

impl From<ArmName> for Side {
    fn from(a: ArmName) -> Side {
        match a {
            ArmName::Left => Side::Left,
            ArmName::Right => Side::Right,
        }
    }
}

/// The `arm` of a request: one arm, or `both` (only where an endpoint says so; elsewhere 422).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum ArmSelection {
    /// The left arm (default).
    #[default]
    Left,
    /// The right arm.
    Right,
    /// Both arms: joints as 14 numbers or `{"left", "right"}` (only /fk, /ik, /collision and
    /// /trajectory take it).
    Both,
}

/// Adds to the document what the shared [`CommonOptions`] cannot say per endpoint: a request
/// (by schema name) of an endpoint that computes one arm ([`Takes::both_arms`] false) takes
/// `arm` `left` or `right` only, and one of the whole robot ([`Takes::one_arm`] false) `both`
/// only.
pub(crate) fn document(
    components: &mut utoipa::openapi::Components,
    endpoints: &[(std::borrow::Cow<'_, str>, Takes)],
) {
    use super::schema::{property, string_enum, with_all_of};
    for (name, takes) in endpoints {
        let arm = match (takes.one_arm, takes.both_arms) {
            (true, false) => string_enum(
                &["left", "right"],
                "This endpoint computes one arm: `left` (default) or `right`.",
            ),
            (false, _) => string_enum(&["both"], "Only `both` (the default): the whole robot is checked."),
            (true, true) => continue,
        };
        with_all_of(components, name, property("arm", arm));
    }
}

/// The `arm` a both-arm answer echoes: always `both` (its own type, so that the OpenAPI document
/// tells a both-arm answer from a one-arm one).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum BothArmsName {
    /// Both arms.
    #[default]
    Both,
}

/// The frame poses are expressed in.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum FrameName {
    /// The robot base frame (default; ROS `base`, identical to `torso`).
    #[default]
    Base,
    /// The arm's `<arm>_arm_mount` link.
    ArmMount,
    /// DH frame 0: the S0 joint frame at S0 = 0 (the seed paper's base frame).
    Shoulder,
}

impl From<FrameName> for Frame {
    fn from(f: FrameName) -> Frame {
        match f {
            FrameName::Base => Frame::Base,
            FrameName::ArmMount => Frame::ArmMount,
            FrameName::Shoulder => Frame::Shoulder,
        }
    }
}

/// The kinematic model.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum ModelName {
    /// The robot's exact geometry from its URDF (default).
    #[default]
    Urdf,
    /// The seed paper's sign-corrected DH table with the paper's own lengths.
    Dh,
}

impl From<ModelName> for KinematicModel {
    fn from(m: ModelName) -> KinematicModel {
        match m {
            ModelName::Urdf => KinematicModel::Urdf,
            ModelName::Dh => KinematicModel::Dh,
        }
    }
}

/// The options every request shares (flattened into it). An endpoint that does not use one of
/// them (say `tool`) answers 422 naming it.
#[derive(Clone, Debug, Default, PartialEq, Deserialize, ToSchema)]
pub struct CommonOptions {
    /// Which arm (default `left`; `both` only where the endpoint says so).
    #[schema(nullable = false)]
    #[serde(default, deserialize_with = "present")]
    pub arm: Option<ArmSelection>,
    /// Frame of every pose in the request and response (default `base`).
    #[schema(nullable = false)]
    #[serde(default, deserialize_with = "present")]
    pub frame: Option<FrameName>,
    /// Kinematic model (default `urdf`).
    #[schema(nullable = false)]
    #[serde(default, deserialize_with = "present")]
    pub model: Option<ModelName>,
    /// Unit of every angle in the request and response (default `rad`).
    #[serde(default)]
    pub angle_unit: AngleUnit,
    /// Reject joint values outside the URDF limits (default true).
    #[serde(default = "yes")]
    pub check_limits: bool,
    /// A tool centre point relative to the hand frame; the end-effector becomes the tool. With
    /// `"arm": "both"` it may be keyed by arm (`{"left": pose, "right": pose}`); one pose is then
    /// every hand's tool.
    #[schema(nullable = false)]
    #[serde(default, deserialize_with = "present")]
    pub tool: Option<PoseOrPerArmIn>,
    /// A calibrated arm: the `model_patch` of a `/calibrate` answer. The arm it names is computed
    /// with the calibrated geometry (mount, joint origins, hand, encoder offsets) instead of the
    /// loaded model's; `model` is then left out.
    #[schema(nullable = false)]
    #[serde(default, deserialize_with = "present")]
    pub calibration: Option<patch::ModelPatch>,
}

/// A pose input, or (with `"arm": "both"`) one per arm, as the request gave it: read by
/// [`PoseOrPerArmIn::read`], which points at the very field of an error (serde's untagged
/// enums would only say that no variant matched).
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(transparent)]
pub struct PoseOrPerArmIn(pub Value);

/// Documents a request field kept as it came (`$raw`, read later with pointers) as the type it
/// is read into (`$read`).
macro_rules! documented_as {
    ($raw:ty => $read:ty) => {
        impl utoipa::PartialSchema for $raw {
            fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
                <$read as utoipa::PartialSchema>::schema()
            }
        }

        impl utoipa::ToSchema for $raw {
            fn name() -> std::borrow::Cow<'static, str> {
                <$read as utoipa::ToSchema>::name()
            }

            fn schemas(schemas: &mut Vec<(String, utoipa::openapi::RefOr<utoipa::openapi::schema::Schema>)>) {
                <$read as utoipa::ToSchema>::schemas(schemas);
            }
        }
    };
}
pub(crate) use documented_as;

documented_as!(PoseOrPerArmIn => PoseOrPerArm);

impl PoseOrPerArmIn {
    /// The pose, or the poses per arm (an object whose keys are all `left` or `right`), with
    /// every error's pointer below `pointer`.
    pub fn read(&self, pointer: &str) -> Result<PoseOrPerArm, Vec<FieldError>> {
        Ok(match read_one_or_per_arm::<PoseIn>(&self.0, pointer)? {
            OneOrPair::One(one) => PoseOrPerArm::One(one),
            OneOrPair::PerArm([left, right]) => PoseOrPerArm::PerArm(PosePerArm { left, right }),
        })
    }
}

/// One value, or one per arm (`[left, right]`, an arm left out `None`).
pub enum OneOrPair<T> {
    /// One value.
    One(T),
    /// Each arm's.
    PerArm([Option<T>; 2]),
}

/// Reads `v` as one `T`, or (an object whose keys are all `left` or `right`) one `T` per arm
/// (`[left, right]`, an arm left out `None`), with every error's pointer below `pointer`: serde's
/// untagged enums would only say that no variant matched.
pub fn read_one_or_per_arm<T: serde::de::DeserializeOwned>(
    v: &Value,
    pointer: &str,
) -> Result<OneOrPair<T>, Vec<FieldError>> {
    let one = |v: &Value, p: &str| {
        serde_path_to_error::deserialize::<_, T>(v).map_err(|e| {
            vec![FieldError::new(format!("{p}{}", from_path(e.path())), serde_detail(&e.into_inner()))]
        })
    };
    match v {
        Value::Object(m) if !m.is_empty() && m.keys().all(|k| k == "left" || k == "right") => {
            let mut errors = Vec::new();
            let mut arm = |key: &str| {
                let v = m.get(key).filter(|v| !v.is_null())?;
                one(v, &join(pointer, key)).map_err(|e| errors.extend(e)).ok()
            };
            let pair = [arm("left"), arm("right")];
            if errors.is_empty() { Ok(OneOrPair::PerArm(pair)) } else { Err(errors) }
        }
        v => one(v, pointer).map(OneOrPair::One),
    }
}

/// A pose input, or (with `"arm": "both"`) one per arm: a tool, an IK target.
#[derive(Clone, Debug, PartialEq, Deserialize, ToSchema)]
#[serde(untagged)]
pub enum PoseOrPerArm {
    /// One pose.
    One(PoseIn),
    /// Each arm's pose (an arm left out has none).
    PerArm(PosePerArm),
}

/// A pose per arm (a tool: in each hand's frame; an IK target: in each arm's `frame`).
#[derive(Clone, Debug, PartialEq, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct PosePerArm {
    /// The left arm's.
    pub left: Option<PoseIn>,
    /// The right arm's.
    pub right: Option<PoseIn>,
}

/// An optional field that, when present, is a value (`null` is refused, as for a required type).
pub fn present<'de, D: serde::Deserializer<'de>, T: Deserialize<'de>>(d: D) -> Result<Option<T>, D::Error> {
    T::deserialize(d).map(Some)
}

/// Which common options an endpoint uses; a request giving another one is a 422.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Takes {
    /// `"arm": "left"` or `"right"` (without it, `arm` is `both` or left out).
    pub one_arm: bool,
    /// `"arm": "both"`.
    pub both_arms: bool,
    /// `frame`.
    pub frame: bool,
    /// `model`.
    pub model: bool,
    /// `tool`.
    pub tool: bool,
    /// `calibration` (a `/calibrate` answer's `model_patch`).
    pub calibration: bool,
}

impl Takes {
    /// One arm, every other option.
    pub const ONE_ARM: Takes =
        Takes { one_arm: true, both_arms: false, frame: true, model: true, tool: true, calibration: false };
    /// The whole robot (`"arm": "both"`, the default), in the base frame, with the URDF's
    /// geometry and no tool.
    pub const WHOLE_ROBOT: Takes = Takes {
        one_arm: false,
        both_arms: true,
        frame: false,
        model: false,
        tool: false,
        calibration: false,
    };
}

/// The longest tool offset accepted \[m\]: keeps every product of the Jacobian analysis far
/// from overflow.
pub const MAX_TOOL_OFFSET: f64 = 1e3;

/// The common options, validated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Common {
    /// The arm (for `"arm": "both"`, see `both`).
    pub arm: ArmName,
    /// Whether the request is for both arms (only where [`Takes::both_arms`]).
    pub both: bool,
    /// The frame of poses.
    pub frame: FrameName,
    /// The kinematic model.
    pub model: ModelName,
    /// The angle unit of the request and its answer.
    pub unit: AngleUnit,
    /// Whether joint positions are checked against the limits.
    pub check_limits: bool,
    /// The tool centre point in the hand frame, if any (`x_hand_tool`).
    pub x_hand_tool: Option<Se3>,
    /// With `both`: each arm's tool in its hand frame (`[left, right]`).
    pub tools: [Option<Se3>; 2],
    /// The calibrated geometry of the request's arm, if it sent one.
    pub calibration: Option<crate::calibration::Geometry>,
}

impl Common {
    /// The arm's side.
    pub fn side(&self) -> Side {
        self.arm.into()
    }

    /// The `units` block of an answer.
    pub fn units(&self) -> Units {
        Units::new(self.unit)
    }

    /// The robot to compute with: `robot`, or a copy whose arm has the request's calibration.
    pub fn robot(&self, robot: &std::sync::Arc<crate::model::Robot>) -> std::sync::Arc<crate::model::Robot> {
        match &self.calibration {
            None => robot.clone(),
            Some(g) => {
                let mut r = (**robot).clone();
                match self.side() {
                    Side::Left => r.left = g.apply_to(&r.left),
                    Side::Right => r.right = g.apply_to(&r.right),
                }
                std::sync::Arc::new(r)
            }
        }
    }
}

impl CommonOptions {
    /// Validates the options an endpoint `takes`; errors go to `errors` (the values then fall
    /// back to their defaults so that the rest of the request is still checked).
    pub fn validate(&self, takes: Takes, errors: &mut Errors) -> Common {
        let default_arm = if takes.one_arm { ArmSelection::Left } else { ArmSelection::Both };
        let (arm, both) = match self.arm.unwrap_or(default_arm) {
            a @ (ArmSelection::Left | ArmSelection::Right) if !takes.one_arm => {
                let name = if a == ArmSelection::Left { "left" } else { "right" };
                errors.push(
                    "/arm",
                    format!("this endpoint checks the whole robot: \"arm\" is \"both\" (the default), not \"{name}\""),
                );
                (ArmName::Left, true)
            }
            ArmSelection::Left => (ArmName::Left, false),
            ArmSelection::Right => (ArmName::Right, false),
            ArmSelection::Both if takes.both_arms => (ArmName::Left, true),
            ArmSelection::Both => {
                errors
                    .push("/arm", "this endpoint computes one arm: give \"left\" or \"right\", not \"both\"");
                (ArmName::Left, false)
            }
        };
        // Only the whole robot's check (`/collision`) takes no frame.
        if self.frame.is_some() && !takes.frame {
            errors.push("/frame", "this endpoint has no frame option: obstacles are in the base frame, attached objects in their hand's");
        }
        if self.model.is_some() && !takes.model {
            errors.push("/model", "this endpoint has no kinematic model option (it uses the URDF)");
        }
        let unit = self.angle_unit;
        let tool = |t: &PoseIn, pointer: &str, errors: &mut Errors| {
            errors.take(parse_pose(t, pointer, unit)).and_then(|x: Se3| {
                if x.translation.norm() > MAX_TOOL_OFFSET {
                    errors.push(
                        join(pointer, "position"),
                        format!("a tool offset is at most {MAX_TOOL_OFFSET} m long"),
                    );
                    return None;
                }
                Some(x)
            })
        };
        let tool_in = match &self.tool {
            Some(t) if takes.tool => errors.take(t.read("/tool")),
            _ => None,
        };
        let (x_hand_tool, tools) = match (&self.tool, &tool_in) {
            (Some(_), _) if !takes.tool => {
                errors.push("/tool", "this endpoint takes no tool");
                (None, [None, None])
            }
            (_, Some(PoseOrPerArm::One(t))) => {
                let x = tool(t, "/tool", errors);
                (x, [x, x])
            }
            (_, Some(PoseOrPerArm::PerArm(_))) if !both => {
                errors.push("/tool", "a tool keyed by arm (\"left\", \"right\") goes with \"arm\": \"both\"");
                (None, [None, None])
            }
            (_, Some(PoseOrPerArm::PerArm(p))) => {
                let l = p.left.as_ref().and_then(|t| tool(t, "/tool/left", errors));
                let r = p.right.as_ref().and_then(|t| tool(t, "/tool/right", errors));
                (None, [l, r])
            }
            _ => (None, [None, None]),
        };
        let calibration = match &self.calibration {
            None => None,
            Some(_) if !takes.calibration => {
                errors.push("/calibration", "this endpoint takes no calibration");
                None
            }
            Some(_) if both => {
                errors.push(
                    "/calibration",
                    "a calibration is one arm's: it goes with \"arm\": \"left\" or \"right\"",
                );
                None
            }
            Some(p) => {
                if self.model.is_some() {
                    errors.push("/model", "a calibration carries its arm's whole geometry: leave out model");
                }
                errors.take(p.geometry("/calibration", arm))
            }
        };
        Common {
            calibration,
            arm,
            both,
            frame: self.frame.unwrap_or_default(),
            model: self.model.unwrap_or_default(),
            unit: self.angle_unit,
            check_limits: self.check_limits,
            x_hand_tool,
            tools,
        }
    }
}

/// Finds which common option of a request body failed to deserialise, with the pointer into it.
///
/// serde reads a flattened block after the rest and loses the path, so when a body fails at its
/// root the extractor asks here: each common option present is read alone, with its path.
pub fn locate_error(body: &Value) -> Option<FieldError> {
    let map = body.as_object()?;
    map.iter().find_map(|(key, v)| match key.as_str() {
        "arm" => check::<ArmSelection>(key, v),
        "frame" => check::<FrameName>(key, v),
        "model" => check::<ModelName>(key, v),
        "angle_unit" => check::<AngleUnit>(key, v),
        "check_limits" => check::<bool>(key, v),
        "tool" => check::<PoseOrPerArmIn>(key, v),
        "calibration" => check::<patch::ModelPatch>(key, v),
        _ => None,
    })
}

/// The error of reading `v`, the value of the root field `key`, as a `T`, with its pointer.
pub fn check<T: serde::de::DeserializeOwned>(key: &str, v: &Value) -> Option<FieldError> {
    serde_path_to_error::deserialize::<_, T>(v).err().map(|e| {
        let pointer = format!("{}{}", join("", key), from_path(e.path()));
        FieldError::new(pointer, serde_detail(&e.into_inner()))
    })
}

objects_only!(PosePerArm);
