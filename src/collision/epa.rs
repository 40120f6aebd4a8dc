//! The penetration depth of two overlapping convex shapes: the Expanding Polytope Algorithm
//! (van den Bergen 2001, §4.3.7) on their Minkowski difference, started from GJK's simplex.
//!
//! Why not `parry3d`'s: it stops only when the polytope's nearest face is within 100 machine
//! epsilons of the support point found along its normal. A curved shape (the cylinders and
//! capsules of the arm's links) never gets there, so every depth ran all 100 expansions. This
//! one stops at a length tolerance ([`DEPTH_TOLERANCE`], far below any depth worth reporting)
//! and finds the origin's projection on a face in closed form, so that a face costs a cross
//! product and three dot products. The buffers stay in [`Epa`] between calls: no allocation
//! once warm.
//!
//! Frames: `pos12` is the second shape's frame in the first's, as in `parry3d`'s GJK; every
//! point and the normal are in the first shape's frame \[m\].

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use parry3d_f64::math::{Pose, Vector};
use parry3d_f64::query::gjk::{CsoPoint, VoronoiSimplex};
use parry3d_f64::shape::SupportMap;

/// The expansion stops when the depth is known to this length \[m\]: the nearest face's
/// distance and the support distance along its normal bracket the depth.
pub const DEPTH_TOLERANCE: f64 = 1e-8;

/// The expansions at most; the tolerance is reached long before on the robot's shapes.
const MAX_EXPANSIONS: usize = 128;

/// A face of the polytope: three vertex indices (counter-clockwise seen from outside), the
/// face across each edge (`adj[i]` across `pts[i] → pts[i+1]`), its outward unit normal (zero
/// when degenerate) and the barycentric coordinates of the origin's projection on its plane.
#[derive(Clone, Copy, Debug)]
struct Face {
    pts: [usize; 3],
    adj: [usize; 3],
    normal: Vector,
    bary: [f64; 3],
    deleted: bool,
}

impl Face {
    /// The face of `pts` and whether the origin projects inside it (the faces the expansion
    /// visits: the nearest point of the polytope lies in one of them).
    fn new(v: &[CsoPoint], pts: [usize; 3], adj: [usize; 3]) -> (Face, bool) {
        let (a, b, c) = (v[pts[0]].point, v[pts[1]].point, v[pts[2]].point);
        let n = (b - a).cross(c - a);
        let area2 = n.length_squared();
        if area2 <= 1e-30 {
            return (Face { pts, adj, normal: Vector::ZERO, bary: [1.0, 0.0, 0.0], deleted: false }, false);
        }
        // The projection p = n (n·a) / |n|²; its barycentric coordinates are the signed areas
        // of the sub-triangles over the whole.
        let p = n * (n.dot(a) / area2);
        let u = (b - p).cross(c - p).dot(n) / area2;
        let w = (a - p).cross(b - p).dot(n) / area2;
        let bary = [u, 1.0 - u - w, w];
        const SLACK: f64 = -1e-10;
        let inside = bary.iter().all(|&x| x >= SLACK);
        let normal = n / area2.sqrt();
        (Face { pts, adj, normal, bary, deleted: false }, inside)
    }

    /// The points of the two shapes that the origin's projection on this face stands for.
    fn witnesses(&self, v: &[CsoPoint]) -> (Vector, Vector) {
        let [i, j, k] = self.pts;
        let [u, vv, w] = self.bary;
        (v[i].orig1 * u + v[j].orig1 * vv + v[k].orig1 * w, v[i].orig2 * u + v[j].orig2 * vv + v[k].orig2 * w)
    }

    /// The index in `pts` that follows vertex `id`.
    fn next(&self, id: usize) -> usize {
        if self.pts[0] == id {
            1
        } else if self.pts[1] == id {
            2
        } else {
            0
        }
    }

    /// Whether the new vertex `pt` sees this face (on or above its plane), or would make a
    /// degenerate face with the edge opposite `opp`.
    fn seen_by(&self, v: &[CsoPoint], pt: usize, opp: usize) -> bool {
        let p0 = v[self.pts[opp]].point;
        let p1 = v[self.pts[(opp + 1) % 3]].point;
        let p2 = v[self.pts[(opp + 2) % 3]].point;
        let q = v[pt].point;
        (q - p0).dot(self.normal) >= -1e-14 || (p2 - p1).cross(q - p1).length_squared() <= 1e-30
    }
}

