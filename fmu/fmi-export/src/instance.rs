//! One FMU instance in safe Rust: the state machine guard, every argument check, the value
//! store with its causality and range rules, FMU states, and the calls into the model.
//! The C entry points in [`super::abi`] only turn pointers into slices and call these.
//!
//! Two kinds of failure are kept apart. A call the importer should not have made (wrong
//! state, unknown value reference, a value outside its range, a forbidden causality) returns
//! fmi2Error, is logged and has no effect at all, so nothing is lost and the instance stays
//! usable. A failure of the model itself (an error it reports, a non-finite output, a panic)
//! moves the instance to the Error state, from which the standard allows reading values,
//! fmi2SetFMUstate, fmi2Reset and fmi2FreeInstance.

use super::description::ModelDescription;
use super::logger::{Category, Logger, Status};
use super::serialize;
use super::state::{Function, State};
use super::variables::{Causality, Scalar, Values, Variability, VariableType};
use super::{Context, ExportError, FmuModel, ModelError};
use serde::{Deserialize, Serialize};
use std::collections::HashSet;

/// What `fmi2GetFMUstate` captures: the whole instance as it was, lifecycle state included,
/// so that restoring it is also the standard's way out of the Error state.
#[derive(Clone, Serialize, Deserialize)]
pub struct Snapshot<M> {
    state: SavedState,
    time: f64,
    values: Values,
    dirty: bool,
    model: M,
}

/// The lifecycle states a snapshot may hold (no step is ever in progress in this layer).
#[derive(Clone, Copy, Serialize, Deserialize)]
enum SavedState {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

impl SavedState {
    fn of(state: State) -> Option<Self> {
        Some(match state {
            State::Instantiated => SavedState::Instantiated,
            State::InitializationMode => SavedState::InitializationMode,
            State::StepComplete => SavedState::StepComplete,
            State::StepFailed | State::StepCanceled => SavedState::StepFailed,
            State::Terminated => SavedState::Terminated,
            State::Error => SavedState::Error,
            State::StartAndEnd | State::StepInProgress | State::Fatal => return None,
        })
    }

    fn state(self) -> State {
        match self {
            SavedState::Instantiated => State::Instantiated,
            SavedState::InitializationMode => State::InitializationMode,
            SavedState::StepComplete => State::StepComplete,
            SavedState::StepFailed => State::StepFailed,
            SavedState::Terminated => State::Terminated,
            SavedState::Error => State::Error,
        }
    }
}

/// Communication points closer than this (relative to max(1, |t|)) are the same point:
/// importers accumulate time with round-off (fmpy jitters by 1e-15, fmuCheck drifts).
const TIME_TOLERANCE: f64 = 1e-8;

pub struct Instance<M: FmuModel> {
    description: &'static ModelDescription,
    pub(crate) logger: Logger,
    context: Context,
    state: State,
    time: f64,
    values: Values,
    /// Inputs or parameters changed since the outputs were last computed.
    dirty: bool,
    model: M,
    /// Addresses of the FMU states this instance handed out and has not freed.
    live_states: HashSet<usize>,
    last_successful_time: f64,
    terminate_requested: bool,
}

/// A boxed snapshot as the importer holds it (an opaque fmi2FMUstate pointer).
pub type StateHandle<M> = *mut Snapshot<M>;

impl<M: FmuModel> Instance<M> {
    /// fmi2Instantiate after the C layer has copied its arguments.
    pub fn new(
        description: &'static ModelDescription,
        logger: Logger,
        context: Context,
    ) -> Result<Self, ExportError> {
        let values = Values::start(&description.info.variables);
        let model = M::instantiate(&context).map_err(|e| ExportError::Instantiation(e.message))?;
        Ok(Instance {
            description,
            logger,
            context,
            state: State::Instantiated,
            time: 0.0,
            values,
            dirty: true,
            model,
            live_states: HashSet::new(),
            last_successful_time: 0.0,
            terminate_requested: false,
        })
    }

