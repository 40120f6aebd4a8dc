//! The one error type of the HTTP layer: RFC 9457 problem details (`application/problem+json`).
//!
//! Every error the service answers, its own and the framework's, goes through [`ApiError`], so
//! clients see one shape: `{"type", "title", "status", "detail", "errors": [{"pointer", "detail"}]}`
//! where `pointer` is a JSON Pointer (RFC 6901) into the request body.

use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

/// The media type of every error body.
pub const PROBLEM_JSON: &str = "application/problem+json";

/// One invalid field of a request.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct FieldError {
    /// JSON Pointer (RFC 6901) to the offending value in the request body; `""` is the whole body.
    #[schema(example = "/joints/e1")]
    pub pointer: String,
    /// What is wrong with it.
    #[schema(example = "2.9 is above the upper limit 2.618 rad of left_e1")]
    pub detail: String,
}

impl FieldError {
    /// An error at `pointer`.
    pub fn new(pointer: impl Into<String>, detail: impl Into<String>) -> Self {
        Self { pointer: pointer.into(), detail: detail.into() }
    }
}

/// An RFC 9457 problem details body.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct Problem {
    /// A URI reference naming the kind of problem.
    #[serde(rename = "type")]
    #[schema(example = "https://baxter-kinematics.dev/problems/invalid-request")]
    pub problem_type: String,
    /// A short summary of the kind of problem.
    #[schema(example = "Invalid request")]
    pub title: String,
    /// The HTTP status code.
    #[schema(example = 422)]
    pub status: u16,
    /// What went wrong with this request.
    #[schema(example = "1 field is invalid")]
    pub detail: String,
    /// The invalid fields, each with a JSON Pointer into the request.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub errors: Vec<FieldError>,
}

/// The OpenAPI responses of a request body that is not a JSON object within the size limit,
/// which every JSON endpoint can give before its own validation.
#[derive(utoipa::IntoResponses)]
pub enum BodyErrors {
    /// 400.
    #[response(status = 400, description = "Malformed JSON", content_type = "application/problem+json")]
    MalformedJson(Problem),
    /// 413.
    #[response(status = 413, description = "Body too large", content_type = "application/problem+json")]
    TooLarge(Problem),
    /// 415.
    #[response(status = 415, description = "Not JSON", content_type = "application/problem+json")]
    NotJson(Problem),
}

/// An error answer of the API.
#[derive(Clone, Debug, PartialEq)]
pub struct ApiError {
    /// The HTTP status.
    pub status: StatusCode,
    /// The `type` slug (appended to the problem type base URI).
    pub kind: &'static str,
    /// Human-readable summary of the kind.
    pub title: &'static str,
    /// What went wrong.
    pub detail: String,
    /// The invalid fields.
    pub errors: Vec<FieldError>,
    /// Seconds for a `Retry-After` header (503 answers).
    pub retry_after: Option<u64>,
}

/// Base URI of the problem types.
pub const PROBLEM_TYPE_BASE: &str = "https://baxter-kinematics.dev/problems/";

impl ApiError {
    /// A problem of `status` with the `type` slug `kind`, `title` and `detail`.
    pub(crate) fn new(
        status: StatusCode,
        kind: &'static str,
        title: &'static str,
        detail: impl Into<String>,
    ) -> Self {
        Self { status, kind, title, detail: detail.into(), errors: Vec::new(), retry_after: None }
    }

    /// 400: the body is not well-formed JSON.
    pub fn malformed_json(detail: impl Into<String>) -> Self {
        Self::new(StatusCode::BAD_REQUEST, "malformed-json", "Malformed JSON", detail)
    }

    /// 422: well-formed but invalid; `errors` name the fields.
    pub fn invalid(errors: Vec<FieldError>) -> Self {
        let detail = match errors.len() {
            1 => format!("{}: {}", display_pointer(&errors[0].pointer), errors[0].detail),
            n => format!("{n} fields are invalid"),
        };
        Self {
            errors,
            ..Self::new(StatusCode::UNPROCESSABLE_ENTITY, "invalid-request", "Invalid request", detail)
        }
    }

    /// 422 for one field.
    pub fn invalid_field(pointer: impl Into<String>, detail: impl Into<String>) -> Self {
        Self::invalid(vec![FieldError::new(pointer, detail)])
    }

    /// 404: no such route.
    pub fn not_found(path: &str) -> Self {
        Self::new(StatusCode::NOT_FOUND, "not-found", "Not found", format!("no route for {path}"))
    }

    /// 405: the route exists but not with this method.
    pub fn method_not_allowed(method: &str, path: &str) -> Self {
        Self::new(
            StatusCode::METHOD_NOT_ALLOWED,
            "method-not-allowed",
            "Method not allowed",
            format!("{method} is not allowed on {path}"),
        )
    }

