//! Points where a Mach number comes out as 1 up to round-off (a sonic nozzle exit at idle on
//! the ground, flight at Mach 1): the engine trims there instead of failing with "upstream
//! Mach number of a normal shock = 0.9999999999999997 is outside the valid range [1, 30]",
//! which refused fmi2ExitInitializationMode at valid inputs (found by a grid over the whole
//! declared input space, benches/fmu_worst_case.rs).

use tbcc::tbcc::mode::{ModeCommand, ModeSchedule};
use tbcc::tbcc::{EngineInputs, EngineState, Plant, PlantParameters};

#[test]
fn the_engine_trims_where_a_mach_number_is_one_up_to_round_off() {
    let plant = Plant::build(&PlantParameters::repository_default()).expect("plant");
    let schedule = ModeSchedule::default();
    // (Mach, altitude m, throttle, afterburner, mode) of the grid points that failed.
    let points = [
        (0.0, 0.0, 0.0, 0.0, ModeCommand::Automatic),
        (0.0, 0.0, 1.0, 1.0, ModeCommand::Automatic),
        (0.5, 27_500.0, 1.0, 0.0, ModeCommand::Automatic),
        (1.0, 0.0, 0.0, 0.0, ModeCommand::Automatic),
        (1.0, 0.0, 0.0, 0.0, ModeCommand::TurbofanOnly),
    ];
    for (mach, altitude, throttle, afterburner, command) in points {
        let inputs = EngineInputs {
            mach,
            altitude,
            delta_isa: 0.0,
            throttle,
            afterburner,
            command,
        };
        let mut engine = EngineState::new(&plant);
        let trimmed = engine.trim(&plant, &inputs, &schedule);
        assert!(trimmed.is_ok(), "{inputs:?}: {:?}", trimmed.err());
        for _ in 0..10 {
            engine
                .advance(&plant, &inputs, &schedule, 0.01)
                .unwrap_or_else(|e| panic!("{inputs:?}: {e}"));
        }
        assert!(engine.outputs().installed_thrust.is_finite(), "{inputs:?}");
    }
}
