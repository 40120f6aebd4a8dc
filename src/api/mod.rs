//! The HTTP layer: router, request and response types, validation, problem+json errors and the
//! OpenAPI document.
//!
//! [`app`] builds the whole application from an [`AppState`], so tests can drive it on any
//! listener. Each endpoint lives in its own module; the router is assembled with utoipa-axum so
//! that the OpenAPI document is generated from the handlers themselves.
//!
//! ## Layout
//!
//! | module | what lives there |
//! |---|---|
//! | [`wire`] | what every endpoint shares: [`wire::JointInput`], [`wire::CommonOptions`], the envelope [`wire::Problems`] / [`wire::Answer`], poses, [`wire::format`], pointers |
//! | [`endpoint`] | the one way from a body to an answer: [`endpoint::Endpoint`] (parse → validate → answer), [`endpoint::post`], [`endpoint::Reply`] |
//! | [`extract`], [`error`] | the JSON body extractor and the one problem+json error |
//! | [`fast_fk`] | the fenced FK fast path (batch reader, pose writer, body of parts) |
//! | `fk`, `ik`, `jacobian`, `velocity`, `dynamics`, `workspace`, `trajectory`, `simulate` | one file per endpoint: its request and answer types, validation, a thin handler |
//! | `ik`, `trajectory` | directories: the wire shape and handler in `mod.rs`, the both-arm half in `both.rs` (and `/trajectory`'s one-arm half in `one.rs`, the fields it shares with `/simulate` in `fields.rs`) |
//! | [`ws`] | `GET /ws`: a WebSocket stream of requests run through [`dispatch`], IK tracking |
//! | [`sdk_ik`] | the Baxter SDK's IK service route (JSON in and out; [`crate::sdk`] does the work) |
//! | [`robot`], [`metrics`], [`ops`] | `GET /robot`, health, metrics; the operations layers |
//!
//! ## One way to read and answer, with or without HTTP
//!
//! Every compute endpoint is an [`endpoint::Endpoint`]: `parse` (serde, with pointers), `validate`
//! (every error with its pointer, into domain values), `answer` (compute and write). The POST
//! handler is `post::<E>(state, body, accept)`; [`dispatch`] runs the very same stages on a body
//! of bytes without axum's extractor, for a WebSocket stream or any other transport:
//!
//! ```no_run
//! # use baxter_kinematics::api::{AppState, ServiceLimits, dispatch, endpoint::Op};
//! # use baxter_kinematics::model::Robot;
//! let state = AppState::new(Robot::embedded(), ServiceLimits::default());
//! let (status, body) = dispatch(&state, Op::Fk, br#"{"joints": [0, 0, 0, 0, 0, 0, 0]}"#);
//! assert_eq!(status.as_u16(), 200); // `body`: the JSON answer, or the problem+json of the error
//! ```
//!
//! `dispatch` is CPU-bound (a large batch, an IK search): call it from a blocking thread. Every
//! compute endpoint is an [`Op`]: they come from one table (`compute_endpoints!` in this file).
//!
//! ## Adding an endpoint
//!
//! Copy `jacobian.rs`, the smallest whole endpoint:
//! - a request struct with `#[serde(flatten)] common: CommonOptions` and its own fields, and an
//!   answer `Answer<Head, Result>`;
//! - an `impl Endpoint` (its `TAKES`; `validate` with `CommonOptions::validate`,
//!   `Problems::select` and `JointInput::positions`, collecting every error in `Errors`; `answer`);
//! - the handler and its OpenAPI operation, declared by `post_handler!` (no handler is written by
//!   hand);
//! - then one line in the `compute_endpoints!` table of this file (its name, its `Endpoint`, its
//!   handler): that gives it its route, its `arm` values in the document, its [`Op`] and its
//!   place in [`dispatch`] (so `/ws` serves it); and a row in `tests/bad_input.rs`.

pub mod calibrate;
pub mod collision;
pub mod dynamics;
pub mod endpoint;
pub mod error;
pub mod extract;
pub mod fast_fk;
pub mod fk;
pub mod ik;
pub mod jacobian;
pub mod known_fields;
pub mod metrics;
pub mod motion_collisions;
pub mod ops;
pub mod plan;
pub mod robot;
pub mod sdk_ik;
pub mod simulate;
pub mod trajectory;
pub mod velocity;
pub mod wire;
pub mod workspace;
pub mod ws;

use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use axum::Router;
use axum::extract::{DefaultBodyLimit, Request};
use axum::http::{HeaderValue, StatusCode, header};
use axum::middleware::{self, Next};
use axum::response::{IntoResponse, Response};
use utoipa::OpenApi;
use utoipa_axum::router::OpenApiRouter;
use utoipa_axum::routes;

