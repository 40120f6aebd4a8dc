//! Collision checking of the whole robot: both arms, the grippers, the head, the torso and the
//! pedestal, against each other and against obstacles.
//!
//! ## The model ([`CollisionModel`])
//! The URDF's `<collision>` elements of every link (cylinders, spheres, boxes, meshes), each link
//! placed by the forward kinematics of its arm, by `head_pan` (the `head` and `screen` shapes), or
//! fixed to the base (torso, pedestal, the two `collision_head_link` spheres, the sonar ring).
//! Finger joints (and any joint that is neither an arm joint nor `head_pan`) are held at 0.
//! Pairs never checked: the SRDF's `disable_collisions`, and every pair of links that move with the
//! same body (a finger and its own hand, wrist, gripper base or other finger; the head and its
//! screen; two links fixed to the base). On the embedded Baxter description 385 link pairs remain.
//!
//! A mesh is exact as a surface and solid (an inside test), so a link wholly inside the torso is
//! in contact; its convex decomposition ([`mesh`]) is a broad phase only. Every other shape is
//! exact.
//!
//! ## Queries ([`query`])
//! A [`query::Scene`] is the model plus one request's world: obstacles (checked against the
//! moving links only), objects attached to a hand (checked against everything but their own
//! gripper), `padding` (every robot shape grown by that distance) and extra allowed pairs. Its
//! queries run on a reusable [`query::Scratch`] and do not allocate once it is warm:
//! [`query::Scene::in_collision`] (stops at the first contact), [`query::Scene::colliding`]
//! (every pair in contact, with depths) and [`query::Scene::distances`] (minimum distance, the
//! closest pair with witness points in the base frame, the pairs under a threshold).
//!
//! Many configurations at once ([`batch`]): [`batch_in_collision`] answers yes/no for a batch on
//! the rayon pool (one scratch per chunk), and [`free_sample_filter`] is the workspace sampler's
//! collision-free filter.
//!
//! ## Broad phase
//! The links one joint moves form a group with a ball fixed in that joint's frame; a query that
//! visits every pair takes them block by block, two groups at a time, and skips a block whose
//! groups' balls are out of reach (a yes/no query first checks the pairs most often in contact,
//! one by one). Each configuration places every link's bounding ball (fixed in its body frame); a
//! link pair is tested only when the balls (grown by the margin) meet, and only then are the two links' shapes
//! placed with their axis-aligned boxes; then the links' boxes, then the shapes' boxes. The static
//! links' convex pieces sit in a bounding-volume tree built once ([`bvh`]). Pairs that pass go to
//! the narrow phase ([`narrow`]): capsule bounds first, closed forms for spheres, `parry3d`'s
//! GJK and our EPA ([`epa`]) for the rest. A static mesh is first asked of its signed-distance
//! grid ([`grid`]), which settles the clear cases; the exact test runs on a tree of its own
//! triangles ([`narrow::SolidMesh`]), pruned by the best distance found so far. A mesh contact's
//! depth is that of the shape's deepest inner ball ([`narrow::SolidMesh::deepest_ball`]).

pub mod batch;
pub mod bvh;
pub mod epa;
pub mod grid;
pub mod ik;
pub mod mesh;
pub mod narrow;
pub mod query;
pub mod shape;
pub mod srdf;
pub mod sweep;

use std::collections::HashMap;
use std::sync::Arc;

use parry3d_f64::math::Vector;
use parry3d_f64::shape::ConvexPolyhedron;

use crate::math::{Se3, Vec3};
use crate::model::{Chain, JOINT_NAMES, JointVector, N_JOINTS, Side};
use mesh::MeshSource;
use shape::{Shape, ShapeInFrame};

pub use batch::{batch_in_collision, free_sample_filter};

/// The SRDF compiled into the binary (MoveIt's `baxter_manipulation.srdf`, BSD licence).
pub const EMBEDDED_SRDF: &str = include_str!("../../assets/baxter_description/srdf/baxter_manipulation.srdf");

