//! The combined engine along a fixed climb, against its recorded outputs: optimisations must
//! keep every output within 1e-6 relative (issue 17). Not bit for bit: the speed-ups end
//! iterations at their tolerance by other paths (a Newton inversion that stops one step
//! earlier moves a temperature by 1e-14, and the engine balance, converged to 1e-8 in its
//! normalised residuals, can then take another iteration count), so the outputs move within
//! the solvers' tolerances, well below 1e-6; the worst deviation is printed. The climb: Mach 0.3 to 4.5
//! at 0.1 Mach per second on the 50 kPa constant dynamic-pressure path, full throttle and
//! reheat, 10 ms steps, through the turbofan-to-ramjet transition at Mach 2.5.
//!
//! Re-record after a deliberate model change with
//! `TBCC_RECORD=1 cargo test --release --test tbcc_regression` and commit
//! `tests/data/tbcc_fixed_climb.csv` with the reason.

use tbcc::installation::constant_dynamic_pressure_altitude;
use tbcc::tbcc::mode::{ModeCommand, ModeSchedule};
use tbcc::tbcc::{EngineInputs, EngineState, Plant, PlantParameters};

const RECORD: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/tbcc_fixed_climb.csv"
);

fn climb() -> Vec<[f64; 8]> {
    let plant = Plant::build(&PlantParameters::repository_default()).expect("plant");
    let schedule = ModeSchedule {
        tt2_max: 580.0,
        ..ModeSchedule::default()
    };
    let inputs = |mach: f64| EngineInputs {
        mach,
        altitude: constant_dynamic_pressure_altitude(mach, 50_000.0).expect("path"),
        delta_isa: 0.0,
        throttle: 1.0,
        afterburner: 1.0,
        command: ModeCommand::Automatic,
    };
    let mut engine = EngineState::new(&plant);
    engine.trim(&plant, &inputs(0.3), &schedule).expect("trim");
    let mut rows = Vec::new();
    for k in 0..=4200 {
        let mach = 0.3 + 1e-3 * f64::from(k);
        engine
            .advance(&plant, &inputs(mach), &schedule, 0.01)
            .expect("step");
        if k % 50 == 0 {
            let o = engine.outputs();
            rows.push([
                mach,
                o.installed_thrust,
                o.fuel_flow,
                o.captured_flow,
                o.turbofan_flow,
                o.ramjet_flow,
                o.n1,
                f64::from(o.mode),
            ]);
        }
    }
    rows
}

#[test]
fn outputs_along_a_fixed_climb_stay_within_1e_6_of_the_record() {
    let rows = climb();
    if std::env::var_os("TBCC_RECORD").is_some() {
        let text: String = std::iter::once(
            "mach,thrust_installed,fuel_flow,captured_flow,turbofan_flow,ramjet_flow,n1,mode\n"
                .to_owned(),
        )
        .chain(rows.iter().map(|r| {
            r.iter()
                .map(|v| format!("{v:e}"))
                .collect::<Vec<_>>()
                .join(",")
                + "\n"
        }))
        .collect();
        std::fs::write(RECORD, text).expect("write the record");
        return;
    }
    let recorded: Vec<Vec<f64>> = std::fs::read_to_string(RECORD)
        .expect("tests/data/tbcc_fixed_climb.csv")
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().expect("number")).collect())
        .collect();
    assert_eq!(recorded.len(), rows.len());
    let mut worst = (0.0, 0.0, 0);
    for (row, old) in rows.iter().zip(&recorded) {
        for (j, (new, old)) in row.iter().zip(old).enumerate() {
            let deviation = (new - old).abs() / old.abs().max(1e-3);
            assert!(
                deviation <= 1e-6,
                "Mach {}: column {j} is {new}, recorded {old}",
                row[0]
            );
            if deviation > worst.0 {
                worst = (deviation, row[0], j);
            }
        }
    }
    println!(
        "worst relative deviation from the record: {:.3e} (Mach {}, column {})",
        worst.0, worst.1, worst.2
    );
}
