//! Constant-area duct flows for both gas models: Rayleigh flow (frictionless heat
//! addition, with thermal choking) and Fanno flow (adiabatic friction, with friction
//! choking).
//!
//! Both are solved from the conservation equations with h(T) of the stream's gas, so
//! one implementation serves both models (Anderson, *Modern Compressible Flow*, 3rd
//! ed., 2003, sections 3.8-3.9; Shapiro, *The Dynamics and Thermodynamics of
//! Compressible Fluid Flow*, 1953, ch. 6-8). With the mass flux G = rho u:
//!
//! * Rayleigh: G and the impulse P = p + G u are constant, so `T(u) = (P - G u) u / (G R)`
//!   and the exit velocity solves `h(T(u)) + u^2/2 = h_t1 + q`. The total enthalpy along
//!   the line peaks where `d/du = cp T'(u) + u = 0`, which is M = 1; the heat that reaches
//!   it is the choking heat addition. The static temperature peaks before, at
//!   `u = P/(2G)`; where that peak is above the gas range (low entry Mach number) the
//!   exit is solved on the part of the line inside the range and choking cannot occur
//!   within the model.
//! * Fanno: G and h_t are constant, `T(u) = T(h_t - u^2/2)`; momentum with wall shear
//!   `tau = f rho u^2/2` gives `4 f dx / D = -2 [1 - R T/u^2 - R/cp(T)] d(ln u)`, which
//!   vanishes at M = 1. 4fL*/D is this integral from the inlet to the sonic state,
//!   evaluated by Gauss-Legendre quadrature in ln u; the exit for a given 4fL/D is
//!   found by Newton iteration on the integral's upper limit.
//!
//! For a calorically perfect gas both reduce to the tabulated Rayleigh and Fanno
//! functions of [`super::perfect`], which the tests check.

use super::error::{GasError, GasResult};
use super::solve::{integrate, newton_increasing};
use super::station::{FlowStation, StaticState, MAX_MACH};
use crate::error::RangeError;

/// Exit of a constant-area duct.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DuctExit {
    /// Static state at the duct inlet.
    pub inlet_static: StaticState,
    /// Static state at the duct exit.
    pub exit_static: StaticState,
    /// Total state at the duct exit.
    pub exit: FlowStation,
}

/// Lowest duct inlet Mach number of the Rayleigh and Fanno relations (below it a duct
/// carries all but no flow).
pub const MIN_DUCT_INLET_MACH: f64 = 1e-4;
/// Quadrature panels for the Fanno integral.
const FANNO_PANELS: usize = 4;

fn inlet_state(inlet: &FlowStation, mach: f64) -> GasResult<StaticState> {
    RangeError::check(
        "duct inlet Mach number",
        mach,
        MIN_DUCT_INLET_MACH,
        MAX_MACH,
    )?;
    inlet.static_from_mach(mach)
}

fn exit_from_static(
    inlet: &FlowStation,
    inlet_static: StaticState,
    t: f64,
    p: f64,
    u: f64,
) -> GasResult<DuctExit> {
    let gas = inlet.gas();
    gas.check_temperature("duct exit static temperature, K", t)?;
    let mach = u / gas.speed_of_sound(t)?;
    let exit = FlowStation::from_static(*gas, inlet.mass_flow(), p, t, mach)?;
    let density = p / (gas.gas_constant() * t);
    Ok(DuctExit {
        inlet_static,
        exit_static: StaticState {
            mach,
            temperature: t,
            pressure: p,
            density,
            velocity: u,
            enthalpy: gas.h_unchecked(t),
            mass_flux: density * u,
        },
        exit,
    })
}

/// Rayleigh line through one inlet state.
struct RayleighLine<'a> {
    inlet: &'a FlowStation,
    mass_flux: f64,
    impulse: f64,
    r: f64,
}

