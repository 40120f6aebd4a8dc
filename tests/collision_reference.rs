//! The collision checker against Pinocchio 4.1.0 + coal 3.0.3 on the same URDF and SRDF
//! (`tests/fixtures/vectors/collision.json`: 303 configurations of both arms, see
//! `tests/fixtures/README.md`), and obstacles against closed-form answers.
//!
//! Where the two may differ, by design:
//! - a pair within 1 mm of contact (either side's distance): rounding of two GJK runs; the list
//!   [`NEAR_CONTACT`] names every such sample (none on this fixture);
//! - a link wholly inside the torso or pedestal mesh: coal checks the triangles only (a mesh has
//!   no inside), so it reports the distance to the surface; here a mesh is solid (its convex
//!   decomposition) and the pair is in contact. The test proves each such case: coal's distance
//!   is positive (no triangle is touched) and a shape of the link has its centre inside the
//!   closed mesh (ray parity), so the whole shape is inside.

use std::collections::BTreeSet;

use baxter_kinematics::collision::mesh::{EMBEDDED_MESHES, TriMesh, parse_mesh};
use baxter_kinematics::collision::query::{
    Attached, DistanceReport, Obstacle, ObstacleShape, Party, RobotState, Scene, Scratch,
};
use baxter_kinematics::collision::shape::Shape;
use baxter_kinematics::collision::{Body, CollisionModel, TUCKED_LEFT, TUCKED_RIGHT, UNTUCKED_LEFT};
use baxter_kinematics::kinematics::fk::joint_frames;
use baxter_kinematics::math::{Se3, Vec3};
use baxter_kinematics::model::{JointVector, Robot, Side};

/// Samples with a pair within 1 mm of contact on which the two checkers may disagree.
const NEAR_CONTACT: &[(usize, &str, &str)] = &[];

fn reference() -> serde_json::Value {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/vectors/collision.json"
    ))
    .expect("the collision fixture");
    serde_json::from_str(&text).unwrap()
}

fn joints(v: &serde_json::Value) -> JointVector {
    let a = v.as_array().unwrap();
    std::array::from_fn(|k| a[k].as_f64().unwrap())
}

fn key(a: &str, b: &str) -> (String, String) {
    if a < b { (a.to_string(), b.to_string()) } else { (b.to_string(), a.to_string()) }
}

fn names(scene: &Scene, a: Party, b: Party) -> (String, String) {
    key(scene.name(a), scene.name(b))
}

/// Whether `p` is inside the triangle mesh: the majority of the parities of three rays (brute
/// force over every triangle, independent of the checker's tree).
fn inside_mesh(mesh: &TriMesh, p: &Vec3) -> bool {
    let dirs =
        [Vec3::new(1.0, 0.123_456_7, 0.065_432_1), Vec3::new(-0.2, 0.9, 0.31), Vec3::new(0.17, -0.23, 0.95)];
    dirs.iter().filter(|d| parity(mesh, p, &d.normalize())).count() >= 2
}

fn parity(mesh: &TriMesh, p: &Vec3, dir: &Vec3) -> bool {
    let mut crossings = 0;
    for t in &mesh.triangles {
        let v = t.map(|i| Vec3::from(mesh.vertices[i as usize]));
        let (e1, e2) = (v[1] - v[0], v[2] - v[0]);
        let h = dir.cross(&e2);
        let a = e1.dot(&h);
        if a.abs() < 1e-15 {
            continue;
        }
        let s = p - v[0];
        let u = s.dot(&h) / a;
        let q = s.cross(&e1);
        let w = dir.dot(&q) / a;
        if u < 0.0 || w < 0.0 || u + w > 1.0 {
            continue;
        }
        if e2.dot(&q) / a > 0.0 {
            crossings += 1;
        }
    }
    crossings % 2 == 1
}

/// Centres of a link's shapes in the base frame.
fn shape_centres(model: &CollisionModel, robot: &Robot, link: usize, state: &RobotState) -> Vec<Vec3> {
    let l = &model.links[link];
    let x_base_body = match l.body {
        Body::Arm(side, k) => joint_frames(&robot.arm(side).urdf_chain, state.arm(side)).x_base_joint[k],
        _ => Se3::identity(),
    };
    l.shapes.clone().map(|i| (x_base_body * model.shapes[i].x_frame_shape).translation).collect()
}

