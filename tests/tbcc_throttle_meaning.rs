//! One meaning of `control.throttle` in every mode (issue 14 item 4), selected by
//! [`ThrottleMeaning::ThrustDemand`] (the FMU's `control.throttleMeaning` = 1; the default,
//! [`ThrottleMeaning::PerEngine`], is each engine's own setting and builds no table): the
//! throttle demands a fraction of the installed thrust available at the flight condition
//! (src/tbcc/thrust_demand.rs), so that
//! - installed thrust is monotone in throttle at a fixed flight condition in every mode
//!   (turbofan dry and with reheat, ramjet), Mach 0.5-4.5 on the 30/50/70 kPa paths;
//! - at one flight condition both engines give the demanded thrust where it lies within
//!   both engines' ranges (the feed-forward settings' error: interpolation and similarity);
//! - a throttle held through the forward transition (throttle 0.6-1 dry and with reheat,
//!   transition.Mach 2.0/2.5/3.0/3.5, 30/50/70 kPa, 0.05 Mach/s) keeps installed thrust
//!   within 5 % of its value at the start, during the transition and in the 5 s after it.
//!
//! `cargo test --release --test tbcc_throttle_meaning -- --include-ignored --nocapture`
//! prints every figure.

use std::time::Instant;

use tbcc::flight::FlightState;
use tbcc::installation::constant_dynamic_pressure_altitude;
use tbcc::tbcc::mode::{Mode, ModeCommand, ModeEvent, ModeSchedule};
use tbcc::tbcc::{
    engine_settings, EngineInputs, EngineSettings, EngineState, Plant, PlantParameters,
    ThrottleMeaning,
};

/// Largest fall of installed thrust as the throttle rises, fraction of the span from
/// throttle 0 to 1: the turbofan's own steady thrust falls by 2.9 N near full lever at Mach 3
/// with reheat (70 kPa: 85 660.9 N at the lever of throttle 0.7, 85 658.0 N at full lever; 3e-5
/// of the thrust, 9.4e-5 of the span), which a demand just below its maximum reaches.
const MONOTONE_TOLERANCE: f64 = 2e-4;
/// Span of a throttle sweep, as a fraction of its thrust level, below which the throttle has
/// no authority there (found: forced turbofan with reheat at Mach 3.5, 3 N of 46 kN) and a
/// fall is measured against the level instead of the span.
const FLAT_SPAN: f64 = 1e-3;
/// Dynamic pressures of the families, Pa.
const DYNAMIC_PRESSURES: [f64; 3] = [30e3, 50e3, 70e3];
/// Thrust-continuity band through the transition, fraction of the thrust at its start.
const THRUST_BAND: f64 = 0.05;
/// Time after the transition over which the band still holds, s.
const AFTER_TIME: f64 = 5.0;
/// Sub-step and communication step of the transition flights, s (the FMU's default).
const SUB_STEP: f64 = 0.02;

/// The default engine with the throttle as a thrust demand.
fn plant() -> Plant {
    Plant::build(&PlantParameters {
        throttle_meaning: ThrottleMeaning::ThrustDemand,
        ..PlantParameters::repository_default()
    })
    .expect("plant")
}

fn inputs(mach: f64, dynamic_pressure: f64, throttle: f64, afterburner: f64) -> EngineInputs {
    EngineInputs {
        mach,
        altitude: constant_dynamic_pressure_altitude(mach, dynamic_pressure).expect("path"),
        delta_isa: 0.0,
        throttle,
        afterburner,
        command: ModeCommand::Automatic,
    }
}

/// The steady installed thrust of the engine settled in `command` at `inputs`, N; `None`
/// where that mode cannot be trimmed.
fn steady(plant: &Plant, inputs: &EngineInputs, command: ModeCommand) -> Option<f64> {
    let mut engine = EngineState::new(plant);
    let inputs = EngineInputs { command, ..*inputs };
    let notes = engine.trim(plant, &inputs, &ModeSchedule::default()).ok()?;
    notes
        .warning
        .is_none()
        .then(|| engine.outputs().installed_thrust)
}

