//! Spatial (6-D) vector algebra on pairs of 3-vectors (Featherstone 2008, ch. 2).
//!
//! A spatial vector is stored as its angular and linear parts, never as a 6×6 product:
//!
//! | type | angular part | linear part | Featherstone |
//! |---|---|---|---|
//! | [`Motion`] | angular velocity ω | velocity of the body point at the frame origin | §2.2, eq. 2.3 |
//! | [`Force`] | moment about the frame origin n | force f | §2.3, eq. 2.6 |
//!
//! A transform is a [`Se3`] `x_parent_child` (the pose of the child frame in the parent frame:
//! rotation `R`, origin `p`). [`Se3Ext::motion_to_child`] is Featherstone's `X` (eq. 2.24, a
//! motion of the parent frame expressed in the child frame), [`Se3Ext::force_to_parent`] is
//! `ᴾX*_C` (eq. 2.25, a child-frame force expressed in the parent frame).
//!
//! [`RigidInertia`] is a rigid body's spatial inertia (eq. 2.63) held as mass, first moment
//! `h = m c` and rotational inertia about the frame origin `I_O = I_C − m [c]×²` (ten numbers);
//! [`ArticulatedInertia`] is a general symmetric 6×6 inertia (ch. 7) held as three 3×3 blocks.
//!
//! Every joint of a Baxter arm turns about its own +z, so its motion subspace is `S = [e_z; 0]`
//! (eq. 4.9's revolute joint): `S q̇` is a [`Motion`] with only `ω_z`, and `Sᵀ f` is `n_z`.

use crate::math::{Mat3, Se3, Vec3};

/// A spatial motion vector (velocity, acceleration) in some frame \[rad/s, m/s or /s²\].
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Motion {
    /// Angular part ω.
    pub angular: Vec3,
    /// Linear part: the velocity of the body point at the frame origin.
    pub linear: Vec3,
}

/// A spatial force vector in some frame \[N·m, N\] (or a momentum \[kg·m²/s, kg·m/s\]).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Force {
    /// Moment about the frame origin.
    pub angular: Vec3,
    /// Force.
    pub linear: Vec3,
}

impl Motion {
    /// The zero motion.
    #[inline(always)]
    pub fn zero() -> Self {
        Self { angular: Vec3::zeros(), linear: Vec3::zeros() }
    }

    /// A pure rotation rate `w` about the frame's z axis, `S q̇` for a revolute-z joint.
    #[inline(always)]
    pub fn about_z(w: f64) -> Self {
        Self { angular: Vec3::new(0.0, 0.0, w), linear: Vec3::zeros() }
    }

    /// `self × (e_z w, 0)`: the motion cross product (eq. 2.31) with a rotation about z.
    #[inline(always)]
    pub fn cross_z(&self, w: f64) -> Motion {
        Motion {
            angular: Vec3::new(self.angular.y * w, -self.angular.x * w, 0.0),
            linear: Vec3::new(self.linear.y * w, -self.linear.x * w, 0.0),
        }
    }

    /// `self × m`: the motion cross product (eq. 2.31).
    #[inline(always)]
    pub fn cross_motion(&self, m: &Motion) -> Motion {
        Motion {
            angular: self.angular.cross(&m.angular),
            linear: self.angular.cross(&m.linear) + self.linear.cross(&m.angular),
        }
    }

    /// `self ×* f`: the force cross product (eq. 2.32).
    #[inline(always)]
    pub fn cross_force(&self, f: &Force) -> Force {
        Force {
            angular: self.angular.cross(&f.angular) + self.linear.cross(&f.linear),
            linear: self.angular.cross(&f.linear),
        }
    }

    /// The scalar product `selfᵀ f` (power, eq. 2.9).
    #[inline(always)]
    pub fn dot(&self, f: &Force) -> f64 {
        self.angular.dot(&f.angular) + self.linear.dot(&f.linear)
    }
}

impl std::ops::Add for Motion {
    type Output = Motion;
    #[inline(always)]
    fn add(self, o: Motion) -> Motion {
        Motion { angular: self.angular + o.angular, linear: self.linear + o.linear }
    }
}

impl std::ops::AddAssign for Force {
    #[inline(always)]
    fn add_assign(&mut self, o: Force) {
        self.angular += o.angular;
        self.linear += o.linear;
    }
}

impl std::ops::Add for Force {
    type Output = Force;
    #[inline(always)]
    fn add(self, o: Force) -> Force {
        Force { angular: self.angular + o.angular, linear: self.linear + o.linear }
    }
}

impl std::ops::Sub for Force {
    type Output = Force;
    #[inline(always)]
    fn sub(self, o: Force) -> Force {
        Force { angular: self.angular - o.angular, linear: self.linear - o.linear }
    }
}

