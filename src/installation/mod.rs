//! Installation of the parallel (over/under) TBCC of Wang, Wang, Liu & Ma, "Numerical
//! simulation of installed performance for parallel turboramjet combined cycle engine",
//! Journal of Propulsion Technology 32(3), 2011: the air valve that splits the shared
//! inlet's flow between the turbofan and ramjet ducts ([`flow_split`]), the shared
//! divergent nozzle section where both exhausts mix and expand ([`shared_nozzle`]), the
//! nozzle base drag ([`base_drag`]), the installed-performance bookkeeping of the paper's
//! eqs. 3-4 ([`performance`]) and the ramjet-mode installed table along a constant
//! dynamic-pressure climb ([`ramjet_mode`]). Each file names its equations and sources.

pub mod base_drag;
pub mod flow_split;
pub mod performance;
pub mod ramjet_mode;
pub mod shared_nozzle;

pub use base_drag::{nozzle_base_drag, BaseDrag, BasePressureCorrelation};
pub use flow_split::{split_engine_flow, DuctAcceptance, FlowSplit};
pub use performance::{installed_performance, InstallationDrags, InstalledPerformance};
pub use ramjet_mode::{
    constant_dynamic_pressure_altitude, InstalledRamjetMode, InstalledRow, RamjetMode,
    RamjetModePoint, DEFAULT_DYNAMIC_PRESSURE,
};
pub use shared_nozzle::{NozzleStream, SharedNozzle, SharedNozzleParameters, SharedNozzleSolution};

use crate::atmosphere::AtmosphereError;
use crate::error::RangeError;
use crate::flight::FlightError;
use crate::gas::GasError;
use crate::inlet::InletError;
use crate::ramjet::RamjetError;

/// Why an installation figure could not be computed.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum InstallationError {
    /// A gas-dynamics relation failed.
    #[error(transparent)]
    Gas(#[from] GasError),
    /// The inlet could not be solved (its own failures: a gas or atmosphere error inside
    /// it is [`InstallationError::Gas`] or [`InstallationError::Atmosphere`]).
    #[error(transparent)]
    Inlet(InletError),
    /// The ramjet could not be solved (its own failures, as for the inlet).
    #[error(transparent)]
    Ramjet(RamjetError),
    /// The atmosphere could not be evaluated.
    #[error(transparent)]
    Atmosphere(#[from] AtmosphereError),
    /// An input lies outside its valid range.
    #[error(transparent)]
    OutOfRange(#[from] RangeError),
    /// Neither stream carries flow into the shared nozzle.
    #[error("no flow enters the shared nozzle")]
    NoNozzleFlow,
}

impl From<FlightError> for InstallationError {
    fn from(error: FlightError) -> InstallationError {
        match error {
            FlightError::Atmosphere(error) => error.into(),
            FlightError::Gas(error) => error.into(),
        }
    }
}

impl From<InletError> for InstallationError {
    fn from(error: InletError) -> InstallationError {
        match error {
            InletError::Gas(error) => error.into(),
            InletError::Atmosphere(error) => error.into(),
            own => InstallationError::Inlet(own),
        }
    }
}

impl From<RamjetError> for InstallationError {
    fn from(error: RamjetError) -> InstallationError {
        match error {
            RamjetError::Gas(error) => error.into(),
            own => InstallationError::Ramjet(own),
        }
    }
}
