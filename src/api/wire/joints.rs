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

use std::borrow::Cow;
use std::fmt;

use serde::de::{self, Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};
use serde_json::{Map, Number, Value};

use super::pointer::join;
use super::units::AngleUnit;
use crate::api::error::FieldError;
use crate::model::{Arm, JOINT_NAMES, JointVector, N_JOINTS, Robot, Side};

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
        let pointer = &*pointer();
        let value = self.to_value();
        let mut out = BothJoints::default();
        let mut errors = Vec::new();
        let one = |side: Side, v: &Value, p: &str, errors: &mut Vec<FieldError>| {
            parse_joint_positions(v, p, robot.arm(side), unit, check_limits)
                .map_err(|e| errors.extend(e))
                .ok()
        };
        match &*value {
            Value::Array(items) if items.len() == 2 * N_JOINTS => {
                let left = Value::Array(items[..N_JOINTS].to_vec());
                let right = Value::Array(items[N_JOINTS..].to_vec());
                // Pointers of the right arm's values are 7…13: parse then shift them.
                out.left = one(Side::Left, &left, pointer, &mut errors);
                let mut right_errors = Vec::new();
                out.right = one(Side::Right, &right, pointer, &mut right_errors);
                errors.extend(right_errors.into_iter().map(|mut e| {
                    if let Some(k) = e.pointer.strip_prefix(&format!("{pointer}/")).and_then(|k| k.parse::<usize>().ok()) {
                        e.pointer = join(pointer, k + N_JOINTS);
                    }
                    e
                }));
            }
            Value::Object(map) if map.contains_key("name") => {
                out.left = one(Side::Left, &value, pointer, &mut errors);
                out.right = one(Side::Right, &value, pointer, &mut errors);
            }
            Value::Object(map) if map.contains_key("left") || map.contains_key("right") => {
                for k in map.keys().filter(|k| *k != "left" && *k != "right") {
                    errors.push(FieldError::new(
                        join(pointer, k.as_str()),
                        format!("both arms' joints are keyed by arm (\"left\", \"right\"), not \"{k}\""),
                    ));
                }
                if let Some(v) = map.get("left") {
                    out.left = one(Side::Left, v, &join(pointer, "left"), &mut errors);
                }
                if let Some(v) = map.get("right") {
                    out.right = one(Side::Right, v, &join(pointer, "right"), &mut errors);
                }
            }
            other => errors.push(FieldError::new(
                pointer,
                format!(
                    "both arms' joints are 14 numbers (left s0…w2, right s0…w2), {{\"left\": …, \"right\": …}} \
                     or a JointState, found {}",
                    describe(other)
                ),
            )),
        }
        if errors.is_empty() { Ok(out) } else { Err(errors) }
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

