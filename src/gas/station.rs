//! Flow stations: the total (stagnation) state of a stream and its static state at a
//! Mach number, a flow area or a static pressure.
//!
//! Quasi-one-dimensional steady adiabatic flow of an ideal gas (e.g. Anderson,
//! *Modern Compressible Flow*, 3rd ed., 2003, ch. 3 and 5), written for a thermally
//! perfect gas without any constant-gamma shortcut:
//!
//! * energy: `h_t = h(T) + V^2/2`;
//! * isentropic static state: `s0(T) - s0(T_t) = R ln(p/p_t)`;
//! * speed of sound `a^2 = gamma(T) R T`, `M = V/a`, `rho = p/(R T)`;
//! * mass flux `rho V`, largest at M = 1 (the choked mass flux); A/A* is the ratio of
//!   the choked mass flux to the mass flux at M.
//!
//! For a calorically perfect gas these reduce to the closed forms of NACA Report 1135;
//! the same code serves both models (the Newton iterations then converge in one step
//! for T(M)).

use super::error::{GasError, GasResult};
use super::solve::{newton_increasing, newton_with_exit};
use super::thermo::Gas;
use crate::error::RangeError;
use serde::{Deserialize, Serialize};

/// Highest Mach number accepted for a static state.
pub const MAX_MACH: f64 = 30.0;

/// Relative Newton step that ends the static temperature from Mach number
/// ([`FlowStation::static_from_mach`]; error bound in its notes).
const MACH_NEWTON_EXIT: f64 = 1e-7;

/// Which of the two isentropic solutions for a given area is wanted.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FlowBranch {
    /// Mach number at most 1.
    Subsonic,
    /// Mach number at least 1.
    Supersonic,
}

/// Static state of a stream at one point: what an observer moving with the flow sees,
/// plus the flow velocity and mass flux.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StaticState {
    /// Mach number.
    pub mach: f64,
    /// Static temperature, K.
    pub temperature: f64,
    /// Static pressure, Pa.
    pub pressure: f64,
    /// Density, kg/m^3.
    pub density: f64,
    /// Flow speed, m/s.
    pub velocity: f64,
    /// Static sensible enthalpy, J/kg.
    pub enthalpy: f64,
    /// Mass flux rho V, kg/(s m^2).
    pub mass_flux: f64,
}

impl StaticState {
    /// Flow area that passes `mass_flow` (kg/s) at this state, m^2. An error for a
    /// stream at rest (zero mass flux) carrying flow.
    pub fn flow_area(&self, mass_flow: f64) -> GasResult<f64> {
        RangeError::check_non_negative("mass flow, kg/s", mass_flow)?;
        if mass_flow == 0.0 {
            return Ok(0.0);
        }
        RangeError::check_positive("mass flux, kg/(s m^2)", self.mass_flux)?;
        Ok(mass_flow / self.mass_flux)
    }
}

/// Total state of a stream: gas (composition and model), mass flow, total pressure,
/// total temperature and enthalpy. `Copy`; the constructors validate every field, so a
/// `FlowStation` always holds a physical state.
// Serialized with the engine's FMU state (the held turbofan exhaust); a state is only
// restored from what this crate serialized, so the fields are those a constructor checked.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FlowStation {
    gas: Gas,
    mass_flow: f64,
    total_pressure: f64,
    total_temperature: f64,
    total_enthalpy: f64,
    total_entropy_function: f64,
}

impl FlowStation {
    /// Station from total temperature (K), total pressure (Pa) and mass flow (kg/s).
    pub fn from_total_temperature(
        gas: Gas,
        mass_flow: f64,
        total_pressure: f64,
        total_temperature: f64,
    ) -> GasResult<FlowStation> {
        RangeError::check_non_negative("mass flow, kg/s", mass_flow)?;
        RangeError::check_positive("total pressure, Pa", total_pressure)?;
        gas.check_temperature("total temperature, K", total_temperature)?;
        Ok(FlowStation {
            gas,
            mass_flow,
            total_pressure,
            total_temperature,
            total_enthalpy: gas.h_unchecked(total_temperature),
            total_entropy_function: gas.s0_unchecked(total_temperature),
        })
    }

