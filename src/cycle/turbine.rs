//! Turbine (HPT, LPT) thermodynamics at a given total-pressure ratio and isentropic
//! efficiency, with cooling flows re-entering.
//!
//! As pyCycle's `Turbine` element defines it (Hendricks & Gray, Aerospace 6(8) 87,
//! 2019; equations in pyCycle's `turbine.py`), with the entropy function s0(T) of the
//! thermally perfect gas (Walsh & Fletcher, *Gas Turbine Performance*, 2nd ed., 2004,
//! ch. 3 and 5, turbines):
//!
//! ```text
//! Pt_out = Pt_in / PR
//! main flow:  s0(T_id) = s0(Tt_in) + R ln(1/PR),               dh = ht_in - h(T_id)
//! cooling b:  Pt_b = Pt_out + frac_P (Pt_in - Pt_out),
//!             s0(T_id,b) = s0(Tt_b) + R_b ln(Pt_out/Pt_b),     dh_b = ht_b - h_b(T_id,b)
//! power   = eta (W_in dh + sum W_b dh_b)                         (produced, W)
//! W_out ht_out = W_in ht_in + sum W_b ht_b - power
//! ```
//!
//! The exit gas is the merge of the main and cooling flows ([`super::merge`]). The
//! polytropic efficiency reported is that of the main flow's expansion,
//! `eta_poly = 1 - (s(main out) - s(in)) / (R ln PR)` (with frozen products
//! `(s0(Tt_in) - s0(T_main,out)) / (R ln PR)`), because the entropies of gases of
//! different composition do not share a reference.
//!
//! Chemistry: each stream expands in its station's chemistry ([`FlowStation`]): frozen
//! by s0 as above; equilibrium (the gas from an equilibrium burner, pyCycle's CEA
//! turbine) with shifting equilibrium, `s_eq(T_id, Pt_out, f) = s_eq(Tt_in, Pt_in, f)`
//! and `dh = h_eq(Tt_in, Pt_in) - h_eq(T_id, Pt_out)` from the equilibrium table, so the
//! products recombine as they cool and return their dissociation energy to the shaft.
//! The exit station carries the gas model's chemistry. Flow parameter
//! `Wp = W_in sqrt(Tt_in)/Pt_in` (pyCycle's `Wp`, here in SI units). PR and efficiency
//! are inputs (from the maps off-design). Design sizes the exit area from the exit Mach
//! number; off-design takes that area.

use super::bleed::CoolingInflow;
use super::merge::merged_gas;
use super::sizing::{ExitArea, ExitSizing, SizedStation};
use crate::error::RangeError;
use crate::gas::{FlowStation, GasModel, GasResult};

/// Largest accepted turbine pressure ratio.
pub const MAX_PRESSURE_RATIO: f64 = 100.0;

/// Operating state of a turbine.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TurbineSolution {
    /// Exit station (main plus cooling flow) with its area.
    pub exit: SizedStation,
    /// Shaft power produced, W (positive).
    pub power: f64,
    /// Polytropic efficiency of the main flow's expansion.
    pub polytropic_efficiency: f64,
    /// Flow parameter W sqrt(Tt)/Pt at the inlet, kg K^0.5/(s Pa).
    pub flow_parameter: f64,
}

/// Ideal enthalpy drop of `stream` expanding isentropically from its total state at
/// total pressure `from_pressure` to `to_pressure` (Pa), J/kg, in the stream's chemistry.
fn ideal_enthalpy_drop(
    stream: &FlowStation,
    from_pressure: f64,
    to_pressure: f64,
) -> GasResult<f64> {
    let entry = if from_pressure == stream.total_pressure() {
        *stream
    } else {
        stream.with_total_pressure(from_pressure)?
    };
    Ok(entry.total_enthalpy() - entry.isentropic_total_enthalpy(to_pressure)?)
}

/// Design: exit area from the exit Mach number. `model` supplies the exit gas.
pub fn design(
    model: &GasModel,
    inlet: &FlowStation,
    cooling: &[CoolingInflow],
    pressure_ratio: f64,
    isentropic_efficiency: f64,
    exit_mach: f64,
) -> GasResult<TurbineSolution> {
    run(
        model,
        inlet,
        cooling,
        pressure_ratio,
        isentropic_efficiency,
        ExitSizing::DesignMach(exit_mach),
    )
}

/// Off-design at the map's PR and efficiency, in the design exit area (m^2).
pub fn off_design(
    model: &GasModel,
    inlet: &FlowStation,
    cooling: &[CoolingInflow],
    pressure_ratio: f64,
    isentropic_efficiency: f64,
    exit_area: impl Into<ExitArea>,
) -> GasResult<TurbineSolution> {
    run(
        model,
        inlet,
        cooling,
        pressure_ratio,
        isentropic_efficiency,
        ExitSizing::area(exit_area),
    )
}

fn run(
    model: &GasModel,
    inlet: &FlowStation,
    cooling: &[CoolingInflow],
    pressure_ratio: f64,
    isentropic_efficiency: f64,
    sizing: ExitSizing,
) -> GasResult<TurbineSolution> {
    RangeError::check(
        "turbine pressure ratio",
        pressure_ratio,
        1.0,
        MAX_PRESSURE_RATIO,
    )?;
    RangeError::check(
        "turbine isentropic efficiency",
        isentropic_efficiency,
        0.05,
        1.0,
    )?;
    let pt_in = inlet.total_pressure();
    let pt_out = pt_in / pressure_ratio;
    let main_drop = isentropic_efficiency * ideal_enthalpy_drop(inlet, pt_in, pt_out)?;
    let mut power = inlet.mass_flow() * main_drop;
    let mut exit_flow = inlet.mass_flow();
    let mut enthalpy_flow = inlet.mass_flow() * inlet.total_enthalpy();
    for inflow in cooling {
        let stream = &inflow.stream;
        let entry = inflow.entry_pressure(pt_in, pt_out);
        let drop = isentropic_efficiency * ideal_enthalpy_drop(stream, entry, pt_out)?;
        power += stream.mass_flow() * drop;
        exit_flow += stream.mass_flow();
        enthalpy_flow += stream.mass_flow() * stream.total_enthalpy();
    }
    let gas = merged_gas(
        model,
        std::iter::once(inlet).chain(cooling.iter().map(|c| &c.stream)),
    )?;
    let exit = FlowStation::from_total_enthalpy_in(
        model.chemistry(),
        gas,
        exit_flow,
        pt_out,
        (enthalpy_flow - power) / exit_flow,
    )?;
    let main_exit = FlowStation::from_total_enthalpy_in(
        inlet.chemistry(),
        *inlet.gas(),
        inlet.mass_flow(),
        pt_out,
        inlet.total_enthalpy() - main_drop,
    )?;
    let ln_pr = pressure_ratio.ln();
    let polytropic_efficiency = if ln_pr > 0.0 {
        let entropy_rise = main_exit.total_entropy()? - inlet.total_entropy()?;
        1.0 - entropy_rise / (inlet.gas().gas_constant() * ln_pr)
    } else {
        isentropic_efficiency
    };
    Ok(TurbineSolution {
        exit: sizing.apply(exit)?,
        power,
        polytropic_efficiency,
        flow_parameter: inlet.mass_flow() * inlet.total_temperature().sqrt() / pt_in,
    })
}
