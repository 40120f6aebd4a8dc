//! Rigid-body and point-mass dynamics against the reference vectors (Pinocchio 4.1.0) and
//! against each other.

mod common;

use baxter_kinematics::dynamics::{
    DynamicsModel, JointMatrix, MassPlacement, Payload, PointMassModel, aba, coriolis_matrix,
    coriolis_torques, gravity_torques, kinetic_energy, mass_matrix, nonlinear_effects, potential_energy,
    rnea,
};
use baxter_kinematics::math::{Mat3, Vec3};
use baxter_kinematics::model::{EMBEDDED_URDF, JointVector, N_JOINTS, Robot, Side, urdf};
use common::*;
use serde_json::Value;

const SIDES: [(Side, &str); 2] = [(Side::Left, "left"), (Side::Right, "right")];

/// Largest of `|a − b| / max(1, |b|)`.
fn rel_err(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter().zip(b).map(|(x, y)| (x - y).abs() / y.abs().max(1.0)).fold(0.0, f64::max)
}

fn flat(m: &JointMatrix) -> Vec<f64> {
    (0..N_JOINTS).flat_map(|r| (0..N_JOINTS).map(move |c| m[(r, c)])).collect()
}

fn flat_ref(v: &Value) -> Vec<f64> {
    matrix(v).into_iter().flatten().collect()
}

fn mat_vec(m: &JointMatrix, v: &JointVector) -> JointVector {
    std::array::from_fn(|i| (0..N_JOINTS).map(|j| m[(i, j)] * v[j]).sum())
}

#[test]
fn every_reference_sample_matches_for_both_arms() {
    let robot = Robot::embedded();
    let mut worst = [0.0f64; 8];
    for (side, name) in SIDES {
        let model = DynamicsModel::new(robot.arm(side));
        let reference = arm_reference(name);
        let samples = reference["samples"].as_array().unwrap();
        assert_eq!(samples.len(), 200);
        for s in samples {
            let q = joints7(&s["q"]);
            let v = joints7(&s["qd"]);
            let a = joints7(&s["qdd"]);
            let tau_in = joints7(&s["tau_in"]);
            let errs = [
                rel_err(&rnea(&model, &q, &v, &a), &floats(&s["tau_rnea"])),
                rel_err(&gravity_torques(&model, &q), &floats(&s["g"])),
                rel_err(&nonlinear_effects(&model, &q, &v), &floats(&s["nle"])),
                rel_err(&flat(&mass_matrix(&model, &q)), &flat_ref(&s["M"])),
                rel_err(&flat(&coriolis_matrix(&model, &q, &v)), &flat_ref(&s["C"])),
                rel_err(&aba(&model, &q, &v, &tau_in), &floats(&s["qdd_aba"])),
                rel_err(&[kinetic_energy(&model, &q, &v)], &[s["kinetic_energy"].as_f64().unwrap()]),
                rel_err(&[potential_energy(&model, &q)], &[s["potential_energy"].as_f64().unwrap()]),
            ];
            for (w, e) in worst.iter_mut().zip(errs) {
                *w = w.max(e);
            }
        }
    }
    eprintln!("worst relative errors [rnea, g, nle, M, C, aba, T, U]: {worst:?}");
    for (k, w) in worst.iter().enumerate() {
        assert!(*w < 1e-9, "quantity {k}: {w:e}");
    }
}

/// The embedded URDF with one link's `<inertial>` element replaced.
fn replace_inertial(text: &str, link: &str, inertial: &str) -> String {
    let start = text.find(&format!("<link name=\"{link}\">")).expect("link exists");
    let rel_open = text[start..].find("<inertial>").expect("link has an inertial");
    let rel_close = text[start..].find("</inertial>").expect("closed") + "</inertial>".len();
    format!("{}{}{}", &text[..start + rel_open], inertial, &text[start + rel_close..])
}

