//! Plain-Rust tests of the HypersonicVehicle model through its FmuModel implementation:
//! conservation of energy and fuel, the guidance and robustness (the aerodynamic fits and the
//! constant-q altitude alone: tests/vehicle_physics.rs of the physics crate).

mod support;

use fmi_export::{Context, FmuModel, Logger, Status, Values};
use hypersonic_vehicle_model::HypersonicVehicle;
use hypersonic_vehicle_model::Var;
use support::{Flight, Random};
use tbcc::atmosphere::{EARTH_RADIUS, STANDARD_GRAVITY};
use tbcc::vehicle::Phase;

/// Specific mechanical energy V²/2 − μ/r with μ = g0 R_E², the potential of the model's
/// inverse-square gravity.
fn specific_energy(f: &Flight) -> f64 {
    let v = f.get(Var::FlightVelocity);
    let r = EARTH_RADIUS + f.get(Var::FlightAltitude);
    0.5 * v * v - STANDARD_GRAVITY * EARTH_RADIUS * EARTH_RADIUS / r
}

#[test]
fn energy_is_conserved_without_thrust_and_drag() {
    // Lift is normal to the velocity and gravity is conservative: with no thrust and no
    // drag, V²/2 − μ/r stays constant; RK4 at 10 ms keeps it to 1e-10 of V0²/2 over 300 s
    // while the guidance dives and climbs after the constant-q altitude.
    let mut f = Flight::new(&[
        (Var::InitialAltitude, 20_000.0),
        (Var::InitialMach, 3.0),
        (Var::DragFactor, 0.0),
    ]);
    let e0 = specific_energy(&f);
    let scale = 0.5 * f.get(Var::FlightVelocity).powi(2);
    let mut worst = 0.0f64;
    let (mut h_low, mut h_max) = (f.get(Var::FlightAltitude), f.get(Var::FlightAltitude));
    for _ in 0..30_000 {
        f.step(0.01);
        worst = worst.max((specific_energy(&f) - e0).abs() / scale);
        h_low = h_low.min(f.get(Var::FlightAltitude));
        h_max = h_max.max(f.get(Var::FlightAltitude));
    }
    println!("energy drift {worst:.2e} of V0^2/2 over 300 s; altitude {h_low:.0} to {h_max:.0} m");
    assert!(worst < 1e-10, "energy drift {worst:e}");
    assert!(
        h_max - h_low > 1000.0,
        "the vehicle manoeuvred ({h_low} to {h_max} m)"
    );
    assert_eq!(f.get(Var::VehicleMass), f.get(Var::TakeoffMass));
}

#[test]
fn fuel_burned_equals_the_integral_of_the_fuel_flow() {
    let mut f = Flight::new(&[(Var::FuelMass, 60_000.0)]);
    let mut random = Random::new(7);
    let engines = 2.0;
    let mut integral = 0.0;
    while f.time < 200.0 {
        let fuel_flow = 20.0 + 30.0 * random.next();
        let h = random.log_uniform(1e-4, 1.0);
        f.set_engine(1.2e6, fuel_flow);
        f.step(h);
        integral += engines * fuel_flow * h;
    }
    let burned = f.get(Var::VehicleFuelBurned);
    println!("burned {burned} kg against the integral {integral} kg");
    assert!((burned / integral - 1.0).abs() < 1e-12);
    assert!(
        (f.get(Var::VehicleMass) + burned - f.get(Var::TakeoffMass)).abs() < 1e-9,
        "mass balance"
    );
    assert!((f.get(Var::VehicleFuelRemaining) - (60_000.0 - burned)).abs() < 1e-9);
}

