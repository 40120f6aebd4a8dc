//! Poses on the wire: inputs (`position` and exactly one of `orientation`, `rotation`, `rpy`)
//! and outputs (every form), and their validation into [`Se3`].

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::joints::fmt_num;
use super::options::AngleUnit;
use super::pointer::join;
use crate::api::error::{Errors, FieldError};
use crate::math::{self, Mat3, Se3, Vec3};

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

/// Parses a pose input at `pointer` (rpy in `unit`) into a transform, checking that exactly one
/// orientation form is given, that a quaternion is within 1e-3 of unit length (it is then
/// normalised) and that a rotation matrix is orthonormal with determinant +1 (within 1e-6).
pub fn parse_pose(p: &PoseIn, pointer: &str, unit: AngleUnit) -> Result<Se3, Vec<FieldError>> {
    let mut errors = Vec::new();
    let t = p.position.to_vec();
    if !t.iter().all(|v| v.is_finite()) {
        errors.push(FieldError::new(join(pointer, "position"), "position must be finite"));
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
                join(pointer, "orientation"),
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
                join(pointer, "rotation"),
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
            errors.push(FieldError::new(join(pointer, "rpy"), "rpy angles must be finite"));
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

#[cfg(test)]
mod tests {
    use super::*;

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
