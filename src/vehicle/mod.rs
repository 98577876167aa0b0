//! A point-mass hypersonic vehicle in the vertical plane with its own guidance: the
//! trajectory side of a co-simulation with the TBCC engine (docs/vehicle.md gives the
//! constants and the valid ranges). One concern per file:
//!
//! * [`aerodynamics`]: the NASA winged-cone lift and drag fits (NASA TM-102610,
//!   AIAA 2005-6257) and their inversion for an angle of attack;
//! * [`motion`]: the point-mass equations of motion over a spherical Earth (Vinh 1993) with
//!   the runway's reaction, as the right-hand side of the states;
//! * [`guidance`]: take-off, climb-out, constant-dynamic-pressure climb and speed hold, and the
//!   constant-q altitude;
//! * [`integration`]: the classical Runge-Kutta step;
//! * [`flight`]: one vehicle's start and steps, with the fuel running dry exactly and the
//!   runway contact, reporting what happened as events.
//!
//! The HypersonicVehicle FMU (fmu/hypersonic_vehicle) is the glue between its variable table
//! and [`Vehicle`].

pub mod aerodynamics;
pub mod flight;
pub mod guidance;
pub mod integration;
pub mod motion;

pub use crate::atmosphere::ConstantQPoint;
pub use aerodynamics::{aero_coefficients, angle_of_attack_for_lift, AeroCoefficients};
pub use flight::{Event, InitialConditions, Vehicle};
pub use guidance::{constant_q_altitude, Guidance, Phase};
pub use motion::{gravity, Evaluation, FlightState, Propulsion, VehicleParameters};

use crate::atmosphere::AtmosphereError;
use crate::error::RangeError;

/// One degree [rad].
pub const DEGREE: f64 = std::f64::consts::PI / 180.0;

/// Why the vehicle cannot be started or stepped.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum VehicleError {
    /// The state is outside the atmosphere model (above 86 km, ...): the step cannot be taken.
    #[error("the vehicle left the atmosphere model: {0}")]
    OutsideAtmosphere(AtmosphereError),
    /// The standard day needed by the constant-q altitude is not available.
    #[error("constant-q altitude: {0}")]
    ConstantQAltitude(AtmosphereError),
    /// The start lies below the runway.
    #[error("the start altitude {altitude} m is below the runway at {runway_altitude} m")]
    StartBelowRunway { altitude: f64, runway_altitude: f64 },
    /// A parameter outside its valid range.
    #[error(transparent)]
    OutOfRange(#[from] RangeError),
}
