//! Collision shapes and their placement in the base frame.
//!
//! A [`Shape`] lives in its own frame: a cylinder or capsule along its z axis centred at the
//! origin (as in URDF), a box centred at the origin, a convex piece by its hull vertices. Every
//! shape is a support map (`parry3d`'s GJK and EPA run on it directly), and every shape carries
//! two capsules that bound it from outside and from inside: the distance between two outer
//! capsules is a lower bound of the shapes' distance, the distance between two inner capsules an
//! upper bound. Most pairs are settled by these bounds (about 40 floating-point operations for a
//! segment–segment distance); GJK runs only for the rest.

use std::sync::Arc;

use parry3d_f64::math::{Pose, Vector};
use parry3d_f64::shape::{Ball, Capsule, ConvexPolyhedron, Cuboid, Cylinder, SharedShape, SupportMap};

use crate::math::{Mat3, Se3, Vec3};

/// A convex shape in its own frame; lengths in metres.
#[derive(Clone, Debug)]
pub enum Shape {
    /// A ball of this radius at the origin.
    Sphere {
        /// Radius \[m\].
        radius: f64,
    },
    /// A cylinder along z, centred at the origin.
    Cylinder {
        /// Radius \[m\].
        radius: f64,
        /// Half the length \[m\].
        half_length: f64,
    },
    /// A capsule: the segment from `-half_length` to `+half_length` along z, grown by `radius`.
    Capsule {
        /// Radius \[m\].
        radius: f64,
        /// Half the length of the segment (the flat part) \[m\].
        half_length: f64,
    },
    /// A box centred at the origin.
    Box {
        /// Half the side lengths along x, y, z \[m\].
        half: [f64; 3],
    },
    /// A convex polyhedron (a piece of a mesh's convex decomposition).
    Convex(Arc<ConvexPolyhedron>),
}

/// A segment with a radius: the capsule bounds of a shape, in the shape frame (along one of its
/// axes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CapsuleBound {
    /// Half the segment length along `axis` \[m\].
    pub half_length: f64,
    /// The shape-frame axis of the segment: 0, 1 or 2 (x, y, z).
    pub axis: usize,
    /// Radius \[m\]; negative for "no inner bound".
    pub radius: f64,
    /// Centre of the segment in the shape frame \[m\].
    pub center: [f64; 3],
}

