//! Every object of a request is read from JSON objects only (`api::wire::objects`).
//!
//! serde's derive also reads a struct from an array of its fields in order; each request struct
//! opts out of that with `#[serde(remote = "Self")]` and `objects_only!`. This test finds the
//! request structs from the OpenAPI document (every schema reachable from a request body) and
//! fails for one that derives `Deserialize` without opting out, unless it is read as a map in
//! any case: a request body itself (the extractor takes objects only), a struct that flattens
//! another, or one that is only ever flattened into its parent. Positions and rpy keep their
//! array forms (`[x, y, z]`, `[roll, pitch, yaw]`), whose order is known.

use std::collections::BTreeSet;
use std::path::Path;

use serde_json::Value;

/// Structs whose array form is part of the contract.
const ARRAY_FORMS: &[&str] = &["Position", "Xyz", "Rpy"];

fn refs(v: &Value, out: &mut Vec<String>) {
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                match (k.as_str(), x) {
                    ("$ref", Value::String(r)) => {
                        out.push(r.rsplit('/').next().unwrap_or_default().to_string())
                    }
                    _ => refs(x, out),
                }
            }
        }
        Value::Array(a) => a.iter().for_each(|x| refs(x, out)),
        _ => {}
    }
}

fn sources(dir: &Path, out: &mut Vec<String>) {
    for entry in std::fs::read_dir(dir).expect("src/api is readable") {
        let path = entry.expect("a directory entry").path();
        if path.is_dir() {
            sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(std::fs::read_to_string(&path).expect("a readable source file"));
        }
    }
}

/// The attribute lines above `pub struct {name} {` and its body, if `code` defines it.
fn struct_def<'a>(code: &'a str, name: &str) -> Option<(Vec<&'a str>, &'a str)> {
    let head = format!("pub struct {name} {{");
    let at = code.find(&head)?;
    let attrs = code[..at]
        .lines()
        .rev()
        .take_while(|l| l.trim_start().starts_with("#[") || l.trim_start().starts_with("///"))
        .filter(|l| l.trim_start().starts_with("#["))
        .collect();
    let body_start = at + head.len();
    let body_end = code[body_start..].find("\n}\n").map_or(code.len(), |e| body_start + e);
    Some((attrs, &code[body_start..body_end]))
}

/// Whether every field of type `name` in `code` is `#[serde(flatten)]` (and there is one).
fn only_flattened(codes: &[String], name: &str) -> bool {
    let ty = format!(": {name},");
    let mut seen = 0;
    for code in codes {
        let lines: Vec<&str> = code.lines().collect();
        for (i, line) in lines.iter().enumerate() {
            if line.trim_start().starts_with("pub ") && line.trim_end().ends_with(&ty) {
                seen += 1;
                let attrs = lines[..i].iter().rev().take_while(|l| {
                    let l = l.trim_start();
                    l.starts_with("#[") || l.starts_with("///")
                });
                if !attrs.into_iter().any(|l| l.contains("#[serde(flatten)]")) {
                    return false;
                }
            }
        }
    }
    seen > 0
}

#[test]
fn every_request_struct_is_read_from_objects_only() {
    let doc: Value =
        serde_json::from_str(&baxter_kinematics::api::openapi_json()).expect("the document is JSON");
    let schemas = doc["components"]["schemas"].as_object().expect("components.schemas");
    let mut bodies = Vec::new();
    for ops in doc["paths"].as_object().expect("paths").values() {
        for op in ops.as_object().expect("operations").values() {
            refs(&op["requestBody"], &mut bodies);
        }
    }
    let bodies: BTreeSet<String> = bodies.into_iter().collect();
    let mut reachable: BTreeSet<String> = BTreeSet::new();
    let mut stack: Vec<String> = bodies.iter().cloned().collect();
    while let Some(name) = stack.pop() {
        if reachable.insert(name.clone())
            && let Some(schema) = schemas.get(&name)
        {
            refs(schema, &mut stack);
        }
    }

    let mut codes = Vec::new();
    sources(&Path::new(env!("CARGO_MANIFEST_DIR")).join("src/api"), &mut codes);
    let mut checked = Vec::new();
    let mut failures = Vec::new();
    for name in reachable.difference(&bodies) {
        let Some((attrs, body)) = codes.iter().find_map(|c| struct_def(c, name)) else { continue };
        if !attrs.iter().any(|a| a.contains("derive(") && a.contains("Deserialize")) {
            continue; // its own Deserialize (Quaternion refuses arrays itself)
        }
        checked.push(name.clone());
        let opted_out = attrs.iter().any(|a| a.contains("remote = \"Self\""));
        let read_as_map = body.contains("#[serde(flatten)]") || only_flattened(&codes, name);
        if !(opted_out || read_as_map || ARRAY_FORMS.contains(&name.as_str())) {
            failures.push(name.clone());
        }
    }
    // The walk finds the structs it should: a check of nothing would pass.
    for expected in ["ToleranceIn", "PoseIn", "ObjectInput", "RosQuaternion", "CommonOptions", "Position"] {
        assert!(checked.iter().any(|c| c == expected), "{expected} not found among {checked:?}");
    }
    assert!(
        failures.is_empty(),
        "request structs that serde would also read from an array of their fields (derive with \
         #[serde(remote = \"Self\")] and list them in objects_only!): {failures:?}"
    );
}
