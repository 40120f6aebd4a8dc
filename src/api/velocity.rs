//! `POST /velocity`: forward (joint velocities → end-effector twist) and inverse (twist → joint
//! velocities) velocity kinematics, single or batch.

use crate::api::wire::objects::objects_only;
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::AppState;
use super::endpoint::{BLOCKING_BATCH, Endpoint, Reply};
use super::error::{ApiError, Errors, FieldError};
use super::jacobian::{ExpressedInName, svd_succeeded};
use super::wire::envelope::Pointer;
use super::wire::joints::parse_joint_values;
use super::wire::pointer::join as join_pointer;
use super::wire::pose::bounded_or_default;
use super::wire::{
    AngleUnit, Answer, ArmName, Common, CommonOptions, FrameName, Head, JointInput, JointsOut, ModelName,
    Names, Problems, Quantity, Units, Xyz,
};
use crate::kinematics::analysis::{JacobianSvd, NEAR_SINGULAR_THRESHOLD};
use crate::kinematics::jacobian::Axes;
use crate::kinematics::velocity::{
    DEFAULT_MAX_DAMPING, DampingSchedule, InverseMethod, InverseOptions, NullSpaceTask, Twist, forward,
    inverse,
};
use crate::math::Se3;
use crate::model::{Arm, Chain, JOINT_NAMES, JointLimit, JointVector, N_JOINTS};

/// The largest speed accepted in a twist or joint-velocity vector (m/s or rad/s) and the
/// largest objective gain: with them every answer stays finite.
const MAX_RATE: f64 = 1e6;

/// Joint velocities \[rad/s\] from a joint vector, bounded by [`MAX_RATE`].
fn parse_rates(
    v: &JointInput,
    pointer: &str,
    arm: &Arm,
    unit: AngleUnit,
) -> Result<JointVector, Vec<FieldError>> {
    let p = parse_joint_values(&v.to_value(), pointer, arm.side, unit, true, Quantity::Velocity)?;
    let errors: Vec<FieldError> = (0..N_JOINTS)
        .filter(|&k| p.vector()[k].abs() > MAX_RATE)
        .map(|k| FieldError::new(&p.pointers[k], format!("joint velocities are at most {MAX_RATE:e} rad/s")))
        .collect();
    if errors.is_empty() { Ok(p.vector()) } else { Err(errors) }
}

/// An end-effector twist: the velocity of the end-effector point \[m/s\] and the angular
/// velocity \[rad/s, or deg/s with `angle_unit: deg`\], in the axes of `frame` (or of the
/// end-effector with `expressed_in: end_effector`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct TwistDto {
    /// Linear velocity \[m/s\].
    pub linear: Xyz,
    /// Angular velocity \[rad/s or deg/s\].
    pub angular: Xyz,
}

impl TwistDto {
    fn from_si(t: &Twist, unit: AngleUnit) -> Self {
        TwistDto {
            linear: Xyz { x: t[0], y: t[1], z: t[2] },
            angular: Xyz { x: unit.from_rad(t[3]), y: unit.from_rad(t[4]), z: unit.from_rad(t[5]) },
        }
    }

    fn to_si(self, pointer: &str, unit: AngleUnit) -> Result<Twist, Vec<FieldError>> {
        let (l, a) = (self.linear, self.angular);
        let t = Twist::new(l.x, l.y, l.z, unit.to_rad(a.x), unit.to_rad(a.y), unit.to_rad(a.z));
        if t.iter().all(|v| v.abs() <= MAX_RATE) {
            Ok(t)
        } else {
            Err(vec![FieldError::new(
                pointer,
                format!("twist components are at most {MAX_RATE:e} m/s or rad/s"),
            )])
        }
    }
}

/// How the inverse problem is solved.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum MethodName {
    /// Damped least squares, damping only near singularities (Chiaverini 1997), the default.
    #[default]
    Damped,
    /// The Moore–Penrose pseudo-inverse: the minimum-norm solution (unbounded near singularities).
    Pseudoinverse,
}

/// The damping schedule `λ² = (1 − (σ₆/threshold)²) · max²` while `σ₆ < threshold`, else 0.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct DampingIn {
    /// `ε` (m/rad, default 0.04, within [1e-9, 1e3]): damping starts below this smallest
    /// singular value.
    pub threshold: Option<f64>,
    /// `λ_max` (m/rad, default 0.04, within [1e-9, 1e3]): the damping at an exact singularity.
    pub max: Option<f64>,
}

/// A named secondary objective.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum Objective {
    /// Move away from the joint limits (descend Liégeois' distance from mid-range).
    JointLimits,
    /// Increase the manipulability √det(J Jᵀ).
    Manipulability,
}

