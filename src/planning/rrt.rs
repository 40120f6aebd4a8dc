//! RRT-Connect (Kuffner & LaValle, ICRA 2000): two trees, one from the start and one from every
//! goal at once, each extended toward random configurations and greedily connected to the
//! other; every edge is proven free by [`Checker::segment_free`].

use std::time::Instant;

use super::check::Checker;
use super::space::{distance, lerp};
use crate::kinematics::ik::numeric::SplitMix64;

/// Settings of the search.
#[derive(Clone, Copy, Debug)]
pub struct SearchSettings {
    /// The longest edge \[rad, Euclidean\].
    pub range: f64,
    /// Most nodes of both trees together.
    pub max_nodes: usize,
    /// The search stops here.
    pub deadline: Instant,
}

/// How a search ended without a path.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SearchFailure {
    /// The deadline passed.
    Timeout,
    /// The trees reached `max_nodes`.
    NodeLimit,
}

/// A path found: start first, one of the goals last.
#[derive(Clone, Debug, PartialEq)]
pub struct Found<const N: usize> {
    /// The waypoints \[rad\].
    pub path: Vec<[f64; N]>,
    /// Which goal it reaches.
    pub goal: usize,
    /// Extensions tried.
    pub iterations: usize,
    /// Nodes of both trees.
    pub nodes: usize,
}

struct Tree<const N: usize> {
    q: Vec<[f64; N]>,
    /// Parent index; a root's is its goal index with the top bit set.
    parent: Vec<u32>,
}

const ROOT: u32 = 1 << 31;

impl<const N: usize> Tree<N> {
    fn nearest(&self, q: &[f64; N]) -> usize {
        let mut best = (f64::INFINITY, 0);
        for (i, p) in self.q.iter().enumerate() {
            let d: f64 = (0..N).map(|k| (p[k] - q[k]) * (p[k] - q[k])).sum();
            if d < best.0 {
                best = (d, i);
            }
        }
        best.1
    }

    fn push(&mut self, q: [f64; N], parent: u32) -> usize {
        self.q.push(q);
        self.parent.push(parent);
        self.q.len() - 1
    }

    /// The branch from node `i` to its root, and the root's goal index.
    fn branch(&self, mut i: usize) -> (Vec<[f64; N]>, usize) {
        let mut out = vec![self.q[i]];
        while self.parent[i] & ROOT == 0 {
            i = self.parent[i] as usize;
            out.push(self.q[i]);
        }
        (out, (self.parent[i] & !ROOT) as usize)
    }
}

enum Step {
    Trapped,
    Advanced(usize),
    Reached(usize),
}

/// One step of `tree` from its node nearest to `target` toward it, at most `range` long.
fn extend<const N: usize>(
    tree: &mut Tree<N>,
    target: &[f64; N],
    range: f64,
    checker: &mut Checker<'_, '_, N>,
) -> Step {
    let near = tree.nearest(target);
    let from = tree.q[near];
    let d = distance(&from, target);
    let (to, reached) = if d <= range { (*target, true) } else { (lerp(&from, target, range / d), false) };
    if !checker.free(&to) || !checker.segment_free(&from, &to) {
        return Step::Trapped;
    }
    let i = tree.push(to, near as u32);
    if reached { Step::Reached(i) } else { Step::Advanced(i) }
}

/// Searches a path from `start` to any of `goals` (all free and within limits).
pub fn rrt_connect<const N: usize>(
    checker: &mut Checker<'_, '_, N>,
    start: &[f64; N],
    goals: &[[f64; N]],
    settings: &SearchSettings,
    rng: &mut SplitMix64,
) -> Result<Found<N>, SearchFailure> {
    // A straight line first: in an open scene it is the answer.
    for (g, goal) in goals.iter().enumerate() {
        if checker.segment_free(start, goal) {
            return Ok(Found { path: vec![*start, *goal], goal: g, iterations: 0, nodes: 1 + goals.len() });
        }
        if Instant::now() >= settings.deadline {
            return Err(SearchFailure::Timeout);
        }
    }
    let mut a = Tree { q: vec![*start], parent: vec![ROOT] };
    let mut b = Tree { q: goals.to_vec(), parent: (0..goals.len() as u32).map(|g| g | ROOT).collect() };
    // `a` is the start's tree when `a_is_start`.
    let mut a_is_start = true;
    let (lower, upper) = (checker.space().lower, checker.space().upper);
    for iteration in 1.. {
        if iteration % 8 == 0 && Instant::now() >= settings.deadline {
            return Err(SearchFailure::Timeout);
        }
        if a.q.len() + b.q.len() >= settings.max_nodes {
            return Err(SearchFailure::NodeLimit);
        }
        let target: [f64; N] = std::array::from_fn(|k| lower[k] + rng.next_f64() * (upper[k] - lower[k]));
        let new = match extend(&mut a, &target, settings.range, checker) {
            Step::Trapped => None,
            Step::Advanced(i) | Step::Reached(i) => Some(i),
        };
        if let Some(i) = new {
            let q = a.q[i];
            loop {
                match extend(&mut b, &q, settings.range, checker) {
                    Step::Trapped => break,
                    Step::Advanced(_) => continue,
                    Step::Reached(j) => {
                        let (mut from_a, ga) = a.branch(i);
                        let (from_b, gb) = b.branch(j);
                        from_a.reverse();
                        // from_a ends at q, from_b starts at q.
                        from_a.extend_from_slice(&from_b[1..]);
                        let nodes = a.q.len() + b.q.len();
                        let (path, goal) = if a_is_start {
                            (from_a, gb)
                        } else {
                            from_a.reverse();
                            (from_a, ga)
                        };
                        return Ok(Found { path, goal, iterations: iteration, nodes });
                    }
                }
            }
        }
        std::mem::swap(&mut a, &mut b);
        a_is_start = !a_is_start;
    }
    unreachable!("the loop returns")
}
