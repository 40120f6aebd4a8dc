//! Kinematic calibration: from measured positions of a point on the hand, estimate the arm's
//! kinematic errors (Hollerbach and Wampler 1996; Mooring, Roth and Driels 1991).
//!
//! ## The model
//!
//! An arm's geometry ([`Geometry`]) is its mount pose in the base frame, the seven joint
//! placements (`x_parent_joint[k]`: joint `k` at `q_k = 0` in joint `k-1`'s frame, `k = 0` in
//! the mount frame, the URDF's joint origins), the hand's placement in the W2 frame and seven
//! encoder offsets (the true joint angle is the reading plus the offset). A measurement is the
//! position of a point rigidly attached to the hand (`p_hand_point`, given or estimated) in the
//! base frame, or in a tracker's frame whose pose `x_tracker_base` is estimated too.
//!
//! ## The parameters
//!
//! Every unknown ([`Param`]) is a small change of one of these numbers: an offset, a joint
//! origin's translation along or rotation about an axis of its parent frame (the rotation is
//! about the joint's origin), the hand's translation, the mount's translation or rotation (base
//! axes), the point's coordinates, the tracker pose. A parameter set asks for too many on
//! purpose (a length along a joint axis moves nothing that the next origin cannot move):
//! [`reduce`] keeps a minimal, complete set by Gram–Schmidt on the identification Jacobian of a
//! fixed spread of poses, in a priority order (tracker, point, offsets, mount, hand, origins), and
//! says which kept parameters each dropped one turns into.
//!
//! ## The fit
//!
//! Gauss–Newton on the stacked residuals `p_measured − p_predicted` (m), with the analytic
//! identification Jacobian ([`jacobian_row`]: a translation along `u` moves the point by `u`, a
//! rotation about the axis `u` through `c` by `u × (p − c)`), columns scaled to unit norm, solved
//! by a QR of the tall Jacobian then an SVD of its triangle (directions whose singular value is
//! below [`RANK_RATIO`] of the largest are left alone: the data do not identify them). A step that
//! raises the cost is halved. The Huber loss is iteratively reweighted least squares on each
//! measurement's residual length. Standard errors come from the residual variance and
//! `(JᵀWJ)⁻¹` on the identified directions.

pub mod design;
pub mod export;
mod redundancy;
pub mod synthetic;

pub use redundancy::{Reduced, Redundant, reduce, spread_poses};

use nalgebra::{DMatrix, DVector, Rotation3};

use crate::kinematics::fk::joint_frames;
use crate::math::{Mat3, Se3, Vec3};
use crate::model::{Arm, Chain, JOINT_NAMES, JointLimit, JointVector, KinematicModel, N_JOINTS};

/// Directions of the scaled identification Jacobian whose singular value is below this share of
/// the largest are not identified by the data.
pub const RANK_RATIO: f64 = 1e-6;

/// A parameter whose column keeps less than this share of its length once projected off the
/// columns kept before it is structurally redundant ([`reduce`]).
pub const REDUNDANT_RATIO: f64 = 1e-2;

/// The poses [`reduce`] decides redundancy on.
const DESIGN_POSES: usize = 40;

/// An arm's kinematic geometry, as calibrated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Geometry {
    /// The `<arm>_arm_mount` frame in the base frame.
    pub x_base_mount: Se3,
    /// Joint `k`'s frame at `q_k = 0` in joint `k-1`'s frame (`k = 0`: in the mount frame).
    pub x_parent_joint: [Se3; N_JOINTS],
    /// The hand frame in the W2 joint frame.
    pub x_w2_hand: Se3,
    /// Encoder offsets \[rad\]: the joint angle is the reading plus the offset.
    pub joint_offsets: JointVector,
}

impl Geometry {
    /// The geometry of `arm`'s kinematic `model`, with no offsets.
    pub fn of_arm(arm: &Arm, model: KinematicModel) -> Geometry {
        let chain = arm.chain(model);
        let mut x_parent_joint = chain.x_parent_joint;
        x_parent_joint[0] = arm.x_base_mount.inverse() * chain.x_parent_joint[0];
        Geometry {
            x_base_mount: arm.x_base_mount,
            x_parent_joint,
            x_w2_hand: chain.x_w2_hand,
            joint_offsets: [0.0; N_JOINTS],
        }
    }

