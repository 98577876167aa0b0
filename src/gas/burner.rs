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

use super::error::{GasError, GasResult};
use super::model::GasModel;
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
        let (h_air, k) = model.enthalpy_per_kg_air(exit_total_temperature)?;
        let energy = self.fuel_energy(model);
        // Per kg of air: h_air + f2 k = (1 + f1) h1 + (f2 - f1) energy.
        let exit_far = ((1.0 + inlet_far) * inlet.total_enthalpy() - inlet_far * energy - h_air)
            / (k - energy);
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
