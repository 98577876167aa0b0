//! The FMI 2.0 co-simulation state machine (FMI 2.0.4 specification, section 4.2.4) as one
//! table: for each function, the set of states in which it may be called. Every entry point
//! checks it first; a call in a wrong state returns fmi2Error, is logged and changes nothing.
//! The model-exchange states do not exist in a co-simulation-only FMU.

/// The states of a co-simulation slave, as bit flags so that a set of states is one mask.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u16)]
pub enum State {
    StartAndEnd = 1 << 0,
    Instantiated = 1 << 1,
    InitializationMode = 1 << 2,
    StepComplete = 1 << 3,
    StepInProgress = 1 << 4,
    StepFailed = 1 << 5,
    StepCanceled = 1 << 6,
    Terminated = 1 << 7,
    Error = 1 << 8,
    Fatal = 1 << 9,
}

use State::*;

const fn mask(states: &[State]) -> u16 {
    let mut m = 0;
    let mut i = 0;
    while i < states.len() {
        m |= states[i] as u16;
        i += 1;
    }
    m
}

/// Every FMI 2.0 common and co-simulation function that takes an instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Function {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetValues,
    SetValues,
    FmuState,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
}

const ALIVE: u16 = mask(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
const READABLE: u16 = mask(&[
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);

impl Function {
    /// The states in which the function may be called.
    pub const fn allowed(self) -> u16 {
        match self {
            Function::SetDebugLogging => ALIVE | StepInProgress as u16,
            // fmi2FreeInstance is also the only call allowed after fmi2Fatal.
            Function::FreeInstance => ALIVE | Fatal as u16,
            Function::SetupExperiment | Function::EnterInitializationMode => Instantiated as u16,
            Function::ExitInitializationMode => InitializationMode as u16,
            Function::Terminate => mask(&[StepComplete, StepFailed]),
            Function::Reset | Function::FmuState => ALIVE,
            Function::GetValues | Function::GetDirectionalDerivative => READABLE,
            Function::SetValues => mask(&[Instantiated, InitializationMode, StepComplete]),
            Function::SetRealInputDerivatives => {
                mask(&[Instantiated, InitializationMode, StepComplete])
            }
            Function::GetRealOutputDerivatives => {
                mask(&[StepComplete, StepFailed, StepCanceled, Terminated, Error])
            }
            Function::DoStep => StepComplete as u16,
            Function::CancelStep => StepInProgress as u16,
            Function::GetStatus => mask(&[StepComplete, StepInProgress, StepFailed, Terminated]),
        }
    }

    pub fn allows(self, state: State) -> bool {
        self.allowed() & state as u16 != 0
    }
}
