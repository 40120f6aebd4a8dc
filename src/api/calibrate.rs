//! `POST /calibrate`: kinematic calibration from measured positions of a point on the hand
//! ([`crate::calibration`] does the work), and the `model_patch` that `calibration` on other
//! endpoints reads back.

use rand::SeedableRng;
use rand::seq::SliceRandom;
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::AppState;
use super::endpoint::{Endpoint, Reply};
use super::error::{ApiError, Errors};
use super::wire::format::{JSON_OR_PICTURE, choose};
use super::wire::objects::objects_only;
pub use super::wire::options::patch::{ModelPatch, Origin};
use super::wire::{
    AngleUnit, ArmName, ArmSelection, CommonOptions, JointInput, JointsOut, ModelName, OutputFormat,
    Position, Takes, yes,
};
use crate::calibration::{
    self, Estimate, Geometry, LossChoice, Measurement, Param, ParameterSet, Problem, design, export,
    synthetic::Source,
};
use crate::math::Vec3;
use crate::model::{Arm, JOINT_NAMES, JointVector};
use crate::plot::calibration::ResidualPoint;

/// Most measurements in one request.
pub const MAX_MEASUREMENTS: usize = 5_000;
/// Most poses `suggest` answers.
pub const MAX_SUGGEST: u32 = 50;
/// Most Gauss–Newton iterations a request may ask for.
pub const MAX_ITERATIONS: u32 = 200;
/// Default Gauss–Newton iterations.
pub const DEFAULT_ITERATIONS: u32 = 50;
/// Farthest measured position from the base (or the tracker's origin) \[m\].
pub const MAX_DISTANCE_BASE: f64 = 10.0;
/// Farthest measured position from a tracker's origin \[m\].
pub const MAX_DISTANCE_TRACKER: f64 = 100.0;
/// Farthest given point from the hand \[m\].
pub const MAX_POINT_OFFSET: f64 = 2.0;

/// Where measured positions are given.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum MeasurementFrame {
    /// The robot base frame (default).
    #[default]
    Base,
    /// A tracker's own frame, whose pose relative to the base is estimated with the arm.
    Tracker,
}

/// A group of parameters to estimate.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum ParameterGroup {
    /// The seven encoder offsets (always estimated).
    JointOffsets,
    /// Every identifiable length and angle of the chain: each joint origin's position and
    /// orientation in its parent frame and the hand's position (a minimal set is kept).
    Kinematic,
    /// The arm mount's pose in the base frame.
    Base,
}

/// The loss on each measurement's residual length.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum LossName {
    /// Least squares (default).
    #[default]
    Squared,
    /// Huber: squared up to `loss_scale`, linear beyond (robust to outliers).
    Huber,
}

/// One measurement.
#[derive(Clone, Debug, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct MeasurementIn {
    /// The joint readings, in the request's angle unit.
    #[schema(value_type = super::wire::JointVectorSchema)]
    pub joints: JointInput,
    /// The point's measured position in `frame` \[m\].
    pub position: Position,
}

/// A calibration request.
#[derive(Debug, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
#[schema(example = json!({"arm": "left", "point": {"x": 0.0, "y": 0.0, "z": 0.05}, "measurements": [
    {"joints": [0.1, -0.5, 0.2, 1.1, -0.3, 0.9, 0.4], "position": {"x": 0.81, "y": 0.36, "z": 0.12}}]}))]
