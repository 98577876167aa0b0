//! Importer-style tests of the packed HypersonicVehicle FMU: its description, input checks,
//! random step sizes, FMU states, and a closed loop with a stand-in engine.

use fmi_export::{FmuModel, ModelDescription};
use fmi_importer::{Fmu, FmuState, Instance, ERROR, OK, WARNING};
use hypersonic_vehicle_model::HypersonicVehicle;
use std::sync::OnceLock;

fn vehicle() -> &'static Fmu {
    static FMU: OnceLock<Fmu> = OnceLock::new();
    FMU.get_or_init(|| fmi_importer::packed::load("HypersonicVehicle"))
}

fn vr(name: &str) -> u32 {
    vehicle().description.vr(name).unwrap()
}

fn started(name: &str) -> Instance<'static> {
    let instance = vehicle().instantiate(name, true).unwrap();
    instance.initialize(0.0, None).unwrap();
    instance
}

/// A STAND-IN for the engine, not the TBCC model: per engine, throttle × (200 kN + 0.05 q S)
/// with S the default reference area (thrust growing with the ram pressure, sized so that
/// the winged-cone can hold q = 50 kPa through the transonic drag rise), and the fuel flow
/// of a specific impulse of 3000 s.
fn stand_in_engine(throttle: f64, dynamic_pressure: f64) -> (f64, f64) {
    let thrust = throttle * (2.0e5 + 0.05 * dynamic_pressure * 334.73);
    (thrust, thrust / (3000.0 * 9.80665))
}

/// A master loop: engine inputs from the stand-in at the last outputs, then one step.
struct Master {
    instance: Instance<'static>,
    time: f64,
    inputs: [u32; 2],
    engine_outputs: [u32; 2],
}

impl Master {
    fn new(name: &str) -> Self {
        Master {
            instance: started(name),
            time: 0.0,
            inputs: [vr("engine.thrust"), vr("engine.fuelFlow")],
            engine_outputs: [vr("control.throttle"), vr("flight.dynamicPressure")],
        }
    }

    fn step(&mut self, h: f64) -> i32 {
        let out = self.instance.get_real(&self.engine_outputs).unwrap();
        let (thrust, fuel_flow) = stand_in_engine(out[0], out[1]);
        assert_eq!(
            self.instance.set_real(&self.inputs, &[thrust, fuel_flow]),
            OK
        );
        let status = self.instance.do_step(self.time, h);
        assert!(
            status == OK || status == WARNING,
            "t = {}: {status} {}",
            self.time,
            self.instance.last_message()
        );
        self.time += h;
        status
    }

    fn get(&self, name: &str) -> f64 {
        self.instance.get_real(&[vr(name)]).unwrap()[0]
    }
}

fn real_outputs() -> Vec<u32> {
    vehicle()
        .description
        .variables
        .iter()
        .filter(|v| v.causality == "output" && v.type_name == "Real")
        .map(|v| v.value_reference)
        .collect()
}

#[test]
fn the_packed_fmu_matches_its_variable_table() {
    let info = HypersonicVehicle::info();
    info.check().unwrap();
    let fresh = ModelDescription::new(info.clone()).unwrap().xml;
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let committed =
        std::fs::read_to_string(root.join("modelDescription/HypersonicVehicle.xml")).unwrap();
    assert!(
        committed == fresh,
        "modelDescription/HypersonicVehicle.xml is stale: run `cargo run --release -p fmu`"
    );
    let fmu = vehicle();
    let packed = std::fs::read_to_string(fmu.dir.join("modelDescription.xml")).unwrap();
    assert!(packed == fresh, "the packed FMU is stale: rebuild it");
    assert_eq!(fmu.types_platform(), "default");
    assert_eq!(fmu.version(), "2.0");
    let d = &fmu.description;
    assert_eq!(d.model_identifier, "HypersonicVehicle");
    assert_eq!((d.start_time, d.stop_time, d.step_size), (0.0, 600.0, 0.01));
    // The engine-facing outputs carry the engine FMU's input names.
    for name in [
        "flight.Mach",
        "flight.altitude",
        "flight.deltaISA",
        "control.throttle",
    ] {
        assert_eq!(d.variable(name).unwrap().causality, "output", "{name}");
    }
    // Every Real variable has a unit and every variable a description in the table.
    for v in &info.variables {
        assert!(!v.description.is_empty(), "{}", v.name);
        if v.variable_type() == fmi_export::VariableType::Real {
            assert!(v.unit.is_some(), "{} has no unit", v.name);
        }
    }
}