impl Shape {
    /// The shape's name in the API (`sphere`, `cylinder`, `capsule`, `box`, `convex`).
    pub fn kind(&self) -> &'static str {
        match self {
            Shape::Sphere { .. } => "sphere",
            Shape::Cylinder { .. } => "cylinder",
            Shape::Capsule { .. } => "capsule",
            Shape::Box { .. } => "box",
            Shape::Convex(_) => "convex",
        }
    }

    /// A capsule that contains the shape.
    pub fn outer_capsule(&self) -> CapsuleBound {
        match self {
            Shape::Sphere { radius } => {
                CapsuleBound { half_length: 0.0, axis: 2, radius: *radius, center: [0.0; 3] }
            }
            Shape::Cylinder { radius, half_length } | Shape::Capsule { radius, half_length } => {
                CapsuleBound { half_length: *half_length, axis: 2, radius: *radius, center: [0.0; 3] }
            }
            Shape::Box { half } => {
                // Along the longest side, as thick as the box's cross-section's half-diagonal.
                let axis = longest(half);
                let (j, k) = ((axis + 1) % 3, (axis + 2) % 3);
                CapsuleBound {
                    half_length: half[axis],
                    axis,
                    radius: half[j].hypot(half[k]),
                    center: [0.0; 3],
                }
            }
            Shape::Convex(poly) => {
                let pts = poly.points();
                let mut lo = [f64::INFINITY; 3];
                let mut hi = [f64::NEG_INFINITY; 3];
                for p in pts {
                    for (i, v) in [p.x, p.y, p.z].into_iter().enumerate() {
                        lo[i] = lo[i].min(v);
                        hi[i] = hi[i].max(v);
                    }
                }
                let c: [f64; 3] = std::array::from_fn(|i| 0.5 * (lo[i] + hi[i]));
                let r = pts
                    .iter()
                    .map(|p| ((p.x - c[0]).powi(2) + (p.y - c[1]).powi(2) + (p.z - c[2]).powi(2)).sqrt())
                    .fold(0.0, f64::max);
                CapsuleBound { half_length: 0.0, axis: 2, radius: r, center: c }
            }
        }
    }

    /// A capsule inside the shape (radius < 0: none is used).
    pub fn inner_capsule(&self) -> CapsuleBound {
        match self {
            Shape::Sphere { radius } => {
                CapsuleBound { half_length: 0.0, axis: 2, radius: *radius, center: [0.0; 3] }
            }
            Shape::Capsule { radius, half_length } => {
                CapsuleBound { half_length: *half_length, axis: 2, radius: *radius, center: [0.0; 3] }
            }
            Shape::Cylinder { radius, half_length } => {
                if half_length >= radius {
                    CapsuleBound {
                        half_length: half_length - radius,
                        axis: 2,
                        radius: *radius,
                        center: [0.0; 3],
                    }
                } else {
                    CapsuleBound { half_length: 0.0, axis: 2, radius: *half_length, center: [0.0; 3] }
                }
            }
            Shape::Box { half } => {
                // Along the longest side, as thick as the thinner of the other two.
                let axis = longest(half);
                let radius = half[(axis + 1) % 3].min(half[(axis + 2) % 3]);
                CapsuleBound { half_length: (half[axis] - radius).max(0.0), axis, radius, center: [0.0; 3] }
            }
            Shape::Convex(_) => CapsuleBound { half_length: 0.0, axis: 2, radius: -1.0, center: [0.0; 3] },
        }
    }

    /// Whether the outer and inner capsules are the shape itself (spheres and capsules), so the
    /// capsule distance is exact.
    pub fn is_capsule_exact(&self) -> bool {
        matches!(self, Shape::Sphere { .. } | Shape::Capsule { .. })
    }

    /// Half-extents of the shape's bounding box in its own frame, about `aabb_center_local`.
    fn local_half_extents(&self) -> [f64; 3] {
        match self {
            Shape::Sphere { radius } => [*radius; 3],
            Shape::Cylinder { radius, half_length } => [*radius, *radius, *half_length],
            Shape::Capsule { radius, half_length } => [*radius, *radius, half_length + radius],
            Shape::Box { half } => *half,
            Shape::Convex(poly) => {
                let c = self.outer_capsule().center;
                let mut h = [0.0f64; 3];
                for p in poly.points() {
                    for (i, v) in [p.x, p.y, p.z].into_iter().enumerate() {
                        h[i] = h[i].max((v - c[i]).abs());
                    }
                }
                h
            }
        }
    }

    /// The farthest point of the shape along `dir` (any length), in the shape frame.
    #[inline]
    pub fn support(&self, dir: [f64; 3]) -> [f64; 3] {
        match self {
            Shape::Sphere { radius } => {
                let n = (dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]).sqrt();
                if n > 0.0 { dir.map(|d| d * radius / n) } else { [0.0, 0.0, *radius] }
            }
            Shape::Cylinder { radius, half_length } => {
                let n = (dir[0] * dir[0] + dir[1] * dir[1]).sqrt();
                let (x, y) = if n > 0.0 { (dir[0] * radius / n, dir[1] * radius / n) } else { (0.0, 0.0) };
                [x, y, half_length.copysign(dir[2])]
            }
            Shape::Capsule { radius, half_length } => {
                let n = (dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]).sqrt();
                let s = if n > 0.0 { radius / n } else { 0.0 };
                [dir[0] * s, dir[1] * s, dir[2] * s + half_length.copysign(dir[2])]
            }
            Shape::Box { half } => std::array::from_fn(|i| half[i].copysign(dir[i])),
            Shape::Convex(poly) => {
                let p = poly.local_support_point(Vector::new(dir[0], dir[1], dir[2]));
                [p.x, p.y, p.z]
            }
        }
    }
}

