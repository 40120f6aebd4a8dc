//! The JSON body extractor: every rejection becomes problem+json.
//!
//! - no or a non-JSON `Content-Type` → 415;
//! - a body over the limit → 413;
//! - malformed JSON (syntax, invalid UTF-8, numbers out of range such as `1e400`, nesting deeper
//!   than 128) → 400;
//! - well-formed JSON of the wrong shape (not an object, unknown or duplicate field or key, wrong
//!   type, missing field) → 422 with a JSON Pointer to the value.

use axum::body::Bytes;
use axum::extract::{FromRequest, Request};
use axum::http::header;
use serde::de::DeserializeOwned;

use super::collision::WorldOptions;
use super::error::{ApiError, FieldError};
use super::wire::joints::{NoDuplicateKeys, json_kind};
use super::wire::options::locate_error;
use super::wire::pointer::from_path;

/// Whether a `Content-Type` value is JSON (`application/json` or any `application/*+json`).
pub fn is_json_content_type(value: &str) -> bool {
    match value.parse::<mime::Mime>() {
        Ok(m) => {
            m.type_() == mime::APPLICATION && (m.subtype() == mime::JSON || m.suffix() == Some(mime::JSON))
        }
        Err(_) => false,
    }
}

/// The bytes of a JSON request body whose first token is `{`, for handlers that parse it
/// themselves (with [`parse_json`] in the end); rejected as problem+json.
#[derive(Debug, Clone)]
pub struct JsonObjectBytes(pub Bytes);

impl<S> FromRequest<S> for JsonObjectBytes
where
    S: Send + Sync,
{
    type Rejection = ApiError;

    async fn from_request(req: Request, state: &S) -> Result<Self, Self::Rejection> {
        let content_type = req.headers().get(header::CONTENT_TYPE).map(|v| v.to_str().unwrap_or(""));
        match content_type {
            None => {
                return Err(ApiError::unsupported_media_type(
                    "the request needs Content-Type: application/json",
                ));
            }
            Some(ct) if !is_json_content_type(ct) => {
                return Err(ApiError::unsupported_media_type(format!(
                    "Content-Type '{ct}' is not JSON; send application/json"
                )));
            }
            Some(_) => {}
        }
        let bytes = Bytes::from_request(req, state).await.map_err(|e| {
            if e.status() == axum::http::StatusCode::PAYLOAD_TOO_LARGE {
                ApiError::payload_too_large(None)
            } else {
                ApiError::malformed_json(format!("the request body could not be read: {}", e.body_text()))
            }
        })?;
        check_json_object(&bytes)?;
        Ok(JsonObjectBytes(bytes))
    }
}

/// 400 or 422 unless the body's first token is `{` (serde would also take a struct from an
/// array); every request body is an object.
pub fn check_json_object(bytes: &[u8]) -> Result<(), ApiError> {
    if bytes.iter().find(|b| !b" \t\r\n".contains(b)) == Some(&b'{') {
        return Ok(());
    }
    Err(match serde_json::from_slice::<serde_json::Value>(bytes) {
        Err(e) => ApiError::malformed_json(format!("the body is not valid JSON: {e}")),
        Ok(v) => ApiError::invalid_field(
            "",
            format!("the request body must be a JSON object, found {}", json_kind(&v)),
        ),
    })
}

/// Parses a JSON body into `T`, with problem+json errors as described in the module docs.
pub fn parse_json<T: DeserializeOwned>(bytes: &[u8]) -> Result<T, ApiError> {
    // The fast pass tracks no path; only a body that fails is parsed again to say where.
    if let Ok(v) = serde_json::from_slice(bytes) {
        reject_duplicate_keys(bytes)?;
        return Ok(v);
    }
    let mut de = serde_json::Deserializer::from_slice(bytes);
    let value: T = match serde_path_to_error::deserialize(&mut de) {
        Ok(v) => v,
        Err(e) => {
            // Malformed JSON anywhere in the body comes first, whatever the type error was.
            if let Err(syntax) = serde_json::from_slice::<serde_json::Value>(bytes) {
                return Err(ApiError::malformed_json(format!("the body is not valid JSON: {syntax}")));
            }
            let pointer = from_path(e.path());
            // A flattened block (the common options) is read without its path: find the option.
            if pointer.is_empty() {
                let body: Option<serde_json::Value> = serde_json::from_slice(bytes).ok();
                let located =
                    body.as_ref().and_then(|b| locate_error(b).or_else(|| WorldOptions::locate_error(b)));
                if let Some(located) = located {
                    return Err(ApiError::invalid(vec![FieldError {
                        detail: strip_position_str(&located.detail),
                        ..located
                    }]));
                }
            }
            let inner = e.into_inner();
            return Err(match inner.classify() {
                serde_json::error::Category::Data => ApiError::invalid_field(pointer, strip_position(&inner)),
                // serde_json reports some type mismatches (an enum given as `null` or a number) as
                // syntax errors; in a well-formed body they are a 422 all the same.
                _ => ApiError::invalid_field(
                    pointer,
                    format!("this value has the wrong type ({})", strip_position(&inner)),
                ),
            });
        }
    };
    de.end().map_err(|e| ApiError::malformed_json(format!("the body is not valid JSON: {e}")))?;
    Ok(value)
}