#[test]
fn nonsense_inputs_and_parameters_are_refused_and_change_nothing() {
    let i = started("inputs");
    let (thrust, fuel_flow) = (vr("engine.thrust"), vr("engine.fuelFlow"));
    for (vr, x, needle) in [
        (
            thrust,
            f64::NAN,
            "engine.thrust = NaN is outside its valid range",
        ),
        (thrust, 1e9, "engine.thrust = 1e9 is outside"),
        (thrust, -1e7, "engine.thrust = -1e7 is outside"),
        (
            fuel_flow,
            -1.0,
            "engine.fuelFlow = -1 is outside its valid range [0, 50]",
        ),
        (fuel_flow, f64::INFINITY, "engine.fuelFlow = inf is outside"),
        (vr("vehicle.takeoffMass"), 1e5, "cannot be set in state"),
        (vr("flight.Mach"), 1.0, "cannot be set in state"),
    ] {
        assert_eq!(i.set_real(&[vr], &[x]), ERROR);
        assert!(
            i.last_message().contains(needle),
            "'{}' lacks '{needle}'",
            i.last_message()
        );
    }
    assert_eq!(i.get_real(&[thrust, fuel_flow]).unwrap(), vec![0.0, 0.0]);
    // Tunable guidance parameters may change between steps.
    assert_eq!(
        i.set_real(&[vr("guidance.dynamicPressure")], &[40_000.0]),
        OK
    );
    assert_eq!(i.do_step(0.0, 0.1), OK);

    let fresh = vehicle().instantiate("count", true).unwrap();
    assert_eq!(fresh.set_integer(&[vr("engine.count")], &[0]), ERROR);
    assert!(fresh.last_message().contains("engine.count = 0 is outside"));
    assert_eq!(fresh.set_real(&[vr("vehicle.fuelMass")], &[2e5]), OK);
    assert!(
        fresh.initialize(0.0, None).is_err(),
        "more fuel than take-off mass"
    );
    assert!(fresh.messages().iter().any(|m| m
        .message
        .contains("vehicle.fuelMass = 200000 kg must be less than")));
}

#[test]
fn random_step_sizes_from_1e_4_to_1_s_keep_every_output_finite() {
    // Deterministic log-uniform step sizes (64-bit LCG) over the default experiment.
    let mut master = Master::new("random steps");
    let outputs = real_outputs();
    let mut seed: u64 = 0x2545_F491_4F6C_DD1D;
    let (mut steps, mut smallest, mut largest) = (0usize, 1.0f64, 0.0f64);
    while master.time < 600.0 {
        seed = seed
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        let u = (seed >> 11) as f64 / (1u64 << 53) as f64;
        let h = (1e-4 * 1e4f64.powf(u)).min(600.0 - master.time).max(1e-4);
        master.step(h);
        steps += 1;
        smallest = smallest.min(h);
        largest = largest.max(h);
        let values = master.instance.get_real(&outputs).unwrap();
        assert!(values.iter().all(|x| x.is_finite()), "t = {}", master.time);
    }
    println!(
        "{steps} steps from {smallest:.2e} to {largest:.3} s: Mach {:.3}, {:.0} m",
        master.get("flight.Mach"),
        master.get("flight.altitude")
    );
    assert!(smallest < 2e-4 && largest > 0.9);
    assert!(
        master.get("flight.Mach") > 4.0,
        "the stand-in flight climbed"
    );
}