pub struct CalibrateRequest {
    /// Which arm: `left` (default) or `right`.
    #[schema(nullable = false)]
    #[serde(default, deserialize_with = "super::wire::options::present")]
    pub arm: Option<ArmSelection>,
    /// The nominal model the fit starts from (default `urdf`).
    #[schema(nullable = false)]
    #[serde(default, deserialize_with = "super::wire::options::present")]
    pub model: Option<ModelName>,
    /// Unit of joint readings in the request and of suggested poses (default `rad`); parameters
    /// are always in m and rad.
    #[serde(default)]
    pub angle_unit: AngleUnit,
    /// Reject joint readings outside the URDF limits (default true).
    #[serde(default = "yes")]
    pub check_limits: bool,
    /// The frame of the measured positions: `base` (default) or `tracker`.
    #[serde(default)]
    pub frame: MeasurementFrame,
    /// The measurements (at most 5000).
    pub measurements: Vec<MeasurementIn>,
    /// The measured point in the hand frame \[m\]; left out, it is estimated.
    pub point: Option<Position>,
    /// What to estimate: `joint_offsets` (default), `kinematic`, and `base` (the mount pose).
    pub parameters: Option<Vec<ParameterGroup>>,
    /// `squared` (default) or `huber`.
    #[serde(default)]
    pub loss: LossName,
    /// Huber's kink on a residual's length \[m\] (default: three robust standard deviations of
    /// a least-squares fit's residuals).
    pub loss_scale: Option<f64>,
    /// A share (0 to 0.5) of the measurements kept out of the fit to report its accuracy.
    pub holdout: Option<f64>,
    /// Answer this many poses (1 to 50) to measure next.
    pub suggest: Option<u32>,
    /// Seed of the hold-out draw and of the candidate poses (default 1).
    pub seed: Option<u64>,
    /// Gauss–Newton iteration cap (1 to 200, default 50).
    pub max_iterations: Option<u32>,
    /// `json` (default), or `svg` / `png`: the figure of each measurement's position error
    /// before and after (also chosen by an `Accept: image/svg+xml` or `image/png` header).
    pub format: Option<OutputFormat>,
}

/// One parameter of the answer.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct ParameterOut {
    /// `s1_offset`, `e0_origin_x` (a translation in the parent frame), `e0_origin_rx` (a rotation
    /// about the parent's x axis through the joint's origin), `hand_z`, `mount_rz`, `point_x`,
    /// `tracker_x`.
    pub name: String,
    /// `m` or `rad`.
    pub unit: String,
    /// The joint it belongs to, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub joint: Option<String>,
    /// Its value before the fit (a rotation's is 0: it is a change).
    pub nominal: f64,
    /// Its value after the fit.
    pub value: f64,
    /// `value − nominal`.
    pub change: f64,
    /// The standard error (`null` when not identified).
    pub standard_error: Option<f64>,
    /// Whether the data identify it.
    pub identified: bool,
    /// Whether it was estimated: a parameter another one already covers is kept at its nominal
    /// value (see `unidentifiable`).
    pub estimated: bool,
}

/// Parameters the data cannot tell apart.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct UnidentifiableOut {
    /// The parameters involved.
    pub parameters: Vec<String>,
    /// Their coefficients: for a redundant parameter (first), the change of each other one that
    /// moves the point as a unit change of it does; for a direction the data do not see, its
    /// components (scaled units).
    pub combination: Vec<f64>,
    /// Why.
    pub reason: String,
}

/// Before and after the fit \[m\].
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct BeforeAfter {
    /// The nominal model (with the point and the tracker fitted when estimated).
    pub before: f64,
    /// The calibrated model.
    pub after: f64,
}

/// One measurement's residual (`measured − predicted`, m, in `frame`).
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct ResidualOut {
    /// Before the fit.
    pub before: [f64; 3],
    /// After the fit.
    pub after: [f64; 3],
    /// Length after the fit.
    pub error: f64,
    /// Its weight in the fit (1 for the squared loss; 0 held out).
    pub weight: f64,
    /// Kept out of the fit.
    pub held_out: bool,
    /// Flagged as an outlier.
    pub outlier: bool,
}

/// Accuracy on the held-out measurements \[m\].
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct HoldoutOut {
    /// How many.
    pub count: usize,
    /// Their RMS position error.
    pub rms: BeforeAfter,
    /// Their largest position error.
    pub max: BeforeAfter,
}

/// A DH row.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct DhRowOut {
    /// θ offset \[rad\].
    pub theta_offset: f64,
    /// d \[m\].
    pub d: f64,
    /// a \[m\].
    pub a: f64,
    /// α \[rad\].
    pub alpha: f64,
}

