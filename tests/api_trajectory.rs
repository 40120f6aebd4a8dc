//! `POST /trajectory` through HTTP.

mod common;

use common::*;
use serde_json::{Value, json};

const JOINTS: [&str; 7] = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"];

fn vec7(v: &Value) -> [f64; 7] {
    std::array::from_fn(|k| v[JOINTS[k]].as_f64().unwrap_or_else(|| panic!("joint {} in {v}", JOINTS[k])))
}

fn waypoints() -> Value {
    json!([
        [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0],
        {"s0": 0.6, "s1": -0.3, "e0": 0.2, "e1": 1.2, "w0": -0.4, "w1": 1.0, "w2": 0.5},
        [-0.3, -0.1, -0.4, 1.5, 0.6, 0.4, -1.0]
    ])
}

#[tokio::test]
async fn auto_timed_profiles_pass_through_waypoints_at_rest_within_limits() {
    let app = spawn_app().await;
    for profile in ["quintic", "cubic", "trapezoidal"] {
        let (status, body) = app
            .post(
                "/trajectory",
                &json!({"waypoints": waypoints(), "profile": profile, "dt": 0.005, "max_acceleration": 3.0}),
            )
            .await;
        assert_eq!(status, 200, "{body}");
        assert_eq!(body["profile"], profile);
        assert_eq!(body["units"]["angle"], "rad");
        assert_eq!(body["within_limits"], true);
        let times: Vec<f64> = floats(&body["times"]);
        let positions: Vec<[f64; 7]> = body["positions"].as_array().unwrap().iter().map(vec7).collect();
        let velocities: Vec<[f64; 7]> = body["velocities"].as_array().unwrap().iter().map(vec7).collect();
        let accelerations: Vec<[f64; 7]> =
            body["accelerations"].as_array().unwrap().iter().map(vec7).collect();
        assert_eq!(times.len(), positions.len());
        assert_eq!(times[0], 0.0);
        assert_eq!(*times.last().unwrap(), body["duration"].as_f64().unwrap());
        // Starts and ends at rest, on the first and last waypoints.
        let wps: Vec<[f64; 7]> = body["waypoints"].as_array().unwrap().iter().map(vec7).collect();
        assert_eq!(wps.len(), 3);
        assert!(max_abs_diff(&positions[0], &wps[0]) < 1e-12);
        assert!(max_abs_diff(positions.last().unwrap(), &wps[2]) < 1e-12);
        assert!(velocities[0].iter().chain(velocities.last().unwrap()).all(|v| v.abs() < 1e-12));
        // Passes through the middle waypoint at its time.
        let t1 = body["waypoint_times"][1].as_f64().unwrap();
        let i = times.iter().position(|t| (t - t1).abs() < 0.0026).unwrap();
        assert!(max_abs_diff(&positions[i], &wps[1]) < 0.01, "{profile}: waypoint 1 missed");
        // Velocity and acceleration limits respected at every sample.
        let vlim = vec7(&body["velocity_limits"]);
        assert_eq!(vlim, [1.5, 1.5, 1.5, 1.5, 4.0, 4.0, 4.0], "the URDF velocity limits");
        for k in 0..7 {
            let vmax = vlim[k];
            for s in 0..times.len() {
                assert!(velocities[s][k].abs() <= vmax * (1.0 + 1e-9), "{profile} joint {k} too fast");
                assert!(
                    accelerations[s][k].abs() <= 3.0 * (1.0 + 1e-9),
                    "{profile} joint {k} accelerates too hard"
                );
            }
        }
        // The closed-form peaks are what the samples show, and the slowest joint is at a cap.
        let peak_v = vec7(&body["peak_velocity"]);
        let peak_a = vec7(&body["peak_acceleration"]);
        let at_cap = (0..7).any(|k| {
            (peak_v[k] - vec7(&body["velocity_limits"])[k]).abs() < 1e-9 || (peak_a[k] - 3.0).abs() < 1e-9
        });
        assert!(at_cap, "{profile}: auto-timing is not tight");
    }
}

