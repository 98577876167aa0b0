//! Turbofan of the TBCC engine: a two-spool mixed-flow afterburning turbofan with
//! pyCycle's component maps, solved at design and off-design with the balances of
//! pyCycle's `mixedflow_turbofan` example.
//!
//! * [`map`]: compressor and turbine performance maps (NASA pyCycle's published maps),
//!   with smooth lookups, pyCycle's map scaling and surge margins.
//! * [`definition`]: the engine definition read from JSON.
//! * [`cycle`]: the element chain in design and off-design modes.
//! * [`engine`]: design balance, map scaling, off-design balance with warm starts.
//! * [`power`]: power setting (throttle, afterburner) and continuation over the envelope.
//! * [`limiter`]: N1, N2 and Tt4 held by lowering the demanded Tt4.
//! * [`paths`]: the constant dynamic-pressure flight paths of the TBCC climb.
//! * [`transient`]: spool dynamics with rotor inertias.
//! * [`variable_geometry`]: vane schedules as map modifiers over corrected speed.
//! * [`unknowns`]: the named unknowns and residuals of the balances, the spool pair.
//! * [`error`]: the module's error values.
//! * [`validation`]: deltas against pyCycle's published case.

pub mod cycle;
pub mod definition;
pub mod engine;
pub mod error;
pub mod limiter;
pub mod map;
pub mod paths;
pub mod power;
pub mod transient;
pub mod unknowns;
pub mod validation;
pub mod variable_geometry;

pub use definition::EngineDefinition;
pub use engine::{OffDesignSolution, OffDesignSolver, OperatingPoint, Performance, Turbofan};
pub use error::{TurbofanError, TurbofanResult};
pub use power::PowerSetting;
pub use unknowns::{OffDesignUnknowns, SpoolPair};
