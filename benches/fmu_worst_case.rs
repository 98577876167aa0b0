//! The slowest steps of the packed TbccEngine FMU over the whole declared input space
//! (issue 17 item 6): fmi2DoStep at 10 ms through the C API (loaded as an importer loads
//! it), on a grid of flight.Mach 0-5 x flight.altitude 0-30 km x control.throttle x
//! control.afterburner x control.mode, each point from a trimmed start (a fresh instance
//! initialized at the point). Prints the median, 99th percentile and maximum of the step
//! times, the share of steps that warned, the same per mode command, the slowest points with
//! their inputs and warning, and the initialization (trim) times. The solver's counters
//! (Newton iterations, chain evaluations) do not cross the FMU's C API, so they are not
//! printed here. Build the FMU first: `cargo run --release -p fmu -- --no-run`.
//!
//! `cargo bench --bench fmu_worst_case`

use fmi_importer::WARNING;
use std::time::Instant;

const STEP: f64 = 0.01;
/// Steps timed at each grid point after its trim (0.3 s of simulated time).
const STEPS_PER_POINT: usize = 30;
const MACHS: [f64; 11] = [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0];
const ALTITUDES: [f64; 13] = [
    0.0, 2_500.0, 5_000.0, 7_500.0, 10_000.0, 12_500.0, 15_000.0, 17_500.0, 20_000.0, 22_500.0,
    25_000.0, 27_500.0, 30_000.0,
];
const THROTTLES: [f64; 3] = [0.0, 0.5, 1.0];
const AFTERBURNERS: [f64; 2] = [0.0, 1.0];
/// control.mode: 0 automatic, 1 turbofan only, 2 ramjet only.
const MODES: [i32; 3] = [0, 1, 2];

/// One grid point's inputs.
#[derive(Debug, Clone, Copy)]
struct Point {
    mach: f64,
    altitude: f64,
    throttle: f64,
    afterburner: f64,
    mode: i32,
}

impl std::fmt::Display for Point {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "Mach {:.1}, {:>6.0} m, throttle {:.1}, afterburner {:.0}, mode {}",
            self.mach, self.altitude, self.throttle, self.afterburner, self.mode
        )
    }
}

/// What one grid point gave: its step times, us, and how its steps ended.
struct PointRun {
    point: Point,
    trim_us: f64,
    steps_us: Vec<f64>,
    warned_steps: usize,
    /// The first warning or error of the run, if any.
    message: Option<String>,
    /// The step was refused (fmi2Discard or worse): the rest of the point was not run.
    refused: bool,
}

fn run_point(fmu: &fmi_importer::Fmu, point: Point) -> Option<PointRun> {
    let instance = fmu.instantiate("worst case", true).expect("instantiate");
    // Warnings are logged (the step still returns fmi2OK); nothing else is.
    assert_eq!(
        instance.set_debug_logging(true, &["logStatusWarning"]),
        fmi_importer::OK
    );
    let d = &fmu.description;
    let set = |name: &str, value: f64| {
        let vr = d.vr(name).expect(name);
        assert!(instance.set_real(&[vr], &[value]) <= WARNING, "{name}");
    };
    set("flight.Mach", point.mach);
    set("flight.altitude", point.altitude);
    set("control.throttle", point.throttle);
    set("control.afterburner", point.afterburner);
    let mode = d.vr("control.mode").expect("control.mode");
    assert!(instance.set_integer(&[mode], &[point.mode]) <= WARNING);
    let start = Instant::now();
    if instance.initialize(0.0, None).is_err() {
        println!("  not initialized at {point}: {}", instance.last_message());
        return None;
    }
    let trim_us = start.elapsed().as_secs_f64() * 1e6;
    let mut run = PointRun {
        point,
        trim_us,
        steps_us: Vec::with_capacity(STEPS_PER_POINT),
        warned_steps: 0,
        message: None,
        refused: false,
    };
    let mut time = 0.0;
    for _ in 0..STEPS_PER_POINT {
        instance.clear_messages();
        let start = Instant::now();
        let status = instance.do_step(time, STEP);
        run.steps_us.push(start.elapsed().as_secs_f64() * 1e6);
        time += STEP;
        let messages = instance.messages();
        if let Some(first) = messages.first() {
            run.warned_steps += 1;
            run.message.get_or_insert_with(|| first.message.clone());
        }
        if status > WARNING {
            run.refused = true;
            break;
        }
    }
    Some(run)
}

