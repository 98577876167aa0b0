//! `HypersonicVehicle`: a point-mass hypersonic vehicle in the vertical plane with its own
//! guidance, the trajectory side of a co-simulation with the TBCC engine FMU.
//!
//! # Equations of motion
//! Point mass over a spherical, non-rotating Earth, thrust along the body axis at the angle of
//! attack α to the velocity, r = R_E + h (N. X. Vinh, *Flight Mechanics of High-Performance
//! Aircraft*, Cambridge University Press, 1993: the point-mass equations over a spherical
//! non-rotating Earth, with thrust added at α):
//!
//! * m dV/dt = T cos α − D − m g sin γ
//! * m V dγ/dt = T sin α + L − m g cos γ + m V² cos γ / r
//! * dh/dt = V sin γ,  dx/dt = V cos γ R_E / r,  dm/dt = −n ṁ_f (n engines)
//! * g = g0 (R_E / r)², with g0 = 9.80665 m/s² and R_E = 6 356 766 m, the constants of the
//!   U.S. Standard Atmosphere 1976 ([`crate::atmosphere`]), so that gravity is the one the
//!   atmosphere's hydrostatic pressure was built with.
//!
//! Air data come from [`atmosphere::at_geometric_altitude`]: q = ρ V²/2 and M = V / a with the
//! standard's speed of sound. The states (V, γ, h, x, m, α and the throttle integrator) are
//! integrated with the classical fourth-order Runge-Kutta method in equal sub-steps no longer
//! than `solver.maxStep`; the engine inputs are held over a communication step, so the fuel
//! flow is constant in it and the moment the tank runs dry is found exactly.
//!
//! On the runway (take-off roll) h and γ are held, the runway carries
//! N = m g − m V²/r − L − T sin α and rolling resistance μ N opposes the motion, with
//! μ = 0.03 (dry concrete, brakes off: D. P. Raymer, *Aircraft Design: A Conceptual
//! Approach*, AIAA, take-off analysis, typical rolling-resistance coefficients). The vehicle
//! lifts off when N would become negative.
//!
//! # Aerodynamics
//! The NASA Langley winged-cone generic hypersonic vehicle (J. D. Shaughnessy, S. Z. Pinckney,
//! J. D. McMinn, C. I. Cruz, M.-L. Kelley, *Hypersonic Vehicle Simulation Model: Winged-Cone
//! Configuration*, NASA TM-102610, 1990), basic vehicle without control deflections, in the
//! polynomial fits of S. Keshmiri, R. Colgren, M. Mirmirani, *Development of an Aerodynamic
//! Database for a Generic Hypersonic Air Vehicle*, AIAA 2005-6257: C_L and C_D as sums of
//! 1, M, α, αM, M², α², (αM)², M³, α³, M⁴, α⁴, M⁵, α⁵ with α in degrees, referred to the
//! winged-cone's reference area of 3603 ft² (334.73 m²). The fits are evaluated only inside
//! Mach 0.3-6 and α 0-15°, where they are physical (C_D > 0 and rising with α, dC_L/dα > 0;
//! `tests/vehicle_model.rs` checks this on a grid); Mach below 0.3 uses the Mach 0.3
//! coefficients and Mach above 6 the Mach 6 ones, with a warning, and the guidance keeps α
//! inside 0-15°.
//!
//! # Guidance
//! h_q(M) is the altitude at which q equals `guidance.dynamicPressure` at the current Mach
//! number, p(h_q) = 2 q / (1.4 M²), and moving along it at speed V takes
//! dh_q/dt = 2 H_ρ (dV/dt)/V, H_ρ = −ρ/(dρ/dh), because ρ V²/2 stays constant. The reference
//! altitude h_ref is a smooth maximum of h_q and the climb-out floor (runway plus
//! `guidance.climbOutHeight`), so that the climb onto the path begins before it is reached.
//! A flight-path command γ_c = asin((dh_ref/dt + (h_ref − h)/τ_h)/V), limited to
//! ±`guidance.maxFlightPathAngle`, is followed by asking for dγ/dt = (γ_c − γ)/τ_γ; the lift
//! that gives it becomes an angle-of-attack command by inverting the C_L fit, limited to
//! [`guidance.alphaMin`, `guidance.alphaMax`], and α follows it with the time constant τ_α
//! and the rate limit `guidance.alphaRateMax`. On the runway α stays at its minimum until the
//! lift at the maximum α would carry the weight, then rotates. The throttle demand is
//! 1 + k_p (M_t − M) + I, limited to [0, 1], with dI/dt = k_i (M_t − M) while it is not
//! saturated: full throttle below the target Mach number, then speed hold.
//!
//! When the fuel is gone the thrust and fuel-flow inputs are ignored, a warning is logged
//! once and the vehicle coasts under the same guidance. A step that would take the vehicle
//! out of the atmosphere model (above 86 km) returns Discard and leaves it as it was.
//! docs/vehicle.md gives the constants and the valid ranges.

use super::units;
use crate::atmosphere::{
    self, AtmosphereState, AIR_GAS_CONSTANT, EARTH_RADIUS, GEOMETRIC_ALTITUDE_MAX,
    GEOMETRIC_ALTITUDE_MIN, HEAT_CAPACITY_RATIO, STANDARD_GRAVITY,
};
use crate::fmi::{
    Context, DefaultExperiment, FmuModel, Logger, ModelError, ModelInfo, Status, Unit, Values,
    Variable,
};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