    pub fn state(&self) -> State {
        self.state
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    /// The guard every entry point opens with.
    pub fn allow(&self, function: Function, name: &str) -> Result<(), Status> {
        if function.allows(self.state) {
            self.logger.trace(|| name.to_string());
            Ok(())
        } else {
            self.logger.error(&format!(
                "{name} may not be called in state {:?}; the call was ignored",
                self.state
            ));
            Err(Status::Error)
        }
    }

    fn usage_error(&self, function: &str, message: &str) -> Status {
        self.logger.error(&format!("{function}: {message}"));
        Status::Error
    }

    /// Applies a model result: errors move to the Error (or Fatal) state.
    fn model_result(&mut self, function: &str, result: Result<Status, ModelError>) -> Status {
        match result {
            Ok(status) => {
                if status == Status::Warning {
                    self.logger.log(
                        Status::Warning,
                        Category::StatusWarning,
                        &format!("{function} returns a warning (see the previous messages)"),
                    );
                }
                status
            }
            Err(e) => {
                let status = e.status.max(Status::Warning);
                let category = Category::for_status(status);
                self.logger
                    .log(status, category, &format!("{function}: {}", e.message));
                match status {
                    Status::Fatal => self.state = State::Fatal,
                    Status::Error => self.state = State::Error,
                    _ => {}
                }
                status
            }
        }
    }

    /// No non-finite number may leave the FMU: a model that produced one has failed.
    fn check_outputs(&self) -> Result<(), ModelError> {
        for (vr, v) in self.description.info.variables.iter().enumerate() {
            if let Some(Scalar::Real(x)) = self.values.scalar(vr as u32) {
                if !x.is_finite() {
                    return Err(ModelError::error(format!(
                        "the model computed {} = {x}; a non-finite value is never passed on",
                        v.name
                    )));
                }
            }
        }
        Ok(())
    }

    fn evaluate(&mut self, function: &str) -> Status {
        let result = self
            .model
            .evaluate(self.time, &mut self.values, &self.logger)
            .and_then(|s| self.check_outputs().map(|_| s));
        self.dirty = false;
        self.model_result(function, result)
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
        let mut parsed = Vec::with_capacity(categories.len());
        for name in categories {
            match Category::from_name(name) {
                Some(c) => parsed.push(c),
                None => {
                    let known: Vec<_> = Category::ALL.iter().map(|c| c.name()).collect();
                    return self.usage_error(
                        "fmi2SetDebugLogging",
                        &format!(
                            "unknown log category '{name}' (known: {})",
                            known.join(", ")
                        ),
                    );
                }
            }
        }
        self.logger.set_debug_logging(on, &parsed);
        Status::Ok
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Status {
        const F: &str = "fmi2SetupExperiment";
        if !start_time.is_finite() {
            return self.usage_error(F, &format!("startTime = {start_time} is not finite"));
        }
        if let Some(stop) = stop_time {
            if stop < start_time || stop.is_nan() {
                return self.usage_error(
                    F,
                    &format!("stopTime = {stop} is not at or after startTime = {start_time}"),
                );
            }
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return self.usage_error(F, &format!("tolerance = {tol} is not a positive number"));
            }
        }
        self.context.start_time = start_time;
        self.context.stop_time = stop_time;
        self.context.tolerance = tolerance;
        self.time = start_time;
        self.last_successful_time = start_time;
        Status::Ok
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        let result = self
            .model
            .enter_initialization(&self.context, &self.values, &self.logger);
        let status = self.model_result("fmi2EnterInitializationMode", result);
        if status <= Status::Warning {
            self.state = State::InitializationMode;
        }
        status
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        let result = self
            .model
            .exit_initialization(self.time, &mut self.values, &self.logger)
            .and_then(|s| self.check_outputs().map(|_| s));
        self.dirty = false;
        let status = self.model_result("fmi2ExitInitializationMode", result);
        if status <= Status::Warning {
            self.state = State::StepComplete;
        }
        status
    }

    pub fn terminate(&mut self) -> Status {
        self.state = State::Terminated;
        Status::Ok
    }

    /// fmi2Reset: back to Instantiated with start values and a freshly made model, so no
    /// solver memory survives.
    pub fn reset(&mut self) -> Status {
        match M::instantiate(&self.context) {
            Ok(model) => {
                self.model = model;
                self.values = Values::start(&self.description.info.variables);
                self.time = self.context.start_time;
                self.last_successful_time = self.time;
                self.terminate_requested = false;
                self.dirty = true;
                self.state = State::Instantiated;
                Status::Ok
            }
            Err(e) => self.model_result("fmi2Reset", Err(e)),
        }
    }

    /// The variable a value reference names, checked against the type the call carries.
    fn lookup(
        &self,
        function: &str,
        vr: u32,
        ty: VariableType,
    ) -> Result<&'static super::Variable, Status> {
        let info = &self.description.info;
        let Some(v) = info.variable(vr) else {
            return Err(self.usage_error(
                function,
                &format!(
                    "value reference {vr} is not a variable of {} (valid: 0 to {})",
                    info.name,
                    info.variables.len().saturating_sub(1)
                ),
            ));
        };
        if v.variable_type() != ty {
            return Err(self.usage_error(
                function,
                &format!(
                    "{} (value reference {vr}) is {:?}, not {ty:?}",
                    v.name,
                    v.variable_type()
                ),
            ));
        }
        Ok(v)
    }

