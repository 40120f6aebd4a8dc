//! A core [`TrajectoryReport`] as the answers show it: the timed fields of
//! [`TrajectoryCommon`], the samples
//! ([`TrajectorySamples`](super::TrajectorySamples) for one arm's 7 joints,
//! [`TrajectorySamplesPerArm`](super::TrajectorySamplesPerArm) for both arms' 14), the effort
//! report, the CSV. Units are the request's `angle_unit`; torques are always N·m.
//!
//! Any endpoint that answers a timed trajectory (`/trajectory`, a motion planner's timed path)
//! fills its fields with these: build the report in the core
//! ([`crate::trajectory::report::report`] or [`crate::trajectory::report::time_optimal_report`]),
//! then [`TrajectoryCommon::from_report`] and `TrajectorySamples::from_report` (or
//! `TrajectorySamplesPerArm::from_report`).

use std::ops::Range;

use utoipa::openapi::RefOr;
use utoipa::openapi::schema::Schema;

use super::{EffortReport, EffortViolation, PathKind, ProfileName, TrajectoryCommon, to_unit};
use crate::api::endpoint::Reply;
use crate::api::error::ApiError;
use crate::api::ik::both::JointsPerArm;
use crate::api::motion_collisions::CollisionOut;
use crate::api::wire::schema::string_enum;
use crate::api::wire::{AngleUnit, FrameName, JointsOut, ModelName, Units};
use crate::kinematics::dual::{DUAL_JOINTS, split};
use crate::model::{JOINT_NAMES, N_JOINTS};
use crate::trajectory::effort;
use crate::trajectory::output;
use crate::trajectory::report::{ReportError, TrajectoryReport};

/// Both arms' values of a 14-vector (left s0…w2, then right), in `unit`.
pub fn per_arm(v: &[f64; DUAL_JOINTS], unit: AngleUnit) -> JointsPerArm {
    let q = split(v);
    JointsPerArm { left: JointsOut::from_rad(&q.left, unit), right: JointsOut::from_rad(&q.right, unit) }
}

/// What a trajectory answer says besides its report.
#[derive(Clone, Copy, Debug)]
pub struct Heading {
    /// Frame of pose waypoints and of the hand path.
    pub frame: FrameName,
    /// Kinematic model of pose waypoints and of the hand path.
    pub model: ModelName,
    /// Units of the answer.
    pub unit: AngleUnit,
    /// The profile that timed it.
    pub profile: ProfileName,
    /// A time-optimal timing's largest blend deviation \[rad\].
    pub max_deviation: Option<f64>,
}

impl TrajectoryCommon {
    /// The fields of every trajectory answer: `heading`'s, `report`'s timing and sample times
    /// (a Cartesian path when the report has a path outcome), `notes`, and the collision check's
    /// `(collisions, collision_free)` ([`crate::api::motion_collisions::CollisionAnswer::fields`]).
    pub fn from_report<const N: usize>(
        report: &TrajectoryReport<N>,
        heading: &Heading,
        notes: Vec<String>,
        (collisions, collision_free): (Option<Vec<CollisionOut>>, Option<bool>),
    ) -> Self {
        let unit = heading.unit;
        Self {
            frame: heading.frame,
            model: heading.model,
            units: Units::new(unit),
            profile: heading.profile,
            path: if report.path.is_some() { PathKind::Cartesian } else { PathKind::Joint },
            max_deviation: heading.max_deviation.map(|d| unit.from_rad(d)),
            fraction: report.path.map(|p| p.fraction),
            notes,
            duration: report.duration,
            dt: report.dt,
            waypoint_times: report.waypoint_times.clone(),
            within_limits: report.within_limits,
            times: report.times.clone(),
            collisions,
            collision_free,
        }
    }
}

/// The joints `joints` (a range of the report's, `0..7` for one arm; `7..14` for the right arm
/// of both) of a core effort report, as the answer shows it (short joint names).
pub fn effort_out<const N: usize>(r: &effort::EffortReport<N>, joints: Range<usize>) -> EffortReport {
    let pick = |v: &[f64; N]| JointsOut::from_array(&std::array::from_fn(|k| v[joints.start + k]));
    let violations: Vec<EffortViolation> = (r.stretches.iter().filter(|s| joints.contains(&s.joint)))
        .map(|s| EffortViolation {
            joint: JOINT_NAMES[s.joint % N_JOINTS].to_string(),
            from: s.from,
            to: s.to,
            peak: s.peak,
            limit: r.limit[s.joint],
        })
        .collect();
    EffortReport { peak: pick(&r.peak), limit: pick(&r.limit), exceeded: !violations.is_empty(), violations }
}

/// The report's samples as CSV (`format` csv): a header, then time and each joint's position,
/// velocity and acceleration (in `unit`) per sample; `names` head the columns.
pub fn csv_reply<const N: usize>(names: &[&str; N], report: &TrajectoryReport<N>, unit: AngleUnit) -> Reply {
    let (q, v, a) = (
        to_unit(&report.positions, unit),
        to_unit(&report.velocities, unit),
        to_unit(&report.accelerations, unit),
    );
    Reply::Media("text/csv", output::csv(names, &report.times, &q, &v, &a).into_bytes())
}

/// The 422 at `/dt` of a report that cannot be sampled (too many samples); any other failure
/// is the caller's to map before reporting, so it is a 500 here.
pub fn report_error(e: ReportError) -> ApiError {
    match e {
        ReportError::TooManySamples { .. } => ApiError::invalid_field("/dt", e.to_string()),
        ReportError::Timing(_) => {
            tracing::error!(error = %e, "the timing failed while reporting");
            ApiError::internal()
        }
    }
}

/// The OpenAPI schema of a string field with the serde names of `values` as its `enum` list,
/// described by `description` (the field's own doc comment is not used by `schema_with`).
pub fn enum_schema<T: serde::Serialize>(values: &[T], description: &str) -> RefOr<Schema> {
    let names: Vec<String> = (values.iter().filter_map(|v| serde_json::to_value(v).ok()))
        .filter_map(|v| v.as_str().map(str::to_string))
        .collect();
    string_enum(&names.iter().map(String::as_str).collect::<Vec<_>>(), description)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trajectory::effort::EffortStretch;

    #[test]
    fn a_fourteen_joint_effort_report_splits_into_each_arms() {
        let mut limit = [50.0; DUAL_JOINTS];
        limit[N_JOINTS + 1] = 40.0;
        let mut peak = [1.0; DUAL_JOINTS];
        peak[N_JOINTS + 1] = 45.0;
        let stretch = EffortStretch { joint: N_JOINTS + 1, from: 0.1, to: 0.2, peak: 45.0 };
        let r = effort::EffortReport { peak, limit, stretches: vec![stretch] };
        let (left, right) = (effort_out(&r, 0..N_JOINTS), effort_out(&r, N_JOINTS..DUAL_JOINTS));
        assert!(!left.exceeded && left.violations.is_empty() && left.limit.s1 == 50.0);
        assert!(right.exceeded && right.peak.s1 == 45.0 && right.limit.s1 == 40.0);
        assert_eq!(right.violations.len(), 1);
        assert_eq!((right.violations[0].joint.as_str(), right.violations[0].limit), ("s1", 40.0));
    }
}
