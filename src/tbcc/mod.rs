//! The combined engine: how the turbofan, the ramjet and their shared inlet and nozzle work
//! together.
//!
//! * [`mode`]: the mode-transition sequence (turbofan, transition, ramjet and back).
//! * [`plant`]: the sized hardware of one engine (turbofan, inlet, ramjet, nozzle).
//! * [`controller`]: the ramjet fuel control that holds thrust through a transition.
//! * [`thrust_demand`]: what the throttle means ([`ThrottleMeaning`]: each engine's own
//!   setting, or a demand for a fraction of the installed thrust available and the engine
//!   settings that give it).
//! * [`engine`]: the dynamic state and the flow balance of each sub-step.
//! * [`trim`]: the settled mode sequence and fuel schedule the engine starts in.

pub mod controller;
pub mod engine;
mod inlet_memo;
pub mod mode;
pub mod plant;
pub mod thrust_demand;
pub mod trim;

pub use engine::{
    engine_settings, EngineInputs, EngineOutputs, EngineSettings, EngineState, StepNotes,
};
pub use plant::{Plant, PlantParameters};
pub use thrust_demand::ThrottleMeaning;

use crate::atmosphere::AtmosphereError;
use crate::flight::FlightError;
use crate::gas::GasError;
use crate::inlet::InletError;
use crate::installation::InstallationError;
use crate::ramjet::RamjetError;
use crate::turbofan::TurbofanError;

/// Why the combined engine could not be built or advanced: flat, so that each failure
/// has one variant however deep it arose (a gas error inside the inlet, the ramjet or the
/// installation is [`TbccError::Gas`]; a component variant holds only that component's own
/// failures, such as its [`crate::error::RangeError`]).
#[derive(Debug, thiserror::Error)]
pub enum TbccError {
    #[error("turbofan: {0}")]
    Turbofan(TurbofanError),
    #[error("inlet: {0}")]
    Inlet(InletError),
    #[error("installation: {0}")]
    Installation(InstallationError),
    #[error("ramjet: {0}")]
    Ramjet(RamjetError),
    #[error("atmosphere: {0}")]
    Atmosphere(#[from] AtmosphereError),
    #[error("gas: {0}")]
    Gas(#[from] GasError),
    #[error("{0}")]
    ModeCannotRun(#[from] trim::ModeCannotRun),
}

impl From<FlightError> for TbccError {
    fn from(error: FlightError) -> TbccError {
        match error {
            FlightError::Atmosphere(error) => error.into(),
            FlightError::Gas(error) => error.into(),
        }
    }
}

impl From<InletError> for TbccError {
    fn from(error: InletError) -> TbccError {
        match error {
            InletError::Gas(error) => error.into(),
            InletError::Atmosphere(error) => error.into(),
            own => TbccError::Inlet(own),
        }
    }
}

impl From<RamjetError> for TbccError {
    fn from(error: RamjetError) -> TbccError {
        match error {
            RamjetError::Gas(error) => error.into(),
            own => TbccError::Ramjet(own),
        }
    }
}

impl From<InstallationError> for TbccError {
    fn from(error: InstallationError) -> TbccError {
        match error {
            InstallationError::Gas(error) => error.into(),
            InstallationError::Inlet(error) => error.into(),
            InstallationError::Ramjet(error) => error.into(),
            InstallationError::Atmosphere(error) => error.into(),
            own => TbccError::Installation(own),
        }
    }
}

impl From<TurbofanError> for TbccError {
    fn from(error: TurbofanError) -> TbccError {
        match error {
            TurbofanError::Gas(error) => error.into(),
            TurbofanError::Atmosphere(error) => error.into(),
            own => TbccError::Turbofan(own),
        }
    }
}
