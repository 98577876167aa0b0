//! Damped Newton-Raphson for square nonlinear systems F(x) = 0.
//!
//! The method follows Dennis & Schnabel, *Numerical Methods for Unconstrained
//! Optimization and Nonlinear Equations* (SIAM 1996), appendix algorithms A5.4.1
//! (finite-difference Jacobian) and A6.3.1 (backtracking line search) and section 8.1
//! (Broyden's method):
//!
//! * Jacobian J by forward differences with step `h_j = sqrt(eps) max(|x_j|, typical_j)`
//!   (the step is taken backward where the forward point would cross an upper bound,
//!   and the other way if the residual function refuses the point), factorised by
//!   nalgebra's LU with partial pivoting and kept as its inverse H.
//! * Newton direction `d = -H F(x)`, shortened so that no unknown moves by more than
//!   `max_step_fraction max(|x_j|, typical_j)`.
//! * Backtracking on `f = |F|^2 / 2`: a trial `x + lambda d`, projected onto the bounds,
//!   is accepted when `f(trial) <= (1 - 2 alpha lambda) f(x)` (Armijo, alpha = 1e-4);
//!   otherwise lambda is reduced by the minimiser of the quadratic through f(0),
//!   f'(0) = -2 f(0) and f(lambda), safeguarded to [0.1, 0.5] lambda. A trial at which
//!   the residual function returns an error or a non-finite value counts as a failed
//!   trial (lambda / 4), so physical limits of the model (a choked duct, a temperature
//!   outside the gas tables) act as barriers instead of aborting the solve.
//! * Jacobian reuse: after an accepted step H receives Broyden's rank-one update
//!   ([`super::broyden`]) or, with Broyden disabled, is kept as it is (chord method);
//!   a new finite-difference Jacobian is taken when the residual norm falls by less than
//!   the factor `refresh_ratio` in one step, or when the line search fails with an old
//!   Jacobian. The last Jacobian is kept between calls, so a warm start from a nearby
//!   solution costs only a few residual evaluations.
//!
//! Convergence: `max_i |F_i| <= tolerance`. The residuals are expected to be
//! normalised by the caller (relative errors such as `(W_nozzle - W)/W`), so the
//! default tolerance 1e-8 is a relative tolerance.
//!
//! No heap allocation per iteration: all vectors and matrices live in the
//! [`NewtonSolver`]; only each new LU factorisation allocates nalgebra's factor
//! storage (n^2 + n numbers), once per finite-difference Jacobian.

use super::broyden::update_inverse;
use super::counters;
use nalgebra::{DMatrix, DVector, LU};

/// Settings of the Newton iteration.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct NewtonOptions {
    /// Convergence when the largest residual magnitude is at most this.
    pub tolerance: f64,
    /// Most Newton iterations per call.
    pub max_iterations: usize,
    /// Most step reductions in one line search.
    pub max_backtracks: usize,
    /// Armijo sufficient-decrease constant alpha.
    pub sufficient_decrease: f64,
    /// Largest move of unknown j in one step, as a multiple of `max(|x_j|, typical_j)`.
    pub max_step_fraction: f64,
    /// Update the inverse Jacobian by Broyden's formula between finite-difference
    /// Jacobians (otherwise reuse it unchanged).
    pub broyden: bool,
    /// A new Jacobian is taken when one step reduces the residual norm by less than this
    /// factor (norm_new / norm_old above it).
    pub refresh_ratio: f64,
}

impl Default for NewtonOptions {
    fn default() -> Self {
        NewtonOptions {
            tolerance: 1e-8,
            max_iterations: 50,
            max_backtracks: 12,
            sufficient_decrease: 1e-4,
            max_step_fraction: f64::INFINITY,
            broyden: true,
            refresh_ratio: 0.7,
        }
    }
}

/// Why the iteration stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopReason {
    /// The largest residual magnitude reached the tolerance.
    Converged,
    /// The iteration cap was reached first.
    IterationLimit,
    /// No sufficient decrease along the direction of a fresh Jacobian: a local
    /// minimum of |F| that is not a root, or a barrier of the residual function.
    LineSearchFailed,
    /// The finite-difference Jacobian is singular.
    SingularJacobian,
    /// The residual function failed (error or non-finite value) on both sides of an
    /// unknown while differencing.
    JacobianEvaluationFailed,
}

/// Outcome of one call of [`NewtonSolver::solve`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolveReport {
    /// Why the iteration stopped.
    pub stop: StopReason,
    /// Newton iterations taken.
    pub iterations: usize,
    /// Residual function calls, including those for finite differences.
    pub residual_evaluations: usize,
    /// Finite-difference Jacobians computed.
    pub jacobian_evaluations: usize,
    /// Largest residual magnitude at the returned unknowns.
    pub residual_norm: f64,
}

