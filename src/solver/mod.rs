//! Nonlinear equation solvers for the engine cycle balance.
//!
//! * [`newton`]: damped Newton-Raphson on a finite-difference Jacobian with Jacobian
//!   reuse, Broyden updates, a backtracking line search and bounds on the unknowns,
//!   in a preallocated, reusable [`NewtonSolver`].
//! * [`broyden`]: the rank-one ("good" Broyden) update of the inverse Jacobian used
//!   between finite-difference Jacobians.
//! * [`counters`]: per-thread work counters (Newton iterations, residual evaluations, gas
//!   inversions) that the benchmarks print.

pub mod broyden;
pub mod counters;
pub mod newton;

pub use newton::{NewtonOptions, NewtonSolver, SolveError, SolveReport, StopReason};
