//! Both arms' joints in their general forms (14 numbers, `{"left": …, "right": …}` with any
//! one-arm form inside, a JointState naming both arms' joints): the rare path of
//! [`JointInput::both_positions`](super::JointInput::both_positions), with a pointer to every
//! wrong value.

use serde_json::Value;

use super::{BothJoints, describe, parse_joint_positions};
use crate::api::error::FieldError;
use crate::api::wire::pointer::join;
use crate::api::wire::units::AngleUnit;
use crate::model::{N_JOINTS, Robot, Side};

/// Both arms' joint positions \[rad\] read from `value` at `pointer`, each arm checked against
/// its limits unless `check_limits` is false; an arm left out of the object forms is `None`.
pub(super) fn both_positions(
    value: &Value,
    pointer: &str,
    robot: &Robot,
    unit: AngleUnit,
    check_limits: bool,
) -> Result<BothJoints, Vec<FieldError>> {
    let mut out = BothJoints::default();
    let mut errors = Vec::new();
    let one = |side: Side, v: &Value, p: &str, errors: &mut Vec<FieldError>| {
        parse_joint_positions(v, p, robot.arm(side), unit, check_limits).map_err(|e| errors.extend(e)).ok()
    };
    match value {
        Value::Array(items) if items.len() == 2 * N_JOINTS => {
            let left = Value::Array(items[..N_JOINTS].to_vec());
            let right = Value::Array(items[N_JOINTS..].to_vec());
            // Pointers of the right arm's values are 7…13: parse then shift them.
            out.left = one(Side::Left, &left, pointer, &mut errors);
            let mut right_errors = Vec::new();
            out.right = one(Side::Right, &right, pointer, &mut right_errors);
            errors.extend(right_errors.into_iter().map(|mut e| {
                if let Some(k) =
                    e.pointer.strip_prefix(&format!("{pointer}/")).and_then(|k| k.parse::<usize>().ok())
                {
                    e.pointer = join(pointer, k + N_JOINTS);
                }
                e
            }));
        }
        Value::Object(map) if map.contains_key("name") => {
            out.left = one(Side::Left, value, pointer, &mut errors);
            out.right = one(Side::Right, value, pointer, &mut errors);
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
