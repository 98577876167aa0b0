//! Isentropic expansion with shifting equilibrium: the nozzle flow of NASA CEA's rocket
//! problem (Gordon & McBride, NASA RP-1311, 1994, ch. 6) applied to a stream's total
//! state.
//!
//! The stream is at equilibrium at its total state (Tt, pt, f); its absolute total
//! enthalpy `h_t = h_eq(Tt, pt, f)` and entropy `s_t = s_eq(Tt, pt, f)` are kept. At a
//! static pressure p the gas has re-equilibrated at the same entropy (the SP problem,
//! from the shared [`EquilibriumTable`]): `T = T_eq(s_t, p, f)`, and
//!
//! ```text
//! V = sqrt(2 (h_t - h_eq(T, p, f)))        energy
//! rho = p Mw / (R_u T)                     ideal gas of the equilibrium molar mass
//! a = sqrt(gamma_s p / rho)                equilibrium sound speed (RP-1311 eq. 2.74)
//! ```
//!
//! The throat is where V = a (RP-1311 section 6.3: the equilibrium sonic point, where the
//! mass flux rho V is largest); the state at an area is the pressure where rho V equals
//! the flow over the area, on the subsonic or supersonic side of the throat. The roots are
//! found by regula falsi (Illinois) in ln p. The recombination of dissociated products as
//! the gas cools returns their chemical energy to the jet, which frozen products lose.
//!
//! Range: the table's (200-4000 K, 1 kPa-10 MPa, f up to stoichiometric); outside it an
//! error names the quantity. The static enthalpy of a returned [`StaticState`] is on the
//! frozen gas's sensible scale (`h_t,sensible - V^2/2`) so that energy balances written
//! on the station's sensible enthalpy stay consistent.

use super::table::shared_table;
use super::EquilibriumTable;
use crate::error::RangeError;
use crate::gas::error::{GasError, GasResult};
use crate::gas::solve::illinois;
use crate::gas::species::UNIVERSAL_GAS_CONSTANT;
use crate::gas::station::{FlowBranch, FlowStation, StaticState};

/// Tolerance of the pressure roots, in ln p.
const LOG_PRESSURE_TOLERANCE: f64 = 1e-11;
/// Step in ln p of the search for the supersonic bracket (a pressure ratio of 4).
const SUPERSONIC_SEARCH_STEP: f64 = std::f64::consts::LN_2 * 2.0;
/// Pressure ratio p/pt below which the sonic point is sought no further (the frozen
/// critical ratio is 0.53 at gamma 1.4 and 0.61 at gamma 1.1; shifting equilibrium
/// lowers gamma_s, never below 1).
const LOWEST_SONIC_PRESSURE_RATIO: f64 = 0.3;

/// The isentrope of one stream with shifting equilibrium.
#[derive(Debug, Clone, Copy)]
pub struct ShiftingIsentrope {
    table: &'static EquilibriumTable,
    fuel_air_ratio: f64,
    total_pressure: f64,
    /// Absolute total enthalpy at equilibrium, J/kg.
    total_enthalpy: f64,
    /// Entropy at equilibrium at the total state, J/(kg K).
    entropy: f64,
    /// The station's sensible total enthalpy (frozen scale), J/kg.
    sensible_total_enthalpy: f64,
}

impl ShiftingIsentrope {
    /// The isentrope of `station` (total state and fuel-air ratio), with the shared Jet-A
    /// table.
    pub fn new(station: &FlowStation) -> GasResult<ShiftingIsentrope> {
        let table = shared_table()?;
        let total = table.state_tp(
            station.total_temperature(),
            station.total_pressure(),
            station.fuel_air_ratio(),
        )?;
        Ok(ShiftingIsentrope {
            table,
            fuel_air_ratio: station.fuel_air_ratio(),
            total_pressure: station.total_pressure(),
            total_enthalpy: total.enthalpy,
            entropy: total.entropy,
            sensible_total_enthalpy: station.total_enthalpy(),
        })
    }

    /// Lowest static pressure the table reaches, Pa.
    fn lowest_pressure(&self) -> f64 {
        10f64.powf(self.table.grid().log10_pressure[0])
    }

    /// Static state at `exp(log_pressure)`, held inside the table's range against the
    /// round-off of exp(ln p).
    fn at_log_pressure(&self, log_pressure: f64) -> GasResult<StaticState> {
        self.static_from_pressure(
            log_pressure
                .exp()
                .clamp(self.lowest_pressure(), self.total_pressure),
        )
    }