/// The calibrated arm as a standard DH table: `x_base_hand = shoulder · A_1 ⋯ A_7 · hand`, with
/// `A_i = Rz(q_i + θoff_i) · Tz(d_i) · Tx(a_i) · Rx(α_i)`.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct DhOut {
    /// DH frame 0 in the base frame.
    pub shoulder: Origin,
    /// The rows, s0 … w2.
    pub rows: Vec<DhRowOut>,
    /// The hand in DH frame 7 (a turn about z at most).
    pub hand: Origin,
}

/// A pose to measure next.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct SuggestionOut {
    /// Joint readings (request's angle unit), within limits and free of self-collision (the
    /// other arm untucked).
    pub joints: JointsOut,
    /// What it adds: the rise of `log det` of the information matrix (nats).
    pub gain: f64,
}

/// The answer to a calibration.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct CalibrateResponse {
    /// The arm.
    pub arm: ArmName,
    /// The nominal model.
    pub model: ModelName,
    /// The frame of positions and residuals.
    pub frame: MeasurementFrame,
    /// The loss.
    pub loss: LossName,
    /// Huber's kink \[m\] (`null` for the squared loss).
    pub loss_scale: Option<f64>,
    /// Measurements fitted.
    pub fitted: usize,
    /// Every parameter asked for.
    pub parameters: Vec<ParameterOut>,
    /// What the data cannot tell apart, and why.
    pub unidentifiable: Vec<UnidentifiableOut>,
    /// RMS residual length of the fitted measurements \[m\].
    pub residual_rms: BeforeAfter,
    /// Largest residual length of the fitted measurements \[m\].
    pub residual_max: BeforeAfter,
    /// Per measurement, in request order.
    pub residuals: Vec<ResidualOut>,
    /// Indices of measurements flagged as outliers (residual beyond 4 robust standard deviations).
    pub outliers: Vec<usize>,
    /// Accuracy on held-out measurements (with `holdout`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub holdout: Option<HoldoutOut>,
    /// The estimated standard deviation of one measured coordinate \[m\].
    pub sigma: f64,
    /// Condition number of the column-scaled identification Jacobian (`null` when some direction
    /// is not identified).
    pub condition_number: Option<f64>,
    /// Its singular values, largest first.
    pub singular_values: Vec<f64>,
    /// Gauss–Newton iterations.
    pub iterations: usize,
    /// Whether the fit converged before the iteration cap.
    pub converged: bool,
    /// The point in the hand frame (given or estimated) \[m\].
    pub point: Position,
    /// The tracker's pose in the base frame (with `"frame": "tracker"`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tracker: Option<Origin>,
    /// The calibrated arm as a DH table.
    pub dh: DhOut,
    /// The robot's URDF with this arm's joint origins corrected (offsets folded into the
    /// joints' `rpy`): load it with `--urdf`.
    pub urdf: String,
    /// Send this back as `calibration` to compute with the calibrated arm.
    pub model_patch: ModelPatch,
    /// With `suggest`: the poses to measure next.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub suggestions: Option<Vec<SuggestionOut>>,
}

super::endpoint::post_handler! {
    /// Kinematic calibration.
    ///
    /// From measured positions of a point on the hand (in the base frame or a tracker's), the
    /// arm's kinematic errors: encoder offsets, every identifiable length and angle, the mount's
    /// pose, the point and the tracker's pose. The answer gives each parameter with its standard
    /// error and identifiability, what the data cannot tell apart, residuals before and after,
    /// outliers, held-out accuracy, and the calibrated arm as a DH table, URDF text and a
    /// `model_patch` that other endpoints take as `calibration`.
    ///
    /// With `"format": "svg"` or `"png"` (or an `Accept: image/svg+xml` / `image/png` header) the
    /// answer is the figure of each measurement's position error before and after, on a log scale.
    negotiated calibrate: CalibrateOp, "/calibrate", tag "kinematics", body CalibrateRequest,
    ok (status = 200, description = "The calibration, as numbers or as the residual figure", content( (CalibrateResponse = "application/json"), (super::workspace::ImageBytes = "image/svg+xml"), (super::workspace::ImageBytes = "image/png"), )),
    invalid "Invalid request (measurements, limits, too few measurements for the unknowns)"
}

