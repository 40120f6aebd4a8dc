//! Motion planning: a collision-free motion of one arm (7 joints, the rest of the robot held)
//! or both (14 joints) from a start to any of several goals, through a [`Scene`], on the exact
//! geometry the collision checker uses.
//!
//! The stages, each its own module:
//! - [`space`]: the joints that move, their limits and the reach that bounds how far the
//!   robot's points move when they turn;
//! - [`check`]: configurations and motions proven free (a motion by intervals that each
//!   configuration's clearance covers, so no contact is stepped over);
//! - [`rrt`]: the search, RRT-Connect from the start and from every goal at once;
//! - [`simplify`]: greedy vertex removal and random shortcuts;
//! - [`prove_blends`] (here): the blends that the time-optimal timing puts at the path's corners
//!   (the only parts of the timed motion off the proven edges) are proven free in turn; a
//!   blend that is not is shrunk by waypoints placed on its two edges near the corner, and after
//!   [`MAX_BLEND_ROUNDS`] rounds the path is left without blends (the arm stops at its
//!   waypoints). The timing itself is `/trajectory`'s: it changes the speed along the blended
//!   path, not the path.
//!
//! Every stage is deterministic for a given seed and stops at its deadline.

pub mod check;
pub mod rrt;
pub mod simplify;
pub mod space;

use std::time::{Duration, Instant};

use crate::collision::query::{DistanceReport, Scene};
use crate::kinematics::ik::numeric::SplitMix64;
use crate::trajectory::kunz_stilman_path::{BlendedPath, PathError, Shape};
use check::{CheckCounts, Checker};
use rrt::{SearchFailure, SearchSettings};
use simplify::SimplifySettings;
use space::distance;

/// Settings of one plan.
#[derive(Clone, Copy, Debug)]
pub struct PlanSettings {
    /// The random generator's seed: the same problem with the same seed gives the same path.
    pub seed: u64,
    /// Search and simplification stop at this deadline.
    pub deadline: Instant,
    /// Shortcut the path found (default true).
    pub simplify: bool,
    /// The longest edge of the search \[rad\].
    pub range: f64,
    /// Most nodes of the search's trees.
    pub max_nodes: usize,
    /// Random shortcut attempts.
    pub shortcuts: usize,
    /// `Some(step)` \[m\]: the search and the shortcuts only sample their edges (configurations
    /// at most `step` of point displacement apart), and the final path's edges are then proven
    /// free; when one is not, the plan is searched again with every edge proven. `None`: every
    /// edge is proven as it is made.
    pub sample_step: Option<f64>,
}

impl PlanSettings {
    /// Defaults, with the deadline `timeout` from now.
    pub fn new(seed: u64, timeout: Duration) -> Self {
        PlanSettings {
            seed,
            deadline: Instant::now() + timeout,
            simplify: true,
            range: 1.0,
            max_nodes: 200_000,
            shortcuts: 40,
            sample_step: Some(0.1),
        }
    }
}

/// A plan's path, or why there is none.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanReport<const N: usize> {
    /// The simplified path (start first, the goal last) \[rad\], or how the search ended.
    pub outcome: Result<Vec<[f64; N]>, SearchFailure>,
    /// The path as the search found it.
    pub raw: Vec<[f64; N]>,
    /// Which goal the path reaches.
    pub goal: usize,
    /// Extensions of the search.
    pub iterations: usize,
    /// Nodes of both trees.
    pub nodes: usize,
    /// The search's wall time.
    pub search_time: Duration,
    /// The simplification's wall time.
    pub simplify_time: Duration,
    /// Configurations and motions tested.
    pub counts: CheckCounts,
}

/// Plans from `start` to any of `goals` (each free of collision and within the limits: the
/// caller checks them and says which is at fault).
pub fn plan<const N: usize>(
    checker: &mut Checker<'_, '_, N>,
    start: &[f64; N],
    goals: &[[f64; N]],
    settings: &PlanSettings,
) -> PlanReport<N> {
    let Some(step) = settings.sample_step else { return plan_once(checker, start, goals, settings) };
    checker.sampled = Some(step);
    let mut report = plan_once(checker, start, goals, settings);
    checker.sampled = None;
    let t = Instant::now();
    let proven = match &report.outcome {
        Ok(path) => path.windows(2).all(|w| checker.segment_free(&w[0], &w[1])),
        Err(_) => true,
    };
    report.simplify_time += t.elapsed();
    if proven {
        report.counts = checker.counts;
        return report;
    }
    let mut again = plan_once(checker, start, goals, settings);
    again.search_time += report.search_time + report.simplify_time;
    again
}

