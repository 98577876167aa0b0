//! Limit holding: the power setting's main-burner temperature lowered until the spool
//! speeds N1, N2 and Tt4 are within the definition's limits (a max-selector of the
//! speed and temperature loops over the pilot's demand, the usual structure of a
//! turbofan fuel control: Walsh & Fletcher, *Gas Turbine Performance*, 2nd ed., 2004,
//! ch. 7; Jaw & Mattingly, *Aircraft Engine Controls*, AIAA 2009, ch. 6).
//!
//! The held Tt4 is found by bisection between the schedule's idle Tt4 and the demanded
//! one, every solve warm-started (with continuation) from the last. A demand whose point
//! does not converge counts as above a limit (corrected speeds beyond the maps are
//! what an overspeed looks like to the balance). Tt2 is the flight condition's, which no
//! fuel control changes: it stays reported in `limits_exceeded`.

use super::definition::FlightCondition;
use super::engine::{OffDesignSolution, OffDesignSolver, Turbofan};
use super::error::TurbofanResult;
use super::power::PowerSetting;

/// Bisection steps on Tt4: the held Tt4 within 2^-12 of the idle-to-demand span.
const BISECTION_STEPS: usize = 12;

/// A solution with the limits held, and whether holding them lowered the demand.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeldSolution {
    pub solution: OffDesignSolution,
    /// Tt4 the pilot's setting asked for, K.
    pub demanded_tt4_k: f64,
    /// Whether N1, N2 or Tt4 (or a demand beyond convergence) lowered Tt4.
    pub limited: bool,
}

impl Turbofan {
    /// The largest of N1/N1,max, N2/N2,max and Tt4/Tt4,max of a solution.
    pub fn limit_fraction(&self, solution: &OffDesignSolution) -> f64 {
        let limits = &self.definition().limits;
        let p = &solution.performance;
        (p.n1_rpm / limits.max_n1_rpm)
            .max(p.n2_rpm / limits.max_n2_rpm)
            .max(p.tt4_k / limits.max_tt4_k)
    }

    /// Solves a power setting with N1, N2 and Tt4 held at or below their limits.
    pub fn solve_held(
        &self,
        solver: &mut OffDesignSolver,
        flight: FlightCondition,
        setting: PowerSetting,
    ) -> TurbofanResult<HeldSolution> {
        let demand = self.operating_point(flight, setting)?;
        let within = |result: &TurbofanResult<OffDesignSolution>| matches!(result, Ok(s) if self.limit_fraction(s) <= 1.0);
        let start = solver.clone();
        let direct = self.solve_continued(solver, &demand);
        if within(&direct) {
            return Ok(HeldSolution {
                solution: direct?,
                demanded_tt4_k: demand.tt4_k,
                limited: false,
            });
        }
        if direct.is_err() {
            // Continuation toward a failed demand can leave the solver at the edge of a
            // map; idle is approached from where this point started.
            *solver = start;
        }
        let mut low = demand;
        low.tt4_k = self.definition().power_setting.idle_tt4_k;
        let mut best = self.solve_continued(solver, &low);
        if !within(&best) {
            // Idle itself is beyond a limit or does not converge: that is the answer.
            return best.map(|solution| HeldSolution {
                solution,
                demanded_tt4_k: demand.tt4_k,
                limited: true,
            });
        }
        let (mut below, mut above) = (low.tt4_k, demand.tt4_k);
        for _ in 0..BISECTION_STEPS {
            let mut trial = demand;
            trial.tt4_k = 0.5 * (below + above);
            let result = self.solve_continued(solver, &trial);
            if within(&result) {
                below = trial.tt4_k;
                best = result;
            } else {
                above = trial.tt4_k;
            }
        }
        best.map(|solution| HeldSolution {
            solution,
            demanded_tt4_k: demand.tt4_k,
            limited: true,
        })
    }
}
