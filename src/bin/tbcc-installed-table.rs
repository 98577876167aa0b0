//! Installed ramjet-mode table of the parallel TBCC at the default inlet schedule.
//!
//! ```text
//! tbcc-installed-table [--q0 PA | --altitude M] [--phi PHI] [--mach M1,M2,...]
//! ```
//! (`--help` lists the options; clap refuses unknown ones and values outside their range.)
//!
//! Default: the q0 = 50 kPa climb, Mach 0 to 5 in steps of 0.25, equivalence ratio 0.8.
//! `--altitude` fixes the altitude instead. Thrusts in kN, drags in N, Isp in s.
//! Columns and methods: docs/inlet-ramjet-installation.md, section 11.

mod cli;

use cli::within;
use std::process::ExitCode;
use tbcc::installation::{
    constant_dynamic_pressure_altitude, InstalledRamjetMode, RamjetMode, DEFAULT_DYNAMIC_PRESSURE,
};

/// The command line.
#[derive(clap::Parser)]
#[command(
    name = "tbcc-installed-table",
    about = "Installed ramjet-mode table of the parallel TBCC at the default inlet schedule \
             (Markdown: thrusts in kN, drags in N, Isp in s)"
)]
struct Options {
    /// Fly the rows on this constant-dynamic-pressure path [Pa] [default: 50000]
    #[arg(long, value_name = "PA", value_parser = within(5_000.0, 150_000.0))]
    q0: Option<f64>,
    /// Fly the rows at this geometric altitude [m] instead
    #[arg(long, value_name = "M", conflicts_with = "q0", value_parser = within(0.0, 30_000.0))]
    altitude: Option<f64>,
    /// Ramjet equivalence ratio [default: the installed model's, 0.8]
    #[arg(long, value_name = "PHI", value_parser = within(0.0, 1.0))]
    phi: Option<f64>,
    /// Flight Mach numbers, comma-separated [default: 0 to 5 by 0.25]
    #[arg(long, value_name = "LIST", value_delimiter = ',', value_parser = within(0.0, 5.0))]
    mach: Vec<f64>,
}

/// The altitude of a row at Mach `mach`.
fn altitude_of(options: &Options, mach: f64) -> Result<f64, String> {
    match options.altitude {
        Some(z) => Ok(z),
        None => {
            constant_dynamic_pressure_altitude(mach, options.q0.unwrap_or(DEFAULT_DYNAMIC_PRESSURE))
                .map_err(|e| e.to_string())
        }
    }
}

fn optional(value: Option<f64>, decimals: usize) -> String {
    value.map_or_else(|| "-".to_string(), |v| format!("{v:.decimals$}"))
}

fn run() -> Result<(), String> {
    let mut options = <Options as clap::Parser>::parse();
    if options.mach.is_empty() {
        options.mach = (0..=20).map(|i| 0.25 * f64::from(i)).collect();
    }
    let mut engine = InstalledRamjetMode::default_thermally_perfect().map_err(|e| e.to_string())?;
    if let Some(phi) = options.phi {
        engine.equivalence_ratio = phi;
    }
    println!(
        "| M0 | alt (km) | eta_total | eta_shock | MFR | D_spill (N) | D_bleed (N) | D_bypass (N) | D_base (N) | F_ramjet (kN) | F_net (kN) | F_inst (kN) | Isp_inst (s) | SFC_inst (kg/(N h)) |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for &mach in &options.mach {
        let altitude = altitude_of(&options, mach)?;
        let row = engine
            .solve(mach, altitude)
            .map_err(|e| format!("Mach {mach}: {e}"))?;
        let inlet = &row.inlet;
        let ramjet_columns = match &row.ramjet {
            RamjetMode::NotLit => "- | - | - | - | - | - |".to_string(),
            RamjetMode::ThermallyChoked { .. } => {
                "choked | choked | choked | choked | choked | choked |".to_string()
            }
            RamjetMode::Running(point) => {
                let performance = point.performance;
                format!(
                    "{:.1} | {:.3} | {:.3} | {:.3} | {} | {} |",
                    point.base.drag,
                    point.ramjet.net_thrust / 1e3,
                    performance.net_thrust / 1e3,
                    performance.installed_thrust / 1e3,
                    optional(performance.installed_specific_impulse, 0),
                    optional(performance.installed_sfc, 4),
                )
            }
        };
        println!(
            "| {:.2} | {:.2} | {:.4} | {:.4} | {} | {:.1} | {:.1} | {:.1} | {}",
            mach,
            altitude / 1e3,
            inlet.total_pressure_recovery,
            inlet.shock_recovery,
            optional(inlet.mass_flow_ratio, 4),
            row.spillage_drag,
            row.bleed_drag,
            row.bypass_drag,
            ramjet_columns,
        );
    }
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("tbcc-installed-table: {message}");
            ExitCode::FAILURE
        }
    }
}
