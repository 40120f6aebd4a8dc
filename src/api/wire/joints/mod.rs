//! The one joint-vector input of every endpoint, its one validation and the one limit check.
//!
//! A joint vector arrives as
//! - an array of 7 numbers in chain order (s0, s1, e0, e1, w0, w1, w2),
//! - an object keyed by joint name, short (`"e1"`) or full (`"left_e1"`, matching the arm),
//! - a ROS `sensor_msgs/JointState`-shaped object `{"name": [full names, any order], "position":
//!   [...]}` (also `velocity`, `effort`, `header`); joints of the other arm, `head_pan` and other
//!   names of the robot outside this arm are ignored,
//! - for both arms (`"arm": "both"`): 14 numbers (left s0…w2, right s0…w2), `{"left": <joint
//!   vector>, "right": <joint vector>}`, or a JointState naming joints of both arms.
//!
//! [`JointInput`] keeps the common case, a plain array of seven numbers, as `[f64; 7]` (no
//! `serde_json::Value` per element, no allocation) and everything else as JSON, read strictly
//! (a key given twice is an error), which [`parse_joint_values`] validates with a JSON pointer
//! to every wrong element.
//!
//! | module | what lives there |
//! |---|---|
//! | `array`, `named`, `joint_state` | one arm's three forms, read by [`parse_joint_values`] |
//! | `both` | both arms' forms, the general path of [`JointInput::both_positions`] |
//! | `deserialize` | how a [`JointInput`] is read from a request body |
//! | `strict` | the one duplicate-key walker ([`NoDuplicateKeys`]) |
//! | `schema` | the OpenAPI schemas of the joint inputs |

mod array;
mod both;
mod deserialize;
mod joint_state;
mod named;
mod schema;
mod strict;

use std::borrow::Cow;

use serde_json::{Map, Number, Value};

use super::pointer::join;
use super::units::AngleUnit;
use crate::api::error::FieldError;
use crate::model::{Arm, JOINT_NAMES, JointVector, N_JOINTS, Robot, Side};

pub use super::words::fmt_num;
pub use named::joint_index;
pub use schema::{BothArms, JointVectorSchema, JointsOrBothArms};
pub use strict::NoDuplicateKeys;

/// Slack on joint limits \[rad\]: a value this far outside is still accepted.
pub const LIMIT_SLACK_RAD: f64 = 1e-9;

/// A joint vector from a request: seven numbers, or any other JSON value to be validated.
#[derive(Clone, Debug, PartialEq)]
pub enum JointInput {
    /// A plain array of seven numbers in chain order, in the request's angle unit.
    Array([f64; N_JOINTS]),
    /// Both arms as `{"left": [7 numbers], "right": [7 numbers]}` (keys in that order, either
    /// left out but not both), in the request's angle unit: a batch of both arms' configurations
    /// costs one allocation per item, no JSON. Boxed, so that a batch of one arm's arrays stays
    /// as compact as it was.
    Arms(Box<ArmArrays>),
    /// Anything else (an object keyed by joint name, a JointState, both arms, a wrong length or
    /// type), checked by [`parse_joint_values`].
    Json(Value),
}

/// Both arms' plain arrays of a [`JointInput::Arms`], in the request's angle unit.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmArrays {
    /// The left arm's seven numbers, if given.
    pub left: Option<[f64; N_JOINTS]>,
    /// The right arm's seven numbers, if given.
    pub right: Option<[f64; N_JOINTS]>,
}

/// Which field of a JointState-shaped object a vector is read from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Quantity {
    /// `position` (joint angles).
    #[default]
    Position,
    /// `velocity`.
    Velocity,
    /// `effort` (torques).
    Effort,
}

impl Quantity {
    fn field(self) -> &'static str {
        match self {
            Quantity::Position => "position",
            Quantity::Velocity => "velocity",
            Quantity::Effort => "effort",
        }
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

/// Both arms' joint vectors of an `"arm": "both"` request; an arm the request left out is `None`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BothJoints {
    /// The left arm's joints \[rad\].
    pub left: Option<JointVector>,
    /// The right arm's joints \[rad\].
    pub right: Option<JointVector>,
}