const DEGREE: f64 = PI / 180.0;

/// A variable with a lower bound only (its upper bound is not guaranteed by the model).
fn at_least(variable: Variable, min: f64) -> Variable {
    Variable {
        min: Some(min),
        ..variable
    }
}

/// The outputs that follow from the integrated states and the parameters alone depend on no
/// input: the engine's thrust and fuel flow act on the states only through the integration.
const NO_INPUT: [Var; 0] = [];

/// The most Runge-Kutta sub-steps one communication step may take (named in
/// `solver.maxStep`'s description): it bounds the time fmi2DoStep takes.
pub const MAX_SUB_STEPS: u32 = 10_000;

crate::variable_table! {
    /// The HypersonicVehicle variables; the value reference is the position.
    pub enum Var {
        EngineThrust => Variable::real("engine.thrust", "Installed thrust of one engine (negative when installation drag exceeds it)").input(0.0).range(-5.0e5, 2.0e6).unit("N").display_unit("kN"),
        EngineFuelFlow => Variable::real("engine.fuelFlow", "Fuel flow of one engine").input(0.0).range(0.0, 50.0).unit("kg/s"),
        EngineCount => Variable::integer("engine.count", "Number of engines").parameter(2).range(1.0, 8.0),
        ReferenceArea => Variable::real("vehicle.referenceArea", "Aerodynamic reference (wing) area; default: winged-cone, NASA TM-102610").parameter(334.73).range(1.0, 2000.0).unit("m2").display_unit("ft2"),
        TakeoffMass => Variable::real("vehicle.takeoffMass", "Take-off mass, fuel included; default: winged-cone, NASA TM-102610").parameter(136_078.0).range(1000.0, 1.0e6).unit("kg").display_unit("lbm"),
        FuelMass => Variable::real("vehicle.fuelMass", "Fuel mass at take-off").parameter(33_000.0).range(0.0, 1.0e6).unit("kg").display_unit("lbm"),
        DragFactor => Variable::real("aero.dragFactor", "Factor on the drag of the aerodynamic model").tunable_parameter(1.0).range(0.0, 3.0).unit("1"),
        DeltaIsa => Variable::real("atmosphere.deltaISA", "Ambient temperature offset from the standard day").parameter(0.0).range(-50.0, 50.0).unit("K"),
        RunwayAltitude => Variable::real("runway.altitude", "Geometric altitude of the runway (the ground)").parameter(100.0).range(0.0, 5000.0).unit("m").display_unit("ft"),
        InitialMach => Variable::real("initial.Mach", "Mach number at the start").parameter(0.3).range(0.0, 6.0).unit("1"),
        InitialAltitude => Variable::real("initial.altitude", "Geometric altitude at the start; equal to runway.altitude: on the runway").parameter(100.0).range(0.0, 40_000.0).unit("m").display_unit("ft"),
        InitialFlightPathAngle => Variable::real("initial.flightPathAngle", "Flight-path angle at the start (airborne starts only)").parameter(0.0).range(-0.5 * PI, 0.5 * PI).unit("rad").display_unit("deg"),
        GuidanceDynamicPressure => Variable::real("guidance.dynamicPressure", "Dynamic pressure of the constant-q climb").tunable_parameter(50_000.0).range(5_000.0, 150_000.0).unit("Pa").display_unit("kPa"),
        GuidanceTargetMach => Variable::real("guidance.targetMach", "Mach number to accelerate to at full throttle and then hold").tunable_parameter(4.5).range(0.5, 6.0).unit("1"),
        GuidanceClimbOutHeight => Variable::real("guidance.climbOutHeight", "Lowest height above the runway the guidance flies at after lift-off").parameter(500.0).range(0.0, 5000.0).unit("m").display_unit("ft"),
        GuidanceMaxFlightPathAngle => Variable::real("guidance.maxFlightPathAngle", "Limit of the commanded flight-path angle (climb and descent)").parameter(45.0 * DEGREE).range(DEGREE, 60.0 * DEGREE).unit("rad").display_unit("deg"),
        GuidanceAlphaMin => Variable::real("guidance.alphaMin", "Smallest angle of attack the guidance commands").parameter(0.0).range(0.0, 15.0 * DEGREE).unit("rad").display_unit("deg"),
        GuidanceAlphaMax => Variable::real("guidance.alphaMax", "Largest angle of attack the guidance commands").parameter(12.0 * DEGREE).range(0.0, 15.0 * DEGREE).unit("rad").display_unit("deg"),
        GuidanceAlphaRateMax => Variable::real("guidance.alphaRateMax", "Largest rate of change of the angle of attack").parameter(3.0 * DEGREE).range(0.1 * DEGREE, 20.0 * DEGREE).unit("rad/s").display_unit("deg/s"),
        SolverMaxStep => Variable::real("solver.maxStep", "Longest Runge-Kutta sub-step inside a communication step; a communication step holds at most 10000 of them (fmi2DoStep refuses a longer step with fmi2Error)").parameter(0.01).range(1.0e-4, 0.1).unit("s"),
        FlightMach => at_least(Variable::real("flight.Mach", "Flight Mach number").output().unit("1"), 0.0).depends_on_inputs(NO_INPUT),
        FlightAltitude => Variable::real("flight.altitude", "Geometric flight altitude above sea level").output().range(0.0, GEOMETRIC_ALTITUDE_MAX).unit("m").display_unit("ft").depends_on_inputs(NO_INPUT),
        FlightDeltaIsa => Variable::real("flight.deltaISA", "Ambient temperature offset from the standard day (the parameter, for the engine)").output().range(-50.0, 50.0).unit("K").depends_on([Var::DeltaIsa]),
        ControlThrottle => Variable::real("control.throttle", "Throttle demand to the engines").output().range(0.0, 1.0).unit("1").depends_on_inputs(NO_INPUT),
        FlightVelocity => at_least(Variable::real("flight.velocity", "Flight speed relative to the air").output().unit("m/s"), 0.0).depends_on_inputs(NO_INPUT),
        FlightPathAngle => Variable::real("flight.flightPathAngle", "Flight-path angle (velocity above the local horizontal)").output().range(-PI, PI).unit("rad").display_unit("deg").depends_on_inputs(NO_INPUT),
        FlightAngleOfAttack => Variable::real("flight.angleOfAttack", "Angle of attack").output().range(0.0, 15.0 * DEGREE).unit("rad").display_unit("deg").depends_on_inputs(NO_INPUT),
        FlightDynamicPressure => at_least(Variable::real("flight.dynamicPressure", "Dynamic pressure").output().unit("Pa").display_unit("kPa"), 0.0).depends_on_inputs(NO_INPUT),
        FlightDownrange => Variable::real("flight.downrange", "Distance flown over the ground (sea-level arc)").output().unit("m").display_unit("km").depends_on_inputs(NO_INPUT),
        AeroLift => Variable::real("aero.lift", "Aerodynamic lift").output().unit("N").display_unit("kN").depends_on_inputs(NO_INPUT),
        AeroDrag => at_least(Variable::real("aero.drag", "Aerodynamic drag").output().unit("N").display_unit("kN"), 0.0).depends_on_inputs(NO_INPUT),
        AeroLiftCoefficient => Variable::real("aero.CL", "Lift coefficient").output().range(-0.2, 0.4).unit("1").depends_on_inputs(NO_INPUT),
        AeroDragCoefficient => Variable::real("aero.CD", "Drag coefficient (before aero.dragFactor)").output().range(0.0, 0.25).unit("1").depends_on_inputs(NO_INPUT),
        PropulsionThrust => Variable::real("propulsion.thrust", "Installed thrust of all engines (zero once the fuel is gone)").output().range(-4.0e6, 1.6e7).unit("N").display_unit("kN").depends_on_inputs([Var::EngineThrust]),
        VehicleMass => Variable::real("vehicle.mass", "Vehicle mass").output().range(0.0, 1.0e6).unit("kg").display_unit("lbm").depends_on_inputs(NO_INPUT),
        VehicleFuelBurned => Variable::real("vehicle.fuelBurned", "Fuel burned since the start").output().range(0.0, 1.0e6).unit("kg").display_unit("lbm").depends_on_inputs(NO_INPUT),
        VehicleFuelRemaining => Variable::real("vehicle.fuelRemaining", "Fuel left in the tanks").output().range(0.0, 1.0e6).unit("kg").display_unit("lbm").depends_on_inputs(NO_INPUT),
        GuidanceAltitudeCommand => Variable::real("guidance.altitudeCommand", "Reference altitude of the guidance (constant-q altitude or climb-out floor)").output().range(GEOMETRIC_ALTITUDE_MIN, GEOMETRIC_ALTITUDE_MAX).unit("m").display_unit("ft").depends_on_inputs(NO_INPUT),
        GuidancePhase => Variable::integer("guidance.phase", "0 take-off roll, 1 climb-out, 2 constant-q climb at full throttle, 3 speed hold, 4 coasting without fuel").output().range(0.0, 4.0).depends_on_inputs(NO_INPUT),
    }
}

