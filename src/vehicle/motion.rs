//! Equations of motion of a point mass in the vertical plane over a spherical, non-rotating
//! Earth, thrust along the body axis at the angle of attack α to the velocity, r = R_E + h
//! (N. X. Vinh, *Flight Mechanics of High-Performance Aircraft*, Cambridge University Press,
//! 1993: the point-mass equations over a spherical non-rotating Earth, with thrust added at α):
//!
//! * m dV/dt = T cos α − D − m g sin γ
//! * m V dγ/dt = T sin α + L − m g cos γ + m V² cos γ / r
//! * dh/dt = V sin γ,  dx/dt = V cos γ R_E / r,  dm/dt = −ṁ_f
//! * g = g0 (R_E / r)², with g0 = 9.80665 m/s² and R_E = 6 356 766 m, the constants of the
//!   U.S. Standard Atmosphere 1976 ([`crate::atmosphere`]), so that gravity is the one the
//!   atmosphere's hydrostatic pressure was built with.
//!
//! Air data come from [`atmosphere::at_geometric_altitude`]: q = ρ V²/2 and M = V / a with the
//! standard's speed of sound. On the runway (take-off roll) h and γ are held, the runway
//! carries N = m g − m V²/r − L − T sin α and rolling resistance μ N opposes the motion, with
//! μ = 0.03 (dry concrete, brakes off: D. P. Raymer, *Aircraft Design: A Conceptual
//! Approach*, AIAA, take-off analysis, typical rolling-resistance coefficients).

use super::aerodynamics::{aero_coefficients, AeroCoefficients};
use super::guidance::{self, constant_q_altitude, Guidance};
use super::VehicleError;
use crate::atmosphere::{self, AtmosphereState, EARTH_RADIUS, STANDARD_GRAVITY};
use serde::{Deserialize, Serialize};

/// Rolling-resistance coefficient of the take-off roll (Raymer: dry concrete, brakes off).
const ROLLING_RESISTANCE: f64 = 0.03;
/// Below this speed the flight-path rate uses it instead (dγ/dt is singular at V = 0) [m/s].
const TURN_SPEED_MIN: f64 = 1.0;

const STATE_SIZE: usize = 7;

/// Gravity at geometric altitude `altitude` [m/s²] (inverse square from the standard's g0).
pub fn gravity(altitude: f64) -> f64 {
    let ratio = EARTH_RADIUS / (EARTH_RADIUS + altitude);
    STANDARD_GRAVITY * ratio * ratio
}

/// The air at the vehicle.
#[derive(Clone, Copy, Debug)]
pub struct AirData {
    pub air: AtmosphereState,
    pub mach: f64,
    pub dynamic_pressure: f64,
}

/// The air at `altitude` [m] on a day `delta_isa` [K] off standard, seen at `velocity` [m/s].
pub fn air_data(velocity: f64, altitude: f64, delta_isa: f64) -> Result<AirData, VehicleError> {
    let air = atmosphere::at_geometric_altitude(altitude, delta_isa)
        .map_err(VehicleError::OutsideAtmosphere)?;
    Ok(AirData {
        air,
        mach: velocity / air.speed_of_sound,
        dynamic_pressure: 0.5 * air.density * velocity * velocity,
    })
}

/// The vehicle and its surroundings (the tunable ones may change between steps).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VehicleParameters {
    /// Aerodynamic reference area S [m²].
    pub reference_area: f64,
    /// Take-off mass, fuel included [kg].
    pub takeoff_mass: f64,
    /// Mass without fuel [kg].
    pub dry_mass: f64,
    /// Factor on the drag of the aerodynamic model.
    pub drag_factor: f64,
    /// Ambient temperature offset from the standard day [K].
    pub delta_isa: f64,
    /// Geometric altitude of the runway [m].
    pub runway_altitude: f64,
    /// Longest integration sub-step [s].
    pub max_step: f64,
    pub guidance: Guidance,
}

/// Thrust [N] and fuel flow [kg/s] of all engines together, held over a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Propulsion {
    pub thrust: f64,
    pub fuel_flow: f64,
}

/// The integrated states (also used for their time derivatives).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FlightState {
    /// V [m/s]
    pub velocity: f64,
    /// γ [rad]
    pub flight_path_angle: f64,
    /// h [m]
    pub altitude: f64,
    /// x [m]
    pub downrange: f64,
    /// m [kg]
    pub mass: f64,
    /// α [rad]
    pub angle_of_attack: f64,
    /// I, the integral part of the throttle demand [1]
    pub throttle_integral: f64,
}

impl FlightState {
    fn to_array(self) -> [f64; STATE_SIZE] {
        [
            self.velocity,
            self.flight_path_angle,
            self.altitude,
            self.downrange,
            self.mass,
            self.angle_of_attack,
            self.throttle_integral,
        ]
    }