    /// The chain in the base frame, offsets folded into the joint placements
    /// (`x_parent_joint[k] · Rz(offset_k)`, exact: both turn about the joint's z).
    pub fn chain(&self) -> Chain {
        let mut x: [Se3; N_JOINTS] =
            std::array::from_fn(|k| self.x_parent_joint[k] * Se3::rot_z(self.joint_offsets[k]));
        x[0] = self.x_base_mount * x[0];
        Chain { x_parent_joint: x, x_w2_hand: self.x_w2_hand }
    }

    /// `arm` with this geometry (both kinematic models become it; limits and inertias stay).
    pub fn apply_to(&self, arm: &Arm) -> Arm {
        let mut a = arm.clone();
        let chain = self.chain();
        a.x_base_mount = self.x_base_mount;
        a.x_mount_shoulder = self.x_parent_joint[0] * Se3::rot_z(self.joint_offsets[0]);
        a.urdf_chain = chain;
        a.dh_chain = chain;
        a
    }
}

/// One unknown of a calibration. Components `0..3` are translations along x, y, z \[m\],
/// `3..6` rotations about x, y, z \[rad\].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Param {
    /// Joint `k`'s encoder offset \[rad\].
    Offset(usize),
    /// Joint `k`'s origin in its parent frame (translation, or rotation about the joint's origin
    /// with the parent's axes).
    Origin(usize, usize),
    /// The hand's translation in the W2 frame (components `0..3`).
    Hand(usize),
    /// The arm mount's pose in the base frame (rotation about the mount's origin).
    Mount(usize),
    /// The measured point in the hand frame (components `0..3`).
    Point(usize),
    /// The tracker frame's pose relative to the base (`x_tracker_base`, rotation about the
    /// tracker's origin, tracker axes).
    Tracker(usize),
}

const AXES: [&str; 6] = ["x", "y", "z", "rx", "ry", "rz"];

impl Param {
    /// The parameter's name in answers: `s1_offset`, `e0_origin_x`, `w1_origin_ry`, `hand_z`,
    /// `mount_rz`, `point_x`, `tracker_x`.
    pub fn name(&self) -> String {
        match *self {
            Param::Offset(k) => format!("{}_offset", JOINT_NAMES[k]),
            Param::Origin(k, a) => format!("{}_origin_{}", JOINT_NAMES[k], AXES[a]),
            Param::Hand(a) => format!("hand_{}", AXES[a]),
            Param::Mount(a) => format!("mount_{}", AXES[a]),
            Param::Point(a) => format!("point_{}", AXES[a]),
            Param::Tracker(a) => format!("tracker_{}", AXES[a]),
        }
    }

    /// The parameter in words, for reasons: "w2's offset", "the point's x".
    pub fn words(&self) -> String {
        let what = |a: usize| {
            if a < 3 { format!("{} position", AXES[a]) } else { format!("rotation about {}", &AXES[a][1..]) }
        };
        match *self {
            Param::Offset(k) => format!("{}'s offset", JOINT_NAMES[k]),
            Param::Origin(k, a) => format!("{}'s origin {}", JOINT_NAMES[k], what(a)),
            Param::Hand(a) => format!("the hand's {}", what(a)),
            Param::Mount(a) => format!("the mount's {}", what(a)),
            Param::Point(a) => format!("the point's {}", what(a)),
            Param::Tracker(a) => format!("the tracker's {}", what(a)),
        }
    }

    /// `"m"` or `"rad"`.
    pub fn unit(&self) -> &'static str {
        match *self {
            Param::Offset(_) => "rad",
            Param::Origin(_, a) | Param::Mount(a) | Param::Tracker(a) if a >= 3 => "rad",
            _ => "m",
        }
    }

    /// The joint the parameter belongs to, if any.
    pub fn joint(&self) -> Option<usize> {
        match *self {
            Param::Offset(k) | Param::Origin(k, _) => Some(k),
            _ => None,
        }
    }
}

/// What a calibration estimates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct ParameterSet {
    /// Every joint origin and the hand's position (besides the offsets, always estimated).
    pub kinematic: bool,
    /// The arm mount's pose.
    pub base: bool,
    /// The measured point (it is not given).
    pub point: bool,
    /// The tracker frame's pose (measurements are in it).
    pub tracker: bool,
}