    /// Static state at static pressure `pressure` (Pa, up to the total pressure).
    pub fn static_from_pressure(&self, pressure: f64) -> GasResult<StaticState> {
        RangeError::check(
            "static pressure (shifting equilibrium), Pa",
            pressure,
            self.lowest_pressure(),
            self.total_pressure,
        )?;
        let state = self
            .table
            .state_sp(self.entropy, pressure, self.fuel_air_ratio)?;
        let kinetic = (self.total_enthalpy - state.enthalpy).max(0.0);
        let velocity = (2.0 * kinetic).sqrt();
        let density =
            pressure * state.molar_mass * 1e-3 / (UNIVERSAL_GAS_CONSTANT * state.temperature);
        let sound_speed = (state.gamma_s * pressure / density).sqrt();
        Ok(StaticState {
            mach: velocity / sound_speed,
            temperature: state.temperature,
            pressure,
            density,
            velocity,
            enthalpy: self.sensible_total_enthalpy - kinetic,
            mass_flux: density * velocity,
        })
    }

    /// The equilibrium sonic state (V = a), the throat of a choked nozzle.
    pub fn sonic_state(&self) -> GasResult<StaticState> {
        let pt = self.total_pressure;
        let low = (LOWEST_SONIC_PRESSURE_RATIO * pt).max(self.lowest_pressure());
        let excess = |log_p: f64| -> GasResult<f64> {
            let state = self.at_log_pressure(log_p)?;
            Ok(state.mach - 1.0)
        };
        let (a, b) = (low.ln(), pt.ln());
        let (fa, fb) = (excess(a)?, -1.0);
        if fa <= 0.0 {
            return Err(GasError::OutOfRange(RangeError {
                quantity: "sonic pressure (shifting equilibrium), Pa",
                value: low,
                min: low,
                max: pt,
            }));
        }
        let log_p = illinois(
            "equilibrium sonic pressure",
            excess,
            a,
            fa,
            b,
            fb,
            LOG_PRESSURE_TOLERANCE,
        )?;
        self.at_log_pressure(log_p)
    }

    /// Static state where `mass_flow` (kg/s) passes through `area` (m^2) on `branch`.
    /// An area below the sonic area gives [`GasError::AreaBelowChoked`]; an area within
    /// 1e-9 relative of it gives the sonic state.
    pub fn static_from_area(
        &self,
        mass_flow: f64,
        area: f64,
        branch: FlowBranch,
    ) -> GasResult<StaticState> {
        RangeError::check_positive("flow area, m^2", area)?;
        RangeError::check_positive("mass flow, kg/s", mass_flow)?;
        let sonic = self.sonic_state()?;
        let choked_area = mass_flow / sonic.mass_flux;
        if area < choked_area * (1.0 - 1e-9) {
            return Err(GasError::AreaBelowChoked { area, choked_area });
        }
        if area <= choked_area * (1.0 + 1e-9) {
            return Ok(sonic);
        }
        let flux = mass_flow / area;
        let surplus = |log_p: f64| -> GasResult<f64> {
            Ok(self.at_log_pressure(log_p)?.mass_flux / flux - 1.0)
        };
        let (mut near_log_p, mut near) = (sonic.pressure.ln(), sonic.mass_flux / flux - 1.0);
        let (far_log_p, far) = match branch {
            FlowBranch::Subsonic => (self.total_pressure.ln(), -1.0),
            FlowBranch::Supersonic => {
                // Step down in pressure until the flux falls below the target; the
                // table's lowest pressure or temperature ends the search.
                let lowest = self.lowest_pressure().ln();
                loop {
                    let next = (near_log_p - SUPERSONIC_SEARCH_STEP).max(lowest);
                    let value = surplus(next)?;
                    if value < 0.0 {
                        break (next, value);
                    }
                    if next <= lowest {
                        return Err(GasError::OutOfRange(RangeError {
                            quantity: "area ratio (shifting equilibrium, table pressure range)",
                            value: area / choked_area,
                            min: 1.0,
                            max: area / ((value + 1.0) * choked_area),
                        }));
                    }
                    (near_log_p, near) = (next, value);
                }
            }
        };
        let log_p = illinois(
            "pressure at a flow area (shifting equilibrium)",
            surplus,
            near_log_p,
            near,
            far_log_p,
            far,
            LOG_PRESSURE_TOLERANCE,
        )?;
        self.at_log_pressure(log_p)
    }
}
