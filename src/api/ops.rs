//! Operations layers that wrap every route: request ids, request logs, metrics, CORS, panic
//! recovery, bearer-token authentication, load shedding and a per-request time limit.
//!
//! [`apply`] puts them around a router, outermost first:
//!
//! | layer | what it does |
//! |---|---|
//! | set request id | keeps a client's `x-request-id`, else makes a UUID |
//! | propagate request id | copies it to the response (every response has one) |
//! | trace | one span per request (method, route, request id), one event per response |
//! | CORS | only with configured origins; answers preflights before authentication |
//! | metrics | [`super::metrics::Tracker`]: counts, latency, in flight (also of refused requests) |
//! | authentication | with a token: `Authorization: Bearer <token>` or 401 (not on /healthz, /readyz, nor the viewer's page and assets: [`crate::viewer::is_public`]) |
//! | load shedding | over `max_concurrency` requests in progress: 503 with `Retry-After` at once |
//! | time limit | a request not answered within `request_timeout`: 503 with `Retry-After` |
//! | catch panic | a panic becomes a generic 500 problem (the cause goes to the log) |
//!
//! Health, readiness and metrics are never shed, so probes and scrapes still answer under
//! overload. [`document`] adds the answers these layers can give to every operation of the
//! OpenAPI document, so the document stays true for endpoints added later.

use std::any::Any;
use std::sync::Arc;
use std::time::Duration;

use axum::Router;
use axum::extract::{MatchedPath, Request, State};
use axum::http::{HeaderName, HeaderValue, Method, StatusCode, header};
use axum::middleware::{self, Next};
use axum::response::{IntoResponse, Response};
use tokio::sync::Semaphore;
use tower::ServiceBuilder;
use tower_http::catch_panic::CatchPanicLayer;
use tower_http::cors::{AllowOrigin, CorsLayer};
use tower_http::request_id::{MakeRequestUuid, PropagateRequestIdLayer, SetRequestIdLayer};
use tower_http::trace::TraceLayer;

use super::error::ApiError;

/// The request id header.
pub const REQUEST_ID: HeaderName = HeaderName::from_static("x-request-id");

/// Paths that need no token: the orchestrator's probes.
pub const UNAUTHENTICATED_PATHS: [&str; 2] = ["/healthz", "/readyz"];

/// Paths never shed under load: probes and the metrics scrape.
pub const UNSHED_PATHS: [&str; 3] = ["/healthz", "/readyz", "/metrics"];

/// Configuration of the operations layers.
#[derive(Clone, Debug)]
pub struct OpsConfig {
    /// Longest time a request may take before it is answered 503.
    pub request_timeout: Duration,
    /// Most requests in progress at once; more are answered 503 at once.
    pub max_concurrency: usize,
    /// The `Retry-After` of 503 answers \[s\].
    pub retry_after_s: u64,
    /// Origins allowed by CORS (`*` for any); empty: no CORS headers.
    pub cors_origins: Vec<String>,
    /// With a token, every request but health and readiness needs `Authorization: Bearer <token>`.
    pub auth_token: Option<String>,
}

impl Default for OpsConfig {
    fn default() -> Self {
        Self {
            request_timeout: Duration::from_secs(30),
            max_concurrency: 512,
            retry_after_s: 1,
            cors_origins: Vec::new(),
            auth_token: None,
        }
    }
}

/// 401: a missing or wrong bearer token.
pub fn unauthorized(detail: impl Into<String>) -> ApiError {
    ApiError::new(StatusCode::UNAUTHORIZED, "unauthorized", "Unauthorized", detail)
}

/// 503: the request took longer than the server's limit.
pub fn timed_out(limit: Duration, retry_after_s: u64) -> ApiError {
    let detail =
        format!("the request was not answered within the server's limit of {} ms", limit.as_millis());
    ApiError {
        retry_after: Some(retry_after_s),
        ..ApiError::new(StatusCode::SERVICE_UNAVAILABLE, "timeout", "Request timed out", detail)
    }
}

