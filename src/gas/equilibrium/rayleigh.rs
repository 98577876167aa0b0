//! Rayleigh flow of the reacting gas: frictionless heat addition in a constant-area duct
//! with the products in chemical equilibrium at every static state (the ramjet
//! combustor with equilibrium chemistry, docs/gas.md section 9.7).
//!
//! Mass flux G = rho u and impulse P = p + G u are those of the entry state; along the
//! line at velocity u (Anderson, *Modern Compressible Flow*, 3rd ed., 2003, section 3.8,
//! written for a gas of variable composition):
//!
//! ```text
//! p = P - G u,    rho = G / u,    T = p Mw(T, p, f) / (R_u rho)    (ideal gas, solved for T)
//! h_t(u) = h_eq(T, p, f) + u^2 / 2
//! ```
//!
//! with h_eq and the molar mass Mw from the shared equilibrium table. With Gibbs'
//! relation dh = T ds + dp/rho along the line, dh_t = T ds: the total enthalpy is
//! largest where the entropy is, where the line touches the isentrope, `u^2 = (dp/drho)_s`,
//! i.e. at the equilibrium Mach number 1 (`a^2 = gamma_s p / rho`, NASA RP-1311 eq. 2.74).
//! The heat that reaches it is the choking heat. The exit of a given heat release is the
//! subsonic root of `h_t(u) = h_t,entry + q` (Illinois, between the entry and the sonic
//! velocity); its total pressure is the isentropic stagnation with shifting equilibrium
//! ([`sensible::stagnation_pressure`]). Enthalpies are on the sensible scale of
//! [`sensible`].

use std::cell::Cell;

use super::sensible;
use super::table::{shared_table, EquilibriumTable, TabulatedState};
use crate::error::RangeError;
use crate::gas::error::{GasError, GasResult};
use crate::gas::model::Chemistry;
use crate::gas::solve::illinois;
use crate::gas::species::UNIVERSAL_GAS_CONSTANT;
use crate::gas::station::{FlowStation, StaticState};

/// Relative change of T that ends the ideal-gas temperature iteration at a velocity.
const TEMPERATURE_TOLERANCE: f64 = 1e-12;
/// Most secant steps of that iteration (it converges in 3-5).
const MAX_TEMPERATURE_STEPS: usize = 40;
/// Most fixed-point steps toward the sonic velocity (it settles in 3-6).
const SONIC_FIXED_POINT_STEPS: usize = 12;
/// Velocity ratio of the search for the sonic bracket.
const SEARCH_FACTOR: f64 = 1.25;
/// Relative velocity tolerance of the exit.
const VELOCITY_TOLERANCE: f64 = 1e-11;
/// Relative velocity tolerance of the sonic point: the total enthalpy is stationary
/// there, so the choking heat is exact to about the square of it.
const SONIC_VELOCITY_TOLERANCE: f64 = 1e-7;

/// Exit of the reacting Rayleigh line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReactingRayleighExit {
    /// Exit total state, equilibrium chemistry.
    pub exit: FlowStation,
    /// Exit static state (equilibrium Mach number).
    pub exit_static: StaticState,
    /// Heat added along the line, J/kg.
    pub heat_added: f64,
    /// Heat that brings the line to Mach 1, J/kg; `None` when the way there leaves the
    /// table's temperature or pressure range (no choking within the model).
    pub choking_heat_addition: Option<f64>,
}

/// One state on the line.
#[derive(Debug, Clone, Copy)]
struct LinePoint {
    state: TabulatedState,
    pressure: f64,
    density: f64,
    velocity: f64,
    /// Sensible total enthalpy, J/kg.
    total_enthalpy: f64,
    mach: f64,
}

/// The line through one entry state.
struct ReactingLine {
    table: &'static EquilibriumTable,
    fuel_air_ratio: f64,
    /// Absolute enthalpy of the sensible scale's zero, J/kg.
    enthalpy_zero: f64,
    mass_flux: f64,
    impulse: f64,
    /// Last temperature solved: the next velocity's start.
    last_temperature: Cell<f64>,
}

