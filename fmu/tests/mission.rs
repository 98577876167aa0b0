//! The mission master on the packed SSP (`target/fmu/TbccMission.ssp`, written by
//! `cargo run --release -p fmu`): the coupled run conserves fuel exactly as the vehicle
//! integrates it, flies through the mode transition with continuous thrust, and the summary
//! in the README is the one it gives.

use fmu::mission::{report, simulate, ssd::SystemStructure, ssd::Value, MISSION};
use std::path::PathBuf;

fn target() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target"))
}

#[test]
fn the_default_mission_conserves_fuel_and_keeps_thrust_through_the_transition() {
    let ssp = target().join("fmu").join(format!("{MISSION}.ssp"));
    assert!(
        ssp.exists(),
        "{} is missing: build it first with `cargo run --release -p fmu`",
        ssp.display()
    );
    let dir = std::env::temp_dir().join(format!("tbcc-mission-test-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    fmi_importer::unpack(&ssp, &dir).unwrap();
    let system =
        SystemStructure::parse(&std::fs::read_to_string(dir.join("SystemStructure.ssd")).unwrap())
            .unwrap();
    let target_mach = report::target_mach(&system).unwrap();
    let mut reports = 0;
    let run = simulate(
        &dir,
        &report::SIGNALS,
        |row| row[0] >= target_mach,
        |_, _| reports += 1,
    )
    .unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(report::SIGNALS[0], report::MACH);
    let r = &run.record;
    let steps = r.time.len() - 1;
    let most = ((system.stop_time - system.start_time) / system.step_size).round() as usize;
    assert!(
        steps < most,
        "Mach {target_mach} not reached by the stop time"
    );
    assert_eq!(
        reports,
        steps * 10 / most,
        "progress every tenth of the stop time"
    );

    // Fuel: the vehicle holds each step's fuel flow, so its fuel burned is exactly the sum
    // of count × flow × h, and its mass loss is the fuel burned.
    let count = match system
        .component("HypersonicVehicle")
        .unwrap()
        .parameters
        .iter()
        .find(|p| p.0 == "engine.count")
    {
        Some((_, Value::Integer(n))) => f64::from(*n),
        other => panic!("vehicle engine.count in the SSP: {other:?}"),
    };
    let flow = r.column("TbccEngine.fuel.massFlow").unwrap();
    let burned = r.column("HypersonicVehicle.vehicle.fuelBurned").unwrap();
    let mass = r.column("HypersonicVehicle.vehicle.mass").unwrap();
    let integral: f64 = flow[..flow.len() - 1]
        .iter()
        .map(|f| count * f * system.step_size)
        .sum();
    let last = burned.len() - 1;
    assert!(burned[last] > 0.0);
    assert!(
        (integral - burned[last]).abs() <= 1e-9 * burned[last],
        "fuel burned {} kg, integral of the fuel flow {integral} kg",
        burned[last]
    );
    assert!((mass[0] - mass[last] - burned[last]).abs() <= 1e-9 * mass[0]);

    let summary = report::Summary::of(r).unwrap();
    let (start_mach, _) = summary.transition_start.expect("a mode transition");
    assert!((start_mach - 2.5).abs() <= 0.1, "{summary:?}");
    assert!(summary.transition_end.is_some(), "{summary:?}");
    assert!(summary.thrust_deviation.unwrap() <= 0.10, "{summary:?}");
    assert!(summary.final_mach >= target_mach && summary.final_mach < target_mach + 0.01);
    assert!(summary.time_to_mach4.unwrap() < summary.final_time);

    // The README's table is the main job's output for these binaries.
    let readme_path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../README.md");
    let readme = std::fs::read_to_string(readme_path).unwrap();
    assert!(
        report::with_readme_table(&readme, &summary).unwrap() == readme,
        "the mission summary in README.md is stale: run `cargo run --release -p fmu` and \
         commit README.md and docs/img/"
    );
}
