//! The wire layer's shared parts: what every endpoint reads and answers the same way.
//!
//! | module | what lives there |
//! |---|---|
//! | [`joints`] | [`JointInput`], the one joint-vector input (array, names, JointState, both arms), the one limit check, the one duplicate-key walker |
//! | [`json`] | how answers write JSON (no negative zero) |
//! | [`objects`] | request structs read from JSON objects only (serde's derive also reads an array of the fields) |
//! | [`options`] | [`CommonOptions`], the block of common options flattened into every request, validated once into [`Common`] |
//! | [`envelope`] | [`Problems`] (one problem or a batch, with pointers) and [`Answer`] (head + one result or `results`) |
//! | [`pose`] | pose inputs and outputs |
//! | [`format`](mod@format) | the answer's format: the `format` field or `Accept` with q-values, 406 |
//! | [`pointer`](mod@pointer) | the one JSON-pointer escaper |
//! | [`schema`] | cross-field constraints added to the OpenAPI document (exactly one of, at most one of) |
//! | [`units`] | the angle unit and the answers' `units` block |
//! | [`words`] | serde's messages in JSON's words |
//! | [`world`] | the world around the robot as requests give it (obstacles, attached objects, padding, allowed pairs, head pan), validated into a checkable scene |
//!
//! Nothing here imports an endpoint; every endpoint imports from here.

pub mod envelope;
pub mod format;
pub mod joints;
pub mod json;
pub mod objects;
pub mod options;
pub mod pointer;
pub mod pose;
pub mod schema;
pub mod units;
pub mod words;
pub mod world;

pub use envelope::{Answer, Head, Names, OneOrMany, Problems};
pub use format::OutputFormat;
pub use joints::{JointInput, JointVectorSchema, JointsOut, Quantity};
pub use options::{
    AngleUnit, ArmName, ArmSelection, BothArmsName, Common, CommonOptions, FrameName, ModelName,
    PoseOrPerArm, PoseOrPerArmIn, PosePerArm, Takes, Units, yes,
};
pub use pose::{PoseIn, PoseOut, Position, Quaternion, Rpy, Xyz, parse_pose};
