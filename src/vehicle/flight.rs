//! One vehicle's flight: its start, the integration of a step with the propulsion held (in
//! equal sub-steps no longer than the longest sub-step, [`super::integration::rk4`]), the
//! runway contact (lift-off when the runway load would become negative, touchdown below the
//! runway) and the fuel: the fuel flow is constant in a step, so the moment the tank runs dry
//! is found exactly, and from then on the vehicle coasts. What happens on the way is returned
//! as [`Event`]s for the caller to report.

use super::aerodynamics::{angle_of_attack_for_lift, MACH_MAX};
use super::guidance::Phase;
use super::integration::rk4;
use super::motion::{self, air_data, gravity, Evaluation, FlightState, Propulsion};
use super::{VehicleError, VehicleParameters, DEGREE};
use crate::atmosphere::EARTH_RADIUS;
use crate::error::RangeError;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Where the flight starts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InitialConditions {
    pub mach: f64,
    /// Geometric altitude [m]; equal to the runway's: on the runway.
    pub altitude: f64,
    /// Flight-path angle [rad] (airborne starts only).
    pub flight_path_angle: f64,
}

/// Something that happened in a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Event {
    LiftOff {
        velocity: f64,
        angle_of_attack: f64,
    },
    Touchdown {
        velocity: f64,
        sink_rate: f64,
    },
    /// The fuel ran out: thrust and fuel flow are ignored from now on.
    FuelExhausted {
        velocity: f64,
        altitude: f64,
    },
    /// The Mach number first exceeded the aerodynamic fits' range (reported once).
    AboveAerodynamicRange {
        mach: f64,
    },
}

impl Event {
    /// Whether the event takes the vehicle outside what it was asked to do (a warning).
    pub fn is_warning(&self) -> bool {
        matches!(
            self,
            Event::FuelExhausted { .. } | Event::AboveAerodynamicRange { .. }
        )
    }
}

impl std::fmt::Display for Event {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            Event::LiftOff {
                velocity,
                angle_of_attack,
            } => write!(
                f,
                "lift-off at V = {velocity:.1} m/s, alpha = {:.2} deg",
                angle_of_attack / DEGREE
            ),
            Event::Touchdown {
                velocity,
                sink_rate,
            } => write!(
                f,
                "touchdown at V = {velocity:.1} m/s, sink rate {sink_rate:.1} m/s"
            ),
            Event::FuelExhausted { velocity, altitude } => write!(
                f,
                "the fuel is gone at V = {velocity:.1} m/s, h = {altitude:.0} m: thrust and fuel \
                 flow are ignored from now on and the vehicle coasts"
            ),
            Event::AboveAerodynamicRange { mach } => write!(
                f,
                "Mach {mach:.2} is above {MACH_MAX}, the end of the model's valid range: the \
                 aerodynamic coefficients are held at their Mach {MACH_MAX} values"
            ),
        }
    }
}

/// The vehicle between steps: its states and what it remembers.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Vehicle {
    pub state: FlightState,
    pub on_ground: bool,
    pub fuel_exhausted: bool,
    high_mach_reported: bool,
}

impl Vehicle {
    /// The vehicle at `initial`; airborne starts begin with the angle of attack that balances
    /// the weight.
    pub fn start(initial: &InitialConditions, p: &VehicleParameters) -> Result<Self, VehicleError> {
        RangeError::check_positive("dry mass [kg]", p.dry_mass)?;
        RangeError::check_positive("longest integration sub-step [s]", p.max_step)?;
        let altitude = initial.altitude;
        if altitude < p.runway_altitude {
            return Err(VehicleError::StartBelowRunway {
                altitude,
                runway_altitude: p.runway_altitude,
            });
        }
        let on_ground = altitude == p.runway_altitude;
        let probe = air_data(0.0, altitude, p.delta_isa)?;
        let velocity = initial.mach * probe.air.speed_of_sound;
        let air = air_data(velocity, altitude, p.delta_isa)?;
        let flight_path_angle = if on_ground {
            0.0
        } else {
            initial.flight_path_angle
        };
        let g = &p.guidance;
        let force_scale = air.dynamic_pressure * p.reference_area;
        let load = p.takeoff_mass
            * (gravity(altitude) - velocity * velocity / (EARTH_RADIUS + altitude))
            * flight_path_angle.cos();
        let angle_of_attack = if on_ground || force_scale <= 1.0 {
            g.alpha_min
        } else {
            angle_of_attack_for_lift(air.mach, load / force_scale, g.alpha_min, g.alpha_max)
        };
        Ok(Vehicle {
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
            fuel_exhausted: p.takeoff_mass == p.dry_mass,
            high_mach_reported: false,
        })
    }