/// A face on the heap, nearest first.
#[derive(Clone, Copy, PartialEq)]
struct Queued {
    distance: f64,
    face: usize,
}

impl Eq for Queued {}
impl PartialOrd for Queued {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Queued {
    fn cmp(&self, other: &Self) -> Ordering {
        other.distance.total_cmp(&self.distance)
    }
}

/// The buffers of the expansion.
#[derive(Default)]
pub struct Epa {
    vertices: Vec<CsoPoint>,
    faces: Vec<Face>,
    heap: BinaryHeap<Queued>,
    /// Edges of the visible region's border: (face, index in it of the vertex opposite).
    silhouette: Vec<(usize, usize)>,
    /// Expansions made (for tests and benchmarks).
    pub expansions: u64,
}

impl Epa {
    /// The deepest points of two overlapping shapes and the normal: `(p1, p2, n)` with `p1` on
    /// the first shape, `p2` on the second (first shape's frame) and the depth `(p1 − p2)·n`
    /// within [`DEPTH_TOLERANCE`]. `simplex` is GJK's on the same pair, holding the origin.
    /// `None` when the simplex does not enclose the origin or the polytope degenerates.
    pub fn closest_points<G1, G2>(
        &mut self,
        pos12: &Pose,
        g1: &G1,
        g2: &G2,
        simplex: &VoronoiSimplex,
    ) -> Option<(Vector, Vector, Vector)>
    where
        G1: ?Sized + SupportMap,
        G2: ?Sized + SupportMap,
    {
        self.vertices.clear();
        self.faces.clear();
        self.heap.clear();
        self.silhouette.clear();
        let support = |dir: Vector| CsoPoint::from_shapes(pos12, g1, g2, dir);
        for i in 0..=simplex.dimension() {
            self.vertices.push(*simplex.point(i));
        }
        if simplex.dimension() == 0 {
            // Touching at one point: a second vertex from an axis direction.
            let first = self.vertices[0].point;
            let other = [Vector::X, Vector::Y, Vector::Z, -Vector::X, -Vector::Y, -Vector::Z]
                .into_iter()
                .map(support)
                .find(|p| (p.point - first).length_squared() > 1e-28);
            match other {
                Some(p) => self.vertices.push(p),
                None => return Some((self.vertices[0].orig1, self.vertices[0].orig2, Vector::Y)),
            }
        }
        if self.vertices.len() == 4 {
            let v = &mut self.vertices;
            if (v[1] - v[0]).cross(v[2] - v[0]).dot(v[3] - v[0]) > 0.0 {
                v.swap(1, 2);
            }
            let tetra = [
                ([0, 1, 2], [3, 1, 2]),
                ([1, 3, 2], [3, 2, 0]),
                ([0, 2, 3], [0, 1, 3]),
                ([0, 3, 1], [2, 1, 0]),
            ];
            let mut any = false;
            for (i, (pts, adj)) in tetra.into_iter().enumerate() {
                let (f, inside) = Face::new(&self.vertices, pts, adj);
                self.faces.push(f);
                if inside {
                    any = true;
                    self.heap.push(Queued { distance: f.normal.dot(self.vertices[pts[0]].point), face: i });
                }
            }
            if !any {
                return None;
            }
        } else {
            // A segment or a triangle: made a double-sided triangle, both faces at distance 0.
            if self.vertices.len() == 2 {
                let d = (self.vertices[1].point - self.vertices[0].point).normalize_or_zero();
                let o = if d.x.abs() > d.z.abs() {
                    Vector::new(-d.y, d.x, 0.0)
                } else {
                    Vector::new(0.0, -d.z, d.y)
                };
                self.vertices.push(support(o.normalize_or_zero()));
            }
            self.faces.push(Face::new(&self.vertices, [0, 1, 2], [1, 1, 1]).0);
            self.faces.push(Face::new(&self.vertices, [0, 2, 1], [0, 0, 0]).0);
            self.heap.push(Queued { distance: 0.0, face: 0 });
            self.heap.push(Queued { distance: 0.0, face: 1 });
        }

        let mut nearest = self.heap.peek()?.face;
        let mut upper = f64::INFINITY;
        let mut expansions = 0;
        while let Some(Queued { distance, face: id }) = self.heap.pop() {
            let face = self.faces[id];
            if face.deleted {
                continue;
            }
            nearest = id;
            // `distance` is below the depth (the nearest face of a polytope inside the
            // difference), `upper` above it (the nearest supporting plane found).
            let p = support(face.normal);
            upper = upper.min(p.point.dot(face.normal));
            if upper - distance <= DEPTH_TOLERANCE || expansions == MAX_EXPANSIONS {
                break;
            }
            expansions += 1;
            let new = self.vertices.len();
            self.vertices.push(p);
            self.faces[id].deleted = true;
            for e in 0..3 {
                let adj = face.adj[e];
                let opp = self.faces[adj].next(face.pts[e]);
                self.silhouette_from(new, adj, opp);
            }
            if self.silhouette.is_empty() {
                return None;
            }
            let first = self.faces.len();
            for s in 0..self.silhouette.len() {
                let (f, opp) = self.silhouette[s];
                if self.faces[f].deleted {
                    continue;
                }
                let me = self.faces.len();
                let pts = [self.faces[f].pts[(opp + 2) % 3], self.faces[f].pts[(opp + 1) % 3], new];
                let (nf, inside) = Face::new(&self.vertices, pts, [f, me + 1, me.wrapping_sub(1)]);
                self.faces[f].adj[(opp + 1) % 3] = me;
                self.faces.push(nf);
                if inside {
                    let d = nf.normal.dot(self.vertices[pts[0]].point);
                    if d < distance {
                        // Rounding made the polytope non-convex: the face popped is the answer.
                        let (p1, p2) = face.witnesses(&self.vertices);
                        self.expansions += expansions as u64;
                        return Some((p1, p2, face.normal));
                    }
                    self.heap.push(Queued { distance: d, face: me });
                }
            }
            let last = self.faces.len() - 1;
            if first > last {
                return None;
            }
            self.faces[first].adj[2] = last;
            self.faces[last].adj[1] = first;
            self.silhouette.clear();
        }
        self.expansions += expansions as u64;
        let f = &self.faces[nearest];
        let (p1, p2) = f.witnesses(&self.vertices);
        Some((p1, p2, f.normal))
    }