/// The validated request.
pub struct CalibrateValid {
    arm: Arm,
    arm_name: ArmName,
    model: ModelName,
    unit: AngleUnit,
    frame: MeasurementFrame,
    urdf_text: std::sync::Arc<str>,
    collision: std::sync::Arc<crate::collision::CollisionModel>,
    nominal: Geometry,
    point: Option<Vec3>,
    set: ParameterSet,
    loss: LossName,
    loss_scale: Option<f64>,
    data: Vec<Measurement>,
    held_out: Vec<bool>,
    suggest: u32,
    seed: u64,
    max_iterations: u32,
    format: OutputFormat,
}

/// `POST /calibrate` as an [`Endpoint`].
pub struct CalibrateOp;

impl Endpoint for CalibrateOp {
    type Request = CalibrateRequest;
    type Valid = CalibrateValid;
    const TAKES: Takes = Takes { frame: false, tool: false, ..Takes::ONE_ARM };

    fn validate(req: Self::Request, state: &AppState, accept: Option<&str>) -> Result<Self::Valid, ApiError> {
        let format = choose(req.format, accept, JSON_OR_PICTURE)?;
        let mut errors = Errors::default();
        let options = CommonOptions {
            arm: req.arm,
            model: req.model,
            angle_unit: req.angle_unit,
            check_limits: req.check_limits,
            ..Default::default()
        };
        let c = options.validate(Self::TAKES, &mut errors);
        let arm = state.robot.arm(c.side());
        let n = req.measurements.len();
        if n > MAX_MEASUREMENTS {
            return Err(ApiError::invalid_field(
                "/measurements",
                format!("at most {MAX_MEASUREMENTS} measurements, {n} given"),
            ));
        }
        let data = read_measurements(&req, arm, c.unit, c.check_limits, &mut errors);
        let point = req.point.map(|p| p.to_vec());
        if let Some(p) = point
            && !(p.iter().all(|v| v.is_finite()) && p.norm() <= MAX_POINT_OFFSET)
        {
            errors.push("/point", format!("the point is within {MAX_POINT_OFFSET} m of the hand"));
        }
        let groups = req.parameters.clone().unwrap_or_else(|| vec![ParameterGroup::JointOffsets]);
        let set = ParameterSet {
            kinematic: groups.contains(&ParameterGroup::Kinematic),
            base: groups.contains(&ParameterGroup::Base),
            point: point.is_none(),
            tracker: req.frame == MeasurementFrame::Tracker,
        };
        let (holdout, suggest, max_iterations) = check_settings(&req, &mut errors);
        errors.finish()?;
        let seed = req.seed.unwrap_or(1);
        let held_out = held_out(n, holdout, seed);
        let nominal = Geometry::of_arm(arm, c.model.into());
        enough_measurements(&nominal, point, &set, arm, &held_out)?;
        Ok(CalibrateValid {
            arm: arm.clone(),
            arm_name: c.arm,
            model: c.model,
            unit: c.unit,
            frame: req.frame,
            urdf_text: state.robot.urdf_text.clone(),
            collision: state.collision.clone(),
            nominal,
            point,
            set,
            loss: req.loss,
            loss_scale: req.loss_scale,
            data,
            held_out,
            suggest,
            seed,
            max_iterations,
            format,
        })
    }

