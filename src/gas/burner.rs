//! Burner energy balance (main burner, afterburner, ramjet combustor).
//!
//! Steady adiabatic mixing and combustion, per unit time (e.g. Walsh & Fletcher,
//! *Gas Turbine Performance*, 2nd ed., 2004, section 3.21; Mattingly, *Elements of
//! Propulsion*, 2006, section 7.2):
//!
//! ```text
//! (W_air + W_f,total) h(f2, Tt2) = W_in h(f1, Tt1) + W_f (h_fuel + eta LHV)
//! ```
//!
//! with sensible enthalpies relative to 298.15 K ([`super::thermo`]), the fuel's
//! sensible enthalpy `h_fuel` (0 for fuel delivered at 298.15 K), the combustion
//! efficiency eta and the lower heating value LHV of [`super::Fuel`]. The products are
//! the frozen complete-combustion products at the exit fuel-air ratio f2 (the
//! efficiency scales the heat release only, as is usual in cycle models). Because
//! `(1 + f) h(f, T) = h_air(T) + f k(T)` is linear in f ([`super::GasModel`]), the
//! fuel-air ratio for a target exit temperature follows without iteration; the exit
//! temperature for a given fuel flow is one T(h) inversion. Total pressure is carried
//! through unchanged: apply the burner pressure loss with
//! [`FlowStation::with_total_pressure`].
//!
//! With [`Chemistry::Equilibrium`] the same balance is written on absolute enthalpies
//! (heats of formation included) with the products in chemical equilibrium at the exit
//! total temperature and pressure (NASA RP-1311 HP problem, from the shared Jet-A
//! [`EquilibriumTable`], docs/gas.md section 9):
//!
//! ```text
//! (1 + f2) h_eq(Tt2, Pt, f2) = (1 + f1) h_eq(Tt1, Pt, f1)
//!                              + (f2 - f1) (dHf_fuel + h_fuel - (1 - eta) LHV)
//! ```
//!
//! The stream entering is taken at equilibrium at its total state; dHf_fuel is Jet-A(g)'s
//! enthalpy of formation per kg, so the complete-combustion heat release is that of the
//! equilibrium data, 43.35 MJ/kg (the frozen fuel's LHV only prices the unburnt part
//! 1 - eta). The fuel-air ratio for a target exit temperature is found by regula falsi
//! (Illinois) on f2 between f1 and stoichiometric; the exit temperature for a given fuel
//! flow is the table's HP inverse. The exit station returned is the frozen gas of f2 at
//! that temperature; the turbofan's combustor puts it on equilibrium thermodynamics
//! ([`FlowStation::in_chemistry`]) for the elements downstream, and the ramjet takes its
//! equilibrium enthalpy as the end of the reacting gas's Rayleigh line
//! ([`super::equilibrium::reacting_rayleigh_heat_addition`]).

use super::equilibrium::{shared_table, EquilibriumFuel, EquilibriumTable};
use super::error::{GasError, GasResult};
use super::model::{Chemistry, GasModel};
use super::station::FlowStation;
use crate::error::RangeError;

/// A burner: combustion efficiency and the fuel's delivery enthalpy.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Burner {
    /// Combustion efficiency, fraction of the lower heating value released (0, 1].
    pub combustion_efficiency: f64,
    /// Sensible enthalpy of the fuel as delivered, J/kg, relative to 298.15 K.
    pub fuel_sensible_enthalpy: f64,
}

/// Fuel flow and exit state of a burner run to a target exit temperature.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BurnerSolution {
    /// Fuel flow added in this burner, kg/s.
    pub fuel_flow: f64,
    /// Exit total state (mass flow includes the fuel).
    pub exit: FlowStation,
}

impl Burner {
    /// Burner of efficiency `combustion_efficiency`, fuel delivered at 298.15 K.
    pub fn new(combustion_efficiency: f64) -> GasResult<Burner> {
        let burner = Burner {
            combustion_efficiency,
            fuel_sensible_enthalpy: 0.0,
        };
        burner.check()?;
        Ok(burner)
    }

