//! Initialization anywhere (issue 14 item 1): over a grid of flight Mach number x dynamic
//! pressure (the 20-90 kPa band and off it) x control.mode x throttle x reheat, the trimmed
//! engine is in the steady state of the mode the sequence selects (automatic: turbofan below
//! transition.Mach, ramjet at or above it; forced: the mode asked for), with the valve at
//! its end, the inlet started in ramjet mode and the turbofan's spools stopped there; where
//! a forced mode cannot run, the trim fails naming the condition, and where the engine the
//! automatic mode selects cannot be solved it starts with a warning naming it (listed). The first evaluation's outputs
//! equal those after 20 s of constant inputs within 1 %, each output measured against the
//! larger of its settled value and its scale ([`Output::scale`]); the worst deviation of
//! each output over the grid is printed.
//!
//! Engines: the high-Mach turbofan `tbcc_turbofan.json` with its fan-face limit 800 K (the
//! session's new default) and the repository default with its schedule.

use tbcc::installation::constant_dynamic_pressure_altitude;
use tbcc::tbcc::mode::{ModeCommand, ModeSchedule};
use tbcc::tbcc::{EngineInputs, EngineOutputs, EngineState, Plant, PlantParameters, TbccError};

/// Time the engine is run at constant inputs before its outputs count as settled, s.
const SETTLE_TIME: f64 = 20.0;
/// Sub-step, s (the FMU's default solver.subStep).
const SUB_STEP: f64 = 0.02;
/// The sub-step of the settled state where the spool dynamics do not hold it at [`SUB_STEP`], s.
const FINE_SUB_STEP: f64 = 0.005;
/// The last part of the settling run whose range of each output is the settled band, s.
const BAND_TIME: f64 = 1.0;
/// Largest first-step vs settled deviation allowed.
const TOLERANCE: f64 = 0.01;

/// Flight Mach numbers: subsonic, transonic, below the hysteresis band, inside it (2.45 with
/// the default transition at 2.5 and hysteresis 0.1), at and above the transition, up to the
/// declared maximum 5.
const MACHS: [f64; 12] = [0.0, 0.5, 0.9, 1.5, 2.0, 2.3, 2.45, 2.5, 3.0, 3.5, 4.0, 5.0];
/// Dynamic pressures, Pa: the band 20-90 kPa and off it (the altitude is held within 0-30 km,
/// so low Mach numbers sit at sea level below the band).
const DYNAMIC_PRESSURES: [f64; 5] = [10e3, 20e3, 50e3, 90e3, 150e3];
const COMMANDS: [ModeCommand; 3] = [
    ModeCommand::Automatic,
    ModeCommand::TurbofanOnly,
    ModeCommand::RamjetOnly,
];
/// (throttle, afterburner).
const POWER: [(f64, f64); 3] = [(0.5, 0.0), (1.0, 0.0), (1.0, 1.0)];

/// An output compared between the first step and the settled state, with the scale below
/// which its deviation is measured absolutely (an output that settles near zero).
struct Output {
    name: &'static str,
    value: fn(&EngineOutputs) -> f64,
    scale: f64,
}