/// The forced modes of the families, with their reheat setting.
const MODES: [(&str, ModeCommand, f64); 3] = [
    ("turbofan dry", ModeCommand::TurbofanOnly, 0.0),
    ("turbofan reheat", ModeCommand::TurbofanOnly, 1.0),
    ("ramjet", ModeCommand::RamjetOnly, 0.0),
];

/// Installed thrust never falls as the throttle rises (0 to 1 by 0.1) at a fixed flight
/// condition, in every forced mode, Mach 0.5-4.5 by 0.5 on the three paths; the largest
/// fall is printed and must be below [`MONOTONE_TOLERANCE`] of the flight condition's span
/// (of its thrust level where the span is below [`FLAT_SPAN`] of it).
#[test]
fn installed_thrust_is_monotone_in_throttle_in_every_mode() {
    let plant = plant();
    let started = Instant::now();
    let mut worst: (f64, String) = (0.0, "-".into());
    let mut curves = 0;
    let mut flat_curves = 0;
    for (name, command, afterburner) in MODES {
        for q in DYNAMIC_PRESSURES {
            for m in 1..=9 {
                let mach = 0.5 * f64::from(m);
                let thrust: Option<Vec<f64>> = (0..=10)
                    .map(|k| {
                        let throttle = f64::from(k) / 10.0;
                        steady(&plant, &inputs(mach, q, throttle, afterburner), command)
                    })
                    .collect();
                let Some(thrust) = thrust else { continue };
                curves += 1;
                let level = thrust.iter().fold(0.0_f64, |m, f| m.max(f.abs()));
                let span = (thrust[10] - thrust[0]).abs();
                // A curve the throttle has no authority over (span within the trim's
                // resolution of its level) is judged against its level: its falls are the
                // trims' round-off, not a reversal.
                let flat = span < FLAT_SPAN * level;
                flat_curves += usize::from(flat);
                let scale = if flat { level } else { span.max(1.0) };
                for (k, pair) in thrust.windows(2).enumerate() {
                    let fall = (pair[0] - pair[1]) / scale;
                    if fall > worst.0 {
                        worst = (
                            fall,
                            format!(
                                "{name}, Mach {mach}, {} kPa, throttle {:.1} -> {:.1}: {:.1} -> {:.1} N",
                                q / 1e3,
                                k as f64 / 10.0,
                                (k + 1) as f64 / 10.0,
                                pair[0],
                                pair[1]
                            ),
                        );
                    }
                }
                println!(
                    "{name:16} Mach {mach:.1} {:2.0} kPa: F_ins kN at throttle 0, 0.5, 1: {:.2} {:.2} {:.2}",
                    q / 1e3,
                    thrust[0] / 1e3,
                    thrust[5] / 1e3,
                    thrust[10] / 1e3
                );
            }
        }
    }
    println!(
        "{curves} throttle sweeps ({flat_curves} flat: the throttle has no authority); largest \
         fall {:.3e} of the span, of the level for flat ones ({}); {} thrust nodes trimmed in \
         {:.1} s with the sweeps",
        worst.0,
        worst.1,
        plant.thrust_demand.node_count(),
        started.elapsed().as_secs_f64()
    );
    assert!(curves >= 50, "only {curves} sweeps could be trimmed");
    assert!(
        worst.0 < MONOTONE_TOLERANCE,
        "thrust falls with throttle: {}",
        worst.1
    );
}

