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

use super::error::{ApiError, FieldError};
use super::wire::joints::{NoDuplicateKeys, json_kind};
use super::wire::options::locate_error;
use super::wire::pointer::from_path;
use super::wire::words::{serde_detail, strip_position_str};
use super::wire::world::WorldOptions;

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
    if starts_object(bytes) {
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

/// Whether the first token of `bytes` (after JSON's white space) is `{`.
pub fn starts_object(bytes: &[u8]) -> bool {
    bytes.iter().find(|b| !b" \t\r\n".contains(b)) == Some(&b'{')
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
                serde_json::error::Category::Data => ApiError::invalid_field(pointer, serde_detail(&inner)),
                // serde_json reports some type mismatches (an enum given as `null` or a number) as
                // syntax errors; in a well-formed body they are a 422 all the same.
                _ => {
                    let detail = wrong_type::<T>(bytes, &pointer).unwrap_or_else(|| {
                        format!("this value has the wrong type ({})", serde_detail(&inner))
                    });
                    ApiError::invalid_field(pointer, detail)
                }
            });
        }
    };
    de.end().map_err(|e| ApiError::malformed_json(format!("the body is not valid JSON: {e}")))?;
    Ok(value)
}

/// What a type mismatch that serde_json calls a syntax error (an enum given as a number or as
/// `null`) is, said as a data error: what was found at `pointer` and, for a name, the names
/// expected (read again from the body as a `Value`, where serde says it, and with a string
/// there, where serde lists the names). Only on a failed request's path.
fn wrong_type<T: DeserializeOwned>(bytes: &[u8], pointer: &str) -> Option<String> {
    let mut body: serde_json::Value = serde_json::from_slice(bytes).ok()?;
    let found = json_kind(body.pointer(pointer)?);
    let at_pointer = |body: serde_json::Value| {
        serde_path_to_error::deserialize::<_, T>(body)
            .err()
            .filter(|e| from_path(e.path()) == pointer)
            .map(|e| serde_detail(&e.into_inner()))
    };
    let detail = at_pointer(body.clone())?;
    *body.pointer_mut(pointer)? = serde_json::Value::String(String::new());
    let names = at_pointer(body)
        .filter(|d| d.starts_with("unknown variant"))
        .and_then(|d| d.find(", expected ").map(|i| d[i + 2..].to_string()));
    Some(match names {
        Some(names) => format!("invalid type: {found}, {names}"),
        None => detail,
    })
}

/// 422 when an object anywhere in `bytes` (well-formed JSON) repeats a key.
///
/// Struct fields are checked by serde itself, but free-form values (a joint object held as a
/// `serde_json::Value`) would silently keep the last of the repeated keys. Only bodies with more
/// than one object are walked, so a batch of plain joint arrays costs one `memchr` scan; the
/// walk tracks no path, and only a body that fails it is walked again to say where.
pub fn reject_duplicate_keys(bytes: &[u8]) -> Result<(), ApiError> {
    if memchr::memchr_iter(b'{', bytes).nth(1).is_none()
        || serde_json::from_slice::<NoDuplicateKeys>(bytes).is_ok()
    {
        return Ok(());
    }
    let mut de = serde_json::Deserializer::from_slice(bytes);
    match serde_path_to_error::deserialize::<_, NoDuplicateKeys>(&mut de) {
        Ok(_) => Ok(()),
        Err(e) => Err(ApiError::invalid_field(from_path(e.path()), serde_detail(e.inner()))),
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

    #[test]
    fn type_errors_are_said_in_json_words() {
        #[derive(Debug, serde::Deserialize)]
        #[allow(dead_code)]
        struct Inner {
            a: f64,
            b: f64,
        }
        #[derive(Debug, serde::Deserialize)]
        #[allow(dead_code)]
        struct Body {
            x: Option<f64>,
            n: Option<usize>,
            inner: Option<Inner>,
            list: Option<Vec<f64>>,
            unit: Option<crate::api::wire::AngleUnit>,
        }
        for (body, pointer, detail) in [
            (r#"{"x": "1"}"#, "/x", "invalid type: string \"1\", expected a number"),
            (r#"{"x": [1]}"#, "/x", "invalid type: an array, expected a number"),
            (r#"{"n": -1}"#, "/n", "invalid value: integer `-1`, expected a non-negative integer"),
            (r#"{"inner": 3}"#, "/inner", "invalid type: integer `3`, expected an object"),
            (r#"{"inner": []}"#, "/inner", "invalid type: an array, expected an object"),
            (r#"{"list": {"a": 1}}"#, "/list", "invalid type: an object, expected an array"),
            (r#"{"unit": {}}"#, "/unit", "invalid type: an object, expected `rad` or `deg`"),
            (r#"{"unit": 1}"#, "/unit", "invalid type: a number, expected `rad` or `deg`"),
        ] {
            let e = parse_json::<Body>(body.as_bytes()).unwrap_err();
            assert_eq!(e.status.as_u16(), 422, "{body}");
            assert_eq!(
                (e.errors[0].pointer.as_str(), e.errors[0].detail.as_str()),
                (pointer, detail),
                "{body}"
            );
        }
        assert_eq!(
            crate::api::wire::words::json_words("invalid type: floating point `1.5`, expected string or map"),
            "invalid type: floating point `1.5`, expected a string"
        );
        // Words inside a message are left alone.
        assert_eq!(
            crate::api::wire::words::json_words("unknown field `f64`, expected `a`"),
            "unknown field `f64`, expected `a`"
        );
    }
}
