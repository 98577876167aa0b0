//! `fmi-export`: a generic FMI 2.0 co-simulation export layer. It knows nothing of jet
//! engines (or of any other model) and holds all the `unsafe` code of an FMU.
//!
//! A model is plain Rust: it implements [`FmuModel`] (its variable table, instantiation,
//! evaluation of outputs and one communication step) and is tested without any FMI types.
//! [`export_fmu!`] then emits the 34 FMI 2.0 common and co-simulation C functions for
//! one cdylib. Inside this crate:
//!
//! * [`variables`]: the variable table, the one source of truth for every variable;
//! * [`state`]: the state machine of FMI 2.0.4 section 4.2.4 as a per-function table;
//! * [`instance`]: argument checks, causality/range rules, FMU states, calls into the model;
//! * [`abi`]: the C ABI (pointers, callbacks, panic catching): the only `unsafe` code, with
//!   [`logger`] (the variadic logger callback) and the FMU-state handles in [`instance`];
//! * [`description`]: modelDescription.xml and the GUID; [`serialize`]: the FMU state bytes;
//! * [`uri`]: the resource-location URI; [`documentation`]: HTML and Markdown variable lists;
//! * [`units`]: SI units with the customary display units models may declare;
//! * [`error`]: [`ExportError`], the typed failures of this crate's API.

pub mod abi;
pub mod description;
pub mod documentation;
pub mod error;
pub mod instance;
pub mod logger;
pub mod serialize;
pub mod state;
pub mod units;
pub mod uri;
pub mod variables;

#[cfg(test)]
mod tests;

pub use description::ModelDescription;
pub use error::ExportError;
pub use instance::Instance;
pub use logger::{Category, Logger, Record, Status};
pub use state::{Function, State};
pub use variables::{
    Causality, DefaultExperiment, Dependencies, DisplayUnit, Initial, ModelInfo, Scalar, Unit,
    Values, Variability, Variable, VariableId, VariableType,
};

use std::path::PathBuf;

/// What the importer told the instance: its name, where the FMU's resources are and the
/// experiment set-up.
#[derive(Clone, Debug, Default)]
pub struct Context {
    pub instance_name: String,
    /// The unpacked FMU's `resources/` folder, if the importer gave a usable one.
    pub resource_dir: Option<PathBuf>,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
}

/// A failure the model reports. `status` is Warning, Discard, Error or Fatal.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelError {
    pub status: Status,
    pub message: String,
}

impl ModelError {
    pub fn error(message: impl Into<String>) -> Self {
        ModelError {
            status: Status::Error,
            message: message.into(),
        }
    }

    pub fn discard(message: impl Into<String>) -> Self {
        ModelError {
            status: Status::Discard,
            message: message.into(),
        }
    }
}

/// A model the layer can export. Implementations hold only their own state (no globals), so
/// many instances can live at once on different threads; `Clone` and serde are how FMU
/// states are taken and stored.
pub trait FmuModel:
    Clone + Send + serde::Serialize + serde::de::DeserializeOwned + 'static
{
    /// The model's name, description, units, default experiment and variable table.
    fn info() -> ModelInfo;

    /// A new model at its start values (fmi2Instantiate and fmi2Reset).
    fn instantiate(context: &Context) -> Result<Self, ModelError>;

    /// Parameters are known now (fmi2EnterInitializationMode); load data files, size things.
    fn enter_initialization(
        &mut self,
        _context: &Context,
        _values: &Values,
        _log: &Logger,
    ) -> Result<Status, ModelError> {
        Ok(Status::Ok)
    }

    /// Computes the calculated variables at `time` from the inputs, parameters and the
    /// model's current state, without advancing it.
    fn evaluate(
        &mut self,
        time: f64,
        values: &mut Values,
        log: &Logger,
    ) -> Result<Status, ModelError>;

    /// fmi2ExitInitializationMode: the initial state is fixed; by default, one evaluation.
    fn exit_initialization(
        &mut self,
        time: f64,
        values: &mut Values,
        log: &Logger,
    ) -> Result<Status, ModelError> {
        self.evaluate(time, values, log)
    }

    /// The longest communication step the model finishes in bounded time with these
    /// parameters, if it has such a limit; the layer refuses longer steps with fmi2Error
    /// before calling [`FmuModel::do_step`], and the instance stays usable.
    fn largest_step(&self, _values: &Values) -> Option<f64> {
        None
    }

    /// Advances from `time` by `step` with the inputs held, and leaves the outputs at the
    /// end of the step.
    fn do_step(
        &mut self,
        time: f64,
        step: f64,
        values: &mut Values,
        log: &Logger,
    ) -> Result<Status, ModelError>;
}
