//! The reachable workspace by Monte Carlo sampling of the joint space (Craig 2005, §4.2 on
//! workspaces; the voxel estimate of its volume is the occupancy-grid method of robot-reachability
//! maps, e.g. Zacharias et al. 2007).
//!
//! # Method
//!
//! 1. **Sampling.** `samples` joint vectors are drawn uniformly and independently from the box
//!    `[lower_k, upper_k]` (a joint with `lower_k == upper_k` is fixed). The sample index space is
//!    cut into chunks of [`CHUNK_SAMPLES`]; chunk `c` draws from its own ChaCha8 stream, key
//!    derived from `seed` by SplitMix64 and stream number `c`, so every sample's joint vector
//!    depends only on `(seed, index)`. Every reduction below (bit OR, integer sums, min, max) is
//!    exact and order-free, so the result is identical for any number of threads.
//! 2. **Positions.** Only the end-effector position is needed, so FK runs backwards on a point
//!    ([`PositionChain`]): `p ← x_parent_joint[k] · Rz(q_k) · p` from the tool point down to the
//!    base, 13 multiplications per joint instead of a 36-multiplication pose composition.
//!    Positions are expressed in the requested frame.
//! 3. **Occupancy.** Each position marks its voxel in a dense bit grid whose cells are the cubes
//!    `[i·h, (i+1)·h)` of the requested frame (`h` = `resolution`), over the cube that bounds the
//!    arm's reach from the shoulder (the sum of the link lengths). A second bit grid records voxels
//!    hit at least twice.
//! 4. **Volume** = occupied voxels × h³. At a fixed `h` the estimate grows with the number of
//!    samples towards the volume of the voxels that meet the workspace, which exceeds the true
//!    volume by about (surface area) × h / 2; as `h` shrinks more samples are needed to hit every
//!    voxel. The voxels hit exactly once ([`Workspace::singleton_voxels`]) measure the remaining
//!    under-sampling: by the Good–Turing estimate, singletons / samples is the chance that one
//!    more sample lands in a voxel not yet seen.
//!
//! Reach is measured from the shoulder (the S0 joint frame origin), the bounding box is that of
//! the sampled positions. All lengths are in metres, angles in radians.
//!
//! # Keeping only some samples
//!
//! [`sample_workspace_filtered`] takes a [`SampleFilter`]: a factory, called once per chunk on
//! the worker that runs it, of a predicate that says whether a sample's joint vector is kept (a
//! collision checker, which needs its own mutable buffers per worker, is the use). A rejected
//! sample still draws its random numbers, so every kept sample is the one the unfiltered run
//! would have drawn at that index; it counts in [`Workspace::rejected`] and nowhere else. This
//! module knows nothing of what the predicate checks.

use std::time::Instant;

use rand::RngCore;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use crate::math::sincos::joint_sin_cos;
use crate::math::{Se3, Vec3};
use crate::model::{Chain, JointVector, N_JOINTS};

/// A factory of per-worker predicates: `filter()` returns a predicate that answers `true` for a
/// joint vector \[rad\] whose sample is kept. Called once per chunk of [`CHUNK_SAMPLES`].
pub type SampleFilter<'a> = dyn Fn() -> Box<dyn FnMut(&JointVector) -> bool + 'a> + Sync + 'a;

/// Samples per chunk: each chunk has its own random stream, and the deadline is checked between
/// chunks.
pub const CHUNK_SAMPLES: u64 = 1 << 15;

/// Largest number of voxels (bits) one occupancy grid may have.
pub const MAX_GRID_CELLS: u64 = 1 << 26;

/// Bins along each axis of the density projections kept for pictures.
pub const PROJECTION_BINS: usize = 256;

/// The chain reduced to what the end-effector position needs, in the requested frame.
///
/// `p_frame_ee = x_frame_parent[0]·Rz(q_0)·x_frame_parent[1]·Rz(q_1)···Rz(q_6)·p_w2_ee`, where
/// `x_frame_parent[0]` is joint 0's placement already expressed in the requested frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PositionChain {
    /// Rotation (row-major) of joint frame `k` at `q_k = 0` in its parent (`k = 0`: in the frame).
    rot: [[f64; 9]; N_JOINTS],
    /// Translation of joint frame `k` at `q_k = 0` in its parent \[m\].
    trans: [[f64; 3]; N_JOINTS],
    /// The end-effector point in the W2 joint frame \[m\].
    p_w2_ee: [f64; 3],
}

impl PositionChain {
    /// The position chain of `chain` for the end-effector at the hand (or `x_hand_tool` past
    /// it), positions expressed in a frame whose pose in the base frame is `x_base_frame`.
    pub fn new(chain: &Chain, x_hand_tool: Option<&Se3>, x_base_frame: &Se3) -> Self {
        let p_hand_ee = x_hand_tool.map_or(Vec3::zeros(), |t| t.translation);
        let p_w2_ee = chain.x_w2_hand.transform_point(&p_hand_ee);
        let mut rot = [[0.0; 9]; N_JOINTS];
        let mut trans = [[0.0; 3]; N_JOINTS];
        for k in 0..N_JOINTS {
            let x = if k == 0 {
                x_base_frame.inverse() * chain.x_parent_joint[0]
            } else {
                chain.x_parent_joint[k]
            };
            for r in 0..3 {
                for c in 0..3 {
                    rot[k][3 * r + c] = x.rotation[(r, c)];
                }
                trans[k][r] = x.translation[r];
            }
        }
        Self { rot, trans, p_w2_ee: [p_w2_ee.x, p_w2_ee.y, p_w2_ee.z] }
    }