    fn from_array(a: [f64; STATE_SIZE]) -> Self {
        FlightState {
            velocity: a[0],
            flight_path_angle: a[1],
            altitude: a[2],
            downrange: a[3],
            mass: a[4],
            angle_of_attack: a[5],
            throttle_integral: a[6],
        }
    }

    /// self + Σ weight · rate.
    pub fn plus(self, terms: &[(f64, FlightState)]) -> Self {
        let mut out = self.to_array();
        for (weight, rate) in terms {
            for (o, r) in out.iter_mut().zip(rate.to_array()) {
                *o += weight * r;
            }
        }
        FlightState::from_array(out)
    }
}

/// What the right-hand side finds at one state; the outputs are read from it.
#[derive(Clone, Copy, Debug)]
pub struct Evaluation {
    pub air: AirData,
    pub aero: AeroCoefficients,
    pub lift: f64,
    pub drag: f64,
    pub thrust: f64,
    pub throttle: f64,
    pub reference_altitude: f64,
    pub on_constant_q_path: bool,
    /// What the runway carries (m g − m V²/r − L − T sin α) [N].
    pub runway_load: f64,
    pub rates: FlightState,
}

/// Right-hand side of the equations of motion with the guidance laws; `propulsion` is None
/// once the fuel is gone.
pub fn evaluate(
    s: &FlightState,
    on_ground: bool,
    p: &VehicleParameters,
    propulsion: Option<Propulsion>,
) -> Result<Evaluation, VehicleError> {
    let g = &p.guidance;
    let air = air_data(s.velocity, s.altitude, p.delta_isa)?;
    let mach = air.mach;
    let aero = aero_coefficients(mach, s.angle_of_attack);
    let force_scale = air.dynamic_pressure * p.reference_area;
    let lift = force_scale * aero.lift;
    let drag = p.drag_factor * force_scale * aero.drag;
    let thrust = propulsion.map_or(0.0, |pr| pr.thrust);
    let fuel_flow = propulsion.map_or(0.0, |pr| pr.fuel_flow);
    let (v, gamma, m, alpha) = (s.velocity, s.flight_path_angle, s.mass, s.angle_of_attack);
    let radius = EARTH_RADIUS + s.altitude;
    let weight = m * gravity(s.altitude);
    let centrifugal = m * v * v / radius;
    let turn_speed = v.max(TURN_SPEED_MIN);
    let free_acceleration = (thrust * alpha.cos() - drag) / m - weight / m * gamma.sin();

    let throttle = guidance::throttle(g, mach, s.throttle_integral, propulsion.is_some());
    let path = constant_q_altitude(g.dynamic_pressure, mach, p.delta_isa, s.altitude)?;
    let reference = guidance::reference_path(g, path, free_acceleration, turn_speed);

    let runway_load = weight - centrifugal - lift - thrust * alpha.sin();
    let (acceleration, turn_rate, climb_rate, alpha_command) = if on_ground {
        let friction = ROLLING_RESISTANCE * runway_load.max(0.0);
        let mut acceleration = (thrust * alpha.cos() - drag - friction) / m;
        if v <= 0.0 && acceleration < 0.0 {
            acceleration = 0.0; // standing on the runway
        }
        // Rotate once the lift at the largest angle of attack would carry the weight.
        let lift_at_rotation =
            force_scale * aero_coefficients(mach, g.alpha_max).lift + thrust * g.alpha_max.sin();
        let rotate = lift_at_rotation >= weight - centrifugal;
        let command = if rotate { g.alpha_max } else { g.alpha_min };
        (acceleration, 0.0, 0.0, command)
    } else {
        let turn_rate = (thrust * alpha.sin() + lift - weight * gamma.cos()) / (m * turn_speed)
            + v * gamma.cos() / radius;
        let gamma_command = guidance::flight_path_command(g, &reference, s.altitude, turn_speed);
        let turn_demand = guidance::turn_rate_demand(gamma_command, gamma);
        let lift_demand = m * turn_speed * turn_demand + (weight - centrifugal) * gamma.cos()
            - thrust * alpha.sin();
        let command = guidance::airborne_angle_of_attack(g, mach, lift_demand, force_scale);
        (free_acceleration, turn_rate, v * gamma.sin(), command)
    };
    let alpha_rate = guidance::angle_of_attack_rate(g, alpha_command, alpha);
    let ground_speed = v * if on_ground { 1.0 } else { gamma.cos() };

    Ok(Evaluation {
        air,
        aero,
        lift,
        drag,
        thrust,
        throttle: throttle.throttle,
        reference_altitude: reference.altitude,
        on_constant_q_path: reference.on_constant_q_path,
        runway_load,
        rates: FlightState {
            velocity: acceleration,
            flight_path_angle: turn_rate,
            altitude: climb_rate,
            downrange: ground_speed * EARTH_RADIUS / radius,
            mass: -fuel_flow,
            angle_of_attack: alpha_rate,
            throttle_integral: throttle.integral_rate,
        },
    })
}
