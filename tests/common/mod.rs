//! Helpers shared by the integration tests: the reference vectors and a spawned server.
#![allow(dead_code)]

use std::path::PathBuf;

use serde_json::Value;

/// Path of a file under `tests/fixtures`.
pub fn fixture_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures").join(name)
}

/// A reference-vector file parsed as JSON (`vectors/<name>`).
pub fn vectors(name: &str) -> Value {
    let text = std::fs::read_to_string(fixture_path(&format!("vectors/{name}"))).expect("fixture exists");
    serde_json::from_str(&text).expect("fixture is JSON")
}

/// The main reference file of one arm (`"left"` or `"right"`).
pub fn arm_reference(side: &str) -> Value {
    vectors(&format!("baxter_{side}_arm_ref.json"))
}

/// A JSON array of numbers as a `Vec<f64>`.
pub fn floats(v: &Value) -> Vec<f64> {
    v.as_array().expect("array").iter().map(|x| x.as_f64().expect("number")).collect()
}

/// A JSON array of arrays of numbers as rows.
pub fn matrix(v: &Value) -> Vec<Vec<f64>> {
    v.as_array().expect("array").iter().map(floats).collect()
}

/// A joint vector from a JSON array of 7 numbers.
pub fn joints7(v: &Value) -> [f64; 7] {
    let f = floats(v);
    f.try_into().expect("7 numbers")
}

/// Largest absolute difference between two equally sized slices.
pub fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}
