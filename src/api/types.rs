//! Request and response types shared by every endpoint, and their validation into domain values.
//!
//! Request structs keep joint vectors as raw JSON so that each problem can be reported with a
//! pointer to the very element (`/joints/e1`, `/configurations/3/2`); the `parse_*` functions turn
//! them into validated SI values for the math core.

use serde::{Deserialize, Serialize};
use serde_json::Value;
use utoipa::ToSchema;

use super::error::{ApiError, Errors, FieldError};
use crate::math::{self, Mat3, Se3, Vec3};
use crate::model::{Arm, Frame, JOINT_NAMES, JointVector, KinematicModel, N_JOINTS, Side};

/// `true`: the serde default of options that are on unless switched off (`check_limits` …).
pub fn yes() -> bool {
    true
}

/// Slack on joint limits \[rad\]: a value this far outside is still accepted.
pub const LIMIT_SLACK_RAD: f64 = 1e-9;

/// Which arm.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum ArmName {
    /// The left arm (default).
    #[default]
    Left,
    /// The right arm.
    Right,
}

impl From<ArmName> for Side {
    fn from(a: ArmName) -> Side {
        match a {
            ArmName::Left => Side::Left,
            ArmName::Right => Side::Right,
        }
    }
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

/// The unit of every angle in a request and its response.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum AngleUnit {
    /// Radians (default).
    #[default]
    Rad,
    /// Degrees (joint positions, deg/s, deg/s², rpy, angular tolerances, angular twists).
    Deg,
}

impl AngleUnit {
    /// Converts an angle (or angular rate) of this unit to radians.
    #[inline]
    pub fn to_rad(self, v: f64) -> f64 {
        match self {
            AngleUnit::Rad => v,
            AngleUnit::Deg => v.to_radians(),
        }
    }

    /// Converts radians (or a rate in rad/s…) to this unit.
    #[inline]
    pub fn from_rad(self, v: f64) -> f64 {
        match self {
            AngleUnit::Rad => v,
            AngleUnit::Deg => v.to_degrees(),
        }
    }

    /// Radians per one of this unit.
    pub fn rad_per_unit(self) -> f64 {
        self.to_rad(1.0)
    }

    /// `"rad"` or `"deg"`.
    pub fn as_str(self) -> &'static str {
        match self {
            AngleUnit::Rad => "rad",
            AngleUnit::Deg => "deg",
        }
    }
}

/// Units used in a response.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct Units {
    /// Always `"m"`.
    #[schema(example = "m")]
    pub length: String,
    /// `"rad"` or `"deg"`, as the request asked.
    pub angle: AngleUnit,
}

impl Units {
    /// Metres and the request's angle unit.
    pub fn new(angle: AngleUnit) -> Self {
        Self { length: "m".to_string(), angle }
    }
}

/// The OpenAPI schema of a joint vector: 7 numbers in the order s0, s1, e0, e1, w0, w1, w2, or
/// an object keyed by joint name, short (`"e1"`) or full (`"left_e1"`, matching `arm`).
pub struct JointVectorSchema;

impl utoipa::PartialSchema for JointVectorSchema {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        use utoipa::openapi::schema::{ArrayBuilder, ObjectBuilder, OneOfBuilder, Type};
        let number = || ObjectBuilder::new().schema_type(Type::Number);
        OneOfBuilder::new()
            .item(
                ArrayBuilder::new()
                    .items(number())
                    .min_items(Some(N_JOINTS))
                    .max_items(Some(N_JOINTS))
                    .description(Some("Seven values in chain order s0, s1, e0, e1, w0, w1, w2")),
            )
            .item(
                ObjectBuilder::new()
                    .schema_type(Type::Object)
                    .additional_properties(Some(number()))
                    .description(Some("Values keyed by short (e1) or full (left_e1) joint name")),
            )
            .description(Some("A joint vector (rad, or deg with angle_unit deg)"))
            .examples([serde_json::json!({"s0": 0.0, "s1": -0.55, "e0": 0.0, "e1": 0.75, "w0": 0.0, "w1": 1.26, "w2": 0.0})])
            .into()
    }
}

impl utoipa::ToSchema for JointVectorSchema {}

