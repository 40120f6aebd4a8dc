//! The narrow phase: contact and signed distance of two placed convex shapes.
//!
//! In order of cost: (1) the outer capsules' distance, a lower bound, rejects a pair that
//! cannot be within the margin; (2) the inner capsules' distance, an upper bound, accepts a pair
//! that must be; (3) a sphere against a cylinder, capsule, box or sphere is solved in closed form
//! (the point's exact distance to the other shape); (4) anything else goes to `parry3d`'s GJK
//! (distance, or proximity within the margin) and our EPA ([`super::epa`], penetration depth),
//! with the simplex and the EPA buffers kept in [`NarrowScratch`] so that nothing is allocated
//! per call once warm.

use parry3d_f64::math::{Pose, Vector};
use parry3d_f64::query::gjk::{self, CsoPoint, GJKResult, VoronoiSimplex};

use super::bvh::Bvh;
use super::epa::Epa;
use super::grid::DistanceGrid;
use super::shape::{Placed, Shape, ShapeInFrame};
use parry3d_f64::shape::{TriMesh, Triangle};

/// A closed triangle mesh fixed in the base frame, taken as solid.
#[derive(Clone)]
pub struct SolidMesh {
    /// The triangles, base frame (`parry3d`'s mesh: ray casts of the inside test).
    pub trimesh: TriMesh,
    /// The same triangles (base frame) ...
    triangles: Vec<Triangle>,
    /// ... their unit normals (zero for a degenerate triangle) ...
    normals: Vec<[f64; 3]>,
    /// ... and a tree of their boxes, for the contact, distance and depth queries.
    tree: Bvh,
    /// Per triangle: a ball holding it (centroid and radius \[m\]), a bound cheaper than GJK.
    balls: Vec<([f64; 3], f64)>,
    /// The sampled signed distance: bounds that settle the clear cases first.
    pub grid: Option<DistanceGrid>,
}

impl std::fmt::Debug for SolidMesh {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SolidMesh").field("triangles", &self.trimesh.indices().len()).finish()
    }
}

/// The three skewed ray directions of the inside test.
pub const RAY_DIRECTIONS: [[f64; 3]; 3] = [
    [0.986_321, 0.121_875, 0.110_937],
    [-0.103_117, 0.979_383, 0.173_651],
    [0.150_217, -0.180_113, 0.972_107],
];

/// Whether a ray from `p` along `dir` crosses the mesh an odd number of times.
pub fn ray_parity(tm: &TriMesh, p: &[f64; 3], dir: &[f64; 3]) -> bool {
    use parry3d_f64::query::{Ray, RayCast};
    let dir = Vector::new(dir[0], dir[1], dir[2]).normalize();
    let mut origin = Vector::new(p[0], p[1], p[2]);
    let mut crossings = 0u32;
    for _ in 0..64 {
        match tm.cast_local_ray(&Ray::new(origin, dir), f64::MAX, false) {
            Some(t) => {
                crossings += 1;
                origin += dir * (t + 1e-9);
            }
            None => break,
        }
    }
    crossings % 2 == 1
}

impl SolidMesh {
    /// The solid of a closed mesh (base frame).
    pub fn new(trimesh: TriMesh) -> SolidMesh {
        let triangles: Vec<Triangle> =
            (0..trimesh.indices().len() as u32).map(|i| trimesh.triangle(i)).collect();
        let normals = triangles
            .iter()
            .map(|t| {
                let n = (t.b - t.a).cross(t.c - t.a);
                let l = n.length();
                if l > 1e-300 { [n.x / l, n.y / l, n.z / l] } else { [0.0; 3] }
            })
            .collect();
        let tree = Bvh::build(triangles.iter().enumerate().map(|(i, t)| {
            let lo = t.a.min(t.b).min(t.c);
            let hi = t.a.max(t.b).max(t.c);
            (i as u32, [lo.x, lo.y, lo.z], [hi.x, hi.y, hi.z])
        }));
        let balls = triangles
            .iter()
            .map(|t| {
                let c = (t.a + t.b + t.c) / 3.0;
                let r = (t.a - c).length().max((t.b - c).length()).max((t.c - c).length());
                ([c.x, c.y, c.z], r)
            })
            .collect();
        let mut mesh = SolidMesh { trimesh, triangles, normals, tree, balls, grid: None };
        mesh.grid = super::grid::stored(&mesh.trimesh);
        mesh
    }