/// Rolling-resistance coefficient of the take-off roll (Raymer: dry concrete, brakes off).
const ROLLING_RESISTANCE: f64 = 0.03;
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
/// Below this speed the flight-path rate uses it instead (dγ/dt is singular at V = 0) [m/s].
const TURN_SPEED_MIN: f64 = 1.0;
/// Lowest Mach number at which the aerodynamic fits are evaluated (held below).
const AERO_MACH_MIN: f64 = 0.3;
/// Highest Mach number at which the aerodynamic fits are evaluated (held above, with a
/// warning: also the end of the model's valid range).
const AERO_MACH_MAX: f64 = 6.0;
/// Angle-of-attack range in which the aerodynamic fits are evaluated [deg].
const AERO_ALPHA_MIN_DEG: f64 = 0.0;
const AERO_ALPHA_MAX_DEG: f64 = 15.0;

/// Winged-cone basic-vehicle fits (Keshmiri, Colgren & Mirmirani, AIAA 2005-6257), on the
/// basis of [`fit_basis`].
const LIFT_FIT: [f64; 13] = [
    -8.19e-2, 4.70e-2, 1.86e-2, -4.73e-4, -9.19e-3, -1.52e-4, 5.99e-7, 7.74e-4, 4.08e-6, -2.93e-5,
    -3.91e-7, 4.12e-7, 1.30e-8,
];
const DRAG_FIT: [f64; 13] = [
    8.717e-2, -3.307e-2, 3.179e-3, -1.250e-4, 5.036e-3, -1.100e-3, 1.405e-7, -3.658e-4, 3.175e-4,
    1.274e-5, -2.985e-5, -1.705e-7, 9.766e-7,
];

