//! One arm's joints from a ROS `sensor_msgs/JointState`-shaped object: `{"name": [full names, any
//! order], "position": [...]}` (also `velocity`, `effort`, `header`); joints of the other arm,
//! `head_pan` and other names of the robot outside this arm are ignored.

use serde_json::{Map, Value};

use super::{Quantity, Reader};
use crate::api::error::FieldError;
use crate::api::wire::pointer::join;
use crate::model::{JOINT_NAMES, Side};

/// Whether an object is JointState-shaped: it names `name` and none of the joints.
pub(super) fn is_joint_state(map: &Map<String, Value>) -> bool {
    map.contains_key("name")
        && map.keys().all(|k| matches!(k.as_str(), "name" | "position" | "velocity" | "effort" | "header"))
}

/// Reads `side`'s joints of `quantity` from `map` into `read`. A `name` that is not an array, a
/// quantity left out or of another length than `name` is the one error.
pub(super) fn read(
    map: &Map<String, Value>,
    side: Side,
    quantity: Quantity,
    read: &mut Reader,
) -> Result<(), Vec<FieldError>> {
    let pointer = read.pointer;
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
                    read.errors.push(FieldError::new(join(&join(pointer, other), i), "must be a number"));
                }
            }
            Some(_) => read.errors.push(FieldError::new(join(pointer, other), "must be an array of numbers")),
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
            read.errors.push(FieldError::new(join(&join(pointer, "name"), i), "a joint name is a string"));
            continue;
        };
        let Some(short) = name.strip_prefix(side.as_str()).and_then(|r| r.strip_prefix('_')) else {
            continue; // the other arm's joints, head_pan, grippers: not this vector's
        };
        match JOINT_NAMES.iter().position(|n| *n == short) {
            Some(k) => read.put(k, item, join(&join(pointer, field), i), name),
            None => read.errors.push(FieldError::new(
                join(&join(pointer, "name"), i),
                format!("unknown joint '{name}'; the {0} arm's joints are {0}_s0 … {0}_w2", side.as_str()),
            )),
        }
    }
    Ok(())
}
