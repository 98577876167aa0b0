//! Cost of one inlet solution (schedule, five-shock system, capture trace, flow split),
//! of the installation drags, of one ramjet solution behind the inlet, of building an
//! inlet (design plus schedule table), of the shared-nozzle mixing of two streams and of
//! one installed ramjet-mode row (inlet, drags, ramjet, shared nozzle, base drag).
//!
//! Run with `cargo bench --bench inlet`. Each figure is the median over repeats of the
//! mean time per call across a sweep of flight Mach numbers from 0 to 5 (subsonic,
//! transonic, below, at and above design) at 15 km, with engine demands that exercise the
//! critical, supercritical, bypass and unstarted branches, with the scalar gas solves and
//! their function evaluations per solution (`tbcc::solver::counters`).

use std::hint::black_box;
use std::time::Instant;

use tbcc::flight::FlightState;
use tbcc::gas::FlowStation;
use tbcc::gas::GasModel;
use tbcc::inlet::drag::installation_drag;
use tbcc::inlet::{EngineDemand, Inlet};
use tbcc::installation::{
    InstalledRamjetMode, NozzleStream, SharedNozzle, SharedNozzleParameters,
    DEFAULT_DYNAMIC_PRESSURE,
};
use tbcc::ramjet::{Ramjet, RamjetParameters};
use tbcc::solver::counters;

const MACH_POINTS: usize = 101;
const SWEEPS_PER_REPEAT: usize = 5;
const REPEATS: usize = 21;

/// Median over `repeats` of the microseconds per call of `run`, which makes `calls` calls.
fn median_us_per_call(repeats: usize, calls: usize, mut run: impl FnMut()) -> f64 {
    let mut per_call: Vec<f64> = (0..repeats)
        .map(|_| {
            let start = Instant::now();
            run();
            start.elapsed().as_secs_f64() * 1e6 / calls as f64
        })
        .collect();
    per_call.sort_by(f64::total_cmp);
    per_call[repeats / 2]
}