impl ParameterSet {
    /// Every parameter asked for, in [`reduce`]'s priority order.
    pub fn candidates(&self) -> Vec<Param> {
        let mut out = Vec::new();
        if self.tracker {
            out.extend((0..6).map(Param::Tracker));
        }
        if self.point {
            out.extend((0..3).map(Param::Point));
        }
        out.extend((0..N_JOINTS).map(Param::Offset));
        if self.base {
            out.extend((0..6).map(Param::Mount));
        }
        if self.kinematic {
            out.extend((0..3).map(Param::Hand));
            for k in 0..N_JOINTS {
                out.extend((0..6).map(|a| Param::Origin(k, a)));
            }
        }
        out
    }
}

/// Everything estimated: the geometry, the point, the tracker pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Estimate {
    /// The arm's geometry.
    pub geometry: Geometry,
    /// The measured point in the hand frame \[m\].
    pub p_hand_point: Vec3,
    /// The measurement frame's pose relative to the base (the identity for the base frame).
    pub x_frame_base: Se3,
}

fn small_rotation(axis: usize, angle: f64) -> Mat3 {
    let mut w = Vec3::zeros();
    w[axis] = angle;
    *Rotation3::new(w).matrix()
}

impl Estimate {
    /// The point's predicted position in the measurement frame for joint readings `q` \[rad\].
    pub fn predict(&self, q: &JointVector) -> Vec3 {
        let chain = self.geometry.chain();
        let hand = crate::kinematics::fk::hand_pose(&chain, q);
        self.x_frame_base.transform_point(&hand.transform_point(&self.p_hand_point))
    }

    /// Changes parameter `p` by `delta` (m or rad), as [`jacobian_row`] differentiates it.
    pub fn apply(&mut self, p: Param, delta: f64) {
        let g = &mut self.geometry;
        let turn = |x: &mut Se3, a: usize, about_origin_of_parent: bool| {
            if a < 3 {
                x.translation[a] += delta;
            } else {
                let r = small_rotation(a - 3, delta);
                x.rotation = r * x.rotation;
                if about_origin_of_parent {
                    x.translation = r * x.translation;
                }
            }
        };
        match p {
            Param::Offset(k) => g.joint_offsets[k] += delta,
            Param::Origin(k, a) => turn(&mut g.x_parent_joint[k], a, false),
            Param::Hand(a) => g.x_w2_hand.translation[a] += delta,
            Param::Mount(a) => turn(&mut g.x_base_mount, a, false),
            Param::Point(a) => self.p_hand_point[a] += delta,
            Param::Tracker(a) => turn(&mut self.x_frame_base, a, true),
        }
    }
}

/// The predicted position in the measurement frame and its derivative with respect to each of
/// `params` (written into `row`: `row[j]` is the 3-vector of parameter `j`), for readings `q`.
pub fn jacobian_row(
    est: &Estimate,
    chain: &Chain,
    q: &JointVector,
    params: &[Param],
    row: &mut [Vec3],
) -> Vec3 {
    let f = joint_frames(chain, q);
    let hand = f.x_base_hand;
    let p = hand.transform_point(&est.p_hand_point);
    let r_fb = est.x_frame_base.rotation;
    let p_frame = est.x_frame_base.transform_point(&p);
    let mount = &est.geometry.x_base_mount;
    let rot = |u: Vec3, c: &Vec3| u.cross(&(p - c));
    for (j, param) in params.iter().enumerate() {
        let d_base = match *param {
            Param::Offset(k) => {
                rot(f.x_base_joint[k].rotation.column(2).into(), &f.x_base_joint[k].translation)
            }
            Param::Origin(k, a) => {
                let parent = if k == 0 { mount.rotation } else { f.x_base_joint[k - 1].rotation };
                if a < 3 {
                    parent.column(a).into()
                } else {
                    rot(parent.column(a - 3).into(), &f.x_base_joint[k].translation)
                }
            }
            Param::Hand(a) => f.x_base_joint[N_JOINTS - 1].rotation.column(a).into(),
            Param::Mount(a) => {
                if a < 3 {
                    Vec3::ith(a, 1.0)
                } else {
                    rot(Vec3::ith(a - 3, 1.0), &mount.translation)
                }
            }
            Param::Point(a) => hand.rotation.column(a).into(),
            Param::Tracker(a) => {
                row[j] = if a < 3 { Vec3::ith(a, 1.0) } else { Vec3::ith(a - 3, 1.0).cross(&p_frame) };
                continue;
            }
        };
        row[j] = r_fb * d_base;
    }
    p_frame
}