#[test]
fn when_the_fuel_is_gone_the_vehicle_coasts_with_one_warning() {
    // 500 kg at 2 x 10 kg/s lasts exactly 25 s; 0.3 s steps do not land on it.
    let mut f = Flight::new(&[(Var::FuelMass, 500.0)]);
    f.set_engine(1.2e6, 10.0);
    let mut warning_steps = Vec::new();
    while f.time < 120.0 {
        let status = f.step(0.3);
        if status == Status::Warning {
            warning_steps.push(f.time);
        }
        if f.time < 24.9 {
            let burned = f.get(Var::VehicleFuelBurned);
            assert!(
                (burned - 20.0 * f.time).abs() < 1e-6,
                "{burned} at {}",
                f.time
            );
        }
    }
    assert_eq!(warning_steps.len(), 1, "{warning_steps:?}");
    assert!((warning_steps[0] - 25.2).abs() < 1e-9);
    assert_eq!(f.warnings().len(), 1, "{:?}", f.warnings());
    assert!(f.warnings()[0].contains("the fuel is gone"));
    assert!((f.get(Var::VehicleFuelBurned) - 500.0).abs() < 1e-9);
    assert_eq!(f.get(Var::VehicleFuelRemaining).abs(), 0.0);
    assert_eq!(f.get(Var::PropulsionThrust), 0.0);
    assert_eq!(f.get(Var::ControlThrottle), 0.0);
    assert_eq!(f.phase(), Phase::Coasting as i32);
    assert!(f.outputs().iter().all(|x| x.is_finite()));
}

#[test]
fn with_enough_thrust_the_guidance_flies_the_constant_q_path_to_mach_4_5() {
    // A constant 2 x 1.2 MN (T/W 1.8 at take-off) and 2 x 40 kg/s from the runway at Mach 0.3.
    // Tolerance: once the path is joined (phase 2, the constant-q altitude above the climb-out
    // floor), q stays within 2 % of 50 kPa until Mach 4.5, which is reached before 300 s.
    let target = 50_000.0;
    let mut f = Flight::new(&[]);
    f.set_engine(1.2e6, 40.0);
    let (mut lift_off, mut join) = (None, None);
    let (mut worst, mut worst_mach) = (0.0f64, 0.0);
    while f.get(Var::FlightMach) < 4.5 {
        assert!(
            f.time < 300.0,
            "Mach {} after 300 s",
            f.get(Var::FlightMach)
        );
        f.step(0.01);
        let (phase, mach) = (f.phase(), f.get(Var::FlightMach));
        if lift_off.is_none() && phase != Phase::TakeoffRoll as i32 {
            lift_off = Some((f.time, mach));
        }
        if join.is_none() && phase == Phase::ConstantQClimb as i32 {
            join = Some((f.time, mach));
        }
        let deviation = (f.get(Var::FlightDynamicPressure) / target - 1.0).abs();
        if join.is_some() && deviation > worst {
            (worst, worst_mach) = (deviation, mach);
        }
    }
    let (t_lift_off, m_lift_off) = lift_off.unwrap();
    let (t_join, m_join) = join.unwrap();
    println!(
        "lift-off at {t_lift_off:.2} s, Mach {m_lift_off:.3}; constant-q path joined at \
         {t_join:.2} s, Mach {m_join:.3}; Mach 4.5 at {:.2} s, {:.0} m; largest |dq/q| on the \
         path {:.2} % (at Mach {worst_mach:.2})",
        f.time,
        f.get(Var::FlightAltitude),
        100.0 * worst
    );
    assert!(worst < 0.02, "{worst}");
}

#[test]
fn outputs_stay_finite_for_random_inputs() {
    // Default vehicle, thrust and fuel flow drawn anew every step over their whole input
    // ranges, step sizes from 1e-4 to 1 s: no error, every output finite.
    let mut random = Random::new(11);
    let mut f = Flight::new(&[]);
    for _ in 0..3000 {
        let thrust = -5.0e5 + 2.5e6 * random.next();
        f.set_engine(thrust, 50.0 * random.next());
        f.step(random.log_uniform(1e-4, 1.0));
        let outputs = f.outputs();
        assert!(
            outputs.iter().all(|x| x.is_finite()),
            "t = {}: {outputs:?}",
            f.time
        );
    }
    println!(
        "after {:.0} s: Mach {:.2}, {:.0} m, phase {}",
        f.time,
        f.get(Var::FlightMach),
        f.get(Var::FlightAltitude),
        f.phase()
    );
}