/// The `q`-quantile of sorted `values` (nearest rank).
fn quantile(sorted: &[f64], q: f64) -> f64 {
    let rank = ((q * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len());
    sorted[rank - 1]
}

/// Prints median, 99th percentile and maximum of `times`, us.
fn summary(label: &str, times: &mut [f64]) {
    if times.is_empty() {
        return;
    }
    times.sort_by(f64::total_cmp);
    let median = quantile(times, 0.5);
    let p99 = quantile(times, 0.99);
    println!(
        "{label:<34} {:>7} steps  median {median:>9.1} us  p99 {p99:>10.1} us  max {:>10.1} us  \
         p99/median {:>6.1}",
        times.len(),
        times[times.len() - 1],
        p99 / median
    );
}

fn main() {
    let fmu = fmi_importer::packed::load("TbccEngine");
    let mut points = Vec::new();
    for &mach in &MACHS {
        for &altitude in &ALTITUDES {
            for &throttle in &THROTTLES {
                for &afterburner in &AFTERBURNERS {
                    for &mode in &MODES {
                        points.push(Point {
                            mach,
                            altitude,
                            throttle,
                            afterburner,
                            mode,
                        });
                    }
                }
            }
        }
    }
    println!(
        "{} grid points x {STEPS_PER_POINT} steps of {} ms, each from a trimmed start",
        points.len(),
        STEP * 1e3
    );
    let started = Instant::now();
    let runs: Vec<PointRun> = points.iter().filter_map(|&p| run_point(&fmu, p)).collect();
    println!(
        "ran in {:.1} s; {} points not initialized, {} points with a refused step",
        started.elapsed().as_secs_f64(),
        points.len() - runs.len(),
        runs.iter().filter(|r| r.refused).count()
    );

    let steps = runs.iter().map(|r| r.steps_us.len()).sum::<usize>();
    let warned = runs.iter().map(|r| r.warned_steps).sum::<usize>();
    println!(
        "steps that logged a warning: {warned} of {steps} ({:.1} %)",
        100.0 * warned as f64 / steps as f64
    );
    let mut all: Vec<f64> = runs.iter().flat_map(|r| r.steps_us.clone()).collect();
    summary("fmi2DoStep, all points", &mut all);
    for mode in MODES {
        let mut times: Vec<f64> = runs
            .iter()
            .filter(|r| r.point.mode == mode)
            .flat_map(|r| r.steps_us.clone())
            .collect();
        summary(&format!("fmi2DoStep, control.mode = {mode}"), &mut times);
    }
    let mut warning: Vec<f64> = runs
        .iter()
        .filter(|r| r.warned_steps > 0)
        .flat_map(|r| r.steps_us.clone())
        .collect();
    summary("fmi2DoStep, points that warned", &mut warning);
    let mut trims: Vec<f64> = runs.iter().map(|r| r.trim_us).collect();
    summary("initialization (trim), per point", &mut trims);

    let mut slowest: Vec<(f64, &PointRun)> = runs
        .iter()
        .map(|r| (r.steps_us.iter().copied().fold(0.0, f64::max), r))
        .collect();
    slowest.sort_by(|a, b| b.0.total_cmp(&a.0));
    println!("slowest points (their slowest step, their median step):");
    for (max, run) in slowest.iter().take(10) {
        let mut times = run.steps_us.clone();
        times.sort_by(f64::total_cmp);
        let message = run.message.as_deref().unwrap_or("");
        println!(
            "  {max:>10.1} us  {:>9.1} us  {}  {}",
            quantile(&times, 0.5),
            run.point,
            message.chars().take(160).collect::<String>()
        );
    }
}