fn plan_once<const N: usize>(
    checker: &mut Checker<'_, '_, N>,
    start: &[f64; N],
    goals: &[[f64; N]],
    settings: &PlanSettings,
) -> PlanReport<N> {
    let mut rng = SplitMix64::new(settings.seed ^ 0x5851_F42D_4C95_7F2D);
    let t0 = Instant::now();
    let search =
        SearchSettings { range: settings.range, max_nodes: settings.max_nodes, deadline: settings.deadline };
    let found = rrt::rrt_connect(checker, start, goals, &search, &mut rng);
    let search_time = t0.elapsed();
    let mut report = PlanReport {
        outcome: Err(SearchFailure::Timeout),
        raw: Vec::new(),
        goal: 0,
        iterations: 0,
        nodes: 0,
        search_time,
        simplify_time: Duration::ZERO,
        counts: checker.counts,
    };
    let found = match found {
        Ok(f) => f,
        Err(e) => {
            report.outcome = Err(e);
            return report;
        }
    };
    let t1 = Instant::now();
    let mut path = found.path.clone();
    if settings.simplify && path.len() > 2 {
        path = simplify::drop_vertices(checker, &path);
        let s = SimplifySettings { shortcuts: settings.shortcuts, deadline: settings.deadline };
        path = simplify::shortcut(checker, path, &s, &mut rng);
        path = simplify::drop_vertices(checker, &path);
    }
    path = simplify::drop_collinear(path);
    report.simplify_time = t1.elapsed();
    report.raw = found.path;
    report.goal = found.goal;
    report.iterations = found.iterations;
    report.nodes = found.nodes;
    report.counts = checker.counts;
    report.outcome = Ok(path);
    report
}

/// Rounds of blend shrinking before the path is left without blends.
pub const MAX_BLEND_ROUNDS: usize = 4;

/// A path whose blended motion is proven free: what a time-optimal timing with these
/// waypoints and this `max_deviation` follows (the timing changes the speed along the blended
/// path, never its geometry, whatever its limits).
#[derive(Clone, Debug, PartialEq)]
pub struct ProvenBlends<const N: usize> {
    /// The waypoints to time through: the path, with points added on its edges near each
    /// shrunk blend's corner \[rad\].
    pub waypoints: Vec<[f64; N]>,
    /// The largest blend deviation to use \[rad\] (0: the arm stops at every waypoint).
    pub max_deviation: f64,
    /// Blends that were shrunk.
    pub shrunk_blends: usize,
}

/// The blends of `path` that are not proven free: the waypoint each rounds, and how far from
/// it the blend begins \[rad\].
pub fn blocked_blends<const N: usize>(
    checker: &mut Checker<'_, '_, N>,
    path: &BlendedPath<N>,
) -> Vec<(usize, f64)> {
    let reach = checker.space().reach;
    let mut out = Vec::new();
    for piece in &path.pieces {
        for seg in &piece.segments {
            let (Shape::Circular { x, y, .. }, Some(w)) = (&seg.shape, seg.blend_of) else { continue };
            // |f′_k(s)| ≤ √(x_k² + y_k²) on an arc.
            let speed: f64 = (0..N).map(|k| reach[k] * x[k].hypot(y[k])).sum();
            if !checker.motion_free(seg.length, speed, |s| seg.eval(s).q) {
                out.push((w, distance(&seg.eval(0.0).q, &path.waypoints[w])));
            }
        }
    }
    out
}

/// The waypoints and blend deviation with which the time-optimal motion along `path` (whose
/// edges are proven free) is proven free, blends included (see the module's documentation).
pub fn prove_blends<const N: usize>(
    checker: &mut Checker<'_, '_, N>,
    path: &[[f64; N]],
    max_deviation: f64,
) -> Result<ProvenBlends<N>, PathError> {
    let mut waypoints = path.to_vec();
    let mut shrunk = 0;
    if max_deviation > 0.0 {
        for _ in 0..MAX_BLEND_ROUNDS {
            let blended = BlendedPath::new(&waypoints, max_deviation)?;
            let blocked = blocked_blends(checker, &blended);
            if blocked.is_empty() {
                return Ok(ProvenBlends { waypoints, max_deviation, shrunk_blends: shrunk });
            }
            shrunk += blocked.len();
            // Two points on the corner's edges, a quarter of the blend's reach from it: the new
            // blend there is confined to an eighth of the old one's.
            let mut next = Vec::with_capacity(waypoints.len() + 2 * blocked.len());
            for (i, q) in waypoints.iter().enumerate() {
                match blocked.iter().find(|b| b.0 == i) {
                    Some(&(_, reach)) if i > 0 && i + 1 < waypoints.len() => {
                        let toward =
                            |p: &[f64; N]| space::lerp(q, p, (0.25 * reach / distance(q, p)).min(0.25));
                        next.push(toward(&waypoints[i - 1]));
                        next.push(*q);
                        next.push(toward(&waypoints[i + 1]));
                    }
                    _ => next.push(*q),
                }
            }
            waypoints = next;
        }
    }
    Ok(ProvenBlends { waypoints: path.to_vec(), max_deviation: 0.0, shrunk_blends: shrunk })
}

/// The smallest distance \[m\] over the checked pairs (the robot's own, obstacles, held objects)
/// at each of `configurations` (negative: a penetration depth); infinite when none is checked.
pub fn clearance<const N: usize>(
    scene: &Scene,
    checker: &mut Checker<'_, '_, N>,
    configurations: &[[f64; N]],
) -> f64 {
    let mut report = DistanceReport::default();
    let mut best = f64::INFINITY;
    for q in configurations {
        checker.free_with(q, 0.0);
        scene.distances(checker.scratch(), 0.0, &mut report);
        best = best.min(report.min_distance());
    }
    best
}
