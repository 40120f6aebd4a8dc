//! The JSON body extractor: every rejection becomes problem+json.
//!
//! - no or a non-JSON `Content-Type` → 415;
//! - a body over the limit → 413;
//! - malformed JSON (syntax, invalid UTF-8, numbers out of range such as `1e400`, nesting deeper
//!   than 128) → 400;
//! - well-formed JSON of the wrong shape (unknown or duplicate field, wrong type, missing field)
//!   → 422 with a JSON Pointer to the value.

use axum::body::Bytes;
use axum::extract::{FromRequest, Request};
use axum::http::header;
use serde::de::DeserializeOwned;

use super::error::ApiError;

/// A JSON request body of type `T`, rejected as problem+json.
#[derive(Debug, Clone)]
pub struct ApiJson<T>(pub T);

/// Whether a `Content-Type` value is JSON (`application/json` or any `application/*+json`).
pub fn is_json_content_type(value: &str) -> bool {
    match value.parse::<mime::Mime>() {
        Ok(m) => {
            m.type_() == mime::APPLICATION && (m.subtype() == mime::JSON || m.suffix() == Some(mime::JSON))
        }
        Err(_) => false,
    }
}

impl<T, S> FromRequest<S> for ApiJson<T>
where
    T: DeserializeOwned,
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
        parse_json(&bytes).map(ApiJson)
    }
}

/// Parses a JSON body into `T`, with problem+json errors as described in the module docs.
pub fn parse_json<T: DeserializeOwned>(bytes: &[u8]) -> Result<T, ApiError> {
    // The fast pass tracks no path; only a body that fails is parsed again to say where.
    if let Ok(v) = serde_json::from_slice(bytes) {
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
            let pointer = to_pointer(e.path());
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

/// serde_json's data errors end in " at line L column C"; a pointer says where more usefully.
fn strip_position(e: &serde_json::Error) -> String {
    let s = e.to_string();
    match s.rfind(" at line ") {
        Some(i) => s[..i].to_string(),
        None => s,
    }
}

/// A JSON Pointer (RFC 6901) from a serde path.
fn to_pointer(path: &serde_path_to_error::Path) -> String {
    use serde_path_to_error::Segment;
    let mut out = String::new();
    for seg in path.iter() {
        match seg {
            Segment::Seq { index } => {
                out.push('/');
                out.push_str(&index.to_string());
            }
            Segment::Map { key } => {
                out.push('/');
                out.push_str(&key.replace('~', "~0").replace('/', "~1"));
            }
            Segment::Enum { .. } | Segment::Unknown => {}
        }
    }
    out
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