    /// The end-effector position \[m\] for the sines and cosines `(sin q_k, cos q_k)` of the
    /// joint angles.
    #[inline(always)]
    pub fn position_from_sin_cos(&self, sc: &[(f64, f64); N_JOINTS]) -> [f64; 3] {
        let [mut x, mut y, mut z] = self.p_w2_ee;
        for k in (0..N_JOINTS).rev() {
            let (s, c) = sc[k];
            let (rx, ry) = (c * x - s * y, s * x + c * y);
            let r = &self.rot[k];
            let t = &self.trans[k];
            let nx = r[0] * rx + r[1] * ry + r[2] * z + t[0];
            let ny = r[3] * rx + r[4] * ry + r[5] * z + t[1];
            let nz = r[6] * rx + r[7] * ry + r[8] * z + t[2];
            x = nx;
            y = ny;
            z = nz;
        }
        [x, y, z]
    }

    /// The end-effector positions \[m\] of `B` samples at once, from `s[k][b] = sin q_k` and
    /// `c[k][b] = cos q_k` of sample `b`; returns `p[axis][b]`. The samples' independent
    /// dependency chains interleave (and vectorise), which a one-sample recursion cannot.
    #[inline(always)]
    pub fn positions_batch<const B: usize>(
        &self,
        s: &[[f64; B]; N_JOINTS],
        c: &[[f64; B]; N_JOINTS],
    ) -> [[f64; B]; 3] {
        let mut x = [self.p_w2_ee[0]; B];
        let mut y = [self.p_w2_ee[1]; B];
        let mut z = [self.p_w2_ee[2]; B];
        for k in (0..N_JOINTS).rev() {
            let r = &self.rot[k];
            let t = &self.trans[k];
            for b in 0..B {
                let (rx, ry) = (c[k][b] * x[b] - s[k][b] * y[b], s[k][b] * x[b] + c[k][b] * y[b]);
                let nx = r[0] * rx + r[1] * ry + r[2] * z[b] + t[0];
                let ny = r[3] * rx + r[4] * ry + r[5] * z[b] + t[1];
                let nz = r[6] * rx + r[7] * ry + r[8] * z[b] + t[2];
                x[b] = nx;
                y[b] = ny;
                z[b] = nz;
            }
        }
        [x, y, z]
    }

    /// The end-effector position \[m\] for joint angles `q` \[rad\].
    #[inline]
    pub fn position(&self, q: &JointVector) -> [f64; 3] {
        let (sin, cos) = joint_sin_cos(q);
        let sc: [(f64, f64); N_JOINTS] = std::array::from_fn(|k| (sin[k], cos[k]));
        self.position_from_sin_cos(&sc)
    }

    /// The origin of joint 0 (the shoulder) in the frame \[m\].
    pub fn p_frame_joint0(&self) -> Vec3 {
        Vec3::from(self.trans[0])
    }

    /// An upper bound on the end-effector's distance from joint 0's origin \[m\]: the sum of the
    /// link lengths.
    pub fn reach_bound(&self) -> f64 {
        let norm = |v: &[f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        self.trans[1..].iter().map(norm).sum::<f64>() + norm(&self.p_w2_ee)
    }
}

/// What to sample and how to summarise it. Lengths in metres, angles in radians.
#[derive(Clone, Copy, Debug)]
pub struct WorkspaceSpec {
    /// The end-effector position kernel, in the frame the results are expressed in.
    pub chain: PositionChain,
    /// Lower end of each joint's sampling range \[rad\].
    pub lower: JointVector,
    /// Upper end of each joint's sampling range \[rad\]; equal to `lower` for a fixed joint.
    pub upper: JointVector,
    /// Number of joint vectors to draw.
    pub samples: u64,
    /// Seed of the random streams.
    pub seed: u64,
    /// Voxel edge length \[m\].
    pub resolution: f64,
    /// Also accumulate the three density projections used for pictures.
    pub projections: bool,
    /// Stop drawing new chunks after this instant (the result then says so).
    pub deadline: Option<Instant>,
}

/// Why a workspace could not be computed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum WorkspaceError {
    /// The occupancy grid would have more than [`MAX_GRID_CELLS`] voxels.
    #[error("the occupancy grid would have {cells} voxels (at most {max}); use a coarser resolution")]
    GridTooLarge {
        /// Voxels the grid would need.
        cells: u64,
        /// The cap, [`MAX_GRID_CELLS`].
        max: u64,
    },
    /// A parameter is not a finite number in its range.
    #[error("{0}")]
    Invalid(&'static str),
}

/// A dense grid of cubic voxels aligned with the frame's axes; voxel `(i, j, k)` is the cube
/// `[origin + (i, j, k)·h, origin + (i+1, j+1, k+1)·h)`, `origin` a multiple of `h`.
#[derive(Clone, Debug, PartialEq)]
pub struct VoxelGrid {
    /// Corner of voxel `(0, 0, 0)` \[m\].
    pub origin: [f64; 3],
    /// Voxel edge length \[m\].
    pub resolution: f64,
    /// Number of voxels along x, y, z.
    pub dims: [usize; 3],
    /// Voxels hit at least once, bit `i + nx·(j + ny·k)`.
    occupied: Vec<u64>,
    /// Voxels hit at least twice.
    repeated: Vec<u64>,
}

impl VoxelGrid {
    /// An empty grid covering the cube `centre ± half_width` \[m\] with voxels of edge
    /// `resolution` \[m\].
    pub fn covering(centre: Vec3, half_width: f64, resolution: f64) -> Result<Self, WorkspaceError> {
        if !(resolution.is_finite() && resolution > 0.0 && half_width.is_finite() && half_width >= 0.0) {
            return Err(WorkspaceError::Invalid("resolution and reach must be finite and positive"));
        }
        let mut origin = [0.0; 3];
        let mut dims = [0usize; 3];
        let mut cells = 1u64;
        for a in 0..3 {
            let lo = ((centre[a] - half_width) / resolution).floor();
            let hi = ((centre[a] + half_width) / resolution).floor() + 1.0;
            let n = hi - lo;
            if !(n.is_finite() && n <= MAX_GRID_CELLS as f64) {
                return Err(WorkspaceError::GridTooLarge { cells: u64::MAX, max: MAX_GRID_CELLS });
            }
            origin[a] = lo * resolution;
            dims[a] = n as usize;
            cells = cells.saturating_mul(n as u64);
        }
        if cells > MAX_GRID_CELLS {
            return Err(WorkspaceError::GridTooLarge { cells, max: MAX_GRID_CELLS });
        }
        let words = (cells as usize).div_ceil(64);
        Ok(Self { origin, resolution, dims, occupied: vec![0; words], repeated: vec![0; words] })
    }

