//! Errors of the turbofan cycle: each names the quantity, its value and the valid range
//! (or the element that failed), so that an operating point outside the engine's
//! envelope comes back as a named limit instead of a NaN.

use std::path::PathBuf;

use super::map::MapError;
use crate::atmosphere::AtmosphereError;
use crate::error::RangeError;
use crate::gas::GasError;
use crate::solver::{SolveError, StopReason};

/// Errors of engine definition, design and off-design solution.
#[derive(Debug, thiserror::Error)]
pub enum TurbofanError {
    /// The definition file cannot be read.
    #[error("cannot read engine definition {path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    /// The definition does not parse.
    #[error("engine definition JSON does not parse: {0}")]
    Json(#[from] serde_json::Error),
    /// A value the design needs is missing from the definition.
    #[error("engine definition: {quantity} is required at design")]
    MissingDesignValue { quantity: &'static str },
    /// An input or a state of the cycle is outside its valid range.
    #[error(transparent)]
    OutOfRange(#[from] RangeError),
    /// A gas-dynamic element failed (choked duct, temperature beyond the tables, ...).
    #[error("gas dynamics: {0}")]
    Gas(#[from] GasError),
    /// A component map failed (file, lookup overflow).
    #[error("component map: {0}")]
    Map(#[from] MapError),
    /// The flight condition is outside the standard atmosphere.
    #[error("atmosphere: {0}")]
    Atmosphere(#[from] AtmosphereError),
    /// The cycle balance did not converge.
    #[error("{balance} did not converge: largest residual {residual:e} ({stop:?})")]
    NotConverged {
        balance: &'static str,
        residual: f64,
        stop: Option<StopReason>,
    },
}

/// Result alias of the turbofan module.
pub type TurbofanResult<T> = Result<T, TurbofanError>;

impl TurbofanError {
    /// The solver's failure of `balance` as a turbofan error (a residual-function error
    /// at the start point is passed through).
    pub(crate) fn from_solve(balance: &'static str, error: SolveError<TurbofanError>) -> Self {
        match error {
            SolveError::Residual(error) => error,
            SolveError::NotConverged { report } => TurbofanError::NotConverged {
                balance,
                residual: report.residual_norm,
                stop: Some(report.stop),
            },
            _ => TurbofanError::NotConverged {
                balance,
                residual: f64::INFINITY,
                stop: None,
            },
        }
    }
}
