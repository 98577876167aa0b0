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
//!
//! A station also carries its [`Chemistry`]. Frozen: the total enthalpy is the gas's
//! sensible h(Tt) and an isentropic change of total pressure follows s0. Equilibrium
//! (the stations downstream of an equilibrium burner): the total enthalpy is the
//! equilibrium sensible enthalpy h_s,eq(Tt, Pt, f), the temperature of an enthalpy is
//! the table's HP inverse at the station's pressure, and an isentropic change is the
//! table's SP inverse ([`super::equilibrium::sensible`]); a total-pressure change keeps
//! the enthalpy and re-solves Tt. The static states of an equilibrium station are its
//! frozen products' isentrope through (Tt, Pt), with the static enthalpy shifted onto
//! the station's scale: the elements need them at Mach 0.1-0.6 and below 1300 K, where
//! the two isentropes coincide; the nozzles expand with shifting equilibrium
//! ([`super::Isentrope`]).

use super::equilibrium::sensible;
use super::error::{GasError, GasResult};
use super::model::Chemistry;
use super::solve::{newton_increasing, newton_with_exit};
use super::thermo::Gas;
use crate::error::RangeError;
use serde::{Deserialize, Serialize};

/// Pressure of the frozen entropy's zero in [`FlowStation::total_entropy`], Pa (1 bar).
const REFERENCE_PRESSURE: f64 = 1e5;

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

/// Total state of a stream: gas (composition and model), chemistry, mass flow, total
/// pressure, total temperature and enthalpy. `Copy`; the constructors validate every
/// field, so a `FlowStation` always holds a physical state.
// Serialized with the engine's FMU state (the held turbofan exhaust); a state is only
// restored from what this crate serialized, so the fields are those a constructor checked.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FlowStation {
    gas: Gas,
    chemistry: Chemistry,
    mass_flow: f64,
    total_pressure: f64,
    total_temperature: f64,
    /// Sensible total enthalpy of the station's chemistry, J/kg.
    total_enthalpy: f64,
    /// The frozen gas's sensible enthalpy at Tt, J/kg: the static states' isentrope.
    frozen_total_enthalpy: f64,
    total_entropy_function: f64,
}

impl FlowStation {
    /// Station of frozen products from total temperature (K), total pressure (Pa) and
    /// mass flow (kg/s).
    pub fn from_total_temperature(
        gas: Gas,
        mass_flow: f64,
        total_pressure: f64,
        total_temperature: f64,
    ) -> GasResult<FlowStation> {
        RangeError::check_non_negative("mass flow, kg/s", mass_flow)?;
        RangeError::check_positive("total pressure, Pa", total_pressure)?;
        gas.check_temperature("total temperature, K", total_temperature)?;
        let enthalpy = gas.h_unchecked(total_temperature);
        Ok(FlowStation {
            gas,
            chemistry: Chemistry::Frozen,
            mass_flow,
            total_pressure,
            total_temperature,
            total_enthalpy: enthalpy,
            frozen_total_enthalpy: enthalpy,
            total_entropy_function: gas.s0_unchecked(total_temperature),
        })
    }

    /// Station of frozen products from total sensible enthalpy (J/kg), total pressure
    /// (Pa) and mass flow (kg/s).
    pub fn from_total_enthalpy(
        gas: Gas,
        mass_flow: f64,
        total_pressure: f64,
        total_enthalpy: f64,
    ) -> GasResult<FlowStation> {
        let total_temperature = gas.temperature_from_enthalpy(total_enthalpy)?;
        FlowStation::from_total_temperature(gas, mass_flow, total_pressure, total_temperature)
    }

    /// Station of `chemistry` from total temperature (K), total pressure (Pa) and mass
    /// flow (kg/s); `gas` gives the composition (fuel-air ratio) and the frozen statics.
    pub fn from_total_temperature_in(
        chemistry: Chemistry,
        gas: Gas,
        mass_flow: f64,
        total_pressure: f64,
        total_temperature: f64,
    ) -> GasResult<FlowStation> {
        FlowStation::from_total_temperature(gas, mass_flow, total_pressure, total_temperature)?
            .in_chemistry(chemistry)
    }

