//! Command-line tool for the turbofan: one operating point as JSON, or a performance
//! deck as CSV; and one settled point of the combined engine (turbofan, ramjet or both
//! behind the shared inlet) as JSON. Usage: `tbcc-turbofan --help` (clap: an unknown or
//! misspelled option, or a value outside its range, is an error naming the option);
//! documentation in docs/turbofan.md and docs/tbcc.md.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

mod cli;

use clap::{Args, Parser, Subcommand};
use cli::within;
use tbcc::resources;
use tbcc::tbcc::mode::ModeSchedule;
use tbcc::tbcc::plant::DEFAULT_DEFINITION_FILE;
use tbcc::turbofan::definition::{AltitudeKind, FlightCondition};
use tbcc::turbofan::{EngineDefinition, OperatingPoint, PowerSetting, Turbofan};

#[derive(Parser)]
#[command(
    name = "tbcc-turbofan",
    about = "The turbofan and the combined TBCC engine at fixed inputs"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// One operating point: performance and every station as JSON
    Point(PointArgs),
    /// CSV deck of the turbofan over a Mach x altitude x throttle grid
    Deck(DeckArgs),
    /// The combined engine (shared inlet, turbofan, ramjet, nozzle, installation drags)
    /// flown at fixed inputs until settled: installed performance of one engine as JSON
    Combined(CombinedArgs),
}

/// Options every subcommand takes, with the same meaning in each.
#[derive(Args)]
struct Common {
    /// Turbofan definition: a path to a definition file, or a file name in
    /// resources/engines/
    #[arg(long, value_name = "FILE", default_value = DEFAULT_DEFINITION_FILE)]
    engine: PathBuf,
    /// Altitudes are geometric (default: geopotential, as pyCycle)
    #[arg(long)]
    geometric: bool,
    /// Temperature offset from the standard day [K]
    #[arg(long, value_name = "K", default_value_t = 0.0, value_parser = within(-35.0, 35.0))]
    delta_isa: f64,
}

/// Flight Mach number and altitude of one point.
#[derive(Args)]
struct Flight {
    /// Flight Mach number
    #[arg(long, value_name = "M", value_parser = within(0.0, 5.0))]
    mach: f64,
    /// Altitude [m] (geopotential unless --geometric)
    #[arg(long, value_name = "H", value_parser = within(0.0, 30_000.0))]
    altitude_m: f64,
}

#[derive(Args)]
struct PointArgs {
    #[command(flatten)]
    common: Common,
    #[command(flatten)]
    flight: Flight,
    /// Throttle, 0 (idle) to 1 (maximum dry) [default: 1 unless --tt4]
    #[arg(long, value_name = "T", value_parser = within(0.0, 1.0), conflicts_with = "tt4")]
    throttle: Option<f64>,
    /// Main-burner exit temperature instead of a throttle [K]
    #[arg(long, value_name = "K", value_parser = within(300.0, 3000.0))]
    tt4: Option<f64>,
    /// Afterburner, 0 (off) to 1 (maximum) [default: 0 unless --t-ab]
    #[arg(long, value_name = "A", value_parser = within(0.0, 1.0), conflicts_with = "t_ab")]
    afterburner: Option<f64>,
    /// Afterburner exit temperature instead of a setting [K]
    #[arg(long, value_name = "K", value_parser = within(300.0, 3000.0))]
    t_ab: Option<f64>,
}

#[derive(Args)]
struct DeckArgs {
    #[command(flatten)]
    common: Common,
    /// Flight Mach numbers, comma-separated
    #[arg(long, value_name = "LIST", required = true, value_delimiter = ',', value_parser = within(0.0, 5.0))]
    mach: Vec<f64>,
    /// Altitudes [m], comma-separated (geopotential unless --geometric)
    #[arg(long, value_name = "LIST", required = true, value_delimiter = ',', value_parser = within(0.0, 30_000.0))]
    altitude_m: Vec<f64>,
    /// Throttle settings, comma-separated, each 0 (idle) to 1 (maximum dry)
    #[arg(long, value_name = "LIST", required = true, value_delimiter = ',', value_parser = within(0.0, 1.0))]
    throttle: Vec<f64>,
    /// Afterburner setting of every point, 0 (off) to 1 (maximum)
    #[arg(long, value_name = "A", default_value_t = 0.0, value_parser = within(0.0, 1.0))]
    afterburner: f64,
    /// CSV file [default: standard output]
    #[arg(long, value_name = "PATH")]
    output: Option<PathBuf>,
}