    /// Bounds of the penetration depth of a shape and triangle `t` \[m\]: below, how deep a
    /// vertex or the centroid of the triangle is inside the shape (a translation shorter than
    /// that leaves the point inside; 0 for a convex piece); above, how far the shape reaches past
    /// the triangle's plane on its shallower side (a translation along the normal by that much
    /// separates them; `+∞` for a degenerate triangle).
    #[inline]
    fn depth_bounds(&self, t: usize, shape: &Shape, p: &Placed) -> (f64, f64) {
        let tri = &self.triangles[t];
        let centroid = (tri.a + tri.b + tri.c) / 3.0;
        let mut lo = 0.0f64;
        for v in [tri.a, tri.b, tri.c, centroid] {
            let local = p.dir_to_local(&sub(&[v.x, v.y, v.z], &p.p_base_shape));
            if let Some((d, _, _)) = point_signed_distance(shape, &local) {
                lo = lo.max(-d);
            }
        }
        let n = self.normals[t];
        if n == [0.0; 3] {
            return (lo, f64::INFINITY);
        }
        let c = n[0] * tri.a.x + n[1] * tri.a.y + n[2] * tri.a.z;
        let hi = p.to_base(&shape.support(p.dir_to_local(&n)));
        let low = p.to_base(&shape.support(p.dir_to_local(&n.map(|v| -v))));
        (lo, (dot(&n, &hi) - c).min(c - dot(&n, &low)).max(lo))
    }

    /// A lower bound of the distance between triangle `t` and a placed shape \[m\]: the
    /// triangle's ball against the shape's outer capsule.
    #[inline(always)]
    fn triangle_gap(&self, t: usize, pa: &Placed) -> f64 {
        let (c, r) = &self.balls[t];
        let d = sub(&pa.outer_b, &pa.outer_a);
        let dd = dot(&d, &d);
        let e = sub(c, &pa.outer_a);
        let s = if dd > 0.0 { (dot(&e, &d) / dd).clamp(0.0, 1.0) } else { 0.0 };
        let q = lerp(&pa.outer_a, &d, s);
        let w = sub(c, &q);
        dot(&w, &w).sqrt() - r - pa.outer_r
    }

    /// A lower bound of the distance between triangle `t` and a shape \[m\], tighter than
    /// [`SolidMesh::triangle_gap`] where the outer capsule is loose (a cylinder's ends, which the
    /// capsule overshoots by the radius; a box): the exact distance from the shape to the
    /// triangle's centroid, less the triangle's ball radius. `-∞` for a convex piece.
    #[inline]
    fn triangle_shape_gap(&self, t: usize, shape: &Shape, pa: &Placed) -> f64 {
        let (c, r) = &self.balls[t];
        let local = pa.dir_to_local(&sub(c, &pa.p_base_shape));
        point_signed_distance(shape, &local).map_or(f64::NEG_INFINITY, |(d, _, _)| d - r)
    }

    /// The signed distance of a base-frame point to the solid (negative inside) and the nearest
    /// surface point \[m\]: the nearest triangle by the mesh's tree; the side from the distance
    /// grid where its bounds tell, else from [`SolidMesh::contains`].
    pub fn point_signed_distance(&self, p: &[f64; 3]) -> (f64, [f64; 3]) {
        use parry3d_f64::query::PointQuery;
        let v = Vector::new(p[0], p[1], p[2]);
        let q = self.trimesh.project_local_point(v, false).point;
        let d = (q - v).length();
        (if self.inside(p) { -d } else { d }, [q.x, q.y, q.z])
    }

    /// [`SolidMesh::contains`], answered by the distance grid where its bounds tell.
    #[inline]
    pub fn inside(&self, p: &[f64; 3]) -> bool {
        match &self.grid {
            Some(g) if g.lower(p) > 0.0 => false,
            Some(g) if g.upper(p).0 < 0.0 => true,
            _ => self.contains(p),
        }
    }

