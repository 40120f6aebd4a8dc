//! Units on the wire: the request's angle unit and the `units` block every answer echoes.

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

/// The unit of every angle in a request and its response.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum AngleUnit {
    /// Radians (default).
    #[default]
    Rad,
    /// Degrees (joint positions, deg/s, deg/s², rpy, angular tolerances, angular twists).
    Deg,
}

impl AngleUnit {
    /// Converts an angle (or angular rate) of this unit to radians.
    #[inline]
    pub fn to_rad(self, v: f64) -> f64 {
        match self {
            AngleUnit::Rad => v,
            AngleUnit::Deg => v.to_radians(),
        }
    }

    /// Converts radians (or a rate in rad/s…) to this unit.
    #[inline]
    pub fn from_rad(self, v: f64) -> f64 {
        match self {
            AngleUnit::Rad => v,
            AngleUnit::Deg => v.to_degrees(),
        }
    }

    /// Radians per one of this unit.
    pub fn rad_per_unit(self) -> f64 {
        self.to_rad(1.0)
    }

    /// `"rad"` or `"deg"`.
    pub fn as_str(self) -> &'static str {
        match self {
            AngleUnit::Rad => "rad",
            AngleUnit::Deg => "deg",
        }
    }
}

/// Units used in a response.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct Units {
    /// Always `"m"`.
    #[schema(example = "m")]
    pub length: String,
    /// `"rad"` or `"deg"`, as the request asked.
    pub angle: AngleUnit,
    /// Joint torques (dynamics answers): always `"N·m"`.
    #[schema(example = "N·m")]
    pub torque: Option<String>,
    /// Energies (dynamics answers): always `"J"`.
    #[schema(example = "J")]
    pub energy: Option<String>,
    /// Masses (dynamics, `/robot`): always `"kg"`.
    #[schema(example = "kg")]
    pub mass: Option<String>,
}

impl Units {
    /// Metres and the request's angle unit.
    pub fn new(angle: AngleUnit) -> Self {
        Self { length: "m".to_string(), angle, torque: None, energy: None, mass: None }
    }

    /// With the units of dynamics answers: torques in N·m, energies in J, masses in kg.
    pub fn with_dynamics(mut self) -> Self {
        self.torque = Some("N·m".to_string());
        self.energy = Some("J".to_string());
        self.mass = Some("kg".to_string());
        self
    }
}