/// Whether an object is JointState-shaped: it names `name` and none of the joints.
fn is_joint_state(map: &Map<String, Value>) -> bool {
    map.contains_key("name")
        && map.keys().all(|k| matches!(k.as_str(), "name" | "position" | "velocity" | "effort" | "header"))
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
    let mut values = [None; N_JOINTS];
    let mut errors = Vec::new();
    let mut pointers: [String; N_JOINTS] = std::array::from_fn(|k| join(pointer, JOINT_NAMES[k]));
    let mut put = |k: usize, item: &Value, p: String, what: &str, errors: &mut Vec<FieldError>| {
        if values[k].is_some() {
            errors.push(FieldError::new(&p, format!("joint {} is given twice", JOINT_NAMES[k])));
            return;
        }
        match finite_number(item, &p, what) {
            Ok(x) => values[k] = Some(unit.to_rad(x)),
            Err(e) => errors.push(e),
        }
        pointers[k] = p;
    };
    match v {
        Value::Array(items) => {
            if items.len() != N_JOINTS {
                let both = if items.len() == 2 * N_JOINTS {
                    "; 14 values are both arms' joints, which only \"arm\": \"both\" takes"
                } else {
                    ""
                };
                return Err(vec![FieldError::new(
                    pointer,
                    format!(
                        "a joint vector has 7 values (s0, s1, e0, e1, w0, w1, w2), found {}{both}",
                        items.len()
                    ),
                )]);
            }
            for (k, item) in items.iter().enumerate() {
                put(k, item, join(pointer, k), JOINT_NAMES[k], &mut errors);
            }
        }
        Value::Object(map) if is_joint_state(map) => {
            let field = quantity.field();
            let names = match map.get("name") {
                Some(Value::Array(n)) => n,
                _ => {
                    return Err(vec![FieldError::new(
                        join(pointer, "name"),
                        "a JointState's name is an array of full joint names",
                    )]);
                }
            };
            // The other quantities are not read here but must still be what the schema says.
            for other in ["position", "velocity", "effort"].into_iter().filter(|f| *f != field) {
                match map.get(other) {
                    None => {}
                    Some(Value::Array(items)) => {
                        if let Some(i) = items.iter().position(|x| !x.is_number()) {
                            errors.push(FieldError::new(join(&join(pointer, other), i), "must be a number"));
                        }
                    }
                    Some(_) => {
                        errors.push(FieldError::new(join(pointer, other), "must be an array of numbers"))
                    }
                }
            }
            let Some(Value::Array(data)) = map.get(field) else {
                return Err(vec![FieldError::new(
                    join(pointer, field),
                    format!("a JointState needs \"{field}\", an array as long as \"name\""),
                )]);
            };
            if data.len() != names.len() {
                return Err(vec![FieldError::new(
                    join(pointer, field),
                    format!("\"{field}\" has {} values but \"name\" has {}", data.len(), names.len()),
                )]);
            }
            for (i, (name, item)) in names.iter().zip(data).enumerate() {
                let Some(name) = name.as_str() else {
                    errors.push(FieldError::new(join(&join(pointer, "name"), i), "a joint name is a string"));
                    continue;
                };
                let Some(short) = name.strip_prefix(side.as_str()).and_then(|r| r.strip_prefix('_')) else {
                    continue; // the other arm's joints, head_pan, grippers: not this vector's
                };
                match JOINT_NAMES.iter().position(|n| *n == short) {
                    Some(k) => put(k, item, join(&join(pointer, field), i), name, &mut errors),
                    None => errors.push(FieldError::new(
                        join(&join(pointer, "name"), i),
                        format!(
                            "unknown joint '{name}'; the {0} arm's joints are {0}_s0 … {0}_w2",
                            side.as_str()
                        ),
                    )),
                }
            }
            if require_all {
                for k in 0..N_JOINTS {
                    if values[k].is_none() && !errors.iter().any(|e| e.pointer == pointers[k]) {
                        errors.push(FieldError::new(
                            join(pointer, "name"),
                            format!("joint {}_{} is missing", side.as_str(), JOINT_NAMES[k]),
                        ));
                    }
                }
            }
            if errors.is_empty() {
                return Ok(ParsedJoints { values, pointers });
            }
            return Err(errors);
        }
        Value::Object(map) => {
            if map.contains_key("left") || map.contains_key("right") {
                errors.push(FieldError::new(
                    pointer,
                    "joints keyed by arm (\"left\", \"right\") are only taken with \"arm\": \"both\"",
                ));
                return Err(errors);
            }
            // The other arm's full names: one error for them all, and no joint said missing
            // that was given under the other arm's name.
            let other_side = match side {
                Side::Left => Side::Right,
                Side::Right => Side::Left,
            };
            let of_other_arm = |key: &str| {
                key.strip_prefix(other_side.as_str())
                    .and_then(|r| r.strip_prefix('_'))
                    .and_then(|short| JOINT_NAMES.iter().position(|n| *n == short))
            };
            let given_as_other: Vec<usize> = map.keys().filter_map(|k| of_other_arm(k)).collect();
            if !given_as_other.is_empty() && given_as_other.len() == map.len() {
                let (o, s) = (other_side.as_str(), side.as_str());
                errors.push(FieldError::new(
                    pointer,
                    format!(
                        "these are the {o} arm's joints ({o}_s0 …), but the request is for the {s} arm: \
                         set \"arm\": \"{o}\", or name the joints s0 … w2 (or {s}_s0 …)"
                    ),
                ));
                return Err(errors);
            }
            for (key, item) in map {
                let p = join(pointer, key);
                match joint_index(key, side) {
                    Ok(k) => put(k, item, p, key, &mut errors),
                    Err(msg) => errors.push(FieldError::new(&p, msg)),
                }
            }
            if require_all {
                for k in given_as_other {
                    // Said once, under the name it was given by.
                    pointers[k] = join(pointer, format!("{}_{}", other_side.as_str(), JOINT_NAMES[k]));
                }
            }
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
    if require_all {
        for k in 0..N_JOINTS {
            if values[k].is_none() && !errors.iter().any(|e| e.pointer == pointers[k]) {
                errors.push(FieldError::new(&pointers[k], format!("joint {} is missing", JOINT_NAMES[k])));
            }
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

pub use super::words::fmt_num;

impl<'de> Deserialize<'de> for JointInput {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(JointsVisitor)
    }
}

struct JointsVisitor;

impl<'de> Visitor<'de> for JointsVisitor {
    type Value = JointInput;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a joint vector")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<JointInput, A::Error> {
        let mut plain = [0.0; N_JOINTS];
        let mut n = 0;
        let mut other: Option<Vec<Value>> = None;
        while let Some(e) = seq.next_element::<Element>()? {
            if other.is_none() {
                if let (true, Element::Number(x)) = (n < N_JOINTS, &e) {
                    plain[n] = *x;
                    n += 1;
                    continue;
                }
                other = Some(plain[..n].iter().map(|x| number(*x)).collect());
            }
            if let Some(o) = other.as_mut() {
                o.push(match e {
                    Element::Number(x) => number(x),
                    Element::Other(v) => v,
                });
            }
        }
        Ok(match other {
            None if n == N_JOINTS => JointInput::Array(plain),
            None => JointInput::Json(Value::Array(plain[..n].iter().map(|x| number(*x)).collect())),
            Some(o) => JointInput::Json(Value::Array(o)),
        })
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<JointInput, A::Error> {
        // Both arms' plain arrays, `{"left": [...], "right": [...]}`, are kept as numbers; at the
        // first entry of any other kind the object so far becomes JSON and the strict walk goes on.
        let (mut left, mut right) = (None, None);
        while let Some(Key(key)) = map.next_key::<Key<'de>>()? {
            let is_left = match &*key {
                "left" if left.is_none() && right.is_none() => true,
                "right" if right.is_none() => false,
                _ => return strict_rest(map, arms_map(&left, &right), Some(key)).map(JointInput::Json),
            };
            match map.next_value::<JointInput>()? {
                JointInput::Array(q) if is_left => left = Some(q),
                JointInput::Array(q) => right = Some(q),
                other => {
                    let mut seen = arms_map(&left, &right);
                    seen.insert(key.into_owned(), other.to_value().into_owned());
                    return strict_rest(map, seen, None).map(JointInput::Json);
                }
            }
        }
        Ok(match (left, right) {
            (None, None) => JointInput::Json(Value::Object(Map::new())),
            (left, right) => JointInput::Arms(Box::new(ArmArrays { left, right })),
        })
    }

    fn visit_bool<E: de::Error>(self, v: bool) -> Result<JointInput, E> {
        Ok(JointInput::Json(Value::Bool(v)))
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<JointInput, E> {
        Ok(JointInput::Json(Value::from(v)))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<JointInput, E> {
        Ok(JointInput::Json(Value::from(v)))
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<JointInput, E> {
        Ok(JointInput::Json(number(v)))
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<JointInput, E> {
        Ok(JointInput::Json(Value::String(v.to_string())))
    }

    fn visit_unit<E: de::Error>(self) -> Result<JointInput, E> {
        Ok(JointInput::Json(Value::Null))
    }

    fn visit_none<E: de::Error>(self) -> Result<JointInput, E> {
        Ok(JointInput::Json(Value::Null))
    }

    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<JointInput, D::Error> {
        d.deserialize_any(self)
    }
}

/// An element of a joint array: a number (read without allocating), or anything else.
enum Element {
    Number(f64),
    Other(Value),
}

impl<'de> Deserialize<'de> for Element {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        // The strict walk builds a number without allocating; anything else stays as it came.
        let Walked(v) = Walked::<true>::deserialize(d)?;
        Ok(match v.unwrap_or(Value::Null) {
            Value::Number(n) => Element::Number(n.as_f64().unwrap_or(f64::NAN)),
            other => Element::Other(other),
        })
    }
}

/// Walks a JSON document and fails on the first object that repeats a key, building nothing
/// (`serde::de::IgnoredAny` with a duplicate check); a batch of plain arrays costs no allocation.
pub struct NoDuplicateKeys;

impl<'de> Deserialize<'de> for NoDuplicateKeys {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(Strict::<false>).map(|_| NoDuplicateKeys)
    }
}

/// The one duplicate-key walker: with `BUILD` it also builds the `Value` (a [`JointInput`]'s JSON),
/// without it only checks ([`NoDuplicateKeys`]).
struct Strict<const BUILD: bool>;

/// The rest of a joint object read strictly into JSON: `out` holds the entries read so far,
/// `pending` a key read whose value comes next.
fn strict_rest<'de, A: MapAccess<'de>>(
    mut map: A,
    out: Map<String, Value>,
    pending: Option<Cow<'de, str>>,
) -> Result<Value, A::Error> {
    let keys = out.keys().map(|k| Cow::Owned(k.clone())).collect();
    strict_entries::<A, true>(&mut map, keys, out, pending).map(Value::Object)
}

/// The strict walk of an object's entries from where it stands: `few` holds the keys read so
/// far and `out` their values (when building), `pending` a key read whose value comes next. A
/// key given twice is an error.
fn strict_entries<'de, A: MapAccess<'de>, const BUILD: bool>(
    map: &mut A,
    mut few: Vec<Cow<'de, str>>,
    mut out: Map<String, Value>,
    mut pending: Option<Cow<'de, str>>,
) -> Result<Map<String, Value>, A::Error> {
    // A short list for the usual small objects, a set for large ones (no quadratic cost).
    let mut many: std::collections::HashSet<Cow<'de, str>> = std::collections::HashSet::new();
    loop {
        let k = match pending.take() {
            Some(k) => k,
            None => match map.next_key::<Key<'de>>()? {
                Some(Key(k)) => k,
                None => return Ok(out),
            },
        };
        let repeated = if many.is_empty() && few.len() < 16 {
            let r = few.contains(&k);
            few.push(k.clone());
            r
        } else {
            many.extend(few.drain(..));
            !many.insert(k.clone())
        };
        if repeated {
            return Err(de::Error::custom(format_args!("the key \"{k}\" is given twice")));
        }
        let Walked(v) = map.next_value::<Walked<BUILD>>()?;
        if let Some(v) = v {
            out.insert(k.into_owned(), v);
        }
    }
}

/// A value of the walk: the built value, or nothing when not building.
struct Walked<const BUILD: bool>(Option<Value>);

impl<'de, const BUILD: bool> Deserialize<'de> for Walked<BUILD> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(Strict::<BUILD>).map(Walked)
    }
}

/// An object key, borrowed from the body when it has no escapes.
struct Key<'de>(Cow<'de, str>);

impl<'de> Deserialize<'de> for Key<'de> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Key<'de>;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a key")
            }
            fn visit_borrowed_str<E: de::Error>(self, v: &'de str) -> Result<Key<'de>, E> {
                Ok(Key(Cow::Borrowed(v)))
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Key<'de>, E> {
                Ok(Key(Cow::Owned(v.to_string())))
            }
            fn visit_string<E: de::Error>(self, v: String) -> Result<Key<'de>, E> {
                Ok(Key(Cow::Owned(v)))
            }
        }
        d.deserialize_str(V)
    }
}

