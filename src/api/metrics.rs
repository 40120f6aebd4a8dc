//! Prometheus metrics: request counts, latency histograms and in-flight requests, per route.
//!
//! The recorder is process-global (the `metrics` facade has one), installed the first time an
//! application is built; every application in the process (the tests start many) shares it.
//! Routes are labelled by their template (`MatchedPath`, e.g. `/fk`), never by the raw path, so
//! the number of series stays bounded whatever clients send: unknown paths are `unmatched`.
//!
//! | metric | kind | labels |
//! |---|---|---|
//! | `http_requests_total` | counter | `method`, `route`, `status` |
//! | `http_request_duration_seconds` | histogram \[s\] | `method`, `route`, `status` |
//! | `http_requests_in_flight` | gauge | — |

use std::sync::OnceLock;
use std::time::{Duration, Instant};

use axum::extract::{MatchedPath, Request};
use axum::http::{Method, StatusCode, header};
use axum::response::{IntoResponse, Response};
use metrics::SharedString;
use metrics_exporter_prometheus::{PrometheusBuilder, PrometheusHandle};

/// Upper bounds of the latency histogram's buckets \[s\].
pub const LATENCY_BUCKETS_S: [f64; 16] =
    [0.0001, 0.00025, 0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0];

/// How often the recorder folds recorded samples into its histograms (bounds its memory).
const UPKEEP_EVERY: Duration = Duration::from_secs(5);

static HANDLE: OnceLock<PrometheusHandle> = OnceLock::new();

/// The process's Prometheus handle, installing the recorder (and its upkeep thread) on first use.
pub fn handle() -> &'static PrometheusHandle {
    HANDLE.get_or_init(|| {
        let builder = PrometheusBuilder::new()
            .set_buckets_for_metric(
                metrics_exporter_prometheus::Matcher::Full("http_request_duration_seconds".into()),
                &LATENCY_BUCKETS_S,
            )
            .expect("the bucket list is not empty");
        let recorder = builder.build_recorder();
        let handle = recorder.handle();
        if metrics::set_global_recorder(recorder).is_err() {
            tracing::warn!("another metrics recorder is installed; /metrics will stay empty");
        }
        metrics::describe_counter!("http_requests_total", "HTTP requests answered");
        metrics::describe_counter!("ws_messages_total", "WebSocket messages answered, by op and status");
        metrics::describe_gauge!("ws_streams_open", "WebSocket streams open");
        metrics::describe_histogram!(
            "http_request_duration_seconds",
            metrics::Unit::Seconds,
            "Time from the request's arrival to its response headers"
        );
        metrics::describe_gauge!("http_requests_in_flight", "HTTP requests being processed");
        let upkeep = handle.clone();
        let spawned = std::thread::Builder::new().name("metrics-upkeep".into()).spawn(move || {
            loop {
                std::thread::sleep(UPKEEP_EVERY);
                upkeep.run_upkeep();
            }
        });
        if let Err(e) = spawned {
            tracing::warn!(error = %e, "cannot start the metrics upkeep thread");
        }
        handle
    })
}

/// The method as a label (a fixed set, so clients cannot create series).
fn method_label(m: &Method) -> &'static str {
    match *m {
        Method::GET => "GET",
        Method::POST => "POST",
        Method::PUT => "PUT",
        Method::DELETE => "DELETE",
        Method::HEAD => "HEAD",
        Method::OPTIONS => "OPTIONS",
        Method::PATCH => "PATCH",
        _ => "other",
    }
}

/// Route templates as `&'static str` labels. Their number is bounded by the router's routes
/// (raw paths never get here), so each is leaked once and reused without allocating.
static ROUTES: std::sync::RwLock<Vec<&'static str>> = std::sync::RwLock::new(Vec::new());

fn route_label(req: &Request) -> &'static str {
    let Some(p) = req.extensions().get::<MatchedPath>() else { return "unmatched" };
    let p = p.as_str();
    if let Some(r) = ROUTES.read().ok().and_then(|routes| routes.iter().copied().find(|r| *r == p)) {
        return r;
    }
    let mut routes = match ROUTES.write() {
        Ok(r) => r,
        Err(_) => return "unmatched",
    };
    if let Some(r) = routes.iter().copied().find(|r| *r == p) {
        return r;
    }
    let r: &'static str = Box::leak(p.to_owned().into_boxed_str());
    routes.push(r);
    r
}

fn status_label(status: StatusCode) -> SharedString {
    let s = match status.as_u16() {
        200 => "200",
        400 => "400",
        401 => "401",
        404 => "404",
        405 => "405",
        406 => "406",
        408 => "408",
        413 => "413",
        415 => "415",
        422 => "422",
        500 => "500",
        503 => "503",
        _ => return SharedString::from(status.as_str().to_owned()),
    };
    SharedString::const_str(s)
}

/// One request being measured: counts it in flight until [`Tracker::finish`] (or its drop, when
/// the request is cancelled).
pub struct Tracker {
    started: Instant,
    method: &'static str,
    route: &'static str,
    done: bool,
}

impl Tracker {
    /// Starts measuring `req`.
    pub fn start(req: &Request) -> Self {
        metrics::gauge!("http_requests_in_flight").increment(1.0);
        Tracker {
            started: Instant::now(),
            method: method_label(req.method()),
            route: route_label(req),
            done: false,
        }
    }

    /// Records the answer's status and latency.
    pub fn finish(mut self, status: StatusCode) {
        self.done = true;
        metrics::gauge!("http_requests_in_flight").decrement(1.0);
        let labels = [
            ("method", SharedString::const_str(self.method)),
            ("route", SharedString::const_str(self.route)),
            ("status", status_label(status)),
        ];
        metrics::counter!("http_requests_total", &labels).increment(1);
        metrics::histogram!("http_request_duration_seconds", &labels)
            .record(self.started.elapsed().as_secs_f64());
    }
}

impl Drop for Tracker {
    fn drop(&mut self) {
        if !self.done {
            metrics::gauge!("http_requests_in_flight").decrement(1.0);
        }
    }
}

/// Metrics in the Prometheus text format.
///
/// Request counts and latency histograms per route template, method and status, and the number
/// of requests in flight.
#[utoipa::path(
    get,
    path = "/metrics",
    tag = "operations",
    responses((status = 200, description = "Prometheus text exposition format 0.0.4", body = String, content_type = "text/plain"))
)]
pub async fn metrics() -> Response {
    let body = handle().render();
    ([(header::CONTENT_TYPE, "text/plain; version=0.0.4; charset=utf-8")], body).into_response()
}