/// The Baxter SDK's untucked pose of the left arm \[rad\] (the default of an arm not computed).
pub const UNTUCKED_LEFT: JointVector = [-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.50];
/// The Baxter SDK's untucked pose of the right arm \[rad\].
pub const UNTUCKED_RIGHT: JointVector = [0.08, -1.0, 1.19, 1.94, -0.67, 1.03, 0.50];
/// The Baxter SDK's tucked pose of the left arm \[rad\]. It collides on the URDF's collision
/// geometry (the upper-elbow cylinders reach into the 0.22 m head spheres).
pub const TUCKED_LEFT: JointVector = [-1.0, -2.07, 3.0, 2.55, 0.0, 0.01, 0.0];
/// The Baxter SDK's tucked pose of the right arm \[rad\].
pub const TUCKED_RIGHT: JointVector = [1.0, -2.07, -3.0, 2.55, 0.0, 0.01, 0.0];

/// The untucked pose of an arm.
pub fn untucked(side: Side) -> JointVector {
    match side {
        Side::Left => UNTUCKED_LEFT,
        Side::Right => UNTUCKED_RIGHT,
    }
}

/// What moves a link.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Body {
    /// Fixed to the base frame.
    Static,
    /// Turned by `head_pan`.
    Head,
    /// Moved by joint `k` (0 = S0 … 6 = W2) of an arm.
    Arm(Side, usize),
}

/// The URDF description of one collision shape, for listing the model.
#[derive(Clone, Debug, PartialEq)]
pub enum Geometry {
    /// `<sphere radius>` \[m\].
    Sphere {
        /// Radius \[m\].
        radius: f64,
    },
    /// `<cylinder radius length>` along the shape frame's z \[m\].
    Cylinder {
        /// Radius \[m\].
        radius: f64,
        /// Full length \[m\].
        length: f64,
    },
    /// `<capsule radius length>` \[m\].
    Capsule {
        /// Radius \[m\].
        radius: f64,
        /// Length of the flat part \[m\].
        length: f64,
    },
    /// `<box size>`, full side lengths \[m\].
    Box {
        /// Full side lengths along x, y, z \[m\].
        size: [f64; 3],
    },
    /// `<mesh filename>`: the triangle mesh, solid (its convex decomposition is its broad phase).
    Mesh {
        /// The URDF's file name.
        filename: String,
        /// Where it was read (`embedded:…` or a path).
        source: String,
        /// Number of convex pieces.
        pieces: usize,
    },
}

/// One URDF `<collision>` element.
#[derive(Clone, Debug)]
pub struct LinkShapeInfo {
    /// The shape as the URDF gives it.
    pub geometry: Geometry,
    /// The shape frame in the link frame.
    pub x_link_shape: Se3,
}

/// A link with collision geometry.
#[derive(Clone, Debug)]
pub struct CollisionLink {
    /// The URDF link name.
    pub name: String,
    /// What moves it.
    pub body: Body,
    /// The link frame in its body's frame (arm: the joint frame after its rotation; head: the
    /// `head` link; static: the base).
    pub x_body_link: Se3,
    /// The URDF's collision elements.
    pub info: Vec<LinkShapeInfo>,
    /// Indices into [`CollisionModel::shapes`] of its convex shapes.
    pub shapes: std::ops::Range<usize>,
    /// Whether the link is part of a gripper (the gripper base and every link below it).
    pub gripper_of: Option<Side>,
}

/// Why a pair of links is never checked.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum DisabledReason {
    /// The SRDF lists it; the SRDF's reason (`Adjacent`, `Never`, ...).
    Srdf(String),
    /// Both links move with the same body, so their distance never changes.
    Rigid,
}