    /// Station from total sensible enthalpy (J/kg), total pressure (Pa) and mass flow (kg/s).
    pub fn from_total_enthalpy(
        gas: Gas,
        mass_flow: f64,
        total_pressure: f64,
        total_enthalpy: f64,
    ) -> GasResult<FlowStation> {
        let total_temperature = gas.temperature_from_enthalpy(total_enthalpy)?;
        FlowStation::from_total_temperature(gas, mass_flow, total_pressure, total_temperature)
    }

    /// Station from a static state: static pressure (Pa), static temperature (K) and
    /// Mach number (e.g. the free stream, station 0, from the atmosphere).
    pub fn from_static(
        gas: Gas,
        mass_flow: f64,
        static_pressure: f64,
        static_temperature: f64,
        mach: f64,
    ) -> GasResult<FlowStation> {
        RangeError::check_positive("static pressure, Pa", static_pressure)?;
        RangeError::check("Mach number", mach, 0.0, MAX_MACH)?;
        let velocity = mach * gas.speed_of_sound(static_temperature)?;
        let total_enthalpy = gas.h_unchecked(static_temperature) + 0.5 * velocity * velocity;
        let total_temperature = gas.temperature_from_enthalpy(total_enthalpy)?;
        let ds0 = gas.s0_unchecked(total_temperature) - gas.s0_unchecked(static_temperature);
        let total_pressure = static_pressure * (ds0 / gas.gas_constant()).exp();
        FlowStation::from_total_temperature(gas, mass_flow, total_pressure, total_temperature)
    }

    /// The same stream with another mass flow (kg/s).
    pub fn with_mass_flow(&self, mass_flow: f64) -> GasResult<FlowStation> {
        RangeError::check_non_negative("mass flow, kg/s", mass_flow)?;
        Ok(FlowStation { mass_flow, ..*self })
    }

    /// The same stream with another total pressure (Pa), e.g. after a pressure loss.
    pub fn with_total_pressure(&self, total_pressure: f64) -> GasResult<FlowStation> {
        RangeError::check_positive("total pressure, Pa", total_pressure)?;
        Ok(FlowStation {
            total_pressure,
            ..*self
        })
    }

    /// Gas of the stream.
    pub fn gas(&self) -> &Gas {
        &self.gas
    }
    /// Mass flow, kg/s.
    pub fn mass_flow(&self) -> f64 {
        self.mass_flow
    }
    /// Total pressure, Pa.
    pub fn total_pressure(&self) -> f64 {
        self.total_pressure
    }
    /// Total temperature, K.
    pub fn total_temperature(&self) -> f64 {
        self.total_temperature
    }
    /// Total sensible enthalpy, J/kg.
    pub fn total_enthalpy(&self) -> f64 {
        self.total_enthalpy
    }
    /// Entropy function at the total temperature, J/(kg K).
    pub fn total_entropy_function(&self) -> f64 {
        self.total_entropy_function
    }
    /// Fuel-air ratio of the stream's gas.
    pub fn fuel_air_ratio(&self) -> f64 {
        self.gas.fuel_air_ratio()
    }

    /// Static state at temperature `t` (> 0) on this stream's isentrope, without the
    /// range check (for solver probes).
    pub(crate) fn static_state_unchecked(&self, t: f64) -> StaticState {
        let gas = &self.gas;
        let r = gas.gas_constant();
        let props = gas.props_unchecked(t);
        let velocity = (2.0 * (self.total_enthalpy - props.h)).max(0.0).sqrt();
        let pressure = self.total_pressure * ((props.s0 - self.total_entropy_function) / r).exp();
        let density = pressure / (r * t);
        let sound_speed = (props.cp / (props.cp - r) * r * t).sqrt();
        StaticState {
            mach: velocity / sound_speed,
            temperature: t,
            pressure,
            density,
            velocity,
            enthalpy: props.h,
            mass_flux: density * velocity,
        }
    }

