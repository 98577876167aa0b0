//! Main burner (station 3 to 4): heat addition by the energy balance of
//! [`crate::gas::Burner`] with combustion efficiency and the fuel's lower heating
//! value, and a total-pressure loss.
//!
//! ```text
//! W_in h_in + W_f (h_fuel + eta_b LHV) = (W_in + W_f) h(f_out, Tt_out)
//! Pt_out = (1 - dP/P) Pt_in
//! ```
//!
//! (Walsh & Fletcher, *Gas Turbine Performance*, 2nd ed., 2004, ch. 3 and 5,
//! combustors; Mattingly, *Elements of Propulsion*, 2006, burner energy balance of the
//! real-engine cycle analysis; pyCycle `Combustor`). The
//! fuel is scheduled either by the exit total temperature (Tt4 -> fuel flow) or by the
//! fuel-to-inlet-flow ratio `FAR = W_f / W_in` as pyCycle defines it (FAR -> Tt4).
//! The gas model carries frozen complete-combustion products, where pyCycle uses CEA
//! chemical equilibrium; and pyCycle's fuel enters with zero absolute enthalpy on the
//! JANAF scale (its `MixFuel` sets the fuel enthalpy to 0), which adds minus the fuel's
//! heat of formation to the heat release. [`Combustor::with_fuel_sensible_enthalpy`]
//! reproduces that convention; the tests quantify both differences. With
//! [`crate::gas::Chemistry::Equilibrium`] the burner balances absolute enthalpies of
//! equilibrium products ([`crate::gas::burner`]) at the exit pressure, and the exit
//! station carries equilibrium thermodynamics for the elements downstream. Design sizes
//! the exit area from the exit Mach number; off-design takes that area.

use super::duct::{apply_pressure_loss, check_pressure_loss};
use super::sizing::{ExitArea, ExitSizing, SizedStation};
use crate::error::RangeError;
use crate::gas::{Burner, FlowStation, GasModel, GasResult};

/// How the fuel flow is set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FuelSchedule {
    /// Exit total temperature, K.
    ExitTemperature(f64),
    /// Fuel flow over the burner inlet flow, W_f / W_in (pyCycle's FAR input).
    FuelToInletFlowRatio(f64),
}

/// A burner: combustion efficiency and relative total-pressure loss.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Combustor {
    burner: Burner,
    pressure_loss: f64,
}

/// Operating state of a burner.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CombustorSolution {
    /// Exit station with its area.
    pub exit: SizedStation,
    /// Fuel flow burnt here, kg/s.
    pub fuel_flow: f64,
    /// Fuel flow over inlet flow, W_f / W_in.
    pub fuel_to_inlet_flow_ratio: f64,
}

impl Combustor {
    /// Burner of combustion efficiency in (0, 1] and relative total-pressure loss dP/P
    /// in [0, 0.99], fuel delivered at 298.15 K.
    pub fn new(combustion_efficiency: f64, pressure_loss: f64) -> GasResult<Combustor> {
        Ok(Combustor {
            burner: Burner::new(combustion_efficiency)?,
            pressure_loss: check_pressure_loss(pressure_loss)?,
        })
    }

    /// The same burner with fuel delivered at sensible enthalpy `fuel_sensible_enthalpy`
    /// (J/kg relative to 298.15 K, in [-1e6, 1e7]). pyCycle's `Combustor` gives the
    /// fuel zero enthalpy on the JANAF absolute scale, i.e. a sensible enthalpy equal to
    /// minus the fuel's heat of formation (+1.492 MJ/kg for CEA's Jet-A(g)).
    pub fn with_fuel_sensible_enthalpy(self, fuel_sensible_enthalpy: f64) -> GasResult<Combustor> {
        let burner = Burner {
            fuel_sensible_enthalpy,
            ..self.burner
        };
        RangeError::check(
            "fuel sensible enthalpy, J/kg",
            fuel_sensible_enthalpy,
            -1e6,
            1e7,
        )?;
        Ok(Combustor { burner, ..self })
    }

    /// Relative total-pressure loss dP/P.
    pub fn pressure_loss(&self) -> f64 {
        self.pressure_loss
    }

    /// Design: exit area from the exit Mach number.
    pub fn design(
        &self,
        model: &GasModel,
        inlet: &FlowStation,
        schedule: FuelSchedule,
        exit_mach: f64,
    ) -> GasResult<CombustorSolution> {
        self.run(model, inlet, schedule, ExitSizing::DesignMach(exit_mach))
    }

    /// Off-design in the design exit area (m^2).
    pub fn off_design(
        &self,
        model: &GasModel,
        inlet: &FlowStation,
        schedule: FuelSchedule,
        exit_area: impl Into<ExitArea>,
    ) -> GasResult<CombustorSolution> {
        self.run(model, inlet, schedule, ExitSizing::area(exit_area))
    }

    fn run(
        &self,
        model: &GasModel,
        inlet: &FlowStation,
        schedule: FuelSchedule,
        sizing: ExitSizing,
    ) -> GasResult<CombustorSolution> {
        // Burnt at the exit pressure, as pyCycle's combustor (the same for frozen
        // products, whose enthalpy does not depend on pressure).
        let entry = apply_pressure_loss(inlet, self.pressure_loss)?;
        let (fuel_flow, burnt) = match schedule {
            FuelSchedule::ExitTemperature(temperature) => {
                let solution = self
                    .burner
                    .fuel_for_exit_temperature(model, &entry, temperature)?;
                (solution.fuel_flow, solution.exit)
            }
            FuelSchedule::FuelToInletFlowRatio(ratio) => {
                RangeError::check_non_negative("fuel to inlet flow ratio", ratio)?;
                let fuel_flow = ratio * inlet.mass_flow();
                (
                    fuel_flow,
                    self.burner.exit_for_fuel_flow(model, &entry, fuel_flow)?,
                )
            }
        };
        // The burner gives the exit temperature; downstream elements carry the model's
        // chemistry (equilibrium: the products' dissociation energy in the enthalpy).
        let exit = burnt.in_chemistry(model.chemistry())?;
        Ok(CombustorSolution {
            exit: sizing.apply(exit)?,
            fuel_flow,
            fuel_to_inlet_flow_ratio: if inlet.mass_flow() > 0.0 {
                fuel_flow / inlet.mass_flow()
            } else {
                0.0
            },
        })
    }
}
