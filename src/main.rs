//! The `baxter-kinematics` binary: configuration, tracing, serving and graceful shutdown.

use std::net::SocketAddr;
use std::path::PathBuf;

use baxter_kinematics::api::{self, AppState, ServiceLimits};
use baxter_kinematics::model::{Robot, urdf};
use clap::{Parser, Subcommand};

/// Kinematics and dynamics of the Baxter robot's arms over HTTP/JSON.
#[derive(Parser, Debug)]
#[command(name = "baxter-kinematics", version, about)]
struct Cli {
    /// Load this Baxter URDF instead of the embedded model.
    #[arg(long, global = true, env = "BAXTER_URDF", value_name = "FILE")]
    urdf: Option<PathBuf>,
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Serve the HTTP API (the default).
    Serve(ServeArgs),
    /// Print the OpenAPI document (the committed openapi/openapi.json).
    Openapi,
    /// Check a URDF (the embedded one or --urdf) and print a summary of the model.
    CheckModel,
}

#[derive(clap::Args, Debug, Default)]
struct ServeArgs {
    /// Address to listen on.
    #[arg(long, env = "BAXTER_LISTEN", default_value = "127.0.0.1:8080")]
    listen: Option<SocketAddr>,
    /// Largest request body in bytes.
    #[arg(long, env = "BAXTER_BODY_LIMIT", default_value_t = ServiceLimits::default().body_limit)]
    body_limit: usize,
    /// Largest batch of configurations or targets in one request.
    #[arg(long, env = "BAXTER_MAX_BATCH", default_value_t = ServiceLimits::default().max_batch)]
    max_batch: usize,
}

fn load_robot(path: Option<&PathBuf>) -> Result<Robot, String> {
    match path {
        Some(p) => urdf::robot_from_urdf_file(p).map_err(|e| e.to_string()),
        None => Ok(Robot::embedded()),
    }
}

fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    tracing_subscriber::fmt()
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_default_env()
                .unwrap_or_else(|_| "info,tower_http=info".into()),
        )
        .with_writer(std::io::stderr)
        .init();
    let robot = match load_robot(cli.urdf.as_ref()) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return std::process::ExitCode::from(2);
        }
    };
    match cli.command.unwrap_or(Command::Serve(ServeArgs {
        listen: None,
        body_limit: ServiceLimits::default().body_limit,
        max_batch: ServiceLimits::default().max_batch,
    })) {
        Command::Openapi => {
            print!("{}", api::openapi_json());
            std::process::ExitCode::SUCCESS
        }
        Command::CheckModel => match robot.self_check() {
            Ok(()) => {
                for arm in [&robot.left, &robot.right] {
                    println!(
                        "{} arm: 7 joints, hand link {}, moving mass {:.5} kg",
                        arm.side.as_str(),
                        arm.hand_link,
                        arm.total_mass()
                    );
                }
                std::process::ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("error: {e}");
                std::process::ExitCode::from(2)
            }
        },
        Command::Serve(args) => {
            if let Err(e) = robot.self_check() {
                eprintln!("error: the model's self-check failed: {e}");
                return std::process::ExitCode::from(2);
            }
            let addr =
                args.listen.or_else(|| std::env::var("BAXTER_LISTEN").ok().and_then(|s| s.parse().ok()));
            let addr = addr.unwrap_or_else(|| SocketAddr::from(([127, 0, 0, 1], 8080)));
            let limits = ServiceLimits { body_limit: args.body_limit, max_batch: args.max_batch };
            let runtime =
                tokio::runtime::Builder::new_multi_thread().enable_all().build().expect("tokio runtime");
            match runtime.block_on(serve(robot, limits, addr)) {
                Ok(()) => std::process::ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("error: {e}");
                    std::process::ExitCode::from(1)
                }
            }
        }
    }
}

async fn serve(robot: Robot, limits: ServiceLimits, addr: SocketAddr) -> Result<(), String> {
    let listener =
        tokio::net::TcpListener::bind(addr).await.map_err(|e| format!("cannot listen on {addr}: {e}"))?;
    tracing::info!(%addr, source = %robot.source, "serving");
    let app = api::app(AppState::new(robot, limits));
    axum::serve(listener, app).with_graceful_shutdown(shutdown_signal()).await.map_err(|e| e.to_string())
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
