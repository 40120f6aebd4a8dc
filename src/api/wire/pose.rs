//! Poses on the wire: inputs (`position` and exactly one of `orientation`, `rotation`, `rpy`)
//! and outputs (every form), and their validation into [`Se3`].

use crate::api::wire::objects::objects_only;
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::pointer::join;
use super::units::AngleUnit;
use super::words::fmt_num;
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

/// `{"x", "y", "z"}`: a 3-vector in the unit its field names (a position or size \[m\], a
/// direction, a twist's linear or angular velocity).
#[derive(Clone, Copy, Debug, PartialEq, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Xyz {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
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

/// A unit quaternion, scalar last, always an object `{"x", "y", "z", "w"}`: an array is refused
/// (422 at its pointer), because its order — x, y, z, w (ROS, Eigen's coeffs) or w, x, y, z
/// (Eigen's constructor, many papers) — cannot be told from the numbers. Positions (`[x, y, z]`)
/// and rpy (`[roll, pitch, yaw]`) may be arrays: their order is not ambiguous.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, ToSchema)]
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

/// What a quaternion given as an array is told.
pub const QUATERNION_ARRAY_REFUSED: &str = "a quaternion must be an object {\"x\": …, \"y\": …, \"z\": …, \"w\": …} (scalar last); an array is refused because its order (x, y, z, w or w, x, y, z) is ambiguous";

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct QuaternionFields {
    x: f64,
    y: f64,
    z: f64,
    w: f64,
}

impl<'de> Deserialize<'de> for Quaternion {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = Quaternion;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a quaternion object {\"x\", \"y\", \"z\", \"w\"}")
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(self, map: A) -> Result<Quaternion, A::Error> {
                let q = QuaternionFields::deserialize(serde::de::value::MapAccessDeserializer::new(map))?;
                Ok(Quaternion { x: q.x, y: q.y, z: q.z, w: q.w })
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(self, _seq: A) -> Result<Quaternion, A::Error> {
                Err(serde::de::Error::custom(QUATERNION_ARRAY_REFUSED))
            }
        }
        d.deserialize_any(V)
    }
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
#[serde(remote = "Self", deny_unknown_fields)]
pub struct PoseIn {
    /// Position \[m\].
    pub position: Position,
    /// Unit quaternion (within 1e-3 of unit length; it is normalised).
    pub orientation: Option<Quaternion>,
    /// Rotation matrix, row-major.
    pub rotation: Option<[[f64; 3]; 3]>,
    /// Fixed-axis XYZ angles.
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
        let big = (unit == AngleUnit::Rad).then(|| a.iter().position(|v| v.abs() > RPY_MAX_RAD)).flatten();
        if !a.iter().all(|v| v.is_finite()) {
            errors.push(FieldError::new(join(pointer, "rpy"), "rpy angles must be finite"));
            None
        } else if let Some(i) = big {
            let name = ["roll", "pitch", "yaw"][i];
            errors.push(FieldError::new(
                join(&join(pointer, "rpy"), name),
                format!(
                    "{name} = {} rad is more than a turn; angles are in radians unless the request says \"angle_unit\": \"deg\" (which this looks like)",
                    fmt_num(a[i])
                ),
            ));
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

/// Largest magnitude of an rpy angle given in radians: one turn. Beyond it, the value is far
/// more likely degrees without `"angle_unit": "deg"` (roll 180) than radians.
pub const RPY_MAX_RAD: f64 = std::f64::consts::TAU;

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

/// Adds to the document what `PoseIn`'s fields cannot say: at most one of `orientation`,
/// `rotation` and `rpy` (none: a position target).
pub(crate) fn document(components: &mut utoipa::openapi::Components) {
    use super::schema::{at_most_properties, one_of, required, with_all_of};
    let forms = one_of(vec![
        required(&["orientation"]),
        required(&["rotation"]),
        required(&["rpy"]),
        at_most_properties(1),
    ]);
    with_all_of(components, "PoseIn", forms);
}

objects_only!(; serialize: PoseIn);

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