impl<'a> RayleighLine<'a> {
    fn new(inlet: &'a FlowStation, state: &StaticState) -> RayleighLine<'a> {
        RayleighLine {
            inlet,
            mass_flux: state.mass_flux,
            impulse: state.pressure + state.mass_flux * state.velocity,
            r: inlet.gas().gas_constant(),
        }
    }

    fn temperature(&self, u: f64) -> f64 {
        (self.impulse - self.mass_flux * u) * u / (self.mass_flux * self.r)
    }

    /// Total enthalpy at velocity u and its derivative in u.
    fn total_enthalpy(&self, u: f64) -> (f64, f64) {
        let t = self.temperature(u);
        let props = self.inlet.gas().props_unchecked(t);
        let dt_du = (self.impulse - 2.0 * self.mass_flux * u) / (self.mass_flux * self.r);
        (props.h + 0.5 * u * u, props.cp * dt_du + u)
    }

    /// Velocity at M = 1: the maximum of the total enthalpy, between `lo` (at least
    /// P/(2G), where the static temperature peaks) and P/G.
    fn sonic_velocity_above(&self, lo: f64) -> GasResult<f64> {
        let (g, p, r) = (self.mass_flux, self.impulse, self.r);
        let gas = self.inlet.gas();
        newton_increasing(
            "Rayleigh sonic velocity",
            |u| {
                let t = self.temperature(u);
                let props = gas.props_unchecked(t);
                let dt_du = (p - 2.0 * g * u) / (g * r);
                let slope = props.cp * dt_du + u;
                let curvature = props.dcp_dt * dt_du * dt_du - 2.0 * props.cp / r + 1.0;
                (-slope, -curvature)
            },
            lo,
            p / g,
            0.5 * (lo + p / g),
        )
    }

    /// Static temperature at the top of the line, u = P/(2G).
    fn peak_temperature(&self) -> f64 {
        self.impulse * self.impulse / (4.0 * self.mass_flux * self.mass_flux * self.r)
    }

    /// How far heat addition can take the stream entering at `inlet_mach` along its
    /// branch with every static temperature inside the gas model's range.
    ///
    /// The static temperature peaks at u = P/(2G), short of Mach 1. If that peak is
    /// inside the range, so is the whole way to Mach 1. Otherwise the line leaves the
    /// range where `T(u)` equals the range top: on the subsonic branch before the peak
    /// (Mach 1 is out of reach within the range); on the supersonic branch after it,
    /// and Mach 1 is within reach only if it lies at or beyond that crossing (total
    /// enthalpy still rising with u there).
    fn branch_end(&self, inlet_mach: f64) -> GasResult<BranchEnd> {
        let top = self.inlet.gas().temperature_range().1 * (1.0 - 1e-12);
        let peak_velocity = 0.5 * self.impulse / self.mass_flux;
        if self.peak_temperature() <= top {
            return self
                .sonic_velocity_above(peak_velocity)
                .map(BranchEnd::Sonic);
        }
        let half_width = (self.impulse * self.impulse
            - 4.0 * self.mass_flux * self.mass_flux * self.r * top)
            .sqrt()
            / (2.0 * self.mass_flux);
        if inlet_mach < 1.0 {
            return Ok(BranchEnd::GasRangeLimit(peak_velocity - half_width));
        }
        let crossing = peak_velocity + half_width;
        if self.total_enthalpy(crossing).1 >= 0.0 {
            self.sonic_velocity_above(crossing).map(BranchEnd::Sonic)
        } else {
            Ok(BranchEnd::GasRangeLimit(crossing))
        }
    }
}

/// Where heat addition along a Rayleigh line ends within the gas model's range.
#[derive(Debug, Clone, Copy)]
enum BranchEnd {
    /// Mach 1 is reached at this velocity: more heat chokes the duct.
    Sonic(f64),
    /// The static temperature reaches the top of the gas range at this velocity,
    /// short of Mach 1.
    GasRangeLimit(f64),
}

/// Heat addition (J/kg) that brings a constant-area frictionless stream of total state
/// `inlet` at Mach `mach` exactly to Mach 1 (thermal choking). When the way to Mach 1
/// passes static temperatures above the gas model's range (a low entry Mach number:
/// below about 0.1 at ramjet temperatures) the choking heat is not defined within the
/// model and the result is [`GasError::OutOfRange`] naming the line's peak temperature.
pub fn rayleigh_choking_heat(inlet: &FlowStation, mach: f64) -> GasResult<f64> {
    let state = inlet_state(inlet, mach)?;
    let line = RayleighLine::new(inlet, &state);
    match line.branch_end(mach)? {
        BranchEnd::Sonic(u_sonic) => Ok(line.total_enthalpy(u_sonic).0 - inlet.total_enthalpy()),
        BranchEnd::GasRangeLimit(_) => {
            let (min, max) = inlet.gas().temperature_range();
            Err(GasError::OutOfRange(RangeError {
                quantity: "Rayleigh line peak static temperature on the way to Mach 1, K",
                value: line.peak_temperature(),
                min,
                max,
            }))
        }
    }
}

/// Exit of a constant-area frictionless duct adding `heat_added` (J/kg, >= 0) to a
/// stream of total state `inlet` at Mach `mach`. The flow stays on its branch
/// (subsonic or supersonic); more heat than the choking heat gives
/// [`GasError::ThermalChoking`]. The exit is solved within the gas model's range even
/// where Mach 1 lies beyond it; heat short of choking that would carry the exit total
/// temperature above the range gives [`GasError::OutOfRange`] with the largest heat
/// addition the range holds.
pub fn rayleigh_heat_addition(
    inlet: &FlowStation,
    mach: f64,
    heat_added: f64,
) -> GasResult<DuctExit> {
    RangeError::check_non_negative("heat addition, J/kg", heat_added)?;
    let state = inlet_state(inlet, mach)?;
    let line = RayleighLine::new(inlet, &state);
    let end = line.branch_end(mach)?;
    let u_end = match end {
        BranchEnd::Sonic(u) | BranchEnd::GasRangeLimit(u) => u,
    };
    let end_heat_addition = line.total_enthalpy(u_end).0 - inlet.total_enthalpy();
    if let BranchEnd::Sonic(_) = end {
        if heat_added > end_heat_addition {
            return Err(GasError::ThermalChoking {
                heat_added,
                choking_heat_addition: end_heat_addition,
            });
        }
    }
    // The exit's total temperature must stay in the range too; short of Mach 1 this is
    // the tighter limit (total above static enthalpy).
    let top_total_enthalpy = inlet.gas().h_unchecked(inlet.gas().temperature_range().1);
    let largest_heat_addition = end_heat_addition.min(top_total_enthalpy - inlet.total_enthalpy());
    if heat_added > largest_heat_addition {
        return Err(GasError::OutOfRange(RangeError {
            quantity: "Rayleigh heat addition, J/kg (exit total temperature beyond the gas range)",
            value: heat_added,
            min: 0.0,
            max: largest_heat_addition,
        }));
    }
    let target = inlet.total_enthalpy() + heat_added;
    let u1 = state.velocity;
    // Total enthalpy rises with u towards the end on the subsonic branch and falls with
    // u towards it on the supersonic branch.
    let u = if u1 <= u_end {
        newton_increasing(
            "Rayleigh exit velocity",
            |u| {
                let (ht, slope) = line.total_enthalpy(u);
                (ht - target, slope)
            },
            u1,
            u_end,
            u1,
        )?
    } else {
        newton_increasing(
            "Rayleigh exit velocity",
            |u| {
                let (ht, slope) = line.total_enthalpy(u);
                (target - ht, -slope)
            },
            u_end,
            u1,
            u1,
        )?
    };
    let t = line.temperature(u);
    exit_from_static(inlet, state, t, line.impulse - line.mass_flux * u, u)
}

/// Fanno line through one inlet state.
struct FannoLine<'a> {
    inlet: &'a FlowStation,
    r: f64,
}

