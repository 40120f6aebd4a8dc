//! `api::dispatch` (the compute path without axum's extractor, for streams) answers exactly as
//! the POST endpoints do: the same status and the same bytes, for valid, invalid and batch
//! bodies of every operation.

use axum::body::Body;
use axum::http::Request;
use baxter_kinematics::api::endpoint::Op;
use baxter_kinematics::api::{AppState, ServiceLimits, app, dispatch, dispatch_value};
use baxter_kinematics::model::Robot;
use serde_json::{Value, json};
use tower::ServiceExt;

fn bodies(op: Op) -> Vec<Value> {
    let q = json!([0.1, -0.5, 0.2, 1.2, -0.3, 0.8, 0.4]);
    let named = json!({"s0": 0.1, "s1": -0.5, "e0": 0.2, "e1": 1.2, "w0": -0.3, "w1": 0.8, "w2": 0.4});
    let target = json!({"position": {"x": 0.64, "y": 0.45, "z": 0.16}, "orientation": {"x": 0, "y": 1, "z": 0, "w": 0}});
    let mut common = vec![
        json!({}),
        json!({"arm": "both", "joints": q}),
        json!({"joints": q, "configurations": [q]}),
        json!({"joints": q, "bogus": 1}),
        json!({"joints": q, "frame": "nowhere"}),
    ];
    let own = match op {
        Op::Collision => vec![
            json!({"joints": {"left": q}}),
            json!({"joints": {"left": q, "right": q}, "distances": true}),
            json!({"configurations": [{"left": q}, {}], "padding": 0.01}),
            json!({"joints": {"left": q}, "obstacles": [{"name": "b", "shape": "box", "size": {"x": 0, "y": 1, "z": 1}}]}),
        ],
        Op::Fk => vec![
            json!({"joints": q}),
            json!({"joints": named, "links": true, "angle_unit": "deg"}),
            json!({"configurations": [q, named, q]}),
            json!({"configurations": [q, [0, 0, 0, 9, 0, 0, 0]]}),
            json!({"joints": {"name": ["head_pan", "left_s0", "left_s1", "left_e0", "left_e1", "left_w0", "left_w1", "left_w2"],
                              "position": [0.3, 0.1, -0.5, 0.2, 1.2, -0.3, 0.8, 0.4]}}),
        ],
        Op::Ik => vec![
            json!({"target": target, "timeout_ms": 20}),
            json!({"targets": [target, target], "timeout_ms": 20, "solutions": 2}),
            json!({"target": target, "solutions": 0}),
        ],
        Op::Jacobian => vec![
            json!({"joints": q, "singular_directions": true}),
            json!({"configurations": [q, named], "expressed_in": "end_effector"}),
            json!({"joints": q, "near_singular_threshold": -1}),
        ],
        Op::Velocity => vec![
            json!({"joints": q, "joint_velocities": q}),
            json!({"joints": q, "twist": {"linear": {"x": 0.05, "y": 0, "z": 0}, "angular": {"x": 0, "y": 0, "z": 0}}}),
            json!({"configurations": [{"joints": q, "joint_velocities": q}]}),
            json!({"joints": q}),
        ],
        Op::Workspace => vec![
            json!({"samples": 2000, "seed": 3}),
            json!({"samples": 2000, "seed": 3, "points": 5, "arm": "right"}),
            json!({"samples": 0}),
            json!({"samples": 2000, "format": "png"}),
        ],
        Op::Trajectory => vec![
            json!({"waypoints": [q, [0, -0.5, 0, 1, 0, 0.5, 0]]}),
            json!({"waypoints": [q, [0, -0.5, 0, 1, 0, 0.5, 0]], "profile": "time_optimal", "dt": 0.05}),
            json!({"waypoints": [q]}),
            json!({"waypoints": [q, [0, -0.5, 0, 1, 0, 0.5, 0]], "format": "csv"}),
        ],
        Op::Simulate => vec![
            json!({"joints": q, "duration": 0.05, "dt": 0.001, "control": "gravity_compensation"}),
            json!({"joints": q, "duration": -1}),
        ],
        Op::Calibrate => vec![
            json!({"measurements": []}),
            json!({"measurements": [{"joints": q, "position": {"x": 0.6, "y": 0.3, "z": 0.2}}]}),
        ],
        Op::Plan => vec![
            json!({"start": q, "goal": [0, -0.5, 0, 1, 0, 0.5, 0], "seed": 2}),
            json!({"arm": "both", "start": {"left": q}, "goal": {"left": [0, -0.5, 0, 1, 0, 0.5, 0]}}),
            json!({"problems": [{"start": q, "goal": [0, -0.5, 0, 1, 0, 0.5, 0]}, {"start": q, "goal": q}]}),
            json!({"start": q, "goal": [0, -0.5, 0, 1, 0, 0.5, 0], "format": "csv"}),
            json!({"start": q, "goal": q, "goals": [q]}),
        ],
        Op::Dynamics => vec![
            json!({"joints": q, "joint_velocities": q, "joint_accelerations": q, "include": ["mass_matrix"]}),
            json!({"configurations": [{"joints": q, "torques": [1, 2, 3, 4, 5, 6, 7]}]}),
            json!({"joints": q, "tool": target}),
            json!({"joints": q, "model": "dh", "include": ["gravity_torques"]}),
        ],
    };
    common.extend(own);
    common
}