/// The collision model of the robot. Immutable and shared by every request.
#[derive(Clone, Debug)]
pub struct CollisionModel {
    /// Links with collision geometry, in URDF order.
    pub links: Vec<CollisionLink>,
    /// Every convex shape, in its body's frame (`x_frame_shape` is body → shape).
    pub shapes: Vec<ShapeInFrame>,
    /// The link of each shape.
    pub shape_link: Vec<u16>,
    /// Link pairs checked (indices into `links`, first < second).
    pub pairs: Vec<(u16, u16)>,
    /// Link pairs never checked, by name, with the reason.
    pub disabled: Vec<(String, String, DisabledReason)>,
    /// `head_pan`'s joint frame at 0 in the base frame, and its axis (joint frame).
    pub x_base_head_joint: Se3,
    /// See `x_base_head_joint`.
    pub head_axis: Vec3,
    /// Static links' pieces in a tree, per link (`None` for moving links or few pieces).
    pub trees: Vec<Option<bvh::Bvh>>,
    /// Static links' meshes as solid triangle meshes in the base frame, per link: the exact
    /// answer, for which the pieces in `trees` are the broad phase.
    pub solid_meshes: Vec<Option<Arc<narrow::SolidMesh>>>,
    /// Where the model came from (`embedded` or file names).
    pub source: String,
    /// The URDF chains of the left and right arm (the forward kinematics that places the links).
    pub chains: [Chain; 2],
    /// The links moved by each arm (left, right), indices into `links`.
    pub arm_links: [Vec<u16>; 2],
    /// Indices into `pairs`, the pairs found in contact most often first, over
    /// [`HIT_ORDER_DRAWS`] configurations of both arms drawn uniformly inside the joint limits at
    /// build time: the order of a yes/no query, which stops at its first contact.
    pub pair_hit_order: Vec<u32>,
    index: HashMap<String, u16>,
}

/// How many configurations order [`CollisionModel::pair_hit_order`].
pub const HIT_ORDER_DRAWS: usize = 500;

/// The pairs by how often they are in contact over uniform draws inside the limits (most often
/// first; ties in model order). A fixed seed: the same model gives the same order.
fn hit_order(model: &CollisionModel, limits: [&[crate::model::JointLimit; N_JOINTS]; 2]) -> Vec<u32> {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0x0b47_7e12);
    let scene = query::Scene::new(model);
    let mut scratch = query::Scratch::new(model);
    let mut hits = Vec::new();
    let mut count = vec![0u32; model.pairs.len()];
    for _ in 0..HIT_ORDER_DRAWS {
        let mut draw = |l: &[crate::model::JointLimit; N_JOINTS]| -> JointVector {
            std::array::from_fn(|k| rng.random_range(l[k].lower..=l[k].upper.max(l[k].lower)))
        };
        let state = query::RobotState { left: draw(limits[0]), right: draw(limits[1]), head_pan: 0.0 };
        scene.update(&mut scratch, &state);
        scene.colliding(&mut scratch, false, &mut hits);
        for h in &hits {
            if let (query::Party::Link(a), query::Party::Link(b)) = (h.a, h.b) {
                if let Some(k) = model.pair_index(a as usize, b as usize) {
                    count[k] += 1;
                }
            }
        }
    }
    let mut order: Vec<u32> = (0..model.pairs.len() as u32).collect();
    order.sort_by_key(|&k| std::cmp::Reverse(count[k as usize]));
    order
}

/// Why a collision model cannot be built.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct CollisionModelError(pub String);

fn err(msg: impl Into<String>) -> CollisionModelError {
    CollisionModelError(msg.into())
}

fn pose(p: &urdf_rs::Pose) -> Se3 {
    Se3::from_xyz_rpy(p.xyz.0, p.rpy.0)
}

/// Rotation about a unit `axis` by `angle` \[rad\].
pub(crate) fn rot_axis(axis: &Vec3, angle: f64) -> Se3 {
    let r = nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(*axis), angle);
    Se3::new(*r.matrix(), Vec3::zeros())
}