    /// Deletes the faces the new vertex `pt` sees, from face `id` reached across the edge
    /// opposite its vertex `opp`, and records the border edges.
    fn silhouette_from(&mut self, pt: usize, id: usize, opp: usize) {
        if self.faces[id].deleted {
            return;
        }
        if !self.faces[id].seen_by(&self.vertices, pt, opp) {
            self.silhouette.push((id, opp));
            return;
        }
        self.faces[id].deleted = true;
        let f = self.faces[id];
        let (e1, e2) = ((opp + 2) % 3, opp);
        let (a1, a2) = (f.adj[e1], f.adj[e2]);
        let o1 = self.faces[a1].next(f.pts[e1]);
        let o2 = self.faces[a2].next(f.pts[e2]);
        self.silhouette_from(pt, a1, o1);
        self.silhouette_from(pt, a2, o2);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::collision::narrow::point_signed_distance;
    use crate::collision::shape::Shape;
    use parry3d_f64::query::gjk::{self, GJKResult};
    use parry3d_f64::shape::{Ball, Triangle};

    /// GJK on the pair, then the expansion: the depth `(p1 − p2)·n`, or `None` if apart.
    fn depth<G1: SupportMap, G2: SupportMap>(epa: &mut Epa, pos12: &Pose, g1: &G1, g2: &G2) -> Option<f64> {
        let mut simplex = VoronoiSimplex::new();
        let dir = pos12.translation.try_normalize().unwrap_or(Vector::X);
        simplex.reset(CsoPoint::from_shapes(pos12, g1, g2, dir));
        match gjk::closest_points(pos12, g1, g2, f64::INFINITY, true, &mut simplex) {
            GJKResult::Intersection => {
                let (p1, p2, n) = epa.closest_points(pos12, g1, g2, &simplex).expect("a depth");
                assert!((n.length() - 1.0).abs() < 1e-12);
                // The witnesses lie along the normal, as far apart as the depth.
                let d = (p1 - p2).dot(n);
                assert!(((p1 - p2).length() - d).abs() < 1e-6, "{p1} {p2} {n}");
                Some(d)
            }
            _ => None,
        }
    }

    fn pose(i: usize, reach: f64) -> Pose {
        let f = i as f64;
        let t = Vector::new((f * 0.37).sin(), (f * 0.71).cos(), (f * 0.13).sin()) * reach;
        let axis = Vector::new((f * 1.3).cos(), (f * 0.9).sin(), 0.5).normalize();
        Pose::from_parts(t, parry3d_f64::math::Rotation::from_axis_angle(axis, f * 0.77))
    }

    #[test]
    fn depth_of_a_ball_in_a_cylinder_and_a_box_matches_the_closed_form() {
        let mut epa = Epa::default();
        let ball = Ball::new(0.04);
        let shapes = [
            Shape::Cylinder { radius: 0.06, half_length: 0.1 },
            Shape::Capsule { radius: 0.05, half_length: 0.08 },
            Shape::Box { half: [0.05, 0.03, 0.09] },
        ];
        let mut checked = 0;
        for shape in &shapes {
            for i in 0..400 {
                // The ball at pos12 in the shape's frame; its centre in that frame.
                let pos12 = pose(i, 0.11);
                let c = pos12.translation;
                let (sd, _, _) = point_signed_distance(shape, &[c.x, c.y, c.z]).unwrap();
                let exact = ball.radius - sd;
                match depth(&mut epa, &pos12, shape, &ball) {
                    Some(d) => {
                        assert!((d - exact).abs() < 2.0 * DEPTH_TOLERANCE, "{shape:?} {i}: {d} vs {exact}");
                        checked += 1;
                    }
                    None => assert!(exact <= 1e-9, "{shape:?} {i}: GJK missed a depth of {exact}"),
                }
            }
        }
        assert!(checked > 300, "{checked}");
        // Far fewer expansions than the 100 per pair of a machine-epsilon tolerance.
        assert!((epa.expansions as f64) < 40.0 * checked as f64, "{} for {checked}", epa.expansions);
    }

    #[test]
    fn depth_of_a_ball_through_a_triangle_is_along_its_normal() {
        let mut epa = Epa::default();
        let tri = Triangle::new(
            Vector::new(-1.0, -1.0, 0.0),
            Vector::new(1.0, -1.0, 0.0),
            Vector::new(0.0, 1.0, 0.0),
        );
        let ball = Ball::new(0.05);
        for i in 0..50 {
            // Centres over the middle of the triangle, 0 to 0.045 m above or below its plane.
            let f = i as f64;
            let h = 0.045 * (f * 0.61).sin();
            let c = Vector::new(0.1 * (f * 0.3).cos(), 0.1 * (f * 0.5).sin() - 0.2, h);
            let d = depth(&mut epa, &Pose::from_translation(c), &tri, &ball).expect("overlapping");
            assert!((d - (ball.radius - h.abs())).abs() < 2.0 * DEPTH_TOLERANCE, "{i}: {d} at height {h}");
        }
    }

    #[test]
    fn depth_of_two_cylinders_agrees_with_a_converged_expansion() {
        // No closed form: parry3d's expansion, which runs its 100 steps on curved shapes, is
        // the reference within its own accuracy.
        let mut ours = Epa::default();
        let mut theirs = parry3d_f64::query::epa::EPA::default();
        let a = Shape::Cylinder { radius: 0.06, half_length: 0.15 };
        let b = Shape::Cylinder { radius: 0.05, half_length: 0.1 };
        let mut compared = 0;
        for i in 0..300 {
            let pos12 = pose(i, 0.12);
            let mut simplex = VoronoiSimplex::new();
            let dir = pos12.translation.try_normalize().unwrap_or(Vector::X);
            simplex.reset(CsoPoint::from_shapes(&pos12, &a, &b, dir));
            if !matches!(
                gjk::closest_points(&pos12, &a, &b, f64::INFINITY, true, &mut simplex),
                GJKResult::Intersection
            ) {
                continue;
            }
            let mine = ours.closest_points(&pos12, &a, &b, &simplex).unwrap();
            let reference = theirs.closest_points(&pos12, &a, &b, &simplex).unwrap();
            let d1 = (mine.0 - mine.1).dot(mine.2);
            let d2 = (reference.0 - reference.1).dot(reference.2);
            assert!((d1 - d2).abs() < 1e-5, "{i}: {d1} vs {d2}");
            // Ours is never the shallower by more than the tolerance (a depth is an upper
            // bound's minimum: shallower would mean a separating move too short).
            assert!(d1 <= d2 + 2.0 * DEPTH_TOLERANCE, "{i}: {d1} vs {d2}");
            compared += 1;
        }
        assert!(compared > 100, "{compared}");
    }
}