    /// The deepest ball of a shape inside the solid: among the balls of the shape's inner capsule
    /// (radius `r` about each point `y` of its axis, all inside the shape), the one with the
    /// largest `r − φ(y)`, `φ` the signed distance of the point to the solid. `None` when no
    /// such ball reaches into the solid (or the shape has no inner capsule).
    ///
    /// The minimum translation that separates the shape from the solid separates each of its
    /// balls, so this depth is a lower bound of the shape's penetration depth. The axis is sampled
    /// at most [`super::grid::SPACING`] apart (with a distance grid, samples whose bounds cannot beat the
    /// best are skipped; without one, a mesh from another URDF, every sample is computed), and a
    /// bisection on the slope of `r − φ` refines the best one between its neighbours.
    pub fn deepest_ball(&self, pa: &Placed) -> Option<Witness> {
        if pa.inner_r < 0.0 {
            return None;
        }
        let g = self.grid.as_ref();
        let (a, b, r) = (pa.inner_a, pa.inner_b, pa.inner_r);
        let d = sub(&b, &a);
        let len = dot(&d, &d).sqrt();
        let steps = (len / super::grid::SPACING).ceil().max(1.0) as usize;
        let at = |t: f64| lerp(&a, &d, t);
        // Grid bounds of r − φ at each sample (none without a grid: every sample is computed):
        // the best is at least the largest lower bound.
        let lower = |y: &[f64; 3]| g.map_or(f64::NEG_INFINITY, |g| g.lower(y));
        let mut floor = f64::NEG_INFINITY;
        if let Some(g) = g {
            for k in 0..=steps {
                let y = at(k as f64 / steps as f64);
                floor = floor.max(r - g.upper(&y).0);
            }
        }
        let mut best: Option<(f64, f64, [f64; 3])> = None;
        for k in 0..=steps {
            let t = k as f64 / steps as f64;
            let y = at(t);
            if r - lower(&y) < floor || best.is_some_and(|(depth, _, _)| r - lower(&y) <= depth) {
                continue;
            }
            let (phi, q) = self.point_signed_distance(&y);
            if best.is_none_or(|(depth, _, _)| r - phi > depth) {
                best = Some((r - phi, t, q));
            }
        }
        /// Halvings of the bracket (two sample steps, at most 2 cm): to 0.3 mm.
        const BISECTIONS: usize = 6;
        let (mut depth, t_best, mut q) = best?;
        let mut t_at = t_best;
        if len > 0.0 {
            // Bisection on the slope of r − φ between the neighbouring samples: φ's gradient
            // at `y` is the unit vector from the nearest surface point `q` (away from the
            // surface outside, toward it inside), so the sign of its component along the axis
            // says on which side of `y` the largest r − φ lies. At a kink of φ (a point as near
            // two faces), the side changes there, and the bisection closes on it.
            let h = 1.0 / steps as f64;
            let (mut lo, mut hi) = ((t_best - h).max(0.0), (t_best + h).min(1.0));
            for _ in 0..BISECTIONS {
                let t = 0.5 * (lo + hi);
                let y = at(t);
                let (phi, qt) = self.point_signed_distance(&y);
                if r - phi > depth {
                    (depth, q, t_at) = (r - phi, qt, t);
                }
                // dφ/dt = sign(φ) (y − q)·d / |y − q|; r − φ rises where it is negative.
                let slope = dot(&sub(&y, &qt), &d) * phi.signum();
                if slope < 0.0 {
                    lo = t;
                } else {
                    hi = t;
                }
            }
        }
        if depth <= 0.0 {
            return None;
        }
        let y = at(t_at);
        // The ball's point deepest below the surface: from y away from q if y is inside (φ < 0,
        // depth > r), toward q if outside.
        let (phi, u) = {
            let e = sub(&q, &y);
            let n = dot(&e, &e).sqrt();
            let u = if n > 0.0 { e.map(|v| v / n) } else { [0.0, 0.0, 1.0] };
            (r - depth, u)
        };
        let s = if phi < 0.0 { -r } else { r };
        let point_a = std::array::from_fn(|i| y[i] + s * u[i]);
        Some(Witness { distance: -depth, point_a, point_b: q })
    }

    /// Whether a base-frame point is inside the mesh: outside its bounding box it is not;
    /// inside, the majority of three rays in skewed directions must cross the surface an odd
    /// number of times (each ray is cast again past each hit). The vote keeps a mesh that is not
    /// quite watertight (the Baxter torso has open seams) from turning a ray's parity.
    #[inline]
    pub fn contains(&self, p: &[f64; 3]) -> bool {
        let aabb = self.trimesh.local_aabb();
        if (0..3).any(|i| p[i] < aabb.mins[i] || p[i] > aabb.maxs[i]) {
            return false;
        }
        // The majority of three rays; the third is cast only when the first two disagree.
        let parity = |d: &[f64; 3]| ray_parity(&self.trimesh, p, d);
        let first = parity(&RAY_DIRECTIONS[0]);
        if first == parity(&RAY_DIRECTIONS[1]) { first } else { parity(&RAY_DIRECTIONS[2]) }
    }
}

/// Reusable buffers of the narrow phase.
#[derive(Default)]
pub struct NarrowScratch {
    simplex: VoronoiSimplex,
    epa: Epa,
    /// Triangles a shape overlaps, with their depth bounds (the depth query's buffer).
    candidates: Vec<(f64, f64, u32)>,
    /// GJK calls made (for tests and benchmarks).
    pub gjk_calls: u64,
}

impl std::fmt::Debug for NarrowScratch {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("NarrowScratch").field("gjk_calls", &self.gjk_calls).finish()
    }
}

/// A signed distance with its witness points in the base frame: `distance` is positive when
/// apart, negative (the penetration depth) when overlapping.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Witness {
    /// Signed distance \[m\].
    pub distance: f64,
    /// The point of the first shape nearest the second (deepest into it when overlapping) \[m\].
    pub point_a: [f64; 3],
    /// The point of the second shape nearest the first \[m\].
    pub point_b: [f64; 3],
}

impl Witness {
    fn swapped(self) -> Witness {
        Witness { distance: self.distance, point_a: self.point_b, point_b: self.point_a }
    }
}

