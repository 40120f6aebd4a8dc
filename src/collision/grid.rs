//! A sampled signed-distance field of a static solid mesh: cheap, conservative bounds that settle
//! most shape–mesh queries without touching a triangle.
//!
//! The grid covers the mesh's bounding box grown by [`BAND`] with nodes `h` apart ([`SPACING`],
//! or twice that for a large mesh; base frame, metres). Each node keeps the exact distance `d` from the node to the mesh surface and,
//! where it is known, its sign (negative inside the solid), by the exact path's own inside test
//! ([`super::narrow::SolidMesh::contains`], a vote of three rays). A node within `h` of the
//! surface keeps its sign unknown and bounds both ways (`−d ≤ φ ≤ d`): the Baxter meshes are not
//! watertight, and near an open seam a ray's parity may turn.
//!
//! The signed distance `φ` is 1-Lipschitz, so at any point `y` with nearest node `n`:
//! `lo(n) − |y − n| ≤ φ(y) ≤ hi(n) + |y − n|`. A segment (the axis of a capsule bound) is sampled
//! at most `h` apart, each point within half a step of a sample. These bounds only decide the
//! clear cases (a shape well outside, or a point of a shape strictly inside the solid); every
//! other case goes on to the exact triangle test, so the answers are those of the exact test.

use parry3d_f64::math::Vector;
use parry3d_f64::query::PointQuery;
use parry3d_f64::shape::TriMesh;
use rayon::prelude::*;

/// Distance between neighbouring nodes \[m\], doubled until the grid has at most [`MAX_NODES`].
pub const SPACING: f64 = 0.01;
/// The most nodes a grid has.
pub const MAX_NODES: usize = 500_000;
/// The stored values' step \[m\]: a node keeps its distance in whole steps (`i16`, up to
/// 3.2 m), the lowest bit for "sign unknown".
const QUANTUM: f64 = 2e-4;
/// How far the grid reaches past the mesh's bounding box \[m\]; beyond it, the distance to the
/// box is the bound.
pub const BAND: f64 = 0.05;

/// The sampled signed distance of one solid mesh (base frame).
#[derive(Clone)]
pub struct DistanceGrid {
    /// [`triangles_hash`] of the mesh it was computed for.
    hash: u64,
    /// The node (0, 0, 0) \[m\].
    origin: [f64; 3],
    /// Nodes along x, y, z.
    dims: [usize; 3],
    /// Distance between neighbouring nodes \[m\], and its inverse \[1/m\].
    spacing: f64,
    inv_spacing: f64,
    /// The mesh's bounding box \[m\].
    mesh_min: [f64; 3],
    mesh_max: [f64; 3],
    /// Per node, x fastest: the signed distance in [`QUANTUM`]s times two, plus one where the
    /// sign is unknown (then the value is the unsigned distance).
    values: Vec<i16>,
}

impl std::fmt::Debug for DistanceGrid {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("DistanceGrid").field("dims", &self.dims).finish()
    }
}

/// A bound read from a node, loosened by the `f32` rounding of the stored value.
const ROUNDING: f64 = 1e-6;

/// FNV-1a over the triangles' vertices (base frame, the `f64` bits) and indices: a stored grid
/// is used only for the very mesh, at the very pose, it was computed for.
pub fn triangles_hash(trimesh: &TriMesh) -> u64 {
    let mut bytes = Vec::new();
    for v in trimesh.vertices() {
        for c in [v.x, v.y, v.z] {
            bytes.extend_from_slice(&c.to_bits().to_le_bytes());
        }
    }
    for t in trimesh.indices() {
        for i in t {
            bytes.extend_from_slice(&i.to_le_bytes());
        }
    }
    crate::math::hash::fnv1a64(&bytes)
}

/// The stored grids of the embedded Baxter meshes (torso, pedestal), made by
/// `cargo run --release --example distance_grids`.
pub const EMBEDDED_GRIDS: [&[u8]; 2] = [
    include_bytes!("../../assets/baxter_description/distance_grid/torso.grid"),
    include_bytes!("../../assets/baxter_description/distance_grid/pedestal.grid"),
];

