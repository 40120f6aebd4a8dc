//! `POST /workspace`: the reachable workspace by seeded Monte Carlo sampling, as numbers (JSON)
//! or as a picture (SVG, PNG) after the seed paper's Figure 4.
//!
//! The request is validated here into a [`WorkspaceSpec`]; the sampling
//! ([`crate::kinematics::workspace`]) and the drawing ([`crate::plot::workspace`]) run on the
//! blocking pool (and rayon inside it) until the request's time budget runs out.

use crate::api::wire::objects::objects_only;
use std::time::{Duration, Instant};

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::AppState;
use super::endpoint::{Endpoint, Reply};
use super::error::{ApiError, Errors, FieldError};
use super::wire::format::{JSON_OR_PICTURE, choose};
use super::wire::joints::{joint_index, outside_limits};
use super::wire::pointer::join as join_pointer;
use super::wire::world::{WorldInput, WorldOptions};
use super::wire::{
    AngleUnit, ArmName, Common, CommonOptions, FrameName, JointInput, ModelName, OutputFormat, Position,
    Quantity, Units,
};
use crate::collision::query::RobotState;
use crate::kinematics::workspace::{
    OccupancySlice, PositionChain, Workspace, WorkspaceError, WorkspaceSpec, sample_workspace,
    sample_workspace_filtered,
};
use crate::model::{Arm, JOINT_NAMES, JointVector, N_JOINTS};
use crate::plot::workspace::{DEFAULT_SIZE, MAX_SIZE, MIN_SIZE, WorkspaceFigure, render};

/// Largest `samples` a request may ask for.
pub const MAX_SAMPLES: u64 = 10_000_000;
/// `samples` when the request gives none.
pub const DEFAULT_SAMPLES: u64 = 100_000;
/// Voxel edge when the request gives none \[m\].
pub const DEFAULT_RESOLUTION: f64 = 0.05;
/// Finest voxel edge a request may ask for \[m\].
pub const MIN_RESOLUTION: f64 = 0.01;
/// Coarsest voxel edge a request may ask for \[m\].
pub const MAX_RESOLUTION: f64 = 1.0;
/// Most points a request may ask for.
pub const MAX_POINTS: u64 = 100_000;
/// Most slices a request may ask for.
pub const MAX_SLICES: usize = 16;
/// Most query points a request may give.
pub const MAX_QUERY: usize = 100_000;
/// Time budget when the request gives none \[ms\].
pub const DEFAULT_TIMEOUT_MS: u64 = 10_000;
/// Largest time budget a request may ask for \[ms\].
pub const MAX_TIMEOUT_MS: u64 = 30_000;

/// A coordinate axis of the request frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum Axis {
    /// x.
    X,
    /// y.
    Y,
    /// z.
    Z,
}

impl Axis {
    fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }

    fn from_index(i: usize) -> Axis {
        match i {
            0 => Axis::X,
            1 => Axis::Y,
            _ => Axis::Z,
        }
    }
}

/// An occupancy slice wanted: the layer of voxels containing the plane `axis = value`.
#[derive(Clone, Copy, Debug, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct SliceIn {
    /// The axis normal to the plane.
    pub axis: Axis,
    /// Where the plane cuts that axis \[m\].
    #[schema(example = 0.3)]
    pub value: f64,
}

/// A sampling sub-range `[lower, upper]` of one joint (angle unit).
#[derive(Clone, Copy, Debug, Deserialize, ToSchema)]
#[schema(value_type = Vec<f64>, min_items = 2, max_items = 2)]
pub struct Range(pub [f64; 2]);

