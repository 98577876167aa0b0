//! Cost of the 10 ms engine sub-step (`EngineState::advance`) with frozen or equilibrium
//! chemistry, for instruction counts that the machine's load does not move (docs/gas.md
//! 9.7, Speed):
//!
//! ```sh
//! cargo build --release --example equilibrium_step_cost
//! valgrind --tool=callgrind --toggle-collect='equilibrium_step_cost::measured_steps' \
//!     target/release/examples/equilibrium_step_cost SCENARIO CHEMISTRY STEPS RAMP
//! ```
//!
//! SCENARIO `ramjet` (Mach 4, 21.4 km, after 6 s in ramjet mode), `dry` (turbofan, Mach
//! 0.8, sea level, max dry) or `reheat` (Mach 2, 12.5 km, max reheat); CHEMISTRY `frozen`
//! or `equilibrium`; STEPS sub-steps measured; RAMP the Mach number added per sub-step
//! (0.001: 0.1 Mach/s). Prints the wall-clock time per sub-step and the solver's work
//! counters; callgrind's "Collected" over STEPS is the instruction count.
use tbcc::gas::Chemistry;
use tbcc::solver::counters;
use tbcc::tbcc::mode::{ModeCommand, ModeSchedule};
use tbcc::tbcc::{EngineInputs, EngineState, Plant, PlantParameters};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let scenario = args.get(1).map(String::as_str).unwrap_or("ramjet");
    let chemistry = match args.get(2).map(String::as_str) {
        Some("frozen") => Chemistry::Frozen,
        _ => Chemistry::Equilibrium,
    };
    let steps: u32 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(200);
    // Mach change per 10 ms step (0.001: 0.1 Mach/s, the fastest climb).
    let ramp: f64 = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(0.0);
    let plant = Plant::build(&PlantParameters {
        chemistry,
        ..PlantParameters::repository_default()
    })
    .unwrap();
    let (mach, altitude, afterburner, transition_mach, settle) = match scenario {
        "ramjet" => (4.0, 21_370.0, 0.0, 2.0, 6.0),
        "dry" => (0.8, 0.0, 0.0, 2.5, 0.0),
        _ => (2.0, 12_527.0, 1.0, 2.5, 0.0),
    };
    let inputs = EngineInputs {
        mach,
        altitude,
        delta_isa: 0.0,
        throttle: 1.0,
        afterburner,
        command: ModeCommand::Automatic,
    };
    let schedule = ModeSchedule {
        transition_mach,
        ..ModeSchedule::default()
    };
    let mut engine = EngineState::new(&plant);
    engine.trim(&plant, &inputs, &schedule).unwrap();
    let mut t = 0.0;
    while t < settle - 1e-9 {
        engine.advance(&plant, &inputs, &schedule, 0.01).unwrap();
        t += 0.01;
    }
    let before = counters::snapshot();
    let clock = std::time::Instant::now();
    measured_steps(&plant, &mut engine, inputs, &schedule, steps, ramp);
    let us = clock.elapsed().as_secs_f64() * 1e6 / f64::from(steps);
    let w = counters::snapshot() - before;
    let per = |x: u64| x as f64 / f64::from(steps);
    println!(
        "{scenario} {chemistry:?}: {us:.1} us/step, mode {}; per step {:.2} solves {:.2} iterations {:.2} residuals {:.3} jacobians {:.1} gas inversions",
        engine.outputs().mode,
        per(w.newton_solves),
        per(w.newton_iterations),
        per(w.residual_evaluations),
        per(w.jacobian_evaluations),
        per(w.gas_inversions)
    );
}

/// The measured sub-steps: callgrind's `--toggle-collect` counts inside this function only.
#[inline(never)]
fn measured_steps(
    plant: &Plant,
    engine: &mut EngineState,
    mut inputs: EngineInputs,
    schedule: &ModeSchedule,
    steps: u32,
    ramp: f64,
) {
    for _ in 0..steps {
        inputs.mach += ramp;
        engine.advance(plant, &inputs, schedule, 0.01).unwrap();
    }
}