    /// Reads values of one type; outputs are brought up to date with the inputs first.
    pub fn get<T>(
        &mut self,
        function: &str,
        ty: VariableType,
        vrs: &[u32],
        out: &mut [T],
        convert: impl Fn(&Scalar) -> T,
    ) -> Status {
        if vrs.len() != out.len() {
            return self.usage_error(
                function,
                "the value reference and value arrays differ in length",
            );
        }
        for &vr in vrs {
            if let Err(s) = self.lookup(function, vr, ty) {
                return s;
            }
        }
        let mut status = Status::Ok;
        if self.dirty && matches!(self.state, State::InitializationMode | State::StepComplete) {
            status = self.evaluate(function);
            if status > Status::Warning {
                return status;
            }
        }
        for (slot, &vr) in out.iter_mut().zip(vrs) {
            match self.values.scalar(vr) {
                Some(Scalar::Real(x)) if !x.is_finite() => {
                    return self.usage_error(
                        function,
                        &format!(
                            "{} holds no valid value after the failed call before",
                            self.description.info.variables[vr as usize].name
                        ),
                    );
                }
                Some(s) => *slot = convert(s),
                None => unreachable!("value references were checked"),
            }
        }
        status
    }

    /// Whether the current state lets the importer set this variable (FMI 2.0 section 2.2.7).
    fn settable(&self, v: &super::Variable) -> bool {
        match self.state {
            State::Instantiated => v.has_start() && v.variability != Variability::Constant,
            State::InitializationMode => {
                v.causality == Causality::Input || (v.causality == Causality::Parameter)
            }
            State::StepComplete => {
                v.causality == Causality::Input
                    || (v.causality == Causality::Parameter
                        && v.variability == Variability::Tunable)
            }
            _ => false,
        }
    }