fn main() {
    let inlet = Inlet::default_thermally_perfect().expect("default inlet");
    let flights: Vec<FlightState> = (0..MACH_POINTS)
        .map(|i| {
            let mach = 5.0 * i as f64 / (MACH_POINTS - 1) as f64;
            FlightState::new(mach, 15_000.0, 0.0).expect("flight condition")
        })
        .collect();
    // Corrected-flow demands are set relative to the critical one at each Mach number.
    let critical: Vec<f64> = flights
        .iter()
        .map(|f| {
            inlet
                .solve(f, EngineDemand::Critical)
                .expect("critical solution")
                .engine_corrected_flow
        })
        .collect();
    let calls = MACH_POINTS * SWEEPS_PER_REPEAT;
    let cases: [(&str, f64); 4] = [
        ("critical demand", 1.0),
        ("supercritical demand (1.2 x critical)", 1.2),
        ("bypass-held demand (0.95 x critical)", 0.95),
        ("unstart / spill demand (0.5 x critical)", 0.5),
    ];
    // Warm-up sweep (caches, clock) before anything is timed.
    for flight in &flights {
        let _ = black_box(inlet.solve(flight, EngineDemand::Critical));
    }
    println!("inlet solution, Mach 0-5 at 15 km, median of {REPEATS} repeats:");
    for (label, factor) in cases {
        let us = median_us_per_call(REPEATS, calls, || {
            for _ in 0..SWEEPS_PER_REPEAT {
                for (flight, w2c) in flights.iter().zip(&critical) {
                    let demand = EngineDemand::CorrectedFlow(factor * w2c);
                    let _ = black_box(inlet.solve(black_box(flight), demand));
                }
            }
        });
        // The work behind the figure: scalar gas solves and their evaluations per solution.
        let before = counters::snapshot();
        for (flight, w2c) in flights.iter().zip(&critical) {
            let _ = black_box(inlet.solve(flight, EngineDemand::CorrectedFlow(factor * w2c)));
        }
        let work = counters::snapshot() - before;
        println!(
            "  {label:<42} {us:8.2} us per solution; {:.0} gas solves ({:.0} evaluations)",
            work.gas_inversions as f64 / MACH_POINTS as f64,
            work.gas_inversion_evaluations as f64 / MACH_POINTS as f64
        );
    }
    let solutions: Vec<_> = flights
        .iter()
        .map(|f| inlet.solve(f, EngineDemand::Critical).expect("solution"))
        .collect();
    let us = median_us_per_call(REPEATS, calls, || {
        for _ in 0..SWEEPS_PER_REPEAT {
            for solution in &solutions {
                let _ = black_box(installation_drag(&inlet, black_box(solution)));
            }
        }
    });
    println!(
        "  {:<42} {us:8.2} us per call",
        "installation drags (spill, bleed, bypass)"
    );
    // Ramjet behind the inlet, Mach 2.5-5, combustor sized at Mach 2.5 for entry Mach 0.15.
    let ramjet_points: Vec<_> = solutions
        .iter()
        .zip(&flights)
        .filter(|(_, flight)| flight.mach >= 2.5)
        .map(|(solution, flight)| {
            (
                solution.engine_face,
                solution.free_stream_static.velocity,
                flight.ambient.pressure,
            )
        })
        .collect();
    let sizing = &solutions[flights
        .iter()
        .position(|f| f.mach >= 2.5)
        .expect("Mach 2.5 point")];
    let combustor_area = sizing
        .engine_face
        .static_from_mach(0.15)
        .and_then(|state| state.flow_area(sizing.engine_flow))
        .expect("combustor area");
    let ramjet = Ramjet::new(
        GasModel::thermally_perfect_jet_a(),
        RamjetParameters::with_combustor_area(combustor_area),
    )
    .expect("ramjet");
    for (entry, velocity, pressure) in &ramjet_points {
        ramjet
            .solve(entry, *velocity, *pressure, 0.8)
            .expect("ramjet solution");
    }
    let ramjet_calls = ramjet_points.len() * SWEEPS_PER_REPEAT;
    let us = median_us_per_call(REPEATS, ramjet_calls, || {
        for _ in 0..SWEEPS_PER_REPEAT {
            for (entry, velocity, pressure) in &ramjet_points {
                let _ = black_box(ramjet.solve(black_box(entry), *velocity, *pressure, 0.8));
            }
        }
    });
    println!(
        "  {:<42} {us:8.2} us per solution",
        "ramjet (phi = 0.8, Mach 2.5-5)"
    );
    installation_figures();
    let us = median_us_per_call(5, 1, || {
        let _ = black_box(Inlet::default_thermally_perfect());
    });
    println!(
        "  {:<42} {us:8.0} us per inlet",
        "Inlet::new (design + schedule table)"
    );
}

/// Shared-nozzle mixing of a turbofan-like and a ramjet-like stream, and installed
/// ramjet-mode rows on the q0 = 50 kPa path, Mach 2.25-5.
fn installation_figures() {
    let model = GasModel::thermally_perfect_jet_a();
    let stream = |flow: f64, pt: f64, tt: f64, f: f64| {
        let station = FlowStation::from_total_temperature(model.gas(f).expect("gas"), flow, pt, tt)
            .expect("station");
        NozzleStream {
            station,
            throat_area: station.choked_area().expect("throat"),
        }
    };
    let (turbofan, ramjet) = (
        stream(50.0, 2e5, 900.0, 0.02),
        stream(40.0, 1.5e5, 2200.0, 0.05),
    );
    let nozzle = SharedNozzle::new(
        model,
        SharedNozzleParameters {
            max_exit_area: 10.0,
            max_area_ratio: 12.0,
            gross_thrust_coefficient: 0.98,
        },
    )
    .expect("shared nozzle");
    let calls = 200;
    let us = median_us_per_call(REPEATS, calls, || {
        for _ in 0..calls {
            let _ = black_box(nozzle.solve(Some(black_box(&turbofan)), Some(&ramjet), 8e3));
        }
    });
    println!(
        "  {:<42} {us:8.2} us per solution",
        "shared nozzle, two streams mixed"
    );
    let engine = InstalledRamjetMode::default_thermally_perfect().expect("installed engine");
    let machs: Vec<f64> = (9..=20).map(|i| 0.25 * f64::from(i)).collect();
    let us = median_us_per_call(REPEATS, machs.len(), || {
        for &mach in &machs {
            let _ = black_box(engine.solve_on_path(black_box(mach), DEFAULT_DYNAMIC_PRESSURE));
        }
    });
    println!(
        "  {:<42} {us:8.2} us per row",
        "installed ramjet-mode row (q0 path, M 2.25-5)"
    );
}
