//! The configuration space a plan moves in: one arm (7 joints, the other arm and the head
//! held) or both arms (14 joints, left `s0 … w2` then right), with its joint limits and the
//! reach of each joint that bounds how far the robot's points move when it turns.

use crate::collision::query::{RobotState, Scene, Scratch};
use crate::collision::sweep::SweepBounds;
use crate::model::{JointLimit, N_JOINTS, Side};

/// Which arms the coordinates of a configuration move.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Moving {
    /// One arm: the coordinates are its `s0 … w2`.
    One(Side),
    /// Both arms: left `s0 … w2`, then right.
    Both,
}

/// A configuration space of `N` joints \[rad\] over a robot state that holds the rest.
#[derive(Clone, Debug)]
pub struct Space<const N: usize> {
    /// The arms that move.
    pub moving: Moving,
    /// The robot where it does not move (the held arm, the head) \[rad\].
    pub rest: RobotState,
    /// Lower joint limits \[rad\].
    pub lower: [f64; N],
    /// Upper joint limits \[rad\].
    pub upper: [f64; N],
    /// `reach[k]` \[m/rad\]: no point of the robot (or of an object it holds) moves more than
    /// `reach[k] · |Δq_k|` when joint `k` turns by `Δq_k` ([`SweepBounds`]).
    pub reach: [f64; N],
}

impl<const N: usize> Space<N> {
    /// The space of `moving` (`N` must be 7 for one arm, 14 for both), limits of each arm by
    /// side (left, right), `rest` the rest of the robot, `bounds` the sweep bounds of the scene
    /// (with what the hands hold).
    pub fn new(
        moving: Moving,
        limits: [&[JointLimit; N_JOINTS]; 2],
        rest: RobotState,
        bounds: &SweepBounds,
    ) -> Self {
        let sides: Vec<Side> = match moving {
            Moving::One(side) => vec![side],
            Moving::Both => vec![Side::Left, Side::Right],
        };
        assert_eq!(sides.len() * N_JOINTS, N, "a space of one arm has 7 joints, of both 14");
        let (mut lower, mut upper, mut reach) = ([0.0; N], [0.0; N], [0.0; N]);
        for (a, side) in sides.iter().enumerate() {
            for k in 0..N_JOINTS {
                let l = limits[*side as usize][k];
                lower[a * N_JOINTS + k] = l.lower;
                upper[a * N_JOINTS + k] = l.upper;
                reach[a * N_JOINTS + k] = bounds.reach[*side as usize][k];
            }
        }
        Space { moving, rest, lower, upper, reach }
    }

    /// The whole robot's state at `q`.
    pub fn state(&self, q: &[f64; N]) -> RobotState {
        let mut s = self.rest;
        match self.moving {
            Moving::One(side) => s.arm_mut(side).copy_from_slice(&q[..N_JOINTS]),
            Moving::Both => {
                s.left.copy_from_slice(&q[..N_JOINTS]);
                s.right.copy_from_slice(&q[N_JOINTS..2 * N_JOINTS]);
            }
        }
        s
    }

    /// The coordinates of a whole robot state.
    pub fn coordinates(&self, s: &RobotState) -> [f64; N] {
        let mut q = [0.0; N];
        match self.moving {
            Moving::One(side) => q[..N_JOINTS].copy_from_slice(s.arm(side)),
            Moving::Both => {
                q[..N_JOINTS].copy_from_slice(&s.left);
                q[N_JOINTS..].copy_from_slice(&s.right);
            }
        }
        q
    }

    /// Places the moving arms' shapes at `q` (the rest was placed by [`Space::place_rest`]).
    #[inline]
    pub fn place(&self, scene: &Scene, scratch: &mut Scratch, q: &[f64; N]) {
        let arm = |i: usize| -> [f64; N_JOINTS] { std::array::from_fn(|k| q[i * N_JOINTS + k]) };
        match self.moving {
            Moving::One(side) => scene.update_arm(scratch, side, &arm(0)),
            Moving::Both => {
                scene.update_arm(scratch, Side::Left, &arm(0));
                scene.update_arm(scratch, Side::Right, &arm(1));
            }
        }
    }

    /// Places the whole robot at its rest state (once, before any [`Space::place`]).
    pub fn place_rest(&self, scene: &Scene, scratch: &mut Scratch) {
        scene.update(scratch, &self.rest);
    }

    /// Whether `q` is within the joint limits.
    pub fn within_limits(&self, q: &[f64; N]) -> bool {
        (0..N).all(|k| q[k] >= self.lower[k] && q[k] <= self.upper[k])
    }

    /// A bound on the displacement \[m\] of any point of the robot along the straight segment
    /// from `a` to `b`: `Σ_k reach[k] · |b_k − a_k|`.
    #[inline]
    pub fn sweep_length(&self, a: &[f64; N], b: &[f64; N]) -> f64 {
        (0..N).map(|k| self.reach[k] * (b[k] - a[k]).abs()).sum()
    }
}

impl<const N: usize> Space<N> {
    /// The largest over the moving arms of `Σ_k reach[k] · |b_k − a_k|` \[m\]: a bound on how
    /// far any point of one arm moves along the segment from `a` to `b`.
    #[inline]
    pub fn arm_sweep_length(&self, a: &[f64; N], b: &[f64; N]) -> f64 {
        (0..N / N_JOINTS)
            .map(|i| {
                (i * N_JOINTS..(i + 1) * N_JOINTS).map(|k| self.reach[k] * (b[k] - a[k]).abs()).sum::<f64>()
            })
            .fold(0.0, f64::max)
    }
}

/// The Euclidean distance of two configurations \[rad\].
#[inline]
pub fn distance<const N: usize>(a: &[f64; N], b: &[f64; N]) -> f64 {
    (0..N).map(|k| (a[k] - b[k]) * (a[k] - b[k])).sum::<f64>().sqrt()
}

/// `a + t (b − a)`.
#[inline]
pub fn lerp<const N: usize>(a: &[f64; N], b: &[f64; N], t: f64) -> [f64; N] {
    std::array::from_fn(|k| a[k] + t * (b[k] - a[k]))
}

/// The length of a polyline \[rad\].
pub fn path_length<const N: usize>(path: &[[f64; N]]) -> f64 {
    path.windows(2).map(|w| distance(&w[0], &w[1])).sum()
}