/// A workspace request. Every option has a default; `{}` samples the left arm's whole joint box.
#[derive(Debug, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
#[schema(example = json!({"arm": "left", "samples": 1000000, "seed": 1, "fixed": {"e0": 0.0}, "query": [{"x": 0.7, "y": 0.3, "z": 0.2}]}))]
pub struct WorkspaceRequest {
    /// The common options (`arm`, `frame`: of every position (box, points, slices, queries),
    /// `model`, `angle_unit`: of `ranges`, `fixed`, the tool's rpy and the echoed `joint_ranges`,
    /// `check_limits`: of `ranges` and `fixed`, `tool`: the sampled point becomes the tool's).
    #[serde(flatten)]
    pub common: CommonOptions,
    /// Joint vectors to draw, 1 … 10,000,000 (default 100,000).
    #[schema(value_type = Option<u64>, example = 1000000)]
    pub samples: Option<serde_json::Number>,
    /// Seed of the random streams, 0 … 2⁶⁴−1 (default 0): the same request gives the same
    /// answer, whatever the number of threads.
    #[schema(value_type = Option<u64>, example = 1)]
    pub seed: Option<serde_json::Number>,
    /// Sampling sub-ranges `{"e1": [lower, upper]}` by joint name; joints not named span their
    /// whole limits.
    #[schema(example = json!({"s0": [-0.5, 0.5]}))]
    pub ranges: Option<std::collections::BTreeMap<String, Range>>,
    /// Joints held at a value `{"e0": 0.0}` (or an array of 7).
    #[schema(value_type = Option<Object>, example = json!({"e0": 0.0}))]
    pub fixed: Option<JointInput>,
    /// Voxel edge of the occupancy grid, 0.01 … 1 m (default 0.05).
    #[schema(example = 0.05)]
    pub resolution: Option<f64>,
    /// Return up to this many occupied voxel centres, spread evenly over the occupied voxels
    /// (0 … 100,000; default 0: none).
    pub max_points: Option<u64>,
    /// Occupancy slices wanted (at most 16).
    pub slices: Option<Vec<SliceIn>>,
    /// Points \[m\] to test: each is reachable when its voxel was hit (at most 100,000).
    pub query: Option<Vec<Position>>,
    /// `json`, `svg` or `png`; without it the `Accept` header decides (default JSON).
    pub format: Option<OutputFormat>,
    /// Figure width, 400 … 4000 px (default 1500 for SVG, 3000 for PNG).
    pub width: Option<u32>,
    /// Figure height, 200 … 3000 px (default 600 for SVG, 1200 for PNG; with `collision_free`, 1050
    /// and 2100).
    pub height: Option<u32>,
    /// Time budget, 1 … 30,000 ms (default 10,000); sampling stops when it runs out and the
    /// answer says so (`"status": "timeout"`).
    pub timeout_ms: Option<u64>,
    /// Keep only the samples free of collision (default false): the whole robot, this arm at
    /// the sample, the other arm at `other_arm`, the head at `head_pan`, with `obstacles`,
    /// `attached` and `padding` as in `POST /collision`. The answer's `rejected_samples` counts
    /// the others; every number and the figure are of the kept samples only.
    #[serde(default)]
    pub collision_free: bool,
    /// With `collision_free`: the other arm's joints (default the SDK's untucked pose).
    pub other_arm: Option<JointInput>,
    /// With `collision_free`: the world as in `POST /collision` (`head_pan`, `obstacles`,
    /// `attached`, `padding`).
    #[serde(flatten)]
    pub world: WorldOptions,
}

/// An axis-aligned box \[m\].
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct BoundingBox {
    /// Lowest x, y, z of the sampled positions.
    pub min: Position,
    /// Highest x, y, z of the sampled positions.
    pub max: Position,
}

/// Distances of the sampled positions from the shoulder (the S0 joint frame origin) \[m\].
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct Reach {
    /// Smallest distance.
    pub min: f64,
    /// Largest distance.
    pub max: f64,
    /// The shoulder, in the request frame.
    pub shoulder: Position,
}

/// The occupancy grid the volume was counted on.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct Voxels {
    /// Voxel edge \[m\].
    pub resolution: f64,
    /// Voxels hit by at least one sample.
    pub occupied: u64,
    /// Voxels hit by exactly one sample: `hit_once / samples` estimates the chance that one more
    /// sample finds a new voxel (Good–Turing), so a large share means more samples would still
    /// grow the volume.
    pub hit_once: u64,
    /// Corner of voxel (0, 0, 0) \[m\]; voxel `(i, j, k)` spans `origin + [i, i+1)·resolution` …
    pub origin: Position,
    /// Voxels along x, y, z.
    pub dims: [usize; 3],
}

