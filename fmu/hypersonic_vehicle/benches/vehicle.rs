//! Cost of one HypersonicVehicle communication step (fmi2DoStep without the C layer).
//!
//! Run with `cargo bench --bench vehicle`. The vehicle flies with a constant 2 x 1.2 MN to
//! three flight conditions; from each, a repeat copies it and times the steps that fly the
//! next 2 s, so that the condition stays the same. Each figure is the median over repeats of
//! the mean time per step: a 10 ms step is one RK4 sub-step at the default `solver.maxStep`,
//! a 1 s step a hundred.

use std::hint::black_box;
use std::time::Instant;

use fmi_export::{Context, FmuModel, Logger, Values};
use hypersonic_vehicle_model::HypersonicVehicle;
use hypersonic_vehicle_model::Var;

/// Flight time timed in one repeat [s].
const SECONDS_PER_REPEAT: f64 = 2.0;
const REPEATS: usize = 31;

/// The vehicle and its value store after `seconds` of flight at constant thrust.
fn flown(seconds: f64) -> (HypersonicVehicle, Values) {
    let info = HypersonicVehicle::info();
    let mut values = Values::start(&info.variables);
    let log = Logger::silent();
    let mut model = HypersonicVehicle::instantiate(&Context::default()).unwrap();
    model.exit_initialization(0.0, &mut values, &log).unwrap();
    values.set_real(Var::EngineThrust, 1.2e6);
    values.set_real(Var::EngineFuelFlow, 40.0);
    let steps = (seconds / 0.01).round() as usize;
    for k in 0..steps {
        model
            .do_step(k as f64 * 0.01, 0.01, &mut values, &log)
            .unwrap();
    }
    (model, values)
}

/// Median over repeats of the microseconds per do_step of length `step`.
fn median_us_per_step(start: &(HypersonicVehicle, Values), step: f64) -> f64 {
    let log = Logger::silent();
    let steps = (SECONDS_PER_REPEAT / step).round() as usize;
    let mut per_step: Vec<f64> = (0..REPEATS)
        .map(|_| {
            let (mut model, mut values) = start.clone();
            let begin = Instant::now();
            for k in 0..steps {
                let status = model.do_step(k as f64 * step, black_box(step), &mut values, &log);
                black_box(status).unwrap();
            }
            begin.elapsed().as_secs_f64() * 1e6 / steps as f64
        })
        .collect();
    per_step.sort_by(f64::total_cmp);
    per_step[REPEATS / 2]
}

fn main() {
    println!(
        "HypersonicVehicle do_step, median of {REPEATS} repeats of {SECONDS_PER_REPEAT} s of flight"
    );
    for (name, seconds) in [
        ("take-off roll (t = 2 s)", 2.0),
        ("transonic climb (t = 40 s)", 40.0),
        ("constant-q climb, Mach 4 (t = 120 s)", 120.0),
    ] {
        let start = flown(seconds);
        let short = median_us_per_step(&start, 0.01);
        let long = median_us_per_step(&start, 1.0);
        println!("{name:<38} 10 ms step {short:>7.2} us   1 s step {long:>8.1} us");
    }
}
