//! The blended joint-space path of Kunz & Stilman, "Time-Optimal Trajectory Generation for Path
//! Following with Bounded Acceleration and Velocity", RSS 2012, §III ("Path"): the polyline
//! through the waypoints with a circular blend at every inner waypoint.
//!
//! A blend at waypoint `q_i` between the unit directions `ŷ = (q_i − q_{i−1})/‖·‖` and
//! `ẑ = (q_{i+1} − q_i)/‖·‖`, turning by `α = acos(ŷ·ẑ)`, is the arc of the circle tangent to
//! both segments (paper eq. 4–8):
//!
//! ```text
//! ℓ = min(‖q_i − q_{i−1}‖/2, ‖q_{i+1} − q_i‖/2, δ sin(α/2) / (1 − cos(α/2)))   (eq. 4–6)
//! r = ℓ / tan(α/2)                                   radius
//! c = q_i + (ẑ − ŷ)/‖ẑ − ŷ‖ · r / cos(α/2)           centre
//! x̂ = (q_i − ℓ ŷ − c)/‖·‖,  ŷ                        the plane of the circle
//! f(s) = c + r (x̂ cos(s/r) + ŷ sin(s/r)),  s ∈ [0, α r]                          (eq. 7)
//! ```
//!
//! `ℓ` is how far along each segment the blend starts: at most half of each adjacent segment
//! (so consecutive blends never overlap), and at most what keeps the arc within `δ`
//! (`max_deviation`, joint-space Euclidean norm) of the waypoint (eq. 5). The path is
//! parameterised by arc length `s` (so `‖f′(s)‖ = 1`), its tangent `f′` is continuous and its
//! curvature `f″` is piecewise continuous: that is what lets the phase-plane method of
//! [`super::kunz_stilman_timing`] pass waypoints without stopping.
//!
//! Where no blend can be made (`δ = 0`, or the path turns back on itself, `α = π`) the tangent
//! jumps and the arm must stop there; the path is then split at that waypoint into
//! [`PathPiece`]s, each timed from rest to rest.
//!
//! Switching-point candidates (paper §VI-A): the ends of segments (where the curvature jumps:
//! "discontinuities") and, inside each arc, the points where one joint's tangent component is
//! zero (where the acceleration limit curve is not differentiable: `f′_k(s) = 0` at
//! `s = r·atan2(ŷ_k, x̂_k)` mod `πr`).
//!
//! The construction follows the paper's reference implementation (the one in MoveIt, whose
//! tests reproduce it to the digit: see the tests of [`super::time_optimal`]).

/// One segment of a piece.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape<const N: usize> {
    /// A straight segment from `start` to `end` \[rad\], `unit` its direction.
    Linear {
        /// Start \[rad\].
        start: [f64; N],
        /// End \[rad\].
        end: [f64; N],
        /// `(end − start)/‖end − start‖`.
        unit: [f64; N],
    },
    /// A circular arc `c + r (x̂ cos(s/r) + ŷ sin(s/r))`.
    Circular {
        /// Centre `c` \[rad\].
        center: [f64; N],
        /// `x̂`: from the centre to the arc's start.
        x: [f64; N],
        /// `ŷ`: the tangent at the arc's start.
        y: [f64; N],
        /// Radius `r` \[rad\].
        radius: f64,
    },
}

/// A segment placed on the piece: it covers `s ∈ [start, start + length]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Segment<const N: usize> {
    /// Where it starts on the piece \[rad of arc length\].
    pub start: f64,
    /// Its arc length \[rad\].
    pub length: f64,
    /// Its geometry.
    pub shape: Shape<N>,
    /// The polyline segment (waypoint `i` to `i + 1`) it belongs to; a blend at waypoint `i`
    /// belongs to segment `i − 1` on its first half and `i` on its second.
    pub polyline_segment: usize,
    /// For a blend: the waypoint it rounds.
    pub blend_of: Option<usize>,
}

