//! The TBCC turbine leg (`tbcc_turbofan.json`) along the 30, 50 and 70 kPa constant
//! dynamic-pressure paths, Mach 0 to 3.6, at maximum dry and maximum reheat with N1, N2
//! and Tt4 held by the limiter: prints CSV (net thrust, TSFC, Tt2, Tt4, N1, N2) for
//! `scripts/plot_highmach_paths.py`, which draws `docs/img/tbcc_turbofan_paths.png`:
//! `cargo run --release --example turbofan_highmach_paths > paths.csv`.

use tbcc::resources;
use tbcc::turbofan::paths::{constant_q_flight, TBCC_PATH_DYNAMIC_PRESSURES_PA};
use tbcc::turbofan::{EngineDefinition, PowerSetting, Turbofan};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let definition = EngineDefinition::from_json_path(
        resources::repository().join("engines/tbcc_turbofan.json"),
    )?;
    let engine = Turbofan::design(definition)?;
    let design_n1 = engine.definition().spools.low_pressure.design_speed_rpm;
    let design_n2 = engine.definition().spools.high_pressure.design_speed_rpm;
    println!("q_kpa,afterburner,mach,altitude_m,net_thrust_n,tsfc_kg_n_s,tt2_k,tt4_k,n1_percent,n2_percent,limited");
    for q in TBCC_PATH_DYNAMIC_PRESSURES_PA {
        for afterburner in [0.0, 1.0] {
            let mut solver = engine.off_design_solver();
            for step in 0..=36 {
                let flight = constant_q_flight(q, f64::from(step) / 10.0)?;
                let setting = PowerSetting {
                    throttle: 1.0,
                    afterburner,
                };
                let held = engine.solve_held(&mut solver, flight, setting)?;
                let p = held.solution.performance;
                println!(
                    "{},{afterburner},{:.1},{:.0},{:.1},{:.5e},{:.1},{:.1},{:.2},{:.2},{}",
                    q / 1000.0,
                    flight.mach,
                    flight.altitude_m,
                    p.net_thrust_n,
                    p.tsfc_kg_n_s.unwrap_or(f64::NAN),
                    p.tt2_k,
                    p.tt4_k,
                    100.0 * p.n1_rpm / design_n1,
                    100.0 * p.n2_rpm / design_n2,
                    held.limited
                );
            }
        }
    }
    Ok(())
}