/// One layer of the occupancy grid.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct SliceOut {
    /// The axis normal to the slice.
    pub axis: Axis,
    /// The value asked for \[m\].
    pub value: f64,
    /// The layer's extent along `axis`, `[low, high)` \[m\].
    #[schema(min_items = 2, max_items = 2)]
    pub layer: [f64; 2],
    /// The slice's columns run along this axis (x for z and y slices, y for x slices).
    pub u_axis: Axis,
    /// The slice's rows run along this axis (y for z slices, z for x and y slices).
    pub v_axis: Axis,
    /// Lower corner of cell (0, 0) along `u_axis` \[m\].
    pub u_min: f64,
    /// Lower corner of cell (0, 0) along `v_axis` \[m\].
    pub v_min: f64,
    /// Cell edge \[m\].
    pub resolution: f64,
    /// Cells hit in this layer.
    pub occupied: u64,
    /// `occupancy[row][column]`: 1 where the voxel was hit; row `r` spans
    /// `v_min + [r, r+1)·resolution`, column `c` spans `u_min + [c, c+1)·resolution`. Empty when
    /// the plane misses the grid.
    pub occupancy: Vec<Vec<u8>>,
}

/// A query point and whether its voxel was hit.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct QueryOut {
    /// x \[m\].
    pub x: f64,
    /// y \[m\].
    pub y: f64,
    /// z \[m\].
    pub z: f64,
    /// Whether a sample landed in the point's voxel.
    pub reachable: bool,
}

/// Whether the sampling finished.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum WorkspaceStatus {
    /// Every sample asked for was drawn.
    Complete,
    /// The time budget ran out first; the numbers are from `samples` samples.
    Timeout,
}

/// The sampled workspace. Every position is in `frame`.
#[derive(Debug, Serialize, Deserialize, ToSchema)]
pub struct WorkspaceResponse {
    /// The arm.
    pub arm: ArmName,
    /// The frame of every position.
    pub frame: FrameName,
    /// The kinematic model.
    pub model: ModelName,
    /// Units of the response.
    pub units: Units,
    /// `complete`, or `timeout` when the budget ran out.
    pub status: WorkspaceStatus,
    /// Samples drawn.
    pub samples: u64,
    /// Samples asked for.
    pub samples_requested: u64,
    /// The seed.
    pub seed: u64,
    /// The box each joint was sampled from, `[lower, upper]` (equal for a fixed joint), in
    /// `angle_unit`.
    pub joint_ranges: JointRanges,
    /// The box around the sampled positions (`null` with no samples).
    pub bounding_box: Option<BoundingBox>,
    /// Reach from the shoulder (`null` with no samples).
    pub reach: Option<Reach>,
    /// Occupied voxels × resolution³ \[m³\]. It converges from below as samples grow, to the
    /// volume of the voxels the workspace touches (slightly above the true volume, by about
    /// surface × resolution / 2).
    pub volume: f64,
    /// The occupancy grid.
    pub voxels: Voxels,
    /// Up to `max_points` occupied voxel centres (with `max_points` > 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub points: Option<Vec<Position>>,
    /// The slices asked for, in order.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub slices: Option<Vec<SliceOut>>,
    /// The query points, in order, with their answers.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub query: Option<Vec<QueryOut>>,
    /// With `collision_free`: samples drawn but in collision, left out of everything else.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rejected_samples: Option<u64>,
}

/// A `[lower, upper]` range per joint, keyed by short name.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct JointRanges {
    /// S0.
    #[schema(min_items = 2, max_items = 2)]
    pub s0: [f64; 2],
    /// S1.
    #[schema(min_items = 2, max_items = 2)]
    pub s1: [f64; 2],
    /// E0.
    #[schema(min_items = 2, max_items = 2)]
    pub e0: [f64; 2],
    /// E1.
    #[schema(min_items = 2, max_items = 2)]
    pub e1: [f64; 2],
    /// W0.
    #[schema(min_items = 2, max_items = 2)]
    pub w0: [f64; 2],
    /// W1.
    #[schema(min_items = 2, max_items = 2)]
    pub w1: [f64; 2],
    /// W2.
    #[schema(min_items = 2, max_items = 2)]
    pub w2: [f64; 2],
}