/// A stretch of the path with a continuous tangent, timed from rest to rest.
#[derive(Clone, Debug, PartialEq)]
pub struct PathPiece<const N: usize> {
    /// Its segments, in order, none of zero length.
    pub segments: Vec<Segment<N>>,
    /// Arc length \[rad\].
    pub length: f64,
    /// Switching-point candidates `(s, discontinuity)` inside `(0, length)`, ascending.
    pub switching_points: Vec<(f64, bool)>,
    /// The exact configuration at its end (the waypoint it stops at) \[rad\].
    pub end: [f64; N],
}

/// Derivatives of the path at one point: `f(s)`, `f′(s)`, `f″(s)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathPoint<const N: usize> {
    /// Configuration `f(s)` \[rad\].
    pub q: [f64; N],
    /// Unit tangent `f′(s)` \[rad/rad\].
    pub dq: [f64; N],
    /// Curvature vector `f″(s)` \[1/rad\].
    pub ddq: [f64; N],
}

impl<const N: usize> Segment<N> {
    /// `f, f′, f″` at `s` from the segment's start (a straight segment clamps to its ends).
    #[inline]
    pub fn eval(&self, s: f64) -> PathPoint<N> {
        match &self.shape {
            Shape::Linear { start, end, unit } => {
                let u = (s / self.length).clamp(0.0, 1.0);
                PathPoint {
                    q: std::array::from_fn(|k| (1.0 - u) * start[k] + u * end[k]),
                    dq: *unit,
                    ddq: [0.0; N],
                }
            }
            Shape::Circular { center, x, y, radius } => {
                let (sn, cs) = (s / radius).sin_cos();
                PathPoint {
                    q: std::array::from_fn(|k| center[k] + radius * (x[k] * cs + y[k] * sn)),
                    dq: std::array::from_fn(|k| -x[k] * sn + y[k] * cs),
                    ddq: std::array::from_fn(|k| -(x[k] * cs + y[k] * sn) / radius),
                }
            }
        }
    }

    /// The points inside an arc where a joint's tangent component vanishes, ascending \[rad,
    /// from the segment's start\].
    fn interior_switching_points(&self) -> Vec<f64> {
        let Shape::Circular { x, y, radius, .. } = &self.shape else { return Vec::new() };
        let mut out: Vec<f64> = (0..N)
            .filter_map(|k| {
                let mut angle = y[k].atan2(x[k]);
                if angle < 0.0 {
                    angle += std::f64::consts::PI;
                }
                let s = angle * radius;
                (s < self.length).then_some(s)
            })
            .collect();
        out.sort_by(f64::total_cmp);
        out
    }
}

impl<const N: usize> PathPiece<N> {
    fn from_segments(segments: Vec<Segment<N>>, end: [f64; N]) -> Self {
        let mut switching_points = Vec::new();
        let mut length = 0.0;
        for seg in &segments {
            for s in seg.interior_switching_points() {
                switching_points.push((length + s, false));
            }
            length += seg.length;
            while switching_points.last().is_some_and(|p: &(f64, bool)| p.0 >= length) {
                switching_points.pop();
            }
            switching_points.push((length, true));
        }
        switching_points.pop();
        Self { segments, length, switching_points, end }
    }

    /// The index of the segment holding `s` (the later one at a boundary; the first or last
    /// beyond the ends).
    #[inline]
    pub fn segment_index(&self, s: f64) -> usize {
        self.segments.partition_point(|seg| seg.start <= s).saturating_sub(1)
    }

    /// `f, f′, f″` at `s` \[rad of arc length\]. At a segment boundary the later segment's
    /// derivatives are given; at and beyond the end, the end configuration exactly.
    #[inline]
    pub fn eval(&self, s: f64) -> PathPoint<N> {
        let i = self.segment_index(s);
        let seg = &self.segments[i];
        let mut p = seg.eval(s - seg.start);
        if s >= self.length {
            p.q = self.end;
        }
        p
    }