    /// Static state at static temperature `t` (K, up to the total temperature) on this
    /// stream's isentrope.
    pub fn static_from_temperature(&self, t: f64) -> GasResult<StaticState> {
        self.gas.check_temperature("static temperature, K", t)?;
        RangeError::check("static temperature, K", t, 0.0, self.total_temperature)?;
        Ok(self.static_state_unchecked(t))
    }

    /// Static temperature at Mach `mach`: root of `g(T) = M^2 a^2(T) - 2 (h_t - h(T))`,
    /// which increases with T; no range check of the result. The iteration ends after a
    /// Newton step below [`MACH_NEWTON_EXIT`] relative: the next error is then below
    /// |g''/(2 g')| T (1e-7)^2, and |g''/g'| is at most cp'/cp < 1e-3/K (a^2 = gamma R T
    /// is nearly linear in T), i.e. under 2e-14 relative up to 3000 K.
    fn temperature_at_mach(&self, mach: f64) -> GasResult<f64> {
        let gas = &self.gas;
        let r = gas.gas_constant();
        let m2 = mach * mach;
        let tt = self.total_temperature;
        let residual = |t: f64| {
            let (h, cp, dcp_dt) = gas.enthalpy_and_derivatives_unchecked(t);
            let cv = cp - r;
            let a2 = cp / cv * r * t;
            let da2_dt = r * cp / cv - r * r * t * dcp_dt / (cv * cv);
            (
                m2 * a2 - 2.0 * (self.total_enthalpy - h),
                m2 * da2_dt + 2.0 * cp,
            )
        };
        let gamma_t = gas.cp_unchecked(tt) / (gas.cp_unchecked(tt) - r);
        let guess = tt / (1.0 + 0.5 * (gamma_t - 1.0) * m2);
        let (t_min, _) = gas.temperature_range();
        if residual(t_min).0 > 0.0 {
            // Static temperature would fall below the gas model's range.
            let state = self.static_state_unchecked(t_min);
            return Err(GasError::OutOfRange(RangeError {
                quantity: "Mach number (static temperature below the gas range)",
                value: mach,
                min: 0.0,
                max: state.mach,
            }));
        }
        newton_with_exit(
            "static temperature from Mach number",
            residual,
            t_min,
            tt,
            guess,
            MACH_NEWTON_EXIT,
        )
    }

    /// Static state at Mach number `mach` (0 to [`MAX_MACH`]).
    pub fn static_from_mach(&self, mach: f64) -> GasResult<StaticState> {
        RangeError::check("Mach number", mach, 0.0, MAX_MACH)?;
        if mach == 0.0 {
            return Ok(self.static_state_unchecked(self.total_temperature));
        }
        let t = self.temperature_at_mach(mach)?;
        self.static_from_temperature(t)
    }

    /// Static state at M = 1.
    pub fn sonic_state(&self) -> GasResult<StaticState> {
        self.static_from_mach(1.0)
    }

    /// Choked (sonic) mass flux of this total state, kg/(s m^2).
    pub fn choked_mass_flux(&self) -> GasResult<f64> {
        Ok(self.sonic_state()?.mass_flux)
    }

    /// Sonic area A* of this stream's mass flow, m^2.
    pub fn choked_area(&self) -> GasResult<f64> {
        self.sonic_state()?.flow_area(self.mass_flow)
    }

    /// Critical area ratio A/A* at Mach `mach` (> 0).
    pub fn area_ratio(&self, mach: f64) -> GasResult<f64> {
        RangeError::check("Mach number", mach, f64::MIN_POSITIVE, MAX_MACH)?;
        let sonic = self.sonic_state()?;
        Ok(sonic.mass_flux / self.static_from_mach(mach)?.mass_flux)
    }