/// One measurement: joint readings and the point's measured position in the measurement frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measurement {
    /// Joint readings \[rad\].
    pub q: JointVector,
    /// The measured position \[m\].
    pub p_frame_point: Vec3,
}

/// The loss on each measurement's residual length `e` \[m\].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Loss {
    /// `e²`.
    Squared,
    /// Huber: `e²` up to `scale`, linear beyond.
    Huber {
        /// The kink \[m\].
        scale: f64,
    },
}

/// A combination of parameters the data cannot tell apart (a right singular vector of the
/// scaled identification Jacobian with a tiny singular value).
#[derive(Clone, Debug, PartialEq)]
pub struct Combination {
    /// The parameters taking part, with their share of the direction (scaled units).
    pub params: Vec<(Param, f64)>,
    /// The singular value relative to the largest.
    pub relative_singular_value: f64,
}

/// The result of [`fit`].
#[derive(Clone, Debug)]
pub struct Fit {
    /// The estimate after the fit.
    pub estimate: Estimate,
    /// The estimated parameters (the kept ones).
    pub params: Vec<Param>,
    /// Each parameter's change from the start \[m or rad\].
    pub change: Vec<f64>,
    /// Each parameter's standard error (`None`: not identified by the data).
    pub standard_error: Vec<Option<f64>>,
    /// Whether the data identify each parameter.
    pub identified: Vec<bool>,
    /// Directions the data do not identify.
    pub unidentified: Vec<Combination>,
    /// Residuals `measured − predicted` after the fit \[m\], one per measurement.
    pub residuals: Vec<Vec3>,
    /// The final IRLS weights (1 for the squared loss).
    pub weights: Vec<f64>,
    /// Singular values of the weighted, column-scaled identification Jacobian, largest first.
    pub singular_values: Vec<f64>,
    /// Their ratio, largest over smallest, when every direction is identified.
    pub condition_number: Option<f64>,
    /// Gauss–Newton iterations run.
    pub iterations: usize,
    /// Whether the steps became negligible before the iteration cap.
    pub converged: bool,
    /// The estimated standard deviation of one coordinate of a measurement \[m\].
    pub sigma: f64,
}

/// The weighted cost `Σ ρ(|r_i|)` of residuals.
fn cost(loss: Loss, residuals: &[Vec3]) -> f64 {
    residuals
        .iter()
        .map(|r| {
            let e = r.norm();
            match loss {
                Loss::Squared => e * e,
                Loss::Huber { scale } if e <= scale => e * e,
                Loss::Huber { scale } => 2.0 * scale * e - scale * scale,
            }
        })
        .sum()
}

fn weight(loss: Loss, e: f64) -> f64 {
    match loss {
        Loss::Huber { scale } if e > scale => scale / e,
        _ => 1.0,
    }
}

/// The residuals of `est` on `data`.
pub fn residuals(est: &Estimate, data: &[Measurement]) -> Vec<Vec3> {
    let chain = est.geometry.chain();
    data.iter()
        .map(|m| {
            let hand = crate::kinematics::fk::hand_pose(&chain, &m.q);
            m.p_frame_point - est.x_frame_base.transform_point(&hand.transform_point(&est.p_hand_point))
        })
        .collect()
}

/// A robust scale of residual lengths: the standard deviation of one coordinate, from the median
/// length (the median of a 3-D normal's length is 1.5382 σ).
pub fn robust_sigma(residuals: &[Vec3]) -> f64 {
    if residuals.is_empty() {
        return 0.0;
    }
    let mut e: Vec<f64> = residuals.iter().map(|r| r.norm()).collect();
    e.sort_by(f64::total_cmp);
    let n = e.len();
    let median = if n % 2 == 1 { e[n / 2] } else { 0.5 * (e[n / 2 - 1] + e[n / 2]) };
    median / 1.5382
}

/// The weighted, column-scaled Jacobian and residual vector, the column scales, at `est`.
struct Linear {
    j: DMatrix<f64>,
    r: DVector<f64>,
    scale: Vec<f64>,
}