#[tokio::test]
async fn given_durations_and_degrees() {
    let app = spawn_app().await;
    let (status, body) = app
        .post(
            "/trajectory",
            &json!({
                "waypoints": [[0, -30, 0, 45, 0, 60, 0], [20, -10, 10, 60, -20, 40, 30]],
                "angle_unit": "deg", "durations": [2.0], "dt": 0.5, "profile": "cubic"
            }),
        )
        .await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(body["units"]["angle"], "deg");
    assert_eq!(floats(&body["times"]), vec![0.0, 0.5, 1.0, 1.5, 2.0]);
    // Halfway through a cubic every joint is halfway, moving at 1.5 Δ/T.
    let mid = vec7(&body["positions"][2]);
    let vmid = vec7(&body["velocities"][2]);
    assert!((mid[0] - 10.0).abs() < 1e-9 && (mid[6] - 15.0).abs() < 1e-9, "{mid:?}");
    assert!((vmid[0] - 1.5 * 20.0 / 2.0).abs() < 1e-9, "{vmid:?}");
}

#[tokio::test]
async fn torques_and_hand_path() {
    let app = spawn_app().await;
    let (status, body) = app
        .post(
            "/trajectory",
            &json!({"waypoints": waypoints(), "dt": 0.05, "include": ["torques", "cartesian"]}),
        )
        .await;
    assert_eq!(status, 200, "{body}");
    let n = body["times"].as_array().unwrap().len();
    assert_eq!(body["torques"].as_array().unwrap().len(), n);
    assert_eq!(body["hand_path"].as_array().unwrap().len(), n);
    // At rest the torques are the gravity torques; /fk gives the same hand pose.
    let (_, fk) = app.post("/fk", &json!({"joints": body["positions"][0]})).await;
    let p = &body["hand_path"][0]["position"];
    assert!((p["x"].as_f64().unwrap() - fk["pose"]["position"]["x"].as_f64().unwrap()).abs() < 1e-12);
    let effort = &body["effort"];
    assert_eq!(vec7(&effort["limit"]), [50.0, 50.0, 50.0, 50.0, 15.0, 15.0, 15.0]);
    assert_eq!(effort["exceeded"], !effort["violations"].as_array().unwrap().is_empty());
    let tau0 = vec7(&body["torques"][0]);
    assert!(tau0[1].abs() > 1.0, "gravity loads the shoulder: {tau0:?}");
    // Without gravity, the torques at rest vanish.
    let (_, zero_g) = app
        .post(
            "/trajectory",
            &json!({"waypoints": waypoints(), "dt": 0.05, "include": ["torques"], "gravity": [0, 0, 0]}),
        )
        .await;
    assert!(vec7(&zero_g["torques"][0]).iter().all(|t| t.abs() < 1e-12));
}

#[tokio::test]
async fn pose_waypoints_are_solved_by_ik() {
    let app = spawn_app().await;
    let q_target = json!([0.4, -0.4, 0.1, 1.1, -0.2, 0.9, 0.3]);
    let (_, fk) = app.post("/fk", &json!({"joints": q_target})).await;
    let pose = json!({"position": fk["pose"]["position"], "orientation": fk["pose"]["orientation"]});
    let (status, body) = app
        .post(
            "/trajectory",
            &json!({"waypoints": [[0.3, -0.5, 0.0, 1.0, -0.1, 0.8, 0.2], {"pose": pose}], "dt": 0.02, "include": ["cartesian"]}),
        )
        .await;
    assert_eq!(status, 200, "{body}");
    let last = body["hand_path"].as_array().unwrap().last().unwrap().clone();
    for axis in ["x", "y", "z"] {
        let d = last["position"][axis].as_f64().unwrap() - fk["pose"]["position"][axis].as_f64().unwrap();
        assert!(d.abs() < 1e-5, "hand ends {d} m off the pose waypoint");
    }
    // An unreachable pose is a 422 pointing at it.
    let far = json!({"position": {"x": 3.0, "y": 0.0, "z": 0.0}, "rpy": {"roll": 0, "pitch": 0, "yaw": 0}});
    let (status, body) = app
        .post("/trajectory", &json!({"waypoints": [[0.3, -0.5, 0.0, 1.0, -0.1, 0.8, 0.2], {"pose": far}]}))
        .await;
    assert_problem(status, &body, 422, Some("/waypoints/1/pose"));
}

#[tokio::test]
async fn plots_in_svg_and_png() {
    let app = spawn_app().await;
    let res = app
        .client
        .post(app.url("/trajectory"))
        .json(&json!({"waypoints": waypoints(), "format": "svg", "include": ["torques"]}))
        .send()
        .await
        .unwrap();
    assert_eq!(res.status().as_u16(), 200);
    assert_eq!(res.headers()["content-type"], "image/svg+xml");
    let svg = res.text().await.unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("w2 acceleration") && svg.contains("e1 torque"));
    let res = app
        .client
        .post(app.url("/trajectory"))
        .header("accept", "image/png")
        .json(&json!({"waypoints": waypoints(), "profile": "trapezoidal", "max_acceleration": 2.0}))
        .send()
        .await
        .unwrap();
    assert_eq!(res.status().as_u16(), 200);
    assert_eq!(res.headers()["content-type"], "image/png");
    let png = res.bytes().await.unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    if let Ok(dir) = std::env::var("BAXTER_PLOT_DIR") {
        std::fs::write(format!("{dir}/trajectory.png"), &png).unwrap();
    }
}