/// Puts the operations layers around `router` (see the module docs for the order).
///
/// They are one `ServiceBuilder` stack and one middleware function, so a request pays for one
/// boxed route service rather than one per layer.
pub fn apply(router: Router, config: &OpsConfig) -> Router {
    let shared = Arc::new(Shared {
        semaphore: Arc::new(Semaphore::new(config.max_concurrency.max(1))),
        config: config.clone(),
        token: config
            .auth_token
            .as_ref()
            .filter(|t| !t.is_empty())
            .map(|t| format!("Bearer {t}").into_bytes()),
    });
    router.layer(
        ServiceBuilder::new()
            .layer(SetRequestIdLayer::new(REQUEST_ID, MakeRequestUuid))
            .layer(PropagateRequestIdLayer::new(REQUEST_ID))
            .layer(
                TraceLayer::new_for_http().make_span_with(make_span).on_response(
                    tower_http::trace::DefaultOnResponse::new()
                        .level(tracing::Level::INFO)
                        .latency_unit(tower_http::LatencyUnit::Micros),
                ),
            )
            .option_layer(cors_layer(&config.cors_origins))
            .layer(middleware::from_fn_with_state(shared, operate))
            .layer(CatchPanicLayer::custom(panic_response)),
    )
}

/// Metrics around authentication, load shedding and the time limit, in one middleware.
async fn operate(State(shared): State<Arc<Shared>>, req: Request, next: Next) -> Response {
    let tracker = super::metrics::Tracker::start(&req);
    let res = guarded(&shared, req, next).await;
    tracker.finish(res.status());
    res
}

async fn guarded(shared: &Shared, req: Request, next: Next) -> Response {
    let path = req.uri().path();
    if let Some(token) = shared.token.as_deref() {
        if !UNAUTHENTICATED_PATHS.contains(&path) && !crate::viewer::is_public(path) {
            if let Some(refused) = authenticate(token, req.headers().get(header::AUTHORIZATION)) {
                return refused;
            }
        }
    }
    let _permit = if UNSHED_PATHS.contains(&path) {
        None
    } else {
        match shared.semaphore.clone().try_acquire_owned() {
            Ok(p) => Some(p),
            Err(_) => {
                tracing::warn!(
                    limit = shared.config.max_concurrency,
                    "shedding a request: at the concurrency limit"
                );
                return ApiError::overloaded(shared.config.retry_after_s).into_response();
            }
        }
    };
    let limit = shared.config.request_timeout;
    match tokio::time::timeout(limit, next.run(req)).await {
        Ok(res) => res,
        Err(_) => {
            tracing::warn!(limit_ms = limit.as_millis() as u64, "request timed out");
            timed_out(limit, shared.config.retry_after_s).into_response()
        }
    }
}

struct Shared {
    semaphore: Arc<Semaphore>,
    config: OpsConfig,
    /// `Bearer <token>` as bytes.
    token: Option<Vec<u8>>,
}

fn make_span(req: &Request) -> tracing::Span {
    let route = req.extensions().get::<MatchedPath>().map(|p| p.as_str()).unwrap_or("unmatched");
    let id = req.headers().get(REQUEST_ID).and_then(|v| v.to_str().ok()).unwrap_or("");
    tracing::info_span!("request", method = %req.method(), route, path = %req.uri().path(), request_id = id)
}

fn panic_response(err: Box<dyn Any + Send + 'static>) -> Response {
    let msg = err
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| err.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into());
    tracing::error!(panic = %msg, "a handler panicked");
    ApiError::internal().into_response()
}

fn cors_layer(origins: &[String]) -> Option<CorsLayer> {
    if origins.is_empty() {
        return None;
    }
    let allow = if origins.iter().any(|o| o == "*") {
        AllowOrigin::any()
    } else {
        AllowOrigin::list(origins.iter().filter_map(|o| HeaderValue::from_str(o).ok()))
    };
    Some(
        CorsLayer::new()
            .allow_origin(allow)
            .allow_methods([Method::GET, Method::POST, Method::OPTIONS])
            .allow_headers([header::CONTENT_TYPE, header::AUTHORIZATION, header::ACCEPT, REQUEST_ID])
            .expose_headers([REQUEST_ID, header::RETRY_AFTER, header::WWW_AUTHENTICATE])
            .max_age(Duration::from_secs(600)),
    )
}