    /// Writes values of one type: all are checked first and only then applied, so a refused
    /// call changes nothing.
    pub fn set(
        &mut self,
        function: &str,
        ty: VariableType,
        vrs: &[u32],
        values: Vec<Scalar>,
    ) -> Status {
        if vrs.len() != values.len() {
            return self.usage_error(
                function,
                "the value reference and value arrays differ in length",
            );
        }
        for (&vr, value) in vrs.iter().zip(&values) {
            let v = match self.lookup(function, vr, ty) {
                Ok(v) => v,
                Err(s) => return s,
            };
            if !self.settable(v) {
                return self.usage_error(
                    function,
                    &format!(
                        "{} is a {:?} {:?} variable and cannot be set in state {:?}",
                        v.name, v.variability, v.causality, self.state
                    ),
                );
            }
            let number = match value {
                Scalar::Real(x) => Some(*x),
                Scalar::Integer(x) => Some(f64::from(*x)),
                _ => None,
            };
            if let Some(x) = number.filter(|&x| !v.accepts(x) && v.clamp_round_off(x).is_none()) {
                return self.usage_error(
                    function,
                    &format!(
                        "{} = {} is outside its valid range {}; the value was not set",
                        v.name,
                        super::variables::number_text(x),
                        v.range_text()
                    ),
                );
            }
        }
        for (&vr, mut value) in vrs.iter().zip(values) {
            if let Scalar::Real(x) = value {
                let v = &self.description.info.variables[vr as usize];
                if !v.accepts(x) {
                    let clamped = v.clamp_round_off(x).unwrap_or(x);
                    self.logger.trace(|| {
                        format!(
                            "{function}: {} = {x:e} is outside {} by round-off only; {clamped:e} is used",
                            v.name,
                            v.range_text()
                        )
                    });
                    value = Scalar::Real(clamped);
                }
            }
            if let Some(slot) = self.values.scalar_mut(vr) {
                if *slot != value {
                    *slot = value;
                    self.dirty = true;
                }
            }
        }
        Status::Ok
    }

    fn snapshot(&self) -> Option<Snapshot<M>> {
        Some(Snapshot {
            state: SavedState::of(self.state)?,
            time: self.time,
            values: self.values.clone(),
            dirty: self.dirty,
            model: self.model.clone(),
        })
    }

    fn restore(&mut self, snapshot: &Snapshot<M>) {
        self.state = snapshot.state.state();
        self.time = snapshot.time;
        self.last_successful_time = snapshot.time;
        self.terminate_requested = false;
        self.values.clone_from(&snapshot.values);
        self.dirty = snapshot.dirty;
        self.model = snapshot.model.clone();
    }

    fn owned(&self, function: &str, handle: StateHandle<M>) -> Result<(), Status> {
        if self.live_states.contains(&(handle as usize)) {
            Ok(())
        } else {
            Err(self.usage_error(
                function,
                "the FMU state is not one this instance made, or it was already freed",
            ))
        }
    }

    /// Hands a snapshot to the importer: in a new FMU state when `*handle` is null, else in
    /// the given one (which must be this instance's), as the standard lets both calls do.
    fn store(
        &mut self,
        function: &str,
        snapshot: Snapshot<M>,
        handle: &mut StateHandle<M>,
    ) -> Status {
        if handle.is_null() {
            let boxed = Box::into_raw(Box::new(snapshot));
            self.live_states.insert(boxed as usize);
            *handle = boxed;
        } else {
            if let Err(s) = self.owned(function, *handle) {
                return s;
            }
            // SAFETY: the address is one of this instance's live boxed snapshots.
            unsafe { **handle = snapshot };
        }
        Status::Ok
    }

    /// fmi2GetFMUstate: a new state when `*handle` is null, else the given one overwritten.
    pub(crate) fn get_state(&mut self, handle: &mut StateHandle<M>) -> Status {
        const F: &str = "fmi2GetFMUstate";
        let Some(snapshot) = self.snapshot() else {
            return self.usage_error(F, "no FMU state can be taken in this state");
        };
        self.store(F, snapshot, handle)
    }

    pub(crate) fn set_state(&mut self, handle: StateHandle<M>) -> Status {
        if let Err(s) = self.owned("fmi2SetFMUstate", handle) {
            return s;
        }
        // SAFETY: the address is one of this instance's live boxed snapshots.
        let snapshot = unsafe { &*handle };
        self.restore(snapshot);
        Status::Ok
    }

    pub(crate) fn free_state(&mut self, handle: &mut StateHandle<M>) -> Status {
        if handle.is_null() {
            return Status::Ok;
        }
        if let Err(s) = self.owned("fmi2FreeFMUstate", *handle) {
            return s;
        }
        self.live_states.remove(&(*handle as usize));
        // SAFETY: made by Box::into_raw in get_state/deserialize_state and not freed since.
        drop(unsafe { Box::from_raw(*handle) });
        *handle = std::ptr::null_mut();
        Status::Ok
    }

