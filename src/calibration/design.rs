//! The next round of measurements: a greedy D-optimal choice (Fedorov 1972; the "observability
//! index" O1 of Borm and Menq) among candidate poses. Each pick is the candidate that most raises
//! `log det` of the information matrix `JᵀWJ` of the parameters: with `A` the current matrix and
//! `J_c` the candidate's 3 rows, the gain is `log det(I₃ + J_c A⁻¹ J_cᵀ)`.

use nalgebra::{DMatrix, SMatrix};

use super::{Estimate, Measurement, Param, jacobian_row};
use crate::math::Vec3;
use crate::model::JointVector;

/// One suggested pose and what measuring it adds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Suggestion {
    /// The joint readings to measure at \[rad\].
    pub q: JointVector,
    /// `log det` gain of the information matrix (nats) at the time it was picked.
    pub gain: f64,
}

fn rows(est: &Estimate, q: &JointVector, params: &[Param], scale: &[f64], buf: &mut [Vec3]) -> DMatrix<f64> {
    let chain = est.geometry.chain();
    jacobian_row(est, &chain, q, params, buf);
    DMatrix::from_fn(3, params.len(), |r, c| buf[c][r] * scale[c])
}

/// Picks `n` of `candidates` (greedily, each at most once) to add to the measurements `data`
/// (with IRLS `weights`) for the `params` of `est`.
pub fn suggest(
    est: &Estimate,
    params: &[Param],
    data: &[Measurement],
    weights: &[f64],
    candidates: &[JointVector],
    n: usize,
) -> Vec<Suggestion> {
    let p = params.len();
    if p == 0 {
        return Vec::new();
    }
    let mut buf = vec![Vec3::zeros(); p];
    let mut info = DMatrix::<f64>::zeros(p, p);
    let ones = vec![1.0; p];
    for (m, w) in data.iter().zip(weights) {
        let j = rows(est, &m.q, params, &ones, &mut buf);
        info += j.transpose() * &j * *w;
    }
    // Unit diagonal: translations and rotations weigh alike.
    let scale: Vec<f64> = (0..p).map(|c| 1.0 / info[(c, c)].max(1e-300).sqrt()).collect();
    for r in 0..p {
        for c in 0..p {
            info[(r, c)] *= scale[r] * scale[c];
        }
    }
    let ridge = 1e-9;
    for c in 0..p {
        info[(c, c)] += ridge;
    }
    let cand: Vec<DMatrix<f64>> = candidates.iter().map(|q| rows(est, q, params, &scale, &mut buf)).collect();
    let mut used = vec![false; candidates.len()];
    let mut out = Vec::new();
    for _ in 0..n.min(candidates.len()) {
        let Some(inv) = info.clone().cholesky().map(|c| c.inverse()) else { break };
        let mut best: Option<(usize, f64)> = None;
        for (i, j) in cand.iter().enumerate() {
            if used[i] {
                continue;
            }
            let m: SMatrix<f64, 3, 3> = SMatrix::from_iterator((j * &inv * j.transpose()).iter().copied())
                + SMatrix::<f64, 3, 3>::identity();
            let gain = m.determinant().max(f64::MIN_POSITIVE).ln();
            if best.is_none_or(|(_, g)| gain > g) {
                best = Some((i, gain));
            }
        }
        let Some((i, gain)) = best else { break };
        used[i] = true;
        info += cand[i].transpose() * &cand[i];
        out.push(Suggestion { q: candidates[i], gain });
    }
    out
}