impl JointRanges {
    fn new(lower: &JointVector, upper: &JointVector, unit: AngleUnit) -> Self {
        let r = |k: usize| [unit.from_rad(lower[k]), unit.from_rad(upper[k])];
        Self { s0: r(0), s1: r(1), e0: r(2), e1: r(3), w0: r(4), w1: r(5), w2: r(6) }
    }
}

/// The OpenAPI schema of binary image bytes.
pub struct ImageBytes;

impl utoipa::PartialSchema for ImageBytes {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        use utoipa::openapi::schema::{KnownFormat, ObjectBuilder, SchemaFormat, Type};
        ObjectBuilder::new()
            .schema_type(Type::String)
            .format(Some(SchemaFormat::KnownFormat(KnownFormat::Binary)))
            .description(Some("The workspace figure"))
            .into()
    }
}

impl utoipa::ToSchema for ImageBytes {}

/// An integer in `[min, max]` given as a JSON number (an integral float such as `1e6` too);
/// `max` is named as the server's cap when `capped`.
fn integer(
    v: &serde_json::Number,
    pointer: &str,
    min: u64,
    max: u64,
    capped: bool,
    errors: &mut Errors,
) -> Option<u64> {
    let n = v.as_u64().or_else(|| {
        v.as_f64()
            .filter(|x| x.fract() == 0.0 && *x >= 0.0 && *x < 18_446_744_073_709_551_616.0)
            .map(|x| x as u64)
    });
    match n {
        Some(n) if (min..=max).contains(&n) => Some(n),
        Some(n) if n > max && capped => {
            errors.push(pointer, format!("at most {max} per request (the server's cap), found {n}"));
            None
        }
        _ => {
            errors.push(pointer, format!("must be an integer from {min} to {max}, found {v}"));
            None
        }
    }
}

/// The sampling box: the joint limits, narrowed by `ranges` and pinned by `fixed` \[rad\].
fn joint_box(
    req: &WorkspaceRequest,
    c: &Common,
    arm: &Arm,
    errors: &mut Errors,
) -> (JointVector, JointVector) {
    let unit = c.unit;
    let u = unit.as_str();
    let mut lower: JointVector = std::array::from_fn(|k| arm.limits[k].lower);
    let mut upper: JointVector = std::array::from_fn(|k| arm.limits[k].upper);
    let outside = |k: usize, x: f64| c.check_limits && outside_limits(arm, k, x);
    let limits_text = |k: usize| {
        format!(
            "[{}, {}] {u} of {} (set \"check_limits\": false to allow it)",
            unit.from_rad(arm.limits[k].lower),
            unit.from_rad(arm.limits[k].upper),
            arm.joint_names[k]
        )
    };
    let mut ranged = [false; N_JOINTS];
    for (key, Range([lo, hi])) in req.ranges.iter().flatten() {
        let p = join_pointer("/ranges", key);
        let k = match joint_index(key, arm.side) {
            Ok(k) => k,
            Err(msg) => {
                errors.push(&p, msg);
                continue;
            }
        };
        if ranged[k] {
            errors.push(&p, format!("joint {} is given twice", JOINT_NAMES[k]));
            continue;
        }
        ranged[k] = true;
        let (lo, hi) = (unit.to_rad(*lo), unit.to_rad(*hi));
        if !(lo.is_finite() && hi.is_finite()) {
            errors.push(&p, "a range is [lower, upper]: two finite numbers");
        } else if lo > hi {
            errors.push(&p, format!("the lower end exceeds the upper end of {}'s range", JOINT_NAMES[k]));
        } else if outside(k, lo) || outside(k, hi) {
            errors.push(
                &p,
                format!("the range of {} leaves the joint limits {}", JOINT_NAMES[k], limits_text(k)),
            );
        } else {
            lower[k] = lo;
            upper[k] = hi;
        }
    }
    if let Some(fixed) = &req.fixed
        && let Some(parsed) = errors.take(fixed.partial("/fixed", arm.side, unit, Quantity::Position))
    {
        for k in 0..N_JOINTS {
            let Some(x) = parsed.values[k] else { continue };
            if ranged[k] {
                errors.push(
                    &parsed.pointers[k],
                    format!("joint {} is both fixed and given a range; give one", JOINT_NAMES[k]),
                );
            } else if outside(k, x) {
                errors.push(
                    &parsed.pointers[k],
                    format!("{} is outside the joint limits {}", JOINT_NAMES[k], limits_text(k)),
                );
            } else {
                lower[k] = x;
                upper[k] = x;
            }
        }
    }
    (lower, upper)
}

