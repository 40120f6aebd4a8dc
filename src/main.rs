//! The `baxter-kinematics` binary: configuration, tracing, serving and graceful shutdown.

use std::net::{Ipv4Addr, Ipv6Addr, SocketAddr};
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Duration;

use baxter_kinematics::api::ops::OpsConfig;
use baxter_kinematics::api::{self, AppState, ServiceLimits};
use baxter_kinematics::model::{Robot, urdf};
use clap::{Parser, Subcommand};

/// Kinematics and dynamics of the Baxter robot's arms over HTTP/JSON.
///
/// Every option can also be set by the environment variable named beside it. The log level comes
/// from RUST_LOG (default `info`; per-request lines are at `info`, so `RUST_LOG=warn` keeps only
/// warnings and errors).
#[derive(Parser, Debug)]
#[command(name = "baxter-kinematics", version, about, long_about)]
struct Cli {
    /// Load this Baxter URDF instead of the embedded model.
    #[arg(long, global = true, env = "BAXTER_URDF", value_name = "FILE")]
    urdf: Option<PathBuf>,
    /// Load this SRDF (its `disable_collisions` pairs) instead of the embedded one.
    #[arg(long, global = true, env = "BAXTER_SRDF", value_name = "FILE")]
    srdf: Option<PathBuf>,
    /// Folder the URDF's collision meshes are resolved against (`package://pkg/a/b.DAE` tries
    /// DIR/pkg/a/b.DAE, DIR/a/b.DAE, DIR/b.DAE); default: the URDF's folder, or the embedded
    /// meshes for the embedded URDF.
    #[arg(long, global = true, env = "BAXTER_MESH_DIR", value_name = "DIR")]
    mesh_dir: Option<PathBuf>,
    /// Log format on standard error: `human` (default) or `json` (one object a line).
    #[arg(long, global = true, env = "BAXTER_LOG_FORMAT", value_enum, default_value_t = LogFormat::Human)]
    log_format: LogFormat,
    /// `serve`'s options, taken at the top level too: `serve` is the default command, so
    /// `baxter-kinematics --listen ADDR` is `baxter-kinematics serve --listen ADDR`.
    #[command(flatten)]
    serve: ServeArgs,
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum LogFormat {
    /// Human-readable lines.
    Human,
    /// One JSON object per line.
    Json,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Serve the HTTP API (the default).
    Serve(ServeArgs),
    /// Print the OpenAPI document (the committed openapi/openapi.json).
    Openapi,
    /// Check a URDF (the embedded one or --urdf) and print a summary of the model.
    CheckModel,
    /// GET /healthz of a running server (the container health check): exit 0 when it answers 200.
    Healthcheck(HealthcheckArgs),
}

#[derive(clap::Args, Debug)]
struct ServeArgs {
    /// Address to listen on.
    #[arg(long, env = "BAXTER_LISTEN", default_value = "127.0.0.1:8080")]
    listen: SocketAddr,
    /// Largest request body [bytes].
    #[arg(long, env = "BAXTER_BODY_LIMIT", default_value_t = ServiceLimits::default().body_limit)]
    body_limit: usize,
    /// Largest batch of configurations or targets in one request.
    #[arg(long, env = "BAXTER_MAX_BATCH", default_value_t = ServiceLimits::default().max_batch)]
    max_batch: usize,

    /// GET /ws: largest message [bytes]; a larger one closes the stream (code 1009)
    #[arg(long, env = "BAXTER_WS_MAX_MESSAGE", default_value_t = ServiceLimits::default().ws_max_message)]
    ws_max_message: usize,

    /// GET /ws: most answers held for one write (a client that does not read is not read either)
    #[arg(long, env = "BAXTER_WS_MAX_IN_FLIGHT", default_value_t = ServiceLimits::default().ws_max_in_flight)]
    ws_max_in_flight: usize,

    /// GET /ws: close a stream idle for this long [ms]
    #[arg(long, env = "BAXTER_WS_IDLE_TIMEOUT_MS", default_value_t = ServiceLimits::default().ws_idle_timeout_ms)]
    ws_idle_timeout_ms: u64,