/// The fits' terms 1, M, α, αM, M², α², (αM)², M³, α³, M⁴, α⁴, M⁵, α⁵ (α in degrees) and
/// their derivatives with respect to α.
fn fit_basis(mach: f64, alpha_deg: f64) -> ([f64; 13], [f64; 13]) {
    let (m, a) = (mach, alpha_deg);
    let (m2, a2) = (m * m, a * a);
    let (m3, a3) = (m2 * m, a2 * a);
    let terms = [
        1.0,
        m,
        a,
        a * m,
        m2,
        a2,
        a2 * m2,
        m3,
        a3,
        m2 * m2,
        a2 * a2,
        m3 * m2,
        a3 * a2,
    ];
    let slopes = [
        0.0,
        0.0,
        1.0,
        m,
        0.0,
        2.0 * a,
        2.0 * a * m2,
        0.0,
        3.0 * a2,
        0.0,
        4.0 * a3,
        0.0,
        5.0 * a2 * a2,
    ];
    (terms, slopes)
}

fn dot(a: &[f64; 13], b: &[f64; 13]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Aerodynamic coefficients at one flight condition.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AeroCoefficients {
    pub lift: f64,
    pub drag: f64,
    /// dC_L/dα [1/rad].
    pub lift_slope: f64,
}

/// Winged-cone lift and drag coefficients at `mach` and `angle_of_attack` [rad], both
/// clamped to the range where the fits are used (Mach 0.3-6, α 0-15°).
pub fn aero_coefficients(mach: f64, angle_of_attack: f64) -> AeroCoefficients {
    let mach = mach.clamp(AERO_MACH_MIN, AERO_MACH_MAX);
    let alpha_deg = (angle_of_attack / DEGREE).clamp(AERO_ALPHA_MIN_DEG, AERO_ALPHA_MAX_DEG);
    let (terms, slopes) = fit_basis(mach, alpha_deg);
    AeroCoefficients {
        lift: dot(&LIFT_FIT, &terms),
        drag: dot(&DRAG_FIT, &terms),
        lift_slope: dot(&LIFT_FIT, &slopes) / DEGREE,
    }
}

/// The angle of attack in [low, high] whose lift coefficient is `lift` at `mach`, or the
/// nearer limit when it is out of reach (C_L rises monotonically with α in the fits' range).
pub fn angle_of_attack_for_lift(mach: f64, lift: f64, low: f64, high: f64) -> f64 {
    let (mut lo, mut hi) = (low, high);
    if lift <= aero_coefficients(mach, lo).lift {
        return lo;
    }
    if lift >= aero_coefficients(mach, hi).lift {
        return hi;
    }
    // Newton steps kept inside the bracket, bisection when one would leave it.
    let mut alpha = 0.5 * (lo + hi);
    for _ in 0..60 {
        let c = aero_coefficients(mach, alpha);
        let residual = c.lift - lift;
        if residual > 0.0 {
            hi = alpha;
        } else {
            lo = alpha;
        }
        let newton = alpha - residual / c.lift_slope;
        let next = if newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
        if (next - alpha).abs() < 1e-12 {
            return next;
        }
        alpha = next;
    }
    alpha
}

/// Gravity at geometric altitude `altitude` [m/s²] (inverse square from the standard's g0).
pub fn gravity(altitude: f64) -> f64 {
    let ratio = EARTH_RADIUS / (EARTH_RADIUS + altitude);
    STANDARD_GRAVITY * ratio * ratio
}

/// The air at the vehicle.
#[derive(Clone, Copy, Debug)]
struct AirData {
    air: AtmosphereState,
    mach: f64,
    dynamic_pressure: f64,
}

fn air_data(velocity: f64, altitude: f64, delta_isa: f64) -> Result<AirData, ModelError> {
    let air = atmosphere::at_geometric_altitude(altitude, delta_isa)
        .map_err(|e| ModelError::discard(format!("the vehicle left the atmosphere model: {e}")))?;
    Ok(AirData {
        air,
        mach: velocity / air.speed_of_sound,
        dynamic_pressure: 0.5 * air.density * velocity * velocity,
    })
}

/// The standard day's pressure [Pa] and temperature [K] at `altitude` (a temperature
/// offset leaves the pressure unchanged).
fn standard_day(altitude: f64) -> Result<(f64, f64), ModelError> {
    atmosphere::at_geometric_altitude(altitude, 0.0)
        .map(|s| (s.pressure, s.temperature))
        .map_err(|e| ModelError::error(format!("constant-q altitude: {e}")))
}

/// A point of the constant-dynamic-pressure path.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConstantQPoint {
    /// Geometric altitude where q has the wanted value at the Mach number [m].
    pub altitude: f64,
    /// Density scale height there, −ρ/(dρ/dh) [m]: moving along the path at speed V,
    /// dh/dt = 2 H_ρ (dV/dt)/V keeps ρ V²/2 constant.
    pub density_scale_height: f64,
}

