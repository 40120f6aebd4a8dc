//! Geometric (closed-form) inverse kinematics after the seed paper (§III-C): E0 is held fixed and
//! the 10 mm W0–W1 offset (`a5`) is taken as zero, which leaves a 6-joint arm with a spherical
//! wrist whose position and orientation problems decouple (Pieper 1968; Spong et al. 2006,
//! §3.3). The answers are exact for that approximate arm; their true error against the exact
//! chain is measured and reported with every branch.
//!
//! With standard DH rows `A_i = Rz(q_i + θ_i) Tz(d_i) Tx(a_i) Rx(α_i)` (frame 0 the shoulder
//! frame, frame 7 the hand) and `a5 = 0`, the wrist centre is `p_w = p_hand − d7 · z_hand`,
//! and in frame 0 it is
//!
//! ```text
//! p_w = Rz(q1) · (a1 + p1x,  p1z,  d1 − p1y),   p1 = Rz(q2 + π/2) · w,
//! w   = (c3 (a3 + d5 s4),  −(d3 + d5 c4),  s3 (a3 + d5 s4))
//! ```
//!
//! With `(X, Y) = Rz(−q1) (x_w, y_w)`, the distance from the S1 axis origin and the component
//! along the S1 axis give two equations in `q1` and the elbow angle `q4`:
//!
//! ```text
//! (X − a1)² + Y² + (z_w − d1)² = (a3 + d5 s4)² + (d3 + d5 c4)²      (reach)
//! Y = s3 (a3 + d5 s4)                                               (out-of-plane offset)
//! ```
//!
//! For E0 = 0 (the paper's case) `Y = 0`, so `X = ±ρ` (two shoulder branches, ρ the wrist's
//! distance from the S0 axis) and the reach equation is the paper's elbow equation
//! `a3 s4 + d3 c4 = K`, solved by `q4 = γ ± acos(K / √(a3² + d3²))` (two elbow branches). For
//! another fixed E0 the two equations are combined into one in `q4`, whose roots are bracketed on
//! a grid over the E1 range and refined by bisection. `q2` then follows from an `atan2`, and
//! the wrist, `R_4^7 = Rz(q5) Ry(q6) Rz(q7)`, is a ZYZ Euler decomposition (two wrist branches).
//! Up to 8 branches; those inside the joint limits are returned.

use std::f64::consts::PI;
use std::time::Instant;

use super::numeric::{self, NumericSettings};
use super::{
    DISTINCT_SOLUTION_GAP, IkMode, IkOutcome, IkProblem, IkSolution, IkStatus, euclidean_distance,
    max_norm_distance, pose_errors,
};
use crate::kinematics::fk::hand_pose;
use crate::math::{Mat3, Se3, Vec3};
use crate::model::dh::{DhRow, dh_transform_at_zero};
use crate::model::{Chain, JointLimit, JointVector, N_JOINTS};

/// Index of E0 in the joint vector.
pub const E0: usize = 2;

/// The approximate arm the closed form solves: a DH table with `a5 = 0` and its frame 0.
#[derive(Clone, Copy, Debug)]
pub struct SphericalWristArm {
    /// The DH table with `a5` set to zero.
    pub table: [DhRow; N_JOINTS],
    /// DH frame 0 (the shoulder frame) in the base frame.
    pub x_base_shoulder: Se3,
}

impl SphericalWristArm {
    /// The paper's approximation of a DH table: the same table with `a5 = 0`.
    pub fn from_table(table: &[DhRow; N_JOINTS], x_base_shoulder: &Se3) -> Self {
        let mut table = *table;
        table[4].a = 0.0;
        Self { table, x_base_shoulder: *x_base_shoulder }
    }
}

fn wrap(a: f64) -> f64 {
    let mut a = a % (2.0 * PI);
    if a > PI {
        a -= 2.0 * PI;
    } else if a <= -PI {
        a += 2.0 * PI;
    }
    a
}

