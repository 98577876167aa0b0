//! Speed of the cycle elements and the Newton solver on the turbofan of
//! `resources/engines/pycycle_mixedflow.json` at its design flight condition: one
//! evaluation of the off-design residuals (the whole element chain on the scaled maps,
//! with the flight state), a warm-started solve after a 1 K step in Tt4, and a cold solve
//! from a start 5 % off the design unknowns (fresh Jacobian). Prints the median over
//! repeats. Run: `cargo bench --bench cycle_solver`.

use std::hint::black_box;
use std::time::Instant;

use tbcc::resources;
use tbcc::turbofan::{EngineDefinition, OperatingPoint, Turbofan};

const REPEATS: usize = 31;

/// Median wall time of `calls` calls of `work`, in microseconds per call.
fn median_us(calls: usize, mut work: impl FnMut()) -> f64 {
    let mut samples: Vec<f64> = (0..REPEATS)
        .map(|_| {
            let start = Instant::now();
            for _ in 0..calls {
                work();
            }
            start.elapsed().as_secs_f64() * 1e6 / calls as f64
        })
        .collect();
    samples.sort_by(f64::total_cmp);
    samples[REPEATS / 2]
}

fn main() {
    let definition = EngineDefinition::from_json_path(
        resources::repository().join("engines/pycycle_mixedflow.json"),
    )
    .expect("definition");
    let engine = Turbofan::design(definition).expect("design converges");
    let design_point = engine.design_point();
    let design = *engine.design_unknowns();
    let performance = engine.design_performance();
    println!(
        "design point: Fn {:.1} N, fuel {:.4} kg/s",
        performance.net_thrust_n, performance.fuel_flow_kg_s
    );
    for (statics, label) in [
        (true, "static states solved at every element exit"),
        (
            false,
            "static states only at the mixer and nozzle (as the solve runs)",
        ),
    ] {
        let evaluation = median_us(200, || {
            engine
                .off_design_residuals(&design_point, black_box(&design), statics)
                .expect("design point evaluates");
        });
        println!("residual evaluation, {label}: {evaluation:.2} us median");
    }

    // Warm start: alternate Tt4 by 1 K around design, each solve from the last solution.
    let cooler = OperatingPoint {
        tt4_k: design_point.tt4_k - 1.0,
        ..design_point
    };
    let mut warm = engine.off_design_solver();
    let (mut evaluations, mut solves, mut high) = (0, 0, false);
    let warm_time = median_us(50, || {
        high = !high;
        let point = if high { &cooler } else { &design_point };
        let solution = engine
            .solve(&mut warm, point)
            .expect("warm solve converges");
        evaluations += solution.residual_evaluations;
        solves += 1;
    });
    println!(
        "warm-started solve, 1 K step in Tt4: {warm_time:.2} us median, {:.1} residual evaluations on average",
        evaluations as f64 / solves as f64
    );

    // Cold: fresh Jacobian, start 5 % off the design airflow and bypass ratio.
    let mut start = design;
    start.airflow *= 0.95;
    start.bypass_ratio *= 1.05;
    let mut cold = engine.off_design_solver();
    let cold_time = median_us(10, || {
        cold.set_start(&design_point, &start);
        engine
            .solve(&mut cold, &design_point)
            .expect("cold solve converges");
    });
    println!("cold solve from 5 % off design: {cold_time:.2} us median");
}
