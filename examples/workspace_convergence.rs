//! How the voxel volume estimate of the left arm's workspace converges with the number of
//! samples and the voxel size: prints a Markdown table of volume [m³] (and, in brackets, the
//! share of occupied voxels hit only once) for each pair.
//!
//!     cargo run --release --example workspace_convergence [-- --seed S]

use baxter_kinematics::kinematics::workspace::{PositionChain, WorkspaceSpec, sample_workspace};
use baxter_kinematics::model::{Frame, KinematicModel, Robot};

fn main() {
    let seed =
        std::env::args().skip_while(|a| a != "--seed").nth(1).and_then(|s| s.parse().ok()).unwrap_or(0);
    let robot = Robot::embedded();
    let arm = &robot.left;
    let resolutions = [0.1, 0.05, 0.025, 0.01];
    let samples = [10_000u64, 100_000, 1_000_000, 10_000_000];
    print!("| samples |");
    for r in resolutions {
        print!(" h = {r} m |");
    }
    println!();
    println!("|---:|{}", "---:|".repeat(resolutions.len()));
    for n in samples {
        print!("| {n} |");
        for resolution in resolutions {
            let spec = WorkspaceSpec {
                chain: PositionChain::new(
                    arm.chain(KinematicModel::Urdf),
                    None,
                    &arm.x_base_frame(Frame::Base),
                ),
                lower: std::array::from_fn(|k| arm.limits[k].lower),
                upper: std::array::from_fn(|k| arm.limits[k].upper),
                samples: n,
                seed,
                resolution,
                projections: false,
                deadline: None,
            };
            let ws = sample_workspace(&spec).expect("valid spec");
            let once = ws.singleton_voxels as f64 / ws.occupied_voxels.max(1) as f64;
            print!(" {:.3} ({:.0}%) |", ws.volume, 100.0 * once);
        }
        println!();
    }
}