    fn check(&self) -> GasResult<()> {
        RangeError::check(
            "combustion efficiency",
            self.combustion_efficiency,
            f64::MIN_POSITIVE,
            1.0,
        )?;
        RangeError::check(
            "fuel sensible enthalpy, J/kg",
            self.fuel_sensible_enthalpy,
            -1e6,
            1e7,
        )?;
        Ok(())
    }

    /// Energy released into the stream per kg of fuel, J/kg.
    fn fuel_energy(&self, model: &GasModel) -> f64 {
        self.fuel_sensible_enthalpy
            + self.combustion_efficiency * model.fuel().lower_heating_value()
    }

    /// Absolute enthalpy the fuel brings per kg in the equilibrium balance, J/kg.
    fn equilibrium_fuel_enthalpy(&self, model: &GasModel) -> f64 {
        EquilibriumFuel::JET_A.formation_enthalpy_per_kg() + self.fuel_sensible_enthalpy
            - (1.0 - self.combustion_efficiency) * model.fuel().lower_heating_value()
    }

    /// Exit fuel-air ratio whose equilibrium products reach `exit_total_temperature`
    /// (module notes); f1 when the inlet is already that hot, and an error naming the
    /// target when stoichiometric fuel does not reach it.
    fn equilibrium_exit_fuel_air_ratio(
        &self,
        model: &GasModel,
        inlet: &FlowStation,
        exit_total_temperature: f64,
    ) -> GasResult<f64> {
        let table = shared_table()?;
        let pressure = inlet.total_pressure();
        let inlet_far = inlet.fuel_air_ratio();
        let inlet_enthalpy = (1.0 + inlet_far) * equilibrium_enthalpy(table, inlet)?;
        let fuel_enthalpy = self.equilibrium_fuel_enthalpy(model);
        // Per kg of air: what the reactants bring less the products' enthalpy at the
        // target, rising with f (the heat release).
        let residual = |f: f64| -> GasResult<f64> {
            let products = table.state_tp(exit_total_temperature, pressure, f)?;
            Ok(inlet_enthalpy + (f - inlet_far) * fuel_enthalpy - (1.0 + f) * products.enthalpy)
        };
        let stoichiometric = model
            .stoichiometric_fuel_air_ratio()
            .min(EquilibriumFuel::JET_A.stoichiometric_fuel_air_ratio());
        let (mut low, mut high) = (inlet_far, stoichiometric);
        let (mut r_low, mut r_high) = (residual(low)?, residual(high)?);
        if r_low >= 0.0 {
            // Already at or above the target: the caller's range check reports the fuel
            // it would take out, estimated at the heating value.
            return Ok(inlet_far - r_low / model.fuel().lower_heating_value());
        }
        if r_high < 0.0 {
            return Err(GasError::OutOfRange(RangeError {
                quantity: "burner exit total temperature (equilibrium), K",
                value: exit_total_temperature,
                min: inlet.total_temperature(),
                max: table
                    .state_hp(
                        (inlet_enthalpy + (high - inlet_far) * fuel_enthalpy) / (1.0 + high),
                        pressure,
                        high,
                    )?
                    .temperature,
            }));
        }
        // Illinois regula falsi: (1 + f) h_eq is piecewise linear in f on the table.
        let mut side = 0;
        for _ in 0..100 {
            let f = (low * r_high - high * r_low) / (r_high - r_low);
            let r = residual(f)?;
            if r.abs() <= 1e-3 || high - low < 1e-14 {
                return Ok(f);
            }
            if r < 0.0 {
                (low, r_low) = (f, r);
                if side == -1 {
                    r_high *= 0.5;
                }
                side = -1;
            } else {
                (high, r_high) = (f, r);
                if side == 1 {
                    r_low *= 0.5;
                }
                side = 1;
            }
        }
        Err(GasError::NoConvergence {
            quantity: "equilibrium burner fuel-air ratio",
            residual: r_low.abs().max(r_high.abs()),
        })
    }

