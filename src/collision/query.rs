//! Collision queries on one configuration of the robot and its world.
//!
//! A [`Scene`] is the [`CollisionModel`] with one request's obstacles, attached objects,
//! padding and extra allowed pairs. [`Scene::update`] places every moving shape for a
//! [`RobotState`] into a [`Scratch`]; the queries then read the scratch:
//!
//! - [`Scene::in_collision`]: stops at the first pair closer than the padding (plus an optional
//!   clearance);
//! - [`Scene::colliding`]: every pair in contact, with its penetration depth if asked;
//! - [`Scene::distances`]: the minimum signed distance with its pair and witness points, every
//!   pair under a threshold, and the pairs in contact (depths from the same computation).
//!
//! Padding grows every robot shape (links and attached objects, not obstacles) by `padding`
//! (a Minkowski sum): two robot shapes are in contact when closer than `2·padding`, a robot shape
//! and an obstacle when closer than `padding`. Distances are those of the padded shapes
//! (negative: a penetration depth); witness points lie on the unpadded shapes. Everything is in
//! the base frame, in metres.
//!
//! Once a [`Scratch`] has been used with a scene, no query allocates (the output vectors are
//! cleared and refilled; they keep their capacity).

use super::bvh::box_distance_sq;
use super::narrow::{NarrowScratch, SolidMesh, Witness};
use super::shape::{Placed, Shape, ShapeInFrame};
use super::{Body, CollisionModel};
use crate::kinematics::fk::joint_frames;
use crate::math::{Se3, Vec3};
use crate::model::{Chain, JointVector, Side};

/// The joint positions that place the robot's shapes \[rad\].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RobotState {
    /// Left arm, s0 … w2.
    pub left: JointVector,
    /// Right arm, s0 … w2.
    pub right: JointVector,
    /// The head's pan angle.
    pub head_pan: f64,
}

impl Default for RobotState {
    /// Both arms untucked, the head at 0.
    fn default() -> Self {
        Self { left: super::UNTUCKED_LEFT, right: super::UNTUCKED_RIGHT, head_pan: 0.0 }
    }
}

impl RobotState {
    /// One arm's joints.
    pub fn arm(&self, side: Side) -> &JointVector {
        match side {
            Side::Left => &self.left,
            Side::Right => &self.right,
        }
    }

    /// One arm's joints, mutably.
    pub fn arm_mut(&mut self, side: Side) -> &mut JointVector {
        match side {
            Side::Left => &mut self.left,
            Side::Right => &mut self.right,
        }
    }
}

/// The solid part of an obstacle.
#[derive(Clone, Debug)]
pub enum ObstacleShape {
    /// A convex shape (box, sphere, cylinder, capsule) at the obstacle's pose.
    Solid(Shape),
    /// The half-space `normal · p ≤ offset` (base frame; `normal` of unit length).
    Plane {
        /// Outward unit normal.
        normal: Vec3,
        /// Offset along the normal \[m\].
        offset: f64,
    },
}

/// An obstacle fixed in the base frame.
#[derive(Clone, Debug)]
pub struct Obstacle {
    /// Its name in answers.
    pub name: String,
    /// What is solid.
    pub shape: ObstacleShape,
    /// The shape frame in the base frame (ignored for a plane).
    pub x_base_obstacle: Se3,
}

/// An object held in a hand: it moves with the hand.
#[derive(Clone, Debug)]
pub struct Attached {
    /// Its name in answers.
    pub name: String,
    /// The hand holding it.
    pub side: Side,
    /// The shape.
    pub shape: Shape,
    /// The shape frame in the hand frame.
    pub x_hand_object: Se3,
}

/// One party of a pair.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Party {
    /// A robot link (index into [`CollisionModel::links`]).
    Link(u16),
    /// An obstacle (index into the scene's obstacles).
    Obstacle(u16),
    /// An attached object (index into the scene's attached objects).
    Attached(u16),
}

/// A pair in contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairHit {
    /// First party.
    pub a: Party,
    /// Second party.
    pub b: Party,
    /// Penetration depth of the padded shapes \[m\] (> 0), when computed.
    pub depth: Option<f64>,
}

/// A pair and its signed distance (padded shapes) \[m\].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairDistance {
    /// First party.
    pub a: Party,
    /// Second party.
    pub b: Party,
    /// Signed distance \[m\].
    pub distance: f64,
}

/// The closest pair of a configuration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Closest {
    /// First party.
    pub a: Party,
    /// Second party.
    pub b: Party,
    /// Signed distance of the padded shapes \[m\].
    pub distance: f64,
    /// The point of `a` nearest `b` (base frame) \[m\].
    pub point_a: [f64; 3],
    /// The point of `b` nearest `a` (base frame) \[m\].
    pub point_b: [f64; 3],
}

/// The answer of [`Scene::distances`].
#[derive(Clone, Debug, Default)]
pub struct DistanceReport {
    /// The closest pair (`None` only when nothing is checked).
    pub closest: Option<Closest>,
    /// Every pair closer than the threshold, in checking order.
    pub near: Vec<PairDistance>,
    /// Every pair in contact (distance < 0), with its depth.
    pub colliding: Vec<PairHit>,
}

impl DistanceReport {
    /// The minimum distance \[m\] (`+∞` when nothing is checked).
    pub fn min_distance(&self) -> f64 {
        self.closest.map_or(f64::INFINITY, |c| c.distance)
    }
}