/// A joint vector in a response: keyed by short name, in chain order.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct JointsOut {
    /// S0, shoulder twist.
    pub s0: f64,
    /// S1, shoulder bend.
    pub s1: f64,
    /// E0, elbow twist.
    pub e0: f64,
    /// E1, elbow bend.
    pub e1: f64,
    /// W0, wrist twist.
    pub w0: f64,
    /// W1, wrist bend.
    pub w1: f64,
    /// W2, wrist roll.
    pub w2: f64,
}

impl JointsOut {
    /// From values already in the response's unit.
    pub fn from_array(v: &JointVector) -> Self {
        Self { s0: v[0], s1: v[1], e0: v[2], e1: v[3], w0: v[4], w1: v[5], w2: v[6] }
    }

    /// From radians (or rad/s, rad/s²), converted to `unit`.
    pub fn from_rad(v: &JointVector, unit: AngleUnit) -> Self {
        Self::from_array(&std::array::from_fn(|k| unit.from_rad(v[k])))
    }

    /// The values in chain order.
    pub fn to_array(&self) -> JointVector {
        [self.s0, self.s1, self.e0, self.e1, self.w0, self.w1, self.w2]
    }
}

/// A position \[m\].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Position {
    /// x \[m\].
    pub x: f64,
    /// y \[m\].
    pub y: f64,
    /// z \[m\].
    pub z: f64,
}

impl Position {
    /// From a vector \[m\].
    pub fn from_vec(v: &Vec3) -> Self {
        Self { x: v.x, y: v.y, z: v.z }
    }

    /// As a vector \[m\].
    pub fn to_vec(&self) -> Vec3 {
        Vec3::new(self.x, self.y, self.z)
    }
}

/// A unit quaternion, scalar last.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Quaternion {
    /// x (i) component.
    pub x: f64,
    /// y (j) component.
    pub y: f64,
    /// z (k) component.
    pub z: f64,
    /// w, the scalar part.
    pub w: f64,
}

/// Fixed-axis XYZ angles (roll about x, then pitch about y, then yaw about z), as ROS tf uses.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Rpy {
    /// Roll about x (rad, or deg with `angle_unit: "deg"`).
    pub roll: f64,
    /// Pitch about y.
    pub pitch: f64,
    /// Yaw about z.
    pub yaw: f64,
}

/// A pose given as input: `position` and exactly one of `orientation`, `rotation`, `rpy`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct PoseIn {
    /// Position \[m\].
    pub position: Position,
    /// Unit quaternion (within 1e-3 of unit length; it is normalised).
    #[serde(default)]
    pub orientation: Option<Quaternion>,
    /// Rotation matrix, row-major.
    #[serde(default)]
    pub rotation: Option<[[f64; 3]; 3]>,
    /// Fixed-axis XYZ angles.
    #[serde(default)]
    pub rpy: Option<Rpy>,
}

/// A pose in a response, in every common form.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct PoseOut {
    /// Position \[m\].
    pub position: Position,
    /// Unit quaternion, scalar last, `w >= 0`.
    pub orientation: Quaternion,
    /// Rotation matrix, row-major.
    pub rotation: [[f64; 3]; 3],
    /// Fixed-axis XYZ angles in the request's angle unit.
    pub rpy: Rpy,
}

impl PoseOut {
    /// The pose `x` with rpy in `unit`.
    pub fn from_se3(x: &Se3, unit: AngleUnit) -> Self {
        let q = x.quaternion_xyzw();
        let r = &x.rotation;
        let [roll, pitch, yaw] = math::rpy_from_rotation(r);
        PoseOut {
            position: Position::from_vec(&x.translation),
            orientation: Quaternion { x: q[0], y: q[1], z: q[2], w: q[3] },
            rotation: std::array::from_fn(|i| std::array::from_fn(|j| r[(i, j)])),
            rpy: Rpy { roll: unit.from_rad(roll), pitch: unit.from_rad(pitch), yaw: unit.from_rad(yaw) },
        }
    }
}

/// Joins a JSON Pointer and a key.
pub fn join_pointer(base: &str, key: impl std::fmt::Display) -> String {
    let key = key.to_string().replace('~', "~0").replace('/', "~1");
    format!("{base}/{key}")
}

fn finite_number(v: &Value, pointer: &str, what: &str) -> Result<f64, FieldError> {
    match v.as_f64() {
        Some(x) if x.is_finite() => Ok(x),
        Some(_) => Err(FieldError::new(pointer, format!("{what} must be a finite number"))),
        None => Err(FieldError::new(pointer, format!("{what} must be a number, found {}", json_kind(v)))),
    }
}

