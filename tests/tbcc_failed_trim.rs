//! A turbofan trim that cannot succeed (flight Mach 0 at 12 km, full throttle: the LPC's
//! R-line at its bound) is remembered, not repeated every sub-step (issue 17 item 6): the
//! engine keeps giving finite outputs with the same warning, an engine restored from its
//! serialized state during the remembered failure continues exactly as the original, and
//! once the flight condition has moved to where the turbofan runs it is solved again.

use tbcc::tbcc::mode::{ModeCommand, ModeSchedule};
use tbcc::tbcc::{EngineInputs, EngineOutputs, EngineState, Plant, PlantParameters};

fn inputs(mach: f64, altitude: f64) -> EngineInputs {
    EngineInputs {
        mach,
        altitude,
        delta_isa: 0.0,
        throttle: 1.0,
        afterburner: 0.0,
        command: ModeCommand::TurbofanOnly,
    }
}

fn finite(outputs: &EngineOutputs) -> bool {
    let json = serde_json::to_value(outputs).expect("outputs");
    json.as_object()
        .expect("object")
        .values()
        .filter_map(|v| v.as_f64())
        .all(f64::is_finite)
}

#[test]
fn a_failed_trim_is_remembered_saved_with_the_state_and_retried_once_the_point_moves() {
    let plant = Plant::build(&PlantParameters::repository_default()).expect("plant");
    let schedule = ModeSchedule::default();
    let stuck = inputs(0.0, 12_000.0);
    // Initialization refuses the point; an engine flown into it fails its trim there.
    let refused = EngineState::new(&plant).trim(&plant, &stuck, &schedule);
    let message = refused
        .expect_err("turbofan only cannot run here")
        .to_string();
    assert!(message.contains("control.mode = 1"), "{message}");
    let mut engine = EngineState::new(&plant);
    let notes = engine
        .advance(&plant, &stuck, &schedule, 0.0)
        .expect("evaluation");
    let warning = notes.warning.expect("the turbofan cannot be trimmed here");
    assert!(warning.contains("turbofan not solved"), "{warning}");

    // 3 s of sub-steps (past the retry interval): the same warning and finite outputs in
    // each, and a restored copy, saved halfway, steps exactly as the original.
    let mut restored: Option<EngineState> = None;
    for k in 0..150 {
        if k == 75 {
            let saved = serde_json::to_string(&engine).expect("serialize");
            restored = Some(serde_json::from_str(&saved).expect("deserialize"));
        }
        let notes = engine
            .advance(&plant, &stuck, &schedule, 0.02)
            .expect("step");
        assert_eq!(
            notes.warning.as_deref(),
            Some(warning.as_str()),
            "sub-step {k}"
        );
        assert!(
            finite(engine.outputs()),
            "sub-step {k}: {:?}",
            engine.outputs()
        );
        if let Some(copy) = &mut restored {
            let copy_notes = copy.advance(&plant, &stuck, &schedule, 0.02).expect("step");
            assert_eq!(copy_notes, notes, "sub-step {k}");
            assert_eq!(copy.outputs(), engine.outputs(), "sub-step {k}");
        }
    }
    assert_eq!(engine.outputs().turbofan_flow, 0.0);

    // Down at sea level the turbofan is solved at once, and takes air from the next
    // sub-step (its demand reaches the inlet one sub-step late).
    for _ in 0..2 {
        let notes = engine
            .advance(&plant, &inputs(0.0, 0.0), &schedule, 0.02)
            .expect("step");
        assert_eq!(notes.warning, None);
    }
    assert!(engine.outputs().turbofan_flow > 0.0);
    assert!(engine.outputs().net_thrust > 0.0);
}