/// Why a scene cannot be built.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum SceneError {
    /// An allowed pair names something that is neither a link with collision geometry, an
    /// obstacle nor an attached object.
    #[error("'{name}' is neither a link with collision geometry nor an obstacle or attached object")]
    UnknownName {
        /// Index of the pair.
        pair: usize,
        /// 0 or 1: which of the two names.
        which: usize,
        /// The name.
        name: String,
    },
}

/// One obstacle, placed once.
#[derive(Clone, Debug)]
enum PlacedObstacle {
    Solid(Box<(ShapeInFrame, Placed)>),
    Plane { normal: [f64; 3], offset: f64 },
}

/// The model with one request's world.
#[derive(Clone, Debug)]
pub struct Scene<'m> {
    /// The robot's collision model.
    pub model: &'m CollisionModel,
    /// Growth of every robot shape \[m\] (≥ 0).
    pub padding: f64,
    /// The obstacles.
    pub obstacles: Vec<Obstacle>,
    /// The attached objects.
    pub attached: Vec<Attached>,
    placed_obstacles: Vec<PlacedObstacle>,
    attached_shapes: Vec<ShapeInFrame>,
    /// Per model pair: checked in this scene.
    pair_on: Vec<bool>,
    /// The checked pairs (indices into the model's pairs) in checking order: pairs with a solid
    /// mesh last (their exact test is the costly one, and by then a distance query's best
    /// distance, its reach, is small).
    pair_order: Vec<u32>,
    /// The same pairs in the model's hit order (a yes/no query's order).
    pair_order_hits: Vec<u32>,
    /// `pair_order` cut into blocks of the same two link groups ([`link_groups`]):
    /// `(group a, group b, end)`, each block ending at `end` in `pair_order`.
    pair_blocks: Vec<(u8, u8, u32)>,
    /// How many pairs of `pair_order_hits` a yes/no query checks first, one by one ...
    hit_prefix: usize,
    /// ... and, per model pair, whether it is one of them.
    in_hit_prefix: Vec<bool>,
    /// Extra allowed pairs involving obstacles or attached objects.
    allowed_extra: Vec<(Party, Party)>,
    left: Chain,
    right: Chain,
}

/// Per-configuration buffers: the placed shapes, their boxes, the narrow phase's buffers.
#[derive(Debug, Default)]
pub struct Scratch {
    placed: Vec<Placed>,
    link_min: Vec<[f64; 3]>,
    link_max: Vec<[f64; 3]>,
    /// Per link: its shapes are placed for the current configuration (an arm's links are placed
    /// only when a pair needs them).
    link_placed: Vec<bool>,
    /// Per link: a ball holding its shapes, centre in its body frame and radius \[m\] ...
    sphere_local: Vec<([f64; 3], f64)>,
    /// ... and its centre in the base frame for the current configuration \[m\].
    sphere_center: Vec<[f64; 3]>,
    /// Per link: its group ([`link_groups`]).
    group_of: Vec<u8>,
    /// Per group: a ball holding its links' balls, centre in their body frame and radius \[m\] ...
    group_local: Vec<([f64; 3], f64)>,
    /// ... and its centre in the base frame for the current configuration \[m\].
    group_center: Vec<[f64; 3]>,
    /// Per arm and joint: the group of the links that joint moves (`u8::MAX`: none).
    arm_groups: [[u8; crate::model::N_JOINTS]; 2],
    /// Each arm's joint frames for the current configuration (the bodies of its links).
    arm_frames: [[Se3; crate::model::N_JOINTS]; 2],
    attached: Vec<Placed>,
    narrow: NarrowScratch,
    ready: bool,
}

impl Scratch {
    /// Buffers for `model` (static shapes placed once).
    pub fn new(model: &CollisionModel) -> Scratch {
        let mut s = Scratch::default();
        s.prepare(model);
        s
    }

    fn prepare(&mut self, model: &CollisionModel) {
        if self.ready && self.placed.len() == model.shapes.len() {
            return;
        }
        self.placed = model.shapes.iter().map(|sh| Placed::at(&sh.x_frame_shape, sh)).collect();
        self.link_min = vec![[0.0; 3]; model.links.len()];
        self.link_max = vec![[0.0; 3]; model.links.len()];
        self.link_placed = vec![true; model.links.len()];
        self.sphere_local = Vec::with_capacity(model.links.len());
        for (l, link) in model.links.iter().enumerate() {
            // The placements at the body frame's identity: the link's box in its body frame.
            self.refresh_link_box(l, link.shapes.clone());
            let (lo, hi) = (self.link_min[l], self.link_max[l]);
            let c: [f64; 3] = std::array::from_fn(|i| 0.5 * (lo[i] + hi[i]));
            let r = self.placed[link.shapes.clone()]
                .iter()
                .flat_map(|p| [(p.outer_a, p.outer_r), (p.outer_b, p.outer_r)])
                .map(|(e, r)| {
                    ((e[0] - c[0]).powi(2) + (e[1] - c[1]).powi(2) + (e[2] - c[2]).powi(2)).sqrt() + r
                })
                .fold(0.0, f64::max);
            self.sphere_local.push((c, r));
        }
        self.sphere_center = self.sphere_local.iter().map(|s| s.0).collect();
        let (group_of, n_groups) = link_groups(model);
        self.group_local = (0..n_groups)
            .map(|g| {
                let members: Vec<usize> =
                    (0..model.links.len()).filter(|&l| group_of[l] as usize == g).collect();
                let mut lo = [f64::INFINITY; 3];
                let mut hi = [f64::NEG_INFINITY; 3];
                for &l in &members {
                    let (c, r) = self.sphere_local[l];
                    for i in 0..3 {
                        lo[i] = lo[i].min(c[i] - r);
                        hi[i] = hi[i].max(c[i] + r);
                    }
                }
                let c: [f64; 3] = std::array::from_fn(|i| 0.5 * (lo[i] + hi[i]));
                let r = members
                    .iter()
                    .map(|&l| {
                        let (e, r) = self.sphere_local[l];
                        ((e[0] - c[0]).powi(2) + (e[1] - c[1]).powi(2) + (e[2] - c[2]).powi(2)).sqrt() + r
                    })
                    .fold(0.0, f64::max);
                (c, r)
            })
            .collect();
        self.group_center = self.group_local.iter().map(|g| g.0).collect();
        self.arm_groups = [[u8::MAX; crate::model::N_JOINTS]; 2];
        for (l, link) in model.links.iter().enumerate() {
            if let Body::Arm(side, k) = link.body {
                self.arm_groups[side as usize][k] = group_of[l];
            }
        }
        self.group_of = group_of;
        self.arm_frames = [[Se3::identity(); crate::model::N_JOINTS]; 2];
        self.ready = true;
    }

