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
use crate::gas::error::{GasError, GasResult};
use crate::gas::solve::illinois;
use crate::gas::species::UNIVERSAL_GAS_CONSTANT;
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

/// Most steps of the bracket search of [`stagnation_pressure`].
const MAX_STAGNATION_STEPS: usize = 60;
/// Width in ln pt that ends [`stagnation_pressure`].
const STAGNATION_TOLERANCE: f64 = 1e-12;

/// Total pressure (Pa) of the equilibrium mixture at static temperature `temperature`
/// (K) and pressure `pressure` (Pa) brought to rest isentropically, with shifting
/// equilibrium, to the sensible total enthalpy `total_enthalpy` (J/kg): the root in ln pt
/// of `h_eq(s, pt) = h_t` at the static state's entropy s, bracketed from the Newton
/// estimate `ln pt = ln p + (h_t - h)/(p/rho)` (Gibbs: `(dh/d ln p)_s = p/rho`), then
/// Illinois (the interpolant's slope in ln p jumps at the table's pressure nodes).
pub(crate) fn stagnation_pressure(
    temperature: f64,
    pressure: f64,
    fuel_air_ratio: f64,
    total_enthalpy: f64,
) -> GasResult<f64> {
    let table = shared_table()?;
    let target = total_enthalpy + reference_enthalpy(table, fuel_air_ratio)?;
    let start = table.state_tp(temperature, pressure, fuel_air_ratio)?;
    let deficit = |log_p: f64| -> GasResult<f64> {
        Ok(table
            .state_sp(start.entropy, log_p.exp(), fuel_air_ratio)?
            .enthalpy
            - target)
    };
    let (low, f_low) = (pressure.ln(), start.enthalpy - target);
    if f_low >= 0.0 {
        return Ok(pressure);
    }
    let newton_step =
        -f_low * start.molar_mass * 1e-3 / (UNIVERSAL_GAS_CONSTANT * start.temperature);
    let (mut a, mut f_a) = (low, f_low);
    for k in 1..=MAX_STAGNATION_STEPS {
        let b = low + newton_step * (1.0 + 0.25 * (k - 1) as f64);
        let f_b = deficit(b)?;
        if f_b >= 0.0 {
            return Ok(illinois(
                "equilibrium stagnation pressure",
                deficit,
                a,
                f_a,
                b,
                f_b,
                STAGNATION_TOLERANCE,
            )?
            .exp());
        }
        (a, f_a) = (b, f_b);
    }
    Err(GasError::NoConvergence {
        quantity: "equilibrium stagnation pressure (bracket)",
        residual: f_a,
    })
}
