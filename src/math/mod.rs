//! Rigid transforms and rotation helpers on fixed-size nalgebra types.
//!
//! [`Se3`] is a rigid transform stored as a 3×3 rotation matrix and a translation (the layout
//! Pinocchio's `SE3` uses): composing two costs 36 multiplications and never allocates.
//! A value named `x_a_b` is the pose of frame `b` expressed in frame `a` (Drake's `X_AB`), so
//! `x_a_c = x_a_b * x_b_c` is right exactly when the inner letters match.
//!
//! [`sincos`] is the sine/cosine kernel of joint angles under FK, the Jacobian and the dynamics;
//! [`atan2_3`] the branch-free three-lane `atan2` under rpy.

pub mod hash;
pub mod sincos;

use nalgebra::{Matrix3, Matrix4, Rotation3, UnitQuaternion, Vector3};

/// A 3-vector of `f64`.
pub type Vec3 = Vector3<f64>;
/// A 3×3 matrix of `f64`.
pub type Mat3 = Matrix3<f64>;

/// A rigid transform: `p_a = rotation * p_b + translation` for the pose of `b` in `a`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Se3 {
    /// Orientation of the child frame's axes in the parent frame (columns are the child axes).
    pub rotation: Mat3,
    /// Origin of the child frame in the parent frame \[m\].
    pub translation: Vec3,
}

impl Default for Se3 {
    fn default() -> Self {
        Self::identity()
    }
}

impl Se3 {
    /// The identity transform.
    pub fn identity() -> Self {
        Self { rotation: Mat3::identity(), translation: Vec3::zeros() }
    }

    /// A transform from its rotation and translation \[m\].
    pub fn new(rotation: Mat3, translation: Vec3) -> Self {
        Self { rotation, translation }
    }

    /// A pure translation \[m\].
    pub fn from_translation(translation: Vec3) -> Self {
        Self { rotation: Mat3::identity(), translation }
    }

    /// A URDF `<origin xyz rpy>`: fixed-axis roll (x), pitch (y), yaw (z) \[rad\], then the
    /// translation \[m\]; `R = Rz(yaw) · Ry(pitch) · Rx(roll)`.
    pub fn from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Self {
        Self { rotation: rotation_from_rpy(rpy[0], rpy[1], rpy[2]), translation: Vec3::from(xyz) }
    }

    /// Rotation about z by `angle` \[rad\].
    pub fn rot_z(angle: f64) -> Self {
        Self::new(rot_z(angle), Vec3::zeros())
    }

    /// Rotation about x by `angle` \[rad\].
    pub fn rot_x(angle: f64) -> Self {
        let (s, c) = angle.sin_cos();
        Self::new(Mat3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c), Vec3::zeros())
    }

    /// The inverse transform (the pose of `a` in `b`).
    pub fn inverse(&self) -> Self {
        let rt = self.rotation.transpose();
        Self { rotation: rt, translation: -(rt * self.translation) }
    }

    /// Maps a point of the child frame into the parent frame.
    #[inline]
    pub fn transform_point(&self, p: &Vec3) -> Vec3 {
        self.rotation * p + self.translation
    }

    /// `self · Rz(angle)` given `(sin, cos)` of the angle: a joint's rotation about its own +z
    /// applied after its fixed placement. Twelve multiplications.
    #[inline(always)]
    pub fn then_rot_z(&self, sin: f64, cos: f64) -> Self {
        let r = &self.rotation;
        let c0 = r.column(0);
        let c1 = r.column(1);
        let n0 = c0 * cos + c1 * sin;
        let n1 = c1 * cos - c0 * sin;
        let mut rotation = *r;
        rotation.set_column(0, &n0);
        rotation.set_column(1, &n1);
        Self { rotation, translation: self.translation }
    }

    /// The 4×4 homogeneous matrix.
    pub fn to_matrix4(&self) -> Matrix4<f64> {
        let mut m = Matrix4::identity();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.rotation);
        m.fixed_view_mut::<3, 1>(0, 3).copy_from(&self.translation);
        m
    }

    /// The unit quaternion of the rotation, `[x, y, z, w]`, scalar last, with `w >= 0`.
    pub fn quaternion_xyzw(&self) -> [f64; 4] {
        quaternion_xyzw(&self.rotation)
    }
}

impl std::ops::Mul for Se3 {
    type Output = Se3;
    #[inline(always)]
    fn mul(self, rhs: Se3) -> Se3 {
        Se3 {
            rotation: self.rotation * rhs.rotation,
            translation: self.rotation * rhs.translation + self.translation,
        }
    }
}

impl std::ops::Mul<&Se3> for &Se3 {
    type Output = Se3;
    #[inline(always)]
    fn mul(self, rhs: &Se3) -> Se3 {
        Se3 {
            rotation: self.rotation * rhs.rotation,
            translation: self.rotation * rhs.translation + self.translation,
        }
    }
}