/// The altitude where the dynamic pressure at `mach` is `dynamic_pressure` [Pa] on a day
/// `delta_isa` [K] off standard, clamped to the atmosphere's range (with a zero scale height
/// at the clamps): p(h) = 2 q / (1.4 M²), solved by Newton steps on ln p from `guess` with
/// the hydrostatic dp/dh = −p/H_p, H_p = R T_std / g. The density scale height follows from
/// ρ = p/(R T): 1/H_ρ = 1/H_p + (dT/dh)/T, with dT/dh over the next 10 m.
pub fn constant_q_altitude(
    dynamic_pressure: f64,
    mach: f64,
    delta_isa: f64,
    guess: f64,
) -> Result<ConstantQPoint, ModelError> {
    let mach = mach.max(1e-3);
    let target = 2.0 * dynamic_pressure / (HEAT_CAPACITY_RATIO * mach * mach);
    for (bound, beyond) in [
        (
            GEOMETRIC_ALTITUDE_MIN,
            target >= standard_day(GEOMETRIC_ALTITUDE_MIN)?.0,
        ),
        (
            GEOMETRIC_ALTITUDE_MAX,
            target <= standard_day(GEOMETRIC_ALTITUDE_MAX)?.0,
        ),
    ] {
        if beyond {
            return Ok(ConstantQPoint {
                altitude: bound,
                density_scale_height: 0.0,
            });
        }
    }
    let mut altitude = guess.clamp(GEOMETRIC_ALTITUDE_MIN, GEOMETRIC_ALTITUDE_MAX);
    // Exact in one step in the isothermal layers; a few steps in the others.
    for _ in 0..30 {
        let (pressure, temperature) = standard_day(altitude)?;
        let step = pressure_scale_height(altitude, temperature) * (pressure / target).ln();
        altitude = (altitude + step).clamp(GEOMETRIC_ALTITUDE_MIN, GEOMETRIC_ALTITUDE_MAX);
        if step.abs() < 1e-4 {
            break;
        }
    }
    let (_, temperature) = standard_day(altitude)?;
    let delta = if altitude + 10.0 <= GEOMETRIC_ALTITUDE_MAX {
        10.0
    } else {
        -10.0
    };
    let lapse = (standard_day(altitude + delta)?.1 - temperature) / delta;
    let inverse =
        1.0 / pressure_scale_height(altitude, temperature) + lapse / (temperature + delta_isa);
    Ok(ConstantQPoint {
        altitude,
        density_scale_height: 1.0 / inverse,
    })
}

fn pressure_scale_height(altitude: f64, standard_temperature: f64) -> f64 {
    AIR_GAS_CONSTANT * standard_temperature / gravity(altitude)
}

/// The parameters, read from the value store at every step (the tunable ones may change).
#[derive(Clone, Copy, Debug)]
struct Parameters {
    engine_count: f64,
    reference_area: f64,
    takeoff_mass: f64,
    dry_mass: f64,
    drag_factor: f64,
    delta_isa: f64,
    runway_altitude: f64,
    max_step: f64,
    guidance: Guidance,
}

#[derive(Clone, Copy, Debug)]
struct Guidance {
    dynamic_pressure: f64,
    target_mach: f64,
    floor_altitude: f64,
    max_flight_path_angle: f64,
    alpha_min: f64,
    alpha_max: f64,
    alpha_rate_max: f64,
}

impl Parameters {
    fn read(values: &Values) -> Result<Self, ModelError> {
        let takeoff_mass = values.real(Var::TakeoffMass);
        let fuel_mass = values.real(Var::FuelMass);
        if fuel_mass >= takeoff_mass {
            return Err(ModelError::error(format!(
                "vehicle.fuelMass = {fuel_mass} kg must be less than vehicle.takeoffMass = \
                 {takeoff_mass} kg"
            )));
        }
        let guidance = Guidance {
            dynamic_pressure: values.real(Var::GuidanceDynamicPressure),
            target_mach: values.real(Var::GuidanceTargetMach),
            floor_altitude: values.real(Var::RunwayAltitude)
                + values.real(Var::GuidanceClimbOutHeight),
            max_flight_path_angle: values.real(Var::GuidanceMaxFlightPathAngle),
            alpha_min: values.real(Var::GuidanceAlphaMin),
            alpha_max: values.real(Var::GuidanceAlphaMax),
            alpha_rate_max: values.real(Var::GuidanceAlphaRateMax),
        };
        if guidance.alpha_min > guidance.alpha_max {
            return Err(ModelError::error(format!(
                "guidance.alphaMin = {} rad must not exceed guidance.alphaMax = {} rad",
                guidance.alpha_min, guidance.alpha_max
            )));
        }
        Ok(Parameters {
            engine_count: f64::from(values.integer(Var::EngineCount)),
            reference_area: values.real(Var::ReferenceArea),
            takeoff_mass,
            dry_mass: takeoff_mass - fuel_mass,
            drag_factor: values.real(Var::DragFactor),
            delta_isa: values.real(Var::DeltaIsa),
            runway_altitude: values.real(Var::RunwayAltitude),
            max_step: values.real(Var::SolverMaxStep),
            guidance,
        })
    }
}

/// Thrust [N] and fuel flow [kg/s] of all engines together, held over a communication step.
#[derive(Clone, Copy, Debug)]
struct Propulsion {
    thrust: f64,
    fuel_flow: f64,
}

const STATE_SIZE: usize = 7;

