//! The vehicle's own guidance: take-off roll, climb-out, constant-dynamic-pressure climb at
//! full throttle, then speed hold.
//!
//! h_q(M) is the altitude at which q equals the guidance's dynamic pressure at the current
//! Mach number, p(h_q) = 2 q / (1.4 M²) ([`constant_q_altitude`]), and moving along it at
//! speed V takes dh_q/dt = 2 H_ρ (dV/dt)/V, H_ρ = −ρ/(dρ/dh), because ρ V²/2 stays constant.
//! The reference altitude h_ref is a smooth maximum of h_q and the climb-out floor (runway
//! plus climb-out height), so that the climb onto the path begins before it is reached
//! ([`reference_path`]). A flight-path command γ_c = asin((dh_ref/dt + (h_ref − h)/τ_h)/V),
//! limited to ± the largest flight-path angle ([`flight_path_command`]), is followed by asking
//! for dγ/dt = (γ_c − γ)/τ_γ; the lift that gives it becomes an angle-of-attack command by
//! inverting the C_L fit, limited to [α_min, α_max] ([`airborne_angle_of_attack`]), and α
//! follows it with the time constant τ_α and a rate limit ([`angle_of_attack_rate`]). On the
//! runway α stays at its minimum until the lift at the maximum α would carry the weight, then
//! rotates. The throttle demand is 1 + k_p (M_t − M) + I, limited to [0, 1], with
//! dI/dt = k_i (M_t − M) while it is not saturated ([`throttle`]): full throttle below the
//! target Mach number, then speed hold.

use super::aerodynamics::angle_of_attack_for_lift;
use super::VehicleError;
use crate::atmosphere::{self, ConstantQPoint};

/// Time constant of the altitude loop [s]: how fast an altitude error becomes a climb rate.
const ALTITUDE_TIME_CONSTANT: f64 = 5.0;
/// Time constant of the flight-path-angle loop [s].
const FLIGHT_PATH_TIME_CONSTANT: f64 = 1.0;
/// Time constant of the angle of attack following its command [s]; with τ_γ it makes the
/// flight-path loop critically damped: ζ = sqrt(τ_γ/τ_α)/2 = 1.
const ANGLE_OF_ATTACK_TIME_CONSTANT: f64 = 0.25;
/// Width of the blend of the climb-out floor into the constant-q path [m].
const JOIN_WIDTH: f64 = 300.0;
/// Throttle per Mach number of error [1/Mach].
const THROTTLE_PROPORTIONAL_GAIN: f64 = 5.0;
/// Throttle integral gain [1/(Mach s)].
const THROTTLE_INTEGRAL_GAIN: f64 = 0.5;

/// The guidance settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Guidance {
    /// Dynamic pressure of the constant-q climb [Pa].
    pub dynamic_pressure: f64,
    /// Mach number to accelerate to at full throttle and then hold.
    pub target_mach: f64,
    /// Lowest altitude flown after lift-off: runway plus climb-out height [m].
    pub floor_altitude: f64,
    /// Limit of the commanded flight-path angle, climb and descent [rad].
    pub max_flight_path_angle: f64,
    /// Angle-of-attack command range [rad].
    pub alpha_min: f64,
    pub alpha_max: f64,
    /// Largest rate of change of the angle of attack [rad/s].
    pub alpha_rate_max: f64,
}

/// The guidance phases.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(i32)]
pub enum Phase {
    TakeoffRoll = 0,
    ClimbOut = 1,
    ConstantQClimb = 2,
    SpeedHold = 3,
    Coasting = 4,
}

/// The throttle demand and the rate of its integral part.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThrottleCommand {
    pub throttle: f64,
    pub integral_rate: f64,
}

