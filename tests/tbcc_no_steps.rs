//! No steps in installed thrust (issue 14 item 3): on climbs at constant inputs, installed
//! thrust changes by less than 1 % between communication points 0.05 s apart everywhere
//! outside the turbofan-to-ramjet transition (whose own criterion is tests of the transition).
//!
//! The family: climbs from Mach 0.3 to 4.6 on the 30, 50 and 70 kPa constant
//! dynamic-pressure paths at throttle 0.6, 0.8 and 1.0, reheat off and on, at 0.1 Mach/s,
//! and a slow 0.01 Mach/s climb per engine and path, with both the repository's default
//! engine (pyCycle mixed flow, Tt2 limit 580 K) and the high-Mach turbine leg
//! (`tbcc_turbofan.json`, Tt2 limit 800 K). The engine is flown as the FMU flies it: inputs
//! held over each 0.05 s communication step, advanced in 10 ms sub-steps
//! ([`EngineState::advance`]). A step is measured relative to the larger magnitude of the
//! two installed thrusts, but not less than a tenth of the climb's largest installed thrust
//! (where installed thrust crosses zero, as it does for dry part throttle at high Mach
//! numbers, a relative change means nothing); the comparison leaves out the communication steps that begin or
//! end in the transition (mode 1). The largest step of each family is printed with where it
//! happens and what the drags did.

use tbcc::installation::constant_dynamic_pressure_altitude;
use tbcc::tbcc::mode::{ModeCommand, ModeSchedule};
use tbcc::tbcc::{EngineInputs, EngineOutputs, EngineState, Plant, PlantParameters};

/// Communication step, s.
const COMMUNICATION_STEP: f64 = 0.05;
/// Sub-steps per communication step (10 ms, as the FMU).
const SUB_STEPS: u32 = 5;
/// First and last flight Mach numbers of each climb.
const CLIMB: (f64, f64) = (0.3, 4.6);
/// Largest relative change of installed thrust between communication points.
const MAX_STEP: f64 = 0.01;
/// Smallest thrust scale of a step, as a fraction of the climb's largest installed thrust.
const THRUST_FLOOR: f64 = 0.1;
/// Code of the transition mode.
const TRANSITION: i32 = 1;

/// One climb at constant inputs.
#[derive(Debug, Clone, Copy)]
struct Climb {
    dynamic_pressure: f64,
    throttle: f64,
    afterburner: f64,
    mach_rate: f64,
}

/// The largest step of a climb outside the transition.
#[derive(Debug, Clone, Copy)]
struct Step {
    relative: f64,
    mach: f64,
    before: EngineOutputs,
    after: EngineOutputs,
}

fn inputs(climb: &Climb, mach: f64) -> EngineInputs {
    EngineInputs {
        mach,
        altitude: constant_dynamic_pressure_altitude(mach, climb.dynamic_pressure).expect("path"),
        delta_isa: 0.0,
        throttle: climb.throttle,
        afterburner: climb.afterburner,
        command: ModeCommand::Automatic,
    }
}

/// Flies `climb` and returns its largest step outside the transition.
fn fly(plant: &Plant, schedule: &ModeSchedule, climb: &Climb) -> Step {
    let mut engine = EngineState::new(plant);
    engine
        .trim(plant, &inputs(climb, CLIMB.0), schedule)
        .unwrap_or_else(|e| panic!("{climb:?}: trim: {e}"));
    let dt = COMMUNICATION_STEP / f64::from(SUB_STEPS);
    let points = ((CLIMB.1 - CLIMB.0) / (climb.mach_rate * COMMUNICATION_STEP)).ceil() as u32;
    let mut before = *engine.outputs();
    let mut steps = Vec::new();
    let mut largest_thrust = before.installed_thrust.abs();
    for k in 1..=points {
        let mach = CLIMB.0 + climb.mach_rate * COMMUNICATION_STEP * f64::from(k);
        let held = inputs(climb, mach);
        for _ in 0..SUB_STEPS {
            engine
                .advance(plant, &held, schedule, dt)
                .unwrap_or_else(|e| panic!("{climb:?}: Mach {mach}: {e}"));
        }
        let after = *engine.outputs();
        assert!(
            after.installed_thrust.is_finite(),
            "{climb:?}: Mach {mach}: installed thrust {}",
            after.installed_thrust
        );
        largest_thrust = largest_thrust.max(after.installed_thrust.abs());
        if before.mode != TRANSITION && after.mode != TRANSITION {
            steps.push((mach, before, after));
        }
        before = after;
    }
    // Where installed thrust crosses zero a relative change means nothing: the scale is
    // not less than a tenth of the climb's largest installed thrust.
    let floor = THRUST_FLOOR * largest_thrust;
    steps
        .into_iter()
        .map(|(mach, before, after)| {
            let scale = before
                .installed_thrust
                .abs()
                .max(after.installed_thrust.abs())
                .max(floor);
            Step {
                relative: (after.installed_thrust - before.installed_thrust).abs() / scale,
                mach,
                before,
                after,
            }
        })
        .max_by(|a, b| a.relative.total_cmp(&b.relative))
        .expect("a climb has steps outside the transition")
}