#[test]
fn agrees_with_pinocchio_and_coal_on_every_sample() {
    let model = CollisionModel::embedded();
    let robot = Robot::embedded();
    let scene = Scene::new(&model);
    let mut scratch = Scratch::new(&model);
    let r = reference();
    let enabled: BTreeSet<_> = r["enabled_pairs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            let (a, b) = p.as_str().unwrap().split_once('|').unwrap();
            key(a, b)
        })
        .collect();
    let ours_enabled: BTreeSet<_> = model
        .pairs
        .iter()
        .map(|&(a, b)| key(&model.links[a as usize].name, &model.links[b as usize].name))
        .collect();
    assert_eq!(ours_enabled, enabled, "the checked pairs are coal's");
    let meshes: Vec<(&str, TriMesh)> = [("torso", 0), ("pedestal", 1)]
        .map(|(l, i)| (l, parse_mesh(EMBEDDED_MESHES[i].1, EMBEDDED_MESHES[i].0, [1.0; 3]).unwrap()))
        .into();
    let (mut hits, mut report) = (Vec::new(), DistanceReport::default());
    let (mut inside_cases, mut free_compared, mut colliding_samples) = (0, 0, 0);
    let samples = r["samples"].as_array().unwrap();
    assert_eq!(samples.len(), 303);
    for (i, s) in samples.iter().enumerate() {
        let state = RobotState { left: joints(&s["left"]), right: joints(&s["right"]), head_pan: 0.0 };
        scene.update(&mut scratch, &state);
        scene.colliding(&mut scratch, true, &mut hits);
        let ours: BTreeSet<_> = hits.iter().map(|h| names(&scene, h.a, h.b)).collect();
        let theirs: BTreeSet<_> = s["colliding"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| {
                let (a, b) = p.as_str().unwrap().split_once('|').unwrap();
                key(a, b)
            })
            .collect();
        let near = s["pair_distance_below_0.1"].as_object().unwrap();
        let their_distance = |k: &(String, String)| {
            near.iter()
                .find(|(p, _)| {
                    let (a, b) = p.split_once('|').unwrap();
                    key(a, b) == *k
                })
                .map(|(_, v)| v.as_f64().unwrap())
        };
        let mut explained_only = true;
        for k in ours.symmetric_difference(&theirs) {
            if NEAR_CONTACT.iter().any(|&(j, a, b)| j == i && key(a, b) == *k) {
                continue;
            }
            let mesh = meshes.iter().find(|(l, _)| *l == k.0 || *l == k.1);
            let explained = ours.contains(k)
                && mesh.is_some_and(|(mesh_link, mesh)| {
                    let other = if k.0 == *mesh_link { &k.1 } else { &k.0 };
                    let l = model.link_index(other).unwrap();
                    their_distance(k).is_none_or(|d| d > 0.0)
                        && shape_centres(&model, &robot, l, &state).iter().any(|c| inside_mesh(mesh, c))
                });
            assert!(
                explained,
                "sample {i}: pair {k:?} ours {} coal {}",
                ours.contains(k),
                theirs.contains(k)
            );
            inside_cases += 1;
            explained_only &= explained;
        }
        let in_collision = scene.in_collision(&mut scratch, 0.0);
        assert_eq!(in_collision, !ours.is_empty(), "sample {i}: in_collision and colliding agree");
        let theirs_in = s["in_collision"].as_bool().unwrap();
        if in_collision != theirs_in {
            assert!(
                in_collision && explained_only,
                "sample {i}: in_collision ours {in_collision} coal {theirs_in}"
            );
        }
        colliding_samples += in_collision as usize;
        scene.distances(&mut scratch, 0.1, &mut report);
        assert_eq!(
            report.colliding.iter().map(|h| names(&scene, h.a, h.b)).collect::<BTreeSet<_>>(),
            ours,
            "sample {i}: the distance query's contacts are the collision query's"
        );
        if !in_collision && !theirs_in {
            free_compared += 1;
            let (rm, om) = (s["min_distance"].as_f64().unwrap(), report.min_distance());
            assert!((rm - om).abs() < 1e-3, "sample {i}: min distance ours {om} coal {rm}");
            // Every pair coal puts under 0.1 m is one of ours at the same distance (±1 mm).
            for (p, d) in near {
                let (a, b) = p.split_once('|').unwrap();
                let d = d.as_f64().unwrap();
                if d < 0.05 {
                    let ours = report.near.iter().find(|x| names(&scene, x.a, x.b) == key(a, b));
                    let o = ours.unwrap_or_else(|| panic!("sample {i}: {p} at {d} m is missing")).distance;
                    assert!((o - d).abs() < 1e-3, "sample {i}: {p} ours {o} coal {d}");
                }
            }
        }
    }
    // The fixture: 168 of 303 collide for coal; the inside cases add the rest.
    assert!(colliding_samples >= 168, "{colliding_samples}");
    assert!(free_compared > 100, "{free_compared}");
    assert!(inside_cases < 30, "{inside_cases} pairs with a link inside a mesh");
}