/// Every closed-form branch (up to 8, not yet checked against the limits) for the hand pose
/// `x_shoulder_hand` (in DH frame 0) with E0 at `e0` \[rad\].
pub fn branches(arm: &SphericalWristArm, x_shoulder_hand: &Se3, e0: f64) -> Vec<JointVector> {
    let t = &arm.table;
    let (d1, a1) = (t[0].d, t[0].a);
    let (d3, a3) = (t[2].d, t[2].a);
    let d5 = t[4].d;
    let d7 = t[6].d;
    let z_hand: Vec3 = x_shoulder_hand.rotation.column(2).into();
    let p_w = x_shoulder_hand.translation - z_hand * d7;
    let rho = (p_w.x * p_w.x + p_w.y * p_w.y).sqrt();
    let phi = p_w.y.atan2(p_w.x);
    let dz = p_w.z - d1;
    let (s3, c3) = e0.sin_cos();

    // Elbow/shoulder pairs (q4, ψ = q1 − φ).
    let mut arms: Vec<(f64, f64)> = Vec::with_capacity(4);
    if s3.abs() < 1e-12 {
        // The paper's planar case: Y = 0, so X = ρ cosψ = ±ρ with ψ ∈ {0, π}.
        for sign in [1.0, -1.0] {
            let x = sign * rho;
            // (x − a1)² + dz² = a3² + d5² + d3² + 2 d5 (a3 s4 + d3 c4)
            let k = ((x - a1).powi(2) + dz * dz - a3 * a3 - d3 * d3 - d5 * d5) / (2.0 * d5);
            let r = (a3 * a3 + d3 * d3).sqrt();
            if k.abs() > r {
                continue;
            }
            let gamma = a3.atan2(d3);
            let delta = (k / r).acos();
            let psi = if sign > 0.0 { 0.0 } else { PI };
            for q4 in [gamma + delta, gamma - delta] {
                arms.push((wrap(q4), psi));
            }
        }
    } else {
        // General fixed E0: f(q4) = X(q4)² + Y(q4)² − ρ² = 0 with X from the reach equation.
        let reach_x = |q4: f64| {
            let (s4, c4) = q4.sin_cos();
            let l = (a3 + d5 * s4).powi(2) + (d3 + d5 * c4).powi(2);
            let x = (rho * rho + a1 * a1 + dz * dz - l) / (2.0 * a1);
            let y = s3 * (a3 + d5 * s4);
            (x, y)
        };
        let f = |q4: f64| {
            let (x, y) = reach_x(q4);
            x * x + y * y - rho * rho
        };
        for q4 in roots_on_circle(f) {
            let (x, y) = reach_x(q4);
            // ρ cosψ = X, −ρ sinψ = Y
            arms.push((wrap(q4), (-y).atan2(x)));
        }
    }

    let mut out = Vec::with_capacity(2 * arms.len());
    for (q4, psi) in arms {
        let q1 = wrap(phi + psi);
        let (s4, c4) = q4.sin_cos();
        let (s1, c1) = q1.sin_cos();
        let x = c1 * p_w.x + s1 * p_w.y;
        let p1 = (x - a1, d1 - p_w.z);
        let w = (c3 * (a3 + d5 * s4), -(d3 + d5 * c4));
        let q2 = wrap(p1.1.atan2(p1.0) - w.1.atan2(w.0) - t[1].theta_offset);
        let q = [q1, q2, e0, q4, 0.0, 0.0, 0.0];
        // Orientation of frame 4, then the ZYZ wrist.
        let mut r04 = Mat3::identity();
        for i in 0..4 {
            r04 = r04 * crate::math::rot_z(q[i]) * dh_transform_at_zero(&t[i]).rotation;
        }
        let m = r04.transpose() * x_shoulder_hand.rotation;
        for wrist in wrist_zyz(&m) {
            out.push([q1, q2, e0, q4, wrist[0], wrist[1], wrist[2]]);
        }
    }
    out
}