    /// Exit state when `fuel_flow` (kg/s, >= 0) is burnt in the stream `inlet`, whose gas
    /// must come from `model` (air or its products).
    pub fn exit_for_fuel_flow(
        &self,
        model: &GasModel,
        inlet: &FlowStation,
        fuel_flow: f64,
    ) -> GasResult<FlowStation> {
        self.check()?;
        RangeError::check_non_negative("fuel flow, kg/s", fuel_flow)?;
        let inlet_far = inlet.fuel_air_ratio();
        let air_flow = inlet.mass_flow() / (1.0 + inlet_far);
        if air_flow <= 0.0 {
            return if fuel_flow == 0.0 {
                Ok(*inlet)
            } else {
                Err(GasError::OutOfRange(RangeError {
                    quantity: "burner inlet air flow, kg/s",
                    value: air_flow,
                    min: f64::MIN_POSITIVE,
                    max: f64::MAX,
                }))
            };
        }
        let exit_far = inlet_far + fuel_flow / air_flow;
        let exit_gas = model.gas(exit_far)?;
        let exit_flow = inlet.mass_flow() + fuel_flow;
        if model.chemistry() == Chemistry::Equilibrium {
            let table = shared_table()?;
            let exit_enthalpy = (inlet.mass_flow() * equilibrium_enthalpy(table, inlet)?
                + fuel_flow * self.equilibrium_fuel_enthalpy(model))
                / exit_flow;
            let exit = table.state_hp(exit_enthalpy, inlet.total_pressure(), exit_far)?;
            return FlowStation::from_total_temperature(
                exit_gas,
                exit_flow,
                inlet.total_pressure(),
                exit.temperature,
            );
        }
        let exit_enthalpy = (inlet.mass_flow() * inlet.total_enthalpy()
            + fuel_flow * self.fuel_energy(model))
            / exit_flow;
        FlowStation::from_total_enthalpy(exit_gas, exit_flow, inlet.total_pressure(), exit_enthalpy)
    }

    /// Fuel flow that brings the stream `inlet` (gas from `model`) to the total
    /// temperature `exit_total_temperature` (K), and the exit state. An error if the
    /// target needs more than stoichiometric fuel or is below what no fuel gives.
    pub fn fuel_for_exit_temperature(
        &self,
        model: &GasModel,
        inlet: &FlowStation,
        exit_total_temperature: f64,
    ) -> GasResult<BurnerSolution> {
        self.check()?;
        let inlet_far = inlet.fuel_air_ratio();
        let air_flow = inlet.mass_flow() / (1.0 + inlet_far);
        RangeError::check(
            "burner inlet air flow, kg/s",
            air_flow,
            f64::MIN_POSITIVE,
            f64::MAX,
        )?;
        let exit_far = match model.chemistry() {
            Chemistry::Frozen => {
                let (h_air, k) = model.enthalpy_per_kg_air(exit_total_temperature)?;
                let energy = self.fuel_energy(model);
                // Per kg of air: h_air + f2 k = (1 + f1) h1 + (f2 - f1) energy.
                ((1.0 + inlet_far) * inlet.total_enthalpy() - inlet_far * energy - h_air)
                    / (k - energy)
            }
            Chemistry::Equilibrium => {
                self.equilibrium_exit_fuel_air_ratio(model, inlet, exit_total_temperature)?
            }
        };
        RangeError::check(
            "fuel-air ratio for the exit temperature",
            exit_far,
            inlet_far,
            model.stoichiometric_fuel_air_ratio(),
        )?;
        let fuel_flow = (exit_far - inlet_far) * air_flow;
        let exit = FlowStation::from_total_temperature(
            model.gas(exit_far)?,
            inlet.mass_flow() + fuel_flow,
            inlet.total_pressure(),
            exit_total_temperature,
        )?;
        Ok(BurnerSolution { fuel_flow, exit })
    }
}

/// Absolute enthalpy of the stream `station` at equilibrium at its total state, J/kg.
fn equilibrium_enthalpy(table: &EquilibriumTable, station: &FlowStation) -> GasResult<f64> {
    Ok(table
        .state_tp(
            station.total_temperature(),
            station.total_pressure(),
            station.fuel_air_ratio(),
        )?
        .enthalpy)
}
