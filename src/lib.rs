//! `tbcc`: the physics of a turbine-based combined-cycle engine (a turbofan and a ramjet in
//! parallel behind one inlet, with one nozzle) and of the hypersonic vehicle it flies in. Plain
//! Rust without any FMI dependency: the FMUs in `fmu/` wrap it (docs/architecture.md).
//!
//! * [`atmosphere`]: U.S. Standard Atmosphere 1976.
//! * [`flight`]: the flight condition at station 0, computed once and read by every part.
//! * [`gas`]: gas dynamics foundation (thermally and calorically perfect gases, flow stations,
//!   shock and nozzle relations).
//! * [`cycle`]: turbofan cycle elements (inlet, ducts, compressors, burners, turbines, shafts,
//!   mixer, nozzle) with design and off-design modes.
//! * [`solver`]: Newton-Raphson / Broyden solver for the cycle balance.
//! * [`turbofan`]: the mixed-flow turbofan: engine definitions, component maps (NASA maps
//!   from pyCycle), design and off-design cycle, power setting and spool transients.
//! * [`inlet`]: variable-geometry 2-D mixed-compression inlet and its installation drags.
//! * [`ramjet`]: subsonic-combustion ramjet (diffuser, flame holders, Rayleigh heat addition,
//!   variable convergent-divergent nozzle).
//! * [`installation`]: air-valve flow split, shared nozzle with mixing, nozzle base drag and
//!   installed performance of the parallel TBCC.
//! * [`tbcc`]: the combined engine: its sized hardware (plant), mode schedule and transition,
//!   fuel controller and the dynamic engine state stepped in time.
//! * [`vehicle`]: the point-mass hypersonic vehicle: aerodynamics, equations of motion,
//!   guidance and integration.
//! * [`resources`]: where the engine definitions and maps are (the folder is always passed
//!   in; [`resources::repository`] names this repository's).
//! * [`error`]: the one range error every relation returns outside its valid range.

pub mod atmosphere;
pub mod cycle;
pub mod error;
pub mod flight;
pub mod gas;
pub mod inlet;
pub mod installation;
pub mod ramjet;
pub mod resources;
pub mod solver;
pub mod tbcc;
pub mod turbofan;
pub mod vehicle;