/// Compares without an early exit, so the time taken does not reveal how much of a token matched.
fn constant_time_eq(a: &[u8], b: &[u8]) -> bool {
    a.len() == b.len() && a.iter().zip(b).fold(0u8, |acc, (x, y)| acc | (x ^ y)) == 0
}

/// `None` when `given` is the token, else the 401 answer.
fn authenticate(token: &[u8], given: Option<&HeaderValue>) -> Option<Response> {
    let (error, detail) = match given {
        Some(v) if constant_time_eq(v.as_bytes(), token) => return None,
        Some(_) => ("invalid_token", "the bearer token is not valid"),
        None => ("", "this server needs an Authorization: Bearer <token> header"),
    };
    let mut res = unauthorized(detail).into_response();
    let challenge = if error.is_empty() {
        "Bearer realm=\"baxter-kinematics\"".to_string()
    } else {
        format!("Bearer realm=\"baxter-kinematics\", error=\"{error}\"")
    };
    if let Ok(v) = HeaderValue::from_str(&challenge) {
        res.headers_mut().insert(header::WWW_AUTHENTICATE, v);
    }
    Some(res)
}

/// Adds to every operation of `doc` the answers the operations layers can give: 503 (overloaded
/// or timed out, with `Retry-After`) on every operation but health, readiness and metrics, and
/// the optional bearer authentication with its 401 on every operation but health and readiness.
pub fn document(doc: &mut utoipa::openapi::OpenApi) {
    use utoipa::openapi::security::{Http, HttpAuthScheme, SecurityRequirement, SecurityScheme};
    use utoipa::openapi::{
        ContentBuilder, HeaderBuilder, ObjectBuilder, Ref, ResponseBuilder, Type, path::Operation,
    };

    let problem = || ContentBuilder::new().schema(Some(Ref::from_schema_name("Problem"))).build();
    let integer = || ObjectBuilder::new().schema_type(Type::Integer).build();
    let string = || ObjectBuilder::new().schema_type(Type::String).build();
    let unavailable = ResponseBuilder::new()
        .description("Overloaded or timed out; retry after the given seconds")
        .content(super::error::PROBLEM_JSON, problem())
        .header(
            "Retry-After",
            HeaderBuilder::new().schema(Some(integer())).description(Some("Seconds")).build(),
        )
        .build();
    let unauthorized = ResponseBuilder::new()
        .description("Missing or wrong bearer token (only when the server is started with a token)")
        .content(super::error::PROBLEM_JSON, problem())
        .header("WWW-Authenticate", HeaderBuilder::new().schema(Some(string())).build())
        .build();

    let components = doc.components.get_or_insert_with(Default::default);
    let mut bearer = Http::new(HttpAuthScheme::Bearer);
    bearer.description =
        Some("Needed only when the server is started with --auth-token (BAXTER_AUTH_TOKEN)".into());
    components.add_security_scheme("bearer", SecurityScheme::Http(bearer));

    for (path, item) in doc.paths.paths.iter_mut() {
        let ops: [&mut Option<Operation>; 5] =
            [&mut item.get, &mut item.post, &mut item.put, &mut item.delete, &mut item.patch];
        for op in ops.into_iter().flatten() {
            if !UNSHED_PATHS.contains(&path.as_str()) {
                op.responses.responses.entry("503".into()).or_insert_with(|| unavailable.clone().into());
            }
            if !UNAUTHENTICATED_PATHS.contains(&path.as_str()) {
                op.responses.responses.entry("401".into()).or_insert_with(|| unauthorized.clone().into());
                op.security = Some(vec![
                    SecurityRequirement::default(),
                    SecurityRequirement::new("bearer", Vec::<String>::new()),
                ]);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn token_comparison() {
        assert!(constant_time_eq(b"Bearer abc", b"Bearer abc"));
        assert!(!constant_time_eq(b"Bearer abd", b"Bearer abc"));
        assert!(!constant_time_eq(b"Bearer ab", b"Bearer abc"));
    }
}
