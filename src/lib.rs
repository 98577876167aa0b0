//! TBCC engine performance model and the generic FMI 2.0 co-simulation export layer.
//!
//! * [`fmi`]: the model-agnostic export layer (C ABI, state machine, variable table,
//!   modelDescription.xml generation, FMU state serialization).
//! * [`gas`]: gas dynamics foundation (thermally and calorically perfect gases,
//!   flow stations, shock and nozzle relations).
//! * [`inlet`]: variable-geometry 2-D mixed-compression inlet and its installation drags.
//! * [`installation`]: air-valve flow split, shared nozzle with mixing, nozzle base drag
//!   and installed performance of the parallel TBCC.
//! * [`ramjet`]: subsonic-combustion ramjet (diffuser, flame holders, Rayleigh heat addition,
//!   variable convergent-divergent nozzle).
//! * [`atmosphere`]: U.S. Standard Atmosphere 1976.
//! * [`flight`]: the flight condition at station 0, computed once and read by every part.
//! * [`cycle`]: turbofan cycle elements (inlet, ducts, compressors, burners, turbines,
//!   shafts, mixer, nozzle) with design and off-design modes.
//! * [`turbofan`]: turbofan component maps (NASA maps from pyCycle) and, to come, its cycle.
//! * [`solver`]: Newton-Raphson / Broyden solver for the cycle balance.
//! * [`tbcc`]: the combined engine: mode transition.
//! * [`models`]: the exported models.
//! * [`error`]: the one range error every relation returns outside its valid range.

pub mod atmosphere;
pub mod cycle;
pub mod error;
pub mod flight;
pub mod fmi;
pub mod gas;
pub mod inlet;
pub mod installation;
pub mod models;
pub mod ramjet;
pub mod solver;
pub mod tbcc;
pub mod turbofan;