    pub(crate) fn serialize_state(&self, handle: StateHandle<M>) -> Result<Vec<u8>, Status> {
        self.owned("fmi2SerializeFMUstate", handle)?;
        // SAFETY: the address is one of this instance's live boxed snapshots.
        let snapshot = unsafe { &*handle };
        serialize::encode(snapshot, &self.description.guid)
            .map_err(|e| self.usage_error("fmi2SerializeFMUstate", &e.to_string()))
    }

    pub(crate) fn deserialize_state(
        &mut self,
        bytes: &[u8],
        handle: &mut StateHandle<M>,
    ) -> Status {
        const F: &str = "fmi2DeSerializeFMUstate";
        let snapshot: Snapshot<M> = match serialize::decode(bytes, &self.description.guid) {
            Ok(s) => s,
            Err(e) => return self.usage_error(F, &e.to_string()),
        };
        let table = &self.description.info.variables;
        let consistent = snapshot.values.len() == table.len()
            && table.iter().enumerate().all(|(vr, v)| {
                snapshot.values.scalar(vr as u32).map(Scalar::variable_type)
                    == Some(v.variable_type())
            });
        if !consistent {
            return self.usage_error(F, "the FMU state does not match this model's variables");
        }
        self.store(F, snapshot, handle)
    }

    pub fn do_step(&mut self, current: f64, step: f64) -> Status {
        const F: &str = "fmi2DoStep";
        if !(step.is_finite() && step > 0.0) {
            return self.usage_error(
                F,
                &format!("communicationStepSize = {step} must be a positive finite number"),
            );
        }
        if !current.is_finite()
            || (current - self.time).abs() > TIME_TOLERANCE * self.time.abs().max(1.0)
        {
            return self.usage_error(
                F,
                &format!(
                    "currentCommunicationPoint = {current} is not the instance's time {}",
                    self.time
                ),
            );
        }
        if let Some(stop) = self.context.stop_time {
            let end = current + step;
            if end > stop + TIME_TOLERANCE * stop.abs().max(1.0) {
                return self.usage_error(F, &format!("the step to t = {end} passes the stop time {stop} set in fmi2SetupExperiment"));
            }
        }
        if let Some(largest) = self.model.largest_step(&self.values) {
            if step > largest * (1.0 + TIME_TOLERANCE) {
                return self.usage_error(
                    F,
                    &format!(
                        "communicationStepSize = {} s is longer than the largest step this \
                         model finishes in bounded time with its present parameters, {} s; \
                         split it into shorter steps (the step was not taken)",
                        super::variables::number_text(step),
                        super::variables::number_text(largest)
                    ),
                );
            }
        }
        let result = self
            .model
            .do_step(current, step, &mut self.values, &self.logger)
            .and_then(|s| self.check_outputs().map(|_| s));
        self.dirty = false;
        let status = self.model_result(F, result);
        match status {
            Status::Ok | Status::Warning => {
                self.time = current + step;
                self.last_successful_time = self.time;
            }
            Status::Discard => {
                self.state = State::StepFailed;
                self.terminate_requested = true;
            }
            _ => {}
        }
        status
    }

    /// A caught panic: the model may be half-updated, so only what the Error state allows
    /// (reading, fmi2SetFMUstate, fmi2Reset, fmi2FreeInstance) remains.
    pub(crate) fn fail(&mut self, function: &str, message: &str) {
        self.logger.error(&format!("{function}: {message}"));
        self.state = State::Error;
    }

    pub fn last_successful_time(&self) -> f64 {
        self.last_successful_time
    }

    pub fn terminate_requested(&self) -> bool {
        self.terminate_requested
    }

    /// Frees every FMU state the importer did not free (fmi2FreeInstance).
    pub fn free_all_states(&mut self) {
        for address in self.live_states.drain() {
            // SAFETY: each address is a live Box made by this instance.
            drop(unsafe { Box::from_raw(address as StateHandle<M>) });
        }
    }
}

impl<M: FmuModel> Drop for Instance<M> {
    fn drop(&mut self) {
        self.free_all_states();
    }
}