impl SupportMap for Shape {
    #[inline]
    fn local_support_point(&self, dir: Vector) -> Vector {
        let p = self.support([dir.x, dir.y, dir.z]);
        Vector::new(p[0], p[1], p[2])
    }
}

/// The index of a box's longest side.
fn longest(half: &[f64; 3]) -> usize {
    if half[0] >= half[1] && half[0] >= half[2] {
        0
    } else if half[1] >= half[2] {
        1
    } else {
        2
    }
}

/// A shape fixed in a frame: the shape and its pose in that frame, with the bounds precomputed.
#[derive(Clone, Debug)]
pub struct ShapeInFrame {
    /// The shape.
    pub shape: Shape,
    /// The shape frame in the frame it is attached to (a link, the hand, the base).
    pub x_frame_shape: Se3,
    /// Outer capsule (shape frame).
    pub outer: CapsuleBound,
    /// Inner capsule (shape frame).
    pub inner: CapsuleBound,
    /// Bounding-box half-extents about `outer.center` (shape frame axes) \[m\].
    pub half_extents: [f64; 3],
    /// The same shape as a `parry3d` shape (for queries against a triangle mesh) ...
    pub parry: SharedShape,
    /// ... and its frame in the shape frame (`parry3d`'s cylinders run along y).
    pub x_shape_parry: Pose,
}

impl ShapeInFrame {
    /// A shape at `x_frame_shape`.
    pub fn new(shape: Shape, x_frame_shape: Se3) -> Self {
        let outer = shape.outer_capsule();
        let inner = shape.inner_capsule();
        let half_extents = shape.local_half_extents();
        let (parry, x_shape_parry) = match &shape {
            Shape::Sphere { radius } => (SharedShape::new(Ball::new(*radius)), Pose::IDENTITY),
            Shape::Cylinder { radius, half_length } => (
                SharedShape::new(Cylinder::new(*half_length, *radius)),
                Pose::from_rotation(parry3d_f64::math::Rotation::from_rotation_x(
                    std::f64::consts::FRAC_PI_2,
                )),
            ),
            Shape::Capsule { radius, half_length } => {
                (SharedShape::new(Capsule::new_z(*half_length, *radius)), Pose::IDENTITY)
            }
            Shape::Box { half } => {
                (SharedShape::new(Cuboid::new(Vector::new(half[0], half[1], half[2]))), Pose::IDENTITY)
            }
            Shape::Convex(poly) => (SharedShape::new((**poly).clone()), Pose::IDENTITY),
        };
        Self { shape, x_frame_shape, outer, inner, half_extents, parry, x_shape_parry }
    }
}

/// A shape placed in the base frame for one configuration.
#[derive(Clone, Copy, Debug, Default)]
pub struct Placed {
    /// Rotation of the shape frame in the base frame.
    pub r_base_shape: [[f64; 3]; 3],
    /// Origin of the shape frame in the base frame \[m\].
    pub p_base_shape: [f64; 3],
    /// Outer capsule: segment end points in the base frame and radius.
    pub outer_a: [f64; 3],
    /// See `outer_a`.
    pub outer_b: [f64; 3],
    /// Outer radius \[m\].
    pub outer_r: f64,
    /// Inner capsule end points (base frame) and radius (negative: none).
    pub inner_a: [f64; 3],
    /// See `inner_a`.
    pub inner_b: [f64; 3],
    /// Inner radius \[m\].
    pub inner_r: f64,
    /// Axis-aligned bounding box in the base frame \[m\].
    pub aabb_min: [f64; 3],
    /// See `aabb_min`.
    pub aabb_max: [f64; 3],
}

#[inline(always)]
fn rot(r: &[[f64; 3]; 3], v: &[f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| r[0][i] * v[0] + r[1][i] * v[1] + r[2][i] * v[2])
}

impl Placed {
    /// Places `s` at `x_base_frame · s.x_frame_shape`.
    #[inline]
    pub fn place(x_base_frame: &Se3, s: &ShapeInFrame) -> Placed {
        let x = x_base_frame * &s.x_frame_shape;
        Self::at(&x, s)
    }