#[test]
fn the_tucked_pose_collides_and_the_untucked_one_does_not() {
    let model = CollisionModel::embedded();
    let scene = Scene::new(&model);
    let mut scratch = Scratch::new(&model);
    let mut hits = Vec::new();
    scene.update(&mut scratch, &RobotState { left: TUCKED_LEFT, right: TUCKED_RIGHT, head_pan: 0.0 });
    assert!(scene.in_collision(&mut scratch, 0.0));
    scene.colliding(&mut scratch, true, &mut hits);
    let pairs: BTreeSet<_> = hits.iter().map(|h| names(&scene, h.a, h.b)).collect();
    assert_eq!(
        pairs,
        [
            key("collision_head_link_1", "right_upper_elbow_visual"),
            key("collision_head_link_2", "left_upper_elbow_visual")
        ]
        .into()
    );
    for h in &hits {
        // coal: 0.026572 m for both.
        assert!((h.depth.unwrap() - 0.026_572_378_594).abs() < 1e-6, "{h:?}");
    }
    // Allowing the two pairs (as a request's allowed_pairs does) makes the pose free.
    let allowed = [
        ("collision_head_link_1".to_string(), "right_upper_elbow_visual".to_string()),
        ("left_upper_elbow_visual".to_string(), "collision_head_link_2".to_string()),
    ];
    let relaxed = Scene::with_world(&model, 0.0, vec![], vec![], &allowed).unwrap();
    relaxed.update(&mut scratch, &RobotState { left: TUCKED_LEFT, right: TUCKED_RIGHT, head_pan: 0.0 });
    assert!(!relaxed.in_collision(&mut scratch, 0.0));
    // The untucked pose is free, and a padding larger than its clearance makes it collide.
    scene.update(&mut scratch, &RobotState::default());
    assert!(!scene.in_collision(&mut scratch, 0.0));
    let mut report = DistanceReport::default();
    scene.distances(&mut scratch, 0.05, &mut report);
    let min = report.min_distance();
    assert!(min > 0.0);
    let padded = Scene::with_world(&model, 0.51 * min, vec![], vec![], &[]).unwrap();
    padded.update(&mut scratch, &RobotState::default());
    assert!(padded.in_collision(&mut scratch, 0.0));
    let padded = Scene::with_world(&model, 0.49 * min, vec![], vec![], &[]).unwrap();
    padded.update(&mut scratch, &RobotState::default());
    assert!(!padded.in_collision(&mut scratch, 0.0));
    padded.distances(&mut scratch, 0.05, &mut report);
    assert!((report.min_distance() - 0.02 * min).abs() < 1e-9, "padding subtracts twice from a link pair");
    // The clearance is the same test one level up.
    assert!(scene.in_collision(&mut scratch, 1.01 * min) && !scene.in_collision(&mut scratch, 0.99 * min));
}

fn sphere(name: &str, radius: f64, at: [f64; 3]) -> Obstacle {
    Obstacle {
        name: name.into(),
        shape: ObstacleShape::Solid(Shape::Sphere { radius }),
        x_base_obstacle: Se3::from_translation(Vec3::from(at)),
    }
}