    /// GET /ws: most streams open at once; the upgrade of one more is answered 503
    #[arg(long, env = "BAXTER_WS_MAX_STREAMS", default_value_t = ServiceLimits::default().ws_max_streams)]
    ws_max_streams: usize,
    /// Longest time a request may take [ms]; slower ones are answered 503 with Retry-After.
    #[arg(long, env = "BAXTER_REQUEST_TIMEOUT_MS", default_value_t = OpsConfig::default().request_timeout.as_millis() as u64)]
    request_timeout_ms: u64,
    /// Most requests in progress at once; more are shed with 503 and Retry-After (health,
    /// readiness and metrics are never shed).
    #[arg(long, env = "BAXTER_MAX_CONCURRENCY", default_value_t = OpsConfig::default().max_concurrency)]
    max_concurrency: usize,
    /// Retry-After of 503 answers [s].
    #[arg(long, env = "BAXTER_RETRY_AFTER", default_value_t = OpsConfig::default().retry_after_s)]
    retry_after: u64,
    /// Origins allowed by CORS, comma-separated or repeated; `*` allows any. None: no CORS headers.
    #[arg(long = "cors-origin", env = "BAXTER_CORS_ORIGINS", value_delimiter = ',', value_name = "ORIGIN")]
    cors_origins: Vec<String>,
    /// Require `Authorization: Bearer TOKEN` on every request but /healthz and /readyz.
    #[arg(long, env = "BAXTER_AUTH_TOKEN", hide_env_values = true, value_name = "TOKEN")]
    auth_token: Option<String>,
    /// After SIGTERM or SIGINT, longest wait for in-flight requests to finish [s].
    #[arg(long, env = "BAXTER_SHUTDOWN_TIMEOUT", default_value_t = 30)]
    shutdown_timeout: u64,
}

#[derive(clap::Args, Debug)]
struct HealthcheckArgs {
    /// Address the server listens on (an unspecified address such as 0.0.0.0 means loopback).
    #[arg(long, env = "BAXTER_LISTEN", default_value = "127.0.0.1:8080")]
    listen: SocketAddr,
    /// Time limit for connecting and answering [ms].
    #[arg(long, default_value_t = 2000)]
    timeout_ms: u64,
}

fn load_robot(path: Option<&PathBuf>) -> Result<Robot, String> {
    match path {
        Some(p) => urdf::robot_from_urdf_file(p).map_err(|e| e.to_string()),
        None => Ok(Robot::embedded()),
    }
}

/// Whether human log lines may carry ANSI colours: only on a terminal, and not with `NO_COLOR`
/// set (<https://no-color.org>), so that logs redirected to a file or a pipe stay plain text.
fn log_colours(stderr_is_terminal: bool, no_color: Option<std::ffi::OsString>) -> bool {
    stderr_is_terminal && no_color.is_none_or(|v| v.is_empty())
}

fn init_tracing(format: LogFormat) {
    use std::io::IsTerminal;
    let filter = tracing_subscriber::EnvFilter::try_from_default_env().unwrap_or_else(|_| "info".into());
    let ansi = log_colours(std::io::stderr().is_terminal(), std::env::var_os("NO_COLOR"));
    let builder =
        tracing_subscriber::fmt().with_env_filter(filter).with_writer(std::io::stderr).with_ansi(ansi);
    match format {
        LogFormat::Human => builder.init(),
        LogFormat::Json => builder.json().with_current_span(true).with_span_list(false).init(),
    }
}

fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    // No subcommand: serve, with the options given at the top level (or from the environment).
    let command = cli.command.unwrap_or(Command::Serve(cli.serve));
    if let Command::Healthcheck(args) = &command {
        return healthcheck(args);
    }
    init_tracing(cli.log_format);
    let robot = match load_robot(cli.urdf.as_ref()) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return std::process::ExitCode::from(2);
        }
    };
    // The collision model: a missing or unreadable mesh (or SRDF) is refused here, with its path.
    let collision = match baxter_kinematics::collision::CollisionModel::from_files(
        cli.urdf.as_deref(),
        cli.srdf.as_deref(),
        cli.mesh_dir.as_deref(),
    ) {
        Ok(m) => m,
        Err(e) => {
            eprintln!("error: the collision model cannot be built: {e}");
            return std::process::ExitCode::from(2);
        }
    };
    match command {
        Command::Openapi => {
            print!("{}", api::openapi_json());
            std::process::ExitCode::SUCCESS
        }
        Command::Healthcheck(_) => unreachable!("handled above"),
        Command::CheckModel => match baxter_kinematics::kinematics::self_check::self_check(&robot) {
            Ok(()) => {
                for arm in [&robot.left, &robot.right] {
                    println!(
                        "{} arm: 7 joints, hand link {}, moving mass {:.5} kg",
                        arm.side.as_str(),
                        arm.hand_link,
                        arm.total_mass()
                    );
                }
                println!(
                    "collision: {} links with collision geometry, {} convex shapes, {} link pairs checked, {} never checked",
                    collision.links.len(),
                    collision.shapes.len(),
                    collision.pairs.len(),
                    collision.disabled.len()
                );
                std::process::ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("error: {e}");
                std::process::ExitCode::from(2)
            }
        },
        Command::Serve(args) => {
            if let Err(e) = baxter_kinematics::kinematics::self_check::self_check(&robot) {
                eprintln!("error: the model's self-check failed: {e}");
                return std::process::ExitCode::from(2);
            }
            let runtime =
                tokio::runtime::Builder::new_multi_thread().enable_all().build().expect("tokio runtime");
            tracing::info!(
                links = collision.links.len(),
                pairs = collision.pairs.len(),
                source = %collision.source,
                "collision model ready"
            );
            match runtime.block_on(serve(robot, std::sync::Arc::new(collision), args)) {
                Ok(()) => std::process::ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("error: {e}");
                    std::process::ExitCode::from(1)
                }
            }
        }
    }
}