fn linearise(est: &Estimate, data: &[Measurement], params: &[Param], weights: &[f64]) -> Linear {
    let chain = est.geometry.chain();
    let n = params.len();
    let mut j = DMatrix::<f64>::zeros(3 * data.len(), n);
    let mut r = DVector::<f64>::zeros(3 * data.len());
    let mut row = vec![Vec3::zeros(); n];
    for (i, m) in data.iter().enumerate() {
        let p = jacobian_row(est, &chain, &m.q, params, &mut row);
        let w = weights[i].sqrt();
        let res = (m.p_frame_point - p) * w;
        for a in 0..3 {
            r[3 * i + a] = res[a];
            for (c, d) in row.iter().enumerate() {
                j[(3 * i + a, c)] = d[a] * w;
            }
        }
    }
    let scale: Vec<f64> = (0..n)
        .map(|c| {
            let norm = j.column(c).norm();
            if norm > 0.0 { 1.0 / norm } else { 1.0 }
        })
        .collect();
    for c in 0..n {
        j.column_mut(c).scale_mut(scale[c]);
    }
    Linear { j, r, scale }
}

/// The SVD of the scaled Jacobian's triangle and the rotated residual, from a QR of the tall
/// Jacobian (same singular values and right vectors, a fraction of the work).
struct Decomposed {
    sigma: DVector<f64>,
    v: DMatrix<f64>,
    /// `Uᵀ Qᵀ r` (the residual in the left singular basis).
    utr: DVector<f64>,
}

fn decompose(lin: &Linear) -> Option<Decomposed> {
    let n = lin.j.ncols();
    let (rows, _) = lin.j.shape();
    let (tri, qtr) = if rows > n {
        let qr = lin.j.clone().qr();
        let mut qtr = lin.r.clone();
        qr.q_tr_mul(&mut qtr);
        (qr.r(), qtr.rows(0, n).into_owned())
    } else {
        (lin.j.clone(), lin.r.clone())
    };
    let svd = tri.try_svd(true, true, 1e-14, 500)?;
    let u = svd.u?;
    let v_t = svd.v_t?;
    let utr = u.transpose() * qtr;
    Some(Decomposed { sigma: svd.singular_values, v: v_t.transpose(), utr })
}

/// Why a fit could not run.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FitError {
    /// The SVD did not converge (never seen on finite input).
    #[error("the singular value decomposition did not converge")]
    Svd,
}