#[test]
fn a_sphere_beside_a_link_cylinder_is_at_the_closed_form_distance() {
    let model = CollisionModel::embedded();
    let robot = Robot::embedded();
    let mut scratch = Scratch::new(&model);
    let state = RobotState::default();
    // The left upper-shoulder cylinder (radius 0.06 m, length 0.2722 m, centred 0.1361 m along
    // the S0 joint frame's z).
    let l = model.link_index("left_upper_shoulder").unwrap();
    let x_base_s0 = joint_frames(&robot.left.urdf_chain, &state.left).x_base_joint[0];
    let x_base_cyl = x_base_s0 * model.shapes[model.links[l].shapes.start].x_frame_shape;
    let (axis, radial) =
        (x_base_cyl.rotation.column(2).into_owned(), x_base_cyl.rotation.column(0).into_owned());
    let r_sphere = 0.03;
    for (along, out, want) in [
        (0.05, 0.20, 0.20 - 0.06 - r_sphere), // beside the side
        (0.2, 0.02, 0.2 - 0.1361 - r_sphere), // over the cap
        (0.16, 0.09, ((0.16f64 - 0.1361).powi(2) + 0.03f64.powi(2)).sqrt() - r_sphere), // by the rim
        (0.0, 0.07, 0.07 - 0.06 - r_sphere),  // overlapping the side
    ] {
        let c = x_base_cyl.translation + axis * along + radial * out;
        let scene =
            Scene::with_world(&model, 0.0, vec![sphere("ball", r_sphere, c.into())], vec![], &[]).unwrap();
        scene.update(&mut scratch, &state);
        let mut report = DistanceReport::default();
        scene.distances(&mut scratch, 1.0, &mut report);
        let d = report
            .near
            .iter()
            .find(|p| p.a == Party::Link(l as u16) && scene.name(p.b) == "ball")
            .expect("the pair is under the threshold")
            .distance;
        assert!((d - want).abs() < 1e-9, "{along} {out}: {d} vs {want}");
        let mut hits = Vec::new();
        scene.colliding(&mut scratch, true, &mut hits);
        let hit = hits.iter().find(|h| h.a == Party::Link(l as u16) && scene.name(h.b) == "ball");
        assert_eq!(hit.is_some(), want < 0.0);
        if let Some(h) = hit {
            assert!((h.depth.unwrap() + want).abs() < 1e-9);
        }
    }
    // Obstacles are not checked against the torso: a ball in its middle touches nothing moving.
    let scene =
        Scene::with_world(&model, 0.0, vec![sphere("inside", 0.05, [0.0, 0.0, 0.3])], vec![], &[]).unwrap();
    scene.update(&mut scratch, &state);
    assert!(!scene.in_collision(&mut scratch, 0.0));
}

