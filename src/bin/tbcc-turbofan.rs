//! Command-line tool for the turbofan: one operating point as JSON, or a performance
//! deck as CSV; and one settled point of the combined engine (turbofan, ramjet or both
//! behind the shared inlet) as JSON. Usage: `tbcc-turbofan --help`; documentation in
//! docs/turbofan.md and docs/tbcc.md.

use std::collections::HashMap;
use std::io::Write;
use std::process::ExitCode;

use tbcc::resources;
use tbcc::turbofan::definition::{AltitudeKind, FlightCondition};
use tbcc::turbofan::{EngineDefinition, OperatingPoint, PowerSetting, Turbofan};

const USAGE: &str = "\
tbcc-turbofan point [options]   one operating point: performance and every station as JSON
tbcc-turbofan deck  [options]   CSV deck over a Mach x altitude x throttle grid
tbcc-turbofan combined [options]
                                the combined engine (shared inlet, turbofan, ramjet, nozzle,
                                installation drags) flown at fixed inputs until settled:
                                installed performance of one engine as JSON

common options:
  --engine PATH            engine definition (default: resources/engines/pycycle_mixedflow.json)
  --geometric              altitudes are geometric (default: geopotential, as pyCycle)
  --delta-isa K            temperature offset from the standard day, K (default 0)
point options:
  --mach M                 flight Mach number (required)
  --altitude-m H           altitude, m (required)
  --throttle T             throttle 0 (idle) .. 1 (max dry)      } one of the two
  --tt4 K                  main-burner exit temperature, K       } (default --throttle 1)
  --afterburner A          afterburner 0 (off) .. 1 (max)        } at most one
  --t-ab K                 afterburner exit temperature, K       } (default off)
deck options:
  --mach LIST              comma-separated Mach numbers (required)
  --altitude-m LIST        comma-separated altitudes, m (required)
  --throttle LIST          comma-separated throttle settings (required)
  --afterburner A          afterburner setting for every point (default 0)
  --output PATH            CSV file (default: standard output)
combined options (the definition is scaled by --scale; --engine names a file in
resources/engines/):
  --mach M, --altitude-m H --throttle T (default 1) --afterburner A (default 0)
  --mode 0|1|2             automatic, turbofan only, ramjet only (default 0)
  --transition-mach M      (default 2.5)   --tt2-max K (default 580)
  --scale S                (default 1)     --inlet-design-mach M (default 4)
  --seconds S              time flown at the inputs before the point is taken (default 15)
";

type CliResult<T> = Result<T, String>;

/// `--key value` pairs and bare `--flag`s.
struct Arguments {
    values: HashMap<String, String>,
    flags: Vec<String>,
}

impl Arguments {
    fn parse(args: &[String]) -> CliResult<Arguments> {
        let mut values = HashMap::new();
        let mut flags = Vec::new();
        let mut i = 0;
        while i < args.len() {
            let key = args[i]
                .strip_prefix("--")
                .ok_or_else(|| format!("unexpected argument {}", args[i]))?;
            if key == "geometric" {
                flags.push(key.to_string());
                i += 1;
            } else {
                let value = args
                    .get(i + 1)
                    .ok_or_else(|| format!("--{key} needs a value"))?;
                values.insert(key.to_string(), value.clone());
                i += 2;
            }
        }
        Ok(Arguments { values, flags })
    }

    fn number(&self, key: &str) -> CliResult<Option<f64>> {
        self.values
            .get(key)
            .map(|v| {
                v.parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite())
                    .ok_or_else(|| format!("--{key} {v}: not a finite number"))
            })
            .transpose()
    }

    fn required(&self, key: &str) -> CliResult<f64> {
        self.number(key)?
            .ok_or_else(|| format!("--{key} is required"))
    }

    fn list(&self, key: &str) -> CliResult<Vec<f64>> {
        let text = self
            .values
            .get(key)
            .ok_or_else(|| format!("--{key} is required"))?;
        text.split(',')
            .map(|v| {
                v.trim()
                    .parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite())
                    .ok_or_else(|| format!("--{key}: {v} is not a finite number"))
            })
            .collect()
    }

    fn flight(&self, mach: f64, altitude_m: f64) -> CliResult<FlightCondition> {
        Ok(FlightCondition {
            mach,
            altitude_m,
            altitude_kind: if self.flags.iter().any(|f| f == "geometric") {
                AltitudeKind::Geometric
            } else {
                AltitudeKind::Geopotential
            },
            temperature_offset_k: self.number("delta-isa")?.unwrap_or(0.0),
        })
    }

    fn engine(&self) -> CliResult<Turbofan> {
        let path = self.values.get("engine").map_or_else(
            || resources::repository().join("engines/pycycle_mixedflow.json"),
            std::path::PathBuf::from,
        );
        let definition = EngineDefinition::from_json_path(&path).map_err(|e| e.to_string())?;
        Turbofan::design(definition).map_err(|e| format!("design of {}: {e}", path.display()))
    }
}