/// The embedded URDF with one joint's `<origin .../>` element replaced.
fn replace_joint_origin(text: &str, joint: &str, origin: &str) -> String {
    let start = text.find(&format!("<joint name=\"{joint}\"")).expect("joint exists");
    let rel_open = text[start..].find("<origin").expect("joint has an origin");
    let rel_close = rel_open + text[start + rel_open..].find("/>").expect("closed") + 2;
    format!("{}{}{}", &text[..start + rel_open], origin, &text[start + rel_close..])
}

/// `no_gripper`: the gripper base and endpoint reset to the upstream null-gripper values
/// (the reference README and `generate.py`).
fn no_gripper_urdf() -> String {
    let null = r#"<inertial><origin rpy="0 0 0" xyz="0 0 0"/><mass value="0.0001"/><inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/></inertial>"#;
    let mut text = EMBEDDED_URDF.to_string();
    for side in ["left", "right"] {
        text = replace_inertial(&text, &format!("{side}_gripper_base_link"), null);
        text = replace_inertial(&text, &format!("{side}_gripper"), null);
        text = replace_joint_origin(
            &text,
            &format!("{side}_endpoint"),
            r#"<origin rpy="0 0 0" xyz="0 0 0.025"/>"#,
        );
    }
    text
}

/// `fingers_locked`: the finger joints made fixed at q = 0, so the loader merges the fingers and
/// their tips into the W2 body.
fn fingers_locked_urdf() -> String {
    let mut text = EMBEDDED_URDF.to_string();
    for p in ["l", "r"] {
        for f in ["l", "r"] {
            let from = format!("<joint name=\"{p}_gripper_{f}_finger_joint\" type=\"prismatic\">");
            assert!(text.contains(&from));
            text =
                text.replace(&from, &format!("<joint name=\"{p}_gripper_{f}_finger_joint\" type=\"fixed\">"));
        }
    }
    text
}

fn check_variant(model: &DynamicsModel, arm_ref: &Value, main_samples: &[Value], what: &str) -> f64 {
    let bodies = arm_ref["model"]["bodies"].as_array().unwrap();
    let mass: f64 = bodies.iter().map(|b| b["mass"].as_f64().unwrap()).sum();
    assert!((model.total_mass() - mass).abs() < 1e-12, "{what}: total mass");
    let mut worst = 0.0f64;
    for s in arm_ref["samples"].as_array().unwrap() {
        let i = s["i"].as_u64().unwrap() as usize;
        let inputs = &main_samples[i];
        assert_eq!(inputs["i"].as_u64().unwrap() as usize, i);
        let q = joints7(&inputs["q"]);
        let v = joints7(&inputs["qd"]);
        let a = joints7(&inputs["qdd"]);
        let tau_in = joints7(&inputs["tau_in"]);
        worst = worst
            .max(rel_err(&rnea(model, &q, &v, &a), &floats(&s["tau_rnea"])))
            .max(rel_err(&gravity_torques(model, &q), &floats(&s["g"])))
            .max(rel_err(&flat(&mass_matrix(model, &q)), &flat_ref(&s["M"])))
            .max(rel_err(&aba(model, &q, &v, &tau_in), &floats(&s["qdd_aba"])))
            .max(rel_err(&[kinetic_energy(model, &q, &v)], &[s["kinetic_energy"].as_f64().unwrap()]));
    }
    assert!(worst < 1e-9, "{what}: {worst:e}");
    worst
}

#[test]
fn urdf_variants_match_the_variant_vectors() {
    let variants = vectors("baxter_dynamics_variants.json");
    let no_gripper = urdf::robot_from_urdf_str(&no_gripper_urdf(), "no_gripper").unwrap();
    let fingers = urdf::robot_from_urdf_str(&fingers_locked_urdf(), "fingers_locked").unwrap();
    for (side, name) in SIDES {
        let main = arm_reference(name);
        let samples = main["samples"].as_array().unwrap();
        let arms = &variants["arms"][name];
        let e1 = check_variant(
            &DynamicsModel::new(no_gripper.arm(side)),
            &arms["no_gripper"],
            samples,
            "no_gripper",
        );
        let e2 = check_variant(
            &DynamicsModel::new(fingers.arm(side)),
            &arms["fingers_locked"],
            samples,
            "fingers_locked",
        );
        eprintln!("{name}: no_gripper {e1:.1e}, fingers_locked {e2:.1e}");
    }
}