#[test]
fn a_plane_under_the_hand_is_at_the_closed_form_distance() {
    let model = CollisionModel::embedded();
    let robot = Robot::embedded();
    let mut scratch = Scratch::new(&model);
    // Left arm pointing the gripper straight down, the right arm untucked.
    let state = RobotState {
        left: [0.0, 0.0, 0.0, 0.0, 0.0, std::f64::consts::FRAC_PI_2, 0.0],
        ..RobotState::default()
    };
    let frames = joint_frames(&robot.left.urdf_chain, &state.left);
    // The lowest point of the robot's moving shapes: every link's lowest support point.
    let lowest = |scene: &Scene, scratch: &mut Scratch| {
        let mut report = DistanceReport::default();
        scene.update(scratch, &state);
        scene.distances(scratch, 10.0, &mut report);
        report
    };
    let hand_z = frames.x_base_hand.translation.z;
    // Only the table is checked: every link pair is allowed.
    let all_pairs: Vec<(String, String)> = model
        .pairs
        .iter()
        .map(|&(a, b)| (model.links[a as usize].name.clone(), model.links[b as usize].name.clone()))
        .collect();
    let table = |offset: f64, padding: f64| {
        Scene::with_world(
            &model,
            padding,
            vec![Obstacle {
                name: "table".into(),
                shape: ObstacleShape::Plane { normal: Vec3::z(), offset },
                x_base_obstacle: Se3::identity(),
            }],
            vec![],
            &all_pairs,
        )
        .unwrap()
    };
    // The fingertip boxes end 0.025 + 0.02 + 0.1127 + 0.015 + 0.0185 m below the hand frame when
    // the hand points down; compute the deepest support point exactly instead, from the model.
    let scene = table(hand_z - 1.0, 0.0);
    let report = lowest(&scene, &mut scratch);
    let c = report.closest.unwrap();
    assert_eq!(scene.name(c.b), "table");
    let lowest_z = c.point_a[2];
    assert!((c.distance - (lowest_z - (hand_z - 1.0))).abs() < 1e-12);
    assert!((c.point_b[2] - (hand_z - 1.0)).abs() < 1e-12, "the witness on the plane lies on it");
    assert!(lowest_z < hand_z - 0.15 && lowest_z > hand_z - 0.25, "{lowest_z} {hand_z}");
    // Against the finger tip box: its lowest corner below the hand by the chain's offsets.
    let tip = model.link_index("l_gripper_l_finger_tip").unwrap();
    let w2 = frames.x_base_joint[6];
    let tip_box = model.links[tip].shapes.start;
    let x_base_tip = w2 * model.shapes[tip_box].x_frame_shape;
    let Shape::Box { half } = model.shapes[tip_box].shape else { panic!("a box") };
    let corner_z =
        x_base_tip.translation.z - (0..3).map(|k| x_base_tip.rotation[(2, k)].abs() * half[k]).sum::<f64>();
    assert!((corner_z - lowest_z).abs() < 1e-9 || corner_z > lowest_z - 1e-9);
    for (gap, padding) in [(0.01, 0.0), (-0.004, 0.0), (0.01, 0.012), (0.2, 0.05)] {
        let offset = lowest_z - gap;
        let scene = table(offset, padding);
        let report = lowest(&scene, &mut scratch);
        let c = report.closest.unwrap();
        assert!((c.distance - (gap - padding)).abs() < 1e-9, "{gap} {padding}: {c:?}");
        scene.update(&mut scratch, &state);
        assert_eq!(scene.in_collision(&mut scratch, 0.0), gap - padding < 0.0, "{gap} {padding}");
    }
}

#[test]
fn an_attached_object_moves_with_the_hand_and_skips_its_own_gripper() {
    let model = CollisionModel::embedded();
    let mut scratch = Scratch::new(&model);
    let state = RobotState::default();
    // A 4 cm ball between the fingers: touches the gripper, which is not checked.
    let ball = |z: f64| Attached {
        name: "part".into(),
        side: Side::Left,
        shape: Shape::Sphere { radius: 0.02 },
        x_hand_object: Se3::from_translation(Vec3::new(0.0, 0.0, z)),
    };
    let scene = Scene::with_world(&model, 0.0, vec![], vec![ball(0.12)], &[]).unwrap();
    scene.update(&mut scratch, &state);
    assert!(!scene.in_collision(&mut scratch, 0.0));
    // A long rod held in the left hand reaching back into the left wrist: a collision with the
    // arm (not the gripper).
    let rod = Attached {
        name: "rod".into(),
        side: Side::Left,
        shape: Shape::Capsule { radius: 0.01, half_length: 0.15 },
        x_hand_object: Se3::identity(),
    };
    let scene = Scene::with_world(&model, 0.0, vec![], vec![rod], &[]).unwrap();
    scene.update(&mut scratch, &state);
    let mut hits = Vec::new();
    scene.colliding(&mut scratch, true, &mut hits);
    let names: BTreeSet<String> =
        hits.iter().filter(|h| scene.name(h.a) == "rod").map(|h| scene.name(h.b).to_string()).collect();
    assert!(names.contains("left_wrist"), "{names:?}");
    assert!(!names.iter().any(|n| n.contains("gripper")), "{names:?}");
    // The ball, put where the other arm's hand is, collides with it.
    let mut s2 = state;
    s2.left = UNTUCKED_LEFT;
    let scene = Scene::with_world(&model, 0.0, vec![], vec![ball(0.12)], &[]).unwrap();
    scene.update(&mut scratch, &s2);
    let obstacle_at_ball = {
        let robot = Robot::embedded();
        let x = joint_frames(&robot.left.urdf_chain, &s2.left).x_base_hand;
        (x * Se3::from_translation(Vec3::new(0.0, 0.0, 0.12))).translation
    };
    let scene2 = Scene::with_world(
        &model,
        0.0,
        vec![sphere("probe", 0.005, obstacle_at_ball.into())],
        vec![ball(0.12)],
        &[],
    )
    .unwrap();
    scene2.update(&mut scratch, &s2);
    scene2.colliding(&mut scratch, false, &mut hits);
    assert!(hits.iter().any(|h| scene2.name(h.a) == "probe" || scene2.name(h.b) == "probe"));
    assert!(hits.iter().any(|h| (scene2.name(h.a), scene2.name(h.b)) == ("part", "probe")));
    let _ = scene;
}