    /// Places link `l`'s shapes if they are not placed for the current configuration.
    #[inline]
    fn ensure_link(&mut self, m: &CollisionModel, l: usize) {
        if self.link_placed[l] {
            return;
        }
        let link = &m.links[l];
        if let Body::Arm(side, k) = link.body {
            let x = self.arm_frames[side as usize][k];
            for i in link.shapes.clone() {
                self.placed[i] = Placed::place(&x, &m.shapes[i]);
            }
        }
        self.refresh_link_box(l, link.shapes.clone());
        self.link_placed[l] = true;
    }

    #[inline]
    fn refresh_link_box(&mut self, l: usize, shapes: std::ops::Range<usize>) {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for p in &self.placed[shapes] {
            for i in 0..3 {
                lo[i] = lo[i].min(p.aabb_min[i]);
                hi[i] = hi[i].max(p.aabb_max[i]);
            }
        }
        self.link_min[l] = lo;
        self.link_max[l] = hi;
    }

    /// GJK calls made so far with this scratch.
    pub fn gjk_calls(&self) -> u64 {
        self.narrow.gjk_calls
    }
}

/// What the traversal hands a visitor: two shapes (or a shape and a plane, already solved).
enum What<'a> {
    Shapes(&'a ShapeInFrame, &'a Placed, &'a ShapeInFrame, &'a Placed),
    Plane(Witness),
    /// A shape and a solid mesh; `mesh_first`: the mesh is party `a`.
    Mesh(&'a ShapeInFrame, &'a Placed, &'a SolidMesh, bool),
}

struct Ctx<'a> {
    a: Party,
    b: Party,
    /// Sum of the two paddings \[m\].
    margin: f64,
    what: What<'a>,
}

trait Visitor {
    /// How far apart (raw distance) two shapes with this margin may be and still matter.
    fn reach(&self, margin: f64) -> f64;
    /// Returns `true` to stop the traversal.
    fn visit(&mut self, n: &mut NarrowScratch, c: &Ctx) -> bool;
    /// A yes/no query: the pairs most often in contact first
    /// ([`CollisionModel::pair_hit_order`]), so that it stops early.
    const FIRST_CONTACT: bool = false;
}

/// How many of the pairs most often in contact a yes/no query checks one by one before the
/// others (block by block).
const HIT_PREFIX: usize = 24;

/// The link groups of the broad phase: the links an arm's joint moves (their shapes fixed to one
/// another) form one group, every other link (static, head) a group of its own. Returns each
/// link's group and the number of groups.
fn link_groups(m: &CollisionModel) -> (Vec<u8>, usize) {
    let mut arm_group = [[u8::MAX; crate::model::N_JOINTS]; 2];
    let mut next = 0u8;
    let group = m
        .links
        .iter()
        .map(|link| {
            let fresh = |next: &mut u8| {
                *next += 1;
                *next - 1
            };
            match link.body {
                Body::Arm(side, k) => {
                    let g = &mut arm_group[side as usize][k];
                    if *g == u8::MAX {
                        *g = fresh(&mut next);
                    }
                    *g
                }
                _ => fresh(&mut next),
            }
        })
        .collect();
    (group, next as usize)
}

/// A point given in frame `x`'s coordinates, in the base frame \[m\].
#[inline(always)]
fn point_in_base(x: &Se3, c: &[f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| {
        x.rotation[(i, 0)] * c[0] + x.rotation[(i, 1)] * c[1] + x.rotation[(i, 2)] * c[2] + x.translation[i]
    })
}

/// Whether two balls (centres, radii \[m\]) are farther apart than `reach`.
#[inline(always)]
fn balls_apart(ca: &[f64; 3], ra: f64, cb: &[f64; 3], rb: f64, reach: f64) -> bool {
    let within = ra + rb + reach;
    (ca[0] - cb[0]).powi(2) + (ca[1] - cb[1]).powi(2) + (ca[2] - cb[2]).powi(2) > within * within
}

#[inline(always)]
fn boxes_within(amin: &[f64; 3], amax: &[f64; 3], bmin: &[f64; 3], bmax: &[f64; 3], reach: f64) -> bool {
    let d2 = box_distance_sq(amin, amax, bmin, bmax);
    if reach <= 0.0 { d2 == 0.0 } else { d2 <= reach * reach }
}

