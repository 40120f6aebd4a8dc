//! Timing of `POST /calibrate`: 150 synthetic measurements (seeded) of the left arm perturbed by
//! up to 2 mrad and 1 mm with 0.1 mm of noise, every length and angle unknown and the point
//! estimated. Prints the median time of the fit in process and of the request over HTTP (a
//! server on a loopback port in this process), and writes the request to `--out` so that
//! `scripts/calibrate_scipy.py` fits the very same data.
//!
//!     cargo run --release --example calibrate_bench -- [--rounds 30] [--out target/calibrate_bench.json]

use std::time::Instant;

use baxter_kinematics::api::{AppState, ServiceLimits, app};
use baxter_kinematics::calibration::synthetic::{Source, measure, perturbed};
use baxter_kinematics::calibration::{Geometry, LossChoice, ParameterSet, Problem, calibrate};
use baxter_kinematics::math::{Se3, Vec3};
use baxter_kinematics::model::{JointVector, KinematicModel, Robot, Side};
use serde_json::json;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

#[tokio::main(flavor = "multi_thread", worker_threads = 2)]
async fn main() {
    let mut rounds = 30usize;
    let mut out = "target/calibrate_bench.json".to_string();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--rounds" => rounds = args.next().and_then(|v| v.parse().ok()).expect("--rounds N"),
            "--out" => out = args.next().expect("--out FILE"),
            _ => {}
        }
    }
    let robot = Robot::embedded();
    let arm = robot.arm(Side::Left).clone();
    let mut src = Source::new(2026);
    let nominal = Geometry::of_arm(&arm, KinematicModel::Urdf);
    let truth = perturbed(&nominal, &mut src, 2e-3, 1e-3, true);
    let point = Vec3::new(0.012, -0.018, 0.065);
    let poses: Vec<JointVector> = (0..250).map(|_| src.pose(&arm.limits, 0.8)).collect();
    let data = measure(&truth, &point, &Se3::identity(), &poses[..150], 1e-4, &mut src);
    let test = measure(&truth, &point, &Se3::identity(), &poses[150..], 0.0, &mut src);
    let measurements: Vec<_> = data
        .iter()
        .map(|m| json!({"joints": m.q, "position": {"x": m.p_frame_point.x, "y": m.p_frame_point.y, "z": m.p_frame_point.z}}))
        .collect();
    let held_out: Vec<_> = test
        .iter()
        .map(|m| json!({"joints": m.q, "position": {"x": m.p_frame_point.x, "y": m.p_frame_point.y, "z": m.p_frame_point.z}}))
        .collect();
    let request = json!({"arm": "left", "parameters": ["kinematic"], "measurements": measurements});
    let body = serde_json::to_vec(&request).expect("json");
    let mut file = json!({"request": request, "held_out": held_out, "nominal": {
        "x_base_mount": nominal.x_base_mount.to_matrix4().transpose().as_slice(),
        "x_parent_joint": nominal.x_parent_joint.iter().map(|x| x.to_matrix4().transpose().as_slice().to_vec()).collect::<Vec<_>>(),
        "x_w2_hand": nominal.x_w2_hand.to_matrix4().transpose().as_slice(),
    }});

    // In process.
    let problem = Problem {
        nominal,
        point: None,
        set: ParameterSet { kinematic: true, point: true, ..Default::default() },
        loss: LossChoice::Squared,
        data: &data,
        limits: arm.limits,
        max_iterations: 50,
    };
    let mut core = Vec::new();
    let mut outcome = None;
    for _ in 0..rounds {
        let t = Instant::now();
        outcome = Some(calibrate(&problem).expect("fit"));
        core.push(t.elapsed().as_secs_f64() * 1e3);
    }
    let o = outcome.expect("one round");
    file["estimated"] = o.fit.params.iter().map(|p| p.name()).collect();
    std::fs::write(&out, serde_json::to_vec(&file).expect("json")).expect("write --out");
    let rms = |e: &baxter_kinematics::calibration::Estimate| {
        let r = baxter_kinematics::calibration::residuals(e, &test);
        (r.iter().map(|v| v.norm_squared()).sum::<f64>() / r.len() as f64).sqrt()
    };

    // Over HTTP.
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.expect("bind");
    let addr = listener.local_addr().expect("addr");
    let router = app(AppState::new(Robot::embedded(), ServiceLimits::default()));
    tokio::spawn(async move { axum::serve(listener, router).await.expect("serve") });
    let client = reqwest::Client::new();
    let url = format!("http://{addr}/calibrate");
    let mut http = Vec::new();
    for i in 0..rounds + 3 {
        let t = Instant::now();
        let res = client
            .post(&url)
            .header("content-type", "application/json")
            .body(body.clone())
            .send()
            .await
            .expect("request");
        assert_eq!(res.status().as_u16(), 200);
        let _ = res.bytes().await.expect("body");
        if i >= 3 {
            http.push(t.elapsed().as_secs_f64() * 1e3);
        }
    }
    println!(
        "measurements: {}, parameters estimated: {}, iterations: {}",
        data.len(),
        o.fit.params.len(),
        o.fit.iterations
    );
    println!(
        "held-out RMS error: nominal {:.4} mm, calibrated {:.4} mm (100 poses, true positions)",
        rms(&o.start) * 1e3,
        rms(&o.fit.estimate) * 1e3
    );
    println!("fit in process: median {:.2} ms over {rounds} rounds", median(core));
    println!("POST /calibrate over HTTP: median {:.2} ms over {rounds} rounds", median(http));
    println!("data for scripts/calibrate_scipy.py: {out}");
}
