//! Cost of the packed FMUs through the C API, loaded with libloading as an importer loads
//! them: fmi2DoStep at a 10 ms communication step in each mode and in the transition, with
//! frozen and with equilibrium burner chemistry (gas.chemistry 0 and 1),
//! fmi2Instantiate, fmi2GetFMUstate/fmi2SetFMUstate, the FMU file size and the resident
//! memory of 1 and 1000 instances (per instance). Each timing is the median of repeated runs with the spread
//! (min to max of the runs). Build the FMUs first: `cargo run --release -p fmu -- --no-run`.
//!
//! `cargo bench --bench fmu_api`; words after `--` select the fmi2DoStep scenarios whose
//! label holds one of them and leave out the rest (the instance, state and memory figures).

use fmi_importer::{FmuState, Instance, OK, WARNING};
use std::time::Instant;

const STEP: f64 = 0.01;
const REPEATS: usize = 15;

/// Median and spread of `REPEATS` runs of `run`, each timing `per_run` operations.
fn measure(label: &str, per_run: usize, mut run: impl FnMut()) {
    let mut samples: Vec<f64> = (0..REPEATS)
        .map(|_| {
            let start = Instant::now();
            run();
            start.elapsed().as_secs_f64() * 1e6 / per_run as f64
        })
        .collect();
    samples.sort_by(f64::total_cmp);
    println!(
        "{label:<58} {:>10.3} us  (spread {:.3} to {:.3})",
        samples[REPEATS / 2],
        samples[0],
        samples[REPEATS - 1]
    );
}

fn resident_kib() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap_or_default();
    statm
        .split_whitespace()
        .nth(1)
        .and_then(|p| p.parse::<u64>().ok())
        .unwrap_or(0)
        * 4
}

/// A label, the inputs and parameters to set before initialization, the inputs to set after
/// it, and the time to fly before timing, s.
type Scenario<'a> = (&'a str, &'a [(&'a str, f64)], &'a [(&'a str, f64)], f64);

/// Sets the inputs of a scenario that the model has (later models add inputs).
fn apply(instance: &Instance, inputs: &[(&str, f64)]) {
    let d = &instance.fmu.description;
    for (name, value) in inputs {
        if let Ok(vr) = d.vr(name) {
            assert_eq!(instance.set_real(&[vr], &[*value]), OK, "{name} = {value}");
        }
    }
}