    /// An empty grid with the same geometry.
    fn empty_like(&self) -> Self {
        Self { occupied: vec![0; self.occupied.len()], repeated: vec![0; self.repeated.len()], ..*self }
    }

    /// Total number of voxels.
    pub fn cells(&self) -> usize {
        self.dims[0] * self.dims[1] * self.dims[2]
    }

    /// The voxel indices `(i, j, k)` of a point \[m\], if it lies inside the grid.
    #[inline(always)]
    pub fn voxel_of(&self, p: [f64; 3]) -> Option<[usize; 3]> {
        let inv = 1.0 / self.resolution;
        let mut ijk = [0usize; 3];
        for a in 0..3 {
            let f = (p[a] - self.origin[a]) * inv;
            // NaN fails both comparisons; for f >= 0 truncation is the floor.
            if !(f >= 0.0 && f < self.dims[a] as f64) {
                return None;
            }
            ijk[a] = f as usize;
        }
        Some(ijk)
    }

    #[inline(always)]
    fn linear(&self, ijk: [usize; 3]) -> usize {
        ijk[0] + self.dims[0] * (ijk[1] + self.dims[1] * ijk[2])
    }

    /// Marks the voxel containing `p`; returns false if `p` is outside the grid.
    #[inline(always)]
    fn mark(&mut self, p: [f64; 3]) -> bool {
        match self.voxel_of(p) {
            Some(ijk) => {
                let i = self.linear(ijk);
                let (w, m) = (i >> 6, 1u64 << (i & 63));
                self.repeated[w] |= self.occupied[w] & m;
                self.occupied[w] |= m;
                true
            }
            None => false,
        }
    }

    /// Folds another grid of the same geometry into this one.
    fn merge(&mut self, other: &VoxelGrid) {
        for w in 0..self.occupied.len() {
            self.repeated[w] |= other.repeated[w] | (self.occupied[w] & other.occupied[w]);
            self.occupied[w] |= other.occupied[w];
        }
    }

    /// Whether voxel `(i, j, k)` was hit.
    #[inline]
    pub fn is_occupied(&self, ijk: [usize; 3]) -> bool {
        let i = self.linear(ijk);
        self.occupied[i >> 6] >> (i & 63) & 1 == 1
    }

    /// Whether the voxel containing `p` \[m\] was hit (false outside the grid).
    pub fn contains(&self, p: [f64; 3]) -> bool {
        self.voxel_of(p).is_some_and(|ijk| self.is_occupied(ijk))
    }

    /// Number of voxels hit.
    pub fn occupied_count(&self) -> u64 {
        self.occupied.iter().map(|w| u64::from(w.count_ones())).sum()
    }

    /// Number of voxels hit exactly once.
    pub fn singleton_count(&self) -> u64 {
        self.occupied.iter().zip(&self.repeated).map(|(o, r)| u64::from((o & !r).count_ones())).sum()
    }

    /// The centre of voxel `(i, j, k)` \[m\].
    pub fn centre(&self, ijk: [usize; 3]) -> [f64; 3] {
        std::array::from_fn(|a| self.origin[a] + (ijk[a] as f64 + 0.5) * self.resolution)
    }

    /// Iterates over the linear indices of the occupied voxels, in increasing order.
    fn occupied_indices(&self) -> impl Iterator<Item = usize> + '_ {
        self.occupied.iter().enumerate().flat_map(|(w, &word)| {
            let mut bits = word;
            std::iter::from_fn(move || {
                if bits == 0 {
                    return None;
                }
                let b = bits.trailing_zeros() as usize;
                bits &= bits - 1;
                Some(w * 64 + b)
            })
        })
    }

    fn unlinear(&self, i: usize) -> [usize; 3] {
        let (nx, ny) = (self.dims[0], self.dims[1]);
        [i % nx, (i / nx) % ny, i / (nx * ny)]
    }

    /// Centres \[m\] of at most `max_points` occupied voxels, spread evenly over the occupied
    /// voxels in index order (x fastest, then y, then z): with `n` occupied voxels and `m < n`
    /// points wanted, point `j` is occupied voxel `⌊j·n/m⌋`.
    pub fn sample_centres(&self, max_points: usize) -> Vec<[f64; 3]> {
        let n = self.occupied_count() as usize;
        let m = max_points.min(n);
        let mut out = Vec::with_capacity(m);
        if m == 0 {
            return out;
        }
        let mut next = 0usize; // index j of the next point to emit
        for (rank, i) in self.occupied_indices().enumerate() {
            // Emit voxel `rank` when it is ⌊j·n/m⌋ for the next j.
            if rank == (next as u128 * n as u128 / m as u128) as usize {
                out.push(self.centre(self.unlinear(i)));
                next += 1;
                if next == m {
                    break;
                }
            }
        }
        out
    }