/// The integrated states (also used for their time derivatives).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
struct FlightState {
    /// V [m/s]
    velocity: f64,
    /// γ [rad]
    flight_path_angle: f64,
    /// h [m]
    altitude: f64,
    /// x [m]
    downrange: f64,
    /// m [kg]
    mass: f64,
    /// α [rad]
    angle_of_attack: f64,
    /// I, the integral part of the throttle demand [1]
    throttle_integral: f64,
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
    fn plus(self, terms: &[(f64, FlightState)]) -> Self {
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
struct Evaluation {
    air: AirData,
    aero: AeroCoefficients,
    lift: f64,
    drag: f64,
    thrust: f64,
    throttle: f64,
    reference_altitude: f64,
    on_constant_q_path: bool,
    /// What the runway carries (m g − m V²/r − L − T sin α) [N].
    runway_load: f64,
    rates: FlightState,
}

/// The guidance phases reported in `guidance.phase`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(i32)]
pub enum Phase {
    TakeoffRoll = 0,
    ClimbOut = 1,
    ConstantQClimb = 2,
    SpeedHold = 3,
    Coasting = 4,
}

/// Right-hand side of the equations of motion with the guidance laws; `propulsion` is None
/// once the fuel is gone.
fn evaluate_state(
    s: &FlightState,
    on_ground: bool,
    p: &Parameters,
    propulsion: Option<Propulsion>,
) -> Result<Evaluation, ModelError> {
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

    // Throttle: full below the target Mach number, then speed hold (PI with anti-windup).
    let mach_error = g.target_mach - mach;
    let throttle_demand = 1.0 + THROTTLE_PROPORTIONAL_GAIN * mach_error + s.throttle_integral;
    let throttle = if propulsion.is_some() {
        throttle_demand.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let winding_up = (throttle_demand >= 1.0 && mach_error > 0.0)
        || (throttle_demand <= 0.0 && mach_error < 0.0);
    let throttle_integral_rate = if propulsion.is_none() || winding_up {
        0.0
    } else {
        THROTTLE_INTEGRAL_GAIN * mach_error
    };

    // Reference altitude: the constant-q altitude, not below the climb-out floor.
    let path = constant_q_altitude(g.dynamic_pressure, mach, p.delta_isa, s.altitude)?;
    // A smooth maximum of the floor and the path, floor + w ln(1 + exp((h_q − floor)/w)), so
    // that the climb onto the path begins before the path is reached; its slope, the
    // logistic function, weighs the path's climb rate 2 H_ρ (dV/dt)/V.
    let excess = (path.altitude - g.floor_altitude) / JOIN_WIDTH;
    let reference_altitude =
        g.floor_altitude + JOIN_WIDTH * (excess.max(0.0) + (-excess.abs()).exp().ln_1p());
    let path_weight = 1.0 / (1.0 + (-excess).exp());
    // The climb-out ends two blend widths above the floor, where the reference is within
    // w ln(1 + e⁻²) ≈ 0.13 w of the path.
    let on_constant_q_path = excess >= 2.0;
    let reference_climb_rate =
        path_weight * 2.0 * path.density_scale_height * free_acceleration / turn_speed;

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
        let sin_limit = g.max_flight_path_angle.sin();
        let climb_demand =
            reference_climb_rate + (reference_altitude - s.altitude) / ALTITUDE_TIME_CONSTANT;
        let gamma_command = (climb_demand / turn_speed)
            .clamp(-sin_limit, sin_limit)
            .asin();
        let turn_demand = (gamma_command - gamma) / FLIGHT_PATH_TIME_CONSTANT;
        let lift_demand = m * turn_speed * turn_demand + (weight - centrifugal) * gamma.cos()
            - thrust * alpha.sin();
        let command = if force_scale > 1.0 {
            angle_of_attack_for_lift(mach, lift_demand / force_scale, g.alpha_min, g.alpha_max)
        } else if lift_demand > 0.0 {
            g.alpha_max
        } else {
            g.alpha_min
        };
        (free_acceleration, turn_rate, v * gamma.sin(), command)
    };
    let alpha_rate = ((alpha_command - alpha) / ANGLE_OF_ATTACK_TIME_CONSTANT)
        .clamp(-g.alpha_rate_max, g.alpha_rate_max);
    let ground_speed = v * if on_ground { 1.0 } else { gamma.cos() };

    Ok(Evaluation {
        air,
        aero,
        lift,
        drag,
        thrust,
        throttle,
        reference_altitude,
        on_constant_q_path,
        runway_load,
        rates: FlightState {
            velocity: acceleration,
            flight_path_angle: turn_rate,
            altitude: climb_rate,
            downrange: ground_speed * EARTH_RADIUS / radius,
            mass: -fuel_flow,
            angle_of_attack: alpha_rate,
            throttle_integral: throttle_integral_rate,
        },
    })
}

/// The vehicle between communication points: its states and what it remembers.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct HypersonicVehicle {
    state: FlightState,
    on_ground: bool,
    /// The initial state is fixed (fmi2ExitInitializationMode has run).
    started: bool,
    fuel_exhausted: bool,
    high_mach_reported: bool,
}

impl HypersonicVehicle {
    /// The vehicle at its initial conditions.
    fn start(values: &Values, p: &Parameters) -> Result<Self, ModelError> {
        let altitude = values.real(Var::InitialAltitude);
        if altitude < p.runway_altitude {
            return Err(ModelError::error(format!(
                "initial.altitude = {altitude} m is below runway.altitude = {} m",
                p.runway_altitude
            )));
        }
        let on_ground = altitude == p.runway_altitude;
        let probe = air_data(0.0, altitude, p.delta_isa)?;
        let velocity = values.real(Var::InitialMach) * probe.air.speed_of_sound;
        let air = air_data(velocity, altitude, p.delta_isa)?;
        let flight_path_angle = if on_ground {
            0.0
        } else {
            values.real(Var::InitialFlightPathAngle)
        };
        let g = &p.guidance;
        // Airborne starts begin with the angle of attack that balances the weight.
        let force_scale = air.dynamic_pressure * p.reference_area;
        let load = p.takeoff_mass
            * (gravity(altitude) - velocity * velocity / (EARTH_RADIUS + altitude))
            * flight_path_angle.cos();
        let angle_of_attack = if on_ground || force_scale <= 1.0 {
            g.alpha_min
        } else {
            angle_of_attack_for_lift(air.mach, load / force_scale, g.alpha_min, g.alpha_max)
        };
        Ok(HypersonicVehicle {
            state: FlightState {
                velocity,
                flight_path_angle,
                altitude,
                downrange: 0.0,
                mass: p.takeoff_mass,
                angle_of_attack,
                throttle_integral: 0.0,
            },
            on_ground,
            started: true,
            fuel_exhausted: p.takeoff_mass == p.dry_mass,
            high_mach_reported: false,
        })
    }