/// At one flight condition the turbofan (dry and with reheat) and the ramjet are both asked
/// for F_dem and give it, where F_dem lies inside the engine's steady range, within
/// [`DEMAND_TOLERANCE`]: Mach 2.0-3.5 by 0.25, 30/50/70 kPa, throttle 0.2-0.9; elsewhere the
/// engine is at the end of its range. The largest error is printed.
#[test]
fn each_engine_gives_the_demanded_thrust() {
    const DEMAND_TOLERANCE: f64 = 0.03;
    let plant = plant();
    let schedule = ModeSchedule::default();
    let mut worst: (f64, String) = (0.0, "-".into());
    let mut compared = 0;
    for (name, command, afterburner) in MODES {
        for q in DYNAMIC_PRESSURES {
            for m in 0..=6 {
                let mach = 2.0 + 0.25 * f64::from(m);
                for k in 2..=9 {
                    let throttle = f64::from(k) / 10.0;
                    let inputs = inputs(mach, q, throttle, afterburner);
                    let flight =
                        FlightState::new(inputs.mach, inputs.altitude, 0.0).expect("flight");
                    let Some(demand) = plant.thrust_demand.demand(
                        &plant,
                        &flight,
                        throttle,
                        afterburner,
                        schedule.ramjet_ignition_mach,
                    ) else {
                        continue;
                    };
                    let demanded = demand.thrust;
                    let setting = if command == ModeCommand::RamjetOnly {
                        demand.settings.ramjet
                    } else {
                        demand.settings.turbofan
                    };
                    if setting <= 0.0 || setting >= 1.0 {
                        continue;
                    }
                    let Some(thrust) = steady(&plant, &inputs, command) else {
                        continue;
                    };
                    compared += 1;
                    // Relative to the demand, but not less than a tenth of the envelope's top
                    // (dry part throttle near Mach 3 asks for 1-2 kN).
                    let scale = demanded.abs().max(0.1 * demand.range.1.abs());
                    let error = (thrust - demanded).abs() / scale;
                    if error > worst.0 {
                        worst = (
                            error,
                            format!(
                                "{name}, Mach {mach}, {} kPa, throttle {throttle}: {:.2} kN for \
                                 {:.2} kN demanded",
                                q / 1e3,
                                thrust / 1e3,
                                demanded / 1e3
                            ),
                        );
                    }
                }
            }
        }
    }
    println!(
        "{compared} points inside an engine's range; largest error {:.2} % ({})",
        100.0 * worst.0,
        worst.1
    );
    assert!(compared >= 100, "only {compared} points compared");
    assert!(worst.0 < DEMAND_TOLERANCE, "{}", worst.1);
}

/// One forward flight: the turbofan trimmed at Mach 1.2, climbing at 0.1 Mach/s to 1 s
/// before transition.Mach (to 0.01 below it and 2 s there at constant Mach), then at `rate`
/// through the transition and 5 s on.
#[derive(Debug, Clone, Copy)]
struct HeldFlight {
    transition_mach: f64,
    /// Mach/s through the transition; 0: at transition.Mach.
    rate: f64,
    dynamic_pressure: f64,
    throttle: f64,
    afterburner: f64,
}

/// What a flight gave: F_0 at the transition's start, N; the largest |F/F_0 - 1| during it;
/// the largest shortfall (F_0 - F)/F_0 in the 5 s after; the thrust 5 s after over F_0.
#[derive(Debug, Clone, Copy)]
struct Held {
    start_mach: f64,
    start_thrust: f64,
    deviation: f64,
    drop: f64,
    after: f64,
}

fn fly(plant: &Plant, flight: &HeldFlight) -> Result<Held, String> {
    let schedule = ModeSchedule {
        transition_mach: flight.transition_mach,
        ..ModeSchedule::default()
    };
    let at = |mach: f64| {
        inputs(
            mach,
            flight.dynamic_pressure,
            flight.throttle,
            flight.afterburner,
        )
    };
    let mut engine = EngineState::new(plant);
    let mut mach = 1.2;
    engine
        .trim(plant, &at(mach), &schedule)
        .map_err(|e| format!("trim: {e}"))?;
    // Constant Mach: settled 2 s at 0.01 below transition.Mach, then at it.
    let lead = flight.transition_mach
        - if flight.rate == 0.0 {
            0.01
        } else {
            flight.rate
        };
    let mut settled = 0.0;
    let mut start: Option<(f64, f64)> = None;
    let mut ended: Option<f64> = None;
    let mut deviation: f64 = 0.0;
    let mut drop: f64 = 0.0;
    let mut time = 0.0;
    loop {
        mach = if mach < lead {
            (mach + SUB_STEP * 0.1).min(lead)
        } else if flight.rate != 0.0 {
            mach + SUB_STEP * flight.rate
        } else if settled < 2.0 {
            settled += SUB_STEP;
            lead
        } else {
            flight.transition_mach
        };
        let notes = engine
            .advance(plant, &at(mach), &schedule, SUB_STEP)
            .map_err(|e| format!("Mach {mach:.3}: {e}"))?;
        time += SUB_STEP;
        let thrust = engine.outputs().installed_thrust;
        if start.is_none() && notes.events.contains(ModeEvent::TransitionStarted) {
            start = Some((mach, thrust));
        }
        let Some((_, reference)) = start else {
            if time > 60.0 {
                return Err("no transition".into());
            }
            continue;
        };
        if ended.is_none() && engine.outputs().mode == Mode::Ramjet.code() {
            ended = Some(time);
        }
        if ended.is_none() {
            deviation = deviation.max((thrust / reference - 1.0).abs());
        } else {
            drop = drop.max(1.0 - thrust / reference);
        }
        if ended.is_some_and(|end| time - end >= AFTER_TIME) || time > 90.0 {
            let (start_mach, start_thrust) = start.expect("started");
            return Ok(Held {
                start_mach,
                start_thrust,
                deviation,
                drop,
                after: thrust / reference,
            });
        }
    }
}

