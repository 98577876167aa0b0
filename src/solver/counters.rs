//! Work counters of the numerical kernels, per thread: Newton solves of the engine balances
//! (iterations, residual evaluations, finite-difference Jacobians) and the scalar gas
//! inversions (T(h), T(s0), static state from Mach number or area, shock and duct roots).
//! Benchmarks read them around a step to print the work behind each timing; a counter is a
//! plain thread-local add, cheap enough to stay in release builds.

use std::cell::Cell;

/// Work done since the thread started (or between two [`snapshot`]s, by subtraction).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct WorkCounts {
    /// Calls of [`super::NewtonSolver::solve`].
    pub newton_solves: u64,
    /// Newton iterations in them.
    pub newton_iterations: u64,
    /// Residual evaluations in them (each an element-chain evaluation for the turbofan),
    /// finite differences included.
    pub residual_evaluations: u64,
    /// Finite-difference Jacobians in them.
    pub jacobian_evaluations: u64,
    /// Scalar root solves of the gas kernels (`gas::solve`).
    pub gas_inversions: u64,
    /// Function evaluations in those scalar solves.
    pub gas_inversion_evaluations: u64,
}

impl std::ops::Sub for WorkCounts {
    type Output = WorkCounts;
    fn sub(self, earlier: WorkCounts) -> WorkCounts {
        WorkCounts {
            newton_solves: self.newton_solves - earlier.newton_solves,
            newton_iterations: self.newton_iterations - earlier.newton_iterations,
            residual_evaluations: self.residual_evaluations - earlier.residual_evaluations,
            jacobian_evaluations: self.jacobian_evaluations - earlier.jacobian_evaluations,
            gas_inversions: self.gas_inversions - earlier.gas_inversions,
            gas_inversion_evaluations: self.gas_inversion_evaluations
                - earlier.gas_inversion_evaluations,
        }
    }
}

thread_local! {
    static COUNTS: Cell<WorkCounts> = const {
        Cell::new(WorkCounts {
            newton_solves: 0,
            newton_iterations: 0,
            residual_evaluations: 0,
            jacobian_evaluations: 0,
            gas_inversions: 0,
            gas_inversion_evaluations: 0,
        })
    };
}

/// The counts of this thread so far.
pub fn snapshot() -> WorkCounts {
    COUNTS.with(Cell::get)
}

fn add(change: impl FnOnce(&mut WorkCounts)) {
    COUNTS.with(|counts| {
        let mut value = counts.get();
        change(&mut value);
        counts.set(value);
    });
}

/// Records one Newton solve.
pub(crate) fn record_newton(iterations: usize, residual_evaluations: usize, jacobians: usize) {
    add(|c| {
        c.newton_solves += 1;
        c.newton_iterations += iterations as u64;
        c.residual_evaluations += residual_evaluations as u64;
        c.jacobian_evaluations += jacobians as u64;
    });
}

/// Records one scalar gas inversion of `evaluations` function evaluations.
pub(crate) fn record_gas_inversion(evaluations: usize) {
    add(|c| {
        c.gas_inversions += 1;
        c.gas_inversion_evaluations += evaluations as u64;
    });
}
