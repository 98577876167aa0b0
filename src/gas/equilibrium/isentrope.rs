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
//!
//! Building an isentrope solves its sonic point; the last few built on a thread are kept
//! and returned for a station of the same total state (bit for bit), so a sub-step that
//! expands one exhaust twice (the ramjet's own nozzle and the shared nozzle) solves it once.

use std::cell::RefCell;

use super::table::shared_table;
use super::EquilibriumTable;
use crate::error::RangeError;
use crate::gas::error::{GasError, GasResult};
use crate::gas::solve::illinois;
use crate::gas::species::UNIVERSAL_GAS_CONSTANT;
use crate::gas::station::{FlowBranch, FlowStation, StaticState};

/// Tolerance of the pressure roots, in ln p.
const LOG_PRESSURE_TOLERANCE: f64 = 1e-11;
/// Half-width in ln p of the first bracket about the frozen guess (2 %).
const GUESS_BRACKET: f64 = 0.02;
/// Step in ln p of the search for the supersonic bracket (a pressure ratio of 4).
const SUPERSONIC_SEARCH_STEP: f64 = std::f64::consts::LN_2 * 2.0;
/// Pressure ratio p/pt below which the sonic point is sought no further (the frozen
/// critical ratio is 0.53 at gamma 1.4 and 0.61 at gamma 1.1; shifting equilibrium
/// lowers gamma_s, never below 1).
const LOWEST_SONIC_PRESSURE_RATIO: f64 = 0.3;

/// Isentropes kept per thread by [`ShiftingIsentrope::new`].
const RECENT_ISENTROPES: usize = 4;

/// The last isentropes built on this thread, keyed by the bits of their station's total
/// state (Tt, pt, f, h_t): a sub-step expands the same station more than once (the ramjet
/// sizes its nozzle and the shared nozzle expands the same exhaust), and an isentrope is a
/// pure function of that state, so a hit returns exactly what a new solve would.
struct RecentIsentropes {
    entries: [Option<([u64; 4], ShiftingIsentrope)>; RECENT_ISENTROPES],
    next: usize,
}

impl RecentIsentropes {
    fn find(&self, key: &[u64; 4]) -> Option<ShiftingIsentrope> {
        self.entries
            .iter()
            .flatten()
            .find(|(k, _)| k == key)
            .map(|(_, isentrope)| *isentrope)
    }

    fn insert(&mut self, key: [u64; 4], isentrope: ShiftingIsentrope) {
        self.entries[self.next] = Some((key, isentrope));
        self.next = (self.next + 1) % RECENT_ISENTROPES;
    }
}

thread_local! {
    static RECENT: RefCell<RecentIsentropes> = const {
        RefCell::new(RecentIsentropes {
            entries: [None; RECENT_ISENTROPES],
            next: 0,
        })
    };
}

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
    /// The station itself: its frozen isentrope gives the starting guesses.
    frozen: FlowStation,
    /// The equilibrium sonic state, solved once.
    sonic: StaticState,
}

impl ShiftingIsentrope {
    /// The isentrope of `station` (total state and fuel-air ratio), with the shared Jet-A
    /// table.
    pub fn new(station: &FlowStation) -> GasResult<ShiftingIsentrope> {
        let key = [
            station.total_temperature(),
            station.total_pressure(),
            station.fuel_air_ratio(),
            station.total_enthalpy(),
        ]
        .map(f64::to_bits);
        if let Some(isentrope) = RECENT.with(|recent| recent.borrow().find(&key)) {
            return Ok(isentrope);
        }
        let isentrope = ShiftingIsentrope::solve(station)?;
        RECENT.with(|recent| recent.borrow_mut().insert(key, isentrope));
        Ok(isentrope)
    }

    fn solve(station: &FlowStation) -> GasResult<ShiftingIsentrope> {
        let table = shared_table()?;
        let total = table.state_tp(
            station.total_temperature(),
            station.total_pressure(),
            station.fuel_air_ratio(),
        )?;
        let mut isentrope = ShiftingIsentrope {
            table,
            fuel_air_ratio: station.fuel_air_ratio(),
            total_pressure: station.total_pressure(),
            total_enthalpy: total.enthalpy,
            entropy: total.entropy,
            sensible_total_enthalpy: station.total_enthalpy(),
            frozen: *station,
            sonic: station.static_state_unchecked(station.total_temperature()),
        };
        isentrope.sonic = isentrope.solve_sonic_state()?;
        Ok(isentrope)
    }