/// Errors of [`NewtonSolver`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SolveError<E> {
    /// The unknown vector does not have the solver's dimension.
    #[error("unknown vector has {found} entries, the solver was built for {expected}")]
    DimensionMismatch {
        /// Solver dimension.
        expected: usize,
        /// Length passed.
        found: usize,
    },
    /// A bound or typical magnitude is NaN, or a lower bound exceeds its upper bound.
    #[error("invalid limits of unknown {index}: lower {lower}, upper {upper}, typical {typical}")]
    InvalidLimits {
        /// Index of the unknown.
        index: usize,
        /// Its lower bound.
        lower: f64,
        /// Its upper bound.
        upper: f64,
        /// Its typical magnitude (must be positive and finite).
        typical: f64,
    },
    /// The residual function failed at the starting point.
    #[error("residual function failed at the starting point: {0}")]
    Residual(E),
    /// The residual function returned a non-finite value at the starting point.
    #[error("residual {index} is not finite at the starting point")]
    NonFiniteResidual {
        /// Index of the first non-finite residual.
        index: usize,
    },
    /// The iteration stopped without converging; the unknowns hold the best point found.
    #[error("Newton iteration did not converge ({report:?})")]
    NotConverged {
        /// What happened.
        report: SolveReport,
    },
}

/// Preallocated Newton-Raphson solver for systems of a fixed dimension. Reuse one per
/// problem: the buffers and the last Jacobian carry over between calls.
/// Serializable with its buffers and last inverse Jacobian, so that a restored solver
/// continues exactly as the saved one would have.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct NewtonSolver {
    options: NewtonOptions,
    lower: DVector<f64>,
    upper: DVector<f64>,
    typical: DVector<f64>,
    residual: DVector<f64>,
    trial_unknowns: DVector<f64>,
    trial_residual: DVector<f64>,
    direction: DVector<f64>,
    step: DVector<f64>,
    residual_change: DVector<f64>,
    scratch: DVector<f64>,
    jacobian: DMatrix<f64>,
    inverse: DMatrix<f64>,
    inverse_valid: bool,
}

/// Result of one residual evaluation inside the iteration.
enum Evaluation {
    Finite,
    Failed,
}

impl NewtonSolver {
    /// Solver for `dimension` unknowns, unbounded, typical magnitudes 1.
    pub fn new(dimension: usize, options: NewtonOptions) -> NewtonSolver {
        let vector = || DVector::zeros(dimension);
        NewtonSolver {
            options,
            lower: DVector::from_element(dimension, f64::NEG_INFINITY),
            upper: DVector::from_element(dimension, f64::INFINITY),
            typical: DVector::from_element(dimension, 1.0),
            residual: vector(),
            trial_unknowns: vector(),
            trial_residual: vector(),
            direction: vector(),
            step: vector(),
            residual_change: vector(),
            scratch: vector(),
            jacobian: DMatrix::zeros(dimension, dimension),
            inverse: DMatrix::zeros(dimension, dimension),
            inverse_valid: false,
        }
    }

    /// Number of unknowns.
    pub fn dimension(&self) -> usize {
        self.residual.len()
    }

    /// Options in use.
    pub fn options(&self) -> &NewtonOptions {
        &self.options
    }

    /// Sets the bounds of the unknowns and their typical magnitudes (the scale of
    /// finite-difference steps and step limits). Each slice has the solver's dimension.
    pub fn set_limits<E>(
        &mut self,
        lower: &[f64],
        upper: &[f64],
        typical: &[f64],
    ) -> Result<(), SolveError<E>> {
        let n = self.dimension();
        for found in [lower.len(), upper.len(), typical.len()] {
            if found != n {
                return Err(SolveError::DimensionMismatch { expected: n, found });
            }
        }
        for index in 0..n {
            let (lo, hi, ty) = (lower[index], upper[index], typical[index]);
            if lo.is_nan() || hi.is_nan() || lo > hi || !(ty > 0.0 && ty.is_finite()) {
                return Err(SolveError::InvalidLimits {
                    index,
                    lower: lo,
                    upper: hi,
                    typical: ty,
                });
            }
        }
        self.lower.copy_from_slice(lower);
        self.upper.copy_from_slice(upper);
        self.typical.copy_from_slice(typical);
        Ok(())
    }

    /// Forgets the stored Jacobian: the next call starts with a fresh one.
    pub fn reset_jacobian(&mut self) {
        self.inverse_valid = false;
    }

