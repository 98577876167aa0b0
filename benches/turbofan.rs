//! Speed of the map-based turbofan off-design solution: prints microseconds, median
//! over repeats, for one point warm-started from a neighbour (Tt4 1 K away), one point
//! from a cold start (design unknowns, fresh Jacobian), and a 200-point Mach sweep
//! 0 to 3 at 35 000 ft (max dry, afterburner at maximum), warm starts with
//! continuation; for the pyCycle mixed-flow engine (its Tt4 3100 degR off-design point)
//! and for the high-Mach `tbcc_turbofan.json` (Tt4 5 % below its design). The figure after
//! each timing is the Newton residual evaluations (element chains) of one run.
//! Run: `cargo bench --bench turbofan`.

use std::hint::black_box;
use std::time::Instant;

use tbcc::resources;
use tbcc::turbofan::definition::FlightCondition;
use tbcc::turbofan::{EngineDefinition, OperatingPoint, PowerSetting, Turbofan};

const REPEATS: usize = 21;

fn median_us(label: &str, repeats: usize, mut run: impl FnMut() -> usize) {
    let mut times = Vec::with_capacity(repeats);
    let mut detail = 0;
    for _ in 0..repeats {
        let start = Instant::now();
        detail = black_box(run());
        times.push(start.elapsed().as_secs_f64() * 1e6);
    }
    times.sort_by(f64::total_cmp);
    println!(
        "{label:<58} {:>10.1} us (median of {repeats}; {detail})",
        times[repeats / 2]
    );
}

fn main() {
    for (file, tt4_k) in [
        ("pycycle_mixedflow.json", Some(3100.0 * 5.0 / 9.0)),
        ("tbcc_turbofan.json", None),
    ] {
        println!("engine {file}:");
        bench_engine(file, tt4_k);
    }
}

/// The three figures for the engine `file` at off-design Tt4 `tt4_k` (K; `None`: 5 %
/// below the design Tt4).
fn bench_engine(file: &str, tt4_k: Option<f64>) {
    let definition =
        EngineDefinition::from_json_path(resources::repository().join("engines").join(file))
            .expect("definition");
    let engine = Turbofan::design(definition).expect("design");
    let od = OperatingPoint {
        tt4_k: tt4_k.unwrap_or(0.95 * engine.design_point().tt4_k),
        ..engine.design_point()
    };
    let neighbour = OperatingPoint {
        tt4_k: od.tt4_k + 1.0,
        ..od
    };

    let mut solver = engine.off_design_solver();
    engine.solve(&mut solver, &od).expect("OD point");
    let mut toggle = false;
    median_us("one OD point, warm (from Tt4 1 K away)", 201, || {
        toggle = !toggle;
        let point = if toggle { &neighbour } else { &od };
        engine
            .solve(&mut solver, point)
            .map_or(0, |s| s.residual_evaluations)
    });
    median_us(
        "one OD point, cold (design unknowns, new Jacobian)",
        REPEATS,
        || {
            let mut solver = engine.off_design_solver();
            engine
                .solve(&mut solver, &od)
                .map_or(0, |s| s.residual_evaluations)
        },
    );
    median_us(
        "200-point Mach sweep 0-3 at 35 kft (converged points)",
        REPEATS,
        || {
            let mut solver = engine.off_design_solver();
            (0..200)
                .filter(|i| {
                    let flight = FlightCondition {
                        mach: 3.0 * f64::from(*i) / 199.0,
                        ..engine.design_point().flight
                    };
                    engine
                        .operating_point(
                            flight,
                            PowerSetting {
                                throttle: 1.0,
                                afterburner: 1.0,
                            },
                        )
                        .and_then(|point| engine.solve_continued(&mut solver, &point))
                        .is_ok()
                })
                .count()
        },
    );
}
