//! The inlet's last solutions, reused while the flight condition and the demand are
//! unchanged (issue 17): the inlet is a pure function of the free stream and the engines'
//! demand ([`crate::inlet::Inlet::solve`]), and a quasi-steady engine asks it the same
//! question sub-step after sub-step, so a memo returns the same solution bit for bit
//! without solving the shock system again. One entry per kind of demand (critical supply,
//! corrected flow), the two a sub-step asks with the ramjet lit. The memo belongs to the
//! plant its engine state runs with; it is not saved with the FMU state (an empty memo
//! gives the same results).

use crate::flight::FlightState;
use crate::inlet::{EngineDemand, Inlet, InletError, InletSolution};

/// A solution and the question it answers.
#[derive(Debug, Clone, Copy)]
struct Entry {
    flight: FlightState,
    demand: EngineDemand,
    solution: InletSolution,
}

/// The last solution for each kind of demand.
#[derive(Debug, Clone, Default)]
pub(super) struct InletMemo {
    /// Critical demand, corrected-flow demand.
    entries: [Option<Entry>; 2],
}

impl InletMemo {
    /// `inlet` solved at `flight` for `demand`, from the memo when it holds that question.
    pub(super) fn solve(
        &mut self,
        inlet: &Inlet,
        flight: &FlightState,
        demand: EngineDemand,
    ) -> Result<InletSolution, InletError> {
        let slot = match demand {
            EngineDemand::Critical => &mut self.entries[0],
            EngineDemand::CorrectedFlow(_) => &mut self.entries[1],
        };
        if let Some(entry) = slot {
            if entry.flight == *flight && entry.demand == demand {
                return Ok(entry.solution);
            }
        }
        let solution = inlet.solve(flight, demand)?;
        *slot = Some(Entry {
            flight: *flight,
            demand,
            solution,
        });
        Ok(solution)
    }
}