/// Throttle: full below the target Mach number, then speed hold (PI with anti-windup); zero,
/// with the integral held, when the vehicle is not `powered`.
pub fn throttle(g: &Guidance, mach: f64, throttle_integral: f64, powered: bool) -> ThrottleCommand {
    let mach_error = g.target_mach - mach;
    let throttle_demand = 1.0 + THROTTLE_PROPORTIONAL_GAIN * mach_error + throttle_integral;
    let throttle = if powered {
        throttle_demand.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let winding_up = (throttle_demand >= 1.0 && mach_error > 0.0)
        || (throttle_demand <= 0.0 && mach_error < 0.0);
    let integral_rate = if !powered || winding_up {
        0.0
    } else {
        THROTTLE_INTEGRAL_GAIN * mach_error
    };
    ThrottleCommand {
        throttle,
        integral_rate,
    }
}

/// The reference the altitude loop follows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferencePath {
    /// h_ref [m].
    pub altitude: f64,
    /// dh_ref/dt [m/s].
    pub climb_rate: f64,
    /// The climb-out is over: the reference lies on the constant-q path.
    pub on_constant_q_path: bool,
}

/// Reference altitude: the constant-q altitude `path`, not below the climb-out floor. A smooth
/// maximum of the floor and the path, floor + w ln(1 + exp((h_q − floor)/w)), so that the climb
/// onto the path begins before the path is reached; its slope, the logistic function, weighs
/// the path's climb rate 2 H_ρ (dV/dt)/V, with the acceleration `free_acceleration` and the
/// speed `turn_speed`.
pub fn reference_path(
    g: &Guidance,
    path: ConstantQPoint,
    free_acceleration: f64,
    turn_speed: f64,
) -> ReferencePath {
    let excess = (path.altitude - g.floor_altitude) / JOIN_WIDTH;
    let altitude =
        g.floor_altitude + JOIN_WIDTH * (excess.max(0.0) + (-excess.abs()).exp().ln_1p());
    let path_weight = 1.0 / (1.0 + (-excess).exp());
    // The climb-out ends two blend widths above the floor, where the reference is within
    // w ln(1 + e⁻²) ≈ 0.13 w of the path.
    ReferencePath {
        altitude,
        climb_rate: path_weight * 2.0 * path.density_scale_height * free_acceleration / turn_speed,
        on_constant_q_path: excess >= 2.0,
    }
}

/// γ_c = asin((dh_ref/dt + (h_ref − h)/τ_h)/V), limited to ± the largest flight-path angle.
pub fn flight_path_command(
    g: &Guidance,
    reference: &ReferencePath,
    altitude: f64,
    turn_speed: f64,
) -> f64 {
    let sin_limit = g.max_flight_path_angle.sin();
    let climb_demand =
        reference.climb_rate + (reference.altitude - altitude) / ALTITUDE_TIME_CONSTANT;
    (climb_demand / turn_speed)
        .clamp(-sin_limit, sin_limit)
        .asin()
}

/// dγ/dt asked for to follow the command: (γ_c − γ)/τ_γ.
pub fn turn_rate_demand(gamma_command: f64, gamma: f64) -> f64 {
    (gamma_command - gamma) / FLIGHT_PATH_TIME_CONSTANT
}

/// The angle-of-attack command that gives `lift_demand` [N] at `mach` with q S =
/// `force_scale` [N], inside [α_min, α_max]; below a dynamic pressure that carries anything
/// (q S ≤ 1 N) the nearer limit.
pub fn airborne_angle_of_attack(
    g: &Guidance,
    mach: f64,
    lift_demand: f64,
    force_scale: f64,
) -> f64 {
    if force_scale > 1.0 {
        angle_of_attack_for_lift(mach, lift_demand / force_scale, g.alpha_min, g.alpha_max)
    } else if lift_demand > 0.0 {
        g.alpha_max
    } else {
        g.alpha_min
    }
}

/// dα/dt: α follows its command with τ_α, rate-limited.
pub fn angle_of_attack_rate(g: &Guidance, command: f64, alpha: f64) -> f64 {
    ((command - alpha) / ANGLE_OF_ATTACK_TIME_CONSTANT).clamp(-g.alpha_rate_max, g.alpha_rate_max)
}

/// The point of the guidance's constant-dynamic-pressure path at `mach`
/// ([`atmosphere::constant_q_point`]).
pub fn constant_q_altitude(
    dynamic_pressure: f64,
    mach: f64,
    delta_isa: f64,
    guess: f64,
) -> Result<ConstantQPoint, VehicleError> {
    atmosphere::constant_q_point(dynamic_pressure, mach, delta_isa, guess)
        .map_err(VehicleError::ConstantQAltitude)
}