/// A secondary task projected into the null space `(I − J⁺J)`: exactly one of
/// `joint_velocities` and `objective`.
#[derive(Clone, Debug, PartialEq, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct NullSpaceIn {
    /// Wanted joint velocities (rad/s or deg/s).
    pub joint_velocities: Option<JointInput>,
    /// A named objective whose gradient step is projected.
    pub objective: Option<Objective>,
    /// Step size of the objective (SI, default 1; `z = gain · ∇`).
    pub gain: Option<f64>,
}

/// One problem of a batch: a configuration with either joint velocities or a twist.
#[derive(Clone, Debug, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct VelocityItem {
    /// The configuration.
    pub joints: JointInput,
    /// Forward problem: joint velocities (rad/s or deg/s).
    pub joint_velocities: Option<JointInput>,
    /// Inverse problem: the wanted twist.
    pub twist: Option<TwistDto>,
    /// Secondary task of this item (overrides the request's).
    pub null_space: Option<NullSpaceIn>,
}

/// A velocity request. Single: `joints` with exactly one of `joint_velocities` (forward) and
/// `twist` (inverse). Batch: `configurations`, a list of such objects.
#[derive(Debug, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
#[schema(example = json!({"arm": "left", "joints": {"s0": 0.0, "s1": -0.55, "e0": 0.0, "e1": 0.75, "w0": 0.0, "w1": 1.26, "w2": 0.0}, "twist": {"linear": {"x": 0.05, "y": 0.0, "z": 0.0}, "angular": {"x": 0.0, "y": 0.0, "z": 0.0}}}))]
pub struct VelocityRequest {
    /// The common options (`arm`, `frame`: the twist's axes, `model`, `angle_unit`: also of joint
    /// velocities (deg/s) and angular velocities, `check_limits`, `tool`).
    #[serde(flatten)]
    pub common: CommonOptions,
    /// `frame` (default) or `end_effector`: the axes of the twist.
    #[serde(default)]
    pub expressed_in: ExpressedInName,
    /// The configuration (single problem).
    pub joints: Option<JointInput>,
    /// Forward problem: joint velocities (single problem).
    pub joint_velocities: Option<JointInput>,
    /// Inverse problem: the wanted twist (single problem).
    pub twist: Option<TwistDto>,
    /// A batch of problems; the response has `results` in the same order.
    pub configurations: Option<Vec<VelocityItem>>,
    /// Inverse problem: `damped` (default) or `pseudoinverse`.
    #[serde(default)]
    pub method: MethodName,
    /// Inverse problem: the damping schedule of `damped`.
    pub damping: Option<DampingIn>,
    /// Inverse problem: a secondary task projected into the null space.
    pub null_space: Option<NullSpaceIn>,
    /// Inverse problem: scale the joint velocities down (direction kept) to fit the URDF
    /// velocity limits (default false).
    #[serde(default)]
    pub scale_to_limits: bool,
}

/// Forward or inverse.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    /// Joint velocities → twist.
    #[default]
    Forward,
    /// Twist → joint velocities.
    Inverse,
}

/// Norms of the residual twist.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct ResidualNorm {
    /// ‖linear part‖ \[m/s\].
    pub linear: f64,
    /// ‖angular part‖ \[rad/s or deg/s\].
    pub angular: f64,
}

/// The answer to one velocity problem.
#[serde_with::skip_serializing_none]
#[derive(Debug, Default, Serialize, Deserialize, ToSchema)]
pub struct VelocityResult {
    /// Which problem this was.
    pub direction: Direction,
    /// Forward: the end-effector twist.
    pub twist: Option<TwistDto>,
    /// Inverse: the joint velocities (the input ones for a forward problem are not repeated).
    pub joint_velocities: Option<JointsOut>,
    /// Inverse: the twist the joint velocities achieve, `J q̇`.
    pub achieved_twist: Option<TwistDto>,
    /// Inverse: wanted minus achieved twist.
    pub residual: Option<TwistDto>,
    /// Inverse: norms of `residual`.
    pub residual_norm: Option<ResidualNorm>,
    /// Inverse: the method used.
    pub method: Option<MethodName>,
    /// Inverse: the damping λ used (m/rad; 0 away from singularities and for `pseudoinverse`).
    pub damping: Option<f64>,
    /// Inverse with a secondary task: the null-space term `(I − J⁺J) z` that was added.
    pub null_space_velocities: Option<JointsOut>,
    /// Inverse: the factor the joint velocities were scaled by to fit the limits (1 if not).
    pub scale: Option<f64>,
    /// Inverse: the smallest singular value of the Jacobian (m/rad).
    pub sigma_min: Option<f64>,
    /// Inverse: the numerical rank of the Jacobian.
    pub rank: Option<usize>,
    /// Inverse: whether the smallest singular value is below the damping threshold.
    pub near_singular: Option<bool>,
    /// `|q̇ᵢ| / v_max,i` of the (given or computed) joint velocities.
    pub velocity_limit_ratio: JointsOut,
    /// Whether any joint is over its URDF velocity limit.
    pub exceeds_velocity_limits: bool,
    /// The joints over their limit (short names).
    pub joints_over_velocity_limit: Vec<String>,
}