/// The signed distance of a placed shape to the half-space `n·p ≤ offset`: the shape's deepest
/// point along `-n`, exact for every convex shape.
#[inline]
fn plane_witness(shape: &Shape, p: &Placed, normal: &[f64; 3], offset: f64) -> Witness {
    let local = p.dir_to_local(&normal.map(|v| -v));
    let s = p.to_base(&shape.support(local));
    let d = normal[0] * s[0] + normal[1] * s[1] + normal[2] * s[2] - offset;
    Witness { distance: d, point_a: s, point_b: std::array::from_fn(|i| s[i] - d * normal[i]) }
}

impl<'m> Scene<'m> {
    /// A scene with no obstacles, nothing attached, no padding and the model's pairs.
    pub fn new(model: &'m CollisionModel) -> Scene<'m> {
        let robot = &model.chains;
        let mut scene = Scene {
            model,
            padding: 0.0,
            obstacles: Vec::new(),
            attached: Vec::new(),
            placed_obstacles: Vec::new(),
            attached_shapes: Vec::new(),
            pair_on: vec![true; model.pairs.len()],
            pair_order: Vec::new(),
            pair_order_hits: Vec::new(),
            pair_blocks: Vec::new(),
            hit_prefix: 0,
            in_hit_prefix: Vec::new(),
            allowed_extra: Vec::new(),
            left: robot[0],
            right: robot[1],
        };
        scene.order_pairs();
        scene
    }

    /// A scene with a world. `allowed` names pairs (links, obstacles or attached objects) that
    /// are not checked in this scene. Shapes are expected to be valid (positive sizes, finite
    /// poses, a unit plane normal): the API layer checks them and names the field at fault.
    pub fn with_world(
        model: &'m CollisionModel,
        padding: f64,
        obstacles: Vec<Obstacle>,
        attached: Vec<Attached>,
        allowed: &[(String, String)],
    ) -> Result<Scene<'m>, SceneError> {
        let mut s = Scene::new(model);
        s.padding = padding.max(0.0);
        s.placed_obstacles = obstacles
            .iter()
            .map(|o| match &o.shape {
                ObstacleShape::Solid(shape) => {
                    let sh = ShapeInFrame::new(shape.clone(), Se3::identity());
                    let p = Placed::at(&o.x_base_obstacle, &sh);
                    PlacedObstacle::Solid(Box::new((sh, p)))
                }
                ObstacleShape::Plane { normal, offset } => {
                    let n = normal.normalize();
                    PlacedObstacle::Plane { normal: [n.x, n.y, n.z], offset: *offset }
                }
            })
            .collect();
        s.attached_shapes =
            attached.iter().map(|a| ShapeInFrame::new(a.shape.clone(), a.x_hand_object)).collect();
        s.obstacles = obstacles;
        s.attached = attached;
        for (i, (a, b)) in allowed.iter().enumerate() {
            let pa = s.party(a).ok_or(SceneError::UnknownName { pair: i, which: 0, name: a.clone() })?;
            let pb = s.party(b).ok_or(SceneError::UnknownName { pair: i, which: 1, name: b.clone() })?;
            match (pa, pb) {
                (Party::Link(x), Party::Link(y)) => {
                    if let Some(k) = model.pair_index(x as usize, y as usize) {
                        s.pair_on[k] = false;
                        s.order_pairs();
                    }
                }
                _ => {
                    s.allowed_extra.push((pa, pb));
                    s.allowed_extra.push((pb, pa));
                }
            }
        }
        Ok(s)
    }

    fn order_pairs(&mut self) {
        let m = self.model;
        let with_mesh = |&(a, b): &(u16, u16)| {
            m.solid_meshes[a as usize].is_some() || m.solid_meshes[b as usize].is_some()
        };
        let on = |k: &usize| self.pair_on[*k];
        // Pairs with a mesh last; within each part, the pairs of the same two groups together.
        let (group, _) = link_groups(m);
        let key = |k: usize| {
            let (a, b) = m.pairs[k];
            let (ga, gb) = (group[a as usize], group[b as usize]);
            (with_mesh(&m.pairs[k]), ga.min(gb), ga.max(gb))
        };
        let mut order: Vec<usize> = (0..m.pairs.len()).filter(on).collect();
        order.sort_by_key(|&k| (key(k), k));
        self.pair_blocks.clear();
        for (i, &k) in order.iter().enumerate() {
            let (_, ga, gb) = key(k);
            match self.pair_blocks.last_mut() {
                Some(last) if (last.0, last.1) == (ga, gb) => last.2 = i as u32 + 1,
                _ => self.pair_blocks.push((ga, gb, i as u32 + 1)),
            }
        }
        self.pair_order = order.into_iter().map(|k| k as u32).collect();
        self.pair_order_hits =
            m.pair_hit_order.iter().copied().filter(|&k| self.pair_on[k as usize]).collect();
        if self.pair_order_hits.len() != self.pair_order.len() {
            // A model built before its order was known (the order's own draws).
            self.pair_order_hits = self.pair_order.clone();
        }
        self.hit_prefix = HIT_PREFIX.min(self.pair_order_hits.len());
        self.in_hit_prefix = vec![false; m.pairs.len()];
        for &k in &self.pair_order_hits[..self.hit_prefix] {
            self.in_hit_prefix[k as usize] = true;
        }
    }

    /// The party a name refers to: an obstacle, an attached object, then a link.
    pub fn party(&self, name: &str) -> Option<Party> {
        if let Some(i) = self.obstacles.iter().position(|o| o.name == name) {
            return Some(Party::Obstacle(i as u16));
        }
        if let Some(i) = self.attached.iter().position(|o| o.name == name) {
            return Some(Party::Attached(i as u16));
        }
        self.model.link_index(name).map(|i| Party::Link(i as u16))
    }