    /// Root in ln p of `residual` by Illinois: first on a bracket of half-width
    /// [`GUESS_BRACKET`] about `guess` (the frozen isentrope's answer, usually within a
    /// few per cent), clipped to `(low, high)`; else on the bracket `fallback` finds.
    fn log_pressure_root(
        &self,
        quantity: &'static str,
        mut residual: impl FnMut(f64) -> GasResult<f64>,
        guess: Option<f64>,
        (low, high): (f64, f64),
        fallback: impl FnOnce() -> GasResult<(f64, f64)>,
    ) -> GasResult<f64> {
        if let Some(guess) = guess.filter(|g| g.is_finite()) {
            let (a, b) = (
                (guess - GUESS_BRACKET).max(low),
                (guess + GUESS_BRACKET).min(high),
            );
            if a < b {
                let (fa, fb) = (residual(a)?, residual(b)?);
                if fa * fb <= 0.0 {
                    return illinois(quantity, residual, a, fa, b, fb, LOG_PRESSURE_TOLERANCE);
                }
            }
        }
        let (a, b) = fallback()?;
        let (fa, fb) = (residual(a)?, residual(b)?);
        illinois(quantity, residual, a, fa, b, fb, LOG_PRESSURE_TOLERANCE)
    }

    /// Lowest static pressure the table reaches, Pa.
    fn lowest_pressure(&self) -> f64 {
        self.table.pressure_range().0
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
        Ok(self.sonic)
    }

    fn solve_sonic_state(&self) -> GasResult<StaticState> {
        let pt = self.total_pressure;
        let low = (LOWEST_SONIC_PRESSURE_RATIO * pt).max(self.lowest_pressure());
        let excess = |log_p: f64| -> GasResult<f64> { Ok(self.at_log_pressure(log_p)?.mach - 1.0) };
        let limits = (low.ln(), pt.ln());
        let guess = self.frozen.sonic_state().ok().map(|s| s.pressure.ln());
        let log_p =
            self.log_pressure_root("equilibrium sonic pressure", excess, guess, limits, || {
                if excess(limits.0)? <= 0.0 {
                    return Err(GasError::OutOfRange(RangeError {
                        quantity: "sonic pressure (shifting equilibrium), Pa",
                        value: low,
                        min: low,
                        max: pt,
                    }));
                }
                Ok(limits)
            })?;
        self.at_log_pressure(log_p)
    }

    /// A ln p on the supersonic side where the mass flux is below `flux`: steps down by
    /// [`SUPERSONIC_SEARCH_STEP`] from the throat; the table's lowest pressure or
    /// temperature ends the search with an error naming the largest area ratio reached.
    fn supersonic_floor(&self, flux: f64, area: f64, choked_area: f64) -> GasResult<f64> {
        let lowest = self.lowest_pressure().ln();
        let mut log_p = self.sonic.pressure.ln();
        loop {
            log_p = (log_p - SUPERSONIC_SEARCH_STEP).max(lowest);
            let state = self.at_log_pressure(log_p)?;
            if state.mass_flux < flux {
                return Ok(log_p);
            }
            if log_p <= lowest {
                return Err(GasError::OutOfRange(RangeError {
                    quantity: "area ratio (shifting equilibrium, table pressure range)",
                    value: area / choked_area,
                    min: 1.0,
                    max: self.sonic.mass_flux / state.mass_flux,
                }));
            }
        }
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
        let sonic = self.sonic;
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
        // The frozen state at the same A/A* as the starting guess.
        let guess = self.frozen.choked_mass_flux().ok().and_then(|frozen_flux| {
            let frozen_area = area * (mass_flow / frozen_flux) / choked_area;
            self.frozen
                .with_mass_flow(mass_flow)
                .and_then(|f| f.static_from_area(frozen_area, branch))
                .ok()
                .map(|state| state.pressure.ln())
        });
        let sonic_log_p = sonic.pressure.ln();
        let limits = match branch {
            FlowBranch::Subsonic => (sonic_log_p, self.total_pressure.ln()),
            FlowBranch::Supersonic => (self.lowest_pressure().ln(), sonic_log_p),
        };
        let log_p = self.log_pressure_root(
            "pressure at a flow area (shifting equilibrium)",
            surplus,
            guess,
            limits,
            || match branch {
                FlowBranch::Subsonic => Ok(limits),
                FlowBranch::Supersonic => {
                    Ok((self.supersonic_floor(flux, area, choked_area)?, sonic_log_p))
                }
            },
        )?;
        self.at_log_pressure(log_p)
    }
}