impl JointInput {
    /// The value as JSON (for validation with pointers and messages): the JSON given, or the
    /// array's numbers.
    pub fn to_value(&self) -> Cow<'_, Value> {
        match self {
            JointInput::Array(a) => Cow::Owned(numbers(a)),
            JointInput::Arms(a) => Cow::Owned(Value::Object(arms_map(&a.left, &a.right))),
            JointInput::Json(v) => Cow::Borrowed(v),
        }
    }

    /// The joint positions of one arm in radians, checked against `arm`'s limits unless
    /// `check_limits` is false; errors point below `pointer`.
    #[inline]
    pub fn positions(
        &self,
        pointer: impl FnOnce() -> String,
        arm: &Arm,
        unit: AngleUnit,
        check_limits: bool,
    ) -> Result<JointVector, Vec<FieldError>> {
        if let JointInput::Array(a) = self
            && let Some(q) = plain_positions(a, arm, unit, check_limits)
        {
            return Ok(q);
        }
        // The rare path: the general parser gives the messages and pointers.
        parse_joint_positions(&self.to_value(), &pointer(), arm, unit, check_limits)
    }

    /// Some or all joint values of one arm (`side`) of `quantity` at `pointer`, converted from
    /// `unit`: an object may name any subset (an array must still have 7).
    pub fn partial(
        &self,
        pointer: &str,
        side: Side,
        unit: AngleUnit,
        quantity: Quantity,
    ) -> Result<ParsedJoints, Vec<FieldError>> {
        parse_joint_values(&self.to_value(), pointer, side, unit, false, quantity)
    }

    /// A complete joint vector of another quantity (velocities, accelerations, torques) in SI
    /// units: angles are converted from `unit` when `angular`.
    pub fn vector(
        &self,
        pointer: &str,
        side: Side,
        unit: AngleUnit,
        quantity: Quantity,
    ) -> Result<JointVector, Vec<FieldError>> {
        if let JointInput::Array(a) = self {
            let q: JointVector = std::array::from_fn(|k| unit.to_rad(a[k]));
            if q.iter().all(|x| x.is_finite()) {
                return Ok(q);
            }
        }
        parse_joint_values(&self.to_value(), pointer, side, unit, true, quantity).map(|p| p.vector())
    }

    /// Both arms' joint positions \[rad\] of an `"arm": "both"` request (14 numbers, `{"left",
    /// "right"}` or a JointState naming both arms' joints), checked against each arm's limits
    /// unless `check_limits` is false. An arm left out of the object forms is `None`.
    /// The pointer is built only for the rare path (errors, or forms other than plain arrays).
    pub fn both_positions(
        &self,
        pointer: impl FnOnce() -> String,
        robot: &Robot,
        unit: AngleUnit,
        check_limits: bool,
    ) -> Result<BothJoints, Vec<FieldError>> {
        if let JointInput::Arms(a) = self {
            let arm = |side: Side, q: &Option<[f64; N_JOINTS]>| match q {
                None => Some(None),
                Some(a) => plain_positions(a, robot.arm(side), unit, check_limits).map(Some),
            };
            if let (Some(left), Some(right)) = (arm(Side::Left, &a.left), arm(Side::Right, &a.right)) {
                return Ok(BothJoints { left, right });
            }
        }
        // The rare path: the general parser gives the messages and pointers.
        both::both_positions(&self.to_value(), &pointer(), robot, unit, check_limits)
    }
}

fn number(x: f64) -> Value {
    Number::from_f64(x).map(Value::Number).unwrap_or(Value::Null)
}

fn numbers(a: &[f64]) -> Value {
    Value::Array(a.iter().map(|x| number(*x)).collect())
}

/// Both arms' arrays as the JSON object they came as.
fn arms_map(left: &Option<[f64; N_JOINTS]>, right: &Option<[f64; N_JOINTS]>) -> Map<String, Value> {
    let mut map = Map::new();
    for (key, q) in [("left", left), ("right", right)] {
        if let Some(q) = q {
            map.insert(key.to_string(), numbers(q));
        }
    }
    map
}

/// Seven numbers in `unit` as one arm's positions \[rad\], when all are finite and (with
/// `check_limits`) within `arm`'s limits; `None` sends the caller to the general parser.
#[inline]
fn plain_positions(
    a: &[f64; N_JOINTS],
    arm: &Arm,
    unit: AngleUnit,
    check_limits: bool,
) -> Option<JointVector> {
    let q: JointVector = std::array::from_fn(|k| unit.to_rad(a[k]));
    let finite = q.iter().all(|x| x.is_finite());
    (finite && (!check_limits || !(0..N_JOINTS).any(|k| outside_limits(arm, k, q[k])))).then_some(q)
}