#[derive(Args)]
struct CombinedArgs {
    #[command(flatten)]
    common: Common,
    #[command(flatten)]
    flight: Flight,
    /// Power demand, 0 to 1 (turbofan idle to maximum dry; ramjet lean to rich)
    #[arg(long, value_name = "T", default_value_t = 1.0, value_parser = within(0.0, 1.0))]
    throttle: f64,
    /// Afterburner, 0 (off) to 1 (maximum)
    #[arg(long, value_name = "A", default_value_t = 0.0, value_parser = within(0.0, 1.0))]
    afterburner: f64,
    /// Mode command: 0 automatic, 1 turbofan only, 2 ramjet only
    #[arg(long, default_value_t = 0, value_parser = clap::value_parser!(i32).range(0..=2))]
    mode: i32,
    /// Flight Mach number at which the automatic transition starts
    #[arg(long, value_name = "M", default_value_t = ModeSchedule::default().transition_mach, value_parser = within(2.0, 3.5))]
    transition_mach: f64,
    /// Fan-face total temperature at which the transition starts early [K]
    #[arg(long, value_name = "K", default_value_t = ModeSchedule::default().tt2_max, value_parser = within(300.0, 1000.0))]
    tt2_max: f64,
    /// Size of one engine relative to the definition
    #[arg(long, value_name = "S", default_value_t = 1.0, value_parser = within(0.1, 20.0))]
    scale: f64,
    /// Design (shock-on-lip) Mach number of the inlet
    #[arg(long, value_name = "M", default_value_t = 4.0, value_parser = within(3.0, 5.0))]
    inlet_design_mach: f64,
    /// Time flown at the inputs before the point is taken [s]
    #[arg(long, value_name = "S", default_value_t = 15.0, value_parser = within(0.0, 600.0))]
    seconds: f64,
}

type CliResult<T> = Result<T, String>;

impl Common {
    /// The definition file: `--engine` as a path if it names a file, else the file of that
    /// name in resources/engines/.
    fn definition_path(&self) -> PathBuf {
        if self.engine.is_file() {
            self.engine.clone()
        } else {
            resources::repository().join("engines").join(&self.engine)
        }
    }

    fn flight(&self, mach: f64, altitude_m: f64) -> FlightCondition {
        FlightCondition {
            mach,
            altitude_m,
            altitude_kind: if self.geometric {
                AltitudeKind::Geometric
            } else {
                AltitudeKind::Geopotential
            },
            temperature_offset_k: self.delta_isa,
        }
    }

    fn engine(&self) -> CliResult<Turbofan> {
        let path = self.definition_path();
        let definition = EngineDefinition::from_json_path(&path).map_err(|e| e.to_string())?;
        Turbofan::design(definition).map_err(|e| format!("design of {}: {e}", path.display()))
    }

    /// The geometric altitude of `altitude` (geopotential unless `--geometric`).
    fn geometric_altitude(&self, altitude: f64) -> CliResult<f64> {
        if self.geometric {
            Ok(altitude)
        } else {
            tbcc::atmosphere::at_geopotential_altitude(altitude, 0.0)
                .map(|air| air.geometric_altitude)
                .map_err(|e| e.to_string())
        }
    }
}

fn point(args: &PointArgs) -> CliResult<()> {
    let engine = args.common.engine()?;
    let flight = args.common.flight(args.flight.mach, args.flight.altitude_m);
    let setting = PowerSetting {
        throttle: args.throttle.unwrap_or(1.0),
        afterburner: args.afterburner.unwrap_or(0.0),
    };
    let scheduled = engine
        .operating_point(flight, setting)
        .map_err(|e| e.to_string())?;
    let point = OperatingPoint {
        flight,
        tt4_k: args.tt4.unwrap_or(scheduled.tt4_k),
        afterburner_temperature_k: args.t_ab.or(scheduled.afterburner_temperature_k),
        inlet_recovery: None,
    };
    let mut solver = engine.off_design_solver();
    let solution = engine
        .solve_continued(&mut solver, &point)
        .map_err(|e| e.to_string())?;
    let stations = engine
        .cycle_state(&point, solver.converged_unknowns())
        .map_err(|e| e.to_string())?
        .stations();
    let json = serde_json::json!({ "solution": solution, "stations": stations });
    println!(
        "{}",
        serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?
    );
    Ok(())
}

