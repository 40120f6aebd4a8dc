//! Structural redundancy: which parameters asked for the data can never tell apart, decided
//! before any fit by Gram–Schmidt on the identification Jacobian of a fixed spread of poses, and
//! what each dropped parameter turns into.

use nalgebra::{DMatrix, DVector};

use super::{DESIGN_POSES, Estimate, Param, REDUNDANT_RATIO, jacobian_row};
use crate::math::Vec3;
use crate::model::{JointLimit, JointVector, N_JOINTS};

/// A structurally redundant parameter: it is kept at its nominal value, and `with` are the kept
/// parameters whose combination moves the point as it does (coefficient: change of the kept one
/// per unit change of the dropped one).
#[derive(Clone, Debug, PartialEq)]
pub struct Redundant {
    /// The dropped parameter.
    pub param: Param,
    /// The kept parameters it turns into, with their coefficients.
    pub with: Vec<(Param, f64)>,
}

/// The outcome of [`reduce`].
#[derive(Clone, Debug, PartialEq)]
pub struct Reduced {
    /// The minimal set that is estimated, in priority order.
    pub kept: Vec<Param>,
    /// Parameters asked for whose effect the kept ones already cover.
    pub dropped: Vec<Redundant>,
}

/// Deterministic poses spread over the joint ranges (a golden-ratio sequence).
pub fn spread_poses(limits: &[JointLimit; N_JOINTS], n: usize) -> Vec<JointVector> {
    const STEPS: [f64; N_JOINTS] =
        [0.618_034, 0.414_214, 0.732_051, 0.236_068, 0.645_751, 0.162_278, 0.872_983];
    (0..n)
        .map(|i| {
            std::array::from_fn(|k| {
                let l = limits[k];
                let t = (0.5 + (i + 1) as f64 * STEPS[k]).fract();
                l.lower + (l.upper - l.lower) * (0.1 + 0.8 * t)
            })
        })
        .collect()
}

/// Keeps a minimal, complete subset of `candidates` (in their order) on the identification
/// Jacobian of [`spread_poses`] at `est`.
pub fn reduce(est: &Estimate, limits: &[JointLimit; N_JOINTS], candidates: &[Param]) -> Reduced {
    let poses = spread_poses(limits, DESIGN_POSES);
    let rows = 3 * poses.len();
    let mut cols = DMatrix::<f64>::zeros(rows, candidates.len());
    let chain = est.geometry.chain();
    let mut row = vec![Vec3::zeros(); candidates.len()];
    for (i, q) in poses.iter().enumerate() {
        jacobian_row(est, &chain, q, candidates, &mut row);
        for (j, d) in row.iter().enumerate() {
            for r in 0..3 {
                cols[(3 * i + r, j)] = d[r];
            }
        }
    }
    // Unit columns: translations and rotations compare by their effect's shape, not size.
    let norms: Vec<f64> =
        (0..candidates.len()).map(|j| cols.column(j).norm().max(f64::MIN_POSITIVE)).collect();
    for j in 0..candidates.len() {
        let n = norms[j];
        cols.column_mut(j).scale_mut(1.0 / n);
    }
    let mut basis: Vec<DVector<f64>> = Vec::new();
    let mut kept_idx = Vec::new();
    let mut dropped_idx = Vec::new();
    for j in 0..candidates.len() {
        let mut v = cols.column(j).into_owned();
        for b in &basis {
            let d = b.dot(&v);
            v.axpy(-d, b, 1.0);
        }
        // Twice is enough (Kahan–Parlett).
        for b in &basis {
            let d = b.dot(&v);
            v.axpy(-d, b, 1.0);
        }
        let n = v.norm();
        if n > REDUNDANT_RATIO {
            basis.push(v / n);
            kept_idx.push(j);
        } else {
            dropped_idx.push(j);
        }
    }
    let kept: Vec<Param> = kept_idx.iter().map(|&j| candidates[j]).collect();
    let mut dropped = Vec::new();
    if !dropped_idx.is_empty() {
        let k = DMatrix::from_fn(rows, kept_idx.len(), |r, c| cols[(r, kept_idx[c])]);
        let ktk = k.transpose() * &k;
        let chol = ktk.cholesky();
        for &j in &dropped_idx {
            let c = cols.column(j).into_owned();
            let beta = chol.as_ref().map(|ch| ch.solve(&(k.transpose() * &c)));
            let mut with: Vec<(Param, f64)> = match beta {
                Some(beta) => kept_idx
                    .iter()
                    .enumerate()
                    .filter(|(i, _)| beta[*i].abs() > 0.2)
                    // In physical units: per unit of the dropped parameter.
                    .map(|(i, &kj)| (candidates[kj], beta[i] * norms[j] / norms[kj]))
                    .collect(),
                None => Vec::new(),
            };
            with.sort_by(|a, b| b.1.abs().total_cmp(&a.1.abs()));
            dropped.push(Redundant { param: candidates[j], with });
        }
    }
    Reduced { kept, dropped }
}