/// Rotation about z by `angle` \[rad\].
pub fn rot_z(angle: f64) -> Mat3 {
    let (s, c) = angle.sin_cos();
    Mat3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// `Rz(yaw) · Ry(pitch) · Rx(roll)`: fixed-axis XYZ angles, as URDF and ROS tf use \[rad\].
pub fn rotation_from_rpy(roll: f64, pitch: f64, yaw: f64) -> Mat3 {
    let (sr, cr) = roll.sin_cos();
    let (sp, cp) = pitch.sin_cos();
    let (sy, cy) = yaw.sin_cos();
    Mat3::new(
        cy * cp,
        cy * sp * sr - sy * cr,
        cy * sp * cr + sy * sr,
        sy * cp,
        sy * sp * sr + cy * cr,
        sy * sp * cr - cy * sr,
        -sp,
        cp * sr,
        cp * cr,
    )
}

/// Fixed-axis XYZ angles `[roll, pitch, yaw]` \[rad\] of a rotation, the inverse of
/// [`rotation_from_rpy`]. At gimbal lock (|pitch| = π/2) roll is set to zero.
pub fn rpy_from_rotation(r: &Mat3) -> [f64; 3] {
    let h = (r[(0, 0)] * r[(0, 0)] + r[(1, 0)] * r[(1, 0)]).sqrt();
    let [pitch, roll, yaw] = atan2_3([-r[(2, 0)], r[(2, 1)], r[(1, 0)]], [h, r[(2, 2)], r[(0, 0)]]);
    // cos(pitch) = h / |(h, r20)|, tested without computing a cosine.
    if (r[(0, 0)].abs() < 1e-12 && r[(1, 0)].abs() < 1e-12)
        || h < 1e-12 * (h * h + r[(2, 0)] * r[(2, 0)]).sqrt()
    {
        let yaw = (-r[(0, 1)]).atan2(r[(1, 1)]);
        [0.0, pitch, yaw]
    } else {
        [roll, pitch, yaw]
    }
}

// fdlibm's `atan` (Sun Microsystems 1993): its polynomial for |x| < 7/16, error below 2⁻⁵⁶, and
// atan(1) and π/2, π in a high and a low part. The decimal literals are fdlibm's, digit for digit.
#[allow(clippy::excessive_precision)]
const ATAN_T: [f64; 11] = [
    3.333_333_333_333_293_180_27e-01,
    -1.999_999_999_987_648_324_76e-01,
    1.428_571_427_250_346_637_11e-01,
    -1.111_111_040_546_235_578_80e-01,
    9.090_887_133_436_506_561_96e-02,
    -7.691_876_205_044_829_994_95e-02,
    6.661_073_137_387_531_206_69e-02,
    -5.833_570_133_790_573_486_45e-02,
    4.976_877_994_615_932_360_17e-02,
    -3.653_157_274_421_691_552_70e-02,
    1.628_582_011_536_578_236_23e-02,
];
/// atan(1) = π/4 rounded to a double (fdlibm's `atanhi[1]`).
const ATAN_1_HI: f64 = std::f64::consts::FRAC_PI_4;
#[allow(clippy::excessive_precision)]
const ATAN_1_LO: f64 = 3.061_616_997_868_383_017_93e-17;
/// π − `PI` rounded (fdlibm's `pi_lo`).
#[allow(clippy::excessive_precision)]
const PI_LO: f64 = 1.224_646_799_147_353_177_2e-16;

/// `atan2(y[k], x[k])` \[rad\] of three pairs at once, without branches (so the compiler can
/// vectorise it): `t = min(|x|, |y|) / max(|x|, |y|)`, then fdlibm's polynomial on `t ≤ 7/16` or
/// on `(t − 1)/(t + 1)` about atan(1) above, then the octant from the signs and the swap. Within
/// 2 ulp of the platform's `atan2` for finite inputs (tested), signed zeros included; a NaN
/// input gives NaN.
pub fn atan2_3(y: [f64; 3], x: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|k| {
        let (ax, ay) = (x[k].abs(), y[k].abs());
        let swap = ay > ax;
        let (num, den) = if swap { (ax, ay) } else { (ay, ax) };
        let t = if den == 0.0 { 0.0 } else { num / den };
        let above = t > 7.0 / 16.0;
        let u = if above { (t - 1.0) / (t + 1.0) } else { t };
        let z = u * u;
        let w = z * z;
        let s1 = z
            * (ATAN_T[0]
                + w * (ATAN_T[2] + w * (ATAN_T[4] + w * (ATAN_T[6] + w * (ATAN_T[8] + w * ATAN_T[10])))));
        let s2 = w * (ATAN_T[1] + w * (ATAN_T[3] + w * (ATAN_T[5] + w * (ATAN_T[7] + w * ATAN_T[9]))));
        // atan(t) in [0, π/4].
        let a = if above { ATAN_1_HI - ((u * (s1 + s2) - ATAN_1_LO) - u) } else { u - u * (s1 + s2) };
        // π/2 − a, then π − a, with π's low parts.
        let a = if swap { (2.0 * ATAN_1_HI - a) + 2.0 * ATAN_1_LO } else { a };
        let a = if x[k].is_sign_negative() { (std::f64::consts::PI - a) + PI_LO } else { a };
        let a = if x[k].is_nan() || y[k].is_nan() { f64::NAN } else { a };
        a.copysign(y[k])
    })
}

