//! Equilibrium total states on the frozen model's sensible-enthalpy scale: the
//! thermodynamics of a [`FlowStation`](crate::gas::FlowStation) whose chemistry is
//! equilibrium (every station downstream of an equilibrium burner, as in pyCycle, whose
//! CEA thermodynamics puts every station at equilibrium).
//!
//! The frozen model's sensible enthalpy of the products of f is their enthalpy above
//! that of the same complete-combustion products at 298.15 K ([`crate::gas::thermo`]).
//! The same reference taken from the equilibrium table's absolute enthalpy,
//!
//! ```text
//! h_s,eq(T, p, f) = h_eq(T, p, f) - h_eq(298.15 K, 1 bar, f)
//! ```
//!
//! measures the equilibrium mixture from the same state (at 298.15 K the lean equilibrium
//! products are the complete-combustion products), so the two scales differ only by the
//! chemical energy of the NO and the dissociated species the equilibrium gas forms when
//! hot (air: +0.35 kJ/kg at 1100 K, +5.2 kJ/kg at 1500 K; products of f 0.05: +20 kJ/kg
//! at 2000 K, 10 bar) and, below 1000 K, by the species fits (the frozen model's
//! 7-coefficient against the 9-coefficient NASA Glenn records) and the table's
//! interpolation, within 115 J/kg (tests/gas_equilibrium_stations.rs). Streams of either
//! chemistry therefore enter one energy balance (cooling air into a turbine, bypass air
//! into the mixer) without an offset.
//!
//! Entropy is the table's absolute entropy s_eq(T, p, f) (NASA RP-1311 eq. 2.17, ideal
//! mixture), which includes the pressure term; an isentropic change of total pressure is
//! the table's SP inverse at the new pressure (shifting equilibrium, RP-1311 ch. 6).

use super::table::{shared_table, EquilibriumTable};
use super::STANDARD_PRESSURE;
use crate::gas::error::GasResult;
use crate::gas::REFERENCE_TEMPERATURE;

/// Absolute enthalpy of the complete-combustion products of `fuel_air_ratio` at the
/// reference state (298.15 K, 1 bar), J/kg: the zero of the sensible scale.
fn reference_enthalpy(table: &EquilibriumTable, fuel_air_ratio: f64) -> GasResult<f64> {
    Ok(table
        .state_tp(REFERENCE_TEMPERATURE, STANDARD_PRESSURE, fuel_air_ratio)?
        .enthalpy)
}

/// Equilibrium sensible enthalpy h_s,eq at temperature `temperature` (K), pressure
/// `pressure` (Pa) and `fuel_air_ratio`, J/kg.
pub(crate) fn sensible_enthalpy(
    temperature: f64,
    pressure: f64,
    fuel_air_ratio: f64,
) -> GasResult<f64> {
    let table = shared_table()?;
    let state = table.state_tp(temperature, pressure, fuel_air_ratio)?;
    Ok(state.enthalpy - reference_enthalpy(table, fuel_air_ratio)?)
}

/// Temperature (K) of the equilibrium mixture of sensible enthalpy `enthalpy` (J/kg)
/// at `pressure` (Pa) and `fuel_air_ratio`.
pub(crate) fn temperature_from_sensible_enthalpy(
    enthalpy: f64,
    pressure: f64,
    fuel_air_ratio: f64,
) -> GasResult<f64> {
    let table = shared_table()?;
    let absolute = enthalpy + reference_enthalpy(table, fuel_air_ratio)?;
    Ok(table
        .state_hp(absolute, pressure, fuel_air_ratio)?
        .temperature)
}

/// Equilibrium entropy at `temperature` (K), `pressure` (Pa) and `fuel_air_ratio`,
/// J/(kg K).
pub(crate) fn entropy(temperature: f64, pressure: f64, fuel_air_ratio: f64) -> GasResult<f64> {
    Ok(shared_table()?
        .state_tp(temperature, pressure, fuel_air_ratio)?
        .entropy)
}

/// Sensible enthalpy (J/kg) after the isentropic change, with shifting equilibrium, of
/// the mixture at `temperature` (K) and `pressure` (Pa) to `to_pressure` (Pa).
pub(crate) fn isentropic_sensible_enthalpy(
    temperature: f64,
    pressure: f64,
    fuel_air_ratio: f64,
    to_pressure: f64,
) -> GasResult<f64> {
    let table = shared_table()?;
    let start = table.state_tp(temperature, pressure, fuel_air_ratio)?;
    let end = table.state_sp(start.entropy, to_pressure, fuel_air_ratio)?;
    Ok(end.enthalpy - reference_enthalpy(table, fuel_air_ratio)?)
}