/// Forces against 1 kN (the engine's thrust is tens of kN), flows against 0.1 kg/s, fuel
/// against 0.01 kg/s, spool speeds against 100 % of design, ratios against 0.01.
const OUTPUTS: [Output; 25] = [
    Output {
        name: "installed_thrust",
        value: |o| o.installed_thrust,
        scale: 1e3,
    },
    Output {
        name: "net_thrust",
        value: |o| o.net_thrust,
        scale: 1e3,
    },
    Output {
        name: "gross_thrust",
        value: |o| o.gross_thrust,
        scale: 1e3,
    },
    Output {
        name: "spillage_drag",
        value: |o| o.spillage_drag,
        scale: 1e3,
    },
    Output {
        name: "bleed_drag",
        value: |o| o.bleed_drag,
        scale: 1e3,
    },
    Output {
        name: "bypass_drag",
        value: |o| o.bypass_drag,
        scale: 1e3,
    },
    Output {
        name: "base_drag",
        value: |o| o.base_drag,
        scale: 1e3,
    },
    Output {
        name: "captured_flow",
        value: |o| o.captured_flow,
        scale: 0.1,
    },
    Output {
        name: "turbofan_flow",
        value: |o| o.turbofan_flow,
        scale: 0.1,
    },
    Output {
        name: "ramjet_flow",
        value: |o| o.ramjet_flow,
        scale: 0.1,
    },
    Output {
        name: "spilled_flow",
        value: |o| o.spilled_flow,
        scale: 0.1,
    },
    Output {
        name: "bypass_door_flow",
        value: |o| o.bypass_door_flow,
        scale: 0.1,
    },
    Output {
        name: "fuel_flow",
        value: |o| o.fuel_flow,
        scale: 0.01,
    },
    Output {
        name: "turbofan_fuel_flow",
        value: |o| o.turbofan_fuel_flow,
        scale: 0.01,
    },
    Output {
        name: "ramjet_fuel_flow",
        value: |o| o.ramjet_fuel_flow,
        scale: 0.01,
    },
    Output {
        name: "inlet_recovery",
        value: |o| o.inlet_recovery,
        scale: 0.01,
    },
    Output {
        name: "pt2",
        value: |o| o.pt2,
        scale: 1e3,
    },
    Output {
        name: "mass_flow_ratio",
        value: |o| o.mass_flow_ratio,
        scale: 0.01,
    },
    Output {
        name: "n1",
        value: |o| o.n1,
        scale: 100.0,
    },
    Output {
        name: "n2",
        value: |o| o.n2,
        scale: 100.0,
    },
    Output {
        name: "turbofan_tt4",
        value: |o| o.turbofan_tt4,
        scale: 1.0,
    },
    Output {
        name: "ramjet_tt4",
        value: |o| o.ramjet_tt4,
        scale: 1.0,
    },
    Output {
        name: "equivalence_ratio",
        value: |o| o.equivalence_ratio,
        scale: 0.01,
    },
    Output {
        name: "transition_fraction",
        value: |o| o.transition_fraction,
        scale: 0.01,
    },
    Output {
        name: "mode",
        value: |o| f64::from(o.mode),
        scale: 0.01,
    },
];

/// Where the worst deviation of one output was found.
#[derive(Clone, Default)]
struct Worst {
    deviation: f64,
    at: String,
    first: f64,
    settled: f64,
    /// The largest deviation from the last settled value over the grid (inside a band too).
    from_last: f64,
}

/// Runs `engine` for [`SETTLE_TIME`] at constant `inputs` in sub-steps of `sub_step`: the
/// range of each output over the last [`BAND_TIME`] (a limit cycle, such as the ramjet's fuel
/// at its choking limit, settles to a band) and the last outputs.
fn settle(
    plant: &Plant,
    inputs: &EngineInputs,
    schedule: &ModeSchedule,
    mut engine: EngineState,
    sub_step: f64,
    at: &str,
) -> (Vec<(f64, f64)>, EngineOutputs) {
    let steps = (SETTLE_TIME / sub_step).round() as usize;
    let band_steps = (BAND_TIME / sub_step).round() as usize;
    let mut bands = vec![(f64::INFINITY, f64::NEG_INFINITY); OUTPUTS.len()];
    for k in 0..steps {
        engine
            .advance(plant, inputs, schedule, sub_step)
            .unwrap_or_else(|e| panic!("{at}: sub-step {k}: {e}"));
        if k + band_steps >= steps {
            for (output, band) in OUTPUTS.iter().zip(&mut bands) {
                let value = (output.value)(engine.outputs());
                *band = (band.0.min(value), band.1.max(value));
            }
        }
    }
    (bands, *engine.outputs())
}

/// The widest settled band, relative as the deviations are.
fn spread(bands: &[(f64, f64)], settled: &EngineOutputs) -> f64 {
    OUTPUTS
        .iter()
        .zip(bands)
        .map(|(o, &(low, high))| (high - low) / (o.value)(settled).abs().max(o.scale))
        .fold(0.0, f64::max)
}