#[tokio::test]
async fn dispatch_answers_as_the_post_endpoints_do() {
    let state = AppState::new(Robot::embedded(), ServiceLimits { max_batch: 8, ..Default::default() });
    let router = app(state.clone());
    let mut statuses = std::collections::BTreeSet::new();
    for &op in Op::ALL {
        assert_eq!(Op::from_name(op.name()), Some(op));
        for body in bodies(op) {
            let bytes = serde_json::to_vec(&body).unwrap();
            let req = Request::post(format!("/{}", op.name()))
                .header("content-type", "application/json")
                .body(Body::from(bytes.clone()))
                .unwrap();
            let res = router.clone().oneshot(req).await.unwrap();
            let http_status = res.status();
            let http_body = axum::body::to_bytes(res.into_body(), usize::MAX).await.unwrap();
            let (status, answer) = dispatch(&state, op, &bytes);
            if body.get("format").is_some_and(|f| f == "png" || f == "csv") {
                // A picture or a table is POST's alone: a stream of JSON answers says so.
                assert_eq!(http_status, 200, "{} {body}", op.name());
                let problem: Value = serde_json::from_slice(&answer).unwrap();
                assert_eq!(
                    (status.as_u16(), &problem["errors"][0]["pointer"]),
                    (422, &json!("/format")),
                    "{problem}"
                );
                assert!(problem["detail"].as_str().unwrap().contains("answers here are JSON"), "{problem}");
                continue;
            }
            assert_eq!(status, http_status, "{} {body}", op.name());
            if op == Op::Ik {
                // A search with a time budget may differ in its last digits; compare the shape.
                let (a, b): (Value, Value) =
                    (serde_json::from_slice(&answer).unwrap(), serde_json::from_slice(&http_body).unwrap());
                assert_eq!(
                    a.as_object().map(|o| o.keys().collect::<Vec<_>>()),
                    b.as_object().map(|o| o.keys().collect::<Vec<_>>())
                );
            } else if op == Op::Plan {
                // The same plan; only the stages' wall times differ.
                let strip = |b: &[u8]| {
                    let mut v: Value = serde_json::from_slice(b).unwrap();
                    for r in v.get_mut("results").and_then(Value::as_array_mut).into_iter().flatten() {
                        r.as_object_mut().unwrap().remove("planning_time_ms");
                    }
                    v.as_object_mut().unwrap().remove("planning_time_ms");
                    v
                };
                assert_eq!(strip(&answer), strip(&http_body), "{body}");
            } else {
                assert_eq!(
                    String::from_utf8_lossy(&answer),
                    String::from_utf8_lossy(&http_body),
                    "{} {body}",
                    op.name()
                );
            }
            statuses.insert(status.as_u16());
        }
    }
    // Both answers and refusals were compared.
    assert!(statuses.contains(&200) && statuses.contains(&422), "{statuses:?}");
    // A body that is not an object is refused as the extractor refuses it.
    let (status, problem) = dispatch_value(&state, Op::Fk, b"[1, 2]");
    assert_eq!(status.as_u16(), 422);
    assert_eq!(problem["status"], 422);
    let (status, _) = dispatch_value(&state, Op::Jacobian, b"{\"joints\": ");
    assert_eq!(status.as_u16(), 400);
}

