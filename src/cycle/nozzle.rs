//! Exhaust nozzle element (stations 7-8-9): a convergent-divergent nozzle with gross
//! thrust coefficient Cfg, solved by [`crate::gas::Nozzle`].
//!
//! * Design (pyCycle `Nozzle` of type CD at design): the throat passes the stream's
//!   flow choked, `A8 = W / (rho V)*`; the exit expands it fully to the ambient
//!   pressure, `A9 = W / (rho V)(p9 = p_amb)` (isentropic). When the nozzle pressure
//!   ratio is below critical the nozzle is convergent, `A8 = A9` at `p9 = p_amb`.
//! * Off-design: fixed A8, A9; the nozzle's flow capacity at the inlet total state
//!   gives the residual `(W_in - W_capacity)/W_in` that the cycle drives to zero
//!   (pyCycle balances the engine's mass flow on the design throat area).
//! * Gross thrust `Fg = Cfg [W V9 + (p9 - p_amb) A9]` (pyCycle: `Fg = Cfg Fg_ideal`;
//!   Walsh & Fletcher, *Gas Turbine Performance*, 2nd ed., 2004, ch. 5, nozzles).
//! * Chemistry: the sizing and the solution expand frozen products, or with shifting
//!   equilibrium ([`crate::gas::Isentrope`]) when the gas model's chemistry is
//!   equilibrium (pyCycle's CEA nozzle expands at equilibrium).

use crate::gas::{Chemistry, FlowStation, GasResult, Nozzle, NozzleSolution};

/// Operating state of the exhaust nozzle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExhaustSolution {
    /// Nozzle flow solution (regime, throat and exit states, thrust).
    pub flow: NozzleSolution,
    /// Mismatch of the incoming flow and the nozzle's capacity, (W_in - W_nozzle)/W_in.
    pub flow_residual: f64,
    /// Nozzle pressure ratio Pt_in / p_amb.
    pub pressure_ratio: f64,
}

/// Design: sizes throat and exit for full expansion of `inlet` to `ambient_pressure`
/// (Pa) with frozen products, with the nozzle so sized at that point as its solution.
pub fn design(
    inlet: &FlowStation,
    ambient_pressure: f64,
    gross_thrust_coefficient: f64,
) -> GasResult<(Nozzle, ExhaustSolution)> {
    design_with_chemistry(
        Chemistry::Frozen,
        inlet,
        ambient_pressure,
        gross_thrust_coefficient,
    )
}

/// [`design`] expanding with `chemistry`: the sizing's own throat and exit states are the
/// solution ([`Nozzle::fully_expanded`]), not solved again.
pub fn design_with_chemistry(
    chemistry: Chemistry,
    inlet: &FlowStation,
    ambient_pressure: f64,
    gross_thrust_coefficient: f64,
) -> GasResult<(Nozzle, ExhaustSolution)> {
    let (nozzle, flow) =
        Nozzle::fully_expanded(inlet, ambient_pressure, gross_thrust_coefficient, chemistry)?;
    Ok((nozzle, exhaust(inlet, ambient_pressure, flow)))
}

/// Off-design: the sized `nozzle` fed by `inlet` into `ambient_pressure` (Pa).
pub fn off_design(
    nozzle: &Nozzle,
    inlet: &FlowStation,
    ambient_pressure: f64,
) -> GasResult<ExhaustSolution> {
    Ok(exhaust(
        inlet,
        ambient_pressure,
        nozzle.solve(inlet, ambient_pressure)?,
    ))
}

/// The exhaust of `inlet` into `ambient_pressure` (Pa) through a nozzle solved as `flow`.
fn exhaust(inlet: &FlowStation, ambient_pressure: f64, flow: NozzleSolution) -> ExhaustSolution {
    ExhaustSolution {
        flow_residual: (inlet.mass_flow() - flow.mass_flow) / inlet.mass_flow(),
        pressure_ratio: inlet.total_pressure() / ambient_pressure,
        flow,
    }
}