impl std::ops::Mul<f64> for Force {
    type Output = Force;
    #[inline(always)]
    fn mul(self, s: f64) -> Force {
        Force { angular: self.angular * s, linear: self.linear * s }
    }
}

/// Spatial transforms of motions and forces by a pose `x_parent_child` (eq. 2.24–2.25).
pub trait Se3Ext {
    /// A motion given in the parent frame, expressed in the child frame:
    /// `ω' = Rᵀ ω`, `v' = Rᵀ (v + ω × p)`.
    fn motion_to_child(&self, m: &Motion) -> Motion;
    /// A force given in the child frame, expressed in the parent frame:
    /// `f' = R f`, `n' = R n + p × f'`.
    fn force_to_parent(&self, f: &Force) -> Force;
    /// A motion given in the child frame, expressed in the parent frame:
    /// `ω' = R ω`, `v' = R v + p × ω'`.
    fn motion_to_parent(&self, m: &Motion) -> Motion;
    /// Only `n'_z` of [`Se3Ext::force_to_parent`]: `(R n)_z + p_x (R f)_y − p_y (R f)_x`.
    fn force_to_parent_nz(&self, f: &Force) -> f64;
}

impl Se3Ext for Se3 {
    #[inline(always)]
    fn motion_to_child(&self, m: &Motion) -> Motion {
        let rt = self.rotation.transpose();
        Motion { angular: rt * m.angular, linear: rt * (m.linear + m.angular.cross(&self.translation)) }
    }

    #[inline(always)]
    fn force_to_parent(&self, f: &Force) -> Force {
        let linear = self.rotation * f.linear;
        Force { angular: self.rotation * f.angular + self.translation.cross(&linear), linear }
    }

    #[inline(always)]
    fn motion_to_parent(&self, m: &Motion) -> Motion {
        let angular = self.rotation * m.angular;
        Motion { angular, linear: self.rotation * m.linear + self.translation.cross(&angular) }
    }

    #[inline(always)]
    fn force_to_parent_nz(&self, f: &Force) -> f64 {
        let r = &self.rotation;
        let p = &self.translation;
        let fx = r.row(0).transpose().dot(&f.linear);
        let fy = r.row(1).transpose().dot(&f.linear);
        r.row(2).transpose().dot(&f.angular) + p.x * fy - p.y * fx
    }
}

/// `[a]×`, the cross-product matrix: `[a]× b = a × b`.
#[inline(always)]
pub fn skew(a: &Vec3) -> Mat3 {
    Mat3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

/// `R S Rᵀ` for a symmetric `S`, computing only the upper triangle.
#[inline(always)]
pub fn rotate_symmetric(r: &Mat3, s: &Mat3) -> Mat3 {
    let rs = r * s;
    let mut out = Mat3::zeros();
    for i in 0..3 {
        for j in i..3 {
            let v = rs[(i, 0)] * r[(j, 0)] + rs[(i, 1)] * r[(j, 1)] + rs[(i, 2)] * r[(j, 2)];
            out[(i, j)] = v;
            out[(j, i)] = v;
        }
    }
    out
}

/// A rigid body's spatial inertia about a frame's origin (eq. 2.63), in that frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidInertia {
    /// Mass \[kg\].
    pub mass: f64,
    /// First moment of mass `h = m c` (c the centre of mass in the frame) \[kg·m\].
    pub h: Vec3,
    /// Rotational inertia about the frame origin, `I_C − m [c]×²` \[kg·m²\].
    pub i_o: Mat3,
}

impl RigidInertia {
    /// No mass.
    pub fn zero() -> Self {
        Self { mass: 0.0, h: Vec3::zeros(), i_o: Mat3::zeros() }
    }

    /// From mass \[kg\], centre of mass `c` \[m\] and rotational inertia about it \[kg·m²\].
    pub fn from_com(mass: f64, c: &Vec3, i_c: &Mat3) -> Self {
        let sc = skew(c);
        Self { mass, h: c * mass, i_o: i_c - sc * sc * mass }
    }

    /// `I v`: the momentum of the body moving with `v` (eq. 2.62).
    /// `n = I_O ω + h × v`, `f = m v − h × ω`.
    #[inline(always)]
    pub fn mul_motion(&self, v: &Motion) -> Force {
        Force {
            angular: self.i_o * v.angular + self.h.cross(&v.linear),
            linear: v.linear * self.mass - self.h.cross(&v.angular),
        }
    }

    /// `I (e_z, 0)`: the momentum of a unit rotation about the frame's z axis (`I S`).
    #[inline(always)]
    pub fn mul_z(&self) -> Force {
        Force { angular: self.i_o.column(2).into(), linear: Vec3::new(-self.h.y, self.h.x, 0.0) }
    }