fn main() {
    // The words after `--` (cargo passes `--bench` itself).
    let filters: Vec<String> = std::env::args()
        .skip(1)
        .filter(|word| !word.starts_with('-'))
        .collect();
    let selected = |label: &str| filters.is_empty() || filters.iter().any(|f| label.contains(f));
    let fmu = fmi_importer::packed::load("TbccEngine");
    let path = fmi_importer::packed::fmu_dir().join("TbccEngine.fmu");
    let size = std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
    println!("TbccEngine.fmu: {:.1} KiB", size as f64 / 1024.0);
    let outputs: Vec<u32> = fmu
        .description
        .variables
        .iter()
        .filter(|v| v.causality == "output" && v.type_name == "Real")
        .map(|v| v.value_reference)
        .collect();

    // Each mode from a saved FMU state, so that every repeat times the same steps.
    let scenarios: [Scenario; 4] = [
        (
            "turbofan, Mach 0.8, sea level, max dry",
            &[("flight.Mach", 0.8), ("flight.altitude", 0.0)],
            &[],
            0.0,
        ),
        (
            "turbofan, Mach 2.0, 12.5 km, max reheat",
            &[
                ("flight.Mach", 2.0),
                ("flight.altitude", 12_527.0),
                ("control.afterburner", 1.0),
            ],
            &[],
            0.0,
        ),
        // Initialized as a turbofan at Mach 2.45 (inside the hysteresis band below the
        // transition Mach 2.5), then flown at 2.5: the transition starts with the first step.
        (
            "transition, Mach 2.5, 15.4 km (the 5 s of valve travel)",
            &[
                ("flight.Mach", 2.45),
                ("flight.altitude", 15_370.0),
                ("control.afterburner", 1.0),
            ],
            &[("flight.Mach", 2.5)],
            0.6,
        ),
        (
            "ramjet, Mach 4.0, 21.4 km",
            &[
                ("flight.Mach", 4.0),
                ("flight.altitude", 21_370.0),
                ("transition.Mach", 2.0),
            ],
            &[],
            6.0,
        ),
    ];
    let mode = fmu.description.vr("mode.current").expect("mode.current");
    let chemistry = fmu.description.vr("gas.chemistry").ok();
    let chemistries: &[(i32, &str)] = match chemistry {
        Some(_) => &[(0, "frozen"), (1, "equilibrium")],
        None => &[(0, "frozen")],
    };
    for &(chemistry_value, chemistry_name) in chemistries {
        for (label, inputs, after_initialization, settle) in scenarios {
            let label = format!("{label}, {chemistry_name}");
            if !selected(&label) {
                continue;
            }
            let instance = fmu.instantiate("bench", false).expect("instantiate");
            apply(&instance, inputs);
            if let Some(vr) = chemistry {
                assert_eq!(instance.set_integer(&[vr], &[chemistry_value]), OK);
            }
            instance.initialize(0.0, None).expect("initialize");
            apply(&instance, after_initialization);
            let mut t = 0.0;
            while t < settle - 1e-9 {
                assert!(
                    instance.do_step(t, STEP) <= WARNING,
                    "{}",
                    instance.last_message()
                );
                t += STEP;
            }
            let mut start: FmuState = std::ptr::null_mut();
            assert_eq!(instance.get_state(&mut start), OK);
            let steps = 500;
            measure(
                &format!("fmi2DoStep 10 ms + fmi2GetReal, {label}"),
                steps,
                || {
                    assert_eq!(instance.set_state(start), OK);
                    let mut time = t;
                    for _ in 0..steps {
                        let status = instance.do_step(time, STEP);
                        assert!(status <= WARNING, "{}", instance.last_message());
                        instance.get_real(&outputs).expect("outputs");
                        time += STEP;
                    }
                },
            );
            let modes = instance.get_integer(&[mode]).expect("mode");
            println!("{:<58} mode.current at the end: {}", "", modes[0]);
            instance.free_state(&mut start);
        }
    }

    if !filters.is_empty() {
        return;
    }
    measure("fmi2Instantiate + fmi2FreeInstance", 100, || {
        for _ in 0..100 {
            drop(fmu.instantiate("bench", false).expect("instantiate"));
        }
    });

    let instance = fmu.instantiate("bench", false).expect("instantiate");
    instance.initialize(0.0, None).expect("initialize");
    let mut state: FmuState = std::ptr::null_mut();
    assert_eq!(instance.get_state(&mut state), OK);
    measure("fmi2GetFMUstate (into an existing state)", 1000, || {
        for _ in 0..1000 {
            assert_eq!(instance.get_state(&mut state), OK);
        }
    });
    measure("fmi2SetFMUstate", 1000, || {
        for _ in 0..1000 {
            assert_eq!(instance.set_state(state), OK);
        }
    });
    let bytes = instance.serialize_state(state).expect("serialize");
    println!("serialized FMU state: {} bytes", bytes.len());
    instance.free_state(&mut state);
    drop(instance);

    let before = resident_kib();
    let one = fmu.instantiate("one", false).expect("instantiate");
    one.initialize(0.0, None).expect("initialize");
    let after_one = resident_kib();
    let many: Vec<_> = (0..1000)
        .map(|k| {
            let i = fmu
                .instantiate(&format!("instance {k}"), false)
                .expect("instantiate");
            i.initialize(0.0, None).expect("initialize");
            i
        })
        .collect();
    let after_many = resident_kib();
    let growth = after_many.saturating_sub(after_one);
    println!(
        "resident memory: process with the FMU loaded {before} KiB; +{} KiB for 1 instance, \
         +{growth} KiB for 1000 more ({:.1} KiB per instance; the process with 1001 instances {:.1} MiB)",
        after_one.saturating_sub(before),
        growth as f64 / 1000.0,
        after_many as f64 / 1024.0
    );
    drop(many);
}