    /// 413: the body is over the limit.
    pub fn payload_too_large(limit: Option<usize>) -> Self {
        let detail = match limit {
            Some(l) => format!("the request body is larger than the limit of {l} bytes"),
            None => "the request body is larger than the limit".to_string(),
        };
        Self::new(StatusCode::PAYLOAD_TOO_LARGE, "payload-too-large", "Payload too large", detail)
    }

    /// 415: not a JSON body.
    pub fn unsupported_media_type(detail: impl Into<String>) -> Self {
        Self::new(
            StatusCode::UNSUPPORTED_MEDIA_TYPE,
            "unsupported-media-type",
            "Unsupported media type",
            detail,
        )
    }

    /// 406: the `Accept` header asks for a representation this endpoint cannot give.
    pub fn not_acceptable(detail: impl Into<String>) -> Self {
        Self::new(StatusCode::NOT_ACCEPTABLE, "not-acceptable", "Not acceptable", detail)
    }

    /// 503: overloaded; retry after `seconds`.
    pub fn overloaded(seconds: u64) -> Self {
        Self {
            retry_after: Some(seconds),
            ..Self::new(
                StatusCode::SERVICE_UNAVAILABLE,
                "overloaded",
                "Service overloaded",
                "the server is at its concurrency limit; retry later",
            )
        }
    }

    /// 500: an internal failure. The detail stays generic; the cause belongs in the log.
    pub fn internal() -> Self {
        Self::new(
            StatusCode::INTERNAL_SERVER_ERROR,
            "internal",
            "Internal server error",
            "the server could not complete the request",
        )
    }

    /// Any other status, with the standard reason as title.
    pub fn from_status(status: StatusCode, detail: impl Into<String>) -> Self {
        match status {
            StatusCode::NOT_FOUND => Self { detail: detail.into(), ..Self::not_found("") },
            StatusCode::METHOD_NOT_ALLOWED => {
                Self { detail: detail.into(), ..Self::method_not_allowed("", "") }
            }
            StatusCode::PAYLOAD_TOO_LARGE => Self { detail: detail.into(), ..Self::payload_too_large(None) },
            StatusCode::SERVICE_UNAVAILABLE => Self { detail: detail.into(), ..Self::overloaded(1) },
            s if s.is_server_error() => Self::internal(),
            s => Self::new(s, "http-error", s.canonical_reason().unwrap_or("Error"), detail),
        }
    }

    /// The problem body.
    pub fn problem(&self) -> Problem {
        Problem {
            problem_type: format!("{PROBLEM_TYPE_BASE}{}", self.kind),
            title: self.title.to_string(),
            status: self.status.as_u16(),
            detail: self.detail.clone(),
            errors: self.errors.clone(),
        }
    }

    /// The problem+json body.
    pub fn problem_bytes(&self) -> Vec<u8> {
        serde_json::to_vec(&self.problem()).unwrap_or_else(|_| b"{}".to_vec())
    }
}

fn display_pointer(p: &str) -> &str {
    if p.is_empty() { "(body)" } else { p }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        let body = self.problem_bytes();
        let mut res = (self.status, body).into_response();
        res.headers_mut().insert(header::CONTENT_TYPE, HeaderValue::from_static(PROBLEM_JSON));
        if let Some(s) = self.retry_after {
            res.headers_mut().insert(header::RETRY_AFTER, HeaderValue::from(s));
        }
        res
    }
}

/// Collects field errors while a request is validated, so that one answer lists them all.
#[derive(Debug, Default)]
pub struct Errors(pub Vec<FieldError>);

impl Errors {
    /// Records an error at `pointer`.
    pub fn push(&mut self, pointer: impl Into<String>, detail: impl Into<String>) {
        self.0.push(FieldError::new(pointer, detail));
    }

    /// Records, when `given`, that the field at `pointer` (a top-level one, `/name`) applies to
    /// `what` only.
    pub fn only(&mut self, given: bool, pointer: &str, what: &str) {
        if given {
            self.push(pointer, format!("{} applies to {what} only", &pointer[1..]));
        }
    }

    /// Keeps the value of `r`, or records its errors and returns `None`.
    pub fn take<T>(&mut self, r: Result<T, Vec<FieldError>>) -> Option<T> {
        match r {
            Ok(v) => Some(v),
            Err(e) => {
                self.0.extend(e);
                None
            }
        }
    }

    /// `e` with the errors recorded so far before its own, when both are 422s of the request
    /// (an early refusal, such as [`crate::api::wire::Problems::select`]'s, then keeps the option
    /// errors already found); any other error as it is.
    pub fn fail(&mut self, mut e: ApiError) -> ApiError {
        if e.status != StatusCode::UNPROCESSABLE_ENTITY || self.0.is_empty() {
            return e;
        }
        let mut all = std::mem::take(&mut self.0);
        all.append(&mut e.errors);
        ApiError::invalid(all)
    }

    /// `Ok(())` when nothing was recorded, else the 422.
    pub fn finish(self) -> Result<(), ApiError> {
        if self.0.is_empty() { Ok(()) } else { Err(ApiError::invalid(self.0)) }
    }

    /// Whether nothing was recorded.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
}
