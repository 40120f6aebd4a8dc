//! Torques along a sampled trajectory against the effort limits: each joint's peak, and every
//! stretch of samples above its limit (by [`crate::dynamics::evaluate::exceeds_effort`], the
//! check `/dynamics` uses too). Torques and limits in N·m, times in s.

use crate::dynamics::evaluate::exceeds_effort;
use crate::model::N_JOINTS;

/// A stretch of samples during which one joint's torque is above its effort limit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EffortStretch {
    /// The joint (index, in joint order).
    pub joint: usize,
    /// First sample time above the limit \[s\].
    pub from: f64,
    /// Last sample time above the limit \[s\].
    pub to: f64,
    /// Largest torque magnitude in the stretch \[N·m\].
    pub peak: f64,
}

/// Peaks and stretches above the limits, of `N` joints (one arm's 7, or both arms' 14 as one
/// path: left s0…w2, then right).
#[derive(Clone, Debug, PartialEq)]
pub struct EffortReport<const N: usize = N_JOINTS> {
    /// Largest torque magnitude of each joint \[N·m\].
    pub peak: [f64; N],
    /// The effort limits the torques were checked against \[N·m\].
    pub limit: [f64; N],
    /// Every stretch above a limit, by joint then time.
    pub stretches: Vec<EffortStretch>,
}

/// The report of `torques` sampled at `times` against `effort` (the limits).
pub fn effort_report<const N: usize>(
    times: &[f64],
    torques: &[[f64; N]],
    effort: &[f64; N],
) -> EffortReport<N> {
    let mut peak = [0.0f64; N];
    let mut stretches = Vec::new();
    for k in 0..N {
        let mut open: Option<EffortStretch> = None;
        for (&t, tau) in times.iter().zip(torques) {
            let m = tau[k].abs();
            peak[k] = peak[k].max(m);
            if exceeds_effort(m, effort[k]) {
                let s = open.get_or_insert(EffortStretch { joint: k, from: t, to: t, peak: m });
                s.to = t;
                s.peak = s.peak.max(m);
            } else if let Some(s) = open.take() {
                stretches.push(s);
            }
        }
        stretches.extend(open);
    }
    EffortReport { peak, limit: *effort, stretches }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stretches_open_and_close_with_the_samples_above_the_limit() {
        let times = [0.0, 0.1, 0.2, 0.3, 0.4];
        let tau = |x: f64| {
            let mut v = [0.0; N_JOINTS];
            v[1] = x;
            v
        };
        let torques = [tau(10.0), tau(-60.0), tau(55.0), tau(40.0), tau(70.0)];
        let r = effort_report(&times, &torques, &[50.0; N_JOINTS]);
        assert_eq!(r.peak[1], 70.0);
        assert_eq!(
            r.stretches,
            vec![
                EffortStretch { joint: 1, from: 0.1, to: 0.2, peak: 60.0 },
                EffortStretch { joint: 1, from: 0.4, to: 0.4, peak: 70.0 },
            ]
        );
    }
}