/// Everything the blocking job needs: the validated workspace request.
pub struct Job {
    spec: WorkspaceSpec,
    format: OutputFormat,
    /// The asked size; `None`: the format's default.
    size: (Option<u32>, Option<u32>),
    max_points: usize,
    slices: Vec<SliceIn>,
    query: Vec<Position>,
    p_frame_base: [f64; 3],
    header: (ArmName, FrameName, ModelName, AngleUnit),
    /// With `collision_free`: the model, the world and the rest of the robot.
    collision: Option<(std::sync::Arc<crate::collision::CollisionModel>, WorldInput, RobotState)>,
}

enum WorkspaceAnswer {
    Json(Box<WorkspaceResponse>),
    Image(&'static str, Vec<u8>),
}

fn position(p: [f64; 3]) -> Position {
    Position { x: p[0], y: p[1], z: p[2] }
}

fn slice_out(req: SliceIn, slice: Option<OccupancySlice>) -> SliceOut {
    let axis = req.axis.index();
    let (u, v) = match axis {
        0 => (1, 2),
        1 => (0, 2),
        _ => (0, 1),
    };
    match slice {
        Some(s) => SliceOut {
            axis: req.axis,
            value: req.value,
            layer: [s.layer_min, s.layer_min + s.resolution],
            u_axis: Axis::from_index(s.axes[0]),
            v_axis: Axis::from_index(s.axes[1]),
            u_min: s.origin[0],
            v_min: s.origin[1],
            resolution: s.resolution,
            occupied: s.cells.iter().filter(|&&c| c).count() as u64,
            occupancy: s
                .cells
                .chunks(s.dims[0])
                .map(|row| row.iter().map(|&c| u8::from(c)).collect())
                .collect(),
        },
        None => SliceOut {
            axis: req.axis,
            value: req.value,
            layer: [req.value, req.value],
            u_axis: Axis::from_index(u),
            v_axis: Axis::from_index(v),
            u_min: 0.0,
            v_min: 0.0,
            resolution: 0.0,
            occupied: 0,
            occupancy: Vec::new(),
        },
    }
}

fn run_job(job: Job) -> Result<WorkspaceAnswer, WorkspaceError> {
    let (arm, frame, model, unit) = job.header;
    let ws: Workspace = match &job.collision {
        None => sample_workspace(&job.spec)?,
        Some((collision, world, state)) => {
            let scene = world
                .scene(collision)
                .map_err(|_| WorkspaceError::Invalid("the collision scene could not be built"))?;
            let keep = crate::collision::free_sample_filter(&scene, *state, arm.into(), 0.0);
            sample_workspace_filtered(&job.spec, Some(&keep))?
        }
    };
    if let Some(format) = job.format.image() {
        let side: crate::model::Side = arm.into();
        let frame_name = match frame {
            FrameName::Base => "base",
            FrameName::ArmMount => "arm_mount",
            FrameName::Shoulder => "shoulder",
        };
        let fig = WorkspaceFigure {
            workspace: &ws,
            arm: side.as_str(),
            frame: frame_name,
            p_frame_base: job.p_frame_base,
        };
        let default = fig.default_size(format);
        let (width, height) = (job.size.0.unwrap_or(default.0), job.size.1.unwrap_or(default.1));
        let bytes = render(&fig, format, width, height).map_err(|e| {
            tracing::error!(error = %e, "drawing the workspace figure failed");
            WorkspaceError::Invalid("the figure could not be drawn")
        })?;
        return Ok(WorkspaceAnswer::Image(format.media_type(), bytes));
    }
    let any = ws.samples > 0;
    let grid = &ws.grid;
    Ok(WorkspaceAnswer::Json(Box::new(WorkspaceResponse {
        arm,
        frame,
        model,
        units: Units::new(unit),
        status: if ws.timed_out { WorkspaceStatus::Timeout } else { WorkspaceStatus::Complete },
        samples: ws.samples,
        samples_requested: ws.samples_requested,
        seed: job.spec.seed,
        joint_ranges: JointRanges::new(&job.spec.lower, &job.spec.upper, unit),
        bounding_box: any.then(|| BoundingBox { min: position(ws.bbox_min), max: position(ws.bbox_max) }),
        reach: any.then(|| Reach {
            min: ws.reach_min,
            max: ws.reach_max,
            shoulder: position(ws.p_frame_shoulder),
        }),
        volume: ws.volume,
        voxels: Voxels {
            resolution: grid.resolution,
            occupied: ws.occupied_voxels,
            hit_once: ws.singleton_voxels,
            origin: position(grid.origin),
            dims: grid.dims,
        },
        points: (job.max_points > 0)
            .then(|| grid.sample_centres(job.max_points).into_iter().map(position).collect()),
        slices: (!job.slices.is_empty())
            .then(|| job.slices.iter().map(|s| slice_out(*s, grid.slice(s.axis.index(), s.value))).collect()),
        query: (!job.query.is_empty()).then(|| {
            job.query
                .iter()
                .map(|p| QueryOut { x: p.x, y: p.y, z: p.z, reachable: grid.contains([p.x, p.y, p.z]) })
                .collect()
        }),
        rejected_samples: job.collision.is_some().then_some(ws.rejected),
    })))
}

super::endpoint::post_handler! {
    /// Samples the reachable workspace.
    ///
    /// Joint vectors are drawn uniformly from the joint box (the limits, or `ranges`, with `fixed`
    /// joints held), from ChaCha8 streams keyed by `seed`, so the same request always gives the
    /// same answer. Each sample's end-effector position (hand, or `tool`) marks a voxel of a grid
    /// of edge `resolution` aligned with `frame`; `volume` is the occupied voxels × resolution³.
    /// With `"collision_free": true` only the samples free of collision are kept (the whole
    /// robot, obstacles, attached objects, padding) and `rejected_samples` counts the others. With `"format": "svg"` or `"png"` (or an `Accept:
    /// image/svg+xml` / `image/png` header) the answer is a figure: the top, front and side
    /// projections of the samples, shaded by density, with the base and shoulder marked; with
    /// `collision_free` in two rows on one scale, the free-space workspace of every sample drawn
    /// above the collision-free one (default size 1500 × 1050 for SVG, twice that for PNG).
    negotiated workspace: WorkspaceOp, "/workspace", tag "kinematics", body WorkspaceRequest,
    ok (status = 200, description = "The workspace, as numbers or as a figure", content( (WorkspaceResponse = "application/json"), (ImageBytes = "image/svg+xml"), (ImageBytes = "image/png"), )),
    invalid "Invalid request (caps, ranges, limits, options)"
}

/// `POST /workspace` as an [`Endpoint`].
pub struct WorkspaceOp;

impl Endpoint for WorkspaceOp {
    type Request = WorkspaceRequest;
    type Valid = Job;