/// The stored grid of the mesh of these triangles (base frame), if one was made for it.
pub fn stored(trimesh: &TriMesh) -> Option<DistanceGrid> {
    let hash = triangles_hash(trimesh);
    EMBEDDED_GRIDS.iter().find_map(|bytes| {
        let header = bytes.get(..40).and_then(|h| std::str::from_utf8(h).ok()).unwrap_or("");
        header.contains(&format!("{hash:016x}")).then(|| DistanceGrid::read(bytes)).flatten()
    })
}

impl DistanceGrid {
    /// The grid of the solid bounded by `trimesh` (base frame): the exact distance to the
    /// surface and, away from it, the solid's inside test `contains` at every node (seconds for
    /// the torso: the embedded meshes' grids are computed once and stored, see [`stored`]).
    pub fn compute(trimesh: &TriMesh, contains: impl Fn(&[f64; 3]) -> bool + Sync) -> DistanceGrid {
        let aabb = trimesh.local_aabb();
        let mesh_min = [aabb.mins.x, aabb.mins.y, aabb.mins.z];
        let mesh_max = [aabb.maxs.x, aabb.maxs.y, aabb.maxs.z];
        let origin = mesh_min.map(|v| v - BAND);
        let mut spacing = SPACING;
        let dims = loop {
            let dims: [usize; 3] = std::array::from_fn(|i| {
                ((mesh_max[i] - mesh_min[i] + 2.0 * BAND) / spacing).ceil() as usize + 1
            });
            if dims.iter().product::<usize>() <= MAX_NODES {
                break dims;
            }
            spacing *= 2.0;
        };
        let [nx, ny, _] = dims;
        let n = dims.iter().product::<usize>();
        let step = |d: f64| (d / QUANTUM).round().clamp(-16383.0, 16383.0) as i16 * 2;
        let values: Vec<i16> = (0..n)
            .into_par_iter()
            .map(|i| {
                let (x, y, z) = (i % nx, (i / nx) % ny, i / (nx * ny));
                let p = [
                    origin[0] + x as f64 * spacing,
                    origin[1] + y as f64 * spacing,
                    origin[2] + z as f64 * spacing,
                ];
                let v = Vector::new(p[0], p[1], p[2]);
                let d = (trimesh.project_local_point(v, false).point - v).length();
                // Near the surface the sign is not trusted (an open seam may turn a ray's parity).
                if d <= spacing {
                    step(d) + 1
                } else if contains(&p) {
                    step(-d)
                } else {
                    step(d)
                }
            })
            .collect();
        DistanceGrid {
            hash: triangles_hash(trimesh),
            origin,
            dims,
            spacing,
            inv_spacing: 1.0 / spacing,
            mesh_min,
            mesh_max,
            values,
        }
    }

    /// The grid as bytes (the format [`DistanceGrid::read`] reads: a header line, then the
    /// numbers little-endian).
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut out = format!("baxter-distance-grid 2 {:016x}\n", self.hash).into_bytes();
        for v in self.origin.iter().chain(&self.mesh_min).chain(&self.mesh_max).chain([&self.spacing]) {
            out.extend_from_slice(&v.to_le_bytes());
        }
        for d in self.dims {
            out.extend_from_slice(&(d as u32).to_le_bytes());
        }
        for v in &self.values {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out
    }