    fn propulsion(&self, total: Propulsion) -> Option<Propulsion> {
        (!self.fuel_exhausted).then_some(total)
    }

    /// What the right-hand side finds now with the propulsion `total` (the outputs).
    pub fn evaluate(
        &self,
        p: &VehicleParameters,
        total: Propulsion,
    ) -> Result<Evaluation, VehicleError> {
        motion::evaluate(&self.state, self.on_ground, p, self.propulsion(total))
    }

    /// One Runge-Kutta step of `dt`, then the runway contact and the limits of the states.
    fn advance(
        &mut self,
        dt: f64,
        p: &VehicleParameters,
        propulsion: Option<Propulsion>,
        events: &mut Vec<Event>,
    ) -> Result<(), VehicleError> {
        let on_ground = self.on_ground;
        let mut next = rk4(self.state, dt, |x| {
            motion::evaluate(&x, on_ground, p, propulsion).map(|e| e.rates)
        })?;
        next.velocity = next.velocity.max(0.0);
        next.flight_path_angle = (next.flight_path_angle + PI).rem_euclid(2.0 * PI) - PI;
        next.angle_of_attack = next
            .angle_of_attack
            .clamp(p.guidance.alpha_min, p.guidance.alpha_max);
        self.state = next;
        if self.on_ground {
            let load = motion::evaluate(&self.state, true, p, propulsion)?.runway_load;
            if load < 0.0 {
                self.on_ground = false;
                events.push(Event::LiftOff {
                    velocity: next.velocity,
                    angle_of_attack: next.angle_of_attack,
                });
            }
        } else if next.altitude < p.runway_altitude {
            events.push(Event::Touchdown {
                velocity: next.velocity,
                sink_rate: -next.velocity * next.flight_path_angle.sin(),
            });
            self.state.altitude = p.runway_altitude;
            self.state.flight_path_angle = 0.0;
            self.on_ground = true;
        }
        Ok(())
    }

    /// Integrates over `step` [s] with the propulsion `total` held, returning what happened.
    /// On an error the vehicle may be part-way: callers that must not see that step work on
    /// a copy.
    pub fn integrate(
        &mut self,
        step: f64,
        p: &VehicleParameters,
        total: Propulsion,
    ) -> Result<Vec<Event>, VehicleError> {
        let mut events = Vec::new();
        // A step longer than the longest sub-step only by round-off takes one sub-step, not
        // two: libcosim passes t(k+1) - t(k) of its nanosecond clock, 0.01 s give or take 1e-17.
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
                        self.advance(burn_time, p, powered, &mut events)?;
                    }
                    self.state.mass = p.dry_mass;
                    self.fuel_exhausted = true;
                    events.push(Event::FuelExhausted {
                        velocity: self.state.velocity,
                        altitude: self.state.altitude,
                    });
                    if dt > burn_time {
                        self.advance(dt - burn_time, p, None, &mut events)?;
                    }
                }
                _ => self.advance(dt, p, powered, &mut events)?,
            }
        }
        let mach = air_data(self.state.velocity, self.state.altitude, p.delta_isa)?.mach;
        if mach > MACH_MAX && !self.high_mach_reported {
            self.high_mach_reported = true;
            events.push(Event::AboveAerodynamicRange { mach });
        }
        Ok(events)
    }

    /// The guidance phase at the evaluation `e` of the current state.
    pub fn phase(&self, e: &Evaluation) -> Phase {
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
}