fn describe(v: &Value) -> String {
    match v {
        Value::Array(a) => format!("an array of {}", a.len()),
        other => json_kind(other).to_string(),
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

fn finite_number(v: &Value, pointer: &str, what: &str) -> Result<f64, FieldError> {
    match v.as_f64() {
        Some(x) if x.is_finite() => Ok(x),
        Some(_) => Err(FieldError::new(pointer, format!("{what} must be a finite number"))),
        None => Err(FieldError::new(pointer, format!("{what} must be a number, found {}", json_kind(v)))),
    }
}

/// One arm's joint values read so far by [`parse_joint_values`], with each one's pointer and the
/// errors found.
struct Reader<'a> {
    /// Where the joint vector is.
    pointer: &'a str,
    /// The unit the values are converted from.
    unit: AngleUnit,
    /// The values \[rad\] (or rad/s…), `None` where not (yet) given.
    values: [Option<f64>; N_JOINTS],
    /// Pointer of each joint's value (for joints not given: where it would be).
    pointers: [String; N_JOINTS],
    errors: Vec<FieldError>,
}

impl<'a> Reader<'a> {
    fn new(pointer: &'a str, unit: AngleUnit) -> Self {
        let pointers = std::array::from_fn(|k| join(pointer, JOINT_NAMES[k]));
        Reader { pointer, unit, values: [None; N_JOINTS], pointers, errors: Vec::new() }
    }

    /// Joint `k`'s value `item`, found at `p` (named `what` in messages); a joint given twice
    /// is an error.
    fn put(&mut self, k: usize, item: &Value, p: String, what: &str) {
        if self.values[k].is_some() {
            self.errors.push(FieldError::new(&p, format!("joint {} is given twice", JOINT_NAMES[k])));
            return;
        }
        match finite_number(item, &p, what) {
            Ok(x) => self.values[k] = Some(self.unit.to_rad(x)),
            Err(e) => self.errors.push(e),
        }
        self.pointers[k] = p;
    }

    /// An error `missing(k, pointer)` for every joint `k` not given, unless one is already said
    /// at its pointer.
    fn missing(&mut self, missing: impl Fn(usize, &str) -> FieldError) {
        for k in 0..N_JOINTS {
            if self.values[k].is_none() && !self.errors.iter().any(|e| e.pointer == self.pointers[k]) {
                let e = missing(k, &self.pointers[k]);
                self.errors.push(e);
            }
        }
    }

    fn finish(self) -> Result<ParsedJoints, Vec<FieldError>> {
        if self.errors.is_empty() {
            Ok(ParsedJoints { values: self.values, pointers: self.pointers })
        } else {
            Err(self.errors)
        }
    }
}

/// Parses a joint vector (any form of the module docs for one arm) at `pointer`, converting
/// from `unit` to radians. With `require_all`, every joint must be given (an array must have 7
/// values); without, an object may name any subset (an array must still have 7).
pub fn parse_joint_values(
    v: &Value,
    pointer: &str,
    side: Side,
    unit: AngleUnit,
    require_all: bool,
    quantity: Quantity,
) -> Result<ParsedJoints, Vec<FieldError>> {
    let mut read = Reader::new(pointer, unit);
    match v {
        Value::Array(items) => array::read(items, &mut read)?,
        Value::Object(map) if joint_state::is_joint_state(map) => {
            joint_state::read(map, side, quantity, &mut read)?;
            if require_all {
                read.missing(|k, _| {
                    let detail = format!("joint {}_{} is missing", side.as_str(), JOINT_NAMES[k]);
                    FieldError::new(join(pointer, "name"), detail)
                });
            }
            return read.finish();
        }
        Value::Object(map) => named::read(map, side, require_all, &mut read)?,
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
    if require_all {
        read.missing(|k, p| FieldError::new(p, format!("joint {} is missing", JOINT_NAMES[k])));
    }
    read.finish()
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
    let parsed = parse_joint_values(v, pointer, arm.side, unit, true, Quantity::Position)?;
    if check_limits {
        let errors = limit_errors(arm, &parsed.values, &parsed.pointers, unit);
        if !errors.is_empty() {
            return Err(errors);
        }
    }
    Ok(parsed.vector())
}

/// The one limit check: whether `q` \[rad\] lies outside joint `k`'s limits by more than
/// [`LIMIT_SLACK_RAD`].
#[inline]
pub fn outside_limits(arm: &Arm, k: usize, q: f64) -> bool {
    q < arm.limits[k].lower - LIMIT_SLACK_RAD || q > arm.limits[k].upper + LIMIT_SLACK_RAD
}

/// An error for every given joint position outside its limits (by more
/// than [`LIMIT_SLACK_RAD`]), at that value's pointer.
pub fn limit_errors(
    arm: &Arm,
    values: &[Option<f64>; N_JOINTS],
    pointers: &[String; N_JOINTS],
    unit: AngleUnit,
) -> Vec<FieldError> {
    // Radians that are out of the limits but would all be inside them as degrees, with one at
    // least beyond a turn: degrees without "angle_unit": "deg".
    let looks_like_degrees = unit == AngleUnit::Rad
        && values.iter().flatten().any(|q| q.abs() > std::f64::consts::TAU)
        && (0..N_JOINTS).all(|k| values[k].is_none_or(|q| !outside_limits(arm, k, q.to_radians())));
    let advice = if looks_like_degrees {
        "these values look like degrees: add \"angle_unit\": \"deg\" (angles are radians unless the request says so)"
    } else {
        "set \"check_limits\": false to allow it"
    };
    let mut errors = Vec::new();
    for k in 0..N_JOINTS {
        let Some(q) = values[k] else { continue };
        let l = arm.limits[k];
        if outside_limits(arm, k, q) {
            let u = unit.as_str();
            errors.push(FieldError::new(
                &pointers[k],
                format!(
                    "{} = {} {u} is outside the joint limits [{}, {}] {u} of {} ({advice})",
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

/// A joint vector in a response: keyed by short name, in chain order.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize, utoipa::ToSchema)]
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
}

#[cfg(test)]
mod tests;
