//! Speed of the map-based turbofan off-design solution: prints microseconds, median
//! over repeats, for one point warm-started from a neighbour (Tt4 1 K away), one point
//! from a cold start (design unknowns, fresh Jacobian), and a 200-point Mach sweep
//! 0 to 3 at 35 000 ft (max dry, afterburner at maximum), warm starts with
//! continuation; for the pyCycle mixed-flow engine (its Tt4 3100 degR off-design point)
//! and for the high-Mach `tbcc_turbofan.json` (Tt4 5 % below its design). After each timing
//! the work of one run: element chains (Newton residual evaluations), iterations,
//! finite-difference Jacobians and gas inversions.
//! Run: `cargo bench --bench turbofan`; `cargo bench --bench turbofan -- WORDS` runs only
//! the figures whose "engine file: label" contains one of the words (for a profile under
//! callgrind).

use std::hint::black_box;
use std::time::Instant;

use tbcc::resources;
use tbcc::solver::counters::{self, WorkCounts};
use tbcc::turbofan::definition::FlightCondition;
use tbcc::turbofan::{EngineDefinition, OperatingPoint, PowerSetting, Turbofan};

const REPEATS: usize = 21;

/// The figures to run: those whose "engine file: label" contains one of the words after
/// `--` (all without words; cargo passes `--bench` itself).
struct Selection {
    words: Vec<String>,
}

impl Selection {
    fn from_args() -> Selection {
        Selection {
            words: std::env::args()
                .skip(1)
                .filter(|word| !word.starts_with('-'))
                .collect(),
        }
    }

    fn selects(&self, name: &str) -> bool {
        self.words.is_empty() || self.words.iter().any(|word| name.contains(word))
    }
}

/// Prints the median time of `repeats` runs of `run` with the work of the last run (the
/// solver counters' Newton iterations, element chains and Jacobians) and `run`'s detail.
fn median_us(label: &str, repeats: usize, mut run: impl FnMut() -> String) {
    let mut times = Vec::with_capacity(repeats);
    let mut detail = String::new();
    let mut work = WorkCounts::default();
    for _ in 0..repeats {
        let before = counters::snapshot();
        let start = Instant::now();
        detail = black_box(run());
        times.push(start.elapsed().as_secs_f64() * 1e6);
        work = counters::snapshot() - before;
    }
    times.sort_by(f64::total_cmp);
    println!(
        "{label:<58} {:>10.1} us (median of {repeats}; {detail}{} chains, {} iterations, {} \
         Jacobians, {} gas inversions)",
        times[repeats / 2],
        work.residual_evaluations,
        work.newton_iterations,
        work.jacobian_evaluations,
        work.gas_inversions,
    );
}

fn main() {
    let selection = Selection::from_args();
    for (file, tt4_k) in [
        ("pycycle_mixedflow.json", Some(3100.0 * 5.0 / 9.0)),
        ("tbcc_turbofan.json", None),
    ] {
        if FIGURES
            .iter()
            .any(|label| selection.selects(&format!("{file}: {label}")))
        {
            println!("engine {file}:");
            bench_engine(file, tt4_k, |label| {
                selection.selects(&format!("{file}: {label}"))
            });
        }
    }
}

const WARM: &str = "one OD point, warm (from Tt4 1 K away)";
const COLD: &str = "one OD point, cold (design unknowns, new Jacobian)";
const SWEEP: &str = "200-point Mach sweep 0-3 at 35 kft (converged points)";
const FIGURES: [&str; 3] = [WARM, COLD, SWEEP];

/// The three figures (those `selected`) for the engine `file` at off-design Tt4 `tt4_k`
/// (K; `None`: 5 % below the design Tt4).
fn bench_engine(file: &str, tt4_k: Option<f64>, selected: impl Fn(&str) -> bool) {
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
    let converged = |solved: bool| if solved { "" } else { "not converged; " }.to_string();
    if selected(WARM) {
        median_us(WARM, 201, || {
            toggle = !toggle;
            let point = if toggle { &neighbour } else { &od };
            converged(engine.solve(&mut solver, point).is_ok())
        });
    }
    if selected(COLD) {
        median_us(COLD, REPEATS, || {
            let mut solver = engine.off_design_solver();
            converged(engine.solve(&mut solver, &od).is_ok())
        });
    }
    if !selected(SWEEP) {
        return;
    }
    median_us(SWEEP, REPEATS, || {
        let mut solver = engine.off_design_solver();
        let converged = (0..200)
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
            .count();
        format!("{converged} converge; ")
    });
}
