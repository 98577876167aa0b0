//! Memory over 10^4 steps of the whole engine through the C API, alone in its test binary so that the
//! resident-set reading sees this instance only.

mod support;

use fmi_importer::OK;

fn resident_kib() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap();
    let pages: u64 = statm.split_whitespace().nth(1).unwrap().parse().unwrap();
    pages * 4
}

/// Steps of the whole engine (each a flow solve of turbofan, inlet and nozzle).
const STEPS: usize = 50_000;

#[test]
fn many_steps_do_not_grow_memory() {
    let i = support::engine().instantiate("memory", true).unwrap();
    i.initialize(0.0, None).unwrap();
    let vr = |name: &str| support::engine().description.vr(name).unwrap();
    let mach = [vr("flight.Mach")];
    let outputs: Vec<u32> = support::engine()
        .description
        .variables
        .iter()
        .filter(|v| v.causality == "output" && v.type_name == "Real")
        .map(|v| v.value_reference)
        .collect();
    let h = 1e-3;
    let step = |k: usize| {
        // A gentle subsonic flight (a steady engine: no warnings to log).
        assert_eq!(i.set_real(&mach, &[0.3 + (k % 500) as f64 * 0.001]), OK);
        assert_eq!(i.do_step(k as f64 * h, h), OK, "{}", i.last_message());
        i.get_real(&outputs).unwrap();
    };
    for k in 0..5_000 {
        step(k);
    }
    let before = resident_kib();
    for k in 5_000..STEPS {
        step(k);
    }
    let growth = resident_kib().saturating_sub(before);
    assert!(
        growth < 512,
        "resident memory grew by {growth} KiB over {} steps",
        STEPS - 5_000
    );
}
