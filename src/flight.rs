//! The flight condition at station 0 (SAE AS755): one value computed once from the
//! flight inputs and read by the inlet, the turbofan, the ramjet, the installation and the
//! FMU outputs, so that every part of the engine sees the same free stream.
//!
//! * Ambient air: U.S. Standard Atmosphere 1976 at the geometric altitude with the
//!   temperature offset ([`crate::atmosphere`]): T0, p0, rho0, a0.
//! * Flight speed V0 = M0 a0, with the standard's speed of sound (the speed the vehicle
//!   flies; the inlet's own free-stream station is built from (p0, T0, M0) with its gas
//!   model, [`crate::inlet`]).
//! * Total state of thermally perfect air ([`crate::gas`]): h(Tt0) = h(T0) + V0^2/2 and
//!   ln(Pt0/p0) = (s0(Tt0) - s0(T0))/R, the adiabatic, isentropic stagnation of a gas
//!   with cp(T) (the relations of [`crate::gas::thermo`]).

use crate::atmosphere::{self, AtmosphereError, AtmosphereState};
use crate::gas::{Gas, GasError};

/// Why the flight condition could not be computed.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum FlightError {
    /// The altitude or the temperature offset is outside the atmosphere model.
    #[error(transparent)]
    Atmosphere(#[from] AtmosphereError),
    /// The free-stream total state is outside the gas model (a Mach number beyond the
    /// gas tables, NaN).
    #[error("free-stream state: {0}")]
    Gas(#[from] GasError),
}

/// The free stream at station 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlightState {
    /// Flight Mach number M0.
    pub mach: f64,
    /// Geometric altitude, m.
    pub altitude: f64,
    /// Ambient temperature offset from the standard day, K.
    pub delta_isa: f64,
    /// Ambient static air (T0, p0, rho0, a0).
    pub ambient: AtmosphereState,
    /// Flight speed V0 = M0 a0, m/s.
    pub speed: f64,
    /// Free-stream total temperature Tt0 of thermally perfect air, K.
    pub total_temperature: f64,
    /// Free-stream total pressure Pt0 of thermally perfect air, Pa.
    pub total_pressure: f64,
}

impl FlightState {
    /// Flight at Mach `mach` at geometric altitude `altitude` (m) on a day `delta_isa` (K)
    /// off standard.
    pub fn new(mach: f64, altitude: f64, delta_isa: f64) -> Result<FlightState, FlightError> {
        let ambient = atmosphere::at_geometric_altitude(altitude, delta_isa)?;
        let speed = mach * ambient.speed_of_sound;
        let air = Gas::thermally_perfect_air();
        let total_temperature = air
            .temperature_from_enthalpy(air.enthalpy(ambient.temperature)? + 0.5 * speed * speed)?;
        let total_pressure = air
            .isentropic_pressure_ratio(ambient.temperature, total_temperature)?
            * ambient.pressure;
        Ok(FlightState {
            mach,
            altitude,
            delta_isa,
            ambient,
            speed,
            total_temperature,
            total_pressure,
        })
    }
}