/// The JSON type of a value, for messages.
pub fn json_kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

/// A joint vector parsed from a request, with a pointer to where each value came from.
#[derive(Clone, Debug, PartialEq)]
pub struct ParsedJoints {
    /// The values, converted to radians (or rad/s…), `None` where the request left a joint out.
    pub values: [Option<f64>; N_JOINTS],
    /// Pointer of each joint's value (for joints left out: where it would be).
    pub pointers: [String; N_JOINTS],
}

impl ParsedJoints {
    /// The complete vector (only call after parsing with `require_all`).
    pub fn vector(&self) -> JointVector {
        std::array::from_fn(|k| self.values[k].unwrap_or(0.0))
    }
}

/// Index of a joint from its short or full name for `side`; `Err` explains a mismatch.
pub fn joint_index(name: &str, side: Side) -> Result<usize, String> {
    let short = match name.split_once('_') {
        Some((prefix, rest)) if prefix == "left" || prefix == "right" => {
            if prefix != side.as_str() {
                return Err(format!(
                    "joint '{name}' belongs to the {prefix} arm, but the request is for the {} arm",
                    side.as_str()
                ));
            }
            rest
        }
        _ => name,
    };
    JOINT_NAMES.iter().position(|n| *n == short).ok_or_else(|| {
        format!("unknown joint '{name}'; joints are s0, s1, e0, e1, w0, w1, w2 (or {}_s0 …)", side.as_str())
    })
}

/// Parses a joint vector (array of 7 or object keyed by name) at `pointer`, converting from
/// `unit` to radians. With `require_all`, every joint must be given (an array must have 7
/// values); without, an object may name any subset (an array must still have 7).
pub fn parse_joint_values(
    v: &Value,
    pointer: &str,
    side: Side,
    unit: AngleUnit,
    require_all: bool,
) -> Result<ParsedJoints, Vec<FieldError>> {
    let mut values = [None; N_JOINTS];
    let mut errors = Vec::new();
    let pointers: [String; N_JOINTS];
    match v {
        Value::Array(items) => {
            pointers = std::array::from_fn(|k| join_pointer(pointer, k));
            if items.len() != N_JOINTS {
                return Err(vec![FieldError::new(
                    pointer,
                    format!(
                        "a joint vector has 7 values (s0, s1, e0, e1, w0, w1, w2), found {}",
                        items.len()
                    ),
                )]);
            }
            for (k, item) in items.iter().enumerate() {
                match finite_number(item, &pointers[k], JOINT_NAMES[k]) {
                    Ok(x) => values[k] = Some(unit.to_rad(x)),
                    Err(e) => errors.push(e),
                }
            }
        }
        Value::Object(map) => {
            let mut ptrs: [String; N_JOINTS] = std::array::from_fn(|k| join_pointer(pointer, JOINT_NAMES[k]));
            for (key, item) in map {
                let p = join_pointer(pointer, key);
                match joint_index(key, side) {
                    Ok(k) => {
                        if values[k].is_some() {
                            errors.push(FieldError::new(
                                &p,
                                format!("joint {} is given twice", JOINT_NAMES[k]),
                            ));
                            continue;
                        }
                        match finite_number(item, &p, key) {
                            Ok(x) => values[k] = Some(unit.to_rad(x)),
                            Err(e) => errors.push(e),
                        }
                        ptrs[k] = p;
                    }
                    Err(msg) => errors.push(FieldError::new(&p, msg)),
                }
            }
            if require_all {
                for k in 0..N_JOINTS {
                    if values[k].is_none() && !errors.iter().any(|e| e.pointer == ptrs[k]) {
                        errors
                            .push(FieldError::new(&ptrs[k], format!("joint {} is missing", JOINT_NAMES[k])));
                    }
                }
            }
            pointers = ptrs;
        }
        other => {
            return Err(vec![FieldError::new(
                pointer,
                format!(
                    "a joint vector is an array of 7 numbers or an object keyed by joint name, found {}",
                    json_kind(other)
                ),
            )]);
        }
    }
    if errors.is_empty() { Ok(ParsedJoints { values, pointers }) } else { Err(errors) }
}

