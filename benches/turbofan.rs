//! Speed of the map-based turbofan off-design solution: prints microseconds, median
//! over repeats, for one point warm-started from a neighbour (Tt4 1 K away), one point
//! from a cold start (design unknowns, fresh Jacobian), and a 200-point Mach sweep
//! 0 to 3 at 35 000 ft (max dry, afterburner at maximum), warm starts with
//! continuation. Run: `cargo bench --bench turbofan`.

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
    let definition = EngineDefinition::from_json_path(
        resources::repository().join("engines/pycycle_mixedflow.json"),
    )
    .expect("definition");
    let engine = Turbofan::design(definition).expect("design");
    let od = OperatingPoint {
        tt4_k: 3100.0 * 5.0 / 9.0,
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