use crate::model::Robot;
use endpoint::Endpoint;
use error::{ApiError, PROBLEM_JSON};
use wire::Takes;

/// Caps that bound the cost of every request.
#[derive(Clone, Debug)]
pub struct ServiceLimits {
    /// Largest request body \[bytes\].
    pub body_limit: usize,
    /// Largest batch (`configurations`, `targets`).
    pub max_batch: usize,
    /// `GET /ws`: largest message \[bytes\]; a larger one closes the stream (code 1009).
    pub ws_max_message: usize,
    /// `GET /ws`: most answers held for one write; a client that does not read its answers is not
    /// read either.
    pub ws_max_in_flight: usize,
    /// `GET /ws`: a stream without a message for this long is closed \[ms\].
    pub ws_idle_timeout_ms: u64,
    /// `GET /ws`: most streams open at once (the upgrade of one more is answered 503).
    pub ws_max_streams: usize,
}

impl Default for ServiceLimits {
    fn default() -> Self {
        Self {
            body_limit: 8 * 1024 * 1024,
            max_batch: 10_000,
            ws_max_message: 1024 * 1024,
            ws_max_in_flight: 256,
            ws_idle_timeout_ms: 60_000,
            ws_max_streams: 256,
        }
    }
}

/// What every handler shares: the immutable model and the service's caps.
#[derive(Clone)]
pub struct AppState {
    /// The robot model.
    pub robot: Arc<Robot>,
    /// Request caps.
    pub limits: Arc<ServiceLimits>,
    /// Set once the model's self-check has passed.
    pub ready: Arc<AtomicBool>,
    /// The collision model of the whole robot.
    pub collision: Arc<crate::collision::CollisionModel>,
    /// One permit per open `GET /ws` stream (`limits.ws_max_streams`).
    pub ws_streams: Arc<tokio::sync::Semaphore>,
}

impl AppState {
    /// State for `robot` with `limits`; ready once the model's self-check passes.
    pub fn new(robot: Robot, limits: ServiceLimits) -> Self {
        let ready = crate::kinematics::self_check::self_check(&robot).is_ok();
        let ws_streams = Arc::new(tokio::sync::Semaphore::new(limits.ws_max_streams));
        Self {
            robot: Arc::new(robot),
            limits: Arc::new(limits),
            ready: Arc::new(AtomicBool::new(ready)),
            collision: crate::collision::CollisionModel::embedded_shared(),
            ws_streams,
        }
    }

    /// The same state with another collision model (one loaded with `--urdf`, `--srdf`,
    /// `--mesh-dir`).
    pub fn with_collision(mut self, model: Arc<crate::collision::CollisionModel>) -> Self {
        self.collision = model;
        self
    }
}

/// The OpenAPI document's fixed parts; paths and schemas come from the routes.
#[derive(OpenApi)]
#[openapi(
    info(
        title = "baxter-kinematics",
        description = "Kinematics and dynamics of the Baxter robot's two 7-DOF arms. SI units \
                       (m, rad, s, kg, N·m) unless a request says \"angle_unit\": \"deg\". Every error is \
                       application/problem+json (RFC 9457) with JSON Pointers into the request.",
        license(name = "MIT OR Apache-2.0")
    ),
    tags(
        (name = "kinematics", description = "Forward and inverse kinematics, Jacobians, velocities, workspace"),
        (name = "dynamics", description = "Inverse and forward dynamics, mass and Coriolis matrices, energies, simulation"),
        (name = "model", description = "The robot model"),
        (name = "trajectories", description = "Time-scaled joint trajectories through waypoints"),
        (name = "operations", description = "Health and readiness"),
        (name = "streaming", description = "One WebSocket, many requests: every compute operation, answered in order"),
        (name = "sdk", description = "The Baxter SDK's own service shapes (baxter_core_msgs), for lab scripts written for the robot"),
    )
)]
struct ApiDoc;

