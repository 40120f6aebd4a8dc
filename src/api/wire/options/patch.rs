//! The `calibration` option: a `/calibrate` answer's `model_patch`, read back into the arm's
//! geometry.

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::ArmName;
use crate::api::error::FieldError;
use crate::api::wire::objects::objects_only;
use crate::calibration::Geometry;
use crate::math::{Se3, Vec3, rpy_from_rotation};
use crate::model::N_JOINTS;

/// Largest joint origin, mount or hand translation in a `calibration` \[m\].
pub const MAX_PATCH_LENGTH: f64 = 10.0;

/// A joint origin, mount or hand placement: URDF `<origin>` numbers.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct Origin {
    /// Translation \[m\].
    pub xyz: [f64; 3],
    /// Fixed-axis roll, pitch, yaw \[rad\].
    pub rpy: [f64; 3],
}

impl Origin {
    /// The origin of a transform.
    pub fn of(x: &Se3) -> Origin {
        Origin { xyz: x.translation.into(), rpy: rpy_from_rotation(&x.rotation) }
    }

    fn read(&self, pointer: &str, errors: &mut Vec<FieldError>) -> Se3 {
        if !self.xyz.iter().chain(&self.rpy).all(|v| v.is_finite()) {
            errors.push(FieldError::new(pointer, "numbers must be finite"));
        } else if Vec3::from(self.xyz).norm() > MAX_PATCH_LENGTH {
            errors.push(FieldError::new(
                format!("{pointer}/xyz"),
                format!("at most {MAX_PATCH_LENGTH} m long"),
            ));
        } else if self.rpy.iter().any(|a| a.abs() > 4.0 * std::f64::consts::PI) {
            errors.push(FieldError::new(format!("{pointer}/rpy"), "angles are at most 4π rad"));
        }
        Se3::from_xyz_rpy(self.xyz, self.rpy)
    }
}

/// A calibrated arm as a request sends it back in `calibration` (`/fk`, `/ik`, `/jacobian`,
/// `/velocity`, `/dynamics`, `/trajectory`): the arm's whole kinematic geometry, in m and rad
/// whatever the request's `angle_unit`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct ModelPatch {
    /// The arm it calibrates (the request's arm must be the same).
    pub arm: ArmName,
    /// The arm mount in the base frame.
    pub mount: Origin,
    /// Each joint's origin at zero reading: s0 in the mount frame, then each in the previous
    /// joint's frame.
    pub joints: [Origin; N_JOINTS],
    /// The hand frame in the W2 joint frame.
    pub hand: Origin,
    /// Encoder offsets, s0 … w2 \[rad\]: the joint angle is the reading plus the offset.
    pub joint_offsets: [f64; N_JOINTS],
}

impl ModelPatch {
    /// The patch of a geometry.
    pub fn of(arm: ArmName, g: &Geometry) -> ModelPatch {
        ModelPatch {
            arm,
            mount: Origin::of(&g.x_base_mount),
            joints: std::array::from_fn(|k| Origin::of(&g.x_parent_joint[k])),
            hand: Origin::of(&g.x_w2_hand),
            joint_offsets: g.joint_offsets,
        }
    }

    /// The geometry, checked; `arm` is the request's.
    pub fn geometry(&self, pointer: &str, arm: ArmName) -> Result<Geometry, Vec<FieldError>> {
        let mut errors = Vec::new();
        if self.arm != arm {
            errors.push(FieldError::new(
                format!("{pointer}/arm"),
                format!("this calibration is the {:?} arm's; the request is for the other arm", self.arm)
                    .to_lowercase(),
            ));
        }
        let x_base_mount = self.mount.read(&format!("{pointer}/mount"), &mut errors);
        let x_parent_joint =
            std::array::from_fn(|k| self.joints[k].read(&format!("{pointer}/joints/{k}"), &mut errors));
        let x_w2_hand = self.hand.read(&format!("{pointer}/hand"), &mut errors);
        for (k, o) in self.joint_offsets.iter().enumerate() {
            if !(o.is_finite() && o.abs() <= std::f64::consts::PI) {
                errors.push(FieldError::new(
                    format!("{pointer}/joint_offsets/{k}"),
                    "an offset is within ±π rad",
                ));
            }
        }
        if errors.is_empty() {
            Ok(Geometry { x_base_mount, x_parent_joint, x_w2_hand, joint_offsets: self.joint_offsets })
        } else {
            Err(errors)
        }
    }
}

objects_only!(; serialize: ModelPatch, Origin);
