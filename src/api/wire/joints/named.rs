//! One arm's joints as an object keyed by joint name, short (`"e1"`) or full (`"left_e1"`,
//! matching the arm); any subset may be named where the caller allows it.

use serde_json::{Map, Value};

use super::Reader;
use crate::api::error::FieldError;
use crate::api::wire::pointer::join;
use crate::model::{JOINT_NAMES, Side};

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

/// Reads `map` into `read` for `side`. Joints keyed by arm, or all named for the other arm, are
/// the one error. With `require_all`, a joint given under the other arm's full name is said
/// wrong once, under that name (not also missing).
pub(super) fn read(
    map: &Map<String, Value>,
    side: Side,
    require_all: bool,
    read: &mut Reader,
) -> Result<(), Vec<FieldError>> {
    let pointer = read.pointer;
    if map.contains_key("left") || map.contains_key("right") {
        return Err(vec![FieldError::new(
            pointer,
            "joints keyed by arm (\"left\", \"right\") are only taken with \"arm\": \"both\"",
        )]);
    }
    // The other arm's full names: one error for them all, and no joint said missing that was
    // given under the other arm's name.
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
        return Err(vec![FieldError::new(
            pointer,
            format!(
                "these are the {o} arm's joints ({o}_s0 …), but the request is for the {s} arm: \
                 set \"arm\": \"{o}\", or name the joints s0 … w2 (or {s}_s0 …)"
            ),
        )]);
    }
    for (key, item) in map {
        let p = join(pointer, key);
        match joint_index(key, side) {
            Ok(k) => read.put(k, item, p, key),
            Err(msg) => read.errors.push(FieldError::new(&p, msg)),
        }
    }
    if require_all {
        for k in given_as_other {
            // Said once, under the name it was given by.
            read.pointers[k] = join(pointer, format!("{}_{}", other_side.as_str(), JOINT_NAMES[k]));
        }
    }
    Ok(())
}