/// What every velocity answer echoes.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct VelocityHeader {
    /// The arm.
    pub arm: ArmName,
    /// The frame whose axes the twists use (unless `expressed_in` is `end_effector`).
    pub frame: FrameName,
    /// The axes of the twists.
    pub expressed_in: ExpressedInName,
    /// The kinematic model used.
    pub model: ModelName,
    /// Units of the response.
    pub units: Units,
}

impl Head for VelocityHeader {
    const ANSWER: &'static str = "VelocityResponse";
}

/// The answer to a velocity request: the head, then one result's fields or `results`.
pub type VelocityResponse = Answer<VelocityHeader, VelocityResult>;

/// One validated problem.
#[derive(Clone, Copy, Debug)]
enum ItemProblem {
    Forward(JointVector),
    Inverse(Twist, NullSpaceTask),
}

/// Accepted range of the damping schedule's `threshold` and `max` (m/rad).
const DAMPING_RANGE: (f64, f64) = (1e-9, 1e3);

/// The fields of one problem, from the top level or a batch item.
struct RawItem {
    joints: Option<JointInput>,
    joint_velocities: Option<JointInput>,
    twist: Option<TwistDto>,
    null_space: Option<NullSpaceIn>,
}

fn parse_null_space(
    n: &NullSpaceIn,
    pointer: &str,
    arm: &Arm,
    unit: AngleUnit,
) -> Result<NullSpaceTask, Vec<FieldError>> {
    let gain = match n.gain {
        None => 1.0,
        Some(g) if g.abs() <= MAX_RATE => g,
        Some(_) => {
            return Err(vec![FieldError::new(
                join_pointer(pointer, "gain"),
                format!("gain is at most {MAX_RATE:e} in magnitude"),
            )]);
        }
    };
    match (&n.joint_velocities, n.objective) {
        (Some(v), None) => {
            if n.gain.is_some() {
                return Err(vec![FieldError::new(
                    join_pointer(pointer, "gain"),
                    "gain applies to an objective, not to given joint velocities",
                )]);
            }
            let z = parse_rates(v, &join_pointer(pointer, "joint_velocities"), arm, unit)?;
            Ok(NullSpaceTask::JointVelocities(z))
        }
        (None, Some(Objective::JointLimits)) => Ok(NullSpaceTask::JointLimits { gain }),
        (None, Some(Objective::Manipulability)) => Ok(NullSpaceTask::Manipulability { gain }),
        _ => Err(vec![FieldError::new(
            pointer,
            "a null-space task needs exactly one of joint_velocities, objective",
        )]),
    }
}

fn parse_item(
    pointer: Pointer,
    raw: RawItem,
    default_null_space: Option<&NullSpaceIn>,
    arm: &Arm,
    c: &Common,
) -> Result<(JointVector, ItemProblem), Vec<FieldError>> {
    let mut errors = Errors::default();
    let r = parse_item_into(&pointer.get(), raw, default_null_space, arm, c, &mut errors);
    match r {
        Some(v) if errors.is_empty() => Ok(v),
        _ => Err(errors.0),
    }
}