impl ReactingLine {
    /// State at velocity `u`: T from the ideal-gas law with the equilibrium molar mass
    /// (a fixed point T = g(T) with |g'| = |dln Mw/dln T| < 1, by secant steps).
    fn at(&self, u: f64) -> GasResult<LinePoint> {
        let pressure = self.impulse - self.mass_flux * u;
        RangeError::check_positive("Rayleigh line static pressure, Pa", pressure)?;
        let density = self.mass_flux / u;
        let cell = self.table.at_pressure(pressure, self.fuel_air_ratio)?;
        let ideal_gas_temperature = |t: f64| -> GasResult<(f64, TabulatedState)> {
            let state = cell.state(t)?;
            Ok((
                pressure * state.molar_mass * 1e-3 / (UNIVERSAL_GAS_CONSTANT * density),
                state,
            ))
        };
        let mut t0 = self.last_temperature.get();
        let (g0, _) = ideal_gas_temperature(t0)?;
        let mut r0 = g0 - t0;
        let mut t1 = g0;
        for _ in 0..MAX_TEMPERATURE_STEPS {
            let (g1, state) = ideal_gas_temperature(t1)?;
            let r1 = g1 - t1;
            if r1.abs() <= TEMPERATURE_TOLERANCE * t1 {
                self.last_temperature.set(t1);
                let sound_speed = (state.gamma_s * pressure / density).sqrt();
                return Ok(LinePoint {
                    state,
                    pressure,
                    density,
                    velocity: u,
                    total_enthalpy: state.enthalpy - self.enthalpy_zero + 0.5 * u * u,
                    mach: u / sound_speed,
                });
            }
            let next = if r1 != r0 {
                t1 - r1 * (t1 - t0) / (r1 - r0)
            } else {
                g1
            };
            (t0, r0, t1) = (t1, r1, next);
        }
        Err(GasError::NoConvergence {
            quantity: "Rayleigh line temperature (equilibrium)",
            residual: r0,
        })
    }

    /// The sonic point beyond `entry` on the subsonic branch, or `None` when it lies
    /// beyond the table's range. At Mach 1, `u^2 = gamma_s p / rho = gamma_s (P - G u) u / G`,
    /// so `u = gamma_s/(1 + gamma_s) P/G`: a fixed point that gamma_s moves little (a few
    /// iterations from the entry's gamma_s). Its first estimate, from the cooler entry's
    /// larger gamma_s, lies beyond the sonic velocity, past the line's temperature peak
    /// where T falls with u: when that estimate is already hotter than the table, so is
    /// the sonic point. Should the iteration not settle, a search from the entry brackets
    /// Mach 1.
    fn sonic(&self, entry: &LinePoint) -> GasResult<Option<LinePoint>> {
        let ceiling = self.impulse / self.mass_flux;
        let mut gamma = entry.state.gamma_s;
        for _ in 0..SONIC_FIXED_POINT_STEPS {
            let point = match self.at(gamma / (1.0 + gamma) * ceiling) {
                Ok(point) => point,
                Err(GasError::OutOfRange(_)) => return Ok(None),
                Err(other) => return Err(other),
            };
            if (point.mach - 1.0).abs() <= SONIC_VELOCITY_TOLERANCE {
                return Ok(Some(point));
            }
            gamma = point.state.gamma_s;
        }
        Ok(match self.search(entry, f64::INFINITY)? {
            SearchEnd::Sonic(point) => Some(point),
            SearchEnd::Reached(_) | SearchEnd::RangeEdge(_) => None,
        })
    }

    /// Steps along the line from `entry` in velocity ratios [`SEARCH_FACTOR`] until the
    /// total enthalpy reaches `target`, the flow Mach 1 (then solved by Illinois) or the
    /// table's range ends (then the last point inside it, by bisection).
    fn search(&self, entry: &LinePoint, target: f64) -> GasResult<SearchEnd> {
        let mut below = *entry;
        loop {
            let u = below.velocity * SEARCH_FACTOR;
            let point = match self.at(u) {
                Ok(point) => point,
                Err(GasError::OutOfRange(_)) => {
                    return Ok(SearchEnd::RangeEdge(self.last_inside(below, u)?))
                }
                Err(other) => return Err(other),
            };
            if point.mach >= 1.0 {
                let root = illinois(
                    "Rayleigh sonic velocity (equilibrium)",
                    |u| Ok(self.at(u)?.mach - 1.0),
                    below.velocity,
                    below.mach - 1.0,
                    u,
                    point.mach - 1.0,
                    SONIC_VELOCITY_TOLERANCE * u,
                )?;
                return Ok(SearchEnd::Sonic(self.at(root)?));
            }
            if point.total_enthalpy >= target {
                return Ok(SearchEnd::Reached(point));
            }
            below = point;
        }
    }

