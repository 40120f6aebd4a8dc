//! One arm's joints as an array of seven numbers in chain order (s0, s1, e0, e1, w0, w1, w2), read
//! by the general parser (a plain array of finite numbers never comes here: see
//! [`JointInput::Array`](super::JointInput::Array)).

use serde_json::Value;

use super::Reader;
use crate::api::error::FieldError;
use crate::api::wire::pointer::join;
use crate::model::{JOINT_NAMES, N_JOINTS};

/// Reads `items` into `read`; an array of another length is the one error.
pub(super) fn read(items: &[Value], read: &mut Reader) -> Result<(), Vec<FieldError>> {
    if items.len() != N_JOINTS {
        let both = if items.len() == 2 * N_JOINTS {
            "; 14 values are both arms' joints, which only \"arm\": \"both\" takes"
        } else {
            ""
        };
        return Err(vec![FieldError::new(
            read.pointer,
            format!("a joint vector has 7 values (s0, s1, e0, e1, w0, w1, w2), found {}{both}", items.len()),
        )]);
    }
    for (k, item) in items.iter().enumerate() {
        read.put(k, item, join(read.pointer, k), JOINT_NAMES[k]);
    }
    Ok(())
}
