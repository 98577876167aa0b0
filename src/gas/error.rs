//! Error values of the gas-dynamics layer.
//!
//! Every function of [`crate::gas`] returns a [`GasResult`]; nothing panics and no
//! output is NaN or infinite. Each variant names the quantity, the offending value and
//! the limit that was crossed so that a cycle solver can report or step back.

use crate::error::RangeError;

/// Result of a gas-dynamics computation.
pub type GasResult<T> = Result<T, GasError>;

/// Why a gas-dynamics computation could not produce a physical answer.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum GasError {
    /// An input or a computed intermediate lies outside its valid range
    /// (temperatures outside the gas model's range, fuel-air ratio above stoichiometric,
    /// non-positive pressures, NaN inputs, ...).
    #[error(transparent)]
    OutOfRange(#[from] RangeError),
    /// The flow deflection exceeds the maximum an attached oblique shock can turn.
    #[error("oblique shock detached: deflection {deflection} rad exceeds the maximum {max_deflection} rad at Mach {mach}")]
    ShockDetached {
        /// Upstream Mach number.
        mach: f64,
        /// Requested deflection, rad.
        deflection: f64,
        /// Largest deflection of an attached shock at this Mach number, rad.
        max_deflection: f64,
    },
    /// The flow area is smaller than the sonic (choked) area of the station's mass flow.
    #[error("flow area {area} m^2 is below the choked area {choked_area} m^2")]
    AreaBelowChoked {
        /// Requested flow area, m^2.
        area: f64,
        /// Sonic area of the station's mass flow, m^2.
        choked_area: f64,
    },
    /// Rayleigh flow: the heat addition exceeds what brings the flow to Mach 1.
    #[error("thermal choking: heat addition {heat_added} J/kg exceeds the choking heat addition {choking_heat_addition} J/kg")]
    ThermalChoking {
        /// Requested heat addition, J/kg.
        heat_added: f64,
        /// Heat addition that brings the flow exactly to Mach 1, J/kg.
        choking_heat_addition: f64,
    },
    /// Fanno flow: the duct friction exceeds what brings the flow to Mach 1.
    #[error("friction choking: 4fL/D = {friction_parameter} exceeds the choking value 4fL*/D = {choking_friction_parameter}")]
    FrictionChoking {
        /// Requested friction parameter 4 f L / D.
        friction_parameter: f64,
        /// Friction parameter that brings the flow exactly to Mach 1.
        choking_friction_parameter: f64,
    },
    /// An iterative solve did not converge (should not happen inside the valid ranges).
    #[error("{quantity}: iteration did not converge (last residual {residual})")]
    NoConvergence {
        /// What was being solved for.
        quantity: &'static str,
        /// Last residual of the iteration.
        residual: f64,
    },
}
