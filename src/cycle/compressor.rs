//! Compressor (fan, LPC, HPC) thermodynamics at a given total-pressure ratio and
//! isentropic efficiency, with interstage bleeds.
//!
//! Thermally perfect gas through the entropy function s0(T) (no constant-gamma
//! shortcut; Walsh & Fletcher, *Gas Turbine Performance*, 2nd ed., 2004, ch. 3 and 5,
//! compressors; pyCycle `Compressor`):
//!
//! ```text
//! Pt_out = PR Pt_in
//! s0(T_ideal) = s0(Tt_in) + R ln PR,       h_ideal = h(T_ideal)
//! ht_out = ht_in + (h_ideal - ht_in) / eta_is
//! power  = W_in (ht_out - ht_in) - sum W_b (ht_out - ht_b)      (absorbed, W)
//! eta_poly = R ln PR / (s0(Tt_out) - s0(Tt_in))
//! Wc = W sqrt(Tt/288.15 K) / (Pt/101325 Pa)                       (corrected flow)
//! ```
//!
//! with the bleeds of [`super::bleed::CompressorBleed`]. PR and efficiency are inputs:
//! in off-design they come from the component maps (another module), scaled at design.
//! Design sizes the exit area from the exit Mach number; off-design takes that area.

use super::bleed::CompressorBleed;
use super::sizing::{ExitArea, ExitSizing, SizedStation};
use crate::error::RangeError;
use crate::gas::{FlowStation, GasResult};

/// Sea-level standard temperature for corrected flow and speed, K.
pub const STANDARD_TEMPERATURE: f64 = 288.15;
/// Sea-level standard pressure for corrected flow, Pa.
pub const STANDARD_PRESSURE: f64 = 101_325.0;
/// Largest accepted compressor pressure ratio.
pub const MAX_PRESSURE_RATIO: f64 = 100.0;

/// Corrected mass flow W sqrt(theta)/delta of a station, kg/s.
pub fn corrected_flow(station: &FlowStation) -> f64 {
    station.mass_flow() * (station.total_temperature() / STANDARD_TEMPERATURE).sqrt()
        / (station.total_pressure() / STANDARD_PRESSURE)
}

/// Corrected shaft speed N / sqrt(theta) at a station, in the unit of `speed`.
pub fn corrected_speed(station: &FlowStation, speed: f64) -> f64 {
    speed / (station.total_temperature() / STANDARD_TEMPERATURE).sqrt()
}

/// A compressor with `N` interstage bleed ports.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Compressor<const N: usize> {
    bleeds: [CompressorBleed; N],
}

/// Operating state of a compressor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CompressorSolution<const N: usize> {
    /// Exit station (flow after the bleeds) with its area.
    pub exit: SizedStation,
    /// Bleed streams.
    pub bleeds: [FlowStation; N],
    /// Shaft power absorbed, W (positive).
    pub power: f64,
    /// Polytropic efficiency.
    pub polytropic_efficiency: f64,
    /// Corrected inlet flow, kg/s.
    pub corrected_flow: f64,
}

impl<const N: usize> Compressor<N> {
    /// Compressor with the given bleed ports (their flow fractions sum to at most 1).
    pub fn new(bleeds: [CompressorBleed; N]) -> GasResult<Compressor<N>> {
        RangeError::check(
            "sum of compressor bleed flow fractions",
            bleeds.iter().map(CompressorBleed::flow_fraction).sum(),
            0.0,
            1.0,
        )?;
        Ok(Compressor { bleeds })
    }

    /// Design: exit area from the exit Mach number.
    pub fn design(
        &self,
        inlet: &FlowStation,
        pressure_ratio: f64,
        isentropic_efficiency: f64,
        exit_mach: f64,
    ) -> GasResult<CompressorSolution<N>> {
        self.run(
            inlet,
            pressure_ratio,
            isentropic_efficiency,
            ExitSizing::DesignMach(exit_mach),
        )
    }

    /// Off-design at the map's PR and efficiency, in the design exit area (m^2).
    pub fn off_design(
        &self,
        inlet: &FlowStation,
        pressure_ratio: f64,
        isentropic_efficiency: f64,
        exit_area: impl Into<ExitArea>,
    ) -> GasResult<CompressorSolution<N>> {
        self.run(
            inlet,
            pressure_ratio,
            isentropic_efficiency,
            ExitSizing::area(exit_area),
        )
    }

    fn run(
        &self,
        inlet: &FlowStation,
        pressure_ratio: f64,
        isentropic_efficiency: f64,
        sizing: ExitSizing,
    ) -> GasResult<CompressorSolution<N>> {
        RangeError::check(
            "compressor pressure ratio",
            pressure_ratio,
            1.0,
            MAX_PRESSURE_RATIO,
        )?;
        RangeError::check(
            "compressor isentropic efficiency",
            isentropic_efficiency,
            0.05,
            1.0,
        )?;
        let gas = inlet.gas();
        let ln_pr = pressure_ratio.ln();
        let exit_pressure = pressure_ratio * inlet.total_pressure();
        let ideal_enthalpy = inlet.isentropic_total_enthalpy(exit_pressure)?;
        let exit_enthalpy = inlet.total_enthalpy()
            + (ideal_enthalpy - inlet.total_enthalpy()) / isentropic_efficiency;
        let full_exit = FlowStation::from_total_enthalpy_in(
            inlet.chemistry(),
            *gas,
            inlet.mass_flow(),
            exit_pressure,
            exit_enthalpy,
        )?;
        let mut bleeds = [full_exit; N];
        let mut exit_flow = inlet.mass_flow();
        let mut power = inlet.mass_flow() * (exit_enthalpy - inlet.total_enthalpy());
        for (stream, port) in bleeds.iter_mut().zip(&self.bleeds) {
            *stream = port.extract(inlet, &full_exit)?;
            exit_flow -= stream.mass_flow();
            power -= stream.mass_flow() * (exit_enthalpy - stream.total_enthalpy());
        }
        // s0 rise (frozen), or its equivalent: the entropy rise plus R ln PR.
        let entropy_function_rise =
            full_exit.total_entropy()? - inlet.total_entropy()? + gas.gas_constant() * ln_pr;
        let polytropic_efficiency = if ln_pr > 0.0 {
            gas.gas_constant() * ln_pr / entropy_function_rise
        } else {
            isentropic_efficiency
        };
        Ok(CompressorSolution {
            exit: sizing.apply(full_exit.with_mass_flow(exit_flow.max(0.0))?)?,
            bleeds,
            power,
            polytropic_efficiency,
            corrected_flow: corrected_flow(inlet),
        })
    }
}