    /// `f, f′, f″` at `s`, taking the earlier segment at a boundary (the left limit).
    #[inline]
    pub fn eval_left(&self, s: f64) -> PathPoint<N> {
        let i = self.segments.partition_point(|seg| seg.start < s).saturating_sub(1);
        let seg = &self.segments[i];
        seg.eval(s - seg.start)
    }

    /// The next switching-point candidate after `s` and whether it is a discontinuity (the end
    /// of the piece when there is none).
    pub fn next_switching_point(&self, s: f64) -> (f64, bool) {
        let i = self.switching_points.partition_point(|p| p.0 <= s);
        self.switching_points.get(i).copied().unwrap_or((self.length, true))
    }

    /// The polyline segment (waypoint `i` → `i + 1`) that `s` lies on.
    pub fn polyline_segment(&self, s: f64) -> usize {
        let seg = &self.segments[self.segment_index(s)];
        match seg.blend_of {
            // The first half is on the segment ending at the waypoint, the second on the one
            // starting there.
            Some(w) if s - seg.start >= 0.5 * seg.length => w,
            _ => seg.polyline_segment,
        }
    }
}

/// Where the path passes each waypoint most closely.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WaypointOnPath {
    /// The piece.
    pub piece: usize,
    /// Arc length on that piece \[rad\].
    pub s: f64,
}

/// The whole blended path: pieces joined where the arm stops.
#[derive(Clone, Debug, PartialEq)]
pub struct BlendedPath<const N: usize> {
    /// The waypoints, as given \[rad\].
    pub waypoints: Vec<[f64; N]>,
    /// `δ` \[rad\].
    pub max_deviation: f64,
    /// Pieces, each from rest to rest (at least one).
    pub pieces: Vec<PathPiece<N>>,
    /// The point of closest approach to each waypoint.
    pub waypoint_points: Vec<WaypointOnPath>,
}

/// Why a path cannot be built.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PathError {
    /// Fewer than two waypoints.
    #[error("a path needs at least 2 waypoints, found {0}")]
    TooFewWaypoints(usize),
    /// `max_deviation` negative or not finite.
    #[error("max_deviation must be a finite number at least 0 (got {0})")]
    BadMaxDeviation(f64),
    /// A waypoint holds a non-finite number.
    #[error("waypoint {0} holds a number that is not finite")]
    NotFinite(usize),
}

/// Segments shorter than this are dropped (the reference implementation's 1e-6).
const MIN_SEGMENT: f64 = 1e-6;

fn sub<const N: usize>(a: &[f64; N], b: &[f64; N]) -> [f64; N] {
    std::array::from_fn(|k| a[k] - b[k])
}

fn norm<const N: usize>(a: &[f64; N]) -> f64 {
    a.iter().map(|v| v * v).sum::<f64>().sqrt()
}

fn scaled<const N: usize>(a: &[f64; N], f: f64) -> [f64; N] {
    a.map(|v| v * f)
}

/// The blend of eq. 4–8 between `start` (the midpoint before waypoint `w`), `corner` (the
/// waypoint) and `end` (the midpoint after): `None` when it has no length (collinear, a
/// reversal, or a degenerate segment).
fn blend<const N: usize>(
    start: &[f64; N],
    corner: &[f64; N],
    end: &[f64; N],
    max_deviation: f64,
) -> Option<(Shape<N>, f64)> {
    let d0 = sub(corner, start);
    let d1 = sub(end, corner);
    let (n0, n1) = (norm(&d0), norm(&d1));
    if n0 < MIN_SEGMENT || n1 < MIN_SEGMENT {
        return None;
    }
    let y_hat = scaled(&d0, 1.0 / n0);
    let z_hat = scaled(&d1, 1.0 / n1);
    if norm(&sub(&y_hat, &z_hat)) < MIN_SEGMENT {
        return None;
    }
    let cos_alpha = y_hat.iter().zip(&z_hat).map(|(a, b)| a * b).sum::<f64>().clamp(-1.0, 1.0);
    let alpha = cos_alpha.acos();
    let half = 0.5 * alpha;
    let ell = n0.min(n1).min(max_deviation * half.sin() / (1.0 - half.cos()));
    let radius = ell / half.tan();
    let length = alpha * radius;
    if length.is_nan() || length <= MIN_SEGMENT || !radius.is_finite() {
        return None;
    }
    let bisector = sub(&z_hat, &y_hat);
    let nb = norm(&bisector);
    let center: [f64; N] = std::array::from_fn(|k| corner[k] + bisector[k] / nb * radius / half.cos());
    let x0: [f64; N] = std::array::from_fn(|k| corner[k] - ell * y_hat[k] - center[k]);
    let x = scaled(&x0, 1.0 / norm(&x0));
    Some((Shape::Circular { center, x, y: y_hat, radius }, length))
}