impl<'de, const BUILD: bool> Visitor<'de> for Strict<BUILD> {
    type Value = Option<Value>;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("any JSON value")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Option<Value>, A::Error> {
        let mut out = Vec::with_capacity(if BUILD { seq.size_hint().unwrap_or(0).min(64) } else { 0 });
        while let Some(Walked(v)) = seq.next_element::<Walked<BUILD>>()? {
            out.extend(v);
        }
        Ok(BUILD.then_some(Value::Array(out)))
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Option<Value>, A::Error> {
        let out = strict_entries::<A, BUILD>(&mut map, Vec::new(), Map::new(), None)?;
        Ok(BUILD.then_some(Value::Object(out)))
    }

    fn visit_bool<E: de::Error>(self, v: bool) -> Result<Option<Value>, E> {
        Ok(BUILD.then_some(Value::Bool(v)))
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Option<Value>, E> {
        Ok(BUILD.then(|| Value::from(v)))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Option<Value>, E> {
        Ok(BUILD.then(|| Value::from(v)))
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Option<Value>, E> {
        Ok(BUILD.then(|| number(v)))
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<Option<Value>, E> {
        Ok(BUILD.then(|| Value::String(v.to_string())))
    }

    fn visit_string<E: de::Error>(self, v: String) -> Result<Option<Value>, E> {
        Ok(BUILD.then_some(Value::String(v)))
    }

    fn visit_unit<E: de::Error>(self) -> Result<Option<Value>, E> {
        Ok(BUILD.then_some(Value::Null))
    }

    fn visit_none<E: de::Error>(self) -> Result<Option<Value>, E> {
        Ok(BUILD.then_some(Value::Null))
    }

    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Option<Value>, D::Error> {
        d.deserialize_any(self)
    }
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

/// The OpenAPI schema of a joint vector: 7 numbers in the order s0, s1, e0, e1, w0, w1, w2, an
/// object keyed by joint name, short (`"e1"`) or full (`"left_e1"`, matching `arm`), or a ROS
/// JointState.
pub struct JointVectorSchema;

impl utoipa::PartialSchema for JointVectorSchema {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        use utoipa::openapi::schema::{ArrayBuilder, ObjectBuilder, OneOfBuilder, Type};
        let number = || ObjectBuilder::new().schema_type(Type::Number);
        let numbers = || ArrayBuilder::new().items(number());
        OneOfBuilder::new()
            .item(
                numbers()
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
            .item(
                ObjectBuilder::new()
                    .schema_type(Type::Object)
                    .property("name", ArrayBuilder::new().items(ObjectBuilder::new().schema_type(Type::String)))
                    .property("position", numbers())
                    .property("velocity", numbers())
                    .property("effort", numbers())
                    .required("name")
                    .description(Some(
                        "A ROS sensor_msgs/JointState: full names in any order; other joints \
                         (the other arm, head_pan) are ignored",
                    )),
            )
            .description(Some("A joint vector (rad, or deg with angle_unit deg)"))
            .examples([serde_json::json!({"s0": 0.0, "s1": -0.55, "e0": 0.0, "e1": 0.75, "w0": 0.0, "w1": 1.26, "w2": 0.0})])
            .into()
    }
}

impl utoipa::ToSchema for JointVectorSchema {}

/// The OpenAPI schema of both arms' joints (read by [`JointInput::both_positions`]):
/// `{"left", "right"}`, 14 numbers or a JointState naming both arms' joints.
pub struct BothArms;

impl utoipa::PartialSchema for BothArms {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        use utoipa::openapi::Ref;
        use utoipa::openapi::schema::{
            AdditionalProperties, ArrayBuilder, ObjectBuilder, OneOfBuilder, Schema, Type,
        };
        let one = || Ref::from_schema_name("JointVectorSchema");
        let joint_state = ObjectBuilder::new()
            .title(Some("BothArmsJointState"))
            .schema_type(Type::Object)
            .property("name", ArrayBuilder::new().items(ObjectBuilder::new().schema_type(Type::String)))
            .property("position", ArrayBuilder::new().items(ObjectBuilder::new().schema_type(Type::Number)))
            .required("name")
            .description(Some(
                "A ROS sensor_msgs/JointState naming both arms' joints (left_s0 …, right_s0 …)",
            ));
        OneOfBuilder::new()
            .item(
                ObjectBuilder::new()
                    .title(Some("BothArmsByArm"))
                    .schema_type(Type::Object)
                    .property("left", one())
                    .property("right", one())
                    .additional_properties(Some(AdditionalProperties::<Schema>::FreeForm(false)))
                    .description(Some("Each arm's joint vector keyed by arm; an omitted arm is at the Baxter SDK's untucked pose where the endpoint says so")),
            )
            .item(
                ArrayBuilder::new()
                    .items(ObjectBuilder::new().schema_type(Type::Number))
                    .min_items(Some(2 * N_JOINTS))
                    .max_items(Some(2 * N_JOINTS))
                    .description(Some("Fourteen values: the left arm's s0…w2, then the right arm's")),
            )
            .item(joint_state)
            .description(Some("Both arms' joints (rad, or deg with angle_unit deg)"))
            .into()
    }
}

impl utoipa::ToSchema for BothArms {
    fn schemas(schemas: &mut Vec<(String, utoipa::openapi::RefOr<utoipa::openapi::schema::Schema>)>) {
        use utoipa::PartialSchema;
        schemas.push(("JointVectorSchema".into(), JointVectorSchema::schema()));
    }
}

/// The OpenAPI schema of the joints of an endpoint that takes `"arm": "both"`: one arm's joint
/// vector, or with `"arm": "both"` both arms' ([`BothArms`]).
pub struct JointsOrBothArms;

impl utoipa::PartialSchema for JointsOrBothArms {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        use utoipa::openapi::Ref;
        use utoipa::openapi::schema::AnyOfBuilder;
        AnyOfBuilder::new()
            .item(Ref::from_schema_name("JointVectorSchema"))
            .item(Ref::from_schema_name("BothArms"))
            .description(Some("One arm's joint vector; with \"arm\": \"both\", both arms' joints"))
            .into()
    }
}

impl utoipa::ToSchema for JointsOrBothArms {
    fn schemas(schemas: &mut Vec<(String, utoipa::openapi::RefOr<utoipa::openapi::schema::Schema>)>) {
        use utoipa::PartialSchema;
        schemas.push(("JointVectorSchema".into(), JointVectorSchema::schema()));
        schemas.push(("BothArms".into(), BothArms::schema()));
    }
}

// A request's joint vector is documented as one; fields read otherwise (a per-joint cap, held
// joints) say so with their own `value_type`.
super::options::documented_as!(JointInput => JointVectorSchema);

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn parse(s: &str) -> Result<JointInput, serde_json::Error> {
        serde_json::from_str(s)
    }

    fn arms(left: Option<[f64; N_JOINTS]>, right: Option<[f64; N_JOINTS]>) -> JointInput {
        JointInput::Arms(Box::new(ArmArrays { left, right }))
    }

    fn positions(v: Value) -> Result<JointVector, Vec<FieldError>> {
        let robot = Robot::embedded();
        JointInput::Json(v).positions(|| "/joints".into(), &robot.left, AngleUnit::Rad, true)
    }

    #[test]
    fn plain_arrays_stay_unboxed_and_the_rest_is_json() {
        assert_eq!(
            parse("[0, 1, 2, 3, 4, 5, 6.5]").unwrap(),
            JointInput::Array([0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.5])
        );
        assert_eq!(parse("[0, 1]").unwrap(), JointInput::Json(json!([0.0, 1.0])));
        assert_eq!(
            parse("[0, 1, 2, 3, 4, 5, 6, 7]").unwrap(),
            JointInput::Json(json!([0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]))
        );
        assert_eq!(parse("[0, \"x\"]").unwrap(), JointInput::Json(json!([0.0, "x"])));
        assert_eq!(parse("null").unwrap(), JointInput::Json(Value::Null));
        assert_eq!(parse("{\"s0\": 1}").unwrap(), JointInput::Json(json!({"s0": 1})));
    }

    #[test]
    fn both_arms_plain_arrays_stay_unboxed_and_read_as_their_json() {
        let q = [0.0, -0.5, 0.0, 1.0, 0.0, 0.5, 0.0];
        let r = [0.1, -0.4, 0.0, 1.2, 0.0, 0.6, 0.0];
        let both = parse(&format!("{{\"left\": {q:?}, \"right\": {r:?}}}")).unwrap();
        assert_eq!(both, arms(Some(q), Some(r)));
        assert_eq!(*both.to_value(), json!({"left": q, "right": r}));
        assert_eq!(parse(&format!("{{\"right\": {r:?}}}")).unwrap(), arms(None, Some(r)));
        // `{}` stays an empty object (both arms untucked where the endpoint says so).
        assert_eq!(parse("{}").unwrap(), JointInput::Json(json!({})));
        // Any other form stays JSON, every entry as given and in order.
        let forms = [
            format!("{{\"right\": {r:?}, \"left\": {q:?}}}"),
            format!("{{\"left\": {q:?}, \"s0\": 1}}"),
            format!("{{\"s0\": 1, \"left\": {q:?}}}"),
            format!("{{\"left\": {q:?}, \"right\": {{\"s0\": 1}}}}"),
            format!("{{\"left\": [0, 1], \"right\": {r:?}}}"),
            format!("{{\"left\": {{\"left\": {q:?}}}}}"),
            "{\"left\": null}".to_string(),
        ];
        for form in forms {
            let got = parse(&form).unwrap();
            assert!(matches!(got, JointInput::Json(_)), "{form}: {got:?}");
            let v: Value = serde_json::from_str(&form).unwrap();
            let text = |v: &Value| serde_json::to_string(v).unwrap();
            assert_eq!(text(&got.to_value()), text(&parse_value(&v)), "{form}");
        }
        for twice in [
            format!("{{\"left\": {q:?}, \"left\": {q:?}}}"),
            format!("{{\"left\": {q:?}, \"right\": {r:?}, \"right\": {r:?}}}"),
            format!("{{\"right\": {r:?}, \"left\": {q:?}, \"right\": {r:?}}}"),
            format!("{{\"left\": {q:?}, \"s0\": 1, \"left\": {q:?}}}"),
        ] {
            let e = parse(&twice).unwrap_err();
            assert!(e.to_string().contains("given twice"), "{twice}: {e}");
        }
    }

    /// A joint input's JSON as the general path reads it: floats for the numbers of arrays.
    fn parse_value(v: &Value) -> Value {
        match v {
            Value::Object(m) => Value::Object(m.iter().map(|(k, v)| (k.clone(), parse_value(v))).collect()),
            Value::Array(a) if a.iter().all(Value::is_number) => {
                Value::Array(a.iter().map(|x| number(x.as_f64().unwrap())).collect())
            }
            other => other.clone(),
        }
    }

    #[test]
    fn both_arms_fast_and_general_paths_agree() {
        let robot = Robot::embedded();
        let read =
            |v: &JointInput, check| v.both_positions(|| "/joints".into(), &robot, AngleUnit::Rad, check);
        let inside = [0.0, -0.5, 0.0, 1.0, 0.0, 0.5, 0.0];
        let mut outside = inside;
        outside[3] = 9.0;
        let mut infinite = inside;
        infinite[1] = f64::INFINITY;
        for (left, right) in [
            (Some(inside), Some(inside)),
            (None, Some(inside)),
            (Some(outside), Some(inside)),
            (Some(inside), Some(outside)),
            (Some(outside), None),
            (Some(infinite), Some(outside)),
        ] {
            let fast = arms(left, right);
            let general = JointInput::Json(fast.to_value().into_owned());
            for check in [true, false] {
                assert_eq!(read(&fast, check), read(&general, check), "{left:?} {right:?} {check}");
            }
        }
        let e = read(&arms(Some(inside), Some(outside)), true).unwrap_err();
        assert_eq!(e[0].pointer, "/joints/right/3");
        // One arm's reader refuses the both-arm form with its words.
        let e = arms(Some(inside), None)
            .positions(|| "/joints".into(), &robot.left, AngleUnit::Rad, true)
            .unwrap_err();
        assert!(e[0].detail.contains("only taken with \"arm\": \"both\""), "{e:?}");
    }

    #[test]
    fn numbers_in_messages_are_short() {
        assert_eq!(fmt_num(2.5), "2.5");
        assert_eq!(fmt_num(-0.05), "-0.05");
        assert_eq!(fmt_num(3.0), "3");
        assert_eq!(fmt_num(0.0), "0");
        assert_eq!(fmt_num(1e300), "1e300");
        assert_eq!(fmt_num(-2.5e-9), "-2.5e-9");
        assert_eq!(fmt_num(123456.0), "123456");
    }

    #[test]
    fn a_repeated_key_is_an_error() {
        let e = parse("{\"s0\": 1, \"s0\": 2}").unwrap_err();
        assert!(e.to_string().contains("given twice"), "{e}");
        assert!(parse("[{\"a\": 1, \"a\": 1}]").is_err());
        assert!(serde_json::from_str::<NoDuplicateKeys>("{\"a\": [{\"b\": 1, \"b\": 2}]}").is_err());
        assert!(serde_json::from_str::<NoDuplicateKeys>("{\"a\": [{\"b\": 1, \"c\": 2}]}").is_ok());
    }

    #[test]
    fn all_forms_agree() {
        let a = positions(json!([0, 0, 0, 1, 0, 0, 0])).unwrap();
        let b =
            positions(json!({"left_s0": 0, "s1": 0, "e0": 0, "e1": 1, "w0": 0, "w1": 0, "w2": 0})).unwrap();
        let names = [
            "right_s0", "head_pan", "left_w2", "left_w1", "left_w0", "left_e1", "left_e0", "left_s1",
            "left_s0",
        ];
        let c = positions(json!({"name": names, "position": [9, 9, 0, 0, 0, 1, 0, 0, 0], "velocity": []}))
            .unwrap();
        assert_eq!(a, b);
        assert_eq!(a, c);
    }

    #[test]
    fn errors_point_at_the_element() {
        let e = positions(json!({"right_s0": 0, "s1": "x"})).unwrap_err();
        let pointers: Vec<_> = e.iter().map(|e| e.pointer.as_str()).collect();
        assert!(pointers.contains(&"/joints/right_s0"));
        assert!(pointers.contains(&"/joints/s1"));
        assert!(pointers.contains(&"/joints/w2"));
        let e = positions(json!([0, 0, 0, 3.0, 0, 0, 0])).unwrap_err();
        assert_eq!(e[0].pointer, "/joints/3");
        assert!(e[0].detail.contains("left_e1"));
        let names: Vec<String> = JOINT_NAMES.iter().map(|j| format!("left_{j}")).collect();
        let e = positions(json!({"name": names, "position": [0, 0, 0, 3.0, 0, 0, 0]})).unwrap_err();
        assert_eq!(e.len(), 1, "{e:?}");
        assert!(e[0].pointer == "/joints/position/3" && e[0].detail.contains("limits"), "{e:?}");
        let e = positions(json!({"name": ["left_s0", "left_e1"], "position": [0, 1.0]})).unwrap_err();
        assert!(
            e.iter().any(|e| e.pointer == "/joints/name" && e.detail.contains("left_w2 is missing")),
            "{e:?}"
        );
        let e = positions(json!({"name": ["left_s0"], "position": [0, 1]})).unwrap_err();
        assert_eq!(e[0].pointer, "/joints/position");
        let e = positions(json!(vec![0; 14])).unwrap_err();
        assert!(e[0].detail.contains("both"), "{e:?}");
        // A JointState's other quantities are not read but must be arrays of numbers.
        let names: Vec<String> = JOINT_NAMES.iter().map(|j| format!("left_{j}")).collect();
        let e = positions(json!({"name": names, "position": vec![0; 7], "effort": [0, "x"]})).unwrap_err();
        assert_eq!((e.len(), e[0].pointer.as_str()), (1, "/joints/effort/1"), "{e:?}");
        let e = positions(json!({"name": names, "position": vec![0; 7], "velocity": {}})).unwrap_err();
        assert_eq!((e.len(), e[0].pointer.as_str()), (1, "/joints/velocity"), "{e:?}");
    }

    #[test]
    fn both_arms_in_every_form() {
        let robot = Robot::embedded();
        let mut fourteen = vec![0.0; 14];
        fourteen[3] = 1.0;
        fourteen[10] = 1.5;
        let read =
            |v: Value| JointInput::Json(v).both_positions(|| "/joints".into(), &robot, AngleUnit::Rad, true);
        let a = read(json!(fourteen)).unwrap();
        assert_eq!(a.left.unwrap()[3], 1.0);
        assert_eq!(a.right.unwrap()[3], 1.5);
        let b = read(json!({"left": &fourteen[..7], "right": &fourteen[7..]})).unwrap();
        assert_eq!(a, b);
        let names: Vec<String> = ["left", "right"]
            .iter()
            .flat_map(|s| JOINT_NAMES.iter().map(move |j| format!("{s}_{j}")))
            .collect();
        let c = read(json!({"name": names, "position": fourteen})).unwrap();
        assert_eq!(a, c);
        let only = read(json!({"right": &fourteen[7..]})).unwrap();
        assert!(only.left.is_none() && only.right.is_some());
        fourteen[10] = 9.0;
        let e = read(json!(fourteen)).unwrap_err();
        assert_eq!(e[0].pointer, "/joints/10");
    }
}