    /// Solves `residual(x, F) = 0` starting from `unknowns`, which receives the solution
    /// (or, on failure, the best point found). `residual` writes F(x) into its second
    /// argument.
    pub fn solve<E, F>(
        &mut self,
        residual: F,
        unknowns: &mut DVector<f64>,
    ) -> Result<SolveReport, SolveError<E>>
    where
        F: FnMut(&DVector<f64>, &mut DVector<f64>) -> Result<(), E>,
    {
        let result = self.iterate(residual, unknowns);
        match &result {
            Ok(report) | Err(SolveError::NotConverged { report }) => counters::record_newton(
                report.iterations,
                report.residual_evaluations,
                report.jacobian_evaluations,
            ),
            // Refused at the starting point, after its one evaluation.
            Err(SolveError::Residual(_) | SolveError::NonFiniteResidual { .. }) => {
                counters::record_newton(0, 1, 0)
            }
            Err(_) => counters::record_newton(0, 0, 0),
        }
        result
    }

    /// The iteration of [`NewtonSolver::solve`].
    fn iterate<E, F>(
        &mut self,
        mut residual: F,
        unknowns: &mut DVector<f64>,
    ) -> Result<SolveReport, SolveError<E>>
    where
        F: FnMut(&DVector<f64>, &mut DVector<f64>) -> Result<(), E>,
    {
        let n = self.dimension();
        if unknowns.len() != n {
            return Err(SolveError::DimensionMismatch {
                expected: n,
                found: unknowns.len(),
            });
        }
        if n == 0 {
            // Nothing to solve (and nalgebra's amax is undefined on empty vectors).
            return Ok(SolveReport {
                stop: StopReason::Converged,
                iterations: 0,
                residual_evaluations: 0,
                jacobian_evaluations: 0,
                residual_norm: 0.0,
            });
        }
        project(unknowns, &self.lower, &self.upper);
        let mut report = SolveReport {
            stop: StopReason::IterationLimit,
            iterations: 0,
            residual_evaluations: 1,
            jacobian_evaluations: 0,
            residual_norm: f64::INFINITY,
        };
        residual(unknowns, &mut self.residual).map_err(SolveError::Residual)?;
        if let Some(index) = self.residual.iter().position(|r| !r.is_finite()) {
            return Err(SolveError::NonFiniteResidual { index });
        }
        report.residual_norm = self.residual.amax();
        if report.residual_norm <= self.options.tolerance {
            report.stop = StopReason::Converged;
            return Ok(report);
        }
        let mut fresh = false;
        if !self.inverse_valid {
            if let Some(stop) = self.refresh_jacobian(&mut residual, unknowns, &mut report) {
                return finish(report, stop);
            }
            fresh = true;
        }
        while report.iterations < self.options.max_iterations {
            report.iterations += 1;
            self.newton_direction(unknowns);
            let accepted = self.line_search(&mut residual, unknowns, &mut report);
            if !accepted {
                if fresh {
                    return finish(report, StopReason::LineSearchFailed);
                }
                if let Some(stop) = self.refresh_jacobian(&mut residual, unknowns, &mut report) {
                    return finish(report, stop);
                }
                fresh = true;
                continue;
            }
            // Accepted: trial_unknowns / trial_residual hold the new point.
            let new_norm = self.trial_residual.amax();
            let ratio = new_norm / report.residual_norm;
            self.step.copy_from(&self.trial_unknowns);
            self.step -= &*unknowns;
            unknowns.copy_from(&self.trial_unknowns);
            self.residual_change.copy_from(&self.trial_residual);
            self.residual_change -= &self.residual;
            self.residual.copy_from(&self.trial_residual);
            report.residual_norm = new_norm;
            if new_norm <= self.options.tolerance {
                return finish(report, StopReason::Converged);
            }
            fresh = false;
            let updated = !self.options.broyden
                || update_inverse(
                    &mut self.inverse,
                    &self.step,
                    &self.residual_change,
                    &mut self.direction,
                    &mut self.scratch,
                );
            if ratio > self.options.refresh_ratio || !updated {
                if let Some(stop) = self.refresh_jacobian(&mut residual, unknowns, &mut report) {
                    return finish(report, stop);
                }
                fresh = true;
            }
        }
        finish(report, StopReason::IterationLimit)
    }

    /// Evaluates the residual at `trial_unknowns` into `trial_residual`.
    fn evaluate_trial<E, F>(&mut self, residual: &mut F, report: &mut SolveReport) -> Evaluation
    where
        F: FnMut(&DVector<f64>, &mut DVector<f64>) -> Result<(), E>,
    {
        report.residual_evaluations += 1;
        match residual(&self.trial_unknowns, &mut self.trial_residual) {
            Ok(()) if self.trial_residual.iter().all(|r| r.is_finite()) => Evaluation::Finite,
            _ => Evaluation::Failed,
        }
    }