    /// Reads [`DistanceGrid::to_bytes`]' format; `None` when it is not one.
    pub fn read(bytes: &[u8]) -> Option<DistanceGrid> {
        let nl = bytes.iter().position(|&b| b == b'\n')?;
        let header = std::str::from_utf8(&bytes[..nl]).ok()?;
        let hash = u64::from_str_radix(header.strip_prefix("baxter-distance-grid 2 ")?, 16).ok()?;
        let mut rest = &bytes[nl + 1..];
        let mut f64s = [0.0f64; 10];
        for v in &mut f64s {
            *v = f64::from_le_bytes(rest.get(..8)?.try_into().ok()?);
            rest = &rest[8..];
        }
        let mut dims = [0usize; 3];
        for d in &mut dims {
            *d = u32::from_le_bytes(rest.get(..4)?.try_into().ok()?) as usize;
            rest = &rest[4..];
        }
        let n = dims.iter().product::<usize>();
        if dims.contains(&0) || rest.len() != 2 * n || f64s[9].is_nan() || f64s[9] <= 0.0 {
            return None;
        }
        let values = rest.chunks_exact(2).map(|c| i16::from_le_bytes([c[0], c[1]])).collect();
        Some(DistanceGrid {
            hash,
            origin: [f64s[0], f64s[1], f64s[2]],
            mesh_min: [f64s[3], f64s[4], f64s[5]],
            mesh_max: [f64s[6], f64s[7], f64s[8]],
            dims,
            spacing: f64s[9],
            inv_spacing: 1.0 / f64s[9],
            values,
        })
    }

    /// The hash of the triangles this grid was computed for.
    pub fn hash(&self) -> u64 {
        self.hash
    }

    /// Nodes along x, y and z.
    pub fn dims(&self) -> [usize; 3] {
        self.dims
    }

    /// A lower and an upper bound of the signed distance at node `k` \[m\], loosened by the
    /// rounding of the stored value.
    #[inline(always)]
    fn bounds(&self, k: usize) -> (f64, f64) {
        let v = self.values[k];
        let d = f64::from(v >> 1) * QUANTUM;
        let r = 0.5 * QUANTUM + ROUNDING;
        if v & 1 == 1 { (-d - r, d + r) } else { (d - r, d + r) }
    }

    /// The nearest node of `p` (clamped into the grid) and the distance from `p` to it.
    #[inline(always)]
    fn nearest(&self, p: &[f64; 3]) -> (usize, f64) {
        let mut index = 0usize;
        let mut stride = 1usize;
        let mut d2 = 0.0;
        for i in 0..3 {
            // Rounded by truncation of a non-negative value (no libm call).
            let k = ((p[i] - self.origin[i]) * self.inv_spacing).clamp(0.0, (self.dims[i] - 1) as f64);
            let k = (k + 0.5) as usize;
            let e = p[i] - (self.origin[i] + k as f64 * self.spacing);
            d2 += e * e;
            index += k * stride;
            stride *= self.dims[i];
        }
        (index, d2.sqrt())
    }

    /// A lower bound of the signed distance at `p` \[m\].
    #[inline(always)]
    pub fn lower(&self, p: &[f64; 3]) -> f64 {
        // Outside the mesh's box, the distance to the box bounds it (the solid is in the box).
        let mut box_d2 = 0.0;
        for i in 0..3 {
            let e = (self.mesh_min[i] - p[i]).max(p[i] - self.mesh_max[i]).max(0.0);
            box_d2 += e * e;
        }
        let (k, e) = self.nearest(p);
        let node = self.bounds(k).0 - e;
        if box_d2 > 0.0 { node.max(box_d2.sqrt()) } else { node }
    }

    /// An upper bound of the signed distance at `p` \[m\] (`+∞` off the grid), and an upper bound
    /// of the distance from `p` to the surface.
    #[inline(always)]
    pub fn upper(&self, p: &[f64; 3]) -> (f64, f64) {
        let (k, e) = self.nearest(p);
        let off = (0..3).any(|i| {
            p[i] < self.origin[i] || p[i] > self.origin[i] + (self.dims[i] - 1) as f64 * self.spacing
        });
        if off {
            return (f64::INFINITY, f64::INFINITY);
        }
        let (lo, hi) = self.bounds(k);
        (hi + e, (-lo).max(hi) + e)
    }

