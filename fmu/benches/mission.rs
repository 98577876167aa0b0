//! Wall time of the default mission through the C API: the HypersonicVehicle and the
//! TbccEngine coupled by the project's fixed-step master (`fmu::mission`), from the packed
//! `target/fmu/TbccMission.ssp` to the first communication point at the target Mach number.
//! Median and spread of repeated runs, the real-time factor (simulated seconds per wall
//! second) and the throughput of independent missions run at once on every core.
//! Pack first: `cargo run --release -p fmu -- --no-run`.
//!
//! `cargo bench -p fmu --bench mission`

use std::path::Path;

fn main() -> Result<(), String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .ok_or("fmu/ has a parent")?
        .to_path_buf();
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let ssp = target.join("fmu").join("TbccMission.ssp");
    let dir = target.join("bench-mission");
    let _ = std::fs::remove_dir_all(&dir);
    fmi_importer::unpack(&ssp, &dir).map_err(|e| format!("{}: {e}", ssp.display()))?;
    let system = fmu::mission::ssd::SystemStructure::parse(
        &std::fs::read_to_string(dir.join("SystemStructure.ssd")).map_err(|e| e.to_string())?,
    )?;
    let target_mach = fmu::mission::report::target_mach(&system)?;
    let mach = fmu::mission::report::SIGNALS
        .iter()
        .position(|&s| s == fmu::mission::report::MACH)
        .ok_or("no Mach signal")?;
    let fly = || {
        fmu::mission::simulate(
            &dir,
            &fmu::mission::report::SIGNALS,
            |row| row[mach] >= target_mach,
            |_, _| {},
        )
    };
    let mut samples = Vec::new();
    let mut steps = 0;
    let mut simulated = 0.0;
    for _ in 0..5 {
        let run = fly()?;
        steps = run.record.rows.len();
        simulated = run.record.time.last().copied().unwrap_or(0.0);
        samples.push(run.wall_time.as_secs_f64());
    }
    samples.sort_by(f64::total_cmp);
    println!(
        "{:<58} {:>10.3} s   (spread {:.3} to {:.3}; {steps} communication steps, {:.1} us per step)",
        "default mission, vehicle + engine through the C API",
        samples[samples.len() / 2],
        samples[0],
        samples[samples.len() - 1],
        samples[samples.len() / 2] * 1e6 / steps as f64
    );
    println!(
        "{:<58} {:>10.0}     ({simulated:.1} s simulated)",
        "real-time factor, simulated s per wall s",
        simulated / samples[samples.len() / 2]
    );
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let missions = 2 * cores;
    let start = std::time::Instant::now();
    std::thread::scope(|scope| {
        let runs: Vec<_> = (0..cores)
            .map(|_| scope.spawn(|| (0..missions / cores).try_for_each(|_| fly().map(drop))))
            .collect();
        runs.into_iter().try_for_each(|run| {
            run.join()
                .map_err(|_| "a mission thread panicked".to_owned())?
        })
    })?;
    let wall = start.elapsed().as_secs_f64();
    println!(
        "{:<58} {:>10.2} missions/s ({missions} missions on {cores} threads in {wall:.2} s)",
        "throughput of independent missions",
        missions as f64 / wall
    );
    Ok(())
}