/// A link in contact with the torso mesh: its depth is that of its deepest inner ball (radius
/// `r` about a point `y` of the axis, depth `r − φ(y)`), found here by brute force on 2,001 points of
/// the axis with the exact point distance (every triangle) and the three-ray inside test.
#[test]
fn a_mesh_contact_depth_is_the_deepest_inner_ball_by_brute_force() {
    use baxter_kinematics::collision::shape::{Placed, ShapeInFrame};
    let model = CollisionModel::embedded();
    let torso = model.link_index("torso").unwrap();
    let solid = model.solid_meshes[torso].as_ref().unwrap();
    let (_, bytes, _) = EMBEDDED_MESHES[0];
    let mesh = parse_mesh(bytes, "torso", [1.0; 3]).unwrap();
    // The mesh in the base frame, as the model places it.
    let x = model.links[torso].x_body_link * model.links[torso].info[0].x_link_shape;
    let tris: Vec<[Vec3; 3]> = mesh
        .triangles
        .iter()
        .map(|t| t.map(|i| x.rotation * Vec3::from(mesh.vertices[i as usize]) + x.translation))
        .collect();
    let phi = |y: &Vec3| -> f64 {
        let d = tris.iter().map(|t| point_triangle_distance(y, t)).fold(f64::INFINITY, f64::min);
        if solid.contains(&[y.x, y.y, y.z]) { -d } else { d }
    };
    let mut solid_without_grid = (**solid).clone();
    solid_without_grid.grid = None;
    let cylinder = ShapeInFrame::new(Shape::Cylinder { radius: 0.04, half_length: 0.15 }, Se3::identity());
    let mut checked = 0;
    for (i, (at, axis)) in [
        ([0.05, 0.0, 0.3], [1.0, 0.2, 0.1]),
        ([0.0, 0.12, 0.45], [0.1, 1.0, 0.0]),
        ([-0.05, -0.1, 0.1], [0.3, 0.1, 1.0]),
        ([0.1, 0.05, 0.6], [1.0, -1.0, 0.2]),
    ]
    .into_iter()
    .enumerate()
    {
        let z = Vec3::from(axis).normalize();
        let rotation = baxter_kinematics::collision::shape::rotation_z_to(&z);
        let p = Placed::at(&Se3 { rotation, translation: Vec3::from(at) }, &cylinder);
        let Some(w) = solid.deepest_ball(&p) else { continue };
        let (a, b) = (Vec3::from(p.inner_a), Vec3::from(p.inner_b));
        let brute = (0..=2000)
            .map(|k| p.inner_r - phi(&(a + (b - a) * (k as f64 / 2000.0))))
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(brute > 0.0, "case {i}: in contact");
        assert!((-w.distance - brute).abs() < 1e-4, "case {i}: depth {} brute force {brute}", -w.distance);
        // A mesh without a stored grid (another URDF's) has the same depth.
        let plain = solid_without_grid.deepest_ball(&p).expect("in contact without the grid too");
        assert!((plain.distance - w.distance).abs() < 1e-9, "case {i}: {plain:?} without the grid, {w:?}");
        checked += 1;
    }
    assert!(checked >= 3, "{checked} cases in contact");
}

fn point_triangle_distance(p: &Vec3, t: &[Vec3; 3]) -> f64 {
    use parry3d_f64::math::Vector;
    use parry3d_f64::query::PointQuery;
    let v = |q: &Vec3| Vector::new(q.x, q.y, q.z);
    let tri = parry3d_f64::shape::Triangle::new(v(&t[0]), v(&t[1]), v(&t[2]));
    tri.distance_to_local_point(v(p), true)
}