/// Parses a complete joint vector of positions and checks it against the arm's limits (unless
/// `check_limits` is false). Values are returned in radians.
pub fn parse_joint_positions(
    v: &Value,
    pointer: &str,
    arm: &Arm,
    unit: AngleUnit,
    check_limits: bool,
) -> Result<JointVector, Vec<FieldError>> {
    let parsed = parse_joint_values(v, pointer, arm.side, unit, true)?;
    let q = parsed.vector();
    if check_limits {
        let errors = limit_errors(arm, &parsed.values, &parsed.pointers, unit);
        if !errors.is_empty() {
            return Err(errors);
        }
    }
    Ok(q)
}

/// Errors for every given joint position outside its limits (by more than [`LIMIT_SLACK_RAD`]).
pub fn limit_errors(
    arm: &Arm,
    values: &[Option<f64>; N_JOINTS],
    pointers: &[String; N_JOINTS],
    unit: AngleUnit,
) -> Vec<FieldError> {
    let mut errors = Vec::new();
    for k in 0..N_JOINTS {
        let Some(q) = values[k] else { continue };
        let l = arm.limits[k];
        if q < l.lower - LIMIT_SLACK_RAD || q > l.upper + LIMIT_SLACK_RAD {
            let u = unit.as_str();
            errors.push(FieldError::new(
                &pointers[k],
                format!(
                    "{} = {} {u} is outside the joint limits [{}, {}] {u} of {} (set \"check_limits\": false to allow it)",
                    JOINT_NAMES[k],
                    fmt_num(unit.from_rad(q)),
                    fmt_num(unit.from_rad(l.lower)),
                    fmt_num(unit.from_rad(l.upper)),
                    arm.joint_names[k]
                ),
            ));
        }
    }
    errors
}