    fn answer(v: Self::Valid) -> Result<Reply, ApiError> {
        let a = answer(&v)?;
        let Some(image) = v.format.image() else { return Reply::json(&a) };
        let points: Vec<ResidualPoint> = a
            .residuals
            .iter()
            .map(|r| ResidualPoint {
                before: Vec3::from(r.before).norm(),
                after: r.error,
                held_out: r.held_out,
                outlier: r.outlier,
            })
            .collect();
        let title = format!(
            "{} arm: position error per measurement, RMS {:.3} mm before, {:.3} mm after",
            match v.arm_name {
                ArmName::Left => "left",
                ArmName::Right => "right",
            },
            a.residual_rms.before * 1e3,
            a.residual_rms.after * 1e3
        );
        let bytes = crate::plot::calibration::residuals(&points, &title, image).map_err(internal)?;
        Ok(Reply::Media(image.media_type(), bytes))
    }
}

/// The measurements of a request, each pose read as `arm`'s joint positions in `unit` (checked
/// against the limits with `check_limits`) and each position within the frame's reach; errors go
/// to `errors`.
fn read_measurements(
    req: &CalibrateRequest,
    arm: &Arm,
    unit: AngleUnit,
    check_limits: bool,
    errors: &mut Errors,
) -> Vec<Measurement> {
    let reach = match req.frame {
        MeasurementFrame::Base => MAX_DISTANCE_BASE,
        MeasurementFrame::Tracker => MAX_DISTANCE_TRACKER,
    };
    let mut data = Vec::with_capacity(req.measurements.len());
    for (i, m) in req.measurements.iter().enumerate() {
        let q =
            errors.take(m.joints.positions(|| format!("/measurements/{i}/joints"), arm, unit, check_limits));
        let p = m.position.to_vec();
        if !p.iter().all(|v| v.is_finite()) || p.norm() > reach {
            errors.push(
                format!("/measurements/{i}/position"),
                format!("a measured position is within {reach} m of the frame's origin"),
            );
        }
        if let Some(q) = q {
            data.push(Measurement { q, p_frame_point: p });
        }
    }
    data
}

/// The fit's settings, checked (errors go to `errors`): the held-out share, the number of poses
/// to suggest and the iteration cap.
fn check_settings(req: &CalibrateRequest, errors: &mut Errors) -> (f64, u32, u32) {
    match (req.loss, req.loss_scale) {
        (LossName::Squared, Some(_)) => {
            errors.push("/loss_scale", "loss_scale goes with \"loss\": \"huber\"")
        }
        (_, Some(s)) if !(s.is_finite() && s > 0.0 && s <= 1.0) => {
            errors.push("/loss_scale", "loss_scale is a length above 0 and at most 1 m")
        }
        _ => {}
    }
    let holdout = req.holdout.unwrap_or(0.0);
    if !(0.0..=0.5).contains(&holdout) {
        errors.push("/holdout", "holdout is a share from 0 to 0.5");
    }
    let suggest = req.suggest.unwrap_or(0);
    if req.suggest.is_some() && !(1..=MAX_SUGGEST).contains(&suggest) {
        errors.push("/suggest", format!("suggest is 1 to {MAX_SUGGEST} poses"));
    }
    let max_iterations = req.max_iterations.unwrap_or(DEFAULT_ITERATIONS);
    if !(1..=MAX_ITERATIONS).contains(&max_iterations) {
        errors.push("/max_iterations", format!("max_iterations is 1 to {MAX_ITERATIONS}"));
    }
    (holdout, suggest, max_iterations)
}

/// Which of `n` measurements are held out: a share `holdout` of them, drawn with `seed`.
fn held_out(n: usize, holdout: f64, seed: u64) -> Vec<bool> {
    let mut held_out = vec![false; n];
    let k = (holdout * n as f64).round() as usize;
    let mut order: Vec<usize> = (0..n).collect();
    order.shuffle(&mut rand_chacha::ChaCha8Rng::seed_from_u64(seed));
    for &i in &order[..k] {
        held_out[i] = true;
    }
    held_out
}

