//! The spool dynamics of the high-Mach turbofan (`tbcc_turbofan.json`) in the combined
//! engine are steady at constant inputs with the FMU's default sub-step (`solver.subStep`
//! 20 ms): the previous inertias limit-cycled there (N1 alternating 61-73 %). For each
//! flight condition on the 50 kPa path the engine is trimmed at Mach 1.2, climbs at
//! 0.1 Mach/s with 5 ms sub-steps, then holds its inputs for 6 s at 20 ms sub-steps; the
//! spread of N1 and N2 over the last 3 s must stay within a tenth of a percent of design
//! speed. It prints every case's spread.

use tbcc::installation::constant_dynamic_pressure_altitude;
use tbcc::tbcc::mode::{ModeCommand, ModeSchedule};
use tbcc::tbcc::{EngineInputs, EngineState, Plant, PlantParameters};

/// The FMU's default `solver.subStep`, s.
const FMU_SUB_STEP: f64 = 0.02;
/// Sub-step of the climb to each condition, s (short, so the climb itself is not in question).
const CLIMB_SUB_STEP: f64 = 0.005;
/// Largest N1 or N2 spread allowed at constant inputs, percent of design speed.
const MAX_SPREAD: f64 = 0.1;

#[test]
fn spools_are_steady_at_the_default_sub_step() {
    let plant = Plant::build(&PlantParameters {
        definition_file: "tbcc_turbofan.json".into(),
        ..PlantParameters::repository_default()
    })
    .expect("plant");
    let schedule = ModeSchedule {
        // Above every held Mach number: the turbofan alone runs.
        transition_mach: 3.5,
        tt2_max: 800.0,
        ..ModeSchedule::default()
    };
    let mut worst: f64 = 0.0;
    println!(
        "{:>5} {:>5} | {:>7} {:>7} {:>7}",
        "Mach", "thr", "N1_%", "dN1_%", "dN2_%"
    );
    for mach in [1.5, 2.0, 2.5, 3.0] {
        for throttle in [0.6, 0.8, 1.0] {
            let inputs = |mach: f64| EngineInputs {
                mach,
                altitude: constant_dynamic_pressure_altitude(mach, 50e3).expect("path"),
                delta_isa: 0.0,
                throttle,
                afterburner: 1.0,
                command: ModeCommand::Automatic,
            };
            let mut engine = EngineState::new(&plant);
            let mut climb = 1.2;
            engine
                .trim(&plant, &inputs(climb), &schedule)
                .expect("trim");
            while climb < mach {
                climb = (climb + 0.1 * CLIMB_SUB_STEP).min(mach);
                engine
                    .advance(&plant, &inputs(climb), &schedule, CLIMB_SUB_STEP)
                    .expect("climb");
            }
            let mut n1 = Vec::new();
            let mut n2 = Vec::new();
            for _ in 0..(6.0 / FMU_SUB_STEP) as usize {
                engine
                    .advance(&plant, &inputs(mach), &schedule, FMU_SUB_STEP)
                    .expect("hold");
                n1.push(engine.outputs().n1);
                n2.push(engine.outputs().n2);
            }
            let spread = |values: &[f64]| {
                let last = &values[values.len() / 2..];
                last.iter().cloned().fold(f64::MIN, f64::max)
                    - last.iter().cloned().fold(f64::MAX, f64::min)
            };
            let (d1, d2) = (spread(&n1), spread(&n2));
            println!(
                "{mach:>5.2} {throttle:>5.2} | {:>7.2} {d1:>7.3} {d2:>7.3}",
                n1.last().unwrap()
            );
            worst = worst.max(d1).max(d2);
        }
    }
    println!("worst spread {worst:.3} % of design speed");
    assert!(
        worst <= MAX_SPREAD,
        "spools not steady at {FMU_SUB_STEP} s sub-steps: spread {worst} %"
    );
}
