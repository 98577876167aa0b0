//! Cost of one 10 ms engine sub-step (`EngineState::advance`, what fmi2DoStep at a 10 ms
//! communication step runs once, without the FMI layer) in each mode and through the
//! transition, for the repository's default engine (the high-Mach `tbcc_turbofan.json`) and
//! for pyCycle's mixed-flow `pycycle_mixedflow.json`, with the work behind each figure: Newton solves, iterations,
//! residual evaluations (one element chain each for the turbofan), finite-difference
//! Jacobians and scalar gas inversions per step, from `tbcc::solver::counters`. Each
//! timing is the median of repeated runs of the same 500 steps from a saved state, with
//! the spread (min to max of the runs).
//!
//! `cargo bench --bench engine_step` (all scenarios), `cargo bench --bench engine_step --
//! WORDS`: only the scenarios whose "engine file: label" contains one of the words (for a
//! profile under callgrind, with `TBCC_BENCH_REPEATS` to set the repeats).

use std::time::Instant;

use tbcc::solver::counters::{self, WorkCounts};
use tbcc::tbcc::mode::{ModeCommand, ModeSchedule};
use tbcc::tbcc::{EngineInputs, EngineState, Plant, PlantParameters};

const DT: f64 = 0.01;
const STEPS: u32 = 500;
const REPEATS: usize = 15;

/// Repeats of each scenario: `TBCC_BENCH_REPEATS`, else [`REPEATS`].
fn repeats() -> usize {
    std::env::var("TBCC_BENCH_REPEATS")
        .ok()
        .and_then(|value| value.parse().ok())
        .filter(|&count| count > 0)
        .unwrap_or(REPEATS)
}

/// A label, the flight and power, the transition Mach number and the time to fly before
/// timing, s; the engine is trimmed at `trim_mach` and flown at `mach`, which rises by
/// `mach_rate` (1/s) and the altitude by `climb_rate` (m/s) over the timed steps.
struct Scenario {
    label: &'static str,
    trim_mach: f64,
    mach: f64,
    altitude: f64,
    afterburner: f64,
    transition_mach: f64,
    settle: f64,
    mach_rate: f64,
    climb_rate: f64,
}

const SCENARIOS: [Scenario; 6] = [
    Scenario {
        label: "turbofan, Mach 0.8, sea level, max dry",
        trim_mach: 0.8,
        mach: 0.8,
        altitude: 0.0,
        afterburner: 0.0,
        transition_mach: 2.5,
        settle: 0.0,
        mach_rate: 0.0,
        climb_rate: 0.0,
    },
    Scenario {
        label: "turbofan, Mach 2.0, 12.5 km, max reheat",
        trim_mach: 2.0,
        mach: 2.0,
        altitude: 12_527.0,
        afterburner: 1.0,
        transition_mach: 2.5,
        settle: 0.0,
        mach_rate: 0.0,
        climb_rate: 0.0,
    },
    Scenario {
        label: "turbofan, Mach 2.45, 15.4 km, max reheat",
        trim_mach: 2.45,
        mach: 2.45,
        altitude: 15_370.0,
        afterburner: 1.0,
        transition_mach: 2.5,
        settle: 0.0,
        mach_rate: 0.0,
        climb_rate: 0.0,
    },
    Scenario {
        // A climb of the default mission's kind: the flight condition changes every step.
        label: "turbofan climb from Mach 1.5, 11 km, max reheat",
        trim_mach: 1.5,
        mach: 1.5,
        altitude: 11_000.0,
        afterburner: 1.0,
        transition_mach: 2.5,
        settle: 0.0,
        mach_rate: 0.02,
        climb_rate: 50.0,
    },
    Scenario {
        // Trimmed as a turbofan inside the hysteresis band, so the transition starts with the
        // first step at Mach 2.5.
        label: "transition, Mach 2.5, 15.4 km (valve travel)",
        trim_mach: 2.45,
        mach: 2.5,
        altitude: 15_370.0,
        afterburner: 1.0,
        transition_mach: 2.5,
        settle: 0.6,
        mach_rate: 0.0,
        climb_rate: 0.0,
    },
    Scenario {
        label: "ramjet, Mach 4.0, 21.4 km",
        trim_mach: 4.0,
        mach: 4.0,
        altitude: 21_370.0,
        afterburner: 0.0,
        transition_mach: 2.0,
        settle: 6.0,
        mach_rate: 0.0,
        climb_rate: 0.0,
    },
];