fn point(args: &Arguments) -> CliResult<()> {
    let engine = args.engine()?;
    let flight = args.flight(args.required("mach")?, args.required("altitude-m")?)?;
    let setting = PowerSetting {
        throttle: args.number("throttle")?.unwrap_or(1.0),
        afterburner: args.number("afterburner")?.unwrap_or(0.0),
    };
    let scheduled = engine
        .operating_point(flight, setting)
        .map_err(|e| e.to_string())?;
    let point = OperatingPoint {
        flight,
        tt4_k: args.number("tt4")?.unwrap_or(scheduled.tt4_k),
        afterburner_temperature_k: args.number("t-ab")?.or(scheduled.afterburner_temperature_k),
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

fn deck(args: &Arguments) -> CliResult<()> {
    let engine = args.engine()?;
    let (machs, altitudes, throttles) = (
        args.list("mach")?,
        args.list("altitude-m")?,
        args.list("throttle")?,
    );
    let afterburner = args.number("afterburner")?.unwrap_or(0.0);
    let mut out: Box<dyn Write> = match args.values.get("output") {
        Some(path) => Box::new(std::fs::File::create(path).map_err(|e| format!("{path}: {e}"))?),
        None => Box::new(std::io::stdout()),
    };
    let io = |e: std::io::Error| e.to_string();
    writeln!(
        out,
        "mach,altitude_m,throttle,afterburner,net_thrust_n,fuel_flow_kg_s,airflow_kg_s,tt4_k,n1_rpm,n2_rpm,status"
    )
    .map_err(io)?;
    let mut solver = engine.off_design_solver();
    for &altitude in &altitudes {
        for &mach in &machs {
            for &throttle in &throttles {
                let flight = args.flight(mach, altitude)?;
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

/// The geometric altitude of `--altitude-m` (geopotential unless `--geometric`).
fn geometric(args: &Arguments, altitude: f64) -> CliResult<f64> {
    if args.flags.iter().any(|f| f == "geometric") {
        Ok(altitude)
    } else {
        tbcc::atmosphere::at_geopotential_altitude(altitude, 0.0)
            .map(|air| air.geometric_altitude)
            .map_err(|e| e.to_string())
    }
}

fn combined(args: &Arguments) -> CliResult<()> {
    use tbcc::tbcc::mode::{ModeCommand, ModeSchedule};
    use tbcc::tbcc::{EngineInputs, EngineState, Plant, PlantParameters};
    let defaults = PlantParameters::repository_default();
    let plant = Plant::build(&PlantParameters {
        definition_file: args
            .values
            .get("engine")
            .cloned()
            .unwrap_or(defaults.definition_file),
        scale: args.number("scale")?.unwrap_or(defaults.scale),
        inlet_design_mach: args
            .number("inlet-design-mach")?
            .unwrap_or(defaults.inlet_design_mach),
        resources: defaults.resources,
    })
    .map_err(|e| e.to_string())?;
    let mode = args.number("mode")?.unwrap_or(0.0);
    let command = ModeCommand::from_code(mode as i32)
        .filter(|_| mode.fract() == 0.0)
        .ok_or_else(|| format!("--mode {mode}: not 0, 1 or 2"))?;
    let schedule = ModeSchedule {
        transition_mach: args.number("transition-mach")?.unwrap_or(2.5),
        tt2_max: args.number("tt2-max")?.unwrap_or(580.0),
        ..ModeSchedule::default()
    };
    let inputs = EngineInputs {
        mach: args.required("mach")?,
        altitude: geometric(args, args.required("altitude-m")?)?,
        delta_isa: args.number("delta-isa")?.unwrap_or(0.0),
        throttle: args.number("throttle")?.unwrap_or(1.0),
        afterburner: args.number("afterburner")?.unwrap_or(0.0),
        command,
    };
    let seconds = args.number("seconds")?.unwrap_or(15.0);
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
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("point") => Arguments::parse(&args[1..]).and_then(|a| point(&a)),
        Some("deck") => Arguments::parse(&args[1..]).and_then(|a| deck(&a)),
        Some("combined") => Arguments::parse(&args[1..]).and_then(|a| combined(&a)),
        _ => {
            print!("{USAGE}");
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("tbcc-turbofan: {message}");
            ExitCode::FAILURE
        }
    }
}