/// Flies the family with `plant` and `schedule`, prints its worst steps and returns the
/// climbs whose worst step breaks the criterion.
fn family(name: &str, plant: &Plant, schedule: &ModeSchedule) -> Vec<String> {
    let mut climbs = Vec::new();
    for dynamic_pressure in [30e3, 50e3, 70e3] {
        for throttle in [0.6, 0.8, 1.0] {
            for afterburner in [0.0, 1.0] {
                climbs.push(Climb {
                    dynamic_pressure,
                    throttle,
                    afterburner,
                    mach_rate: 0.1,
                });
            }
        }
        climbs.push(Climb {
            dynamic_pressure,
            throttle: 1.0,
            afterburner: 1.0,
            mach_rate: 0.01,
        });
    }
    println!(
        "{name}: largest installed-thrust step between communication points {COMMUNICATION_STEP} s \
         apart, outside the transition"
    );
    println!(
        "  q kPa  thr  AB  dM/dt   step %   Mach  mode  F_ins kN before->after  \
         spill bypass bleed base kN before->after"
    );
    let mut failures = Vec::new();
    let mut largest: f64 = 0.0;
    for climb in &climbs {
        let step = fly(plant, schedule, climb);
        let (b, a) = (&step.before, &step.after);
        println!(
            "  {:5.0} {:4.1} {:3.0} {:6.3} {:8.3} {:6.3} {}->{} {:8.2}->{:8.2}  \
             {:.2}/{:.2}/{:.2}/{:.2} -> {:.2}/{:.2}/{:.2}/{:.2}",
            climb.dynamic_pressure / 1e3,
            climb.throttle,
            climb.afterburner,
            climb.mach_rate,
            100.0 * step.relative,
            step.mach,
            b.mode,
            a.mode,
            b.installed_thrust / 1e3,
            a.installed_thrust / 1e3,
            b.spillage_drag / 1e3,
            b.bypass_drag / 1e3,
            b.bleed_drag / 1e3,
            b.base_drag / 1e3,
            a.spillage_drag / 1e3,
            a.bypass_drag / 1e3,
            a.bleed_drag / 1e3,
            a.base_drag / 1e3,
        );
        largest = largest.max(step.relative);
        if step.relative >= MAX_STEP {
            failures.push(format!(
                "{name} {climb:?}: {:.2} % at Mach {:.3}",
                100.0 * step.relative,
                step.mach
            ));
        }
    }
    println!("{name}: worst step of the family {:.3} %", 100.0 * largest);
    failures
}

#[test]
fn installed_thrust_has_no_steps_on_climbs_of_the_default_engine() {
    let plant = Plant::build(&PlantParameters::repository_default()).expect("plant");
    let failures = family("pyCycle mixed flow", &plant, &ModeSchedule::default());
    assert!(
        failures.is_empty(),
        "steps of 1 % or more:\n{}",
        failures.join("\n")
    );
}

#[test]
fn installed_thrust_has_no_steps_on_climbs_of_the_high_mach_engine() {
    let plant = Plant::build(&PlantParameters {
        definition_file: "tbcc_turbofan.json".into(),
        ..PlantParameters::repository_default()
    })
    .expect("plant");
    let schedule = ModeSchedule {
        tt2_max: 800.0,
        ..ModeSchedule::default()
    };
    let failures = family("high-Mach turbine leg", &plant, &schedule);
    assert!(
        failures.is_empty(),
        "steps of 1 % or more:\n{}",
        failures.join("\n")
    );
}
