//! Bleed and cooling flows, as pyCycle defines them.
//!
//! * Compressor bleed ([`CompressorBleed`], pyCycle `Compressor` bleed ports, e.g.
//!   `hpc.cool1` with frac_W 0.050708, frac_P 0.5, frac_work 0.5):
//!   `W_b = frac_W W_in`, `Pt_b = Pt_in + frac_P (Pt_out - Pt_in)`,
//!   `ht_b = ht_in + frac_work (ht_out - ht_in)`; the compressor absorbs
//!   `W_in (ht_out - ht_in) - sum W_b (ht_out - ht_b)` (the bleed leaves before it has
//!   received the full work) and passes `W_in - sum W_b` on.
//! * Bleed-out port ([`BleedOut`], pyCycle `BleedOut`, e.g. `bld3.cool3` frac_W
//!   0.067214): `W_b = frac_W W_in` at the inlet total state.
//! * Cooling flow re-entering a turbine ([`CoolingInflow`], pyCycle `Turbine` bleed
//!   ports with frac_P): the flow enters at
//!   `Pt_b = Pt_out + frac_P (Pt_in - Pt_out)` (frac_P = 1 at the turbine inlet, where
//!   it does work across the whole turbine; 0 at the exit) and expands to the turbine
//!   exit pressure with the turbine's efficiency ([`super::turbine`]).

use super::sizing::{ExitArea, ExitSizing, SizedStation};
use crate::error::RangeError;
use crate::gas::{FlowStation, GasResult};

/// Checks a fraction in [0, 1].
fn check_fraction(quantity: &'static str, value: f64) -> GasResult<f64> {
    Ok(RangeError::check(quantity, value, 0.0, 1.0)?)
}

/// A compressor bleed port: fractions of inlet flow, of pressure rise and of work.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CompressorBleed {
    flow_fraction: f64,
    pressure_fraction: f64,
    work_fraction: f64,
}

impl CompressorBleed {
    /// Bleed of `flow_fraction` of the compressor inlet flow (frac_W), taken where the
    /// pressure rise is `pressure_fraction` (frac_P) and the work `work_fraction`
    /// (frac_work) of the whole compressor's; all in [0, 1].
    pub fn new(
        flow_fraction: f64,
        pressure_fraction: f64,
        work_fraction: f64,
    ) -> GasResult<CompressorBleed> {
        Ok(CompressorBleed {
            flow_fraction: check_fraction("bleed flow fraction frac_W", flow_fraction)?,
            pressure_fraction: check_fraction("bleed pressure fraction frac_P", pressure_fraction)?,
            work_fraction: check_fraction("bleed work fraction frac_work", work_fraction)?,
        })
    }

    /// Fraction of the compressor inlet flow, frac_W.
    pub fn flow_fraction(&self) -> f64 {
        self.flow_fraction
    }

    /// The bleed stream of a compressor from `inlet` to the full-flow exit state
    /// `exit` (before any bleed is removed).
    pub fn extract(&self, inlet: &FlowStation, exit: &FlowStation) -> GasResult<FlowStation> {
        let pt = inlet.total_pressure()
            + self.pressure_fraction * (exit.total_pressure() - inlet.total_pressure());
        let ht = inlet.total_enthalpy()
            + self.work_fraction * (exit.total_enthalpy() - inlet.total_enthalpy());
        FlowStation::from_total_enthalpy_in(
            inlet.chemistry(),
            *inlet.gas(),
            self.flow_fraction * inlet.mass_flow(),
            pt,
            ht,
        )
    }
}

/// A cooling stream and where it re-enters a turbine.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoolingInflow {
    /// The cooling stream (its total pressure must be at least the entry pressure for
    /// a physical system; pyCycle does not check it, neither does this element).
    pub stream: FlowStation,
    /// frac_P: 1 enters at the turbine inlet, 0 at the exit.
    pub pressure_fraction: f64,
}

impl CoolingInflow {
    /// Cooling stream `stream` entering at pressure fraction frac_P in [0, 1].
    pub fn new(stream: FlowStation, pressure_fraction: f64) -> GasResult<CoolingInflow> {
        Ok(CoolingInflow {
            stream,
            pressure_fraction: check_fraction(
                "cooling pressure fraction frac_P",
                pressure_fraction,
            )?,
        })
    }

    /// Total pressure at the entry point of a turbine from `inlet_pressure` to
    /// `exit_pressure` (Pa).
    pub fn entry_pressure(&self, inlet_pressure: f64, exit_pressure: f64) -> f64 {
        exit_pressure + self.pressure_fraction * (inlet_pressure - exit_pressure)
    }
}

/// A bleed-out element with `N` ports, each taking a fraction of the inlet flow.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BleedOut<const N: usize> {
    flow_fractions: [f64; N],
}

/// Main exit and bleed streams of a [`BleedOut`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BleedOutSolution<const N: usize> {
    /// Main stream leaving the element.
    pub exit: SizedStation,
    /// Bleed streams, at the inlet total state.
    pub bleeds: [FlowStation; N],
}

impl<const N: usize> BleedOut<N> {
    /// Bleed-out ports of the given fractions of the inlet flow (each and their sum in
    /// [0, 1]).
    pub fn new(flow_fractions: [f64; N]) -> GasResult<BleedOut<N>> {
        for fraction in flow_fractions {
            check_fraction("bleed flow fraction frac_W", fraction)?;
        }
        check_fraction("sum of bleed flow fractions", flow_fractions.iter().sum())?;
        Ok(BleedOut { flow_fractions })
    }

    /// Design: main exit area from the exit Mach number.
    pub fn design(&self, inlet: &FlowStation, exit_mach: f64) -> GasResult<BleedOutSolution<N>> {
        self.run(inlet, ExitSizing::DesignMach(exit_mach))
    }

    /// Off-design in the design exit area (m^2).
    pub fn off_design(
        &self,
        inlet: &FlowStation,
        exit_area: impl Into<ExitArea>,
    ) -> GasResult<BleedOutSolution<N>> {
        self.run(inlet, ExitSizing::area(exit_area))
    }

    fn run(&self, inlet: &FlowStation, sizing: ExitSizing) -> GasResult<BleedOutSolution<N>> {
        let mut bleeds = [*inlet; N];
        let mut remaining = inlet.mass_flow();
        for (bleed, fraction) in bleeds.iter_mut().zip(self.flow_fractions) {
            *bleed = inlet.with_mass_flow(fraction * inlet.mass_flow())?;
            remaining -= bleed.mass_flow();
        }
        Ok(BleedOutSolution {
            exit: sizing.apply(inlet.with_mass_flow(remaining.max(0.0))?)?,
            bleeds,
        })
    }
}