/// The fingers as a payload: the difference between the fingers-locked W2 body and the
/// primary one, expressed in the hand frame.
fn fingers_payload(robot: &Robot, fingers: &Robot, side: Side) -> Payload {
    let a = &robot.arm(side).bodies[6];
    let b = &fingers.arm(side).bodies[6];
    let m = b.mass - a.mass;
    let c = (b.com_in_joint * b.mass - a.com_in_joint * a.mass) / m;
    let about = |body: &baxter_kinematics::model::BodyInertia, p: &Vec3| {
        let d = body.com_in_joint - p;
        body.inertia_about_com + (Mat3::identity() * d.dot(&d) - d * d.transpose()) * body.mass
    };
    let i_c = about(b, &c) - about(a, &c);
    let x_hand_w2 = robot.arm(side).urdf_chain.x_w2_hand.inverse();
    let r = x_hand_w2.rotation;
    Payload {
        mass: m,
        com_in_hand: x_hand_w2.transform_point(&c),
        inertia_about_com: Some(r * ((i_c + i_c.transpose()) * 0.5) * r.transpose()),
    }
}

#[test]
fn fingers_locked_is_reached_through_a_payload() {
    let robot = Robot::embedded();
    let fingers = urdf::robot_from_urdf_str(&fingers_locked_urdf(), "fingers_locked").unwrap();
    let variants = vectors("baxter_dynamics_variants.json");
    for (side, name) in SIDES {
        let payload = fingers_payload(&robot, &fingers, side);
        assert!((payload.mass - 0.06).abs() < 1e-12);
        let model = DynamicsModel::new(robot.arm(side)).with_payload(&payload).unwrap();
        let main = arm_reference(name);
        check_variant(
            &model,
            &variants["arms"][name]["fingers_locked"],
            main["samples"].as_array().unwrap(),
            name,
        );
    }
}

fn states(n: usize) -> Vec<(JointVector, JointVector, JointVector)> {
    let reference = arm_reference("left");
    reference["samples"].as_array().unwrap()[..n]
        .iter()
        .map(|s| (joints7(&s["q"]), joints7(&s["qd"]), joints7(&s["qdd"])))
        .collect()
}

fn loaded_models() -> Vec<DynamicsModel> {
    let robot = Robot::embedded();
    let payload = Payload {
        mass: 1.2,
        com_in_hand: Vec3::new(0.01, -0.02, 0.08),
        inertia_about_com: Some(Mat3::new(3e-3, 2e-4, 0.0, 2e-4, 2e-3, 1e-4, 0.0, 1e-4, 1.5e-3)),
    };
    vec![
        DynamicsModel::new(&robot.left),
        DynamicsModel::new(&robot.right)
            .with_gravity(Vec3::new(1.0, -2.0, -9.0))
            .with_payload(&payload)
            .unwrap(),
    ]
}

#[test]
fn rnea_is_m_qdd_plus_c_qd_plus_g_and_aba_inverts_it() {
    for model in loaded_models() {
        for (q, v, a) in states(40) {
            let m = mass_matrix(&model, &q);
            let c = coriolis_matrix(&model, &q, &v);
            let g = gravity_torques(&model, &q);
            let ma = mat_vec(&m, &a);
            let cv = mat_vec(&c, &v);
            let tau = rnea(&model, &q, &v, &a);
            let sum: Vec<f64> = (0..N_JOINTS).map(|i| ma[i] + cv[i] + g[i]).collect();
            assert!(rel_err(&tau, &sum) < 1e-12);
            assert!(rel_err(&coriolis_torques(&model, &q, &v), &cv) < 1e-12);
            assert!(rel_err(&aba(&model, &q, &v, &tau), &a) < 1e-10);
        }
    }
}