/// A 422 unless the fitted measurements (`held_out` false) give more equations than the
/// identifiable unknowns of `set` at the `nominal` arm, so that the residual variance is defined.
fn enough_measurements(
    nominal: &Geometry,
    point: Option<Vec3>,
    set: &ParameterSet,
    arm: &Arm,
    held_out: &[bool],
) -> Result<(), ApiError> {
    let candidates = set.candidates();
    let reduced = calibration::structure(nominal, point, set, &arm.limits);
    let p = reduced.kept.len();
    let k = held_out.iter().filter(|h| **h).count();
    let fitted = held_out.len() - k;
    let needed = p / 3 + 1;
    if fitted < needed {
        let held = if k > 0 { format!(" ({k} held out)") } else { String::new() };
        return Err(ApiError::invalid_field(
            "/measurements",
            format!(
                "{p} identifiable unknowns (of the {} asked for) need at least {needed} fitted measurements \
                 (3 coordinates each, more equations than unknowns): {fitted} given{held}, {} more needed",
                candidates.len(),
                needed - fitted
            ),
        ));
    }
    Ok(())
}

fn describe(with: &[(Param, f64)]) -> String {
    if !with.is_empty() && with.iter().all(|(p, _)| matches!(p, Param::Point(_))) {
        return "the estimated point".into();
    }
    if !with.is_empty() && with.iter().all(|(p, _)| matches!(p, Param::Tracker(_))) {
        return "the tracker's pose".into();
    }
    let words: Vec<String> = with.iter().map(|(p, _)| p.words()).collect();
    words.join(", ")
}

fn rms_max(r: &[Vec3]) -> (f64, f64) {
    if r.is_empty() {
        return (0.0, 0.0);
    }
    let rms = (r.iter().map(|v| v.norm_squared()).sum::<f64>() / r.len() as f64).sqrt();
    (rms, r.iter().map(|v| v.norm()).fold(0.0, f64::max))
}

fn internal(e: impl std::fmt::Display) -> ApiError {
    tracing::error!(error = %e, "calibration failed");
    ApiError::internal()
}

/// The measurements of `v` that are fitted (`held_out == false`) or held out (`true`), in request
/// order.
fn measurements_held(v: &CalibrateValid, held_out: bool) -> Vec<Measurement> {
    v.data.iter().zip(&v.held_out).filter(|(_, h)| **h == held_out).map(|(m, _)| *m).collect()
}

/// The whole answer of a validated request.
pub fn answer(v: &CalibrateValid) -> Result<CalibrateResponse, ApiError> {
    let fit_data = measurements_held(v, false);
    let test_data = measurements_held(v, true);
    let loss = match v.loss {
        LossName::Squared => LossChoice::Squared,
        LossName::Huber => LossChoice::Huber(v.loss_scale),
    };
    let problem = Problem {
        nominal: v.nominal,
        point: v.point,
        set: v.set,
        loss,
        data: &fit_data,
        limits: v.arm.limits,
        max_iterations: v.max_iterations as usize,
    };
    let out = calibration::calibrate(&problem).map_err(internal)?;
    let fit = &out.fit;
    identifies_some(fit)?;
    let (est, start) = (&fit.estimate, &out.start);
    let (residuals, outliers) = residuals_out(v, &out);
    let (rms_b, max_b) = rms_max(&out.residuals_before);
    let (rms_a, max_a) = rms_max(&fit.residuals);
    let holdout = (!test_data.is_empty()).then(|| {
        let (rb, mb) = rms_max(&calibration::residuals(start, &test_data));
        let (ra, ma) = rms_max(&calibration::residuals(est, &test_data));
        HoldoutOut {
            count: test_data.len(),
            rms: BeforeAfter { before: rb, after: ra },
            max: BeforeAfter { before: mb, after: ma },
        }
    });
    let urdf = export::patched_urdf(&v.urdf_text, &v.arm, &est.geometry).map_err(internal)?;
    let suggestions = (v.suggest > 0).then(|| suggestions(v, est, fit)).transpose()?;
    Ok(CalibrateResponse {
        arm: v.arm_name,
        model: v.model,
        frame: v.frame,
        loss: v.loss,
        loss_scale: match out.loss {
            calibration::Loss::Huber { scale } => Some(scale),
            calibration::Loss::Squared => None,
        },
        fitted: fit_data.len(),
        parameters: parameters_out(&out),
        unidentifiable: unidentifiable_out(&out),
        residual_rms: BeforeAfter { before: rms_b, after: rms_a },
        residual_max: BeforeAfter { before: max_b, after: max_a },
        residuals,
        outliers,
        holdout,
        sigma: fit.sigma,
        condition_number: fit.condition_number,
        singular_values: fit.singular_values.clone(),
        iterations: fit.iterations,
        converged: fit.converged,
        point: Position::from_vec(&est.p_hand_point),
        tracker: v.set.tracker.then(|| Origin::of(&est.x_frame_base.inverse())),
        dh: dh_out(&est.geometry),
        urdf,
        model_patch: ModelPatch::of(v.arm_name, &est.geometry),
        suggestions,
    })
}