    fn validate(req: Self::Request, state: &AppState, accept: Option<&str>) -> Result<Self::Valid, ApiError> {
        let started = Instant::now();
        let format = choose(req.format, accept, JSON_OR_PICTURE)?;
        let mut errors = Errors::default();
        let c = req.common.validate(Self::TAKES, &mut errors);
        let arm = state.robot.arm(c.side());

        let samples = match &req.samples {
            None => Some(DEFAULT_SAMPLES),
            Some(v) => integer(v, "/samples", 1, MAX_SAMPLES, true, &mut errors),
        };
        let seed = match &req.seed {
            None => Some(0),
            Some(v) => integer(v, "/seed", 0, u64::MAX, false, &mut errors),
        };
        let resolution = req.resolution.unwrap_or(DEFAULT_RESOLUTION);
        if !(MIN_RESOLUTION..=MAX_RESOLUTION).contains(&resolution) {
            errors.push("/resolution", format!("must be from {MIN_RESOLUTION} to {MAX_RESOLUTION} m"));
        }
        let max_points = req.max_points.unwrap_or(0);
        if max_points > MAX_POINTS {
            errors.push("/max_points", format!("at most {MAX_POINTS} (the server's cap)"));
        }
        let slices = req.slices.clone().unwrap_or_default();
        if slices.len() > MAX_SLICES {
            errors.push("/slices", format!("at most {MAX_SLICES} slices (the server's cap)"));
        }
        for (i, s) in slices.iter().enumerate() {
            if !s.value.is_finite() {
                errors.push(format!("/slices/{i}/value"), "must be a finite number");
            }
        }
        let query = req.query.clone().unwrap_or_default();
        if query.len() > MAX_QUERY {
            errors.push("/query", format!("at most {MAX_QUERY} points (the server's cap)"));
        }
        for (i, p) in query.iter().enumerate() {
            if !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()) {
                errors.push(format!("/query/{i}"), "the coordinates must be finite");
            }
        }
        let width = req.width.unwrap_or(DEFAULT_SIZE.0);
        if req.width.is_some() && !(MIN_SIZE.0..=MAX_SIZE.0).contains(&width) {
            errors.push("/width", format!("must be from {} to {} px", MIN_SIZE.0, MAX_SIZE.0));
        }
        let height = req.height.unwrap_or(DEFAULT_SIZE.1);
        if req.height.is_some() && !(MIN_SIZE.1..=MAX_SIZE.1).contains(&height) {
            errors.push("/height", format!("must be from {} to {} px", MIN_SIZE.1, MAX_SIZE.1));
        }
        let timeout_ms = req.timeout_ms.unwrap_or(DEFAULT_TIMEOUT_MS);
        if !(1..=MAX_TIMEOUT_MS).contains(&timeout_ms) {
            errors.push("/timeout_ms", format!("must be from 1 to {MAX_TIMEOUT_MS} ms (the server's cap)"));
        }
        let (lower, upper) = joint_box(&req, &c, arm, &mut errors);
        let collision = if req.collision_free {
            let moving = Some((c.side(), req.other_arm.as_ref()));
            let (world, rest) = req.world.validate(state, moving, &[], c.unit, c.check_limits, &mut errors);
            Some((state.collision.clone(), world, rest))
        } else {
            let other_arm = req.other_arm.is_some().then_some("/other_arm");
            for pointer in other_arm.into_iter().chain(req.world.given()) {
                errors.push(pointer, "only with \"collision_free\": true");
            }
            None
        };
        errors.finish()?;
        let (Some(samples), Some(seed)) = (samples, seed) else {
            return Err(ApiError::internal());
        };