    /// Station of `chemistry` from its sensible total enthalpy (J/kg, on `chemistry`'s
    /// scale), total pressure (Pa) and mass flow (kg/s).
    pub fn from_total_enthalpy_in(
        chemistry: Chemistry,
        gas: Gas,
        mass_flow: f64,
        total_pressure: f64,
        total_enthalpy: f64,
    ) -> GasResult<FlowStation> {
        match chemistry {
            Chemistry::Frozen => {
                FlowStation::from_total_enthalpy(gas, mass_flow, total_pressure, total_enthalpy)
            }
            Chemistry::Equilibrium => {
                RangeError::check_positive("total pressure, Pa", total_pressure)?;
                let total_temperature = sensible::temperature_from_sensible_enthalpy(
                    total_enthalpy,
                    total_pressure,
                    gas.fuel_air_ratio(),
                )?;
                let frozen = FlowStation::from_total_temperature(
                    gas,
                    mass_flow,
                    total_pressure,
                    total_temperature,
                )?;
                Ok(FlowStation {
                    chemistry,
                    total_enthalpy,
                    ..frozen
                })
            }
        }
    }

    /// The same total state (Tt, Pt, composition, flow) with `chemistry`: the enthalpy
    /// re-evaluated on that chemistry's scale.
    pub fn in_chemistry(&self, chemistry: Chemistry) -> GasResult<FlowStation> {
        let total_enthalpy = match chemistry {
            Chemistry::Frozen => self.frozen_total_enthalpy,
            Chemistry::Equilibrium => sensible::sensible_enthalpy(
                self.total_temperature,
                self.total_pressure,
                self.fuel_air_ratio(),
            )?,
        };
        Ok(FlowStation {
            chemistry,
            total_enthalpy,
            ..*self
        })
    }

    /// Chemistry of the station's thermodynamics.
    pub fn chemistry(&self) -> Chemistry {
        self.chemistry
    }

    /// Sensible total enthalpy (J/kg, this station's scale) after an isentropic change
    /// of the total state to the total pressure `pressure` (Pa): the ideal compression
    /// or expansion of a compressor or turbine.
    pub fn isentropic_total_enthalpy(&self, pressure: f64) -> GasResult<f64> {
        RangeError::check_positive("total pressure, Pa", pressure)?;
        match self.chemistry {
            Chemistry::Frozen => {
                let gas = &self.gas;
                let temperature = gas.temperature_from_entropy_function(
                    self.total_entropy_function
                        + gas.gas_constant() * (pressure / self.total_pressure).ln(),
                )?;
                gas.enthalpy(temperature)
            }
            Chemistry::Equilibrium => sensible::isentropic_sensible_enthalpy(
                self.total_temperature,
                self.total_pressure,
                self.fuel_air_ratio(),
                pressure,
            ),
        }
    }

    /// Entropy of the total state, J/(kg K): frozen `s0(Tt) - R ln(Pt / 1 bar)`,
    /// equilibrium the table's. Differences between states of one composition only.
    pub fn total_entropy(&self) -> GasResult<f64> {
        match self.chemistry {
            Chemistry::Frozen => Ok(self.total_entropy_function
                - self.gas.gas_constant() * (self.total_pressure / REFERENCE_PRESSURE).ln()),
            Chemistry::Equilibrium => sensible::entropy(
                self.total_temperature,
                self.total_pressure,
                self.fuel_air_ratio(),
            ),
        }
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

    /// The same stream with another total pressure (Pa), e.g. after a pressure loss:
    /// the same total enthalpy (equilibrium: Tt re-solved at the new pressure).
    pub fn with_total_pressure(&self, total_pressure: f64) -> GasResult<FlowStation> {
        RangeError::check_positive("total pressure, Pa", total_pressure)?;
        match self.chemistry {
            Chemistry::Frozen => Ok(FlowStation {
                total_pressure,
                ..*self
            }),
            Chemistry::Equilibrium => FlowStation::from_total_enthalpy_in(
                self.chemistry,
                self.gas,
                self.mass_flow,
                total_pressure,
                self.total_enthalpy,
            ),
        }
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
    /// Total sensible enthalpy, J/kg, on the scale of the station's chemistry (module
    /// notes): what energy balances conserve.
    pub fn total_enthalpy(&self) -> f64 {
        self.total_enthalpy
    }
    /// Entropy function of the frozen gas at the total temperature, J/(kg K) (the
    /// static states' isentrope; [`FlowStation::total_entropy`] for the chemistry's).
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
        let velocity = (2.0 * (self.frozen_total_enthalpy - props.h))
            .max(0.0)
            .sqrt();
        let pressure = self.total_pressure * ((props.s0 - self.total_entropy_function) / r).exp();
        let density = pressure / (r * t);
        let sound_speed = (props.cp / (props.cp - r) * r * t).sqrt();
        StaticState {
            mach: velocity / sound_speed,
            temperature: t,
            pressure,
            density,
            velocity,
            enthalpy: props.h + (self.total_enthalpy - self.frozen_total_enthalpy),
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
                m2 * a2 - 2.0 * (self.frozen_total_enthalpy - h),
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