impl<const N: usize> BlendedPath<N> {
    /// The path through `waypoints` with blends of at most `max_deviation` \[rad\].
    pub fn new(waypoints: &[[f64; N]], max_deviation: f64) -> Result<Self, PathError> {
        if waypoints.len() < 2 {
            return Err(PathError::TooFewWaypoints(waypoints.len()));
        }
        if !(max_deviation.is_finite() && max_deviation >= 0.0) {
            return Err(PathError::BadMaxDeviation(max_deviation));
        }
        if let Some(i) = waypoints.iter().position(|w| !w.iter().all(|v| v.is_finite())) {
            return Err(PathError::NotFinite(i));
        }
        // Repeated waypoints are one waypoint: `kept[j]` is the given index of the j-th kept
        // one, `index_of[i]` the kept index of given waypoint i.
        let mut kept: Vec<usize> = vec![0];
        let mut index_of = vec![0usize; waypoints.len()];
        for i in 1..waypoints.len() {
            if norm(&sub(&waypoints[i], &waypoints[*kept.last().unwrap_or(&0)])) > MIN_SEGMENT {
                kept.push(i);
            }
            index_of[i] = kept.len() - 1;
        }
        let reduced: Vec<[f64; N]> = kept.iter().map(|&i| waypoints[i]).collect();
        let mut path = Self::build(&reduced, max_deviation);
        // Back to the given numbering: kept segment j ends at given waypoint kept[j + 1].
        for piece in &mut path.pieces {
            for seg in &mut piece.segments {
                seg.polyline_segment = kept.get(seg.polyline_segment + 1).map_or(0, |&i| i - 1);
                seg.blend_of = seg.blend_of.map(|j| kept[j]);
            }
        }
        path.waypoint_points = index_of.iter().map(|&j| path.waypoint_points[j]).collect();
        path.waypoints = waypoints.to_vec();
        Ok(path)
    }