fn fmt_num(x: f64) -> String {
    let s = format!("{x:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_string()
}

/// Parses a pose input at `pointer` (rpy in `unit`) into a transform, checking that exactly one
/// orientation form is given, that a quaternion is within 1e-3 of unit length (it is then
/// normalised) and that a rotation matrix is orthonormal with determinant +1 (within 1e-6).
pub fn parse_pose(p: &PoseIn, pointer: &str, unit: AngleUnit) -> Result<Se3, Vec<FieldError>> {
    let mut errors = Vec::new();
    let t = p.position.to_vec();
    if !t.iter().all(|v| v.is_finite()) {
        errors.push(FieldError::new(join_pointer(pointer, "position"), "position must be finite"));
    }
    let given =
        [p.orientation.is_some(), p.rotation.is_some(), p.rpy.is_some()].iter().filter(|b| **b).count();
    if given != 1 {
        errors.push(FieldError::new(
            pointer,
            format!("a pose needs exactly one of orientation, rotation, rpy; found {given}"),
        ));
        return Err(errors);
    }
    let rotation = if let Some(q) = &p.orientation {
        let n = (q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w).sqrt();
        if !n.is_finite() || (n - 1.0).abs() > 1e-3 {
            errors.push(FieldError::new(
                join_pointer(pointer, "orientation"),
                format!("the quaternion has length {}; it must be within 1e-3 of 1", fmt_num(n)),
            ));
            None
        } else {
            Some(math::rotation_from_quaternion_xyzw([q.x / n, q.y / n, q.z / n, q.w / n]))
        }
    } else if let Some(r) = &p.rotation {
        let m = Mat3::from_fn(|i, j| r[i][j]);
        let orth = (m * m.transpose() - Mat3::identity()).abs().max();
        if !m.iter().all(|v| v.is_finite()) || orth > 1e-6 || (m.determinant() - 1.0).abs() > 1e-6 {
            errors.push(FieldError::new(
                join_pointer(pointer, "rotation"),
                "the rotation must be orthonormal with determinant +1 (within 1e-6)",
            ));
            None
        } else {
            // Project onto SO(3) so downstream math sees an exact rotation.
            let svd = m.svd(true, true);
            match (svd.u, svd.v_t) {
                (Some(u), Some(vt)) => Some(u * vt),
                _ => Some(m),
            }
        }
    } else if let Some(rpy) = &p.rpy {
        let a = [rpy.roll, rpy.pitch, rpy.yaw];
        if !a.iter().all(|v| v.is_finite()) {
            errors.push(FieldError::new(join_pointer(pointer, "rpy"), "rpy angles must be finite"));
            None
        } else {
            Some(math::rotation_from_rpy(unit.to_rad(a[0]), unit.to_rad(a[1]), unit.to_rad(a[2])))
        }
    } else {
        None
    };
    match rotation {
        Some(r) if errors.is_empty() => Ok(Se3::new(r, t)),
        _ => Err(errors),
    }
}

/// The longest tool offset accepted where a bound is wanted \[m\]: keeps every product of the
/// Jacobian analysis far from overflow.
pub const MAX_TOOL_OFFSET: f64 = 1e3;

/// Parses the optional tool pose at `/tool` (the tool centre point in the hand frame, rpy in
/// `unit`); its errors go to `errors`.
pub fn parse_tool(tool: Option<&PoseIn>, unit: AngleUnit, errors: &mut Errors) -> Option<Se3> {
    tool.and_then(|t| errors.take(parse_pose(t, "/tool", unit)))
}

/// [`parse_tool`], with the tool offset bounded by [`MAX_TOOL_OFFSET`].
pub fn parse_bounded_tool(tool: Option<&PoseIn>, unit: AngleUnit, errors: &mut Errors) -> Option<Se3> {
    let x_hand_tool = parse_tool(tool, unit, errors)?;
    if x_hand_tool.translation.norm() > MAX_TOOL_OFFSET {
        errors.push("/tool/position", format!("a tool offset is at most {MAX_TOOL_OFFSET} m long"));
        return None;
    }
    Some(x_hand_tool)
}

/// Parses the optional joint-space `seed` at `/seed` \[rad\] (checked against the limits with
/// `check_limits`); without one, the middle of every joint range.
pub fn parse_seed(
    seed: Option<&Value>,
    arm: &Arm,
    unit: AngleUnit,
    check_limits: bool,
    errors: &mut Errors,
) -> Option<JointVector> {
    match seed {
        Some(v) => errors.take(parse_joint_positions(v, "/seed", arm, unit, check_limits)),
        None => Some(arm.mid_range()),
    }
}

/// An optional number checked against `[lo, hi]`: `default` when it is left out, and also when
/// it is out of range (then an error at `pointer` is recorded).
pub fn bounded_or_default(
    v: Option<f64>,
    default: f64,
    (lo, hi): (f64, f64),
    pointer: &str,
    errors: &mut Errors,
) -> f64 {
    match v {
        None => default,
        Some(x) if (lo..=hi).contains(&x) => x,
        Some(x) => {
            errors.push(pointer, format!("must lie in [{lo:e}, {hi:e}], found {x}"));
            default
        }
    }
}

/// One problem of a request with the pointer to it (`/joints` or `/configurations/3`).
pub type PointedItem<'a, T> = (String, &'a T);

/// Decides between the single problem and the batch of a request: exactly one of the single
/// problem (`single_given`, named `single_name`) and the batch (of `batch_len` items, named
/// `batch_name`) must be given, and the batch size must pass [`check_batch_len`]. `Ok(true)` for
/// a batch.
pub fn batch_given(
    single_given: bool,
    batch_len: Option<usize>,
    single_name: &str,
    batch_name: &str,
    max_batch: usize,
) -> Result<bool, ApiError> {
    match (single_given, batch_len) {
        (true, Some(_)) => Err(ApiError::invalid_field(
            "",
            format!("give either \"{single_name}\" (one problem) or \"{batch_name}\" (a batch), not both"),
        )),
        (false, None) => Err(ApiError::invalid_field(
            "",
            format!("the request needs \"{single_name}\" (one problem) or \"{batch_name}\" (a batch)"),
        )),
        (true, None) => Ok(false),
        (false, Some(n)) => check_batch_len(n, batch_name, max_batch).map(|()| true),
    }
}

/// Checks that the batch `batch_name` of `len` items has between 1 and `max_batch` of them.
pub fn check_batch_len(len: usize, batch_name: &str, max_batch: usize) -> Result<(), ApiError> {
    if len == 0 {
        return Err(ApiError::invalid_field(format!("/{batch_name}"), "a batch needs at least one item"));
    }
    if len > max_batch {
        return Err(ApiError::invalid_field(
            format!("/{batch_name}"),
            format!("a batch holds at most {max_batch} items (the server's cap), found {len}"),
        ));
    }
    Ok(())
}