    /// The layer of voxels that contains the plane `axis = value` \[m\], or `None` if the plane
    /// misses the grid. The slice's first in-plane axis is the lower-numbered remaining axis.
    pub fn slice(&self, axis: usize, value: f64) -> Option<OccupancySlice> {
        if axis > 2 {
            return None;
        }
        let f = ((value - self.origin[axis]) / self.resolution).floor();
        if !(f >= 0.0 && f < self.dims[axis] as f64) {
            return None;
        }
        let layer = f as usize;
        let (u, v) = match axis {
            0 => (1, 2),
            1 => (0, 2),
            _ => (0, 1),
        };
        let (nu, nv) = (self.dims[u], self.dims[v]);
        let mut cells = vec![false; nu * nv];
        for iv in 0..nv {
            for iu in 0..nu {
                let mut ijk = [0usize; 3];
                ijk[axis] = layer;
                ijk[u] = iu;
                ijk[v] = iv;
                cells[iv * nu + iu] = self.is_occupied(ijk);
            }
        }
        Some(OccupancySlice {
            axis,
            axes: [u, v],
            layer_min: self.origin[axis] + layer as f64 * self.resolution,
            origin: [self.origin[u], self.origin[v]],
            resolution: self.resolution,
            dims: [nu, nv],
            cells,
        })
    }
}

/// One layer of the occupancy grid: the voxels whose `axis` coordinate range contains a value.
#[derive(Clone, Debug, PartialEq)]
pub struct OccupancySlice {
    /// The axis normal to the slice (0 = x, 1 = y, 2 = z).
    pub axis: usize,
    /// The two in-plane axes `[u, v]`, in increasing order.
    pub axes: [usize; 2],
    /// Lower bound of the layer along `axis` \[m\]; it spans `[layer_min, layer_min + h)`.
    pub layer_min: f64,
    /// Corner of cell `(0, 0)` along `u` and `v` \[m\].
    pub origin: [f64; 2],
    /// Cell edge length \[m\].
    pub resolution: f64,
    /// Cells along `u` and `v`.
    pub dims: [usize; 2],
    /// Occupancy, row-major: cell `(iu, iv)` at `iv · dims[0] + iu`.
    pub cells: Vec<bool>,
}

/// Sample counts on a square grid over two of the frame's axes (a density projection).
#[derive(Clone, Debug, PartialEq)]
pub struct Projection {
    /// The horizontal and vertical axes of the projection (0 = x, 1 = y, 2 = z).
    pub axes: [usize; 2],
    /// Lower corner of bin `(0, 0)` along the two axes \[m\].
    pub origin: [f64; 2],
    /// Bin edge length \[m\].
    pub bin: f64,
    /// Bins along each axis ([`PROJECTION_BINS`]).
    pub n: usize,
    /// Sample counts, row-major: bin `(iu, iv)` at `iv · n + iu`.
    pub counts: Vec<u32>,
}

impl Projection {
    fn new(axes: [usize; 2], centre: Vec3, half_width: f64) -> Self {
        let n = PROJECTION_BINS;
        Self {
            axes,
            origin: [centre[axes[0]] - half_width, centre[axes[1]] - half_width],
            bin: 2.0 * half_width / n as f64,
            n,
            counts: vec![0; n * n],
        }
    }

    #[inline(always)]
    fn add(&mut self, p: [f64; 3]) {
        let inv = 1.0 / self.bin;
        let fu = (p[self.axes[0]] - self.origin[0]) * inv;
        let fv = (p[self.axes[1]] - self.origin[1]) * inv;
        let nf = self.n as f64;
        if fu >= 0.0 && fu < nf && fv >= 0.0 && fv < nf {
            let i = fv as usize * self.n + fu as usize;
            self.counts[i] = self.counts[i].saturating_add(1);
        }
    }

    fn merge(&mut self, other: &Projection) {
        for (a, b) in self.counts.iter_mut().zip(&other.counts) {
            *a = a.saturating_add(*b);
        }
    }
}

/// The sampled workspace. Positions are in the frame of [`WorkspaceSpec::chain`] \[m\].
#[derive(Clone, Debug, PartialEq)]
pub struct Workspace {
    /// Samples asked for.
    pub samples_requested: u64,
    /// Samples drawn (fewer than asked when the deadline passed), kept or rejected.
    pub samples: u64,
    /// Samples drawn that the filter rejected (0 without one); every summary below is of the
    /// `samples - rejected` kept ones.
    pub rejected: u64,
    /// True when the deadline stopped the sampling early.
    pub timed_out: bool,
    /// Lowest x, y, z of the sampled positions \[m\] (`+∞` with no samples).
    pub bbox_min: [f64; 3],
    /// Highest x, y, z of the sampled positions \[m\] (`−∞` with no samples).
    pub bbox_max: [f64; 3],
    /// Smallest distance from the shoulder to a sampled position \[m\].
    pub reach_min: f64,
    /// Largest distance from the shoulder to a sampled position \[m\].
    pub reach_max: f64,
    /// The shoulder (S0 joint frame origin) \[m\].
    pub p_frame_shoulder: [f64; 3],
    /// The occupancy grid.
    pub grid: VoxelGrid,
    /// Voxels hit.
    pub occupied_voxels: u64,
    /// Voxels hit exactly once.
    pub singleton_voxels: u64,
    /// Occupied voxels × resolution³ \[m³\].
    pub volume: f64,
    /// Density projections onto (x, y), (y, z) and (x, z) of the kept samples, when asked for.
    pub projections: Option<[Projection; 3]>,
    /// With a filter and projections asked for: the same projections of the rejected samples
    /// (their end-effector positions are computed before the filter runs), so a picture can show
    /// the unfiltered workspace (kept + rejected) beside the kept one.
    pub rejected_projections: Option<[Projection; 3]>,
}