async fn serve(
    robot: Robot,
    collision: Arc<baxter_kinematics::collision::CollisionModel>,
    args: ServeArgs,
) -> Result<(), String> {
    let addr = args.listen;
    let limits = ServiceLimits {
        body_limit: args.body_limit,
        max_batch: args.max_batch,
        ws_max_message: args.ws_max_message.max(1024),
        ws_max_in_flight: args.ws_max_in_flight.max(1),
        ws_idle_timeout_ms: args.ws_idle_timeout_ms.max(1),
        ws_max_streams: args.ws_max_streams.max(1),
    };
    let ops = OpsConfig {
        request_timeout: Duration::from_millis(args.request_timeout_ms.max(1)),
        max_concurrency: args.max_concurrency.max(1),
        retry_after_s: args.retry_after,
        cors_origins: args
            .cors_origins
            .into_iter()
            .map(|o| o.trim().to_string())
            .filter(|o| !o.is_empty())
            .collect(),
        auth_token: args.auth_token.filter(|t| !t.is_empty()),
    };
    let listener = tokio::net::TcpListener::bind(addr).await.map_err(|e| bind_error(addr, &e))?;
    let local = listener.local_addr().map_err(|e| e.to_string())?;
    tracing::info!(
        addr = %local,
        source = %robot.source,
        body_limit = limits.body_limit,
        max_batch = limits.max_batch,
        request_timeout_ms = ops.request_timeout.as_millis() as u64,
        max_concurrency = ops.max_concurrency,
        cors_origins = ?ops.cors_origins,
        auth = ops.auth_token.is_some(),
        "serving"
    );
    let app = api::app_with(AppState::new(robot, limits).with_collision(collision), &ops);
    let signalled = Arc::new(tokio::sync::Notify::new());
    let notify = signalled.clone();
    let server = axum::serve(listener, app).with_graceful_shutdown(async move {
        shutdown_signal().await;
        notify.notify_one();
    });
    let grace = Duration::from_secs(args.shutdown_timeout);
    tokio::select! {
        r = server => {
            r.map_err(|e| e.to_string())?;
            tracing::info!("stopped");
            Ok(())
        }
        _ = async { signalled.notified().await; tokio::time::sleep(grace).await } => {
            tracing::warn!(grace_s = grace.as_secs(), "in-flight requests still running after the grace period; stopping");
            Ok(())
        }
    }
}

