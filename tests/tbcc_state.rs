//! The combined engine's dynamic state is all in `EngineState`: an engine restored from its
//! serialized state (what an FMU state holds) continues exactly as the original, at every
//! point of the fixed climb of tests/tbcc_regression.rs, through the transition (where the
//! turbofan's run state changes) and after it.

mod support;

use support::climb::{self, inputs, DT};
use tbcc::tbcc::{EngineState, Plant, PlantParameters};

#[test]
fn a_restored_engine_continues_exactly_as_the_original() {
    let plant = Plant::build(&PlantParameters::repository_default()).expect("plant");
    let schedule = climb::schedule();
    let mut engine = climb::trimmed(&plant);
    let mut restores = 0;
    let mut warnings = 0;
    for k in 0..=climb::STEPS {
        let mach = climb::mach(k);
        if k % 100 == 50 {
            // Saved and restored here, then both run the next 60 sub-steps.
            let saved = serde_json::to_string(&engine).expect("serialize");
            let mut restored: EngineState = serde_json::from_str(&saved).expect("deserialize");
            let mut original = engine.clone();
            for j in 0..60 {
                let mach = mach + 1e-3 * f64::from(j);
                let a = original.advance(&plant, &inputs(mach), &schedule, DT);
                let b = restored.advance(&plant, &inputs(mach), &schedule, DT);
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
            .advance(&plant, &inputs(mach), &schedule, DT)
            .expect("step");
        warnings += usize::from(notes.warning.is_some());
    }
    println!("{restores} restores along the climb ({warnings} sub-steps with a warning)");
    assert_eq!(restores, 42);
}