/// A 422 when the measurements identify none of the parameters (the poses are too alike).
fn identifies_some(fit: &calibration::Fit) -> Result<(), ApiError> {
    if fit.params.is_empty() || fit.identified.iter().any(|i| *i) {
        return Ok(());
    }
    let rank = fit.singular_values.len() - fit.unidentified.len();
    let p = fit.params.len();
    Err(ApiError::invalid_field(
        "/measurements",
        format!(
            "these measurements identify none of the {p} parameters (rank {rank} of {p}: the poses are too \
             alike); measure at least {} more in other poses (\"suggest\" proposes some)",
            (p - rank).div_ceil(3)
        ),
    ))
}

/// The value of parameter `p`'s coordinate in estimate `e` (0 for a rotation, which is reported
/// as its change).
fn coordinate(e: &Estimate, p: Param) -> f64 {
    let g = &e.geometry;
    match p {
        Param::Offset(k) => g.joint_offsets[k],
        Param::Origin(k, a) if a < 3 => g.x_parent_joint[k].translation[a],
        Param::Hand(a) => g.x_w2_hand.translation[a],
        Param::Mount(a) if a < 3 => g.x_base_mount.translation[a],
        Param::Point(a) => e.p_hand_point[a],
        _ => 0.0,
    }
}

/// The parameters: the estimated ones, then the redundant ones at their nominal value.
fn parameters_out(out: &calibration::Outcome) -> Vec<ParameterOut> {
    let (fit, start) = (&out.fit, &out.start);
    let mut parameters = Vec::with_capacity(fit.params.len() + out.reduced.dropped.len());
    for (j, p) in fit.params.iter().enumerate() {
        let nominal = coordinate(start, *p);
        let value = if matches!(p, Param::Origin(_, 3..) | Param::Mount(3..) | Param::Tracker(_)) {
            fit.change[j]
        } else {
            coordinate(&fit.estimate, *p)
        };
        parameters.push(ParameterOut {
            name: p.name(),
            unit: p.unit().into(),
            joint: p.joint().map(|k| JOINT_NAMES[k].into()),
            nominal,
            value,
            change: value - nominal,
            standard_error: fit.standard_error[j],
            identified: fit.identified[j],
            estimated: true,
        });
    }
    for d in &out.reduced.dropped {
        let nominal = coordinate(start, d.param);
        parameters.push(ParameterOut {
            name: d.param.name(),
            unit: d.param.unit().into(),
            joint: d.param.joint().map(|k| JOINT_NAMES[k].into()),
            nominal,
            value: nominal,
            change: 0.0,
            standard_error: None,
            identified: false,
            estimated: false,
        });
    }
    parameters
}