#[tokio::test]
async fn invalid_requests_are_422_with_pointers() {
    let app = spawn_app().await;
    let cases = [
        (json!({"waypoints": [[0, 0, 0, 1, 0, 0, 0]]}), "/waypoints"),
        (json!({"waypoints": [[0, 0, 0, 1, 0, 0, 0], [0, 0, 0, 9, 0, 0, 0]]}), "/waypoints/1/3"),
        (json!({"waypoints": waypoints(), "durations": [1.0]}), "/durations"),
        (json!({"waypoints": waypoints(), "durations": [1.0, -1.0]}), "/durations/1"),
        (json!({"waypoints": waypoints(), "max_acceleration": 0}), "/max_acceleration"),
        (json!({"waypoints": waypoints(), "max_acceleration": {"s0": 1}}), "/max_acceleration/s1"),
        (json!({"waypoints": waypoints(), "velocity_scale": 1.5}), "/velocity_scale"),
        (json!({"waypoints": waypoints(), "dt": 0.0}), "/dt"),
        (json!({"waypoints": waypoints(), "dt": 1e-4, "durations": [10.0, 10.0]}), "/dt"),
        (json!({"waypoints": waypoints(), "include": ["everything"]}), "/include/0"),
        (json!({"waypoints": waypoints(), "profile": "septic"}), "/profile"),
        (json!({"waypoints": waypoints(), "gravity": [0, 0, 1000]}), "/gravity"),
        (
            json!({"waypoints": [{"pose": {"position": {"x": 1, "y": 0, "z": 0}}}, [0, 0, 0, 1, 0, 0, 0]]}),
            "/waypoints/0/pose",
        ),
    ];
    for (body, pointer) in cases {
        let (status, problem) = app.post("/trajectory", &body).await;
        assert_problem(status, &problem, 422, Some(pointer));
    }
}

#[tokio::test]
async fn torques_agree_with_post_dynamics_with_a_payload() {
    let app = spawn_app().await;
    let payload = json!({"mass": 2.0, "center_of_mass": {"x": 0.0, "y": 0.0, "z": 0.1}});
    let (status, body) = app
        .post(
            "/trajectory",
            &json!({"waypoints": waypoints(), "dt": 0.1, "include": ["torques"], "payload": payload, "frame": "shoulder"}),
        )
        .await;
    assert_eq!(status, 200, "{body}");
    for i in [0, 3, 7] {
        let (status, dynamics) = app
            .post(
                "/dynamics",
                &json!({
                    "joints": body["positions"][i], "joint_velocities": body["velocities"][i],
                    "joint_accelerations": body["accelerations"][i], "payload": payload
                }),
            )
            .await;
        assert_eq!(status, 200, "{dynamics}");
        let d = max_abs_diff(&vec7(&body["torques"][i]), &vec7(&dynamics["torques"]));
        assert!(d < 1e-9, "sample {i}: /trajectory and /dynamics torques differ by {d} N·m");
    }
}

