//! An unknown field, said with the names that are known where it was given: "did you mean
//! `joints`?" and the fields of that object, read from the OpenAPI document (what the document
//! lists is what the request takes, flattened blocks included).
//!
//! serde says only "unknown field `joint`" for a request with a flattened block (the common
//! options), and at the request's root; for other objects it lists the fields, with no
//! suggestion. Every endpoint's parse error goes through [`explain`]; only a failed request pays.

use std::sync::OnceLock;

use serde_json::Value;

use crate::api::error::ApiError;
use crate::api::wire::pointer::{escape, join};

/// The OpenAPI document as a JSON value, built once.
fn document() -> &'static Value {
    static DOC: OnceLock<Value> = OnceLock::new();
    DOC.get_or_init(|| serde_json::to_value(crate::api::openapi()).unwrap_or(Value::Null))
}

/// `e` with each "unknown field" error of a `T` body said with the fields known there: the
/// nearest name, when one is near, and the list. Other errors are returned as they are.
pub fn explain<T: utoipa::ToSchema>(e: ApiError) -> ApiError {
    explain_in(document(), &T::name(), e)
}

fn explain_in(doc: &Value, schema: &str, mut e: ApiError) -> ApiError {
    if e.status != axum::http::StatusCode::UNPROCESSABLE_ENTITY {
        return e;
    }
    let mut changed = false;
    for error in &mut e.errors {
        let Some(name) = unknown_field(&error.detail) else { continue };
        let name = name.to_string();
        // serde's path ends at the unknown key; a flattened block's error is at its parent.
        let token = format!("/{}", escape(&name));
        let parent = match error.pointer.strip_suffix(&token) {
            Some(parent) => parent.to_string(),
            None => error.pointer.clone(),
        };
        let Some(fields) = fields_at(doc, schema, &parent) else { continue };
        error.pointer = join(&parent, &name);
        error.detail = message(&name, &fields);
        changed = true;
    }
    if changed { ApiError::invalid(e.errors) } else { e }
}

/// The field's name in serde's "unknown field `name`…" message.
fn unknown_field(detail: &str) -> Option<&str> {
    let rest = detail.strip_prefix("unknown field `")?;
    rest.find('`').map(|end| &rest[..end])
}

/// "unknown field `joint`: did you mean `joints`? The fields here are `arm`, …".
fn message(name: &str, fields: &[String]) -> String {
    let list = fields.iter().map(|f| format!("`{f}`")).collect::<Vec<_>>().join(", ");
    match nearest(name, fields) {
        Some(near) => format!("unknown field `{name}`: did you mean `{near}`? The fields here are {list}"),
        None => format!("unknown field `{name}`; the fields here are {list}"),
    }
}

/// The known name nearest `name`, if near enough to be what was meant: the same letters with other
/// case or separators, a prefix of at least three letters, or a few edits away.
fn nearest<'a>(name: &str, fields: &'a [String]) -> Option<&'a str> {
    let norm =
        |s: &str| s.chars().filter(|c| c.is_alphanumeric()).flat_map(char::to_lowercase).collect::<String>();
    let n = norm(name);
    let mut best: Option<(usize, &str)> = None;
    for f in fields {
        let m = norm(f);
        let d =
            if n.len() >= 3 && (m.starts_with(&n) || n.starts_with(&m)) { 1 } else { edit_distance(&n, &m) };
        if d <= (n.len().max(m.len()) / 3).max(1) && best.is_none_or(|(b, _)| d < b) {
            best = Some((d, f));
        }
    }
    best.map(|(_, f)| f)
}

/// Levenshtein distance (insertions, deletions, substitutions), and a swap of two neighbours as one.
fn edit_distance(a: &str, b: &str) -> usize {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    let mut rows = vec![vec![0usize; b.len() + 1]; a.len() + 1];
    for (i, row) in rows.iter_mut().enumerate() {
        row[0] = i;
    }
    for j in 0..=b.len() {
        rows[0][j] = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut d = (rows[i - 1][j] + 1).min(rows[i][j - 1] + 1).min(rows[i - 1][j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                d = d.min(rows[i - 2][j - 2] + 1);
            }
            rows[i][j] = d;
        }
    }
    rows[a.len()][b.len()]
}

/// The property names of the object at `pointer` in a body of the schema `root`, over every
/// form the value may take there (in the order of the document's JSON: alphabetical); `None`
/// when the document does not say.
fn fields_at(doc: &Value, root: &str, pointer: &str) -> Option<Vec<String>> {
    let mut here = vec![doc.pointer(&format!("/components/schemas/{}", escape(root)))?];
    for token in pointer.split('/').skip(1) {
        let token = token.replace("~1", "/").replace("~0", "~");
        let mut next = Vec::new();
        for s in here {
            for alt in forms(doc, s) {
                if let Some(p) = alt.get("properties").and_then(|p| p.get(&token)) {
                    next.push(p);
                }
                if token.parse::<usize>().is_ok()
                    && let Some(items) = alt.get("items")
                {
                    next.push(items);
                }
                if let Some(extra) = alt.get("additionalProperties").filter(|v| v.is_object()) {
                    next.push(extra);
                }
            }
        }
        if next.is_empty() {
            return None;
        }
        here = next;
    }
    let mut names: Vec<String> = Vec::new();
    for s in here {
        for alt in forms(doc, s) {
            for key in alt.get("properties").and_then(Value::as_object).into_iter().flat_map(|p| p.keys()) {
                if !names.contains(key) {
                    names.push(key.clone());
                }
            }
        }
    }
    (!names.is_empty()).then_some(names)
}