    /// The name of a party.
    pub fn name(&self, p: Party) -> &str {
        match p {
            Party::Link(i) => &self.model.links[i as usize].name,
            Party::Obstacle(i) => &self.obstacles[i as usize].name,
            Party::Attached(i) => &self.attached[i as usize].name,
        }
    }

    /// Number of pairs checked in this scene (link pairs, obstacle and attached-object pairs).
    pub fn checked_pairs(&self) -> usize {
        let m = self.model;
        let moving = (0..m.links.len()).filter(|&l| m.is_moving(l)).count();
        let links = self.pair_on.iter().filter(|&&on| on).count();
        let att_links: usize = self
            .attached
            .iter()
            .map(|a| m.links.iter().filter(|l| l.gripper_of != Some(a.side)).count())
            .sum();
        let att_att = (0..self.attached.len())
            .flat_map(|i| (i + 1..self.attached.len()).map(move |j| (i, j)))
            .filter(|&(i, j)| self.attached[i].side != self.attached[j].side)
            .count();
        links + self.obstacles.len() * (moving + self.attached.len()) + att_links + att_att
            - self.allowed_extra.len() / 2
    }

    /// Places every moving shape for `state`.
    pub fn update(&self, s: &mut Scratch, state: &RobotState) {
        s.prepare(self.model);
        self.update_arm(s, Side::Left, &state.left);
        self.update_arm(s, Side::Right, &state.right);
        self.update_head(s, state.head_pan);
    }

    /// Places the head's shapes for `head_pan` \[rad\].
    pub fn update_head(&self, s: &mut Scratch, head_pan: f64) {
        s.prepare(self.model);
        let m = self.model;
        let x_base_head = m.x_base_head_joint * super::rot_axis(&m.head_axis, head_pan);
        for (l, link) in m.links.iter().enumerate() {
            if link.body == Body::Head {
                for i in link.shapes.clone() {
                    s.placed[i] = Placed::place(&x_base_head, &m.shapes[i]);
                }
                s.refresh_link_box(l, link.shapes.clone());
                s.sphere_center[l] = point_in_base(&x_base_head, &s.sphere_local[l].0);
                // A head link is a group of its own: the group's ball is the link's.
                s.group_center[s.group_of[l] as usize] = s.sphere_center[l];
            }
        }
    }

    /// Places one arm's shapes (and the objects it holds) for joints `q` \[rad\].
    pub fn update_arm(&self, s: &mut Scratch, side: Side, q: &JointVector) {
        s.prepare(self.model);
        let m = self.model;
        let chain = match side {
            Side::Left => &self.left,
            Side::Right => &self.right,
        };
        let frames = joint_frames(chain, q);
        s.arm_frames[side as usize] = frames.x_base_joint;
        for (k, x) in frames.x_base_joint.iter().enumerate() {
            let g = s.arm_groups[side as usize][k];
            if g != u8::MAX {
                s.group_center[g as usize] = point_in_base(x, &s.group_local[g as usize].0);
            }
        }
        for &l in &m.arm_links[side as usize] {
            let l = l as usize;
            let Body::Arm(_, k) = m.links[l].body else { continue };
            s.sphere_center[l] = point_in_base(&frames.x_base_joint[k], &s.sphere_local[l].0);
            s.link_placed[l] = false;
        }
        if s.attached.len() != self.attached.len() {
            s.attached.resize(self.attached.len(), Placed::default());
        }
        for (i, a) in self.attached.iter().enumerate() {
            if a.side == side {
                s.attached[i] = Placed::place(&frames.x_base_hand, &self.attached_shapes[i]);
            }
        }
    }

    #[inline]
    fn extra_allowed(&self, a: Party, b: Party) -> bool {
        !self.allowed_extra.is_empty() && self.allowed_extra.contains(&(a, b))
    }

    /// Visits shape `(sa, pa)` of party `a` against every shape of link `lb` within reach.
    #[inline]
    fn shape_vs_link<V: Visitor>(
        &self,
        placed: &[Placed],
        n: &mut NarrowScratch,
        v: &mut V,
        (a, sa, pa): (Party, &ShapeInFrame, &Placed),
        lb: usize,
        margin: f64,
        flip: bool,
    ) -> bool {
        let m = self.model;
        let pb_party = Party::Link(lb as u16);
        let visit = |n: &mut NarrowScratch, v: &mut V, j: usize| {
            let (sb, pb) = (&m.shapes[j], &placed[j]);
            let c = if flip {
                Ctx { a: pb_party, b: a, margin, what: What::Shapes(sb, pb, sa, pa) }
            } else {
                Ctx { a, b: pb_party, margin, what: What::Shapes(sa, pa, sb, pb) }
            };
            v.visit(n, &c)
        };
        if let (Some(tree), Some(mesh)) = (&m.trees[lb], &m.solid_meshes[lb]) {
            // The pieces cover the mesh: one within reach means the mesh may be. With a distance
            // grid, the mesh query's own bounds are cheaper than this.
            let near = mesh.grid.is_some()
                || tree.query(&pa.aabb_min, &pa.aabb_max, v.reach(margin), |j| {
                    let j = j as usize;
                    let pb = &placed[j];
                    boxes_within(&pa.aabb_min, &pa.aabb_max, &pb.aabb_min, &pb.aabb_max, v.reach(margin))
                        && n.within(sa, pa, &m.shapes[j], pb, v.reach(margin))
                });
            if !near {
                return false;
            }
            let c = if flip {
                Ctx { a: pb_party, b: a, margin, what: What::Mesh(sa, pa, mesh, true) }
            } else {
                Ctx { a, b: pb_party, margin, what: What::Mesh(sa, pa, mesh, false) }
            };
            return v.visit(n, &c);
        }
        if let Some(tree) = &m.trees[lb] {
            let reach = v.reach(margin);
            // The tree asks for the reach once per query; the visitor may tighten it as it goes.
            return tree.query(&pa.aabb_min, &pa.aabb_max, reach, |j| {
                let j = j as usize;
                let pb = &placed[j];
                if !boxes_within(&pa.aabb_min, &pa.aabb_max, &pb.aabb_min, &pb.aabb_max, v.reach(margin)) {
                    return false;
                }
                visit(n, v, j)
            });
        }
        for j in m.links[lb].shapes.clone() {
            let pb = &placed[j];
            if !boxes_within(&pa.aabb_min, &pa.aabb_max, &pb.aabb_min, &pb.aabb_max, v.reach(margin)) {
                continue;
            }
            if visit(n, v, j) {
                return true;
            }
        }
        false
    }