#[test]
fn random_vehicles_either_fly_or_stop_with_an_explained_discard() {
    // Parameters drawn over their ranges (consistent ones), random inputs: a step either
    // succeeds with finite outputs or returns Discard because the vehicle left the
    // atmosphere model, and then the vehicle is unchanged.
    let info = HypersonicVehicle::info();
    let mut random = Random::new(3);
    let log = Logger::silent();
    let context = Context::default();
    let (mut discarded, mut steps) = (0, 0);
    for flight in 0..40 {
        let mut values = Values::start(&info.variables);
        let takeoff = random.log_uniform(1000.0, 1.0e6);
        let runway = 5000.0 * random.next();
        let airborne = random.next() < 0.5;
        let draws = [
            (Var::ReferenceArea, random.log_uniform(1.0, 2000.0)),
            (Var::TakeoffMass, takeoff),
            (Var::FuelMass, takeoff * random.next()),
            (Var::DeltaIsa, -50.0 + 100.0 * random.next()),
            (Var::RunwayAltitude, runway),
            (Var::InitialMach, 6.0 * random.next()),
            (
                Var::InitialAltitude,
                if airborne {
                    runway + (40_000.0 - runway) * random.next()
                } else {
                    runway
                },
            ),
            (Var::InitialFlightPathAngle, -1.5 + 3.0 * random.next()),
            (Var::GuidanceTargetMach, 0.5 + 5.5 * random.next()),
            (Var::SolverMaxStep, random.log_uniform(1e-3, 0.1)),
        ];
        for (var, x) in draws {
            values.set_real(var, x);
        }
        values.set_integer(Var::EngineCount, 1 + (random.next() * 8.0) as i32 % 8);
        let mut model = HypersonicVehicle::instantiate(&context).unwrap();
        model.exit_initialization(0.0, &mut values, &log).unwrap();
        let mut time = 0.0;
        for _ in 0..200 {
            values.set_real(Var::EngineThrust, -5.0e5 + 2.5e6 * random.next());
            values.set_real(Var::EngineFuelFlow, 50.0 * random.next());
            let h = random.log_uniform(1e-4, 1.0);
            let before = values.clone();
            match model.do_step(time, h, &mut values, &log) {
                Ok(_) => {
                    time += h;
                    steps += 1;
                }
                Err(e) => {
                    discarded += 1;
                    assert_eq!(e.status, Status::Discard, "flight {flight}: {}", e.message);
                    assert!(e.message.contains("left the atmosphere"), "{}", e.message);
                    assert_eq!(values, before, "a failed step changes nothing");
                    break;
                }
            }
            for (vr, v) in info.variables.iter().enumerate() {
                if let Some(fmi_export::Scalar::Real(x)) = values.scalar(vr as u32) {
                    assert!(x.is_finite(), "flight {flight}: {} = {x}", v.name);
                }
            }
        }
    }
    println!("40 random vehicles: {steps} steps, {discarded} flights left the atmosphere");
}

#[test]
fn inconsistent_parameters_are_refused_with_a_message() {
    let info = HypersonicVehicle::info();
    let log = Logger::silent();
    let cases = [
        (
            vec![(Var::FuelMass, 200_000.0)],
            "vehicle.fuelMass = 200000 kg must be less than",
        ),
        (
            vec![(Var::InitialAltitude, 50.0)],
            "initial.altitude = 50 m is below runway.altitude = 100 m",
        ),
        (
            vec![(Var::GuidanceAlphaMin, 0.2), (Var::GuidanceAlphaMax, 0.1)],
            "guidance.alphaMin = 0.2 rad must not exceed",
        ),
    ];
    for (parameters, needle) in cases {
        let mut values = Values::start(&info.variables);
        for (var, x) in parameters {
            values.set_real(var, x);
        }
        let mut model = HypersonicVehicle::instantiate(&Context::default()).unwrap();
        let e = model
            .exit_initialization(0.0, &mut values, &log)
            .unwrap_err();
        assert!(
            e.message.contains(needle),
            "'{}' lacks '{needle}'",
            e.message
        );
    }
}