/// The schemas a value of `s` may match: `s` itself with every `$ref`, `allOf`, `oneOf` and
/// `anyOf` followed (to a bounded depth: schemas may be recursive).
fn forms<'a>(doc: &'a Value, s: &'a Value) -> Vec<&'a Value> {
    fn walk<'a>(doc: &'a Value, s: &'a Value, depth: usize, out: &mut Vec<&'a Value>) {
        if depth > 16 {
            return;
        }
        if let Some(r) = s.get("$ref").and_then(Value::as_str) {
            if let Some(target) = r.strip_prefix('#').and_then(|p| doc.pointer(p)) {
                walk(doc, target, depth + 1, out);
            }
            return;
        }
        out.push(s);
        for key in ["allOf", "oneOf", "anyOf"] {
            for sub in s.get(key).and_then(Value::as_array).into_iter().flatten() {
                walk(doc, sub, depth + 1, out);
            }
        }
    }
    let mut out = Vec::new();
    walk(doc, s, 0, &mut out);
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::api::error::FieldError;

    fn doc() -> Value {
        serde_json::json!({"components": {"schemas": {
            "Req": {"allOf": [{"$ref": "#/components/schemas/Common"}, {"type": "object", "properties": {
                "joints": {}, "configurations": {"type": "array", "items": {"$ref": "#/components/schemas/Item"}},
                "target": {"oneOf": [{"type": "null"}, {"$ref": "#/components/schemas/Pose"}]}}}]},
            "Common": {"type": "object", "properties": {"arm": {}, "angle_unit": {}}},
            "Item": {"type": "object", "properties": {"joints": {}, "joint_velocities": {}}},
            "Pose": {"type": "object", "properties": {"position": {}, "rpy": {}}}
        }}})
    }

    fn one(pointer: &str, detail: &str) -> ApiError {
        ApiError::invalid(vec![FieldError::new(pointer, detail)])
    }

    #[test]
    fn a_flattened_block_s_unknown_field_gets_its_pointer_the_nearest_name_and_the_list() {
        let e = explain_in(&doc(), "Req", one("", "unknown field `joint`"));
        assert_eq!(e.errors[0].pointer, "/joint");
        assert_eq!(
            e.errors[0].detail,
            "unknown field `joint`: did you mean `joints`? The fields here are `angle_unit`, `arm`, \
             `configurations`, `joints`, `target`"
        );
        assert_eq!(e.detail, format!("/joint: {}", e.errors[0].detail));
    }

    #[test]
    fn nested_objects_and_batch_items_are_followed() {
        let e = explain_in(
            &doc(),
            "Req",
            one("/target/positon", "unknown field `positon`, expected one of `position`, `rpy`"),
        );
        assert_eq!(e.errors[0].pointer, "/target/positon");
        assert!(e.errors[0].detail.starts_with("unknown field `positon`: did you mean `position`?"), "{e:?}");
        let e = explain_in(
            &doc(),
            "Req",
            one("/configurations/3/jointVelocities", "unknown field `jointVelocities`"),
        );
        assert!(e.errors[0].detail.contains("did you mean `joint_velocities`?"), "{e:?}");
        let e = explain_in(&doc(), "Req", one("", "unknown field `angleUnit`"));
        assert!(e.errors[0].detail.contains("did you mean `angle_unit`?"), "{e:?}");
    }

    #[test]
    fn a_name_near_nothing_gets_the_list_only_and_other_errors_are_kept() {
        let e = explain_in(&doc(), "Req", one("", "unknown field `zzz`"));
        assert_eq!(
            e.errors[0].detail,
            "unknown field `zzz`; the fields here are `angle_unit`, `arm`, `configurations`, `joints`, `target`"
        );
        let other = one("/arm", "invalid type: a number, expected a string");
        assert_eq!(explain_in(&doc(), "Req", other.clone()), other);
        let unknown_schema = one("", "unknown field `x`");
        assert_eq!(explain_in(&doc(), "Nope", unknown_schema.clone()), unknown_schema);
    }

    #[test]
    fn distances() {
        assert_eq!(edit_distance("joint", "joints"), 1);
        assert_eq!(edit_distance("frmae", "frame"), 1);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(nearest("frmae", &["frame".into(), "arm".into()]), Some("frame"));
        assert_eq!(nearest("q", &["frame".into(), "arm".into()]), None);
    }
}