    /// The construction on waypoints of which no two consecutive ones coincide.
    fn build(waypoints: &[[f64; N]], max_deviation: f64) -> Self {
        let n = waypoints.len();
        let mut pieces = Vec::new();
        let mut segments: Vec<Segment<N>> = Vec::new();
        let mut waypoint_points = vec![WaypointOnPath { piece: 0, s: 0.0 }; n];
        let mut s = 0.0;
        let mut cursor = waypoints[0];
        // A linear segment from the cursor to `to`, on polyline segment `i`.
        let push_linear = |segments: &mut Vec<Segment<N>>, s: &mut f64, from: [f64; N], to: [f64; N], i| {
            let d = sub(&to, &from);
            let len = norm(&d);
            if len > MIN_SEGMENT {
                segments.push(Segment {
                    start: *s,
                    length: len,
                    shape: Shape::Linear { start: from, end: to, unit: scaled(&d, 1.0 / len) },
                    polyline_segment: i,
                    blend_of: None,
                });
                *s += len;
            }
        };
        for w in 1..n {
            let last = w == n - 1;
            let blended = if !last && max_deviation > 0.0 {
                let mid0: [f64; N] = std::array::from_fn(|k| 0.5 * (waypoints[w - 1][k] + waypoints[w][k]));
                let mid1: [f64; N] = std::array::from_fn(|k| 0.5 * (waypoints[w][k] + waypoints[w + 1][k]));
                blend(&mid0, &waypoints[w], &mid1, max_deviation)
            } else {
                None
            };
            match blended {
                Some((shape, length)) => {
                    let seg =
                        Segment { start: 0.0, length, shape, polyline_segment: w - 1, blend_of: Some(w) };
                    let arc_start = seg.eval(0.0).q;
                    let arc_end = seg.eval(length).q;
                    push_linear(&mut segments, &mut s, cursor, arc_start, w - 1);
                    waypoint_points[w] = WaypointOnPath { piece: pieces.len(), s: s + 0.5 * length };
                    segments.push(Segment { start: s, ..seg });
                    s += length;
                    cursor = arc_end;
                }
                None => {
                    push_linear(&mut segments, &mut s, cursor, waypoints[w], w - 1);
                    cursor = waypoints[w];
                    // Does the tangent jump here? Then the arm stops: the piece ends.
                    let turns = !last && {
                        let d0 = sub(&waypoints[w], &waypoints[w - 1]);
                        let d1 = sub(&waypoints[w + 1], &waypoints[w]);
                        let (n0, n1) = (norm(&d0), norm(&d1));
                        n0 > MIN_SEGMENT
                            && n1 > MIN_SEGMENT
                            && norm(&sub(&scaled(&d0, 1.0 / n0), &scaled(&d1, 1.0 / n1))) >= MIN_SEGMENT
                    };
                    waypoint_points[w] = WaypointOnPath { piece: pieces.len(), s };
                    if (turns || last) && !segments.is_empty() {
                        pieces.push(PathPiece::from_segments(std::mem::take(&mut segments), waypoints[w]));
                        s = 0.0;
                    } else if last {
                        // Every waypoint the same: one piece of zero length.
                        waypoint_points[w].piece = pieces.len().saturating_sub(1);
                    }
                }
            }
        }
        if pieces.is_empty() {
            // No motion at all: a single degenerate piece at the first waypoint.
            pieces.push(PathPiece {
                segments: vec![Segment {
                    start: 0.0,
                    length: 0.0,
                    shape: Shape::Linear { start: waypoints[0], end: waypoints[0], unit: [0.0; N] },
                    polyline_segment: 0,
                    blend_of: None,
                }],
                length: 0.0,
                switching_points: Vec::new(),
                end: waypoints[0],
            });
            waypoint_points.fill(WaypointOnPath { piece: 0, s: 0.0 });
        }
        // A waypoint that ended a piece is that piece's end; clamp pieces past the last.
        let last_piece = pieces.len() - 1;
        for p in &mut waypoint_points {
            p.piece = p.piece.min(last_piece);
            p.s = p.s.min(pieces[p.piece].length);
        }
        Self { waypoints: waypoints.to_vec(), max_deviation, pieces, waypoint_points }
    }

    /// Total arc length \[rad\].
    pub fn length(&self) -> f64 {
        self.pieces.iter().map(|p| p.length).sum()
    }
}