fn per_step(total: u64) -> f64 {
    total as f64 / f64::from(STEPS)
}

fn run(plant: &Plant, tt2_max: f64, scenario: &Scenario) {
    let inputs = EngineInputs {
        mach: scenario.mach,
        altitude: scenario.altitude,
        delta_isa: 0.0,
        throttle: 1.0,
        afterburner: scenario.afterburner,
        command: ModeCommand::Automatic,
    };
    let schedule = ModeSchedule {
        transition_mach: scenario.transition_mach,
        tt2_max,
        ..ModeSchedule::default()
    };
    let trim_inputs = EngineInputs {
        mach: scenario.trim_mach,
        ..inputs
    };
    let mut engine = EngineState::new(plant);
    if let Err(error) = engine.trim(plant, &trim_inputs, &schedule) {
        println!("  {:<48} trim failed: {error}", scenario.label);
        return;
    }
    let mut t = 0.0;
    while t < scenario.settle - 1e-9 {
        engine
            .advance(plant, &inputs, &schedule, DT)
            .expect("settle");
        t += DT;
    }
    let start = engine.clone();
    let mut work = WorkCounts::default();
    let mut warned = 0;
    let mut first_warning = None;
    let repeats = repeats();
    let mut times: Vec<f64> = (0..repeats)
        .map(|_| {
            engine.clone_from(&start);
            warned = 0;
            let before = counters::snapshot();
            let clock = Instant::now();
            for step in 0..STEPS {
                let flown = f64::from(step) * DT;
                let inputs = EngineInputs {
                    mach: inputs.mach + scenario.mach_rate * flown,
                    altitude: inputs.altitude + scenario.climb_rate * flown,
                    ..inputs
                };
                let notes = engine.advance(plant, &inputs, &schedule, DT).expect("step");
                if let Some(warning) = notes.warning {
                    warned += 1;
                    first_warning.get_or_insert(warning);
                }
            }
            let elapsed = clock.elapsed().as_secs_f64() * 1e6 / f64::from(STEPS);
            work = counters::snapshot() - before;
            elapsed
        })
        .collect();
    times.sort_by(f64::total_cmp);
    println!(
        "  {:<48} {:>8.2} us  (spread {:.2} to {:.2}); mode at the end {}",
        scenario.label,
        times[repeats / 2],
        times[0],
        times[repeats - 1],
        engine.outputs().mode
    );
    println!(
        "  {:<48} per step: {:.2} Newton solves, {:.2} iterations, {:.2} residual evaluations, \
         {:.3} Jacobians, {:.1} gas inversions ({:.1} evaluations)",
        "",
        per_step(work.newton_solves),
        per_step(work.newton_iterations),
        per_step(work.residual_evaluations),
        per_step(work.jacobian_evaluations),
        per_step(work.gas_inversions),
        per_step(work.gas_inversion_evaluations),
    );
    if let Some(warning) = first_warning {
        println!(
            "  {:<48} {warned} of {STEPS} steps warned, first: {warning}",
            ""
        );
    }
}

fn main() {
    // The words after `--` (cargo passes `--bench` itself).
    let filters: Vec<String> = std::env::args()
        .skip(1)
        .filter(|word| !word.starts_with('-'))
        .collect();
    let selected = |name: &str| filters.is_empty() || filters.iter().any(|f| name.contains(f));
    // (definition file, fan-face temperature limit of the schedule, K): the default engine
    // and pyCycle's mixed-flow turbofan, the validation case.
    let engines = [
        (
            tbcc::tbcc::plant::DEFAULT_DEFINITION_FILE,
            ModeSchedule::default().tt2_max,
        ),
        ("pycycle_mixedflow.json", 580.0),
    ];
    for (definition_file, tt2_max) in engines {
        let label = |scenario: &Scenario| format!("{definition_file}: {}", scenario.label);
        if !SCENARIOS.iter().any(|scenario| selected(&label(scenario))) {
            continue;
        }
        let parameters = PlantParameters {
            definition_file: definition_file.into(),
            ..PlantParameters::repository_default()
        };
        let plant = match Plant::build(&parameters) {
            Ok(plant) => plant,
            Err(error) => {
                println!("{definition_file}: plant not built: {error}");
                continue;
            }
        };
        println!("engine {definition_file}, limits.Tt2Max {tt2_max} K, 10 ms sub-steps:");
        for scenario in &SCENARIOS {
            if selected(&label(scenario)) {
                run(&plant, tt2_max, scenario);
            }
        }
    }
}