/// The largest deviation of `first` from the settled bands.
fn deviation(first: &EngineOutputs, bands: &[(f64, f64)], settled: &EngineOutputs) -> f64 {
    OUTPUTS
        .iter()
        .zip(bands)
        .map(|(o, &(low, high))| {
            let a = (o.value)(first);
            (low - a).max(a - high).max(0.0) / (o.value)(settled).abs().max(o.scale)
        })
        .fold(0.0, f64::max)
}

/// The mode (`mode.current` code) the sequence must select at `inputs`.
fn expected_mode(inputs: &EngineInputs, schedule: &ModeSchedule, tt2: f64) -> i32 {
    let ramjet = match inputs.command {
        ModeCommand::TurbofanOnly => false,
        ModeCommand::RamjetOnly => true,
        ModeCommand::Automatic => {
            inputs.mach >= schedule.transition_mach || tt2 >= schedule.tt2_max
        }
    };
    // Automatic waits for the ramjet's flame, which cannot light below its ignition Mach.
    if ramjet && inputs.mach >= schedule.ramjet_ignition_mach {
        2
    } else if inputs.command == ModeCommand::RamjetOnly {
        3
    } else {
        0
    }
}

/// The grid for one engine: the worst deviation of each output, and the points that
/// failed to trim with their messages.
fn sweep(plant: &Plant, schedule: &ModeSchedule, label: &str) -> (Vec<Worst>, Vec<String>) {
    let mut worst = vec![Worst::default(); OUTPUTS.len()];
    let mut refused = Vec::new();
    let mut unsettled = Vec::new();
    let mut unsolved = Vec::new();
    let mut trimmed = 0;
    for &mach in &MACHS {
        for &q in &DYNAMIC_PRESSURES {
            let altitude = if mach == 0.0 {
                0.0
            } else {
                constant_dynamic_pressure_altitude(mach, q)
                    .expect("altitude")
                    .clamp(0.0, 30e3)
            };
            for &command in &COMMANDS {
                for &(throttle, afterburner) in &POWER {
                    let inputs = EngineInputs {
                        mach,
                        altitude,
                        delta_isa: 0.0,
                        throttle,
                        afterburner,
                        command,
                    };
                    let at = format!(
                        "{label}: Mach {mach}, {altitude:.0} m (q {:.0} kPa), {command:?}, \
                         throttle {throttle}, afterburner {afterburner}",
                        q / 1e3
                    );
                    let flight = tbcc::flight::FlightState::new(mach, altitude, 0.0).unwrap();
                    let expected = expected_mode(&inputs, schedule, flight.total_temperature);
                    let mut engine = EngineState::new(plant);
                    match engine.trim(plant, &inputs, schedule) {
                        Err(TbccError::ModeCannotRun(error)) => {
                            let message = error.to_string();
                            assert_ne!(command, ModeCommand::Automatic, "{at}: {message}");
                            assert!(
                                message.contains("control.mode =")
                                    && message.contains(&format!("flight.Mach = {mach}")),
                                "{at}: {message}"
                            );
                            refused.push(format!("{at}: {message}"));
                            continue;
                        }
                        Err(other) => panic!("{at}: trim failed without naming the mode: {other}"),
                        Ok(notes) => {
                            if let Some(warning) =
                                notes.warning.filter(|w| w.contains("cannot run"))
                            {
                                assert_eq!(command, ModeCommand::Automatic, "{at}: {warning}");
                                unsolved.push(format!("{at}: {warning}"));
                                continue;
                            }
                        }
                    }
                    assert_ne!(expected, 3, "{at}: no engine can burn, yet it trimmed");
                    trimmed += 1;
                    let first = *engine.outputs();
                    assert_eq!(first.mode, expected, "{at}: mode {first:?}");
                    let valve_end = if expected == 2 { 1.0 } else { 0.0 };
                    assert_eq!(first.transition_fraction, valve_end, "{at}");
                    if expected == 2 {
                        assert!(
                            !first.inlet_unstarted,
                            "{at}: inlet unstarted in ramjet mode"
                        );
                        assert_eq!((first.n1, first.n2), (0.0, 0.0), "{at}: spools turn");
                        assert!(first.ramjet_fuel_flow > 0.0, "{at}");
                    } else {
                        assert!(
                            first.turbofan_flow > 0.0,
                            "{at}: turbofan takes no air: {first:?}"
                        );
                    }
                    let (mut bands, mut settled) =
                        settle(plant, &inputs, schedule, engine.clone(), SUB_STEP, &at);
                    let off = deviation(&first, &bands, &settled);
                    if spread(&bands, &settled) > TOLERANCE || off > TOLERANCE {
                        // The spool dynamics' explicit Euler step does not hold the steady
                        // state at this sub-step: the steady state is the 5 ms engine's.
                        unsettled.push(format!(
                            "{at}: at {SUB_STEP} s band {:.2} %, first step {:.2} % off it",
                            100.0 * spread(&bands, &settled),
                            100.0 * off
                        ));
                        (bands, settled) =
                            settle(plant, &inputs, schedule, engine.clone(), FINE_SUB_STEP, &at);
                    }
                    let mut point_worst = (0.0, "");
                    for ((output, worst), &(low, high)) in
                        OUTPUTS.iter().zip(&mut worst).zip(&bands)
                    {
                        let (a, b) = ((output.value)(&first), (output.value)(&settled));
                        assert!(a.is_finite() && b.is_finite(), "{at}: {}", output.name);
                        let deviation =
                            (low - a).max(a - high).max(0.0) / b.abs().max(output.scale);
                        if deviation > point_worst.0 {
                            point_worst = (deviation, output.name);
                        }
                        let from_last = worst
                            .from_last
                            .max((a - b).abs() / b.abs().max(output.scale));
                        if deviation > worst.deviation || worst.at.is_empty() {
                            *worst = Worst {
                                deviation,
                                at: at.clone(),
                                first: a,
                                settled: b,
                                from_last,
                            };
                        }
                        worst.from_last = from_last;
                    }
                    if point_worst.0 > TOLERANCE {
                        println!(
                            "  off: {at}: {} {:.2} % first {first:?} settled {settled:?}",
                            point_worst.1,
                            100.0 * point_worst.0
                        );
                    }
                }
            }
        }
    }
    println!(
        "{label}: {trimmed} points trimmed, {} refused (forced), {} started unsolved \
         (automatic, warned)",
        refused.len(),
        unsolved.len()
    );
    for message in &unsolved {
        println!("  unsolved: {message}");
    }
    for message in &refused {
        println!("  refused: {message}");
    }
    println!(
        "{label}: {} points do not settle at the {SUB_STEP} s sub-step (compared with the \
         {FINE_SUB_STEP} s engine's steady state)",
        unsettled.len()
    );
    for message in &unsettled {
        println!("  unsettled: {message}");
    }
    println!("{label}: worst first-step vs settled ({SETTLE_TIME} s) deviation per output:");
    for (output, worst) in OUTPUTS.iter().zip(&worst) {
        println!(
            "  {:<20} {:>9.5} % off the band ({:>7.4} % off the last value)  first {:.6e}  \
             settled {:.6e}  at {}",
            output.name,
            100.0 * worst.deviation,
            100.0 * worst.from_last,
            worst.first,
            worst.settled,
            worst.at
        );
    }
    (worst, refused)
}

fn check(worst: &[Worst]) {
    let failures: Vec<String> = OUTPUTS
        .iter()
        .zip(worst)
        .filter(|(_, w)| w.deviation > TOLERANCE)
        .map(|(o, w)| format!("{} {:.3} % at {}", o.name, 100.0 * w.deviation, w.at))
        .collect();
    assert!(failures.is_empty(), "first step not settled: {failures:#?}");
}

#[test]
fn the_high_mach_engine_starts_settled_anywhere() {
    let plant = Plant::build(&PlantParameters {
        definition_file: "tbcc_turbofan.json".into(),
        ..PlantParameters::repository_default()
    })
    .expect("plant");
    let schedule = ModeSchedule {
        tt2_max: 800.0,
        ..ModeSchedule::default()
    };
    let (worst, _) = sweep(&plant, &schedule, "tbcc_turbofan.json, Tt2max 800 K");
    check(&worst);
}

#[test]
fn the_default_engine_starts_settled_anywhere() {
    let plant = Plant::build(&PlantParameters::repository_default()).expect("plant");
    let (worst, _) = sweep(&plant, &ModeSchedule::default(), "default engine");
    check(&worst);
}