#[test]
fn crba_columns_are_rnea_with_unit_accelerations() {
    for model in loaded_models() {
        let free = model.with_gravity(Vec3::zeros());
        for (q, _, _) in states(20) {
            let m = mass_matrix(&model, &q);
            for j in 0..N_JOINTS {
                let mut e = [0.0; N_JOINTS];
                e[j] = 1.0;
                let col = rnea(&free, &q, &[0.0; N_JOINTS], &e);
                for i in 0..N_JOINTS {
                    assert!((m[(i, j)] - col[i]).abs() < 1e-13, "M[{i}][{j}]");
                }
            }
        }
    }
}

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    for model in loaded_models() {
        for (q, _, _) in states(50) {
            let m = mass_matrix(&model, &q);
            assert_eq!(m, m.transpose());
            let eig = m.symmetric_eigenvalues();
            assert!(eig.min() > 1e-4, "{}", eig.min());
        }
    }
}

#[test]
fn m_dot_minus_two_c_is_skew_symmetric() {
    for model in loaded_models() {
        for (q, v, _) in states(20) {
            let h = 1e-6;
            let qp: JointVector = std::array::from_fn(|i| q[i] + h * v[i]);
            let qm: JointVector = std::array::from_fn(|i| q[i] - h * v[i]);
            let m_dot = (mass_matrix(&model, &qp) - mass_matrix(&model, &qm)) / (2.0 * h);
            let c = coriolis_matrix(&model, &q, &v);
            let s = m_dot - c * 2.0;
            assert!((s + s.transpose()).abs().max() < 1e-8);
            assert!((m_dot - c - c.transpose()).abs().max() < 1e-8);
        }
    }
}

#[test]
fn energy_changes_by_the_work_of_the_joint_torques() {
    // RK4 on (q, q̇, W) with Ẇ = q̇ᵀ τ(t): E(t) − E(0) must equal W(t).
    for model in loaded_models() {
        let tau_at = |t: f64, k: usize| 2.0 * (5.0 * t + k as f64).sin();
        let deriv = |t: f64, q: &JointVector, v: &JointVector| {
            // Gravity compensation plus a sinusoid, so the arm does not fall away.
            let g = gravity_torques(&model, q);
            let tau: JointVector = std::array::from_fn(|k| g[k] + tau_at(t, k));
            let a = aba(&model, q, v, &tau);
            let p: f64 = (0..N_JOINTS).map(|k| v[k] * tau[k]).sum();
            (a, p)
        };
        let energy =
            |q: &JointVector, v: &JointVector| kinetic_energy(&model, q, v) + potential_energy(&model, q);
        let (mut q, mut v, _) = states(1)[0];
        let e0 = energy(&q, &v);
        let mut work = 0.0;
        let dt = 2e-4;
        let mut t = 0.0;
        let step = |q: &JointVector, dq: &JointVector, s: f64| -> JointVector {
            std::array::from_fn(|k| q[k] + s * dq[k])
        };
        for _ in 0..1000 {
            let (a1, p1) = deriv(t, &q, &v);
            let (q2, v2) = (step(&q, &v, dt / 2.0), step(&v, &a1, dt / 2.0));
            let (a2, p2) = deriv(t + dt / 2.0, &q2, &v2);
            let (q3, v3) = (step(&q, &v2, dt / 2.0), step(&v, &a2, dt / 2.0));
            let (a3, p3) = deriv(t + dt / 2.0, &q3, &v3);
            let (q4, v4) = (step(&q, &v3, dt), step(&v, &a3, dt));
            let (a4, p4) = deriv(t + dt, &q4, &v4);
            let qn: JointVector =
                std::array::from_fn(|k| q[k] + dt / 6.0 * (v[k] + 2.0 * v2[k] + 2.0 * v3[k] + v4[k]));
            let vn: JointVector =
                std::array::from_fn(|k| v[k] + dt / 6.0 * (a1[k] + 2.0 * a2[k] + 2.0 * a3[k] + a4[k]));
            work += dt / 6.0 * (p1 + 2.0 * p2 + 2.0 * p3 + p4);
            q = qn;
            v = vn;
            t += dt;
        }
        let de = energy(&q, &v) - e0;
        eprintln!("ΔE {de} J, work {work} J, difference {:e}", de - work);
        assert!(work.abs() > 0.1, "the motion must do work: {work}");
        assert!((de - work).abs() < 1e-9 * (1.0 + work.abs()), "ΔE {de} vs W {work}");
    }
}

