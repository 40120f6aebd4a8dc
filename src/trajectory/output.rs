//! Output shapes of sampled trajectories, independent of HTTP and JSON: a ROS 1
//! `trajectory_msgs/JointTrajectory`-shaped value (what Baxter's joint trajectory action servers
//! take, one per limb) and CSV text.

use std::fmt::Write;

/// ROS 1 `duration`: whole seconds and nanoseconds (`0 ≤ nsecs < 10⁹`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RosDuration {
    /// Seconds.
    pub secs: i32,
    /// Nanoseconds.
    pub nsecs: i32,
}

impl RosDuration {
    /// `t` \[s\] rounded to the nearest nanosecond (`t ≥ 0`).
    pub fn from_secs_f64(t: f64) -> Self {
        let total = (t.max(0.0) * 1e9).round() as i64;
        Self { secs: (total / 1_000_000_000) as i32, nsecs: (total % 1_000_000_000) as i32 }
    }
}

/// One `trajectory_msgs/JointTrajectoryPoint`.
#[derive(Clone, Debug, PartialEq)]
pub struct JointTrajectoryPoint {
    /// Positions, in `joint_names` order.
    pub positions: Vec<f64>,
    /// Velocities.
    pub velocities: Vec<f64>,
    /// Accelerations.
    pub accelerations: Vec<f64>,
    /// Time from the trajectory's start.
    pub time_from_start: RosDuration,
}

/// A `trajectory_msgs/JointTrajectory` (without its header).
#[derive(Clone, Debug, PartialEq)]
pub struct JointTrajectory {
    /// Full joint names (`left_s0`, …).
    pub joint_names: Vec<String>,
    /// Points, in time order.
    pub points: Vec<JointTrajectoryPoint>,
}

/// The JointTrajectory of the joints `columns` (indices into each sample) named `names`, from
/// samples at `times` \[s\] of positions, velocities and accelerations (in the caller's units).
pub fn joint_trajectory<const N: usize>(
    names: &[String],
    columns: &[usize],
    times: &[f64],
    q: &[[f64; N]],
    v: &[[f64; N]],
    a: &[[f64; N]],
) -> JointTrajectory {
    let pick = |x: &[f64; N]| columns.iter().map(|&c| x[c]).collect::<Vec<f64>>();
    JointTrajectory {
        joint_names: names.to_vec(),
        points: (0..times.len())
            .map(|i| JointTrajectoryPoint {
                positions: pick(&q[i]),
                velocities: pick(&v[i]),
                accelerations: pick(&a[i]),
                time_from_start: RosDuration::from_secs_f64(times[i]),
            })
            .collect(),
    }
}

/// CSV text: a header `time,<j>_position,<j>_velocity,<j>_acceleration,…` for each name, then
/// one row per sample (shortest round-trip decimal numbers).
pub fn csv<const N: usize>(
    names: &[&str; N],
    times: &[f64],
    q: &[[f64; N]],
    v: &[[f64; N]],
    a: &[[f64; N]],
) -> String {
    let mut out = String::with_capacity(32 + times.len() * (1 + 3 * N) * 20);
    out.push_str("time");
    for n in names {
        let _ = write!(out, ",{n}_position,{n}_velocity,{n}_acceleration");
    }
    out.push('\n');
    for i in 0..times.len() {
        // `+ 0.0`: a negative zero is written as 0.
        let _ = write!(out, "{}", times[i] + 0.0);
        for k in 0..N {
            let _ = write!(out, ",{},{},{}", q[i][k] + 0.0, v[i][k] + 0.0, a[i][k] + 0.0);
        }
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn durations_split_into_secs_and_nsecs() {
        assert_eq!(RosDuration::from_secs_f64(1.25), RosDuration { secs: 1, nsecs: 250_000_000 });
        assert_eq!(RosDuration::from_secs_f64(0.001), RosDuration { secs: 0, nsecs: 1_000_000 });
        assert_eq!(RosDuration::from_secs_f64(2.9999999999), RosDuration { secs: 3, nsecs: 0 });
    }

    #[test]
    fn csv_has_a_header_and_one_row_per_sample() {
        let q = [[0.5, -1.0], [0.25, 2.0]];
        let v = [[0.0, 0.0], [1.0, -1.0]];
        let a = [[3.0, 0.0], [0.0, 0.125]];
        let text = csv(&["s0", "s1"], &[0.0, 0.1], &q, &v, &a);
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(
            lines[0],
            "time,s0_position,s0_velocity,s0_acceleration,s1_position,s1_velocity,s1_acceleration"
        );
        assert_eq!(lines[2], "0.1,0.25,1,0,2,-1,0.125");
        assert_eq!(lines.len(), 3);
        // Round trip.
        let back: Vec<f64> = lines[1].split(',').map(|x| x.parse().unwrap()).collect();
        assert_eq!(back, vec![0.0, 0.5, 0.0, 3.0, -1.0, 0.0, 0.0]);
    }

    #[test]
    fn joint_trajectory_picks_the_limb_columns() {
        let q = [[1.0, 2.0, 3.0]];
        let jt = joint_trajectory(&["right_s0".to_string()], &[2], &[0.5], &q, &q, &q);
        assert_eq!(jt.points[0].positions, vec![3.0]);
        assert_eq!(jt.points[0].time_from_start, RosDuration { secs: 0, nsecs: 500_000_000 });
    }
}
