//! The combined engine's dynamic state is all in `EngineState`: an engine restored from its
//! serialized state (what an FMU state holds) continues exactly as the original, at every
//! point of the fixed climb of tests/tbcc_regression.rs, through the transition (where the
//! turbofan's run state changes) and after it.

use tbcc::installation::constant_dynamic_pressure_altitude;
use tbcc::tbcc::mode::{ModeCommand, ModeSchedule};
use tbcc::tbcc::{EngineInputs, EngineState, Plant, PlantParameters};

#[test]
fn a_restored_engine_continues_exactly_as_the_original() {
    let plant = Plant::build(&PlantParameters::repository_default()).expect("plant");
    let schedule = ModeSchedule {
        tt2_max: 580.0,
        ..ModeSchedule::default()
    };
    let inputs = |mach: f64| EngineInputs {
        mach,
        altitude: constant_dynamic_pressure_altitude(mach, 50_000.0).expect("path"),
        delta_isa: 0.0,
        throttle: 1.0,
        afterburner: 1.0,
        command: ModeCommand::Automatic,
    };
    let mut engine = EngineState::new(&plant);
    engine.trim(&plant, &inputs(0.3), &schedule).expect("trim");
    let mut restores = 0;
    let mut warnings = 0;
    for k in 0..=4200 {
        let mach = 0.3 + 1e-3 * f64::from(k);
        if k % 100 == 50 {
            // Saved and restored here, then both run the next 60 sub-steps.
            let saved = serde_json::to_string(&engine).expect("serialize");
            let mut restored: EngineState = serde_json::from_str(&saved).expect("deserialize");
            let mut original = engine.clone();
            for j in 0..60 {
                let mach = mach + 1e-3 * f64::from(j);
                let a = original.advance(&plant, &inputs(mach), &schedule, 0.01);
                let b = restored.advance(&plant, &inputs(mach), &schedule, 0.01);
                assert_eq!(
                    a.map(|n| n.warning).ok(),
                    b.map(|n| n.warning).ok(),
                    "Mach {mach}"
                );
                assert_eq!(original.outputs(), restored.outputs(), "Mach {mach}");
            }
            restores += 1;
        }
        let notes = engine
            .advance(&plant, &inputs(mach), &schedule, 0.01)
            .expect("step");
        warnings += usize::from(notes.warning.is_some());
    }
    println!("{restores} restores along the climb ({warnings} sub-steps with a warning)");
    assert_eq!(restores, 42);
}