#[test]
fn zero_payload_changes_nothing() {
    let robot = Robot::embedded();
    let base = DynamicsModel::new(&robot.left);
    let p = Payload { mass: 0.0, com_in_hand: Vec3::new(0.1, 0.2, 0.3), inertia_about_com: None };
    assert_eq!(base.with_payload(&p).unwrap(), base);
}

#[test]
fn point_mass_gravity_equals_rigid_body_gravity_with_masses_at_the_centres() {
    let robot = Robot::embedded();
    let payload = Payload { mass: 0.7, com_in_hand: Vec3::new(0.0, 0.03, 0.06), inertia_about_com: None };
    for (side, _) in SIDES {
        for gravity in [Vec3::new(0.0, 0.0, -9.81), Vec3::new(2.0, -1.0, -9.0)] {
            for payload in [None, Some(&payload)] {
                let arm = robot.arm(side);
                let pm = PointMassModel::new(arm, MassPlacement::CenterOfMass, gravity, payload).unwrap();
                let mut rb = DynamicsModel::new(arm).with_gravity(gravity);
                if let Some(p) = payload {
                    rb = rb.with_payload(p).unwrap();
                }
                for (q, v, _) in states(30) {
                    let t = pm.terms(&q, &v);
                    assert!(rel_err(&t.gravity_torques, &gravity_torques(&rb, &q)) < 1e-12);
                    assert!((t.potential_energy - potential_energy(&rb, &q)).abs() < 1e-12);
                }
            }
        }
    }
}

/// Relative Frobenius distance `‖A − B‖ / ‖B‖`.
fn rel_frobenius(a: &JointMatrix, b: &JointMatrix) -> f64 {
    (a - b).norm() / b.norm()
}

#[test]
fn point_mass_mass_matrix_distance_from_the_rigid_body_one() {
    let robot = Robot::embedded();
    let g = Vec3::new(0.0, 0.0, -9.81);
    for (side, name) in SIDES {
        let arm = robot.arm(side);
        let rb = DynamicsModel::new(arm);
        let com = PointMassModel::new(arm, MassPlacement::CenterOfMass, g, None).unwrap();
        let end = PointMassModel::new(arm, MassPlacement::LinkEnd, g, None).unwrap();
        let reference = arm_reference(name);
        let (mut d_com, mut d_end) = (Vec::new(), Vec::new());
        for s in reference["samples"].as_array().unwrap() {
            let q = joints7(&s["q"]);
            let v = joints7(&s["qd"]);
            let m = mass_matrix(&rb, &q);
            d_com.push(rel_frobenius(&com.terms(&q, &v).mass_matrix, &m));
            d_end.push(rel_frobenius(&end.terms(&q, &v).mass_matrix, &m));
        }
        let stats = |d: &mut Vec<f64>| {
            d.sort_by(f64::total_cmp);
            (d[d.len() / 2], d[d.len() - 1])
        };
        let (com_median, com_max) = stats(&mut d_com);
        let (end_median, end_max) = stats(&mut d_end);
        eprintln!(
            "{name}: ‖M_pm − M_rb‖_F / ‖M_rb‖_F over 200 samples: centre of mass median {com_median:.3} max {com_max:.3}; link end median {end_median:.3} max {end_max:.3}"
        );
        // The point masses at the centres of mass miss only the links' own rotational inertia.
        assert!(com_max < 0.2, "{com_max}");
        assert!(end_median > com_median);
    }
}