/// The distance \[rad\] from `q` to the polyline through `waypoints` (joint-space Euclidean).
pub fn distance_to_polyline<const N: usize>(waypoints: &[[f64; N]], q: &[f64; N]) -> f64 {
    let mut best = f64::INFINITY;
    for w in waypoints.windows(2) {
        let d = sub(&w[1], &w[0]);
        let dd: f64 = d.iter().map(|v| v * v).sum();
        let t = if dd > 0.0 {
            (d.iter().zip(q.iter().zip(&w[0])).map(|(a, (b, c))| a * (b - c)).sum::<f64>() / dd)
                .clamp(0.0, 1.0)
        } else {
            0.0
        };
        let p: [f64; N] = std::array::from_fn(|k| w[0][k] + t * d[k]);
        best = best.min(norm(&sub(q, &p)));
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blend_is_tangent_and_within_the_deviation() {
        let w = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]];
        let path = BlendedPath::new(&w, 0.1).unwrap();
        assert_eq!(path.pieces.len(), 1);
        let p = &path.pieces[0];
        assert_eq!(p.segments.len(), 3);
        // The closest approach to the corner is δ away.
        let mid = p.eval(path.waypoint_points[1].s);
        let d = norm(&sub(&mid.q, &w[1]));
        assert!((d - 0.1).abs() < 1e-12, "{d}");
        // Tangent continuous at both ends of the arc, unit everywhere.
        for b in [p.segments[1].start, p.segments[2].start] {
            let l = p.eval_left(b);
            let r = p.eval(b);
            assert!(norm(&sub(&l.dq, &r.dq)) < 1e-12);
            assert!(norm(&sub(&l.q, &r.q)) < 1e-12);
        }
        for i in 0..=100 {
            let pt = p.eval(p.length * i as f64 / 100.0);
            assert!((norm(&pt.dq) - 1.0).abs() < 1e-12);
            assert!(distance_to_polyline(&w, &pt.q) <= 0.1 + 1e-12);
        }
        assert_eq!(p.eval(p.length).q, w[2]);
    }

    #[test]
    fn blends_use_at_most_half_of_each_segment() {
        let w = [[0.0, 0.0], [0.2, 0.0], [0.2, 0.2], [0.0, 0.2]];
        let path = BlendedPath::new(&w, 10.0).unwrap();
        let p = &path.pieces[0];
        // Huge δ: each 0.2-long segment is used half by each blend, so no straight part remains
        // between the two arcs.
        let arcs = p.segments.iter().filter(|s| s.blend_of.is_some()).count();
        assert_eq!(arcs, 2);
        assert_eq!(p.segments.len(), 4);
        let quarter = std::f64::consts::FRAC_PI_2 * 0.1;
        assert!((p.length - (0.1 + 2.0 * quarter + 0.1)).abs() < 1e-12);
    }

    #[test]
    fn no_blend_splits_the_path_at_each_corner() {
        let w = [[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]];
        let path = BlendedPath::new(&w, 0.0).unwrap();
        // The collinear waypoint 1 does not stop the arm; the corners 2 and 3 do.
        assert_eq!(path.pieces.len(), 3);
        assert_eq!(path.waypoint_points[1], WaypointOnPath { piece: 0, s: 1.0 });
        assert_eq!(path.waypoint_points[2], WaypointOnPath { piece: 0, s: 2.0 });
        assert_eq!(path.waypoint_points[3], WaypointOnPath { piece: 1, s: 1.0 });
        assert_eq!(path.waypoint_points[4], WaypointOnPath { piece: 2, s: 2.0 });
        // A reversal cannot be blended either.
        let back = BlendedPath::new(&[[0.0], [1.0], [0.0]], 0.5).unwrap();
        assert_eq!(back.pieces.len(), 2);
    }

    #[test]
    fn arc_switching_points_are_where_a_joint_stops() {
        let w = [[0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [2.0, 0.0, 0.5]];
        let path = BlendedPath::new(&w, 0.3).unwrap();
        let p = &path.pieces[0];
        for &(s, disc) in &p.switching_points {
            if !disc {
                let t = p.eval(s).dq;
                assert!(t.iter().any(|v| v.abs() < 1e-9), "{t:?}");
            }
        }
        assert!(p.switching_points.iter().any(|p| !p.1));
    }

    #[test]
    fn bad_paths_are_refused() {
        assert_eq!(BlendedPath::<2>::new(&[[0.0, 0.0]], 0.1), Err(PathError::TooFewWaypoints(1)));
        assert_eq!(BlendedPath::new(&[[0.0], [1.0]], -0.1), Err(PathError::BadMaxDeviation(-0.1)));
        assert_eq!(BlendedPath::new(&[[0.0], [f64::NAN]], 0.1), Err(PathError::NotFinite(1)));
    }
}