/// What cannot be identified: the parameters left out as redundant, with what they turn into,
/// then the combinations that the measurements do not identify.
fn unidentifiable_out(out: &calibration::Outcome) -> Vec<UnidentifiableOut> {
    let mut unidentifiable = Vec::new();
    for d in &out.reduced.dropped {
        let reason = if d.with.is_empty() {
            format!(
                "{} moves nothing the other parameters cannot move; it is kept at its nominal value",
                d.param.words()
            )
        } else {
            format!(
                "{} and {} turn into one another: no measurement of the point can tell them apart, so {} is kept at \
                 its nominal value",
                d.param.words(),
                describe(&d.with),
                d.param.words()
            )
        };
        unidentifiable.push(UnidentifiableOut {
            parameters: std::iter::once(d.param.name()).chain(d.with.iter().map(|(p, _)| p.name())).collect(),
            combination: std::iter::once(1.0).chain(d.with.iter().map(|(_, c)| *c)).collect(),
            reason,
        });
    }
    for c in &out.fit.unidentified {
        let names: Vec<String> = c.params.iter().map(|(p, _)| p.name()).collect();
        let reason = format!(
            "the measurements move {} only together (singular value {:.1e} of the largest): measure in more varied \
             poses (\"suggest\" proposes some)",
            if c.params.len() == 1 { c.params[0].0.words() } else { describe(&c.params) },
            c.relative_singular_value
        );
        unidentifiable.push(UnidentifiableOut {
            parameters: names,
            combination: c.params.iter().map(|(_, x)| *x).collect(),
            reason,
        });
    }
    unidentifiable
}

/// The residuals of every measurement before and after, in request order, and the indices of
/// the outliers among them.
fn residuals_out(v: &CalibrateValid, out: &calibration::Outcome) -> (Vec<ResidualOut>, Vec<usize>) {
    let fit = &out.fit;
    let before_all = calibration::residuals(&out.start, &v.data);
    let after_all = calibration::residuals(&fit.estimate, &v.data);
    let mut fit_index = 0;
    let mut outliers = Vec::new();
    let mut residuals = Vec::with_capacity(v.data.len());
    for i in 0..v.data.len() {
        let (weight, outlier) = if v.held_out[i] {
            (0.0, false)
        } else {
            let w = fit.weights[fit_index];
            let o = out.outliers.contains(&fit_index);
            fit_index += 1;
            (w, o)
        };
        if outlier {
            outliers.push(i);
        }
        residuals.push(ResidualOut {
            before: before_all[i].into(),
            after: after_all[i].into(),
            error: after_all[i].norm(),
            weight,
            held_out: v.held_out[i],
            outlier,
        });
    }
    (residuals, outliers)
}

/// The calibrated geometry as a Denavit–Hartenberg table.
fn dh_out(geometry: &Geometry) -> DhOut {
    let table = export::dh_table(geometry);
    DhOut {
        shoulder: Origin::of(&table.x_base_shoulder),
        rows: table
            .rows
            .iter()
            .map(|r| DhRowOut { theta_offset: r.theta_offset, d: r.d, a: r.a, alpha: r.alpha })
            .collect(),
        hand: Origin::of(&table.x_dh7_hand),
    }
}

/// `suggest` poses: random candidates within limits, free of self-collision with the other arm
/// untucked, chosen greedily for the information they add.
fn suggestions(
    v: &CalibrateValid,
    est: &Estimate,
    fit: &calibration::Fit,
) -> Result<Vec<SuggestionOut>, ApiError> {
    use crate::collision::query::{RobotState, Scene, Scratch};
    let n = v.suggest as usize;
    let wanted = (40 * n).clamp(200, 1000);
    let model = &*v.collision;
    let scene = Scene::new(model);
    let mut scratch = Scratch::new(model);
    let mut src = Source::new(v.seed);
    let mut candidates: Vec<JointVector> = Vec::with_capacity(wanted);
    let side = v.arm.side;
    for _ in 0..wanted * 4 {
        if candidates.len() == wanted {
            break;
        }
        let q = src.pose(&v.arm.limits, 0.95);
        let mut state = RobotState::default();
        *state.arm_mut(side) = q;
        scene.update(&mut scratch, &state);
        if !scene.in_collision(&mut scratch, 0.0) {
            candidates.push(q);
        }
    }
    let fitted = measurements_held(v, false);
    let picks = design::suggest(est, &fit.params, &fitted, &fit.weights, &candidates, n);
    Ok(picks
        .iter()
        .map(|s| SuggestionOut { joints: JointsOut::from_rad(&s.q, v.unit), gain: s.gain })
        .collect())
}

objects_only!(MeasurementIn);