    fn propulsion(&self, total: Propulsion) -> Option<Propulsion> {
        (!self.fuel_exhausted).then_some(total)
    }

    fn rk4(
        &self,
        dt: f64,
        p: &Parameters,
        propulsion: Option<Propulsion>,
    ) -> Result<FlightState, ModelError> {
        let s = self.state;
        let rates = |x: FlightState| evaluate_state(&x, self.on_ground, p, propulsion);
        let k1 = rates(s)?.rates;
        let k2 = rates(s.plus(&[(0.5 * dt, k1)]))?.rates;
        let k3 = rates(s.plus(&[(0.5 * dt, k2)]))?.rates;
        let k4 = rates(s.plus(&[(dt, k3)]))?.rates;
        Ok(s.plus(&[
            (dt / 6.0, k1),
            (dt / 3.0, k2),
            (dt / 3.0, k3),
            (dt / 6.0, k4),
        ]))
    }

    /// One Runge-Kutta step of `dt`, then the runway contact and the limits of the states.
    fn advance(
        &mut self,
        dt: f64,
        p: &Parameters,
        propulsion: Option<Propulsion>,
        log: &Logger,
    ) -> Result<(), ModelError> {
        let mut next = self.rk4(dt, p, propulsion)?;
        next.velocity = next.velocity.max(0.0);
        next.flight_path_angle = (next.flight_path_angle + PI).rem_euclid(2.0 * PI) - PI;
        next.angle_of_attack = next
            .angle_of_attack
            .clamp(p.guidance.alpha_min, p.guidance.alpha_max);
        self.state = next;
        if self.on_ground {
            let load = evaluate_state(&self.state, true, p, propulsion)?.runway_load;
            if load < 0.0 {
                self.on_ground = false;
                log.event(&format!(
                    "lift-off at V = {:.1} m/s, alpha = {:.2} deg",
                    next.velocity,
                    next.angle_of_attack / DEGREE
                ));
            }
        } else if next.altitude < p.runway_altitude {
            log.event(&format!(
                "touchdown at V = {:.1} m/s, sink rate {:.1} m/s",
                next.velocity,
                -next.velocity * next.flight_path_angle.sin()
            ));
            self.state.altitude = p.runway_altitude;
            self.state.flight_path_angle = 0.0;
            self.on_ground = true;
        }
        Ok(())
    }

    /// Integrates over one communication step with the engine inputs held. Returns Warning
    /// for the step in which the fuel runs out or the Mach number first exceeds 6.
    fn integrate(
        &mut self,
        step: f64,
        p: &Parameters,
        total: Propulsion,
        log: &Logger,
    ) -> Result<Status, ModelError> {
        let mut status = Status::Ok;
        // A step longer than solver.maxStep only by round-off takes one sub-step, not two:
        // libcosim passes t(k+1) - t(k) of its nanosecond clock, 0.01 s give or take 1e-17.
        let substeps = (step / p.max_step * (1.0 - 1e-9)).ceil().max(1.0);
        let dt = step / substeps;
        for _ in 0..substeps as usize {
            let fuel_left = self.state.mass - p.dry_mass;
            let powered = self.propulsion(total);
            match powered {
                // The fuel flow is constant in the step, so the tank runs dry at a known time.
                Some(pr) if pr.fuel_flow * dt >= fuel_left => {
                    let burn_time = if pr.fuel_flow > 0.0 {
                        (fuel_left / pr.fuel_flow).clamp(0.0, dt)
                    } else {
                        0.0
                    };
                    if burn_time > 0.0 {
                        self.advance(burn_time, p, powered, log)?;
                    }
                    self.state.mass = p.dry_mass;
                    self.fuel_exhausted = true;
                    log.warning(&format!(
                        "the fuel is gone at V = {:.1} m/s, h = {:.0} m: thrust and fuel flow \
                         are ignored from now on and the vehicle coasts",
                        self.state.velocity, self.state.altitude
                    ));
                    status = Status::Warning;
                    if dt > burn_time {
                        self.advance(dt - burn_time, p, None, log)?;
                    }
                }
                _ => self.advance(dt, p, powered, log)?,
            }
        }
        let mach = air_data(self.state.velocity, self.state.altitude, p.delta_isa)?.mach;
        if mach > AERO_MACH_MAX && !self.high_mach_reported {
            self.high_mach_reported = true;
            log.warning(&format!(
                "Mach {mach:.2} is above {AERO_MACH_MAX}, the end of the model's valid range: \
                 the aerodynamic coefficients are held at their Mach {AERO_MACH_MAX} values"
            ));
            status = Status::Warning;
        }
        Ok(status)
    }