    /// Whether every point of the segment `a`–`b` has a signed distance of at least `need` \[m\]
    /// (proven by the bounds; `false` when they cannot prove it).
    ///
    /// Sphere tracing: a point `y` with `lower(y) = need + l`, `l > 0`, proves every point within
    /// `l` of it, so the walk along the segment moves on by `l`; it gives up (the exact test
    /// decides) where `l` falls under a quarter of the grid's spacing.
    #[inline]
    pub fn segment_clear(&self, a: &[f64; 3], b: &[f64; 3], need: f64) -> bool {
        let d: [f64; 3] = std::array::from_fn(|i| b[i] - a[i]);
        let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        let mid: [f64; 3] = std::array::from_fn(|i| a[i] + 0.5 * d[i]);
        // One look first: the ball around the middle holds the whole segment.
        if self.lower(&mid) - 0.5 * len >= need {
            return true;
        }
        let min_step = 0.25 * self.spacing;
        let inv_len = if len > 0.0 { 1.0 / len } else { 0.0 };
        let mut t = 0.0;
        loop {
            let p: [f64; 3] = std::array::from_fn(|i| a[i] + (t * inv_len).min(1.0) * d[i]);
            let l = self.lower(&p) - need;
            if l < min_step {
                return false;
            }
            // Proven up to t + l along the segment.
            if t + l >= len {
                return true;
            }
            t += l;
        }
    }

    /// An upper bound of the distance from the capsule `a`–`b` of radius `r` (≥ 0) to the surface
    /// \[m\] (0 when it may touch it): the least `upper(y).1 − r` over the axis's ends and
    /// middle. The exact nearest-triangle search needs to look no farther.
    #[inline]
    pub fn capsule_surface_upper(&self, a: &[f64; 3], b: &[f64; 3], r: f64) -> f64 {
        let mid: [f64; 3] = std::array::from_fn(|i| 0.5 * (a[i] + b[i]));
        [a, &mid, b].into_iter().map(|p| self.upper(p).1 - r).fold(f64::INFINITY, f64::min).max(0.0)
    }