/// The per-worker partial result.
struct Partial {
    samples: u64,
    rejected: u64,
    timed_out: bool,
    bbox_min: [f64; 3],
    bbox_max: [f64; 3],
    reach2_min: f64,
    reach2_max: f64,
    grid: VoxelGrid,
    projections: Option<[Projection; 3]>,
    rejected_projections: Option<[Projection; 3]>,
}

impl Partial {
    fn merge(mut self, other: Partial) -> Partial {
        self.samples += other.samples;
        self.rejected += other.rejected;
        self.timed_out |= other.timed_out;
        for a in 0..3 {
            self.bbox_min[a] = self.bbox_min[a].min(other.bbox_min[a]);
            self.bbox_max[a] = self.bbox_max[a].max(other.bbox_max[a]);
        }
        self.reach2_min = self.reach2_min.min(other.reach2_min);
        self.reach2_max = self.reach2_max.max(other.reach2_max);
        self.grid.merge(&other.grid);
        for (mine, theirs) in [
            (&mut self.projections, &other.projections),
            (&mut self.rejected_projections, &other.rejected_projections),
        ] {
            if let (Some(a), Some(b)) = (mine.as_mut(), theirs.as_ref()) {
                for k in 0..3 {
                    a[k].merge(&b[k]);
                }
            }
        }
        self
    }
}

/// The ChaCha8 key of a seed: four SplitMix64 outputs, little-endian.
fn chacha_key(seed: u64) -> [u8; 32] {
    let mut state = seed;
    let mut key = [0u8; 32];
    for word in key.chunks_exact_mut(8) {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        word.copy_from_slice(&(z ^ (z >> 31)).to_le_bytes());
    }
    key
}

/// The random stream of chunk `chunk`.
fn chunk_rng(key: &[u8; 32], chunk: u64) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::from_seed(*key);
    rng.set_stream(chunk);
    rng
}