#[inline(always)]
fn sub(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
#[inline(always)]
fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
#[inline(always)]
fn lerp(a: &[f64; 3], d: &[f64; 3], t: f64) -> [f64; 3] {
    [a[0] + d[0] * t, a[1] + d[1] * t, a[2] + d[2] * t]
}

/// Closest points of segments `p1 q1` and `p2 q2` (Ericson 2005, §5.1.9): `(squared distance,
/// point on the first, point on the second)`.
#[inline]
pub fn segment_segment(
    p1: &[f64; 3],
    q1: &[f64; 3],
    p2: &[f64; 3],
    q2: &[f64; 3],
) -> (f64, [f64; 3], [f64; 3]) {
    let d1 = sub(q1, p1);
    let d2 = sub(q2, p2);
    let r = sub(p1, p2);
    let a = dot(&d1, &d1);
    let e = dot(&d2, &d2);
    let f = dot(&d2, &r);
    const EPS: f64 = 1e-18;
    let (s, t);
    if a <= EPS && e <= EPS {
        let d = sub(p1, p2);
        return (dot(&d, &d), *p1, *p2);
    }
    if a <= EPS {
        s = 0.0;
        t = (f / e).clamp(0.0, 1.0);
    } else {
        let c = dot(&d1, &r);
        if e <= EPS {
            t = 0.0;
            s = (-c / a).clamp(0.0, 1.0);
        } else {
            let b = dot(&d1, &d2);
            let denom = a * e - b * b;
            let mut s0 = if denom > EPS * a * e { ((b * f - c * e) / denom).clamp(0.0, 1.0) } else { 0.0 };
            let mut t0 = (b * s0 + f) / e;
            if t0 < 0.0 {
                t0 = 0.0;
                s0 = (-c / a).clamp(0.0, 1.0);
            } else if t0 > 1.0 {
                t0 = 1.0;
                s0 = ((b - c) / a).clamp(0.0, 1.0);
            }
            s = s0;
            t = t0;
        }
    }
    let c1 = lerp(p1, &d1, s);
    let c2 = lerp(p2, &d2, t);
    let d = sub(&c1, &c2);
    (dot(&d, &d), c1, c2)
}

/// Lower bound of the distance between the two shapes (outer capsules) \[m\].
#[inline]
pub fn lower_bound(a: &Placed, b: &Placed) -> f64 {
    let (d2, _, _) = segment_segment(&a.outer_a, &a.outer_b, &b.outer_a, &b.outer_b);
    d2.sqrt() - a.outer_r - b.outer_r
}

/// Upper bound of the distance (inner capsules); `+∞` where a shape has none.
#[inline]
pub fn upper_bound(a: &Placed, b: &Placed) -> f64 {
    if a.inner_r < 0.0 || b.inner_r < 0.0 {
        return f64::INFINITY;
    }
    let (d2, _, _) = segment_segment(&a.inner_a, &a.inner_b, &b.inner_a, &b.inner_b);
    d2.sqrt() - a.inner_r - b.inner_r
}

/// The exact signed distance of the point `p` (shape frame) to a sphere, capsule, cylinder or
/// box, with the nearest surface point and the outward normal there. `None` for a convex piece.
pub fn point_signed_distance(shape: &Shape, p: &[f64; 3]) -> Option<(f64, [f64; 3], [f64; 3])> {
    let norm = |v: &[f64; 3]| dot(v, v).sqrt();
    match shape {
        Shape::Sphere { radius } => {
            let n = norm(p);
            let u = if n > 0.0 { p.map(|x| x / n) } else { [0.0, 0.0, 1.0] };
            Some((n - radius, u.map(|x| x * radius), u))
        }
        Shape::Capsule { radius, half_length } => {
            let c = [0.0, 0.0, p[2].clamp(-half_length, *half_length)];
            let d = sub(p, &c);
            let n = norm(&d);
            let u = if n > 0.0 { d.map(|x| x / n) } else { [1.0, 0.0, 0.0] };
            Some((n - radius, lerp(&c, &u, *radius), u))
        }
        Shape::Cylinder { radius, half_length } => {
            let rho = (p[0] * p[0] + p[1] * p[1]).sqrt();
            let (ux, uy) = if rho > 0.0 { (p[0] / rho, p[1] / rho) } else { (1.0, 0.0) };
            let dr = rho - radius;
            let dz = p[2].abs() - half_length;
            let sz = if p[2] >= 0.0 { 1.0 } else { -1.0 };
            if dr <= 0.0 && dz <= 0.0 {
                // Inside: the nearer of the side and the cap.
                if dr >= dz {
                    Some((dr, [ux * radius, uy * radius, p[2]], [ux, uy, 0.0]))
                } else {
                    Some((dz, [p[0], p[1], sz * half_length], [0.0, 0.0, sz]))
                }
            } else {
                let q = [
                    if dr > 0.0 { ux * radius } else { p[0] },
                    if dr > 0.0 { uy * radius } else { p[1] },
                    if dz > 0.0 { sz * half_length } else { p[2] },
                ];
                let d = sub(p, &q);
                let n = norm(&d);
                Some((n, q, d.map(|x| x / n)))
            }
        }
        Shape::Box { half } => {
            let q: [f64; 3] = std::array::from_fn(|i| p[i].clamp(-half[i], half[i]));
            let d = sub(p, &q);
            let n = norm(&d);
            if n > 0.0 {
                return Some((n, q, d.map(|x| x / n)));
            }
            // Inside: the nearest face.
            let (mut best, mut axis) = (f64::INFINITY, 0);
            for i in 0..3 {
                let g = half[i] - p[i].abs();
                if g < best {
                    best = g;
                    axis = i;
                }
            }
            let mut q = *p;
            let s = if p[axis] >= 0.0 { 1.0 } else { -1.0 };
            q[axis] = s * half[axis];
            let mut u = [0.0; 3];
            u[axis] = s;
            Some((-best, q, u))
        }
        Shape::Convex(_) => None,
    }
}

/// Sphere `a` against a primitive `b`, exactly (`None` when `b` is a convex piece).
fn sphere_vs(a: &Shape, pa: &Placed, b: &Shape, pb: &Placed) -> Option<Witness> {
    let Shape::Sphere { radius } = a else { return None };
    let c_base = pa.p_base_shape;
    let c_b = pb.dir_to_local(&sub(&c_base, &pb.p_base_shape));
    let (d, q, n) = point_signed_distance(b, &c_b)?;
    let point_b = pb.to_base(&q);
    let n_base = {
        let r = &pb.r_base_shape;
        [0, 1, 2].map(|i| r[0][i] * n[0] + r[1][i] * n[1] + r[2][i] * n[2])
    };
    let point_a = lerp(&c_base, &n_base, -radius);
    Some(Witness { distance: d - radius, point_a, point_b })
}

/// A mesh triangle in a placed shape's frame, for GJK and EPA against the shape with the
/// identity between the two: each support point then costs no rotation.
struct LocalTriangle(Triangle);

impl LocalTriangle {
    /// Triangle `tri` (base frame) in the frame of the shape placed at `pa`.
    #[inline]
    fn new(tri: &Triangle, pa: &Placed) -> LocalTriangle {
        let local = |v: Vector| {
            let l = pa.dir_to_local(&sub(&[v.x, v.y, v.z], &pa.p_base_shape));
            Vector::new(l[0], l[1], l[2])
        };
        LocalTriangle(Triangle::new(local(tri.a), local(tri.b), local(tri.c)))
    }
}

impl parry3d_f64::shape::SupportMap for LocalTriangle {
    #[inline]
    fn local_support_point(&self, dir: Vector) -> Vector {
        self.0.local_support_point(dir)
    }

    /// Only ever used with the identity pose (see [`LocalTriangle`]): the transform is skipped.
    #[inline]
    fn support_point(&self, identity: &Pose, dir: Vector) -> Vector {
        debug_assert!(*identity == Pose::IDENTITY, "a LocalTriangle is in the shape's frame");
        self.0.local_support_point(dir)
    }
}

/// GJK between a shape (first) and a triangle in its frame (second), the identity between
/// them: [`GJKResult::NoIntersection`] as soon as the pair is proven farther than `max_dist`;
/// with `exact`, the closest points (shape frame, shape first) of a pair within it. The simplex
/// is left in the shape frame, for [`Epa`] on the same pair.
#[inline]
fn triangle_gjk(
    simplex: &mut VoronoiSimplex,
    tri: &LocalTriangle,
    shape: &Shape,
    max_dist: f64,
    exact: bool,
) -> GJKResult {
    let t = &tri.0;
    let dir = ((t.a + t.b + t.c) / 3.0).try_normalize().unwrap_or(Vector::X);
    simplex.reset(CsoPoint::from_shapes(&Pose::IDENTITY, shape, tri, dir));
    gjk::closest_points(&Pose::IDENTITY, shape, tri, max_dist, exact, simplex)
}

impl NarrowScratch {
    /// Whether a shape is closer than `margin` to a solid mesh: it touches a triangle (within
    /// the margin), or its centre is inside the mesh.
    pub fn mesh_within(&mut self, a: &ShapeInFrame, pa: &Placed, m: &SolidMesh, margin: f64) -> bool {
        let centre = &pa.p_base_shape;
        if let Some(g) = &m.grid {
            if g.segment_clear(&pa.outer_a, &pa.outer_b, pa.outer_r + margin) {
                return false;
            }
            if g.upper(centre).0 < 0.0
                || pa.inner_r >= 0.0 && g.capsule_touches(&pa.inner_a, &pa.inner_b, pa.inner_r, margin)
            {
                return true;
            }
        }
        self.gjk_calls += 1;
        let simplex = &mut self.simplex;
        let touches = m.tree.query(&pa.aabb_min, &pa.aabb_max, margin, |t| {
            m.triangle_gap(t as usize, pa) <= margin.max(0.0) && {
                let tri = LocalTriangle::new(&m.triangles[t as usize], pa);
                !matches!(
                    triangle_gjk(simplex, &tri, &a.shape, margin.max(0.0), false),
                    GJKResult::NoIntersection(_)
                )
            }
        });
        touches || m.inside(centre)
    }

    /// The signed distance of a shape to a solid mesh (`point_a` on the shape, `point_b` on the
    /// mesh): positive outside; inside, minus the distance to the surface (a lower bound of the
    /// depth); touching the surface, the deepest contact with a triangle. A pair farther than
    /// `cutoff` may be answered with any distance ≥ `cutoff`.
    ///
    /// One best-first descent of the triangles' tree: a triangle whose box is farther than the
    /// best distance so far is skipped, and GJK gives up on a triangle as soon as it is proven
    /// farther (`triangle_gjk`'s `max_dist`). The inside test runs only when no triangle is
    /// touched.
    pub fn mesh_signed_distance(
        &mut self,
        a: &ShapeInFrame,
        pa: &Placed,
        m: &SolidMesh,
        cutoff: f64,
    ) -> Witness {
        let far = Witness { distance: cutoff.max(0.0), point_a: pa.p_base_shape, point_b: pa.p_base_shape };
        if m.grid
            .as_ref()
            .is_some_and(|g| g.segment_clear(&pa.outer_a, &pa.outer_b, pa.outer_r + cutoff.max(0.0)))
        {
            return far;
        }
        self.gjk_calls += 1;
        let v = |p: Vector| [p.x, p.y, p.z];
        let nearest = |simplex: &mut VoronoiSimplex, cutoff: f64| {
            let mut best: Option<(f64, Vector, Vector)> = None;
            let mut touched = false;
            m.tree.nearest(&pa.aabb_min, &pa.aabb_max, cutoff, |t, c| {
                if m.triangle_gap(t as usize, pa) > c || m.triangle_shape_gap(t as usize, &a.shape, pa) > c {
                    return c;
                }
                let tri = LocalTriangle::new(&m.triangles[t as usize], pa);
                match triangle_gjk(simplex, &tri, &a.shape, c, true) {
                    GJKResult::ClosestPoints(on_shape, on_tri, _) => {
                        let d = (on_tri - on_shape).length();
                        if d <= 0.0 {
                            touched = true;
                            return -1.0;
                        }
                        if d < c || best.is_none() && d <= c {
                            best = Some((d, pa.to_base(&v(on_tri)).into(), pa.to_base(&v(on_shape)).into()));
                            return d;
                        }
                        c
                    }
                    GJKResult::Intersection => {
                        touched = true;
                        -1.0
                    }
                    _ => c,
                }
            });
            (best, touched)
        };
        // A contact the grid proves needs no search for the nearest triangle.
        let proven = m.grid.as_ref().is_some_and(|g| {
            g.upper(&pa.p_base_shape).0 < 0.0
                || pa.inner_r >= 0.0 && g.capsule_touches(&pa.inner_a, &pa.inner_b, pa.inner_r, 0.0)
        });
        // The grid's bound of the distance from the inner capsule to the surface bounds the
        // shape's: the nearest triangle is no farther, so the search may stop there (and looks
        // again to the full cutoff in the rare case it then finds nothing, by rounding).
        let bound = match &m.grid {
            Some(g) if pa.inner_r >= 0.0 => {
                g.capsule_surface_upper(&pa.inner_a, &pa.inner_b, pa.inner_r) + 1e-9
            }
            _ => f64::INFINITY,
        };
        let (best, touched) = if proven {
            (None, true)
        } else if bound < cutoff {
            match nearest(&mut self.simplex, bound) {
                (None, false) => nearest(&mut self.simplex, cutoff.max(0.0)),
                found => found,
            }
        } else {
            nearest(&mut self.simplex, cutoff.max(0.0))
        };
        if touched {
            if let Some(w) = m.deepest_ball(pa).or_else(|| self.mesh_contact(a, pa, m)) {
                return w;
            }
            if !proven {
                return Witness { distance: 0.0, ..far };
            }
            // Proven by the grid with no triangle touched: wholly inside, below.
        }
        let inside = m.inside(&pa.p_base_shape);
        let best = match best {
            Some(b) => Some(b),
            // Deep inside: the nearest triangle at any distance.
            None if inside => nearest(&mut self.simplex, f64::INFINITY).0,
            None => return far,
        };
        match best {
            Some((d, p_mesh, p_shape)) => {
                Witness { distance: if inside { -d } else { d }, point_a: v(p_shape), point_b: v(p_mesh) }
            }
            None => far,
        }
    }

    /// The deepest contact of a shape with the triangles it overlaps (`point_a` on the shape,
    /// `point_b` on the mesh; distance ≤ 0): EPA on each overlapping triangle, deepest bound
    /// first, skipping the triangles whose depth bound ([`SolidMesh::depth_bound`]) cannot beat
    /// the deepest found.
    fn mesh_contact(&mut self, a: &ShapeInFrame, pa: &Placed, m: &SolidMesh) -> Option<Witness> {
        let v = |p: Vector| [p.x, p.y, p.z];
        let mut candidates = std::mem::take(&mut self.candidates);
        candidates.clear();
        let mut best: Option<Witness> = None;
        let mut deepest_lower = 0.0f64;
        {
            let simplex = &mut self.simplex;
            m.tree.query(&pa.aabb_min, &pa.aabb_max, 0.0, |t| {
                if m.triangle_gap(t as usize, pa) > 0.0 {
                    return false;
                }
                let tri = LocalTriangle::new(&m.triangles[t as usize], pa);
                match triangle_gjk(simplex, &tri, &a.shape, 0.0, true) {
                    GJKResult::Intersection => {
                        let (lo, hi) = m.depth_bounds(t as usize, &a.shape, pa);
                        deepest_lower = deepest_lower.max(lo);
                        candidates.push((hi, lo, t));
                    }
                    GJKResult::ClosestPoints(on_shape, on_tri, _) if best.is_none() => {
                        best = Some(Witness {
                            distance: 0.0,
                            point_a: pa.to_base(&v(on_shape)),
                            point_b: pa.to_base(&v(on_tri)),
                        });
                    }
                    _ => {}
                }
                false
            });
        }
        // A triangle whose upper bound is below another's lower bound is not the deepest. The
        // rest in order of their lower bounds (the likely deepest first), each skipped when the
        // deepest found already reaches its upper bound.
        candidates.retain(|c| c.0 >= deepest_lower);
        candidates.sort_unstable_by(|x, y| y.1.total_cmp(&x.1));
        for &(upper, _, t) in &candidates {
            if best.is_some_and(|b| upper <= -b.distance) {
                continue;
            }
            let tri = LocalTriangle::new(&m.triangles[t as usize], pa);
            if !matches!(triangle_gjk(&mut self.simplex, &tri, &a.shape, 0.0, true), GJKResult::Intersection)
            {
                continue;
            }
            if let Some((on_shape, on_tri, n)) =
                self.epa.closest_points(&Pose::IDENTITY, &a.shape, &tri, &self.simplex)
            {
                let dist = -(on_shape - on_tri).dot(n).max(0.0);
                if best.is_none_or(|b| dist < b.distance) {
                    best = Some(Witness {
                        distance: dist,
                        point_a: pa.to_base(&v(on_shape)),
                        point_b: pa.to_base(&v(on_tri)),
                    });
                }
            }
        }
        self.candidates = candidates;
        best
    }

    fn gjk(
        &mut self,
        sa: &Shape,
        pa: &Placed,
        sb: &Shape,
        pb: &Placed,
        max_dist: f64,
        exact: bool,
    ) -> (Pose, GJKResult) {
        self.gjk_calls += 1;
        let pose_a = pa.pose();
        let pose_b = pb.pose();
        let pos12 = pose_a.inv_mul(&pose_b);
        let dir = pos12.translation.try_normalize().unwrap_or(Vector::X);
        self.simplex.reset(CsoPoint::from_shapes(&pos12, sa, sb, dir));
        let r = gjk::closest_points(&pos12, sa, sb, max_dist, exact, &mut self.simplex);
        (pose_a, r)
    }

    /// Whether the shapes are closer than `margin` (≥ 0; 0: overlapping).
    pub fn within(
        &mut self,
        a: &ShapeInFrame,
        pa: &Placed,
        b: &ShapeInFrame,
        pb: &Placed,
        margin: f64,
    ) -> bool {
        if lower_bound(pa, pb) >= margin {
            return false;
        }
        if upper_bound(pa, pb) < margin {
            return true;
        }
        if a.shape.is_capsule_exact() && b.shape.is_capsule_exact() {
            return false; // the bounds are the shapes: the lower bound was the distance
        }
        if let Some(w) =
            sphere_vs(&a.shape, pa, &b.shape, pb).or_else(|| sphere_vs(&b.shape, pb, &a.shape, pa))
        {
            return w.distance < margin;
        }
        let (_, r) = self.gjk(&a.shape, pa, &b.shape, pb, margin, false);
        !matches!(r, GJKResult::NoIntersection(_))
    }

    /// The exact signed distance with witness points. A pair farther apart than `cutoff` may be
    /// answered by its lower bound with the outer capsules' points (`distance ≥ cutoff` then).
    pub fn signed_distance(
        &mut self,
        a: &ShapeInFrame,
        pa: &Placed,
        b: &ShapeInFrame,
        pb: &Placed,
        cutoff: f64,
    ) -> Witness {
        let (d2, ca, cb) = segment_segment(&pa.outer_a, &pa.outer_b, &pb.outer_a, &pb.outer_b);
        let lo = d2.sqrt() - pa.outer_r - pb.outer_r;
        if lo >= cutoff || (a.shape.is_capsule_exact() && b.shape.is_capsule_exact()) {
            let d = sub(&cb, &ca);
            let n = dot(&d, &d).sqrt();
            let u = if n > 0.0 { d.map(|x| x / n) } else { [1.0, 0.0, 0.0] };
            return Witness {
                distance: lo,
                point_a: lerp(&ca, &u, pa.outer_r),
                point_b: lerp(&cb, &u, -pb.outer_r),
            };
        }
        if let Some(w) = sphere_vs(&a.shape, pa, &b.shape, pb) {
            return w;
        }
        if let Some(w) = sphere_vs(&b.shape, pb, &a.shape, pa) {
            return w.swapped();
        }
        let (pose_a, r) = self.gjk(&a.shape, pa, &b.shape, pb, f64::INFINITY, true);
        let local = match r {
            GJKResult::ClosestPoints(p1, p2, _) => Some((p1, p2, false)),
            GJKResult::Intersection => {
                let pos12 = pose_a.inv_mul(&pb.pose());
                self.epa
                    .closest_points(&pos12, &a.shape, &b.shape, &self.simplex)
                    .map(|(p1, p2, _)| (p1, p2, true))
            }
            _ => None,
        };
        match local {
            Some((p1, p2, inside)) => {
                let w1 = pose_a.transform_point(p1);
                let w2 = pose_a.transform_point(p2);
                let dist = (w2 - w1).length();
                Witness {
                    distance: if inside { -dist } else { dist },
                    point_a: [w1.x, w1.y, w1.z],
                    point_b: [w2.x, w2.y, w2.z],
                }
            }
            // GJK and EPA failed (degenerate contact): report touching at the lower bound's points.
            None => Witness { distance: 0.0, point_a: ca, point_b: cb },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{Se3, Vec3};

    fn placed(shape: Shape, x: Se3) -> (ShapeInFrame, Placed) {
        let s = ShapeInFrame::new(shape, Se3::identity());
        let p = Placed::at(&x, &s);
        (s, p)
    }

    #[test]
    fn segment_distance_of_crossing_and_parallel_segments() {
        let (d2, _, _) =
            segment_segment(&[-1.0, 0.0, 0.0], &[1.0, 0.0, 0.0], &[0.0, -1.0, 2.0], &[0.0, 1.0, 2.0]);
        assert!((d2 - 4.0).abs() < 1e-15);
        let (d2, _, _) = segment_segment(&[0.0; 3], &[1.0, 0.0, 0.0], &[2.0, 1.0, 0.0], &[3.0, 1.0, 0.0]);
        assert!((d2 - 2.0).abs() < 1e-15);
    }

    #[test]
    fn gjk_agrees_with_the_closed_form_for_cylinders() {
        let mut ns = NarrowScratch::default();
        let cyl = Shape::Cylinder { radius: 0.06, half_length: 0.1 };
        for i in 0..200 {
            let f = i as f64;
            let x = Se3::from_xyz_rpy(
                [0.15 * (f * 0.37).sin(), 0.12 * (f * 0.71).cos(), 0.2 * (f * 0.13).sin()],
                [f * 0.3, f * 0.7, f * 1.1],
            );
            let (a, pa) = placed(cyl.clone(), Se3::identity());
            let (b, pb) = placed(Shape::Box { half: [0.01, 0.02, 0.03] }, x);
            let w = ns.signed_distance(&a, &pa, &b, &pb, f64::INFINITY);
            let hit = ns.within(&a, &pa, &b, &pb, 0.0);
            assert_eq!(hit, w.distance < 0.0, "{i}: {w:?}");
            // The witness points are as far apart as the distance says.
            let gap = Vec3::from(w.point_b) - Vec3::from(w.point_a);
            assert!((gap.norm() - w.distance.abs()).abs() < 1e-6, "{i}: {w:?}");
            // A sphere's closed form against GJK on the same pair.
            let (s, ps) = placed(Shape::Sphere { radius: 0.03 }, x);
            let exact = ns.signed_distance(&a, &pa, &s, &ps, f64::INFINITY);
            let (_, r) = ns.gjk(&cyl, &pa, &s.shape, &ps, f64::INFINITY, true);
            if let GJKResult::ClosestPoints(p1, p2, _) = r {
                let d = ((p2 - p1).length() - exact.distance).abs();
                // GJK stops within some 10 µm on a cylinder's rim (a curved edge): the closed
                // form is why spheres never go to GJK.
                assert!(d < 5e-5, "{i}: {exact:?}, GJK off by {d}");
            }
        }
    }
}