impl FannoLine<'_> {
    fn temperature(&self, u: f64) -> GasResult<f64> {
        self.inlet
            .gas()
            .temperature_from_enthalpy(self.inlet.total_enthalpy() - 0.5 * u * u)
    }

    /// d(4fL/D)/d(ln u) at velocity u.
    fn slope(&self, u: f64) -> GasResult<f64> {
        let t = self.temperature(u)?;
        let cp = self.inlet.gas().cp_unchecked(t);
        Ok(-2.0 * (1.0 - self.r * t / (u * u) - self.r / cp))
    }

    /// 4fL/D between velocities `from` and `to` (positive along the flow direction).
    fn friction_between(&self, from: f64, to: f64) -> GasResult<f64> {
        integrate(|w| self.slope(w.exp()), from.ln(), to.ln(), FANNO_PANELS)
    }
}

/// Friction parameter 4fL*/D (f: Fanning friction factor) that brings an adiabatic
/// constant-area stream of total state `inlet` at Mach `mach` exactly to Mach 1.
pub fn fanno_choking_friction(inlet: &FlowStation, mach: f64) -> GasResult<f64> {
    let state = inlet_state(inlet, mach)?;
    let line = FannoLine {
        inlet,
        r: inlet.gas().gas_constant(),
    };
    let u_sonic = inlet.sonic_state()?.velocity;
    line.friction_between(state.velocity, u_sonic)
}

/// Exit of an adiabatic constant-area duct of friction parameter `friction_parameter`
/// = 4fL/D (>= 0) fed by a stream of total state `inlet` at Mach `mach`. More
/// friction than 4fL*/D gives [`GasError::FrictionChoking`].
pub fn fanno_friction(
    inlet: &FlowStation,
    mach: f64,
    friction_parameter: f64,
) -> GasResult<DuctExit> {
    RangeError::check_non_negative("friction parameter 4fL/D", friction_parameter)?;
    let state = inlet_state(inlet, mach)?;
    let line = FannoLine {
        inlet,
        r: inlet.gas().gas_constant(),
    };
    let u1 = state.velocity;
    let u_sonic = inlet.sonic_state()?.velocity;
    let choking_friction_parameter = line.friction_between(u1, u_sonic)?;
    if friction_parameter > choking_friction_parameter {
        return Err(GasError::FrictionChoking {
            friction_parameter,
            choking_friction_parameter,
        });
    }
    let (w1, w_sonic) = (u1.ln(), u_sonic.ln());
    let mut failure = None;
    // Friction accumulated from the inlet to exit velocity e^w, minus the target;
    // increasing in w when subsonic, decreasing when supersonic.
    let direction = if u1 <= u_sonic { 1.0 } else { -1.0 };
    let mut residual = |w: f64| match (line.friction_between(u1, w.exp()), line.slope(w.exp())) {
        (Ok(friction), Ok(slope)) => (
            direction * (friction - friction_parameter),
            direction * slope,
        ),
        (Err(error), _) | (_, Err(error)) => {
            failure = Some(error);
            (0.0, 1.0)
        }
    };
    let (lo, hi) = if direction > 0.0 {
        (w1, w_sonic)
    } else {
        (w_sonic, w1)
    };
    let w = newton_increasing("Fanno exit velocity", &mut residual, lo, hi, w1)?;
    if let Some(error) = failure {
        return Err(error);
    }
    let u = w.exp();
    let t = line.temperature(u)?;
    let density = state.mass_flux / u;
    exit_from_static(inlet, state, t, density * line.r * t, u)
}