/// Picks the single problem or the batch of a request: exactly one of `single` (named
/// `single_name`) and `batch` (named `batch_name`) must be given, and a batch must have between
/// 1 and `max_batch` items.
pub fn single_or_batch<'a, T>(
    single: Option<&'a T>,
    batch: Option<&'a Vec<T>>,
    single_name: &str,
    batch_name: &str,
    max_batch: usize,
) -> Result<(bool, Vec<PointedItem<'a, T>>), ApiError> {
    if batch_given(single.is_some(), batch.map(Vec::len), single_name, batch_name, max_batch)? {
        let items = batch.into_iter().flatten().enumerate();
        Ok((true, items.map(|(i, v)| (format!("/{batch_name}/{i}"), v)).collect()))
    } else {
        Ok((false, single.into_iter().map(|v| (format!("/{single_name}"), v)).collect()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Robot;
    use serde_json::json;

    #[test]
    fn joint_vectors_in_both_forms() {
        let robot = Robot::embedded();
        let a = parse_joint_positions(
            &json!([0, 0, 0, 1, 0, 0, 0]),
            "/joints",
            &robot.left,
            AngleUnit::Rad,
            true,
        )
        .unwrap();
        let b = parse_joint_positions(
            &json!({"left_s0": 0, "s1": 0, "e0": 0, "e1": 1, "w0": 0, "w1": 0, "w2": 0}),
            "/joints",
            &robot.left,
            AngleUnit::Rad,
            true,
        )
        .unwrap();
        assert_eq!(a, b);
    }

    #[test]
    fn joint_vector_errors_point_at_the_element() {
        let robot = Robot::embedded();
        let e = parse_joint_positions(
            &json!({"right_s0": 0, "s1": "x"}),
            "/joints",
            &robot.left,
            AngleUnit::Rad,
            true,
        )
        .unwrap_err();
        let pointers: Vec<_> = e.iter().map(|e| e.pointer.as_str()).collect();
        assert!(pointers.contains(&"/joints/right_s0"));
        assert!(pointers.contains(&"/joints/s1"));
        assert!(pointers.contains(&"/joints/w2"));
        let e =
            parse_joint_positions(&json!([0, 0, 0, 3.0, 0, 0, 0]), "/c/1", &robot.left, AngleUnit::Rad, true)
                .unwrap_err();
        assert_eq!(e[0].pointer, "/c/1/3");
        assert!(e[0].detail.contains("left_e1"));
        let e = parse_joint_positions(&json!([0, 0, 0]), "/joints", &robot.left, AngleUnit::Rad, true)
            .unwrap_err();
        assert_eq!(e[0].pointer, "/joints");
    }

    #[test]
    fn degrees_are_converted() {
        let robot = Robot::embedded();
        let q = parse_joint_positions(
            &json!([0, 0, 0, 90, 0, 0, 0]),
            "/joints",
            &robot.left,
            AngleUnit::Deg,
            true,
        )
        .unwrap();
        assert!((q[3] - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    }

    #[test]
    fn pose_inputs() {
        let pos = Position { x: 0.1, y: 0.2, z: 0.3 };
        let bad = PoseIn {
            position: pos,
            orientation: Some(Quaternion { x: 0.0, y: 0.0, z: 0.0, w: 0.0 }),
            rotation: None,
            rpy: None,
        };
        assert!(parse_pose(&bad, "/target", AngleUnit::Rad).is_err());
        let two = PoseIn { rpy: Some(Rpy { roll: 0.0, pitch: 0.0, yaw: 0.0 }), ..bad.clone() };
        assert!(parse_pose(&two, "/target", AngleUnit::Rad).is_err());
        let ok = PoseIn {
            position: pos,
            orientation: Some(Quaternion { x: 0.0, y: 0.0, z: 0.7072, w: 0.7072 }),
            rotation: None,
            rpy: None,
        };
        let x = parse_pose(&ok, "/target", AngleUnit::Rad).unwrap();
        assert!((x.rotation.determinant() - 1.0).abs() < 1e-12);
        let rpy = PoseIn {
            position: pos,
            orientation: None,
            rotation: None,
            rpy: Some(Rpy { roll: 0.0, pitch: 0.0, yaw: 90.0 }),
        };
        let y = parse_pose(&rpy, "/target", AngleUnit::Deg).unwrap();
        assert!((x.rotation - y.rotation).abs().max() < 1e-12);
    }
}
