//! The inlet's last solutions, reused while the flight condition and the demand are
//! unchanged (issue 17): the inlet is a pure function of the free stream and the engines'
//! demand ([`crate::inlet::Inlet::solve`]), and a quasi-steady engine asks it the same
//! question sub-step after sub-step, so a memo returns the same solution bit for bit
//! without solving the shock system again. One entry per kind of demand (critical supply,
//! corrected flow), the two a sub-step asks with the ramjet lit. Each entry also keeps its
//! solution's spillage drag once asked ([`spillage_drag`], a pure function of the inlet and
//! the solution, about 22k instructions at Mach 0.8). The memo belongs to the
//! plant its engine state runs with; it is not saved with the FMU state (an empty memo
//! gives the same results).

use crate::flight::FlightState;
use crate::inlet::drag::spillage_drag;
use crate::inlet::{EngineDemand, Inlet, InletError, InletSolution};

/// A solution and the question it answers.
#[derive(Debug, Clone, Copy)]
struct Entry {
    flight: FlightState,
    demand: EngineDemand,
    solution: InletSolution,
    /// The solution's spillage drag, N, once asked for.
    spillage_drag: Option<f64>,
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
        let slot = self.slot(demand);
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
            spillage_drag: None,
        });
        Ok(solution)
    }

    /// The spillage drag ([`spillage_drag`]) of `solution`, the answer to `demand` at
    /// `flight`: from the memo when its entry holds that question.
    pub(super) fn spillage_drag(
        &mut self,
        inlet: &Inlet,
        flight: &FlightState,
        demand: EngineDemand,
        solution: &InletSolution,
    ) -> Result<f64, InletError> {
        match self.slot(demand) {
            Some(entry) if entry.flight == *flight && entry.demand == demand => {
                if let Some(drag) = entry.spillage_drag {
                    return Ok(drag);
                }
                let drag = spillage_drag(inlet, solution)?.drag;
                entry.spillage_drag = Some(drag);
                Ok(drag)
            }
            _ => Ok(spillage_drag(inlet, solution)?.drag),
        }
    }

    /// The entry for the kind of `demand`.
    fn slot(&mut self, demand: EngineDemand) -> &mut Option<Entry> {
        match demand {
            EngineDemand::Critical => &mut self.entries[0],
            EngineDemand::CorrectedFlow(_) => &mut self.entries[1],
        }
    }
}