#[tokio::test]
async fn both_arms_go_only_where_they_are_taken() {
    let state = AppState::new(Robot::embedded(), ServiceLimits::default());
    for &op in Op::ALL {
        let body: &[u8] = match op {
            Op::Ik => {
                br#"{"arm": "both", "target": {"position": {"x": 0.6, "y": 0.4, "z": 0.1}, "rpy": {"roll": 0, "pitch": 0, "yaw": 0}}}"#
            }
            Op::Workspace => br#"{"arm": "both", "samples": 100}"#,
            Op::Trajectory => br#"{"arm": "both", "waypoints": [[0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0.5, 0, 0, 0]]}"#,
            Op::Calibrate => br#"{"arm": "both", "measurements": []}"#,
            _ => br#"{"arm": "both", "joints": [0, 0, 0, 0, 0, 0, 0]}"#,
        };
        let (status, problem) = dispatch_value(&state, op, body);
        assert_eq!(status.as_u16(), 422, "{problem}");
        // /fk, /ik and /collision take both arms and refuse the one-arm shape; the others refuse
        // "both".
        let pointer = match op {
            Op::Fk | Op::Collision => "/joints",
            Op::Ik => "/target",
            Op::Trajectory => "/waypoints/0",
            // /plan takes both arms; `joints` is not one of its fields.
            Op::Plan => "/joints",
            _ => "/arm",
        };
        assert_eq!(problem["errors"][0]["pointer"], pointer, "{op:?}: {problem}");
    }
    // And both arms' answer, by dispatch as by POST.
    let (status, answer) =
        dispatch_value(&state, Op::Fk, br#"{"arm": "both", "joints": {"left": [0, 0, 0, 0, 0, 0, 0]}}"#);
    assert_eq!(status.as_u16(), 200, "{answer}");
    assert_eq!(answer["arm"], "both");
    assert!(answer["left"]["pose"].is_object() && answer.get("right").is_none());
}

#[tokio::test]
async fn a_joint_state_reads_as_the_same_joints() {
    let state = AppState::new(Robot::embedded(), ServiceLimits::default());
    let q = [0.1, -0.5, 0.2, 1.2, -0.3, 0.8, 0.4];
    let names =
        ["right_s0", "head_pan", "left_w2", "left_w1", "left_w0", "left_e1", "left_e0", "left_s1", "left_s0"];
    let position = [0.0, 0.3, q[6], q[5], q[4], q[3], q[2], q[1], q[0]];
    let (s1, a) = dispatch_value(&state, Op::Fk, json!({"joints": q}).to_string().as_bytes());
    let (s2, b) = dispatch_value(
        &state,
        Op::Fk,
        json!({"joints": {"name": names, "position": position}}).to_string().as_bytes(),
    );
    assert_eq!((s1.as_u16(), s2.as_u16()), (200, 200), "{b}");
    assert_eq!(a, b);
    let (status, problem) = dispatch_value(
        &state,
        Op::Fk,
        json!({"joints": {"name": ["left_s0", "left_e1"], "position": [0.0]}}).to_string().as_bytes(),
    );
    assert_eq!(status.as_u16(), 422);
    assert_eq!(problem["errors"][0]["pointer"], "/joints/position", "{problem}");
}