    /// The inertia expressed in the parent frame of `x_parent_child` (eq. 2.66):
    /// `h' = R h + m p`, `I_O' = R I_O Rᵀ − w pᵀ − p wᵀ + 2 (w·p) 1` with `w = R h + m p / 2`.
    #[inline(always)]
    pub fn to_parent(&self, x: &Se3) -> RigidInertia {
        let p = &x.translation;
        let u = x.rotation * self.h;
        let w = u + p * (0.5 * self.mass);
        let mut i_o = rotate_symmetric(&x.rotation, &self.i_o);
        let wp2 = 2.0 * w.dot(p);
        for i in 0..3 {
            for j in i..3 {
                let d = w[i] * p[j] + p[i] * w[j];
                let v = i_o[(i, j)] - d + if i == j { wp2 } else { 0.0 };
                i_o[(i, j)] = v;
                i_o[(j, i)] = v;
            }
        }
        RigidInertia { mass: self.mass, h: u + p * self.mass, i_o }
    }
}

impl RigidInertia {
    /// Only the `(2, 2)` entry of [`RigidInertia::to_parent`]'s `I_O'`:
    /// `r₂ᵀ I_O r₂ − 2 w_z p_z + 2 w·p` with `r₂` the third row of `R`.
    #[inline(always)]
    pub fn to_parent_izz(&self, x: &Se3) -> f64 {
        let p = &x.translation;
        let w = x.rotation * self.h + p * (0.5 * self.mass);
        let r2: Vec3 = x.rotation.row(2).transpose();
        r2.dot(&(self.i_o * r2)) - 2.0 * w.z * p.z + 2.0 * w.dot(p)
    }
}

impl std::ops::AddAssign for RigidInertia {
    #[inline(always)]
    fn add_assign(&mut self, o: RigidInertia) {
        self.mass += o.mass;
        self.h += o.h;
        self.i_o += o.i_o;
    }
}

/// A symmetric 6×6 articulated-body inertia (Featherstone 2008, §7.1) in 3×3 blocks:
/// `n = A ω + B v`, `f = Bᵀ ω + C v`, with `A` and `C` symmetric.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArticulatedInertia {
    /// Angular–angular block \[kg·m²\].
    pub a: Mat3,
    /// Angular–linear block \[kg·m\].
    pub b: Mat3,
    /// Linear–linear block \[kg\].
    pub c: Mat3,
}

impl ArticulatedInertia {
    /// A rigid body's inertia as a 6×6 block matrix: `A = I_O`, `B = [h]×`, `C = m 1`.
    #[inline(always)]
    pub fn from_rigid(i: &RigidInertia) -> Self {
        Self { a: i.i_o, b: skew(&i.h), c: Mat3::identity() * i.mass }
    }

    /// `I v`.
    #[inline(always)]
    pub fn mul_motion(&self, v: &Motion) -> Force {
        Force {
            angular: self.a * v.angular + self.b * v.linear,
            linear: self.b.tr_mul(&v.angular) + self.c * v.linear,
        }
    }

    /// `I (e_z, 0)`, the column `U = I S` of eq. 7.43.
    #[inline(always)]
    pub fn mul_z(&self) -> Force {
        Force { angular: self.a.column(2).into(), linear: self.b.row(2).transpose() }
    }

    /// `I − u uᵀ / d` for `u` = `I S` (eq. 7.47's `I^a`).
    #[inline(always)]
    pub fn minus_rank_one(&self, u: &Force, inv_d: f64) -> ArticulatedInertia {
        let un = u.angular * inv_d;
        let uf = u.linear * inv_d;
        ArticulatedInertia {
            a: self.a - un * u.angular.transpose(),
            b: self.b - un * u.linear.transpose(),
            c: self.c - uf * u.linear.transpose(),
        }
    }

    /// The inertia expressed in the parent frame of `x_parent_child`, `X* I X⁻¹` (eq. 2.66
    /// for a general inertia). With `A₁, B₁, C₁` the blocks rotated by `R`:
    /// `C' = C₁`, `B' = B₁ + [p]× C₁`, `A' = A₁ − B' [p]× + [p]× B₁ᵀ`.
    #[inline(always)]
    pub fn to_parent(&self, x: &Se3) -> ArticulatedInertia {
        let r = &x.rotation;
        let a1 = rotate_symmetric(r, &self.a);
        let b1 = r * self.b * r.transpose();
        let c1 = rotate_symmetric(r, &self.c);
        let px = skew(&x.translation);
        let b = b1 + px * c1;
        let mut a = a1 - b * px + px * b1.transpose();
        // Keep A exactly symmetric.
        for i in 0..3 {
            for j in (i + 1)..3 {
                let v = 0.5 * (a[(i, j)] + a[(j, i)]);
                a[(i, j)] = v;
                a[(j, i)] = v;
            }
        }
        ArticulatedInertia { a, b, c: c1 }
    }
}