/// Every flight of the held-throttle family (module notes).
fn held_family() -> Vec<HeldFlight> {
    let mut flights = Vec::new();
    for transition_mach in [2.0, 2.5, 3.0, 3.5] {
        for rate in [0.0, 0.05] {
            for dynamic_pressure in DYNAMIC_PRESSURES {
                for afterburner in [0.0, 1.0] {
                    for throttle in [0.6, 0.7, 0.8, 0.9, 1.0] {
                        flights.push(HeldFlight {
                            transition_mach,
                            rate,
                            dynamic_pressure,
                            throttle,
                            afterburner,
                        });
                    }
                }
            }
        }
    }
    flights
}

/// Flies `flights` on two threads and prints each; returns those outside the band.
fn fly_held(flights: &[HeldFlight]) -> Vec<String> {
    let plant = plant();
    let started = Instant::now();
    let half = flights.len().div_ceil(2).max(1);
    let flown: Vec<Result<Held, String>> = std::thread::scope(|scope| {
        let parts: Vec<_> = flights
            .chunks(half)
            .map(|part| {
                let plant = &plant;
                scope.spawn(move || part.iter().map(|f| fly(plant, f)).collect::<Vec<_>>())
            })
            .collect();
        parts
            .into_iter()
            .flat_map(|part| part.join().expect("flight thread"))
            .collect()
    });
    let mut table =
        String::from("M_tr  rate  q_kPa  AB  thr |  M_0   F_0_kN  dev_%  drop_%  F_5s/F_0\n");
    let mut failures = Vec::new();
    let mut worst: f64 = 0.0;
    for (flight, held) in flights.iter().zip(flown) {
        let label = format!(
            "{:4.2} {:5.3} {:5.0} {:3.0} {:4.1}",
            flight.transition_mach,
            flight.rate,
            flight.dynamic_pressure / 1e3,
            flight.afterburner,
            flight.throttle
        );
        match held {
            Ok(h) => {
                table += &format!(
                    "{label} | {:5.3} {:7.2} {:6.2} {:6.2} {:7.3}\n",
                    h.start_mach,
                    h.start_thrust / 1e3,
                    100.0 * h.deviation,
                    100.0 * h.drop,
                    h.after
                );
                let largest = h.deviation.max(h.drop);
                worst = worst.max(largest);
                if largest > THRUST_BAND {
                    failures.push(format!(
                        "{flight:?}: {:.2} / {:.2} %",
                        100.0 * h.deviation,
                        100.0 * h.drop
                    ));
                }
            }
            Err(error) => {
                table += &format!("{label} | failed: {error}\n");
                failures.push(format!("{flight:?}: {error}"));
            }
        }
    }
    println!(
        "{table}worst deviation {:.2} %; {} of {} flights outside {} %; {:.1} s, {} thrust nodes",
        100.0 * worst,
        failures.len(),
        flights.len(),
        100.0 * THRUST_BAND,
        started.elapsed().as_secs_f64(),
        plant.thrust_demand.node_count()
    );
    failures
}