/// A uniform number in `[0, 1)` with 53 random bits.
#[inline(always)]
fn unit(bits: u64) -> f64 {
    (bits >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// The joint vector of sample `index` (for tests and for reproducing one sample) \[rad\].
pub fn sample_joints(spec: &WorkspaceSpec, index: u64) -> JointVector {
    let mut rng = chunk_rng(&chacha_key(spec.seed), index / CHUNK_SAMPLES);
    for _ in 0..(index % CHUNK_SAMPLES) * N_JOINTS as u64 {
        rng.next_u64();
    }
    std::array::from_fn(|k| spec.lower[k] + (spec.upper[k] - spec.lower[k]) * unit(rng.next_u64()))
}

/// Samples the workspace described by `spec` on the current rayon pool.
pub fn sample_workspace(spec: &WorkspaceSpec) -> Result<Workspace, WorkspaceError> {
    sample_workspace_filtered(spec, None)
}

/// Samples the workspace, keeping only the samples `filter`'s predicates accept (all without
/// one); the rejected ones are counted in [`Workspace::rejected`].
pub fn sample_workspace_filtered(
    spec: &WorkspaceSpec,
    filter: Option<&SampleFilter<'_>>,
) -> Result<Workspace, WorkspaceError> {
    for k in 0..N_JOINTS {
        let (lo, hi) = (spec.lower[k], spec.upper[k]);
        if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
            return Err(WorkspaceError::Invalid("joint ranges must be finite with lower <= upper"));
        }
    }
    let p_shoulder = spec.chain.p_frame_joint0();
    // A little margin so rounding never puts a sample outside.
    let half_width = spec.chain.reach_bound() * (1.0 + 1e-9) + 1e-9;
    let empty_grid = VoxelGrid::covering(p_shoulder, half_width, spec.resolution)?;
    let key = chacha_key(spec.seed);
    let n_chunks = usize::try_from(spec.samples.div_ceil(CHUNK_SAMPLES))
        .map_err(|_| WorkspaceError::Invalid("too many samples"))?;
    // A few partial results per thread: each holds a whole grid, merged at the end.
    let min_len = (n_chunks / (4 * rayon::current_num_threads())).max(1);
    let new_projections = || {
        [
            Projection::new([0, 1], p_shoulder, half_width),
            Projection::new([1, 2], p_shoulder, half_width),
            Projection::new([0, 2], p_shoulder, half_width),
        ]
    };
    let new_partial = || Partial {
        samples: 0,
        rejected: 0,
        timed_out: false,
        bbox_min: [f64::INFINITY; 3],
        bbox_max: [f64::NEG_INFINITY; 3],
        reach2_min: f64::INFINITY,
        reach2_max: f64::NEG_INFINITY,
        grid: empty_grid.empty_like(),
        projections: spec.projections.then(new_projections),
        rejected_projections: (spec.projections && filter.is_some()).then(new_projections),
    };
    let total = (0..n_chunks)
        .into_par_iter()
        .with_min_len(min_len)
        .fold(new_partial, |mut acc, chunk: usize| {
            let chunk = chunk as u64;
            if spec.deadline.is_some_and(|d| Instant::now() >= d) {
                acc.timed_out = true;
                return acc;
            }
            let start = chunk * CHUNK_SAMPLES;
            let count = CHUNK_SAMPLES.min(spec.samples - start);
            let mut keep = filter.map(|f| f());
            run_chunk(spec, &key, chunk, count, p_shoulder, keep.as_deref_mut(), &mut acc);
            acc
        })
        .reduce(new_partial, Partial::merge);

    let occupied_voxels = total.grid.occupied_count();
    let singleton_voxels = total.grid.singleton_count();
    let volume = occupied_voxels as f64 * spec.resolution.powi(3);
    Ok(Workspace {
        samples_requested: spec.samples,
        samples: total.samples,
        rejected: total.rejected,
        timed_out: total.timed_out,
        bbox_min: total.bbox_min,
        bbox_max: total.bbox_max,
        reach_min: total.reach2_min.sqrt(),
        reach_max: total.reach2_max.sqrt(),
        p_frame_shoulder: [p_shoulder.x, p_shoulder.y, p_shoulder.z],
        grid: total.grid,
        occupied_voxels,
        singleton_voxels,
        volume,
        projections: total.projections,
        rejected_projections: total.rejected_projections,
    })
}

/// Samples handled together in the hot loop.
const BATCH: usize = 4;

/// The hot loop: `count` samples of chunk `chunk` into `acc`, [`BATCH`] at a time; with `keep`,
/// only the samples it accepts.
fn run_chunk(
    spec: &WorkspaceSpec,
    key: &[u8; 32],
    chunk: u64,
    count: u64,
    p_sh: Vec3,
    mut keep: Option<&mut (dyn FnMut(&JointVector) -> bool + '_)>,
    acc: &mut Partial,
) {
    let mut rng = chunk_rng(key, chunk);
    let lower = spec.lower;
    // A fixed joint has span 0, so its angle is exactly `lower`.
    let span: JointVector = std::array::from_fn(|k| spec.upper[k] - spec.lower[k]);
    let (mut bmin, mut bmax) = (acc.bbox_min, acc.bbox_max);
    let (mut r2min, mut r2max) = (acc.reach2_min, acc.reach2_max);
    let sh = [p_sh.x, p_sh.y, p_sh.z];
    let mut q = [[0.0; BATCH]; N_JOINTS];
    let (mut s, mut c) = ([[0.0; BATCH]; N_JOINTS], [[0.0; BATCH]; N_JOINTS]);
    let mut left = count as usize;
    while left > 0 {
        let n = left.min(BATCH);
        // Sample-major draws, as `sample_joints` replays them; every joint draws, fixed or not.
        for b in 0..n {
            for k in 0..N_JOINTS {
                q[k][b] = lower[k] + span[k] * unit(rng.next_u64());
            }
        }
        for b in 0..BATCH {
            let (sin, cos) = joint_sin_cos(&std::array::from_fn(|k| q[k][b]));
            for k in 0..N_JOINTS {
                (s[k][b], c[k][b]) = (sin[k], cos[k]);
            }
        }
        let p = spec.chain.positions_batch(&s, &c);
        for b in 0..n {
            let p = [p[0][b], p[1][b], p[2][b]];
            if let Some(keep) = keep.as_mut()
                && !keep(&std::array::from_fn(|k| q[k][b]))
            {
                acc.rejected += 1;
                if let Some(pr) = acc.rejected_projections.as_mut() {
                    for proj in pr.iter_mut() {
                        proj.add(p);
                    }
                }
                continue;
            }
            for a in 0..3 {
                bmin[a] = bmin[a].min(p[a]);
                bmax[a] = bmax[a].max(p[a]);
            }
            let d = [p[0] - sh[0], p[1] - sh[1], p[2] - sh[2]];
            let r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
            r2min = r2min.min(r2);
            r2max = r2max.max(r2);
            let inside = acc.grid.mark(p);
            debug_assert!(inside, "a sample left the reach bound");
            if let Some(pr) = acc.projections.as_mut() {
                for proj in pr.iter_mut() {
                    proj.add(p);
                }
            }
        }
        left -= n;
    }
    acc.samples += count;
    acc.bbox_min = bmin;
    acc.bbox_max = bmax;
    acc.reach2_min = r2min;
    acc.reach2_max = r2max;
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::fk::hand_pose;
    use crate::model::{Frame, KinematicModel, Robot};

    fn spec_for(robot: &Robot, samples: u64, frame: Frame) -> WorkspaceSpec {
        let arm = &robot.left;
        WorkspaceSpec {
            chain: PositionChain::new(arm.chain(KinematicModel::Urdf), None, &arm.x_base_frame(frame)),
            lower: std::array::from_fn(|k| arm.limits[k].lower),
            upper: std::array::from_fn(|k| arm.limits[k].upper),
            samples,
            seed: 7,
            resolution: 0.05,
            projections: false,
            deadline: None,
        }
    }

    #[test]
    fn position_chain_matches_hand_pose_in_every_frame_with_a_tool() {
        let robot = Robot::embedded();
        let tool = Se3::from_xyz_rpy([0.01, -0.02, 0.15], [0.3, 0.2, -0.1]);
        for arm in [&robot.left, &robot.right] {
            for model in [KinematicModel::Urdf, KinematicModel::Dh] {
                for frame in [Frame::Base, Frame::ArmMount, Frame::Shoulder] {
                    let x_base_frame = arm.x_base_frame(frame);
                    let chain = arm.chain(model);
                    let pc = PositionChain::new(chain, Some(&tool), &x_base_frame);
                    for i in 0..20 {
                        let q: JointVector = std::array::from_fn(|k| {
                            let l = arm.limits[k];
                            l.lower + (l.upper - l.lower) * (((i * 7 + k) as f64 * 0.754_877_666).fract())
                        });
                        let x_frame_tool = x_base_frame.inverse() * hand_pose(chain, &q) * tool;
                        let p = pc.position(&q);
                        for a in 0..3 {
                            assert!((p[a] - x_frame_tool.translation[a]).abs() < 1e-12);
                        }
                        let d = Vec3::from(p) - pc.p_frame_joint0();
                        assert!(d.norm() <= pc.reach_bound());
                    }
                }
            }
        }
    }

    #[test]
    fn shoulder_is_the_origin_of_the_shoulder_frame() {
        let robot = Robot::embedded();
        let arm = &robot.left;
        let pc =
            PositionChain::new(arm.chain(KinematicModel::Urdf), None, &arm.x_base_frame(Frame::Shoulder));
        assert!(pc.p_frame_joint0().norm() < 1e-12);
        let pc = PositionChain::new(arm.chain(KinematicModel::Urdf), None, &Se3::identity());
        assert!((pc.p_frame_joint0() - arm.x_base_shoulder().translation).norm() < 1e-12);
    }

    #[test]
    fn result_does_not_depend_on_the_number_of_threads() {
        let robot = Robot::embedded();
        let mut spec = spec_for(&robot, 2 * CHUNK_SAMPLES + 123, Frame::Base);
        spec.projections = true;
        let run = |threads| {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
            pool.install(|| sample_workspace(&spec).unwrap())
        };
        let one = run(1);
        assert_eq!(one.samples, spec.samples);
        assert_eq!(one, run(2));
        assert_eq!(one, run(3));
        let mut other_seed = spec;
        other_seed.seed = 8;
        assert_ne!(one.grid, sample_workspace(&other_seed).unwrap().grid);
    }

    #[test]
    fn samples_are_inside_the_ranges_and_reproducible_one_by_one() {
        let robot = Robot::embedded();
        let mut spec = spec_for(&robot, 2 * CHUNK_SAMPLES, Frame::Base);
        spec.lower[2] = 0.25;
        spec.upper[2] = 0.25; // e0 fixed
        spec.lower[3] = 0.5;
        spec.upper[3] = 1.0;
        for index in [0, 1, 5, CHUNK_SAMPLES - 1, CHUNK_SAMPLES, CHUNK_SAMPLES + 17] {
            let q = sample_joints(&spec, index);
            for k in 0..N_JOINTS {
                assert!(q[k] >= spec.lower[k] && q[k] <= spec.upper[k]);
            }
            assert_eq!(q[2], 0.25);
        }
        // Sample 0 alone gives the same summaries as a one-sample run.
        let q = sample_joints(&spec, 0);
        let mut one = spec;
        one.samples = 1;
        let ws = sample_workspace(&one).unwrap();
        let p = spec.chain.position(&q);
        let r = (Vec3::from(p) - spec.chain.p_frame_joint0()).norm();
        assert!((ws.reach_max - r).abs() < 1e-12 && (ws.reach_min - r).abs() < 1e-12);
        assert_eq!(ws.bbox_min, p);
        assert!(ws.grid.contains(p));
        assert_eq!(ws.occupied_voxels, 1);
        assert_eq!(ws.singleton_voxels, 1);
    }

    #[test]
    fn summaries_agree_with_brute_force_fk() {
        let robot = Robot::embedded();
        let spec = spec_for(&robot, 3000, Frame::ArmMount);
        let ws = sample_workspace(&spec).unwrap();
        let arm = &robot.left;
        let x_frame_base = arm.x_base_frame(Frame::ArmMount).inverse();
        let mut grid = ws.grid.empty_like();
        let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        let (mut rmin, mut rmax) = (f64::INFINITY, 0.0f64);
        let p_sh = x_frame_base.transform_point(&arm.x_base_shoulder().translation);
        for i in 0..spec.samples {
            let q = sample_joints(&spec, i);
            let p = x_frame_base.transform_point(&hand_pose(arm.chain(KinematicModel::Urdf), &q).translation);
            let pa = [p.x, p.y, p.z];
            grid.mark(pa);
            for a in 0..3 {
                lo[a] = lo[a].min(p[a]);
                hi[a] = hi[a].max(p[a]);
            }
            rmin = rmin.min((p - p_sh).norm());
            rmax = rmax.max((p - p_sh).norm());
        }
        for a in 0..3 {
            assert!((lo[a] - ws.bbox_min[a]).abs() < 1e-12 && (hi[a] - ws.bbox_max[a]).abs() < 1e-12);
        }
        assert!((rmin - ws.reach_min).abs() < 1e-12 && (rmax - ws.reach_max).abs() < 1e-12);
        // Voxel keys may differ only for points within rounding of a voxel face.
        let diff = grid.occupied_count().abs_diff(ws.occupied_voxels);
        assert!(diff <= 2, "{diff}");
        assert!((ws.volume - ws.occupied_voxels as f64 * 0.05f64.powi(3)).abs() < 1e-15);
        // A Baxter arm reaches about 1.1 m from its shoulder with the hand.
        assert!(ws.reach_max > 0.9 && ws.reach_max < 1.3, "{}", ws.reach_max);
    }

    #[test]
    fn a_filter_keeps_exactly_the_samples_it_accepts() {
        let robot = Robot::embedded();
        let mut spec = spec_for(&robot, CHUNK_SAMPLES + 777, Frame::Base);
        spec.projections = true;
        let plain = sample_workspace(&spec).unwrap();
        // Accepting everything changes nothing.
        let all = |q: &JointVector| q.len() == N_JOINTS;
        let make_all = || Box::new(all) as Box<dyn FnMut(&JointVector) -> bool>;
        let mut everything = sample_workspace_filtered(&spec, Some(&make_all)).unwrap();
        let none_rejected = everything.rejected_projections.take().expect("a filter projects the rejected");
        assert!(none_rejected.iter().all(|p| p.counts.iter().all(|&c| c == 0)));
        assert_eq!(everything, plain);
        assert_eq!(plain.rejected_projections, None);
        // Keep the samples with S0 below 0.3 rad: the kept ones are those of the plain run.
        let made = std::sync::atomic::AtomicUsize::new(0);
        let half = || {
            made.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            Box::new(|q: &JointVector| q[0] < 0.3) as Box<dyn FnMut(&JointVector) -> bool>
        };
        let run = |threads| {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
            pool.install(|| sample_workspace_filtered(&spec, Some(&half)).unwrap())
        };
        let ws = run(2);
        assert_eq!(ws, run(1), "the filtered result does not depend on the threads either");
        assert_eq!(made.load(std::sync::atomic::Ordering::Relaxed), 4, "one predicate per chunk");
        let mut grid = ws.grid.empty_like();
        let mut rejected = 0;
        let mut reach_max = 0.0f64;
        // The samples in order, each chunk's stream read once (sample_joints replays it).
        let key = chacha_key(spec.seed);
        let mut rng = chunk_rng(&key, 0);
        for i in 0..spec.samples {
            if i % CHUNK_SAMPLES == 0 {
                rng = chunk_rng(&key, i / CHUNK_SAMPLES);
            }
            let q: JointVector = std::array::from_fn(|k| {
                spec.lower[k] + (spec.upper[k] - spec.lower[k]) * unit(rng.next_u64())
            });
            if i % 5000 == 0 {
                assert_eq!(q, sample_joints(&spec, i));
            }
            if q[0] >= 0.3 {
                rejected += 1;
                continue;
            }
            let p = spec.chain.position(&q);
            grid.mark(p);
            reach_max = reach_max.max((Vec3::from(p) - spec.chain.p_frame_joint0()).norm());
        }
        assert!(rejected > 1000 && rejected < spec.samples - 1000, "{rejected}");
        assert_eq!(ws.samples, spec.samples);
        assert_eq!(ws.rejected, rejected);
        assert_eq!(ws.grid, grid);
        assert!((ws.reach_max - reach_max).abs() < 1e-12);
        assert!(ws.occupied_voxels < plain.occupied_voxels);
        let kept: u64 = ws.projections.as_ref().unwrap()[0].counts.iter().map(|&c| c as u64).sum();
        assert_eq!(kept, spec.samples - rejected, "the pictures are drawn from the kept samples");
        // Kept and rejected projections add up, bin by bin, to the unfiltered run's.
        let (kept, gone) = (ws.projections.as_ref().unwrap(), ws.rejected_projections.as_ref().unwrap());
        for (k, all) in plain.projections.as_ref().unwrap().iter().enumerate() {
            let sum: Vec<u32> = kept[k].counts.iter().zip(&gone[k].counts).map(|(a, b)| a + b).collect();
            assert_eq!(sum, all.counts, "projection {k}");
        }
        assert_eq!(plain.rejected, 0);
    }

    #[test]
    fn deadline_in_the_past_stops_before_sampling() {
        let robot = Robot::embedded();
        let mut spec = spec_for(&robot, 10 * CHUNK_SAMPLES, Frame::Base);
        spec.deadline = Some(Instant::now());
        let ws = sample_workspace(&spec).unwrap();
        assert!(ws.timed_out);
        assert_eq!(ws.samples, 0);
        assert_eq!(ws.occupied_voxels, 0);
        assert!(ws.reach_max.is_nan() && ws.reach_min.is_infinite());
    }

    #[test]
    fn too_fine_a_grid_is_an_error() {
        let robot = Robot::embedded();
        let mut spec = spec_for(&robot, 10, Frame::Base);
        spec.resolution = 0.001;
        assert!(matches!(sample_workspace(&spec), Err(WorkspaceError::GridTooLarge { .. })));
        spec.resolution = f64::NAN;
        assert!(matches!(sample_workspace(&spec), Err(WorkspaceError::Invalid(_))));
    }

    #[test]
    fn points_slices_and_queries_read_the_grid() {
        let mut grid = VoxelGrid::covering(Vec3::zeros(), 0.5, 0.1).unwrap();
        assert_eq!(grid.dims, [11, 11, 11]);
        assert!(grid.origin.iter().all(|o| (o + 0.5).abs() < 1e-12));
        let pts = [[0.05, 0.05, 0.05], [0.25, -0.05, 0.05], [0.05, 0.05, 0.35], [-0.45, 0.45, 0.05]];
        for p in pts {
            assert!(grid.mark(p));
        }
        assert!(grid.mark([0.06, 0.04, 0.01])); // same voxel as the first
        assert_eq!(grid.occupied_count(), 4);
        assert_eq!(grid.singleton_count(), 3);
        assert!(grid.contains([0.01, 0.09, 0.0]));
        assert!(!grid.contains([0.11, 0.0, 0.0]));
        assert!(!grid.contains([9.0, 0.0, 0.0]));
        assert!(!grid.contains([f64::NAN, 0.0, 0.0]));
        let all = grid.sample_centres(100);
        assert_eq!(all.len(), 4);
        let two = grid.sample_centres(2);
        assert_eq!(two.len(), 2);
        assert_eq!(two[0], all[0]);
        assert_eq!(two[1], all[2]);
        for c in &all {
            assert!(grid.contains(*c));
        }
        let s = grid.slice(2, 0.02).unwrap();
        assert_eq!(s.axes, [0, 1]);
        assert_eq!(s.cells.iter().filter(|&&c| c).count(), 3);
        assert!((s.layer_min - 0.0).abs() < 1e-12);
        let iu = ((0.25 - s.origin[0]) / s.resolution).floor() as usize;
        let iv = ((-0.05 - s.origin[1]) / s.resolution).floor() as usize;
        assert!(s.cells[iv * s.dims[0] + iu]);
        assert!(grid.slice(2, 5.0).is_none());
        assert!(grid.slice(3, 0.0).is_none());
    }
}
