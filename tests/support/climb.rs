//! The fixed climb of tests/tbcc_regression.rs for the tests that fly it too: Mach 0.3 to 4.5
//! at 1e-3 Mach per 10 ms sub-step on the 50 kPa constant-dynamic-pressure path, full throttle
//! and reheat, automatic mode with the transition at Mach 2.5 and the Tt2 limit at 580 K.

use tbcc::installation::constant_dynamic_pressure_altitude;
use tbcc::tbcc::mode::{ModeCommand, ModeSchedule};
use tbcc::tbcc::{EngineInputs, EngineState, Plant};

/// Sub-steps after the trim at Mach 0.3.
pub const STEPS: u32 = 4200;
/// Length of one sub-step, s.
pub const DT: f64 = 0.01;

/// The mode schedule of the climb.
pub fn schedule() -> ModeSchedule {
    ModeSchedule {
        tt2_max: 580.0,
        ..ModeSchedule::default()
    }
}

/// Flight Mach number at sub-step `k`.
pub fn mach(k: u32) -> f64 {
    0.3 + 1e-3 * f64::from(k)
}

/// The engine inputs at `mach` on the climb.
pub fn inputs(mach: f64) -> EngineInputs {
    EngineInputs {
        mach,
        altitude: constant_dynamic_pressure_altitude(mach, 50_000.0).expect("path"),
        delta_isa: 0.0,
        throttle: 1.0,
        afterburner: 1.0,
        command: ModeCommand::Automatic,
    }
}

/// An engine of `plant` trimmed at the start of the climb.
pub fn trimmed(plant: &Plant) -> EngineState {
    let mut engine = EngineState::new(plant);
    engine
        .trim(plant, &inputs(mach(0)), &schedule())
        .expect("trim");
    engine
}