/// Fits `params` (started at `start`) to `data` under `loss`, at most `max_iterations`
/// Gauss–Newton steps.
pub fn fit(
    start: &Estimate,
    data: &[Measurement],
    params: &[Param],
    loss: Loss,
    max_iterations: usize,
) -> Result<Fit, FitError> {
    let n = params.len();
    let mut est = *start;
    let mut weights = vec![1.0; data.len()];
    let mut res = residuals(&est, data);
    let mut iterations = 0;
    let mut converged = false;
    let mut change = vec![0.0; n];
    while iterations < max_iterations {
        iterations += 1;
        for (w, r) in weights.iter_mut().zip(&res) {
            *w = weight(loss, r.norm());
        }
        let lin = linearise(&est, data, params, &weights);
        let d = decompose(&lin).ok_or(FitError::Svd)?;
        let smax = d.sigma.iter().cloned().fold(0.0, f64::max);
        let mut step_scaled = DVector::<f64>::zeros(n);
        for i in 0..d.sigma.len() {
            if d.sigma[i] > RANK_RATIO * smax {
                step_scaled.axpy(d.utr[i] / d.sigma[i], &d.v.column(i), 1.0);
            }
        }
        let step: Vec<f64> = (0..n).map(|c| step_scaled[c] * lin.scale[c]).collect();
        let before = cost(loss, &res);
        let mut t = 1.0;
        let mut accepted = false;
        for _ in 0..8 {
            let mut trial = est;
            for (p, s) in params.iter().zip(&step) {
                trial.apply(*p, t * s);
            }
            let trial_res = residuals(&trial, data);
            let after = cost(loss, &trial_res);
            if after <= before {
                let rel = (before - after).abs() / before.max(f64::MIN_POSITIVE);
                est = trial;
                res = trial_res;
                for (c, s) in change.iter_mut().zip(&step) {
                    *c += t * s;
                }
                accepted = true;
                // Converged: the step moves the model by far less than the noise.
                let moved: f64 = step_scaled.norm() * t;
                if rel < 1e-12 || moved < 1e-10 {
                    converged = true;
                }
                break;
            }
            t *= 0.5;
        }
        if !accepted || converged {
            converged = true;
            break;
        }
    }
    for (w, r) in weights.iter_mut().zip(&res) {
        *w = weight(loss, r.norm());
    }
    let lin = linearise(&est, data, params, &weights);
    let d = decompose(&lin).ok_or(FitError::Svd)?;
    let mut order: Vec<usize> = (0..d.sigma.len()).collect();
    order.sort_by(|&a, &b| d.sigma[b].total_cmp(&d.sigma[a]));
    let smax = order.first().map(|&i| d.sigma[i]).unwrap_or(0.0);
    let good: Vec<usize> =
        order.iter().copied().filter(|&i| d.sigma[i] > RANK_RATIO * smax && smax > 0.0).collect();
    let bad: Vec<usize> =
        order.iter().copied().filter(|&i| !(d.sigma[i] > RANK_RATIO * smax && smax > 0.0)).collect();
    let dof = (3 * data.len()).saturating_sub(good.len()).max(1);
    let weighted_sq: f64 = res.iter().zip(&weights).map(|(r, w)| w * r.norm_squared()).sum();
    let sigma = (weighted_sq / dof as f64).sqrt();
    let mut identified = vec![true; n];
    let mut unidentified = Vec::new();
    for &i in &bad {
        let v = d.v.column(i);
        let mut members: Vec<(Param, f64)> =
            (0..n).filter(|&c| v[c].abs() > 0.1).map(|c| (params[c], v[c])).collect();
        members.sort_by(|a, b| b.1.abs().total_cmp(&a.1.abs()));
        for c in 0..n {
            if v[c] * v[c] > 0.01 {
                identified[c] = false;
            }
        }
        unidentified.push(Combination {
            params: members,
            relative_singular_value: if smax > 0.0 { d.sigma[i] / smax } else { 0.0 },
        });
    }
    let standard_error = (0..n)
        .map(|c| {
            identified[c].then(|| {
                let var: f64 = good.iter().map(|&i| (d.v[(c, i)] / d.sigma[i]).powi(2)).sum();
                sigma * var.sqrt() * lin.scale[c]
            })
        })
        .collect();
    let singular_values: Vec<f64> = order.iter().map(|&i| d.sigma[i]).collect();
    let condition_number =
        (bad.is_empty() && !good.is_empty()).then(|| smax / d.sigma[*good.last().expect("non-empty")]);
    Ok(Fit {
        estimate: est,
        params: params.to_vec(),
        change,
        standard_error,
        identified,
        unidentified,
        residuals: res,
        weights,
        singular_values,
        condition_number,
        iterations,
        converged,
        sigma,
    })
}

/// The tracker pose that best maps `p_base` onto `p_frame` (Kabsch–Horn, least squares):
/// `p_frame ≈ x_frame_base · p_base`.
pub fn align(p_base: &[Vec3], p_frame: &[Vec3]) -> Se3 {
    let n = p_base.len().max(1) as f64;
    let cb: Vec3 = p_base.iter().sum::<Vec3>() / n;
    let cf: Vec3 = p_frame.iter().sum::<Vec3>() / n;
    let mut h = Mat3::zeros();
    for (b, f) in p_base.iter().zip(p_frame) {
        h += (f - cf) * (b - cb).transpose();
    }
    let svd = h.svd(true, true);
    let (Some(u), Some(v_t)) = (svd.u, svd.v_t) else {
        return Se3::from_translation(cf - cb);
    };
    let mut d = Mat3::identity();
    if (u * v_t).determinant() < 0.0 {
        d[(2, 2)] = -1.0;
    }
    let r = u * d * v_t;
    Se3::new(r, cf - r * cb)
}

/// The loss a request asks for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LossChoice {
    /// Least squares.
    Squared,
    /// Huber with this kink \[m\], or (`None`) three robust standard deviations of a first
    /// least-squares fit's residuals.
    Huber(Option<f64>),
}

/// A whole calibration problem.
#[derive(Clone, Debug)]
pub struct Problem<'a> {
    /// The nominal geometry the fit starts from.
    pub nominal: Geometry,
    /// The point in the hand frame when it is given \[m\].
    pub point: Option<Vec3>,
    /// What to estimate (its `point` and `tracker` flags are read from here).
    pub set: ParameterSet,
    /// The loss.
    pub loss: LossChoice,
    /// The measurements to fit.
    pub data: &'a [Measurement],
    /// The arm's joint limits (for the poses [`reduce`] decides on).
    pub limits: [JointLimit; N_JOINTS],
    /// The iteration cap of each fit.
    pub max_iterations: usize,
}