impl CollisionModel {
    /// The embedded Baxter description: the URDF of [`crate::model::EMBEDDED_URDF`], the SRDF of
    /// [`EMBEDDED_SRDF`] and the embedded meshes.
    pub fn embedded() -> CollisionModel {
        Self::from_urdf_srdf(crate::model::EMBEDDED_URDF, EMBEDDED_SRDF, &MeshSource::Embedded, "embedded")
            .expect("the embedded collision model is valid")
    }

    /// The embedded model, built once per process and shared.
    pub fn embedded_shared() -> Arc<CollisionModel> {
        static MODEL: std::sync::OnceLock<Arc<CollisionModel>> = std::sync::OnceLock::new();
        MODEL.get_or_init(|| Arc::new(Self::embedded())).clone()
    }

    /// Builds the model from URDF and SRDF text; meshes come from `meshes`. A mesh that cannot be
    /// found or read is an error naming its path.
    pub fn from_urdf_srdf(
        urdf: &str,
        srdf: &str,
        meshes: &MeshSource,
        source: &str,
    ) -> Result<CollisionModel, CollisionModelError> {
        let robot =
            urdf_rs::read_from_string(urdf).map_err(|e| err(format!("the URDF cannot be parsed: {e}")))?;
        let arms = crate::model::urdf::robot_from_urdf_str(urdf, source).map_err(|e| err(e.to_string()))?;
        let chains = [arms.left.urdf_chain, arms.right.urdf_chain];
        let disabled_srdf = srdf::disabled_pairs(srdf).map_err(err)?;
        let parent: HashMap<&str, &urdf_rs::Joint> =
            robot.joints.iter().map(|j| (j.child.link.as_str(), j)).collect();
        let arm_joint = |name: &str| -> Option<(Side, usize)> {
            for side in [Side::Left, Side::Right] {
                for (k, short) in JOINT_NAMES.iter().enumerate() {
                    if name == format!("{}_{short}", side.as_str()) {
                        return Some((side, k));
                    }
                }
            }
            None
        };
        // The body of a link and the link frame in the body frame, through joints held at 0.
        let body_of = |link: &str| -> Result<(Body, Se3, Vec<String>), CollisionModelError> {
            let mut x = Se3::identity();
            let mut current = link.to_string();
            let mut chain = vec![current.clone()];
            for _ in 0..=robot.joints.len() {
                let Some(j) = parent.get(current.as_str()) else {
                    return Ok((Body::Static, x, chain));
                };
                if let Some((side, k)) = arm_joint(&j.name) {
                    return Ok((Body::Arm(side, k), x, chain));
                }
                if j.name == "head_pan" {
                    return Ok((Body::Head, x, chain));
                }
                x = pose(&j.origin) * x;
                current = j.parent.link.clone();
                chain.push(current.clone());
            }
            Err(err("the URDF's joints form a loop"))
        };
        let mut links = Vec::new();
        let mut shapes = Vec::new();
        let mut shape_link = Vec::new();
        let mut trees = Vec::new();
        let mut solid_meshes = Vec::new();
        for l in &robot.links {
            let mut tri_v: Vec<Vector> = Vec::new();
            let mut tri_i: Vec<[u32; 3]> = Vec::new();
            if l.collision.is_empty() {
                continue;
            }
            let (body, x_body_link, chain) = body_of(&l.name)?;
            let gripper_of = chain.iter().find_map(|c| match c.as_str() {
                "left_gripper_base_link" | "left_gripper_base" => Some(Side::Left),
                "right_gripper_base_link" | "right_gripper_base" => Some(Side::Right),
                _ => None,
            });
            let start = shapes.len();
            let mut info = Vec::new();
            let li = links.len() as u16;
            for c in &l.collision {
                let x_link_shape = pose(&c.origin);
                let x_body_shape = x_body_link * x_link_shape;
                let bad = |what: &str| err(format!("link '{}': {what}", l.name));
                let mut push = |s: Shape, x: Se3| {
                    shapes.push(ShapeInFrame::new(s, x));
                    shape_link.push(li);
                };
                let geometry = match &c.geometry {
                    urdf_rs::Geometry::Sphere { radius } => {
                        if !(*radius > 0.0 && radius.is_finite()) {
                            return Err(bad("a sphere needs a positive radius"));
                        }
                        push(Shape::Sphere { radius: *radius }, x_body_shape);
                        Geometry::Sphere { radius: *radius }
                    }
                    urdf_rs::Geometry::Cylinder { radius, length } => {
                        if !(*radius > 0.0 && *length > 0.0 && radius.is_finite() && length.is_finite()) {
                            return Err(bad("a cylinder needs a positive radius and length"));
                        }
                        push(Shape::Cylinder { radius: *radius, half_length: 0.5 * length }, x_body_shape);
                        Geometry::Cylinder { radius: *radius, length: *length }
                    }
                    urdf_rs::Geometry::Capsule { radius, length } => {
                        if !(*radius > 0.0 && *length >= 0.0 && radius.is_finite() && length.is_finite()) {
                            return Err(bad("a capsule needs a positive radius and length"));
                        }
                        push(Shape::Capsule { radius: *radius, half_length: 0.5 * length }, x_body_shape);
                        Geometry::Capsule { radius: *radius, length: *length }
                    }
                    urdf_rs::Geometry::Box { size } => {
                        let s = size.0;
                        if !s.iter().all(|v| *v > 0.0 && v.is_finite()) {
                            return Err(bad("a box needs positive sizes"));
                        }
                        push(Shape::Box { half: s.map(|v| 0.5 * v) }, x_body_shape);
                        Geometry::Box { size: s }
                    }
                    urdf_rs::Geometry::Mesh { filename, scale } => {
                        let scale = scale.map(|s| s.0).unwrap_or([1.0; 3]);
                        let (bytes, found) = mesh::read_mesh_bytes(filename, meshes)
                            .map_err(|e| err(format!("link '{}': {e}", l.name)))?;
                        let dec =
                            match (scale == [1.0; 3]).then(|| mesh::stored_decomposition(&bytes)).flatten() {
                                Some(d) => d,
                                None => {
                                    let name = std::path::Path::new(&found)
                                        .file_name()
                                        .map(|n| n.to_string_lossy().into_owned())
                                        .unwrap_or_else(|| found.clone());
                                    let m = mesh::parse_mesh(&bytes, &name, scale)
                                        .map_err(|e| err(format!("link '{}': {e} ({found})", l.name)))?;
                                    mesh::decompose(&m)
                                }
                            };
                        if body == Body::Static {
                            let name = found.rsplit('/').next().unwrap_or(&found).to_string();
                            let m = mesh::parse_mesh(&bytes, &name, scale)
                                .map_err(|e| err(format!("link '{}': {e} ({found})", l.name)))?;
                            let base = tri_v.len() as u32;
                            tri_v.extend(m.vertices.iter().map(|p| {
                                let q = x_body_shape.transform_point(&Vec3::from(*p));
                                Vector::new(q.x, q.y, q.z)
                            }));
                            tri_i.extend(m.triangles.iter().map(|t| t.map(|i| i + base)));
                        }
                        let mut pieces = 0;
                        for hull in &dec.hulls {
                            let pts: Vec<Vector> =
                                hull.iter().map(|p| Vector::new(p[0], p[1], p[2])).collect();
                            if let Some(poly) = ConvexPolyhedron::from_convex_hull(&pts) {
                                push(Shape::Convex(Arc::new(poly)), x_body_shape);
                                pieces += 1;
                            }
                        }
                        if pieces == 0 {
                            return Err(bad(&format!("the mesh {found} gives no convex piece")));
                        }
                        Geometry::Mesh { filename: filename.clone(), source: found, pieces }
                    }
                };
                info.push(LinkShapeInfo { geometry, x_link_shape });
            }
            let range = start..shapes.len();
            solid_meshes.push(if tri_i.is_empty() {
                None
            } else {
                use parry3d_f64::shape::{TriMesh, TriMeshFlags};
                let flags = TriMeshFlags::empty();
                let tm = TriMesh::with_flags(tri_v, tri_i, flags).map_err(|e| {
                    err(format!("link '{}': the mesh cannot be used as a solid: {e:?}", l.name))
                })?;
                Some(Arc::new(narrow::SolidMesh::new(tm)))
            });
            trees.push(if body == Body::Static && range.len() > 4 {
                Some(bvh::Bvh::build(range.clone().map(|i| {
                    let p = shape::Placed::at(&shapes[i].x_frame_shape, &shapes[i]);
                    (i as u32, p.aabb_min, p.aabb_max)
                })))
            } else {
                None
            });
            links.push(CollisionLink {
                name: l.name.clone(),
                body,
                x_body_link,
                info,
                shapes: range,
                gripper_of,
            });
        }
        let index: HashMap<String, u16> =
            links.iter().enumerate().map(|(i, l)| (l.name.clone(), i as u16)).collect();
        let mut srdf_off: HashMap<(u16, u16), String> = HashMap::new();
        for d in &disabled_srdf {
            if let (Some(&a), Some(&b)) = (index.get(&d.link1), index.get(&d.link2)) {
                srdf_off.insert((a.min(b), a.max(b)), d.reason.clone());
            }
        }
        let mut pairs = Vec::new();
        let mut disabled = Vec::new();
        for a in 0..links.len() {
            for b in a + 1..links.len() {
                let key = (a as u16, b as u16);
                let (la, lb) = (&links[a], &links[b]);
                if let Some(reason) = srdf_off.get(&key) {
                    disabled.push((la.name.clone(), lb.name.clone(), DisabledReason::Srdf(reason.clone())));
                } else if la.body == lb.body {
                    disabled.push((la.name.clone(), lb.name.clone(), DisabledReason::Rigid));
                } else {
                    pairs.push(key);
                }
            }
        }
        let head = robot.joints.iter().find(|j| j.name == "head_pan");
        let (x_base_head_joint, head_axis) = match head {
            Some(j) => {
                let (b, x, _) = body_of(&j.parent.link)?;
                if b != Body::Static {
                    return Err(err("head_pan must hang off a link fixed to the base"));
                }
                let axis = Vec3::from(j.axis.xyz.0);
                if !(axis.norm() > 0.0 && axis.iter().all(|v| v.is_finite())) {
                    return Err(err("head_pan has no usable axis"));
                }
                (x * pose(&j.origin), axis.normalize())
            }
            None => (Se3::identity(), Vec3::z()),
        };
        let arm_links = [Side::Left, Side::Right].map(|side| {
            (0..links.len())
                .filter(|&l| matches!(links[l].body, Body::Arm(s, _) if s == side))
                .map(|l| l as u16)
                .collect()
        });
        let mut model = CollisionModel {
            chains,
            arm_links,
            links,
            shapes,
            shape_link,
            pairs,
            disabled,
            x_base_head_joint,
            head_axis,
            trees,
            solid_meshes,
            source: source.to_string(),
            pair_hit_order: Vec::new(),
            index,
        };
        model.pair_hit_order = hit_order(&model, [&arms.left.limits, &arms.right.limits]);
        Ok(model)
    }