    /// The point nearest the table's range edge between `inside` and the velocity
    /// `outside` beyond the range (bisection to [`VELOCITY_TOLERANCE`]).
    fn last_inside(&self, mut inside: LinePoint, mut outside: f64) -> GasResult<LinePoint> {
        while outside - inside.velocity > VELOCITY_TOLERANCE * outside {
            let u = 0.5 * (inside.velocity + outside);
            match self.at(u) {
                Ok(point) => inside = point,
                Err(GasError::OutOfRange(_)) => outside = u,
                Err(other) => return Err(other),
            }
        }
        Ok(inside)
    }
}

/// Where a search along the line ended.
enum SearchEnd {
    /// At a point whose total enthalpy reaches the target.
    Reached(LinePoint),
    /// At Mach 1 short of the target.
    Sonic(LinePoint),
    /// At the table's range edge short of both.
    RangeEdge(LinePoint),
}

/// Exit of a constant-area frictionless duct whose reacting stream enters in the state
/// `entry_static` of the station `entry` (its gas gives the fuel-air ratio, its flow the
/// exit's) and leaves at equilibrium with the sensible total enthalpy `exit_enthalpy`
/// (J/kg, equilibrium scale). More heat than the choking heat gives
/// [`GasError::ThermalChoking`]; heat short of it that the table's range cannot hold,
/// [`GasError::OutOfRange`].
pub fn reacting_rayleigh_heat_addition(
    entry: &FlowStation,
    entry_static: &StaticState,
    exit_enthalpy: f64,
) -> GasResult<ReactingRayleighExit> {
    let table = shared_table()?;
    let fuel_air_ratio = entry.fuel_air_ratio();
    RangeError::check_positive("Rayleigh entry velocity, m/s", entry_static.velocity)?;
    let line = ReactingLine {
        table,
        fuel_air_ratio,
        enthalpy_zero: table
            .state_tp(
                crate::gas::REFERENCE_TEMPERATURE,
                super::STANDARD_PRESSURE,
                fuel_air_ratio,
            )?
            .enthalpy,
        mass_flux: entry_static.mass_flux,
        impulse: entry_static.pressure + entry_static.mass_flux * entry_static.velocity,
        last_temperature: Cell::new(entry_static.temperature),
    };
    let start = line.at(entry_static.velocity)?;
    let sonic = line.sonic(&start)?;
    let heat_added = (exit_enthalpy - start.total_enthalpy).max(0.0);
    let choking = |sonic: &LinePoint| GasError::ThermalChoking {
        heat_added,
        choking_heat_addition: sonic.total_enthalpy - start.total_enthalpy,
    };
    let target = start.total_enthalpy + heat_added;
    let upper = match sonic {
        Some(sonic) if sonic.total_enthalpy < target => return Err(choking(&sonic)),
        Some(sonic) => sonic,
        None => match line.search(&start, target)? {
            SearchEnd::Reached(point) => point,
            SearchEnd::Sonic(sonic) => return Err(choking(&sonic)),
            SearchEnd::RangeEdge(edge) => {
                return Err(GasError::OutOfRange(RangeError {
                    quantity: "Rayleigh heat addition, J/kg (equilibrium, beyond the table range)",
                    value: heat_added,
                    min: 0.0,
                    max: edge.total_enthalpy - start.total_enthalpy,
                }))
            }
        },
    };
    let exit = if heat_added == 0.0 {
        start
    } else {
        let velocity = illinois(
            "Rayleigh exit velocity (equilibrium)",
            |u| Ok(line.at(u)?.total_enthalpy - target),
            start.velocity,
            -heat_added,
            upper.velocity,
            upper.total_enthalpy - target,
            VELOCITY_TOLERANCE * upper.velocity,
        )?;
        line.at(velocity)?
    };
    let choking_heat_addition = sonic.map(|s| s.total_enthalpy - start.total_enthalpy);
    let temperature = exit.state.temperature;
    let total_pressure =
        sensible::stagnation_pressure(temperature, exit.pressure, fuel_air_ratio, target)?;
    let exit_station = FlowStation::from_total_enthalpy_in(
        Chemistry::Equilibrium,
        *entry.gas(),
        entry.mass_flow(),
        total_pressure,
        target,
    )?;
    Ok(ReactingRayleighExit {
        exit: exit_station,
        exit_static: StaticState {
            mach: exit.mach,
            temperature,
            pressure: exit.pressure,
            density: exit.density,
            velocity: exit.velocity,
            enthalpy: target - 0.5 * exit.velocity * exit.velocity,
            mass_flux: line.mass_flux,
        },
        heat_added,
        choking_heat_addition,
    })
}