    /// Link pair `k` of the model (indices into [`CollisionModel::pairs`]), its links' balls
    /// first: no shape needs placing for a pair far apart. Returns `true` when the visitor
    /// stopped.
    #[inline(always)]
    fn link_pair<V: Visitor>(&self, s: &mut Scratch, v: &mut V, k: u32, margin: f64) -> bool {
        let m = self.model;
        let (a, b) = m.pairs[k as usize];
        let (a, b) = (a as usize, b as usize);
        let (ca, cb) = (&s.sphere_center[a], &s.sphere_center[b]);
        if balls_apart(ca, s.sphere_local[a].1, cb, s.sphere_local[b].1, v.reach(margin)) {
            return false;
        }
        s.ensure_link(m, a);
        s.ensure_link(m, b);
        let Scratch { placed, link_min, link_max, narrow: n, .. } = &mut *s;
        let placed = &placed[..];
        if !boxes_within(&link_min[a], &link_max[a], &link_min[b], &link_max[b], v.reach(margin)) {
            return false;
        }
        // Iterate over the side without a tree.
        let (outer, inner, flip) = if m.trees[a].is_some() { (b, a, true) } else { (a, b, false) };
        for i in m.links[outer].shapes.clone() {
            let pa = &placed[i];
            if !boxes_within(&pa.aabb_min, &pa.aabb_max, &link_min[inner], &link_max[inner], v.reach(margin))
            {
                continue;
            }
            let party = Party::Link(outer as u16);
            if self.shape_vs_link(placed, n, v, (party, &m.shapes[i], pa), inner, margin, flip) {
                return true;
            }
        }
        false
    }

    /// The traversal shared by every query. Returns `true` when the visitor stopped it.
    fn walk<V: Visitor>(&self, s: &mut Scratch, v: &mut V) -> bool {
        let m = self.model;
        let pad = self.padding;
        // 1. The model's link pairs.
        let margin = 2.0 * pad;
        // A yes/no query takes the pairs most often in contact first, one by one, then the
        // others block by block (the most common answer, no contact, must visit them all).
        let first = if V::FIRST_CONTACT { &self.pair_order_hits[..self.hit_prefix] } else { &[] };
        for &k in first {
            if self.link_pair(s, v, k, margin) {
                return true;
            }
        }
        // Block by block: the pairs of two link groups are skipped together when the groups'
        // balls are out of reach (two arms' wrist groups: 49 link pairs, one test).
        let mut start = 0;
        for &(ga, gb, end) in &self.pair_blocks {
            let (ga, gb) = (ga as usize, gb as usize);
            let block = start as usize..end as usize;
            start = end;
            let (ca, cb) = (&s.group_center[ga], &s.group_center[gb]);
            if balls_apart(ca, s.group_local[ga].1, cb, s.group_local[gb].1, v.reach(margin)) {
                continue;
            }
            for &k in &self.pair_order[block] {
                if V::FIRST_CONTACT && self.in_hit_prefix[k as usize] {
                    continue;
                }
                if self.link_pair(s, v, k, margin) {
                    return true;
                }
            }
        }
        // 2. Obstacles against the moving links and the attached objects.
        if !self.placed_obstacles.is_empty() || !self.attached_shapes.is_empty() {
            for l in 0..m.links.len() {
                s.ensure_link(m, l);
            }
        }
        let Scratch { placed, link_min, link_max, attached: att_placed, narrow: n, .. } = s;
        let placed = &placed[..];
        for (o, ob) in self.placed_obstacles.iter().enumerate() {
            let po = Party::Obstacle(o as u16);
            let margin = pad;
            for (l, link) in m.links.iter().enumerate() {
                if link.body == Body::Static || self.extra_allowed(Party::Link(l as u16), po) {
                    continue;
                }
                let pl = Party::Link(l as u16);
                match ob {
                    PlacedObstacle::Plane { normal, offset } => {
                        for i in link.shapes.clone() {
                            let w = plane_witness(&m.shapes[i].shape, &placed[i], normal, *offset);
                            if w.distance < v.reach(margin)
                                && v.visit(n, &Ctx { a: pl, b: po, margin, what: What::Plane(w) })
                            {
                                return true;
                            }
                        }
                    }
                    PlacedObstacle::Solid(b) => {
                        let (so, pob) = (&b.0, &b.1);
                        if !boxes_within(
                            &link_min[l],
                            &link_max[l],
                            &pob.aabb_min,
                            &pob.aabb_max,
                            v.reach(margin),
                        ) {
                            continue;
                        }
                        for i in link.shapes.clone() {
                            let pa = &placed[i];
                            if !boxes_within(
                                &pa.aabb_min,
                                &pa.aabb_max,
                                &pob.aabb_min,
                                &pob.aabb_max,
                                v.reach(margin),
                            ) {
                                continue;
                            }
                            let c =
                                Ctx { a: pl, b: po, margin, what: What::Shapes(&m.shapes[i], pa, so, pob) };
                            if v.visit(n, &c) {
                                return true;
                            }
                        }
                    }
                }
            }
            for (t, at) in self.attached_shapes.iter().enumerate() {
                let pt = Party::Attached(t as u16);
                if self.extra_allowed(pt, po) {
                    continue;
                }
                let pa = &att_placed[t];
                let c = match ob {
                    PlacedObstacle::Plane { normal, offset } => {
                        let w = plane_witness(&at.shape, pa, normal, *offset);
                        if w.distance >= v.reach(margin) {
                            continue;
                        }
                        Ctx { a: pt, b: po, margin, what: What::Plane(w) }
                    }
                    PlacedObstacle::Solid(b) => {
                        let (so, pob) = (&b.0, &b.1);
                        if !boxes_within(
                            &pa.aabb_min,
                            &pa.aabb_max,
                            &pob.aabb_min,
                            &pob.aabb_max,
                            v.reach(margin),
                        ) {
                            continue;
                        }
                        Ctx { a: pt, b: po, margin, what: What::Shapes(at, pa, so, pob) }
                    }
                };
                if v.visit(n, &c) {
                    return true;
                }
            }
        }
        // 3. Attached objects against the robot (but their own gripper) and each other.
        for (t, at) in self.attached_shapes.iter().enumerate() {
            let side = self.attached[t].side;
            let pt = Party::Attached(t as u16);
            let pa = &att_placed[t];
            let margin = 2.0 * pad;
            for (l, link) in m.links.iter().enumerate() {
                if link.gripper_of == Some(side) || self.extra_allowed(pt, Party::Link(l as u16)) {
                    continue;
                }
                if !boxes_within(&pa.aabb_min, &pa.aabb_max, &link_min[l], &link_max[l], v.reach(margin)) {
                    continue;
                }
                if self.shape_vs_link(placed, n, v, (pt, at, pa), l, margin, false) {
                    return true;
                }
            }
            for u in t + 1..self.attached_shapes.len() {
                let pu = Party::Attached(u as u16);
                if self.attached[u].side == side || self.extra_allowed(pt, pu) {
                    continue;
                }
                let pb = &att_placed[u];
                if !boxes_within(&pa.aabb_min, &pa.aabb_max, &pb.aabb_min, &pb.aabb_max, v.reach(margin)) {
                    continue;
                }
                let c =
                    Ctx { a: pt, b: pu, margin, what: What::Shapes(at, pa, &self.attached_shapes[u], pb) };
                if v.visit(n, &c) {
                    return true;
                }
            }
        }
        false
    }