    /// Whether the bounds prove that the capsule `a`–`b` of radius `r` (≥ 0) comes closer than
    /// `margin` (≥ 0) to the solid: a point of its axis strictly inside, or the surface nearer a
    /// point of its axis than `r + margin`.
    #[inline]
    pub fn capsule_touches(&self, a: &[f64; 3], b: &[f64; 3], r: f64, margin: f64) -> bool {
        let d: [f64; 3] = std::array::from_fn(|i| b[i] - a[i]);
        let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        let steps = (len / self.spacing).ceil().max(1.0) as usize;
        (0..=steps).any(|s| {
            let t = s as f64 / steps as f64;
            let p: [f64; 3] = std::array::from_fn(|i| a[i] + t * d[i]);
            let (phi, surface) = self.upper(&p);
            phi < 0.0 || surface < r + margin
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::collision::CollisionModel;
    use crate::collision::narrow::SolidMesh;
    use rand::{Rng, SeedableRng};

    /// The exact signed distance of a point: the nearest triangle, the side by the inside test.
    fn exact(mesh: &SolidMesh, p: &[f64; 3]) -> f64 {
        let v = Vector::new(p[0], p[1], p[2]);
        let d = (mesh.trimesh.project_local_point(v, false).point - v).length();
        if mesh.contains(p) { -d } else { d }
    }

    #[test]
    fn the_embedded_meshes_have_their_stored_grids_and_the_bounds_hold() {
        let model = CollisionModel::embedded();
        let meshes: Vec<_> = model.solid_meshes.iter().flatten().collect();
        assert_eq!(meshes.len(), 2);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        for mesh in meshes {
            let g = mesh.grid.as_ref().expect("a stored grid for an embedded mesh");
            assert_eq!(g.hash(), triangles_hash(&mesh.trimesh));
            // Round trip of the stored format.
            let again = DistanceGrid::read(&g.to_bytes()).unwrap();
            assert_eq!((again.values.len(), again.dims, again.spacing), (g.values.len(), g.dims, g.spacing));
            // Points around and inside the mesh: lower ≤ φ ≤ upper, away from the surface (where the
            // inside test itself may turn at an open seam).
            let (lo, hi) = (g.mesh_min, g.mesh_max);
            let mut checked = [0usize; 2];
            for _ in 0..400 {
                let p: [f64; 3] = std::array::from_fn(|i| rng.random_range(lo[i] - 0.04..hi[i] + 0.04));
                let phi = exact(mesh, &p);
                if phi.abs() < 2.0 * g.spacing {
                    continue;
                }
                checked[(phi < 0.0) as usize] += 1;
                assert!(g.lower(&p) <= phi + 1e-9, "lower {} > φ {phi} at {p:?}", g.lower(&p));
                let (upper, surface) = g.upper(&p);
                assert!(
                    phi <= upper + 1e-9 && phi.abs() <= surface + 1e-9,
                    "upper {upper} < φ {phi} at {p:?}"
                );
                // The bounds are tight to the grid's resolution.
                assert!(upper - g.lower(&p) < 2.0 * g.spacing, "loose bounds at {p:?}");
            }
            assert!(checked[0] > 50 && checked[1] > 10, "{checked:?}");
        }
    }

    /// The bound that ends the nearest-triangle search early is never below the capsule's exact
    /// distance to the surface (the least over 1,001 axis points, minus the radius).
    #[test]
    fn the_capsule_surface_bound_is_never_below_the_distance() {
        let model = CollisionModel::embedded();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        for mesh in model.solid_meshes.iter().flatten() {
            let g = mesh.grid.as_ref().unwrap();
            let (lo, hi) = (g.mesh_min, g.mesh_max);
            let mut tight = 0;
            for _ in 0..200 {
                let a: [f64; 3] = std::array::from_fn(|i| rng.random_range(lo[i] - 0.04..hi[i] + 0.04));
                let b: [f64; 3] = std::array::from_fn(|i| a[i] + rng.random_range(-0.15..0.15));
                let r = rng.random_range(0.0..0.05);
                let exact = (0..=1000)
                    .map(|k| {
                        let t = k as f64 / 1000.0;
                        let v = Vector::new(
                            a[0] + t * (b[0] - a[0]),
                            a[1] + t * (b[1] - a[1]),
                            a[2] + t * (b[2] - a[2]),
                        );
                        (mesh.trimesh.project_local_point(v, false).point - v).length() - r
                    })
                    .fold(f64::INFINITY, f64::min)
                    .max(0.0);
                let bound = g.capsule_surface_upper(&a, &b, r);
                assert!(bound + 1e-9 >= exact - 3e-4, "bound {bound} < distance {exact}");
                tight += usize::from(bound - exact < 2.0 * g.spacing);
            }
            assert!(tight > 100, "the bound is useful: {tight} of 200 within two spacings");
        }
    }

    #[test]
    fn another_mesh_finds_no_stored_grid_and_a_bad_file_is_refused() {
        let v = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let tm = TriMesh::new(
            v.iter().map(|p| Vector::new(p[0], p[1], p[2])).collect(),
            vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
        )
        .unwrap();
        let mesh = SolidMesh::new(tm);
        assert!(mesh.grid.is_none());
        let g = DistanceGrid::compute(&mesh.trimesh, |p| mesh.contains(p));
        // A tetrahedron: the centroid is inside, a far corner outside.
        assert!(g.upper(&[0.2, 0.2, 0.2]).0 < 0.0 || g.upper(&[0.2, 0.2, 0.2]).1 < 0.2);
        assert!(g.lower(&[1.0, 1.0, 1.0]) > 0.3);
        assert!(DistanceGrid::read(b"baxter-distance-grid 2 00\n").is_none());
        let mut bytes = g.to_bytes();
        bytes.pop();
        assert!(DistanceGrid::read(&bytes).is_none());
    }
}
