//! Adiabatic merging of streams: mass, fuel and energy conservation.
//!
//! For streams i of mass flow W_i, fuel-air ratio f_i and total enthalpy h_i merged
//! without heat or work exchange (steady-flow energy equation, e.g. Walsh & Fletcher,
//! *Gas Turbine Performance*, 2nd ed., 2004, ch. 5; pyCycle's mixing of bleed
//! flows):
//!
//! ```text
//! W = sum W_i,   W h = sum W_i h_i,
//! f = sum W_i f_i/(1 + f_i) / sum W_i/(1 + f_i)     (fuel over air)
//! ```
//!
//! The frozen products of the lean-combustion model are a blend of air and
//! stoichiometric products, so the merged gas is exactly the model's gas at f. The
//! merged station carries the model's chemistry; frozen and equilibrium enthalpies share
//! one sensible scale ([`crate::gas::FlowStation`]), so streams of either merge.

use crate::gas::{FlowStation, Gas, GasModel, GasResult};

/// Air and fuel mass flows carried by a stream, kg/s.
fn air_and_fuel(station: &FlowStation) -> (f64, f64) {
    let air = station.mass_flow() / (1.0 + station.fuel_air_ratio());
    (air, station.mass_flow() - air)
}

/// Fuel-air ratio of the merged `streams` (0 if they carry no flow).
pub fn merged_fuel_air_ratio<'a>(streams: impl IntoIterator<Item = &'a FlowStation>) -> f64 {
    let (air, fuel) = streams
        .into_iter()
        .map(air_and_fuel)
        .fold((0.0, 0.0), |(a, f), (da, df)| (a + da, f + df));
    if air > 0.0 {
        fuel / air
    } else {
        0.0
    }
}

/// Gas of the merged `streams`, from `model`.
pub fn merged_gas<'a>(
    model: &GasModel,
    streams: impl IntoIterator<Item = &'a FlowStation>,
) -> GasResult<Gas> {
    model.gas(merged_fuel_air_ratio(streams))
}

/// The adiabatic merge of `streams` at the total pressure `total_pressure` (Pa).
/// With no flow at all the first stream's state is returned with zero flow.
pub fn merge(
    model: &GasModel,
    streams: &[FlowStation],
    total_pressure: f64,
) -> GasResult<FlowStation> {
    let mass_flow: f64 = streams.iter().map(FlowStation::mass_flow).sum();
    let gas = merged_gas(model, streams)?;
    let chemistry = model.chemistry();
    if mass_flow <= 0.0 {
        let enthalpy = streams.first().map_or(0.0, FlowStation::total_enthalpy);
        return FlowStation::from_total_enthalpy_in(chemistry, gas, 0.0, total_pressure, enthalpy);
    }
    let enthalpy_flow: f64 = streams
        .iter()
        .map(|s| s.mass_flow() * s.total_enthalpy())
        .sum();
    FlowStation::from_total_enthalpy_in(
        chemistry,
        gas,
        mass_flow,
        total_pressure,
        enthalpy_flow / mass_flow,
    )
}