/// The held-throttle family (120 flights); prints every flight.
#[test]
#[ignore = "figures for docs/tbcc.md"]
fn a_held_throttle_keeps_installed_thrust_through_the_transition() {
    let failures = fly_held(&held_family());
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// What the tables cost (printed, not asserted): the first demand at a flight condition
/// trims its nodes (turbofan with reheat and ramjet at four corners), later ones read them;
/// and a whole 50 kPa climb's nodes, Mach 0.3-4.5 by 0.05, dry and with reheat.
#[test]
fn thrust_table_cost() {
    let plant = plant();
    let schedule = ModeSchedule::default();
    let demand = |mach: f64, afterburner: f64| {
        let inputs = inputs(mach, 50e3, 0.7, afterburner);
        let flight = FlightState::new(mach, inputs.altitude, 0.0).expect("flight");
        plant.thrust_demand.demand(
            &plant,
            &flight,
            0.7,
            afterburner,
            schedule.ramjet_ignition_mach,
        )
    };
    let started = Instant::now();
    assert!(demand(2.55, 1.0).is_some());
    let cold = started.elapsed();
    let nodes = plant.thrust_demand.node_count();
    let started = Instant::now();
    let calls = 10_000;
    for k in 0..calls {
        assert!(demand(2.55 + 1e-6 * f64::from(k), 1.0).is_some());
    }
    let warm = started.elapsed() / calls;
    let started = Instant::now();
    for k in 0..=84 {
        for afterburner in [0.0, 1.0] {
            demand(0.3 + 0.05 * f64::from(k), afterburner);
        }
    }
    println!(
        "first demand at Mach 2.55, 50 kPa: {:.1} ms ({nodes} nodes); then {:.2} us a demand; \
         the 50 kPa climb's nodes, dry and reheat: {:.2} s ({} nodes)",
        cold.as_secs_f64() * 1e3,
        warm.as_secs_f64() * 1e6,
        started.elapsed().as_secs_f64(),
        plant.thrust_demand.node_count()
    );
}

/// The default meaning, [`ThrottleMeaning::PerEngine`], is main's: at throttle 0.7 the
/// turbofan's lever and the ramjet's fuel-schedule position are 0.7, in turbofan mode at
/// Mach 0.8 and in ramjet mode at Mach 3.0 (50 kPa), through a trim and a second of steps, and
/// no thrust table is trimmed; the thrust demand sets the turbofan elsewhere.
#[test]
fn the_per_engine_meaning_sets_each_engine_to_the_throttle() {
    let per_engine = Plant::build(&PlantParameters::repository_default()).expect("plant");
    assert_eq!(per_engine.throttle_meaning, ThrottleMeaning::PerEngine);
    let schedule = ModeSchedule::default();
    for (mach, command) in [
        (0.8, ModeCommand::TurbofanOnly),
        (3.0, ModeCommand::RamjetOnly),
    ] {
        let inputs = EngineInputs {
            command,
            ..inputs(mach, 50e3, 0.7, 0.0)
        };
        let flight = FlightState::new(mach, inputs.altitude, 0.0).expect("flight");
        assert_eq!(
            engine_settings(&per_engine, &inputs, &flight, &schedule),
            EngineSettings::uniform(0.7),
            "Mach {mach}"
        );
        let mut engine = EngineState::new(&per_engine);
        engine.trim(&per_engine, &inputs, &schedule).expect("trim");
        for _ in 0..50 {
            engine
                .advance_in(&per_engine, &inputs, &flight, &schedule, SUB_STEP)
                .expect("step");
        }
        assert!(engine.outputs().installed_thrust > 0.0, "Mach {mach}");
    }
    assert_eq!(per_engine.thrust_demand.node_count(), 0);

    let demand = plant();
    let inputs = EngineInputs {
        command: ModeCommand::TurbofanOnly,
        ..inputs(0.8, 50e3, 0.7, 0.0)
    };
    let flight = FlightState::new(0.8, inputs.altitude, 0.0).expect("flight");
    let lever = engine_settings(&demand, &inputs, &flight, &schedule).turbofan;
    println!("turbofan lever at throttle 0.7, Mach 0.8, 50 kPa: per engine 0.7, thrust demand {lever:.4}");
    assert!((lever - 0.7).abs() > 1e-3, "{lever}");
}