fn parse_item_into(
    p: &str,
    raw: RawItem,
    default_null_space: Option<&NullSpaceIn>,
    arm: &Arm,
    c: &Common,
    errors: &mut Errors,
) -> Option<(JointVector, ItemProblem)> {
    let unit = c.unit;
    let Some(joints) = &raw.joints else {
        errors.push(join_pointer(p, "joints"), "the configuration \"joints\" is missing");
        return None;
    };
    let q = errors.take(joints.positions(|| join_pointer(p, "joints"), arm, unit, c.check_limits));
    let problem = match (&raw.joint_velocities, raw.twist) {
        (Some(v), None) => {
            if raw.null_space.is_some() {
                errors.push(
                    join_pointer(p, "null_space"),
                    "a null-space task applies to the inverse problem (twist)",
                );
                return None;
            }
            let qd = errors.take(parse_rates(v, &join_pointer(p, "joint_velocities"), arm, unit));
            ItemProblem::Forward(qd?)
        }
        (None, Some(t)) => {
            let twist = errors.take(t.to_si(&join_pointer(p, "twist"), unit));
            let ns = match raw.null_space.as_ref().or(default_null_space) {
                None => Some(NullSpaceTask::None),
                Some(n) => {
                    let ptr = if raw.null_space.is_some() {
                        join_pointer(p, "null_space")
                    } else {
                        "/null_space".into()
                    };
                    errors.take(parse_null_space(n, &ptr, arm, unit))
                }
            };
            ItemProblem::Inverse(twist?, ns?)
        }
        (Some(_), Some(_)) => {
            errors.push(p, "give either \"joint_velocities\" (forward) or \"twist\" (inverse), not both");
            return None;
        }
        (None, None) => {
            errors.push(p, "the problem needs \"joint_velocities\" (forward) or \"twist\" (inverse)");
            return None;
        }
    };
    Some((q?, problem))
}

super::endpoint::post_handler! {
    /// Velocity kinematics.
    ///
    /// Forward: `joints` + `joint_velocities` → the end-effector `twist`. Inverse: `joints` +
    /// `twist` → `joint_velocities`, with the Moore–Penrose pseudo-inverse (minimum norm) or, by
    /// default, damped least squares whose damping rises smoothly only near singularities
    /// (Chiaverini 1997: `λ² = (1 − (σ₆/ε)²) λ_max²` while `σ₆ < ε`), an optional secondary task
    /// projected into the null space, and the twist actually achieved with its residual. Joint
    /// speeds are compared with the URDF velocity limits; `scale_to_limits` scales the whole vector
    /// down to fit. Neither or both of `joint_velocities` and `twist` is a 422.
    velocity: VelocityOp, "/velocity", tag "kinematics", body VelocityRequest,
    ok (status = 200, description = "The twist or joint velocities (or a batch of them)", body = VelocityResponse),
    invalid "Invalid request (limits, lengths, names, neither or both of joint_velocities and twist, options)"
}

/// The validated velocity request.
pub struct VelocityProblems {
    common: Common,
    expressed_in: ExpressedInName,
    chain: Chain,
    axes: Axes,
    limits: [JointLimit; N_JOINTS],
    options: InverseOptions,
    method: MethodName,
    threshold: f64,
    problems: Problems<(JointVector, ItemProblem)>,
}

/// `POST /velocity` as an [`Endpoint`].
pub struct VelocityOp;

impl Endpoint for VelocityOp {
    const TAKES: super::wire::Takes = super::wire::Takes { calibration: true, ..super::wire::Takes::ONE_ARM };
    type Request = VelocityRequest;
    type Valid = VelocityProblems;

    fn validate(req: Self::Request, state: &AppState, _: Option<&str>) -> Result<Self::Valid, ApiError> {
        let mut errors = Errors::default();
        let common = req.common.validate(Self::TAKES, &mut errors);
        let single_given = req.joints.is_some() || req.joint_velocities.is_some() || req.twist.is_some();
        let single = single_given.then_some(RawItem {
            joints: req.joints,
            joint_velocities: req.joint_velocities,
            twist: req.twist,
            null_space: None,
        });
        let batch = req.configurations.map(|items| {
            items
                .into_iter()
                .map(|it| RawItem {
                    joints: Some(it.joints),
                    joint_velocities: it.joint_velocities,
                    twist: it.twist,
                    null_space: it.null_space,
                })
                .collect()
        });
        let problems = Problems::select(single, batch, Names::FIELDS, state.limits.max_batch)
            .map_err(|e| errors.fail(e))?;
        let damping = req.damping.unwrap_or_default();
        let threshold = bounded_or_default(
            damping.threshold,
            NEAR_SINGULAR_THRESHOLD,
            DAMPING_RANGE,
            "/damping/threshold",
            &mut errors,
        );
        let max_damping =
            bounded_or_default(damping.max, DEFAULT_MAX_DAMPING, DAMPING_RANGE, "/damping/max", &mut errors);
        let schedule = DampingSchedule { threshold, max_damping };
        let method = match req.method {
            MethodName::Damped => InverseMethod::Damped(schedule),
            MethodName::Pseudoinverse => InverseMethod::PseudoInverse,
        };
        let robot = common.robot(&state.robot);
        let arm = robot.arm(common.side());
        // The request's null-space task: of the single problem, or the default of every batch item.
        let null_space = req.null_space;
        let is_batch = problems.is_batch;
        let problems = problems.validate(&mut errors, |p, mut raw| {
            if !is_batch {
                raw.null_space = null_space.clone();
            }
            parse_item(p, raw, if is_batch { null_space.as_ref() } else { None }, arm, &common)
        });
        errors.finish()?;
        Ok(VelocityProblems {
            common,
            expressed_in: req.expressed_in,
            chain: *arm.chain(common.model.into()),
            axes: Axes::new(arm, common.frame.into(), req.expressed_in.into()),
            limits: arm.limits,
            options: InverseOptions {
                method,
                null_space: NullSpaceTask::None,
                scale_to_limits: req.scale_to_limits,
            },
            method: req.method,
            threshold,
            problems,
        })
    }

