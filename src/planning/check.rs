//! Checking configurations and motions of a [`Space`] against a scene, exactly.
//!
//! ## A motion is free when every point of it is proven free
//! A configuration found free with `clearance` `c` (every checked pair at least its padding
//! plus `c` apart) stays free while no point of the robot moves more than `c`. Along a motion
//! `q(s)`, `s ∈ [0, L]`, whose points move at most `speed` metres per unit of `s` (for a straight
//! segment, [`Space::sweep_length`]; for an arc, the same sum over the arc's tangent), a check at
//! `s` with clearance `c` therefore proves the whole interval `[s − c/speed, s + c/speed]` free.
//! [`Checker::motion_free`] covers `[0, L]` with such intervals, coarse to fine (the middle
//! first, so a collision is usually met at the first or second check): each check asks for just
//! the clearance its interval needs, at most `max_clearance`, and where a configuration is free
//! but closer than that, the interval is halved. An interval whose half-width needs less than
//! `min_gap` of clearance and cannot be proven is refused: a motion is answered free only when
//! it is proven free, never because a contact was stepped over.

use super::space::{Space, lerp};
use crate::collision::query::{Scene, Scratch};

/// How many configurations a checker has tested.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CheckCounts {
    /// Configurations tested (with or without a clearance).
    pub configurations: u64,
    /// Motions (segments, arcs) tested.
    pub motions: u64,
}

/// The checker of one plan: the scene, the space, its own buffers.
pub struct Checker<'a, 'm, const N: usize> {
    scene: &'a Scene<'m>,
    space: &'a Space<N>,
    scratch: Scratch,
    /// Intervals of the motion being checked, `(lo, hi)` in its parameter.
    queue: std::collections::VecDeque<(f64, f64)>,
    /// The largest clearance one check asks for \[m\].
    pub max_clearance: f64,
    /// The smallest \[m\]: an interval that needs less and is not proven is refused.
    pub min_gap: f64,
    /// What was tested.
    pub counts: CheckCounts,
    /// `Some(step)` \[m\]: segments are only sampled, at configurations no farther apart than
    /// `step` of point displacement (the search's quick check; its path is proven afterwards).
    pub sampled: Option<f64>,
}

impl<'a, 'm, const N: usize> Checker<'a, 'm, N> {
    /// A checker of `space` in `scene` (the rest of the robot placed once).
    pub fn new(scene: &'a Scene<'m>, space: &'a Space<N>) -> Self {
        let mut scratch = Scratch::new(scene.model);
        space.place_rest(scene, &mut scratch);
        Checker {
            scene,
            space,
            scratch,
            queue: std::collections::VecDeque::with_capacity(64),
            max_clearance: 0.15,
            min_gap: 1e-4,
            counts: CheckCounts::default(),
            sampled: None,
        }
    }

    /// The scene.
    pub fn scene(&self) -> &'a Scene<'m> {
        self.scene
    }

    /// The space.
    pub fn space(&self) -> &'a Space<N> {
        self.space
    }

    /// Whether `q` is free of collision.
    #[inline]
    pub fn free(&mut self, q: &[f64; N]) -> bool {
        self.free_with(q, 0.0)
    }

    /// Whether `q` is free with `clearance` \[m\] to spare.
    #[inline]
    pub fn free_with(&mut self, q: &[f64; N], clearance: f64) -> bool {
        self.counts.configurations += 1;
        self.space.place(self.scene, &mut self.scratch, q);
        !self.scene.in_collision(&mut self.scratch, clearance)
    }

    /// The buffers, placed at the last configuration tested.
    pub fn scratch(&mut self) -> &mut Scratch {
        &mut self.scratch
    }

    /// Whether the straight segment from `a` to `b` is free, proven as the module says; its
    /// ends are expected to have been found free.
    pub fn segment_free(&mut self, a: &[f64; N], b: &[f64; N]) -> bool {
        match self.sampled {
            // The farthest-moving arm's bound: the samples are a quick test, not a proof.
            Some(step) => self.samples_free(self.space.arm_sweep_length(a, b) / step, |t| lerp(a, b, t)),
            None => self.motion_free(1.0, self.space.sweep_length(a, b), |t| lerp(a, b, t)),
        }
    }

    /// Whether `at(t)` is free at `t = j / m` for `j` in `1 … m − 1`, `m` the power of two at or
    /// above `intervals`, coarse to fine (the middle first).
    fn samples_free(&mut self, intervals: f64, at: impl Fn(f64) -> [f64; N]) -> bool {
        self.counts.motions += 1;
        let m = (intervals.ceil().max(1.0) as u64).next_power_of_two();
        let mut stride = m / 2;
        while stride >= 1 {
            let mut j = stride;
            while j < m {
                if !self.free(&at(j as f64 / m as f64)) {
                    return false;
                }
                j += 2 * stride;
            }
            stride /= 2;
        }
        true
    }

    /// Whether the motion `at(s)`, `s ∈ [0, length]`, is free, proven as the module says, when no
    /// point of the robot moves more than `speed` \[m\] per unit of `s`. Its ends are expected to
    /// have been found free.
    pub fn motion_free(&mut self, length: f64, speed: f64, at: impl Fn(f64) -> [f64; N]) -> bool {
        self.counts.motions += 1;
        if !(length > 0.0 && speed > 0.0) {
            return true;
        }
        let mut queue = std::mem::take(&mut self.queue);
        queue.clear();
        queue.push_back((0.0, length));
        let mut free = true;
        while let Some((lo, hi)) = queue.pop_front() {
            if hi <= lo {
                continue;
            }
            let mid = 0.5 * (lo + hi);
            let need = 0.5 * (hi - lo) * speed;
            let c = need.min(self.max_clearance);
            let q = at(mid);
            if self.free_with(&q, c) {
                if need > c {
                    let cover = c / speed;
                    queue.push_back((lo, mid - cover));
                    queue.push_back((mid + cover, hi));
                }
                continue;
            }
            // Closer than `c`: in contact, or free by less; then halve.
            if need < self.min_gap || !self.free_with(&q, 0.0) {
                free = false;
                break;
            }
            queue.push_back((lo, mid));
            queue.push_back((mid, hi));
        }
        self.queue = queue;
        free
    }
}