/// What [`calibrate`] found.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// The nominal model, with the point and the tracker pose fitted when they are estimated.
    pub start: Estimate,
    /// Residuals of `start` \[m\].
    pub residuals_before: Vec<Vec3>,
    /// The minimal parameter set and the parameters it leaves out.
    pub reduced: Reduced,
    /// The fit.
    pub fit: Fit,
    /// The loss used (with the Huber kink chosen).
    pub loss: Loss,
    /// Measurements whose residual after the fit is beyond [`OUTLIER_SIGMAS`] robust standard
    /// deviations, by index into `data`.
    pub outliers: Vec<usize>,
    /// The robust standard deviation of one coordinate after the fit \[m\].
    pub robust_sigma: f64,
}

/// A residual longer than this many robust standard deviations marks an outlier.
pub const OUTLIER_SIGMAS: f64 = 4.0;

/// The starting estimate: the nominal geometry, the given point (or the hand origin) and, for a
/// tracker, the frame that best maps the nominal predictions onto the measurements.
pub fn start_estimate(
    nominal: &Geometry,
    point: Option<Vec3>,
    tracker: bool,
    data: &[Measurement],
) -> Estimate {
    let mut est = Estimate {
        geometry: *nominal,
        p_hand_point: point.unwrap_or_else(Vec3::zeros),
        x_frame_base: Se3::identity(),
    };
    if tracker {
        let predicted: Vec<Vec3> = data.iter().map(|m| est.predict(&m.q)).collect();
        let measured: Vec<Vec3> = data.iter().map(|m| m.p_frame_point).collect();
        est.x_frame_base = align(&predicted, &measured);
    }
    est
}

/// A point in the hand frame off every joint axis, where an estimated point is taken to be when
/// deciding which parameters are redundant: on the W2 axis (the hand's origin) a point would
/// make W2's axis line unidentifiable, which is a property of the data, not of the model.
pub const GENERIC_POINT: [f64; 3] = [0.031, -0.042, 0.057];

/// The minimal set of `set`'s parameters ([`reduce`]) for an arm of geometry `nominal` and the
/// point (given, or at [`GENERIC_POINT`]).
pub fn structure(
    nominal: &Geometry,
    point: Option<Vec3>,
    set: &ParameterSet,
    limits: &[JointLimit; N_JOINTS],
) -> Reduced {
    let probe = Estimate {
        geometry: *nominal,
        p_hand_point: point.unwrap_or_else(|| Vec3::from(GENERIC_POINT)),
        x_frame_base: Se3::identity(),
    };
    reduce(&probe, limits, &set.candidates())
}

/// Runs a calibration: the starting estimate, the point and tracker alone on the nominal arm
/// (the "before"), then every kept parameter.
pub fn calibrate(pb: &Problem) -> Result<Outcome, FitError> {
    let mut est = start_estimate(&pb.nominal, pb.point, pb.set.tracker, pb.data);
    let reduced = structure(&pb.nominal, pb.point, &pb.set, &pb.limits);
    let frame_params: Vec<Param> =
        reduced.kept.iter().copied().filter(|p| matches!(p, Param::Point(_) | Param::Tracker(_))).collect();
    if !frame_params.is_empty() {
        est = fit(&est, pb.data, &frame_params, Loss::Squared, pb.max_iterations)?.estimate;
    }
    let residuals_before = residuals(&est, pb.data);
    let loss = match pb.loss {
        LossChoice::Squared => Loss::Squared,
        LossChoice::Huber(Some(scale)) => Loss::Huber { scale },
        LossChoice::Huber(None) => {
            let first = fit(&est, pb.data, &reduced.kept, Loss::Squared, pb.max_iterations)?;
            Loss::Huber { scale: (3.0 * robust_sigma(&first.residuals)).max(1e-9) }
        }
    };
    let fit = fit(&est, pb.data, &reduced.kept, loss, pb.max_iterations)?;
    let s = robust_sigma(&fit.residuals);
    let outliers =
        (0..pb.data.len()).filter(|&i| fit.residuals[i].norm() > (OUTLIER_SIGMAS * s).max(1e-9)).collect();
    Ok(Outcome { start: est, residuals_before, reduced, fit, loss, outliers, robust_sigma: s })
}

#[cfg(test)]
mod tests;