    /// Whether any checked pair is closer than its padding plus `clearance` \[m\] (≥ 0): the
    /// first such pair ends the search.
    pub fn in_collision(&self, s: &mut Scratch, clearance: f64) -> bool {
        struct V(f64);
        impl Visitor for V {
            const FIRST_CONTACT: bool = true;
            #[inline]
            fn reach(&self, margin: f64) -> f64 {
                margin + self.0
            }
            #[inline]
            fn visit(&mut self, n: &mut NarrowScratch, c: &Ctx) -> bool {
                let m = c.margin + self.0;
                match c.what {
                    What::Shapes(sa, pa, sb, pb) => n.within(sa, pa, sb, pb, m),
                    What::Plane(w) => w.distance < m,
                    What::Mesh(sa, pa, mesh, _) => n.mesh_within(sa, pa, mesh, m),
                }
            }
        }
        self.walk(s, &mut V(clearance.max(0.0)))
    }

    /// Every pair in contact (closer than its padding), one entry per pair of parties, into
    /// `out` (cleared first). With `depths`, the penetration depth of the padded shapes (the
    /// deepest over the parties' shapes; EPA for shapes without a closed form).
    pub fn colliding(&self, s: &mut Scratch, depths: bool, out: &mut Vec<PairHit>) {
        struct V<'o> {
            depths: bool,
            out: &'o mut Vec<PairHit>,
        }
        impl Visitor for V<'_> {
            #[inline]
            fn reach(&self, margin: f64) -> f64 {
                margin
            }
            fn visit(&mut self, n: &mut NarrowScratch, c: &Ctx) -> bool {
                let (hit, depth) = match c.what {
                    What::Shapes(sa, pa, sb, pb) => {
                        if !n.within(sa, pa, sb, pb, c.margin) {
                            return false;
                        }
                        let d = self
                            .depths
                            .then(|| c.margin - n.signed_distance(sa, pa, sb, pb, c.margin).distance);
                        (true, d)
                    }
                    What::Plane(w) => (w.distance < c.margin, Some(c.margin - w.distance)),
                    What::Mesh(sa, pa, mesh, _) => {
                        if !n.mesh_within(sa, pa, mesh, c.margin) {
                            return false;
                        }
                        let d = self
                            .depths
                            .then(|| c.margin - n.mesh_signed_distance(sa, pa, mesh, c.margin).distance);
                        (true, d)
                    }
                };
                if !hit {
                    return false;
                }
                let depth = if self.depths { depth.map(|d| d.max(0.0)) } else { None };
                match self.out.last_mut() {
                    Some(last) if last.a == c.a && last.b == c.b => {
                        if let (Some(x), Some(y)) = (last.depth, depth) {
                            last.depth = Some(x.max(y));
                        }
                    }
                    _ => self.out.push(PairHit { a: c.a, b: c.b, depth }),
                }
                false
            }
        }
        out.clear();
        self.walk(s, &mut V { depths, out });
    }

    /// Signed distances: the closest pair, every pair closer than `threshold` \[m\] (≥ 0), and
    /// the pairs in contact, into `out`. Pairs that cannot be the closest nor under the threshold
    /// are pruned by their bounds (boxes, then capsules) without an exact distance.
    pub fn distances(&self, s: &mut Scratch, threshold: f64, out: &mut DistanceReport) {
        struct V<'o> {
            threshold: f64,
            best: f64,
            out: &'o mut DistanceReport,
        }
        impl Visitor for V<'_> {
            #[inline]
            fn reach(&self, margin: f64) -> f64 {
                margin + self.threshold.max(self.best)
            }
            fn visit(&mut self, n: &mut NarrowScratch, c: &Ctx) -> bool {
                let w = match c.what {
                    What::Shapes(sa, pa, sb, pb) => n.signed_distance(sa, pa, sb, pb, self.reach(c.margin)),
                    What::Plane(w) => w,
                    What::Mesh(sa, pa, mesh, mesh_first) => {
                        let w = n.mesh_signed_distance(sa, pa, mesh, self.reach(c.margin));
                        if mesh_first {
                            Witness { distance: w.distance, point_a: w.point_b, point_b: w.point_a }
                        } else {
                            w
                        }
                    }
                };
                let d = w.distance - c.margin;
                if d < self.best {
                    self.best = d;
                    self.out.closest =
                        Some(Closest { a: c.a, b: c.b, distance: d, point_a: w.point_a, point_b: w.point_b });
                }
                if d < self.threshold {
                    match self.out.near.last_mut() {
                        Some(last) if last.a == c.a && last.b == c.b => last.distance = last.distance.min(d),
                        _ => self.out.near.push(PairDistance { a: c.a, b: c.b, distance: d }),
                    }
                }
                if d < 0.0 {
                    match self.out.colliding.last_mut() {
                        Some(last) if last.a == c.a && last.b == c.b => {
                            last.depth = last.depth.map(|x| x.max(-d));
                        }
                        _ => self.out.colliding.push(PairHit { a: c.a, b: c.b, depth: Some(-d) }),
                    }
                }
                false
            }
        }
        out.closest = None;
        out.near.clear();
        out.colliding.clear();
        let mut v = V { threshold: threshold.max(0.0), best: f64::INFINITY, out };
        self.walk(s, &mut v);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// The broad phase skips a pair (or a block of pairs) only when its balls are apart, so each
    /// ball must hold what it stands for: a link's ball every placed shape's outer capsule, a
    /// group's ball every link ball of the group, in every configuration.
    #[test]
    fn link_and_group_balls_hold_their_shapes_in_every_configuration() {
        let model = CollisionModel::embedded();
        let robot = crate::model::Robot::embedded();
        let scene = Scene::new(&model);
        let mut s = Scratch::new(&model);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let (group_of, n_groups) = link_groups(&model);
        assert!(n_groups < model.links.len(), "some links share a group");
        for _ in 0..300 {
            let draw = |limits: &[crate::model::JointLimit; 7], rng: &mut rand_chacha::ChaCha8Rng| {
                std::array::from_fn(|k| rng.random_range(limits[k].lower..=limits[k].upper))
            };
            let state = RobotState {
                left: draw(&robot.left.limits, &mut rng),
                right: draw(&robot.right.limits, &mut rng),
                head_pan: rng.random_range(-1.5..1.5),
            };
            scene.update(&mut s, &state);
            for (l, link) in model.links.iter().enumerate() {
                s.ensure_link(&model, l);
                let (c, r) = (s.sphere_center[l], s.sphere_local[l].1);
                let dist =
                    |a: &[f64; 3], b: &[f64; 3]| (0..3).map(|i| (a[i] - b[i]).powi(2)).sum::<f64>().sqrt();
                for p in &s.placed[link.shapes.clone()] {
                    for end in [p.outer_a, p.outer_b] {
                        assert!(
                            dist(&end, &c) + p.outer_r <= r + 1e-9,
                            "{}: a shape leaves the link's ball",
                            link.name
                        );
                    }
                }
                let g = group_of[l] as usize;
                let (gc, gr) = (s.group_center[g], s.group_local[g].1);
                assert!(dist(&c, &gc) + r <= gr + 1e-9, "{}: the link's ball leaves its group's", link.name);
            }
        }
    }

    /// Every checked pair is in exactly one block, and a block's pairs are those of its groups.
    #[test]
    fn blocks_cover_every_checked_pair_once() {
        let model = CollisionModel::embedded();
        let scene = Scene::new(&model);
        let (group_of, _) = link_groups(&model);
        let mut seen = vec![0; model.pairs.len()];
        let mut start = 0usize;
        for &(ga, gb, end) in &scene.pair_blocks {
            for &k in &scene.pair_order[start..end as usize] {
                let (a, b) = model.pairs[k as usize];
                let (x, y) = (group_of[a as usize], group_of[b as usize]);
                assert_eq!((x.min(y), x.max(y)), (ga, gb));
                seen[k as usize] += 1;
            }
            start = end as usize;
        }
        assert_eq!(start, scene.pair_order.len());
        assert!(seen.iter().all(|&n| n == 1), "every pair once");
        assert!(scene.pair_blocks.len() < scene.pair_order.len() / 2, "{} blocks", scene.pair_blocks.len());
    }
}
