//! `HypersonicVehicle`: the point-mass hypersonic vehicle of [`tbcc::vehicle`] (NASA
//! winged-cone aerodynamics, point-mass equations of motion, its own guidance, RK4) as one FMU
//! model, the trajectory side of a co-simulation with the TBCC engine FMU: the glue between
//! the variable table and [`Vehicle`].
//!
//! The engine inputs are per engine and held over a communication step (`engine.count`
//! engines together); the states are integrated in equal sub-steps no longer than
//! `solver.maxStep`. The vehicle's events are logged (lift-off, touchdown) and the two that
//! leave what it was asked to do return Warning for their step: the fuel running out (the
//! vehicle then coasts under the same guidance) and the Mach number first exceeding 6 (the
//! aerodynamic fits are held at Mach 6). A step that would take the vehicle out of the
//! atmosphere model (above 86 km) returns Discard and leaves it as it was. docs/vehicle.md
//! gives the constants and the valid ranges.

use fmi_export::units;
use fmi_export::{
    Context, DefaultExperiment, FmuModel, Logger, ModelError, ModelInfo, Status, Unit, Values,
    Variable,
};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use tbcc::atmosphere::{GEOMETRIC_ALTITUDE_MAX, GEOMETRIC_ALTITUDE_MIN};
use tbcc::vehicle::{
    Guidance, InitialConditions, Propulsion, Vehicle, VehicleError, VehicleParameters, DEGREE,
};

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

fmi_export::variable_table! {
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

/// The FMU's message for a failure of the vehicle: Discard when the step would leave the
/// atmosphere model (the importer may retry a shorter step), Error otherwise.
fn model_error(error: VehicleError) -> ModelError {
    match error {
        VehicleError::OutsideAtmosphere(_) => ModelError::discard(error.to_string()),
        VehicleError::StartBelowRunway {
            altitude,
            runway_altitude,
        } => ModelError::error(format!(
            "initial.altitude = {altitude} m is below runway.altitude = {runway_altitude} m"
        )),
        _ => ModelError::error(error.to_string()),
    }
}

/// The parameters, read from the value store at every step (the tunable ones may change).
#[derive(Clone, Copy, Debug)]
struct Parameters {
    engine_count: f64,
    vehicle: VehicleParameters,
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
            vehicle: VehicleParameters {
                reference_area: values.real(Var::ReferenceArea),
                takeoff_mass,
                dry_mass: takeoff_mass - fuel_mass,
                drag_factor: values.real(Var::DragFactor),
                delta_isa: values.real(Var::DeltaIsa),
                runway_altitude: values.real(Var::RunwayAltitude),
                max_step: values.real(Var::SolverMaxStep),
                guidance,
            },
        })
    }

    /// Thrust and fuel flow of all engines together from the per-engine inputs.
    fn propulsion(&self, values: &Values) -> Propulsion {
        Propulsion {
            thrust: self.engine_count * values.real(Var::EngineThrust),
            fuel_flow: self.engine_count * values.real(Var::EngineFuelFlow),
        }
    }
}

fn initial_conditions(values: &Values) -> InitialConditions {
    InitialConditions {
        mach: values.real(Var::InitialMach),
        altitude: values.real(Var::InitialAltitude),
        flight_path_angle: values.real(Var::InitialFlightPathAngle),
    }
}

/// The vehicle between communication points.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct HypersonicVehicle {
    vehicle: Vehicle,
    /// The initial state is fixed (fmi2ExitInitializationMode has run).
    started: bool,
}

impl HypersonicVehicle {
    /// The vehicle at the initial conditions of `values`.
    fn start(values: &Values, p: &Parameters) -> Result<Self, ModelError> {
        Ok(HypersonicVehicle {
            vehicle: Vehicle::start(&initial_conditions(values), &p.vehicle)
                .map_err(model_error)?,
            started: true,
        })
    }

    fn write_outputs(
        &self,
        p: &Parameters,
        total: Propulsion,
        values: &mut Values,
    ) -> Result<(), ModelError> {
        let s = &self.vehicle.state;
        let e = self
            .vehicle
            .evaluate(&p.vehicle, total)
            .map_err(model_error)?;
        let v = &p.vehicle;
        values.set_real(Var::FlightMach, e.air.mach);
        values.set_real(Var::FlightAltitude, s.altitude);
        values.set_real(Var::FlightDeltaIsa, v.delta_isa);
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
        values.set_real(Var::VehicleFuelBurned, v.takeoff_mass - s.mass);
        values.set_real(Var::VehicleFuelRemaining, s.mass - v.dry_mass);
        values.set_real(Var::GuidanceAltitudeCommand, e.reference_altitude);
        values.set_integer(Var::GuidancePhase, self.vehicle.phase(&e) as i32);
        Ok(())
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
        let total = p.propulsion(values);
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
        if self.vehicle.fuel_exhausted {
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
        let total = p.propulsion(values);
        // Work on a copy so that a failed step leaves the vehicle as it was.
        let mut next = self.clone();
        let events = next
            .vehicle
            .integrate(step, &p.vehicle, total)
            .map_err(model_error)?;
        next.write_outputs(&p, total, values)?;
        *self = next;
        let mut status = Status::Ok;
        for event in &events {
            if event.is_warning() {
                log.warning(&event.to_string());
                status = Status::Warning;
            } else {
                log.event(&event.to_string());
            }
        }
        Ok(status)
    }
}