/// The unit quaternion `[x, y, z, w]` (scalar last, `w >= 0`) of a rotation matrix.
pub fn quaternion_xyzw(r: &Mat3) -> [f64; 4] {
    let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*r));
    let c = q.coords; // [i, j, k, w]
    let s = if c[3] < 0.0 { -1.0 } else { 1.0 };
    [s * c[0], s * c[1], s * c[2], s * c[3]]
}

/// The rotation of a unit quaternion given scalar last `[x, y, z, w]`.
pub fn rotation_from_quaternion_xyzw(q: [f64; 4]) -> Mat3 {
    let uq = UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q[3], q[0], q[1], q[2]));
    uq.to_rotation_matrix().into_inner()
}

/// The rotation vector (axis × angle, angle in \[0, π\]) of a rotation matrix \[rad\].
pub fn rotation_vector(r: &Mat3) -> Vec3 {
    Rotation3::from_matrix_unchecked(*r).scaled_axis()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn atan2_3_is_the_platform_atan2_within_2_ulp() {
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let mut worst = 0.0f64;
        for i in 0..300_000 {
            let scale = [1.0, 1e-3, 1e-12, 1e3][i % 4];
            let y = [next(), next() * scale, next() * 1e-9];
            let x = [next() * scale, next(), next()];
            let ours = atan2_3(y, x);
            for k in 0..3 {
                let theirs = y[k].atan2(x[k]);
                let ulp = (theirs.abs().max(f64::MIN_POSITIVE) * f64::EPSILON).max(f64::from_bits(1));
                worst = worst.max((ours[k] - theirs).abs() / ulp);
                assert!(
                    (ours[k] - theirs).abs() <= 2.0 * ulp,
                    "atan2({}, {}): {} vs {}",
                    y[k],
                    x[k],
                    ours[k],
                    theirs
                );
            }
        }
        assert!(worst <= 2.0, "{worst}");
        let (z, nz) = (0.0f64, -0.0f64);
        for (y, x) in
            [(z, z), (nz, z), (z, nz), (nz, nz), (1.0, z), (-1.0, nz), (z, -1.0), (nz, -1.0), (1.0, 1.0)]
        {
            let (ours, theirs) = (atan2_3([y, y, y], [x, x, x])[0], y.atan2(x));
            assert_eq!(ours.is_sign_negative(), theirs.is_sign_negative(), "atan2({y}, {x})");
            assert!(
                (ours - theirs).abs() <= theirs.abs() * f64::EPSILON,
                "atan2({y}, {x}): {ours} vs {theirs}"
            );
        }
        assert!(atan2_3([f64::NAN, 1.0, 0.0], [1.0, f64::NAN, 0.0])[..2].iter().all(|a| a.is_nan()));
    }

    #[test]
    fn rpy_round_trip() {
        for &(r, p, y) in &[(0.1, -0.4, 2.0), (-2.5, 1.2, -0.3), (0.0, 0.0, 0.0), (3.0, -1.5, 1.0)] {
            let m = rotation_from_rpy(r, p, y);
            let [r2, p2, y2] = rpy_from_rotation(&m);
            let m2 = rotation_from_rpy(r2, p2, y2);
            assert!((m - m2).abs().max() < 1e-12, "{r} {p} {y}");
        }
    }

    #[test]
    fn gimbal_lock_rpy_reproduces_rotation() {
        let m = rotation_from_rpy(0.7, std::f64::consts::FRAC_PI_2, -0.2);
        let [r2, p2, y2] = rpy_from_rotation(&m);
        assert!((m - rotation_from_rpy(r2, p2, y2)).abs().max() < 1e-9);
    }

    #[test]
    fn quaternion_round_trip_and_sign() {
        let m = rotation_from_rpy(0.3, -2.0, 2.9);
        let q = quaternion_xyzw(&m);
        assert!(q[3] >= 0.0);
        assert!((rotation_from_quaternion_xyzw(q) - m).abs().max() < 1e-12);
    }

    #[test]
    fn then_rot_z_matches_matrix_product() {
        let x = Se3::from_xyz_rpy([0.1, 0.2, 0.3], [0.4, 0.5, 0.6]);
        let (s, c) = 0.77f64.sin_cos();
        let a = x.then_rot_z(s, c);
        let b = x * Se3::rot_z(0.77);
        assert!((a.rotation - b.rotation).abs().max() < 1e-15);
        assert_eq!(a.translation, b.translation);
    }

    #[test]
    fn inverse_composes_to_identity() {
        let x = Se3::from_xyz_rpy([0.1, -0.2, 0.3], [1.4, -0.5, 0.6]);
        let i = x * x.inverse();
        assert!((i.rotation - Mat3::identity()).abs().max() < 1e-15);
        assert!(i.translation.norm() < 1e-15);
    }
}
