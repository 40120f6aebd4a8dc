//! Samples an arm's reachable workspace and writes the figure (SVG or PNG by the file name's
//! extension) and a summary line.
//!
//!     cargo run --release --example workspace_figure -- [--arm left|right] [--samples N]
//!         [--resolution M] [--seed S] [--size WxH] FILE.png|FILE.svg

use baxter_kinematics::kinematics::workspace::{PositionChain, WorkspaceSpec, sample_workspace};
use baxter_kinematics::model::{Frame, KinematicModel, Robot, Side};
use baxter_kinematics::plot::ImageFormat;
use baxter_kinematics::plot::workspace::{WorkspaceFigure, render};

fn main() {
    let mut side = Side::Left;
    let mut samples = 1_000_000u64;
    let mut resolution = 0.05;
    let mut seed = 0u64;
    let (mut width, mut height) = (1500u32, 600u32);
    let mut out = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || args.next().expect("a value after the option");
        match a.as_str() {
            "--arm" => side = if value() == "right" { Side::Right } else { Side::Left },
            "--samples" => samples = value().parse().expect("--samples N"),
            "--resolution" => resolution = value().parse().expect("--resolution M"),
            "--seed" => seed = value().parse().expect("--seed S"),
            "--size" => {
                let v = value();
                let (w, h) = v.split_once('x').expect("--size WxH");
                (width, height) = (w.parse().expect("width"), h.parse().expect("height"));
            }
            _ => out = Some(a),
        }
    }
    let out = out.expect("an output file");
    let format = if out.ends_with(".svg") { ImageFormat::Svg } else { ImageFormat::Png };
    let robot = Robot::embedded();
    let arm = robot.arm(side);
    let spec = WorkspaceSpec {
        chain: PositionChain::new(arm.chain(KinematicModel::Urdf), None, &arm.x_base_frame(Frame::Base)),
        lower: std::array::from_fn(|k| arm.limits[k].lower),
        upper: std::array::from_fn(|k| arm.limits[k].upper),
        samples,
        seed,
        resolution,
        projections: true,
        deadline: None,
    };
    let t = std::time::Instant::now();
    let ws = sample_workspace(&spec).expect("valid spec");
    let sampled = t.elapsed();
    let fig = WorkspaceFigure { workspace: &ws, arm: side.as_str(), frame: "base", p_frame_base: [0.0; 3] };
    let bytes = render(&fig, format, width, height).expect("figure");
    std::fs::write(&out, bytes).expect("write the figure");
    println!(
        "{} samples in {:.3} s (figure {:.3} s): volume {:.4} m^3 ({} voxels of {} m, {} hit once), reach {:.4}..{:.4} m",
        ws.samples,
        sampled.as_secs_f64(),
        (t.elapsed() - sampled).as_secs_f64(),
        ws.volume,
        ws.occupied_voxels,
        resolution,
        ws.singleton_voxels,
        ws.reach_min,
        ws.reach_max
    );
}