    /// Finite-difference Jacobian at `unknowns` (whose residual is in `residual`),
    /// factorised and inverted into `inverse`. Returns a stop reason on failure.
    fn refresh_jacobian<E, F>(
        &mut self,
        residual: &mut F,
        unknowns: &DVector<f64>,
        report: &mut SolveReport,
    ) -> Option<StopReason>
    where
        F: FnMut(&DVector<f64>, &mut DVector<f64>) -> Result<(), E>,
    {
        report.jacobian_evaluations += 1;
        self.inverse_valid = false;
        let relative_step = f64::EPSILON.sqrt();
        for column in 0..self.dimension() {
            let x = unknowns[column];
            let magnitude = x.abs().max(self.typical[column]);
            let forward = if x + relative_step * magnitude > self.upper[column] {
                -1.0
            } else {
                1.0
            };
            let mut differenced = false;
            for direction in [forward, -forward] {
                self.trial_unknowns.copy_from(unknowns);
                self.trial_unknowns[column] = x + direction * relative_step * magnitude;
                // The step actually representable in floating point.
                let h = self.trial_unknowns[column] - x;
                if let Evaluation::Finite = self.evaluate_trial(residual, report) {
                    for row in 0..self.dimension() {
                        self.jacobian[(row, column)] =
                            (self.trial_residual[row] - self.residual[row]) / h;
                    }
                    differenced = true;
                    break;
                }
            }
            if !differenced {
                return Some(StopReason::JacobianEvaluationFailed);
            }
        }
        let lu = LU::new(self.jacobian.clone());
        if !lu.try_inverse_to(&mut self.inverse) || self.inverse.iter().any(|v| !v.is_finite()) {
            return Some(StopReason::SingularJacobian);
        }
        self.inverse_valid = true;
        None
    }

    /// Newton direction `-H F`, shortened to the step limit, into `direction`.
    fn newton_direction(&mut self, unknowns: &DVector<f64>) {
        self.inverse.mul_to(&self.residual, &mut self.direction);
        self.direction.neg_mut();
        let mut shrink: f64 = 1.0;
        for j in 0..self.dimension() {
            let limit = self.options.max_step_fraction * unknowns[j].abs().max(self.typical[j]);
            let size = self.direction[j].abs();
            if size > limit {
                shrink = shrink.min(limit / size);
            }
        }
        if shrink < 1.0 {
            self.direction *= shrink;
        }
    }

    /// Backtracking line search along `direction`. On success the accepted point and
    /// its residual are in `trial_unknowns` and `trial_residual`.
    fn line_search<E, F>(
        &mut self,
        residual: &mut F,
        unknowns: &DVector<f64>,
        report: &mut SolveReport,
    ) -> bool
    where
        F: FnMut(&DVector<f64>, &mut DVector<f64>) -> Result<(), E>,
    {
        let merit = 0.5 * self.residual.norm_squared();
        let alpha = self.options.sufficient_decrease;
        let mut lambda: f64 = 1.0;
        for _ in 0..=self.options.max_backtracks {
            self.trial_unknowns.copy_from(unknowns);
            self.trial_unknowns.axpy(lambda, &self.direction, 1.0);
            project(&mut self.trial_unknowns, &self.lower, &self.upper);
            if self.trial_unknowns == *unknowns {
                return false;
            }
            lambda = match self.evaluate_trial(residual, report) {
                Evaluation::Finite => {
                    let trial_merit = 0.5 * self.trial_residual.norm_squared();
                    if trial_merit <= (1.0 - 2.0 * alpha * lambda) * merit {
                        return true;
                    }
                    let quadratic =
                        merit * lambda * lambda / (trial_merit - merit + 2.0 * merit * lambda);
                    quadratic.clamp(0.1 * lambda, 0.5 * lambda)
                }
                Evaluation::Failed => 0.25 * lambda,
            };
        }
        false
    }
}

/// Clamps each unknown into its bounds.
fn project(unknowns: &mut DVector<f64>, lower: &DVector<f64>, upper: &DVector<f64>) {
    for ((x, lo), hi) in unknowns.iter_mut().zip(lower.iter()).zip(upper.iter()) {
        *x = x.clamp(*lo, *hi);
    }
}

fn finish<E>(mut report: SolveReport, stop: StopReason) -> Result<SolveReport, SolveError<E>> {
    report.stop = stop;
    if stop == StopReason::Converged {
        Ok(report)
    } else {
        Err(SolveError::NotConverged { report })
    }
}
