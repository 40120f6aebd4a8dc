//! The one way from a JSON body to an answer: [`Endpoint`] (parse → validate → answer), run by
//! the POST handlers ([`post`]) and, without axum's extractor, by [`crate::api::dispatch`].

use axum::body::{Body, Bytes};
use axum::http::{HeaderValue, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::api::error::ApiError;
use crate::api::extract::parse_json;
use crate::api::wire::Takes;
use crate::api::{AppState, run_blocking};

/// Batches at least this large are answered on the blocking pool.
pub const BLOCKING_BATCH: usize = 64;

/// An endpoint's way from a request body to its answer. The stages are separate so that the
/// cheap ones (parsing, validation) run where the request arrived and the costly one
/// ([`Endpoint::answer`], when [`Endpoint::heavy`]) on the blocking pool.
pub trait Endpoint {
    /// The request as serde reads it (its schema names the fields an unknown one is told of).
    type Request: DeserializeOwned + utoipa::ToSchema;
    /// The request validated into domain values (SI units, checked limits, parsed poses).
    type Valid: Send + 'static;

    /// The common options this endpoint reads (by default one arm, with `model` and `tool`): its
    /// validation checks them, and the OpenAPI document's `arm` values follow.
    const TAKES: Takes = Takes::ONE_ARM;

    /// Reads the body (by default: [`parse_json`]).
    fn parse(body: &[u8], _state: &AppState) -> Result<Self::Request, ApiError> {
        parse_json(body)
    }

    /// Validates the request, collecting every error with its pointer; `accept` is the request's
    /// `Accept` header (for endpoints with pictures).
    fn validate(req: Self::Request, state: &AppState, accept: Option<&str>) -> Result<Self::Valid, ApiError>;

    /// Whether [`Endpoint::answer`] should run off the async workers (a large batch, a search).
    /// By default always: an endpoint whose small requests answer in microseconds says when.
    fn heavy(_valid: &Self::Valid) -> bool {
        true
    }

    /// Computes and writes the answer.
    fn answer(valid: Self::Valid) -> Result<Reply, ApiError>;
}

/// A validated request of an endpoint that takes `"arm": "both"`: one arm's, or both arms'.
// One per request, moved once: the size difference costs nothing.
#[allow(clippy::large_enum_variant)]
pub enum OneOrBoth<One, Both> {
    /// One arm.
    One(One),
    /// Both arms (`"arm": "both"`).
    Both(Box<Both>),
}

/// An answer's body.
#[derive(Debug)]
pub enum Reply {
    /// `application/json` bytes.
    Json(Vec<u8>),
    /// `application/json` in parts (a large batch serialised in parallel), sent one frame each.
    JsonParts(Vec<Bytes>),
    /// Bytes of another media type (a picture).
    Media(&'static str, Vec<u8>),
}

impl Reply {
    /// `value` serialised as JSON.
    pub fn json<T: Serialize>(value: &T) -> Result<Reply, ApiError> {
        crate::api::wire::json::to_vec(value).map(Reply::Json).map_err(serialise_error)
    }

    /// The body's bytes, in one piece.
    pub fn into_bytes(self) -> Vec<u8> {
        match self {
            Reply::Json(b) | Reply::Media(_, b) => b,
            Reply::JsonParts(parts) => {
                let mut out = Vec::with_capacity(parts.iter().map(Bytes::len).sum());
                parts.iter().for_each(|p| out.extend_from_slice(p));
                out
            }
        }
    }

    /// The media type of the body.
    pub fn media_type(&self) -> &'static str {
        match self {
            Reply::Json(_) | Reply::JsonParts(_) => "application/json",
            Reply::Media(t, _) => t,
        }
    }
}

impl IntoResponse for Reply {
    fn into_response(self) -> Response {
        let media = self.media_type();
        let mut res = match self {
            Reply::JsonParts(parts) => Response::new(Body::new(crate::api::fast_fk::body::Parts::new(parts))),
            other => Response::new(Body::from(other.into_bytes())),
        };
        res.headers_mut().insert(header::CONTENT_TYPE, HeaderValue::from_static(media));
        res
    }
}

/// The error of a response that could not be serialised (logged; a bare 500 to the client).
pub fn serialise_error(e: serde_json::Error) -> ApiError {
    tracing::error!(error = %e, "cannot serialise a response");
    ApiError::internal()
}

/// [`Endpoint::parse`], with an unknown field told of the fields known there
/// ([`crate::api::known_fields`]).
fn parse<E: Endpoint>(body: &[u8], state: &AppState) -> Result<E::Request, ApiError> {
    E::parse(body, state).map_err(crate::api::known_fields::explain::<E::Request>)
}

/// [`Endpoint::validate`], likewise: values read during validation (poses, obstacles) meet
/// unknown fields there.
fn validate<E: Endpoint>(
    req: E::Request,
    state: &AppState,
    accept: Option<&str>,
) -> Result<E::Valid, ApiError> {
    E::validate(req, state, accept).map_err(crate::api::known_fields::explain::<E::Request>)
}

/// Runs `E` on a body already known to be a JSON object: parse, validate, answer.
pub fn run<E: Endpoint>(state: &AppState, body: &[u8], accept: Option<&str>) -> Result<Reply, ApiError> {
    let valid = validate::<E>(parse::<E>(body, state)?, state, accept)?;
    E::answer(valid)
}

/// The POST handler of `E`: the same stages as [`run`], with a heavy answer on the blocking pool.
pub async fn post<E: Endpoint>(
    state: AppState,
    body: Bytes,
    accept: Option<&str>,
) -> Result<Response, ApiError> {
    let valid = validate::<E>(parse::<E>(&body, &state)?, &state, accept)?;
    drop(body);
    let reply =
        if E::heavy(&valid) { run_blocking(move || E::answer(valid)).await?? } else { E::answer(valid)? };
    Ok(reply.into_response())
}

/// The compute operations [`crate::api::dispatch`] runs: every compute endpoint, generated with
/// the routes from the one table in [`crate::api`].
pub use crate::api::Op;

/// Declares the POST handler of an [`Endpoint`] and its OpenAPI operation: the 200 answer, the
/// body errors ([`crate::api::error::BodyErrors`]) and a 422 described by `invalid`. The handler
/// passes the `Accept` header to [`Endpoint::validate`] (the endpoints without pictures or CSV
/// ignore it); with `negotiated` the document also lists the 406 it may answer.
///
/// ```ignore
/// post_handler! {
///     /// The geometric Jacobian.
///     jacobian: JacobianOp, "/jacobian", tag "kinematics", body JacobianRequest,
///     ok (status = 200, description = "The Jacobian", body = JacobianResponse),
///     invalid "Invalid request (limits, lengths, names, options)"
/// }
/// ```
macro_rules! post_handler {
    (
        $(#[doc = $doc:literal])*
        negotiated $name:ident: $($rest:tt)*
    ) => {
        $crate::api::endpoint::post_handler! {
            @with [(status = 406, description = "Accept names no supported type", body = $crate::api::error::Problem, content_type = "application/problem+json"),]
            $(#[doc = $doc])* $name: $($rest)*
        }
    };
    (
        @with [$($more:tt)*]
        $(#[doc = $doc:literal])*
        $name:ident: $op:ty, $path:literal, tag $tag:literal, body $req:ident,
        ok ($($ok:tt)*), invalid $invalid:literal
    ) => {
        $(#[doc = $doc])*
        #[utoipa::path(post, path = $path, tag = $tag, request_body = $req, responses(
            ($($ok)*),
            $crate::api::error::BodyErrors,
            $($more)*
            (status = 422, description = $invalid, body = $crate::api::error::Problem, content_type = "application/problem+json"),
        ))]
        pub async fn $name(
            axum::extract::State(state): axum::extract::State<$crate::api::AppState>,
            headers: axum::http::HeaderMap,
            $crate::api::extract::JsonObjectBytes(body): $crate::api::extract::JsonObjectBytes,
        ) -> Result<axum::response::Response, $crate::api::error::ApiError> {
            let accept = headers.get(axum::http::header::ACCEPT).and_then(|v| v.to_str().ok());
            $crate::api::endpoint::post::<$op>(state, body, accept).await
        }
    };
    ($(#[doc = $doc:literal])* $name:ident: $($rest:tt)*) => {
        $crate::api::endpoint::post_handler! { @with [] $(#[doc = $doc])* $name: $($rest)* }
    };
}
pub(crate) use post_handler;

/// Declares the JSON answer of an endpoint that takes `"arm": "both"`, as the OpenAPI document
/// shows it: the one-arm answer or the both-arm one, untagged.
///
/// ```ignore
/// one_or_both_answer! {
///     /// The answer of forward kinematics: one arm's, or with `"arm": "both"` …
///     FkAnswer = FkResponse | FkBothResponse
/// }
/// ```
macro_rules! one_or_both_answer {
    ($(#[$doc:meta])* $name:ident = $one:ty | $both:ty) => {
        $(#[$doc])*
        // Only documents the answer (never built): its variants' sizes do not matter.
        #[allow(clippy::large_enum_variant)]
        #[derive(Debug, serde::Serialize, utoipa::ToSchema)]
        #[serde(untagged)]
        pub enum $name {
            /// One arm (`left` or `right`).
            One($one),
            /// Both arms.
            Both(Box<$both>),
        }
    };
}
pub(crate) use one_or_both_answer;