fn deck(args: &DeckArgs) -> CliResult<()> {
    let engine = args.common.engine()?;
    let afterburner = args.afterburner;
    let mut out: Box<dyn Write> = match &args.output {
        Some(path) => {
            Box::new(std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?)
        }
        None => Box::new(std::io::stdout()),
    };
    let io = |e: std::io::Error| e.to_string();
    writeln!(
        out,
        "mach,altitude_m,throttle,afterburner,net_thrust_n,fuel_flow_kg_s,airflow_kg_s,tt4_k,n1_rpm,n2_rpm,status"
    )
    .map_err(io)?;
    let mut solver = engine.off_design_solver();
    for &altitude in &args.altitude_m {
        for &mach in &args.mach {
            for &throttle in &args.throttle {
                let flight = args.common.flight(mach, altitude);
                let setting = PowerSetting {
                    throttle,
                    afterburner,
                };
                let result = engine
                    .operating_point(flight, setting)
                    .and_then(|point| engine.solve_continued(&mut solver, &point));
                let row = match result {
                    Ok(s) => {
                        let p = s.performance;
                        format!(
                            "{},{},{},{},{},{},ok",
                            p.net_thrust_n,
                            p.fuel_flow_kg_s,
                            p.airflow_kg_s,
                            p.tt4_k,
                            p.n1_rpm,
                            p.n2_rpm
                        )
                    }
                    Err(e) => format!(",,,,,,\"{}\"", e.to_string().replace('"', "'")),
                };
                writeln!(out, "{mach},{altitude},{throttle},{afterburner},{row}").map_err(io)?;
            }
        }
    }
    Ok(())
}

fn combined(args: &CombinedArgs) -> CliResult<()> {
    use tbcc::tbcc::mode::ModeCommand;
    use tbcc::tbcc::{EngineInputs, EngineState, Plant, PlantParameters};
    let defaults = PlantParameters::repository_default();
    let plant = Plant::build(&PlantParameters {
        // An absolute path replaces the resources folder when joined to it.
        definition_file: std::path::absolute(args.common.definition_path())
            .map_err(|e| e.to_string())?
            .to_string_lossy()
            .into_owned(),
        scale: args.scale,
        inlet_design_mach: args.inlet_design_mach,
        resources: defaults.resources,
        chemistry: defaults.chemistry,
        throttle_meaning: defaults.throttle_meaning,
    })
    .map_err(|e| e.to_string())?;
    let mode = args.mode;
    let command =
        ModeCommand::from_code(mode).ok_or_else(|| format!("--mode {mode}: not 0, 1 or 2"))?;
    let schedule = ModeSchedule {
        transition_mach: args.transition_mach,
        tt2_max: args.tt2_max,
        ..ModeSchedule::default()
    };
    let inputs = EngineInputs {
        mach: args.flight.mach,
        altitude: args.common.geometric_altitude(args.flight.altitude_m)?,
        delta_isa: args.common.delta_isa,
        throttle: args.throttle,
        afterburner: args.afterburner,
        command,
    };
    let seconds = args.seconds;
    let error = |e: tbcc::tbcc::TbccError| e.to_string();
    let mut engine = EngineState::new(&plant);
    let mut warnings: Vec<String> = engine
        .trim(&plant, &inputs, &schedule)
        .map_err(error)?
        .warning
        .into_iter()
        .collect();
    const STEP: f64 = 0.01;
    for _ in 0..(seconds / STEP).round() as usize {
        let notes = engine
            .advance(&plant, &inputs, &schedule, STEP)
            .map_err(error)?;
        warnings.extend(notes.warning);
    }
    warnings.dedup();
    let json = serde_json::json!({
        "inputs": {
            "mach": inputs.mach,
            "geometric_altitude_m": inputs.altitude,
            "delta_isa_k": inputs.delta_isa,
            "throttle": inputs.throttle,
            "afterburner": inputs.afterburner,
            "mode_command": mode,
            "seconds_flown": seconds,
        },
        "outputs": engine.outputs(),
        "warnings": warnings,
    });
    println!(
        "{}",
        serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?
    );
    Ok(())
}

fn main() -> ExitCode {
    let result = match Cli::parse().command {
        Command::Point(args) => point(&args),
        Command::Deck(args) => deck(&args),
        Command::Combined(args) => combined(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("tbcc-turbofan: {message}");
            ExitCode::FAILURE
        }
    }
}