    /// Reads a URDF, an SRDF (default: the embedded one) and the meshes (default folder: the
    /// URDF's own) from files.
    pub fn from_files(
        urdf: Option<&std::path::Path>,
        srdf: Option<&std::path::Path>,
        mesh_dir: Option<&std::path::Path>,
    ) -> Result<CollisionModel, CollisionModelError> {
        let read = |p: &std::path::Path, what: &str| {
            std::fs::read_to_string(p)
                .map_err(|e| err(format!("cannot read the {what} file {}: {e}", p.display())))
        };
        let urdf_text = match urdf {
            Some(p) => read(p, "URDF")?,
            None => crate::model::EMBEDDED_URDF.to_string(),
        };
        let srdf_text = match srdf {
            Some(p) => read(p, "SRDF")?,
            None => EMBEDDED_SRDF.to_string(),
        };
        let meshes = match (mesh_dir, urdf) {
            (Some(d), _) => MeshSource::Dir(d.to_path_buf()),
            (None, Some(u)) => MeshSource::Dir(u.parent().map(|p| p.to_path_buf()).unwrap_or_default()),
            (None, None) => MeshSource::Embedded,
        };
        let name = |p: Option<&std::path::Path>, default: &str| {
            p.and_then(|p| p.file_name()).map(|n| n.to_string_lossy().into_owned()).unwrap_or(default.into())
        };
        let source = format!("{} + {}", name(urdf, "embedded URDF"), name(srdf, "embedded SRDF"));
        Self::from_urdf_srdf(&urdf_text, &srdf_text, &meshes, &source)
    }