    fn heavy(v: &Self::Valid) -> bool {
        v.problems.len() >= BLOCKING_BATCH
    }

    fn answer(v: Self::Valid) -> Result<Reply, ApiError> {
        let c = v.common;
        let results: Option<Vec<VelocityResult>> = v
            .problems
            .items
            .iter()
            .map(|(q, p)| {
                let tool = c.x_hand_tool.as_ref();
                velocity_result(
                    &v.chain,
                    &v.axes,
                    &v.limits,
                    q,
                    p,
                    tool,
                    &v.options,
                    v.method,
                    v.threshold,
                    c.unit,
                )
            })
            .collect();
        let head = VelocityHeader {
            arm: c.arm,
            frame: c.frame,
            expressed_in: v.expressed_in,
            model: c.model,
            units: c.units(),
        };
        Reply::json(&VelocityResponse { head, body: v.problems.answer(svd_succeeded(results)?)? })
    }
}

fn limit_report(qd: &JointVector, limits: &[JointLimit; N_JOINTS]) -> (JointsOut, bool, Vec<String>) {
    let ratio: JointVector = std::array::from_fn(|k| qd[k].abs() / limits[k].velocity);
    // The same slack as the kernel's, so a vector scaled exactly onto its limit is not "over".
    let over: Vec<String> =
        (0..N_JOINTS).filter(|&k| ratio[k] > 1.0 + 1e-12).map(|k| JOINT_NAMES[k].to_string()).collect();
    (JointsOut::from_array(&ratio), !over.is_empty(), over)
}

/// The answer to one problem at configuration `q` \[rad\]; `None` only if the SVD fails.
fn velocity_result(
    chain: &Chain,
    axes: &Axes,
    limits: &[JointLimit; N_JOINTS],
    q: &JointVector,
    problem: &ItemProblem,
    tool: Option<&Se3>,
    options: &InverseOptions,
    method: MethodName,
    threshold: f64,
    unit: AngleUnit,
) -> Option<VelocityResult> {
    let (_, j) = axes.jacobian(chain, q, tool);
    let empty = |direction, ratio, exceeds, over| VelocityResult {
        direction,
        velocity_limit_ratio: ratio,
        exceeds_velocity_limits: exceeds,
        joints_over_velocity_limit: over,
        ..Default::default()
    };
    match problem {
        ItemProblem::Forward(qd) => {
            let (ratio, exceeds, over) = limit_report(qd, limits);
            let mut r = empty(Direction::Forward, ratio, exceeds, over);
            r.twist = Some(TwistDto::from_si(&forward(&j, qd), unit));
            Some(r)
        }
        ItemProblem::Inverse(twist, task) => {
            let svd = JacobianSvd::new(&j)?;
            let opts = InverseOptions { null_space: *task, ..*options };
            let sol = inverse(&j, &svd, twist, q, limits, &opts);
            let (ratio, exceeds, over) = limit_report(&sol.joint_velocities, limits);
            let mut r = empty(Direction::Inverse, ratio, exceeds, over);
            let res = &sol.residual;
            r.joint_velocities = Some(JointsOut::from_rad(&sol.joint_velocities, unit));
            r.achieved_twist = Some(TwistDto::from_si(&sol.achieved_twist, unit));
            r.residual = Some(TwistDto::from_si(res, unit));
            r.residual_norm = Some(ResidualNorm {
                linear: res.fixed_rows::<3>(0).norm(),
                angular: unit.from_rad(res.fixed_rows::<3>(3).norm()),
            });
            r.method = Some(method);
            r.damping = Some(sol.damping);
            if !matches!(task, NullSpaceTask::None) {
                r.null_space_velocities = Some(JointsOut::from_rad(&sol.null_space_velocity, unit));
            }
            r.scale = Some(sol.scale);
            r.sigma_min = Some(sol.sigma_min);
            r.rank = Some(sol.rank);
            r.near_singular = Some(sol.sigma_min < threshold);
            Some(r)
        }
    }
}

objects_only!(NullSpaceIn, VelocityItem; serialize: TwistDto, DampingIn);