/// Every compute endpoint, once: its operation's name (the `/ws` op, and its path), its
/// [`Endpoint`] and its POST handler (declared with `post_handler!` in its file). From this table
/// come [`Op`], the routes, the document's `takes` list and [`dispatch`]: adding an endpoint is
/// its own file and one line here, and every compute endpoint is reachable over `/ws`.
macro_rules! compute_endpoints {
    ($($(#[doc = $doc:literal])* $variant:ident $name:literal => $module:ident :: $op:ident, $handler:ident;)*) => {
        /// A compute operation: what [`dispatch`] runs, and a `/ws` message's `op`.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum Op {
            $($(#[doc = $doc])* $variant,)*
        }

        impl Op {
            /// Every operation, in the table's order.
            pub const ALL: &'static [Op] = &[$(Op::$variant),*];

            /// The operation's name (its path without the slash).
            pub fn name(self) -> &'static str {
                match self {
                    $(Op::$variant => $name,)*
                }
            }

            /// The operation named `name`, if any.
            pub fn from_name(name: &str) -> Option<Op> {
                Op::ALL.iter().copied().find(|op| op.name() == name)
            }
        }

        /// The compute endpoints' routes, added to `router`.
        fn compute_routes(router: OpenApiRouter<AppState>) -> OpenApiRouter<AppState> {
            router $(.routes(routes!($module::$handler)))*
        }

        /// What each compute endpoint's request takes (for the document's `arm` values).
        fn compute_takes() -> Vec<(std::borrow::Cow<'static, str>, Takes)> {
            vec![$(takes::<$module::$op>()),*]
        }

        /// Runs `op` on `body` through its endpoint's stages.
        fn run_op(state: &AppState, op: Op, body: &[u8]) -> Result<endpoint::Reply, ApiError> {
            match op {
                $(Op::$variant => endpoint::run::<$module::$op>(state, body, None),)*
            }
        }
    };
}

compute_endpoints! {
    /// `POST /fk`.
    Fk "fk" => fk::Fk, fk;
    /// `POST /ik`.
    Ik "ik" => ik::Ik, ik;
    /// `POST /jacobian`.
    Jacobian "jacobian" => jacobian::JacobianOp, jacobian;
    /// `POST /velocity`.
    Velocity "velocity" => velocity::VelocityOp, velocity;
    /// `POST /dynamics`.
    Dynamics "dynamics" => dynamics::DynamicsOp, dynamics;
    /// `POST /collision`.
    Collision "collision" => collision::CollisionOp, collision;
    /// `POST /workspace`.
    Workspace "workspace" => workspace::WorkspaceOp, workspace;
    /// `POST /trajectory`.
    Trajectory "trajectory" => trajectory::TrajectoryOp, trajectory;
    /// `POST /simulate`.
    Simulate "simulate" => simulate::SimulateOp, simulate;
    /// `POST /calibrate`.
    Calibrate "calibrate" => calibrate::CalibrateOp, calibrate;
    /// `POST /plan`.
    Plan "plan" => plan::PlanOp, plan;
}

/// The routes and the OpenAPI document they generate.
fn routes() -> (Router<AppState>, utoipa::openapi::OpenApi) {
    let (router, mut doc) = compute_routes(OpenApiRouter::with_openapi(ApiDoc::openapi()))
        .routes(routes!(robot::robot))
        .routes(routes!(robot::healthz))
        .routes(routes!(robot::readyz))
        .routes(routes!(metrics::metrics))
        .routes(routes!(ws::ws))
        .routes(routes!(sdk_ik::ik_service))
        .split_for_parts();
    ops::document(&mut doc);
    let components = doc.components.get_or_insert_with(Default::default);
    wire::pose::document(components);
    wire::envelope::document(components);
    wire::options::document(components, &compute_takes());
    ik::document(components);
    (router, doc)
}

/// An endpoint's request schema name and the common options it takes, for the document.
fn takes<E: Endpoint>() -> (std::borrow::Cow<'static, str>, Takes)
where
    E::Request: utoipa::ToSchema,
{
    (<E::Request as utoipa::ToSchema>::name(), E::TAKES)
}

/// The OpenAPI 3.1 document of the service (the committed `openapi/openapi.json`).
pub fn openapi() -> utoipa::openapi::OpenApi {
    routes().1
}

/// The OpenAPI document as pretty JSON with a trailing newline.
pub fn openapi_json() -> String {
    let mut s = openapi().to_pretty_json().expect("the OpenAPI document serialises");
    s.push('\n');
    s
}

/// The whole application with the default operations configuration (no authentication, no
/// CORS, the default time and concurrency limits).
pub fn app(state: AppState) -> Router {
    app_with(state, &ops::OpsConfig::default())
}

/// The whole application: the routes, then the operations layers of `ops` around every one.
pub fn app_with(state: AppState, ops: &ops::OpsConfig) -> Router {
    metrics::handle();
    let (router, doc) = routes();
    let doc_json = Arc::new(openapi_json());
    let body_limit = state.limits.body_limit;
    let router = router
        .route(
            "/openapi.json",
            axum::routing::get(move || {
                let doc_json = doc_json.clone();
                async move { ([(header::CONTENT_TYPE, "application/json")], (*doc_json).clone()) }
            }),
        )
        .merge(utoipa_swagger_ui::SwaggerUi::new("/docs").url("/docs/openapi.json", doc))
        .merge(crate::viewer::router())
        .fallback(not_found)
        .method_not_allowed_fallback(method_not_allowed)
        .layer(middleware::from_fn(problem_for_bare_errors))
        .layer(DefaultBodyLimit::max(body_limit))
        .with_state(state);
    ops::apply(router, ops)
}

async fn not_found(req: Request) -> ApiError {
    let mut e = ApiError::not_found(req.uri().path());
    e.detail = format!("{}; the endpoints are {}, /openapi.json and /docs", e.detail, endpoint_list());
    e
}

/// Every documented endpoint as `METHOD /path`, comma-separated, from the OpenAPI document.
fn endpoint_list() -> &'static str {
    static LIST: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    LIST.get_or_init(|| {
        let doc = openapi();
        // The viewer's page is served beside the API, outside the document.
        let mut out = vec!["GET / (the viewer)".to_string()];
        for (path, item) in &doc.paths.paths {
            for (method, op) in [("GET", &item.get), ("POST", &item.post)] {
                if op.is_some() {
                    out.push(format!("{method} {path}"));
                }
            }
        }
        out.join(", ")
    })
}

async fn method_not_allowed(req: Request) -> ApiError {
    ApiError::method_not_allowed(req.method().as_str(), req.uri().path())
}

/// Turns any error response that is not problem+json (a framework rejection, a layer's answer)
/// into one, keeping its status.
async fn problem_for_bare_errors(req: Request, next: Next) -> Response {
    let res = next.run(req).await;
    let status = res.status();
    if !(status.is_client_error() || status.is_server_error()) {
        return res;
    }
    let is_problem =
        res.headers().get(header::CONTENT_TYPE).is_some_and(|v| v.as_bytes() == PROBLEM_JSON.as_bytes());
    if is_problem {
        return res;
    }
    let detail = match status {
        StatusCode::PAYLOAD_TOO_LARGE => "the request body is larger than the limit".to_string(),
        StatusCode::REQUEST_TIMEOUT => "the request took longer than the server's time limit".to_string(),
        s => s.canonical_reason().unwrap_or("error").to_string(),
    };
    let (parts, _) = res.into_parts();
    let mut new = ApiError::from_status(status, detail).into_response();
    for (name, value) in parts.headers.iter() {
        if name != header::CONTENT_TYPE && name != header::CONTENT_LENGTH {
            new.headers_mut().insert(name.clone(), value.clone());
        }
    }
    new.headers_mut().insert(header::CONTENT_TYPE, HeaderValue::from_static(PROBLEM_JSON));
    new
}

/// Runs CPU-bound work on the blocking pool, off the async workers.
pub async fn run_blocking<T, F>(f: F) -> Result<T, ApiError>
where
    F: FnOnce() -> T + Send + 'static,
    T: Send + 'static,
{
    tokio::task::spawn_blocking(f).await.map_err(|e| {
        tracing::error!(error = %e, "blocking task failed");
        ApiError::internal()
    })
}

/// Runs the compute operation `op` on `body` (the JSON request body of its endpoint, as bytes)
/// exactly as its POST handler does: the body must be a JSON object, then parse, validate,
/// compute, answer. Returns the HTTP status the request would have had and the answer's JSON
/// bytes (the response, or the problem+json body of the error).
pub fn dispatch(state: &AppState, op: endpoint::Op, body: &[u8]) -> (StatusCode, Vec<u8>) {
    let reply = extract::check_json_object(body).and_then(|()| run_op(state, op, body));
    match reply {
        Ok(endpoint::Reply::Media(media_type, _)) => {
            // A picture or a CSV table has no place in a stream of JSON answers.
            let e = ApiError::invalid_field(
                "/format",
                format!(
                    "this answer would be {media_type}; answers here are JSON: leave out \"format\", or \
                     POST /{} for it",
                    op.name()
                ),
            );
            (e.status, e.problem_bytes())
        }
        Ok(r) => (StatusCode::OK, r.into_bytes()),
        Err(e) => (e.status, e.problem_bytes()),
    }
}

/// [`dispatch`] with the answer parsed into a `serde_json::Value`.
pub fn dispatch_value(state: &AppState, op: endpoint::Op, body: &[u8]) -> (StatusCode, serde_json::Value) {
    let (status, bytes) = dispatch(state, op, body);
    (status, serde_json::from_slice(&bytes).unwrap_or(serde_json::Value::Null))
}