        let x_base_frame = arm.x_base_frame(c.frame.into());
        let job = Job {
            spec: WorkspaceSpec {
                chain: PositionChain::new(arm.chain(c.model.into()), c.x_hand_tool.as_ref(), &x_base_frame),
                lower,
                upper,
                samples,
                seed,
                resolution,
                projections: format != OutputFormat::Json,
                deadline: Some(started + Duration::from_millis(timeout_ms)),
            },
            format,
            size: (req.width.map(|_| width), req.height.map(|_| height)),
            max_points: max_points as usize,
            slices,
            query,
            p_frame_base: {
                let p = x_base_frame.inverse().translation;
                [p.x, p.y, p.z]
            },
            header: (c.arm, c.frame, c.model, c.unit),
            collision,
        };
        Ok(job)
    }

    fn answer(job: Self::Valid) -> Result<Reply, ApiError> {
        let answer = run_job(job).map_err(|e| match e {
            WorkspaceError::GridTooLarge { .. } => {
                ApiError::invalid(vec![FieldError::new("/resolution", e.to_string())])
            }
            WorkspaceError::Invalid(msg) => {
                tracing::error!(error = msg, "workspace job failed");
                ApiError::internal()
            }
        })?;
        match answer {
            WorkspaceAnswer::Json(body) => Reply::json(&body),
            WorkspaceAnswer::Image(media_type, bytes) => Ok(Reply::Media(media_type, bytes)),
        }
    }
}

objects_only!(SliceIn);