#[test]
fn fmu_state_round_trip_is_bit_identical() {
    let mut master = Master::new("state");
    for _ in 0..1500 {
        master.step(0.02); // into the climb-out
    }
    let outputs = real_outputs();
    let i = &master.instance;
    let mut state: FmuState = std::ptr::null_mut();
    assert_eq!(i.get_state(&mut state), OK);
    let start = master.time;
    let run = |master: &mut Master| -> Vec<u64> {
        master.time = start;
        let mut bits = Vec::new();
        for _ in 0..500 {
            master.step(0.02);
            let values = master.instance.get_real(&outputs).unwrap();
            bits.extend(values.into_iter().map(f64::to_bits));
            bits.push(
                master
                    .instance
                    .get_integer(&[vr("guidance.phase")])
                    .unwrap()[0] as u64,
            );
        }
        bits
    };
    let first = run(&mut master);
    assert_eq!(master.instance.set_state(state), OK);
    assert_eq!(run(&mut master), first, "restored state, same bits");
    let bytes = master.instance.serialize_state(state).unwrap();
    let mut restored: FmuState = std::ptr::null_mut();
    assert_eq!(master.instance.deserialize_state(&bytes, &mut restored), OK);
    assert_eq!(master.instance.set_state(restored), OK);
    assert_eq!(run(&mut master), first, "deserialized state, same bits");
    assert_eq!(master.instance.free_state(&mut state), OK);
    assert_eq!(master.instance.free_state(&mut restored), OK);
}

#[test]
fn closed_loop_with_a_stand_in_engine_flies_mach_0_3_to_4_5_at_50_kpa() {
    // Through the packed FMU at 20 ms steps: from the runway at Mach 0.3 onto the q = 50 kPa
    // path, to Mach 4.5, then speed hold. Tolerances: q within 2 % from the join (phase 2)
    // until Mach 4.5 is first reached; 60 s after that Mach within 0.01 of 4.5 and q within
    // 1 % for 200 s.
    let mut master = Master::new("closed loop");
    let h = 0.02;
    let (mut joined, mut worst_climb) = (false, 0.0f64);
    while master.get("flight.Mach") < 4.5 {
        assert!(master.time < 500.0, "Mach {}", master.get("flight.Mach"));
        master.step(h);
        let phase = master
            .instance
            .get_integer(&[vr("guidance.phase")])
            .unwrap()[0];
        joined |= phase == 2;
        if joined {
            let deviation = master.get("flight.dynamicPressure") / 50_000.0 - 1.0;
            worst_climb = worst_climb.max(deviation.abs());
        }
    }
    let t_target = master.time;
    let (mut overshoot, mut level_off_q) = (0.0f64, 0.0f64);
    let (mut worst_mach, mut worst_q) = (0.0f64, 0.0f64);
    while master.time < t_target + 260.0 {
        master.step(h);
        let mach = master.get("flight.Mach");
        let deviation = (master.get("flight.dynamicPressure") / 50_000.0 - 1.0).abs();
        if master.time > t_target + 60.0 {
            worst_mach = worst_mach.max((mach - 4.5).abs());
            worst_q = worst_q.max(deviation);
        } else {
            overshoot = overshoot.max(mach - 4.5);
            level_off_q = level_off_q.max(deviation);
        }
    }
    println!(
        "stand-in closed loop: Mach 4.5 at {t_target:.1} s; |dq/q| on the climb up to {:.2} %; \
         level-off: Mach overshoot {overshoot:.3}, |dq/q| up to {:.1} %; from 60 s after: \
         |dM| {worst_mach:.4}, |dq/q| {:.3} %; throttle {:.3}, fuel burned {:.0} kg",
        100.0 * worst_climb,
        100.0 * level_off_q,
        100.0 * worst_q,
        master.get("control.throttle"),
        master.get("vehicle.fuelBurned")
    );
    assert!(joined);
    assert!(worst_climb < 0.02, "{worst_climb}");
    assert!(worst_mach < 0.01, "{worst_mach}");
    assert!(worst_q < 0.01, "{worst_q}");
}