/// Roots of a smooth 2π-periodic `f` on \[−π, π): sign changes on a 256-point grid refined by
/// bisection, plus pairs of close roots (or a tangent root) found at local minima of `|f|`
/// between grid points.
fn roots_on_circle(f: impl Fn(f64) -> f64) -> Vec<f64> {
    const GRID: usize = 256;
    let h = 2.0 * PI / GRID as f64;
    let x = |i: usize| -PI + h * i as f64;
    let v: Vec<f64> = (0..=GRID + 1).map(|i| f(x(i))).collect();
    let bisect = |mut l: f64, mut r: f64| {
        let mut fl = f(l);
        for _ in 0..60 {
            let m = 0.5 * (l + r);
            let fm = f(m);
            if (fm < 0.0) == (fl < 0.0) {
                l = m;
                fl = fm;
            } else {
                r = m;
            }
        }
        0.5 * (l + r)
    };
    let mut out = Vec::new();
    for i in 0..GRID {
        let (fa, fb) = (v[i], v[i + 1]);
        if fa == 0.0 {
            out.push(x(i));
        } else if fa * fb < 0.0 {
            out.push(bisect(x(i), x(i + 1)));
        }
        // A local minimum of |f| at grid point i+1 with no sign change around it.
        let fc = v[i + 2];
        if fa * fb > 0.0 && fb * fc > 0.0 && fb.abs() < fa.abs() && fb.abs() <= fc.abs() {
            let s = fb.signum();
            let (mut l, mut r) = (x(i), x(i + 2));
            for _ in 0..80 {
                let m1 = l + (r - l) / 3.0;
                let m2 = r - (r - l) / 3.0;
                if s * f(m1) < s * f(m2) {
                    r = m2;
                } else {
                    l = m1;
                }
            }
            let m = 0.5 * (l + r);
            let fm = f(m);
            if fm * s < 0.0 {
                out.push(bisect(x(i), m));
                out.push(bisect(m, x(i + 2)));
            } else if fm.abs() < 1e-14 {
                out.push(m);
            }
        }
    }
    out
}

/// The two ZYZ decompositions `m = Rz(a) Ry(b) Rz(c)`, `[a, b, c]` \[rad\]; at `sin b = 0` the
/// split between `a` and `c` is taken with `a = 0`.
fn wrist_zyz(m: &Mat3) -> [[f64; 3]; 2] {
    let sb = (m[(0, 2)].powi(2) + m[(1, 2)].powi(2)).sqrt();
    let b = sb.atan2(m[(2, 2)]);
    if sb < 1e-12 {
        // b = 0: Rz(a + c); b = π: Rz(a) Ry(π) Rz(c) = Ry(π) Rz(c − a).
        let sum = m[(1, 0)].atan2(m[(0, 0)]);
        let c = if m[(2, 2)] > 0.0 { sum } else { -sum };
        return [[0.0, b, wrap(c)], [PI, -b, wrap(c + PI)]].map(|v| v.map(wrap));
    }
    let a = m[(1, 2)].atan2(m[(0, 2)]);
    let c = m[(2, 1)].atan2(-m[(2, 0)]);
    [[wrap(a), b, wrap(c)], [wrap(a + PI), -b, wrap(c + PI)]]
}

/// What the geometric solver is given besides the problem.
#[derive(Clone, Copy, Debug)]
pub struct GeometricModel<'a> {
    /// The approximate arm the closed form solves.
    pub approx: SphericalWristArm,
    /// The exact chain the true errors are measured on (and refined against).
    pub exact: &'a Chain,
    /// Joint limits.
    pub limits: &'a [JointLimit; N_JOINTS],
}

/// How many closed-form branches a target has: `(found, inside)`, the finite branches of the
/// closed form (at most 8) and how many of them lie inside the joint limits (and keep the
/// problem's fixed joints); `found − inside` were dropped by the limits.
pub fn branch_counts(model: &GeometricModel, problem: &IkProblem) -> (usize, usize) {
    let e0 = problem.fixed[E0].unwrap_or(0.0);
    let x_base_hand = match &problem.x_hand_tool {
        Some(t) => problem.x_base_target * t.inverse(),
        None => problem.x_base_target,
    };
    let x_shoulder_hand = model.approx.x_base_shoulder.inverse() * x_base_hand;
    let limits = model.limits;
    let all: Vec<JointVector> = branches(&model.approx, &x_shoulder_hand, e0)
        .into_iter()
        .filter(|q| q.iter().all(|v| v.is_finite()))
        .collect();
    let inside = all
        .iter()
        .filter(|q| {
            (0..N_JOINTS).all(|k| q[k] >= limits[k].lower && q[k] <= limits[k].upper)
                && problem.fixed.iter().enumerate().all(|(k, f)| f.is_none_or(|v| q[k] == v))
        })
        .count();
    (all.len(), inside)
}

