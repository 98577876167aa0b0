//! Gas dynamics foundation for the engine components (inlet, turbofan, ramjet, nozzle).
//!
//! * [`Gas`]: properties of one gas of fixed composition, calorically perfect (constant
//!   cp, gamma) or thermally perfect (NASA 7-coefficient polynomials, see [`species`]):
//!   R, cp(T), sensible h(T), gamma(T), entropy function s0(T) and the inverses T(h),
//!   T(s0).
//! * [`GasModel`] and [`Fuel`]: air and frozen lean products of a hydrocarbon CH_y at any
//!   fuel-air ratio up to stoichiometric.
//! * [`FlowStation`] and [`StaticState`]: total state of a stream and its static state
//!   from Mach number, area or static pressure; choked mass flux and A/A*.
//! * [`burner`]: energy balance of a burner, afterburner or ramjet combustor.
//! * [`shock`], [`expansion`], [`duct`], [`nozzle`]: normal and oblique shocks,
//!   Prandtl-Meyer expansion, Rayleigh and Fanno flow, convergent-divergent nozzle, for
//!   both gas models.
//! * [`perfect`]: the closed-form calorically perfect relations of NACA Report 1135.
//!
//! SI units throughout (K, Pa, kg/s, J/kg, m, rad). Errors are [`GasError`] values.
//! Sources and equations are given in each module and in `docs/gas.md`.

pub mod burner;
pub mod duct;
pub mod equilibrium;
pub mod error;
pub mod expansion;
mod model;
pub mod nozzle;
pub mod perfect;
pub mod shock;
pub(crate) mod solve;
pub mod species;
pub mod station;
pub mod thermo;

pub use burner::{Burner, BurnerSolution};
pub use duct::DuctExit;
pub use error::{GasError, GasResult};
pub use model::{Chemistry, Fuel, GasModel};
pub use nozzle::{Isentrope, Nozzle, NozzleRegime, NozzleSolution};
pub use shock::{MaxDeflection, ShockSolution};
pub use station::{FlowBranch, FlowStation, StaticState};
pub use thermo::{Gas, GasKind, REFERENCE_TEMPERATURE};