impl std::ops::AddAssign for ArticulatedInertia {
    #[inline(always)]
    fn add_assign(&mut self, o: ArticulatedInertia) {
        self.a += o.a;
        self.b += o.b;
        self.c += o.c;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{SMatrix, SVector};

    type M6 = SMatrix<f64, 6, 6>;
    type V6 = SVector<f64, 6>;

    fn x_motion(x: &Se3) -> M6 {
        // Plücker transform of motions child → parent, (ω, v) ordering.
        let mut m = M6::zeros();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&x.rotation);
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&x.rotation);
        m.fixed_view_mut::<3, 3>(3, 0).copy_from(&(skew(&x.translation) * x.rotation));
        m
    }

    fn m6(i: &ArticulatedInertia) -> M6 {
        let mut m = M6::zeros();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&i.a);
        m.fixed_view_mut::<3, 3>(0, 3).copy_from(&i.b);
        m.fixed_view_mut::<3, 3>(3, 0).copy_from(&i.b.transpose());
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&i.c);
        m
    }

    fn sample() -> (Se3, RigidInertia, Motion) {
        let x = Se3::from_xyz_rpy([0.1, -0.3, 0.25], [0.4, -1.1, 2.0]);
        let i_c = Mat3::new(0.05, 0.001, 0.006, 0.001, 0.04, 0.0008, 0.006, 0.0008, 0.035);
        let inertia = RigidInertia::from_com(3.2, &Vec3::new(0.02, -0.01, 0.19), &i_c);
        let v = Motion { angular: Vec3::new(0.3, -1.2, 0.7), linear: Vec3::new(-0.4, 0.2, 1.5) };
        (x, inertia, v)
    }

    fn v6(m: &Motion) -> V6 {
        V6::new(m.angular.x, m.angular.y, m.angular.z, m.linear.x, m.linear.y, m.linear.z)
    }

    #[test]
    fn motion_transforms_are_the_plucker_matrices() {
        let (x, _, v) = sample();
        let up = x.motion_to_parent(&v);
        assert!((v6(&up) - x_motion(&x) * v6(&v)).norm() < 1e-14);
        let back = x.motion_to_child(&up);
        assert!((v6(&back) - v6(&v)).norm() < 1e-14);
    }

    #[test]
    fn force_transform_preserves_power() {
        let (x, inertia, v) = sample();
        let f = inertia.mul_motion(&v);
        let w = Motion { angular: Vec3::new(1.0, 2.0, -0.5), linear: Vec3::new(0.1, 0.0, 0.3) };
        let p_child = w.dot(&f);
        let p_parent = x.motion_to_parent(&w).dot(&x.force_to_parent(&f));
        assert!((x.force_to_parent_nz(&f) - x.force_to_parent(&f).angular.z).abs() < 1e-15);
        assert!((p_child - p_parent).abs() < 1e-13);
    }

    #[test]
    fn rigid_and_articulated_transforms_agree_with_congruence() {
        let (x, inertia, v) = sample();
        let xm = x_motion(&x);
        let xinv = xm.try_inverse().unwrap();
        let expected = xinv.transpose() * m6(&ArticulatedInertia::from_rigid(&inertia)) * xinv;
        let rigid = ArticulatedInertia::from_rigid(&inertia.to_parent(&x));
        assert!((m6(&rigid) - expected).norm() < 1e-13);
        assert!((inertia.to_parent_izz(&x) - expected[(2, 2)]).abs() < 1e-14);
        let art = ArticulatedInertia::from_rigid(&inertia).to_parent(&x);
        assert!((m6(&art) - expected).norm() < 1e-13);
        // I v transforms as a force.
        let f_parent = inertia.to_parent(&x).mul_motion(&x.motion_to_parent(&v));
        let f_expected = x.force_to_parent(&inertia.mul_motion(&v));
        assert!((f_parent - f_expected).angular.norm() + (f_parent - f_expected).linear.norm() < 1e-13);
    }

    #[test]
    fn z_columns_and_cross_products() {
        let (_, inertia, v) = sample();
        let f = inertia.mul_z();
        let g = inertia.mul_motion(&Motion::about_z(1.0));
        assert!((f - g).angular.norm() + (f - g).linear.norm() < 1e-15);
        let a = ArticulatedInertia::from_rigid(&inertia);
        let fa = a.mul_z();
        assert!((fa - g).angular.norm() + (fa - g).linear.norm() < 1e-15);
        let c1 = v.cross_z(0.7);
        let c2 = v.cross_motion(&Motion::about_z(0.7));
        assert!((v6(&c1) - v6(&c2)).norm() < 1e-15);
        // v ×* (I v) is orthogonal to v (no power).
        assert!(v.dot(&v.cross_force(&inertia.mul_motion(&v))).abs() < 1e-13);
    }
}