/// What to say when the listening socket cannot be bound: the cause, and how to pick another
/// address.
fn bind_error(addr: SocketAddr, e: &std::io::Error) -> String {
    let hint = match e.kind() {
        std::io::ErrorKind::AddrInUse => {
            "another process (perhaps another baxter-kinematics) is listening there; stop it, or \
             choose another address with --listen ADDR or the BAXTER_LISTEN environment variable \
             (e.g. --listen 127.0.0.1:8081)"
        }
        std::io::ErrorKind::PermissionDenied => {
            "ports below 1024 need privileges; choose another address with --listen ADDR or \
             BAXTER_LISTEN (e.g. --listen 127.0.0.1:8080)"
        }
        _ => "choose another address with --listen ADDR or BAXTER_LISTEN",
    };
    format!("cannot listen on {addr}: {e}; {hint}")
}

/// `GET /healthz` over a plain TCP connection: exit 0 on a 200, 1 otherwise (message on stderr).
fn healthcheck(args: &HealthcheckArgs) -> std::process::ExitCode {
    use std::io::{Read, Write};
    let mut addr = args.listen;
    if addr.ip().is_unspecified() {
        addr.set_ip(match addr {
            SocketAddr::V4(_) => Ipv4Addr::LOCALHOST.into(),
            SocketAddr::V6(_) => Ipv6Addr::LOCALHOST.into(),
        });
    }
    let timeout = Duration::from_millis(args.timeout_ms.max(1));
    let result = (|| -> std::io::Result<String> {
        let mut stream = std::net::TcpStream::connect_timeout(&addr, timeout)?;
        stream.set_read_timeout(Some(timeout))?;
        stream.set_write_timeout(Some(timeout))?;
        write!(stream, "GET /healthz HTTP/1.1\r\nHost: {addr}\r\nConnection: close\r\n\r\n")?;
        let mut head = Vec::new();
        stream.take(4096).read_to_end(&mut head)?;
        Ok(String::from_utf8_lossy(&head).lines().next().unwrap_or("").to_string())
    })();
    match result {
        Ok(status_line) if status_line.split_whitespace().nth(1) == Some("200") => {
            println!("ok: {addr} answered {status_line}");
            std::process::ExitCode::SUCCESS
        }
        Ok(status_line) => {
            eprintln!("unhealthy: {addr} answered {status_line:?}");
            std::process::ExitCode::from(1)
        }
        Err(e) => {
            eprintln!("unhealthy: {addr}: {e}");
            std::process::ExitCode::from(1)
        }
    }
}
async fn shutdown_signal() {
    let ctrl_c = async {
        let _ = tokio::signal::ctrl_c().await;
    };
    #[cfg(unix)]
    let terminate = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut s) => {
                s.recv().await;
            }
            Err(_) => std::future::pending::<()>().await,
        }
    };
    #[cfg(not(unix))]
    let terminate = std::future::pending::<()>();
    tokio::select! {
        _ = ctrl_c => {},
        _ = terminate => {},
    }
    tracing::info!("shutting down: finishing in-flight requests");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colours_only_on_a_terminal_without_no_color() {
        assert!(log_colours(true, None));
        assert!(!log_colours(false, None));
        assert!(!log_colours(true, Some("1".into())));
        assert!(log_colours(true, Some("".into())));
    }

    #[test]
    fn address_in_use_names_the_flag_and_the_variable() {
        let addr: SocketAddr = "127.0.0.1:8080".parse().unwrap();
        let msg = bind_error(addr, &std::io::Error::from(std::io::ErrorKind::AddrInUse));
        assert!(msg.starts_with("cannot listen on 127.0.0.1:8080: "), "{msg}");
        assert!(msg.contains("--listen") && msg.contains("BAXTER_LISTEN"), "{msg}");
    }
}
