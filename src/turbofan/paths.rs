//! Constant dynamic-pressure flight paths of the TBCC climb, as turbofan flight
//! conditions: at each Mach number the geometric altitude where q0 = gamma p M^2 / 2 has
//! the path's value on the standard day ([`crate::atmosphere::constant_q_point`]), sea
//! level where that altitude would be below it (the take-off and low-speed end).

use super::definition::{AltitudeKind, FlightCondition};
use crate::atmosphere::{constant_q_point, AtmosphereError};

/// The dynamic pressures of the paths the TBCC's turbine leg is checked on, Pa.
pub const TBCC_PATH_DYNAMIC_PRESSURES_PA: [f64; 3] = [30_000.0, 50_000.0, 70_000.0];

/// The flight condition at `mach` on the standard-day path of dynamic pressure
/// `dynamic_pressure_pa`, not below sea level.
pub fn constant_q_flight(
    dynamic_pressure_pa: f64,
    mach: f64,
) -> Result<FlightCondition, AtmosphereError> {
    let point = constant_q_point(dynamic_pressure_pa, mach, 0.0, 10_000.0)?;
    Ok(FlightCondition {
        mach,
        altitude_m: point.altitude.max(0.0),
        altitude_kind: AltitudeKind::Geometric,
        temperature_offset_k: 0.0,
    })
}