    /// The index of a link by URDF name.
    pub fn link_index(&self, name: &str) -> Option<usize> {
        self.index.get(name).map(|&i| i as usize)
    }

    /// The index in [`Self::pairs`] of the pair of two links, if it is checked.
    pub fn pair_index(&self, a: usize, b: usize) -> Option<usize> {
        let key = (a.min(b) as u16, a.max(b) as u16);
        self.pairs.binary_search(&key).ok()
    }

    /// Whether a link moves (arm, gripper or head).
    pub fn is_moving(&self, link: usize) -> bool {
        self.links[link].body != Body::Static
    }

    /// Number of joints of one arm (for documentation of inputs).
    pub const ARM_JOINTS: usize = N_JOINTS;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embedded_model_keeps_385_pairs() {
        let m = CollisionModel::embedded();
        assert_eq!(m.pairs.len(), 385);
        assert_eq!(m.links.len(), 37);
        let srdf = m.disabled.iter().filter(|d| matches!(d.2, DisabledReason::Srdf(_))).count();
        let rigid = m.disabled.iter().filter(|d| d.2 == DisabledReason::Rigid).count();
        assert_eq!(srdf + rigid + 385, 37 * 36 / 2);
        // A finger and its own wrist are rigid once the fingers are held; the SRDF does not list it.
        let name = |i: usize| m.links[i].name.as_str();
        assert!(
            m.disabled
                .iter()
                .any(|d| d.0 == "left_wrist" && d.1 == "l_gripper_l_finger" && d.2 == DisabledReason::Rigid)
                || m.disabled.iter().any(|d| d.1 == "left_wrist"
                    && d.0 == "l_gripper_l_finger"
                    && d.2 == DisabledReason::Rigid)
        );
        assert!(
            m.pairs.iter().all(|&(a, b)| m.links[a as usize].body != m.links[b as usize].body),
            "{}",
            name(0)
        );
        let torso = m.link_index("torso").unwrap();
        assert!(matches!(m.links[torso].info[0].geometry, Geometry::Mesh { pieces, .. } if pieces > 10));
        assert_eq!(m.links[m.link_index("screen").unwrap()].body, Body::Head);
        assert_eq!(m.links[m.link_index("collision_head_link_1").unwrap()].body, Body::Static);
        assert_eq!(m.links[m.link_index("r_gripper_l_finger_tip").unwrap()].body, Body::Arm(Side::Right, 6));
        assert_eq!(m.links[m.link_index("r_gripper_l_finger_tip").unwrap()].gripper_of, Some(Side::Right));
        assert_eq!(m.links[m.link_index("right_hand_link").unwrap()].gripper_of, None);
    }

    #[test]
    fn a_missing_mesh_is_refused_with_its_path() {
        let dir = std::env::temp_dir().join(format!("baxter-no-meshes-{}", std::process::id()));
        let e = CollisionModel::from_urdf_srdf(
            crate::model::EMBEDDED_URDF,
            EMBEDDED_SRDF,
            &MeshSource::Dir(dir.clone()),
            "test",
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("base_link_collision.DAE") && e.contains(&dir.display().to_string()), "{e}");
        assert!(e.contains("missing"), "{e}");
    }
}