    /// Places `s` with its shape frame at `x_base_shape`.
    #[inline]
    pub fn at(x_base_shape: &Se3, s: &ShapeInFrame) -> Placed {
        let r: [[f64; 3]; 3] = x_base_shape.rotation.data.0;
        let t: [f64; 3] = x_base_shape.translation.into();
        let seg = |c: &CapsuleBound| {
            let mid = rot(&r, &c.center);
            let a: [f64; 3] = std::array::from_fn(|i| t[i] + mid[i] - r[c.axis][i] * c.half_length);
            let b: [f64; 3] = std::array::from_fn(|i| t[i] + mid[i] + r[c.axis][i] * c.half_length);
            (a, b)
        };
        let (outer_a, outer_b) = seg(&s.outer);
        let (inner_a, inner_b) = seg(&s.inner);
        let c = rot(&r, &s.outer.center);
        let h = &s.half_extents;
        let ext: [f64; 3] =
            std::array::from_fn(|i| r[0][i].abs() * h[0] + r[1][i].abs() * h[1] + r[2][i].abs() * h[2]);
        let (aabb_min, aabb_max) = match &s.shape {
            // Exact boxes for round shapes: the segment's box grown by the radius.
            Shape::Sphere { radius } | Shape::Capsule { radius, .. } => (
                std::array::from_fn(|i| outer_a[i].min(outer_b[i]) - radius),
                std::array::from_fn(|i| outer_a[i].max(outer_b[i]) + radius),
            ),
            Shape::Cylinder { radius, half_length } => {
                let e: [f64; 3] = std::array::from_fn(|i| {
                    r[2][i].abs() * half_length + radius * (1.0 - r[2][i] * r[2][i]).max(0.0).sqrt()
                });
                (std::array::from_fn(|i| t[i] - e[i]), std::array::from_fn(|i| t[i] + e[i]))
            }
            _ => {
                (std::array::from_fn(|i| t[i] + c[i] - ext[i]), std::array::from_fn(|i| t[i] + c[i] + ext[i]))
            }
        };
        Placed {
            r_base_shape: r,
            p_base_shape: t,
            outer_a,
            outer_b,
            outer_r: s.outer.radius,
            inner_a,
            inner_b,
            inner_r: s.inner.radius,
            aabb_min,
            aabb_max,
        }
    }

    /// The shape frame in the base frame as `parry3d`'s type (for GJK and EPA), made when a
    /// narrow-phase test needs it: most placed shapes are settled by their bounds.
    #[inline]
    pub fn pose(&self) -> Pose {
        let (r, t) = (&self.r_base_shape, &self.p_base_shape);
        // Columns of the rotation matrix; Shepperd's closed form (no iteration).
        Pose::from_parts(
            Vector::new(t[0], t[1], t[2]),
            parry3d_f64::math::Rotation::from_mat3(&parry3d_f64::math::Matrix::from_cols_array_2d(r))
                .normalize(),
        )
    }

    /// Maps a point of the shape frame to the base frame.
    #[inline]
    pub fn to_base(&self, p: &[f64; 3]) -> [f64; 3] {
        let v = rot(&self.r_base_shape, p);
        std::array::from_fn(|i| v[i] + self.p_base_shape[i])
    }

    /// Maps a base-frame direction into the shape frame.
    #[inline]
    pub fn dir_to_local(&self, d: &[f64; 3]) -> [f64; 3] {
        let r = &self.r_base_shape;
        std::array::from_fn(|i| r[i][0] * d[0] + r[i][1] * d[1] + r[i][2] * d[2])
    }
}

/// Rotation taking z to the unit vector `n` (any one; used for plane frames).
pub fn rotation_z_to(n: &Vec3) -> Mat3 {
    let z = Vec3::z();
    let c = z.dot(n);
    if c > 1.0 - 1e-12 {
        return Mat3::identity();
    }
    if c < -1.0 + 1e-12 {
        return Mat3::new(1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0);
    }
    let axis = z.cross(n).normalize();
    *nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_unchecked(axis), c.clamp(-1.0, 1.0).acos())
        .matrix()
}