/// 422 when an object anywhere in `bytes` (well-formed JSON) repeats a key.
///
/// Struct fields are checked by serde itself, but free-form values (a joint object held as a
/// `serde_json::Value`) would silently keep the last of the repeated keys. Only bodies with more
/// than one object are walked, so a batch of plain joint arrays costs one `memchr` scan.
pub fn reject_duplicate_keys(bytes: &[u8]) -> Result<(), ApiError> {
    if memchr::memchr_iter(b'{', bytes).nth(1).is_none() {
        return Ok(());
    }
    let mut de = serde_json::Deserializer::from_slice(bytes);
    match serde_path_to_error::deserialize::<_, NoDuplicateKeys>(&mut de) {
        Ok(_) => Ok(()),
        Err(e) => Err(ApiError::invalid_field(from_path(e.path()), strip_position(e.inner()))),
    }
}

/// serde_json's data errors end in " at line L column C"; a pointer says where more usefully.
fn strip_position(e: &serde_json::Error) -> String {
    strip_position_str(&e.to_string())
}

fn strip_position_str(s: &str) -> String {
    match s.rfind(" at line ") {
        Some(i) => s[..i].to_string(),
        None => s.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(serde::Deserialize, Debug)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Inner {
        a: f64,
    }

    #[derive(serde::Deserialize, Debug)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Outer {
        items: Vec<Inner>,
    }

    #[test]
    fn data_errors_are_422_with_pointer() {
        let e = parse_json::<Outer>(br#"{"items": [{"a": 1}, {"a": "x"}]}"#).unwrap_err();
        assert_eq!(e.status.as_u16(), 422);
        assert_eq!(e.errors[0].pointer, "/items/1/a");
    }

    #[test]
    fn unknown_field_names_it() {
        let e = parse_json::<Outer>(br#"{"items": [], "bogus": 1}"#).unwrap_err();
        assert_eq!(e.status.as_u16(), 422);
        assert!(e.errors[0].detail.contains("bogus"), "{:?}", e);
    }

    #[test]
    fn syntax_errors_are_400() {
        for body in [&b"{"[..], b"{\"items\": [NaN]}", b"{\"items\": []} x", b"{\"items\": [{\"a\": 1e400}]}"]
        {
            let e = parse_json::<Outer>(body).unwrap_err();
            assert_eq!(e.status.as_u16(), 400, "{}", String::from_utf8_lossy(body));
        }
    }

    #[test]
    fn a_type_mismatch_serde_json_calls_syntax_is_422() {
        #[derive(serde::Deserialize, Debug)]
        #[allow(dead_code)]
        enum E {
            A,
        }
        #[derive(serde::Deserialize, Debug)]
        #[allow(dead_code)]
        struct S {
            e: E,
        }
        for body in [&br#"{"e": null}"#[..], br#"{"e": 1}"#, br#"{"e": [1]}"#] {
            let e = parse_json::<S>(body).unwrap_err();
            assert_eq!(e.status.as_u16(), 422, "{}", String::from_utf8_lossy(body));
            assert_eq!(e.errors[0].pointer, "/e");
        }
    }

    #[test]
    fn repeated_keys_anywhere_are_422_with_a_pointer() {
        let body = br#"{"items": [{"a": 1}], "x": {"y": [{"k": 1, "k": 2}]}}"#;
        let e = parse_json::<serde_json::Value>(body).unwrap_err();
        assert_eq!(e.status.as_u16(), 422);
        assert!(e.errors[0].pointer.starts_with("/x/y/0"), "{:?}", e);
        assert!(e.errors[0].detail.contains("\"k\""), "{:?}", e);
        let many: String = (0..5000).map(|i| format!("\"k{i}\": 0, ")).collect();
        let body = format!("{{\"a\": {{{many}\"k4999\": 1}}, \"b\": {{}}}}");
        assert_eq!(parse_json::<serde_json::Value>(body.as_bytes()).unwrap_err().status.as_u16(), 422);
        assert!(parse_json::<serde_json::Value>(br#"{"a": {"b": 1}, "c": {"b": 1}}"#).is_ok());
        assert!(parse_json::<serde_json::Value>(br#"{"a": "{{", "a2": 1}"#).is_ok());
    }

    #[test]
    fn deep_nesting_is_refused_without_overflow() {
        let body = format!("{}{}", "[".repeat(5000), "]".repeat(5000));
        let e = parse_json::<serde_json::Value>(body.as_bytes()).unwrap_err();
        assert_eq!(e.status.as_u16(), 400);
    }

    #[test]
    fn json_content_types() {
        assert!(is_json_content_type("application/json"));
        assert!(is_json_content_type("application/json; charset=utf-8"));
        assert!(is_json_content_type("application/merge-patch+json"));
        assert!(!is_json_content_type("text/plain"));
        assert!(!is_json_content_type("application/x-www-form-urlencoded"));
    }
}