    fn phase(&self, e: &Evaluation) -> Phase {
        if self.fuel_exhausted {
            Phase::Coasting
        } else if self.on_ground {
            Phase::TakeoffRoll
        } else if !e.on_constant_q_path {
            Phase::ClimbOut
        } else if e.throttle < 1.0 {
            Phase::SpeedHold
        } else {
            Phase::ConstantQClimb
        }
    }

    fn write_outputs(
        &self,
        p: &Parameters,
        total: Propulsion,
        values: &mut Values,
    ) -> Result<(), ModelError> {
        let s = &self.state;
        let e = evaluate_state(s, self.on_ground, p, self.propulsion(total))?;
        values.set_real(Var::FlightMach, e.air.mach);
        values.set_real(Var::FlightAltitude, s.altitude);
        values.set_real(Var::FlightDeltaIsa, p.delta_isa);
        values.set_real(Var::ControlThrottle, e.throttle);
        values.set_real(Var::FlightVelocity, s.velocity);
        values.set_real(Var::FlightPathAngle, s.flight_path_angle);
        values.set_real(Var::FlightAngleOfAttack, s.angle_of_attack);
        values.set_real(Var::FlightDynamicPressure, e.air.dynamic_pressure);
        values.set_real(Var::FlightDownrange, s.downrange);
        values.set_real(Var::AeroLift, e.lift);
        values.set_real(Var::AeroDrag, e.drag);
        values.set_real(Var::AeroLiftCoefficient, e.aero.lift);
        values.set_real(Var::AeroDragCoefficient, e.aero.drag);
        values.set_real(Var::PropulsionThrust, e.thrust);
        values.set_real(Var::VehicleMass, s.mass);
        values.set_real(Var::VehicleFuelBurned, p.takeoff_mass - s.mass);
        values.set_real(Var::VehicleFuelRemaining, s.mass - p.dry_mass);
        values.set_real(Var::GuidanceAltitudeCommand, e.reference_altitude);
        values.set_integer(Var::GuidancePhase, self.phase(&e) as i32);
        Ok(())
    }
}

fn engine_inputs(values: &Values, p: &Parameters) -> Propulsion {
    Propulsion {
        thrust: p.engine_count * values.real(Var::EngineThrust),
        fuel_flow: p.engine_count * values.real(Var::EngineFuelFlow),
    }
}

/// The project's units, with degrees per second offered for rad/s.
fn vehicle_units() -> Vec<Unit> {
    units::all()
        .into_iter()
        .map(|u| {
            if u.name == "rad/s" {
                u.display("deg/s", 1.0 / DEGREE, 0.0)
            } else {
                u
            }
        })
        .collect()
}

impl FmuModel for HypersonicVehicle {
    fn info() -> ModelInfo {
        ModelInfo {
            name: "HypersonicVehicle",
            description: "Point-mass hypersonic vehicle in the vertical plane (NASA winged-cone \
                          aerodynamics) with take-off, constant-dynamic-pressure climb and \
                          speed-hold guidance, for coupling to the TBCC engine",
            version: env!("CARGO_PKG_VERSION"),
            variables: Var::definitions(),
            units: vehicle_units(),
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 600.0,
                step_size: 0.01,
            },
        }
    }

    fn instantiate(_context: &Context) -> Result<Self, ModelError> {
        Ok(HypersonicVehicle::default())
    }

    fn evaluate(
        &mut self,
        _time: f64,
        values: &mut Values,
        _log: &Logger,
    ) -> Result<Status, ModelError> {
        let p = Parameters::read(values)?;
        let total = engine_inputs(values, &p);
        if self.started {
            self.write_outputs(&p, total, values)?;
        } else {
            // Parameters may still change in initialization mode: show the start they give.
            Self::start(values, &p)?.write_outputs(&p, total, values)?;
        }
        Ok(Status::Ok)
    }

    fn exit_initialization(
        &mut self,
        time: f64,
        values: &mut Values,
        log: &Logger,
    ) -> Result<Status, ModelError> {
        let p = Parameters::read(values)?;
        *self = Self::start(values, &p)?;
        self.evaluate(time, values, log)?;
        if self.fuel_exhausted {
            log.warning("vehicle.fuelMass is 0: the vehicle coasts from the start");
            return Ok(Status::Warning);
        }
        Ok(Status::Ok)
    }

    fn largest_step(&self, values: &Values) -> Option<f64> {
        Some(f64::from(MAX_SUB_STEPS) * values.real(Var::SolverMaxStep))
    }

    fn do_step(
        &mut self,
        _time: f64,
        step: f64,
        values: &mut Values,
        log: &Logger,
    ) -> Result<Status, ModelError> {
        let p = Parameters::read(values)?;
        let total = engine_inputs(values, &p);
        // Work on a copy so that a failed step leaves the vehicle as it was.
        let mut next = self.clone();
        let status = next.integrate(step, &p, total, log)?;
        next.write_outputs(&p, total, values)?;
        *self = next;
        Ok(status)
    }
}