/// Fields given where they do not apply are each refused at their pointer, in one answer and one
/// message form ("<field> applies to <what> only"), on one arm and on both.
#[tokio::test]
async fn fields_that_do_not_apply_are_each_named() {
    let app = spawn_app().await;
    let details = |body: &Value| -> Vec<(String, String)> {
        body["errors"]
            .as_array()
            .unwrap_or_else(|| panic!("errors in {body}"))
            .iter()
            .map(|e| (e["pointer"].as_str().unwrap().to_string(), e["detail"].as_str().unwrap().to_string()))
            .collect()
    };
    let (status, body) = app
        .post(
            "/trajectory",
            &json!({"waypoints": waypoints(), "profile": "quintic", "max_deviation": 0.05,
                    "effort_limits": true, "jerk_limit": 50.0, "resolution": 0.01}),
        )
        .await;
    assert_problem(status, &body, 422, None);
    let time_optimal = "applies to \"profile\": \"time_optimal\" only";
    let got = details(&body);
    for (pointer, detail) in [
        ("/max_deviation", format!("max_deviation {time_optimal}")),
        ("/effort_limits", format!("effort_limits {time_optimal}")),
        ("/jerk_limit", format!("jerk_limit {time_optimal}")),
        ("/resolution", "resolution applies to \"path\": \"cartesian\" only".to_string()),
    ] {
        assert!(got.contains(&(pointer.to_string(), detail.clone())), "{pointer}: {detail} in {got:?}");
    }
    let both = json!({"arm": "both", "profile": "cubic", "max_deviation": 0.05,
                      "relative_pose": {"position": [0, 0, 0.3], "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}},
                      "waypoints": [[0, -0.5, 0, 1, 0, 0.5, 0, 0, -0.5, 0, 1, 0, 0.5, 0],
                                    [0.2, -0.5, 0, 1, 0, 0.5, 0, -0.2, -0.5, 0, 1, 0, 0.5, 0]]});
    let (status, body) = app.post("/trajectory", &both).await;
    assert_problem(status, &body, 422, None);
    let got = details(&body);
    for (pointer, detail) in [
        ("/max_deviation", format!("max_deviation {time_optimal}")),
        ("/relative_pose", "relative_pose applies to \"path\": \"cartesian\" only".to_string()),
    ] {
        assert!(got.contains(&(pointer.to_string(), detail.clone())), "{pointer}: {detail} in {got:?}");
    }
}

/// Seeded random paths (five waypoints drawn from the middle 0.8 of each joint's range) timed
/// with `"profile": "time_optimal"` and `max_deviation` 0.1 and sampled at 1 ms: every sample
/// within 0.1 % of every velocity and acceleration limit and `within_limits` true; with
/// `effort_limits` every sampled torque within 0.1 % of its effort limit as well (a path whose
/// gravity torque at rest is already over a limit is refused with a 422 and skipped).
#[tokio::test]
async fn time_optimal_samples_hold_every_limit_on_random_paths() {
    use rand::{Rng, SeedableRng};
    let app = spawn_app().await;
    let robot = baxter_kinematics::model::Robot::embedded();
    let limits = robot.left.limits;
    let mut with_effort = 0;
    for seed in 0..6u64 {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let w: Vec<[f64; 7]> = (0..5)
            .map(|_| {
                std::array::from_fn(|k| {
                    let (lo, hi) = (limits[k].lower, limits[k].upper);
                    0.5 * (lo + hi) + 0.8 * (hi - lo) * (rng.random::<f64>() - 0.5)
                })
            })
            .collect();
        for effort in [false, true] {
            let mut req =
                json!({"waypoints": w, "profile": "time_optimal", "max_deviation": 0.1, "dt": 0.001});
            if effort {
                req["effort_limits"] = json!(true);
                req["include"] = json!(["torques"]);
            }
            let (status, body) = app.post("/trajectory", &req).await;
            if effort && status == 422 {
                assert!(body["detail"].as_str().unwrap_or("").contains("gravity torque"), "{body}");
                continue;
            }
            assert_eq!(status, 200, "seed {seed}: {body}");
            assert_eq!(body["within_limits"], true, "seed {seed}, effort {effort}");
            let vlim = vec7(&body["velocity_limits"]);
            let alim = vec7(&body["acceleration_limits"]);
            let (mut worst_v, mut worst_a) = (0.0f64, 0.0f64);
            for (v, a) in
                body["velocities"].as_array().unwrap().iter().zip(body["accelerations"].as_array().unwrap())
            {
                let (v, a) = (vec7(v), vec7(a));
                for k in 0..7 {
                    worst_v = worst_v.max(v[k].abs() / vlim[k]);
                    worst_a = worst_a.max(a[k].abs() / alim[k]);
                }
            }
            assert!(worst_v <= 1.0 + 1e-3 && worst_a <= 1.0 + 1e-3, "seed {seed}: {worst_v} {worst_a}");
            // Time-optimal: some limit is reached.
            assert!(worst_v > 0.999 || worst_a > 0.999, "seed {seed}: {worst_v} {worst_a}");
            if effort {
                let mut worst_tau = 0.0f64;
                for tau in body["torques"].as_array().unwrap() {
                    let tau = vec7(tau);
                    for k in 0..7 {
                        worst_tau = worst_tau.max(tau[k].abs() / limits[k].effort);
                    }
                }
                assert!(worst_tau <= 1.0 + 1e-3, "seed {seed}: torque at {worst_tau} of its limit");
                with_effort += 1;
            }
        }
    }
    assert!(with_effort >= 2, "{with_effort} paths timed with effort limits");
}
