//! Synthetic arms and measurements, for tests, examples and benchmarks: a seeded generator of
//! perturbed geometries and noisy measurements.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::{Geometry, Measurement};
use crate::math::{Se3, Vec3};
use crate::model::{JointLimit, JointVector, N_JOINTS};

/// A seeded source of uniform and normal numbers.
pub struct Source(ChaCha8Rng);

impl Source {
    /// A source seeded with `seed`.
    pub fn new(seed: u64) -> Source {
        Source(ChaCha8Rng::seed_from_u64(seed))
    }

    /// Uniform in `[-h, h]`.
    pub fn within(&mut self, h: f64) -> f64 {
        self.0.random_range(-h..=h)
    }

    /// Standard normal (Box–Muller).
    pub fn normal(&mut self) -> f64 {
        let u: f64 = self.0.random_range(f64::MIN_POSITIVE..1.0);
        let v: f64 = self.0.random_range(0.0..1.0);
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    }

    /// A pose uniform in the middle `share` of every joint range.
    pub fn pose(&mut self, limits: &[JointLimit; N_JOINTS], share: f64) -> JointVector {
        std::array::from_fn(|k| {
            let l = limits[k];
            let h = 0.5 * share * (l.upper - l.lower);
            l.mid() + self.within(h)
        })
    }
}

fn nudge(x: &Se3, src: &mut Source, angle: f64, length: f64) -> Se3 {
    let d = Se3::from_xyz_rpy(
        [src.within(length), src.within(length), src.within(length)],
        [src.within(angle), src.within(angle), src.within(angle)],
    );
    *x * d
}

/// `g` with every encoder offset changed by up to `angle` \[rad\] and, when `lengths`, every
/// joint origin, the hand and the mount moved by up to `length` \[m\] and turned by up to
/// `angle` on each axis.
pub fn perturbed(g: &Geometry, src: &mut Source, angle: f64, length: f64, lengths: bool) -> Geometry {
    let mut out = *g;
    for k in 0..N_JOINTS {
        out.joint_offsets[k] += src.within(angle);
    }
    if lengths {
        for k in 0..N_JOINTS {
            out.x_parent_joint[k] = nudge(&out.x_parent_joint[k], src, angle, length);
        }
        out.x_w2_hand.translation += Vec3::new(src.within(length), src.within(length), src.within(length));
    }
    out
}

/// Measurements of the point `p_hand_point` on the arm `truth` at `poses`, in the frame
/// `x_frame_base`, with normal noise of `sigma` \[m\] on each coordinate.
pub fn measure(
    truth: &Geometry,
    p_hand_point: &Vec3,
    x_frame_base: &Se3,
    poses: &[JointVector],
    sigma: f64,
    src: &mut Source,
) -> Vec<Measurement> {
    let chain = truth.chain();
    poses
        .iter()
        .map(|q| {
            let p = x_frame_base
                .transform_point(&crate::kinematics::fk::hand_pose(&chain, q).transform_point(p_hand_point));
            let noise = Vec3::new(src.normal(), src.normal(), src.normal()) * sigma;
            Measurement { q: *q, p_frame_point: p + noise }
        })
        .collect()
}