/// Solves `problem` by the closed form, with E0 at `problem.fixed[E0]` (0 when not fixed).
///
/// Without `refine`, every branch inside the limits is returned as a solution with its true
/// error against the exact chain (the tolerance is not applied: these are the paper's answers);
/// the status is `Solved` when there is at least one, `NoSolution` otherwise (with the best
/// branch clamped into the limits as the closest pose, if there is a branch at all). With `refine`, each
/// branch (those outside the limits clamped into them) seeds the numeric solver, E0 and the
/// problem's other fixed joints held, and the distinct refined solutions within tolerance are
/// returned. Either way every branch is reported (`max_solutions` does not cap them), nearest
/// to the seed first. Position mode is not a closed-form problem; it is answered as a full pose.
pub fn solve(model: &GeometricModel, problem: &IkProblem, refine: bool) -> IkOutcome {
    let e0 = problem.fixed[E0].unwrap_or(0.0);
    let x_base_hand = match &problem.x_hand_tool {
        Some(t) => problem.x_base_target * t.inverse(),
        None => problem.x_base_target,
    };
    let x_shoulder_hand = model.approx.x_base_shoulder.inverse() * x_base_hand;
    let mut seed = problem.seed;
    seed[E0] = e0;
    for (k, f) in problem.fixed.iter().enumerate() {
        if let Some(v) = f {
            seed[k] = *v;
        }
    }
    let limits = model.limits;
    let inside = |q: &JointVector| {
        (0..N_JOINTS).all(|k| q[k] >= limits[k].lower && q[k] <= limits[k].upper)
            && problem.fixed.iter().enumerate().all(|(k, f)| f.is_none_or(|v| q[k] == v))
    };
    let evaluate = |q: JointVector| {
        let x_base_hand = hand_pose(model.exact, &q);
        let pose = match &problem.x_hand_tool {
            Some(t) => x_base_hand * *t,
            None => x_base_hand,
        };
        let (position_error, orientation_error) = pose_errors(&problem.x_base_target, &pose);
        IkSolution {
            joints: q,
            pose,
            position_error,
            orientation_error,
            distance_from_seed: euclidean_distance(&q, &seed),
        }
    };
    let all: Vec<JointVector> = branches(&model.approx, &x_shoulder_hand, e0)
        .into_iter()
        .filter(|q| q.iter().all(|v| v.is_finite()))
        .collect();
    let mut candidates: Vec<IkSolution> = all.iter().filter(|q| inside(q)).map(|q| evaluate(*q)).collect();
    candidates.sort_by(|a, b| a.distance_from_seed.total_cmp(&b.distance_from_seed));
    candidates.dedup_by(|a, b| max_norm_distance(&a.joints, &b.joints) < 1e-9);

    // The branches outside the limits, clamped into them.
    let outer: Vec<JointVector> = all
        .iter()
        .filter(|q| !inside(q))
        .map(|q| {
            std::array::from_fn(|k| match problem.fixed[k] {
                Some(v) => v,
                None => q[k].clamp(limits[k].lower, limits[k].upper),
            })
        })
        .collect();
    let by_error = |a: &IkSolution, b: &IkSolution| {
        (a.position_error + a.orientation_error).total_cmp(&(b.position_error + b.orientation_error))
    };

    if !refine {
        if candidates.is_empty() {
            // No branch inside the limits: the closest pose is the best clamped branch.
            let closest = outer.iter().map(|q| evaluate(*q)).min_by(by_error);
            return IkOutcome {
                status: IkStatus::NoSolution,
                solutions: candidates,
                closest,
                iterations: 0,
                restarts: 0,
            };
        }
        return IkOutcome {
            status: IkStatus::Solved,
            solutions: candidates,
            closest: None,
            iterations: 0,
            restarts: 0,
        };
    }

    // Refine: the branches inside the limits; only if none of them polishes to a solution, the
    // branches outside clamped into the limits.
    let inner: Vec<JointVector> = candidates.iter().map(|c| c.joints).collect();

    let mut fixed = problem.fixed;
    fixed[E0] = Some(e0);
    let mut found: Vec<IkSolution> = Vec::new();
    let mut closest: Option<IkSolution> = None;
    let mut iterations = 0;
    let mut restarts = 0;
    let mut timed_out = false;
    let polish = NumericSettings { max_attempts: 1, ..NumericSettings::default() };
    for (n, start) in inner.iter().chain(outer.iter()).enumerate() {
        if n == inner.len() && !found.is_empty() {
            break;
        }
        if Instant::now() >= problem.deadline {
            timed_out = true;
            break;
        }
        let p = IkProblem { fixed, seed: *start, max_solutions: 1, mode: IkMode::Pose, ..*problem };
        let out = numeric::solve_with(model.exact, limits, &p, &polish);
        iterations += out.iterations;
        restarts += out.restarts;
        match out.solutions.first() {
            Some(s) => {
                let s = IkSolution { distance_from_seed: euclidean_distance(&s.joints, &seed), ..*s };
                if found.iter().all(|f| max_norm_distance(&f.joints, &s.joints) >= DISTINCT_SOLUTION_GAP) {
                    found.push(s);
                }
            }
            None => {
                timed_out |= out.status == IkStatus::Timeout;
                if let Some(b) = out.closest {
                    let better = closest.as_ref().is_none_or(|c| {
                        b.position_error + b.orientation_error < c.position_error + c.orientation_error
                    });
                    if better {
                        closest = Some(IkSolution {
                            distance_from_seed: euclidean_distance(&b.joints, &seed),
                            ..b
                        });
                    }
                }
            }
        }
    }
    if found.is_empty() && !timed_out {
        // No branch polishes to a solution: the full numeric search with the same fixed joints.
        let p = IkProblem { fixed, seed, max_solutions: 1, mode: IkMode::Pose, ..*problem };
        let out = numeric::solve(model.exact, limits, &p);
        iterations += out.iterations;
        restarts += out.restarts;
        timed_out = out.status == IkStatus::Timeout;
        found.extend(out.solutions);
        if let Some(b) = out.closest {
            if closest.as_ref().is_none_or(|c| {
                b.position_error + b.orientation_error < c.position_error + c.orientation_error
            }) {
                closest = Some(b);
            }
        }
    }
    found.sort_by(|a, b| a.distance_from_seed.total_cmp(&b.distance_from_seed));
    let status = if !found.is_empty() {
        IkStatus::Solved
    } else if timed_out {
        IkStatus::Timeout
    } else {
        IkStatus::NoSolution
    };
    let closest = if found.is_empty() { closest.or_else(|| candidates.first().copied()) } else { None };
    IkOutcome { status, solutions: found, closest, iterations, restarts }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::fk::hand_pose;
    use crate::model::Robot;
    use crate::model::dh::{EXACT_TABLE, chain_from_table};

    /// On the approximate arm itself the closed form is exact: FK of every branch reproduces
    /// the pose, and the branch set contains the configuration the pose came from.
    #[test]
    fn branches_are_exact_on_the_spherical_wrist_arm() {
        let robot = Robot::embedded();
        let arm = &robot.left;
        let approx = SphericalWristArm::from_table(&EXACT_TABLE, &arm.x_base_shoulder());
        let chain = chain_from_table(&approx.table, &Se3::identity());
        for (i, e0) in [0.0, 0.4, -1.1].into_iter().enumerate() {
            for n in 0..40 {
                let q: JointVector = std::array::from_fn(|k| {
                    let l = arm.limits[k];
                    l.lower + (l.upper - l.lower) * (((n * 7 + k + i) as f64 * 0.618_033_988_7).fract())
                });
                let q = [q[0], q[1], e0, q[3], q[4], q[5], q[6]];
                let x = hand_pose(&chain, &q);
                let bs = branches(&approx, &x, e0);
                assert!(!bs.is_empty());
                for b in &bs {
                    let xb = hand_pose(&chain, b);
                    assert!((xb.translation - x.translation).norm() < 1e-9, "e0={e0} n={n} {b:?}");
                    assert!((xb.rotation - x.rotation).abs().max() < 1e-9);
                }
                assert!(
                    bs.iter().any(|b| max_norm_distance(b, &q) < 1e-6),
                    "e0={e0} n={n}: {q:?} not in {bs:?}"
                );
            }
        }
    }
}