    /// Static state at static pressure `pressure` (Pa), from 0 (exclusive) to the
    /// total pressure.
    pub fn static_from_pressure(&self, pressure: f64) -> GasResult<StaticState> {
        RangeError::check(
            "static pressure, Pa",
            pressure,
            f64::MIN_POSITIVE,
            self.total_pressure,
        )?;
        let s0 = self.total_entropy_function
            + self.gas.gas_constant() * (pressure / self.total_pressure).ln();
        let t = self.gas.temperature_from_entropy_function(s0)?;
        self.static_from_temperature(t)
    }

    /// Static state where the stream's mass flow passes through `area` (m^2), on the
    /// requested branch. An area below the choked area gives
    /// [`GasError::AreaBelowChoked`]; an area within 1e-12 relative of it gives the
    /// sonic state.
    pub fn static_from_area(&self, area: f64, branch: FlowBranch) -> GasResult<StaticState> {
        RangeError::check_positive("flow area, m^2", area)?;
        let sonic = self.sonic_state()?;
        if self.mass_flow == 0.0 {
            return match branch {
                FlowBranch::Subsonic => self.static_from_mach(0.0),
                FlowBranch::Supersonic => Err(GasError::OutOfRange(RangeError {
                    quantity: "mass flow of a supersonic stream, kg/s",
                    value: 0.0,
                    min: f64::MIN_POSITIVE,
                    max: f64::MAX,
                })),
            };
        }
        let target = self.mass_flow / area;
        let choked_area = self.mass_flow / sonic.mass_flux;
        if target > sonic.mass_flux * (1.0 + 1e-12) {
            return Err(GasError::AreaBelowChoked { area, choked_area });
        }
        if target >= sonic.mass_flux * (1.0 - 1e-12) {
            return Ok(sonic);
        }
        let gas = &self.gas;
        let r = gas.gas_constant();
        let ln_target = target.ln();
        // d ln(rho V)/dT along the isentrope: cp/(R T) - 1/T - cp/V^2.
        let ln_flux = |t: f64| {
            let state = self.static_state_unchecked(t);
            let cp = gas.cp_unchecked(t);
            let v2 = state.velocity * state.velocity;
            (state.mass_flux.ln(), (cp / r - 1.0) / t - cp / v2)
        };
        let t_sonic = sonic.temperature;
        let t = match branch {
            FlowBranch::Subsonic => newton_increasing(
                "subsonic static temperature from area",
                |t| {
                    let (value, slope) = ln_flux(t);
                    (ln_target - value, -slope)
                },
                t_sonic,
                self.total_temperature,
                subsonic_guess(t_sonic, self.total_temperature, target / sonic.mass_flux),
            )?,
            FlowBranch::Supersonic => {
                let (t_min, _) = gas.temperature_range();
                let lowest = self.static_state_unchecked(t_min);
                if lowest.mass_flux > target {
                    return Err(GasError::OutOfRange(RangeError {
                        quantity:
                            "supersonic flow area, m^2 (static temperature below the gas range)",
                        value: area,
                        min: choked_area,
                        max: self.mass_flow / lowest.mass_flux,
                    }));
                }
                newton_increasing(
                    "supersonic static temperature from area",
                    |t| {
                        let (value, slope) = ln_flux(t);
                        (value - ln_target, slope)
                    },
                    t_min,
                    t_sonic,
                    supersonic_guess(t_sonic, target / sonic.mass_flux),
                )?
            }
        };
        self.static_from_temperature(t)
    }
}

/// Starting temperature for the subsonic area solve: near-incompressible estimate
/// blended toward sonic as the flux ratio approaches one.
fn subsonic_guess(t_sonic: f64, t_total: f64, flux_ratio: f64) -> f64 {
    // Along the subsonic branch (T_t - T) grows roughly like the flux ratio squared.
    t_total - (t_total - t_sonic) * flux_ratio * flux_ratio
}

/// Starting temperature for the supersonic area solve (flux ratio = A*/A).
fn supersonic_guess(t_sonic: f64, flux_ratio: f64) -> f64 {
    t_sonic * flux_ratio.powf(0.4)
}
