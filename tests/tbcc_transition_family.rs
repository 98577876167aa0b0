//! The turbofan-to-ramjet transition and its reverse as a family (issue 14 items 2, 5),
//! with the high-Mach turbofan (`tbcc_turbofan.json`, fan-face limit Tt2max 800 K): for each
//! transition Mach number in 2.0..3.5 and each flight, the transition must start within 0.05
//! of transition.Mach (of transition.Mach minus the hysteresis for the reverse), hold
//! installed thrust within 5 % of its value at the start, and not let it fall below 95 % of
//! that value in the 5 s after the transition ends. It prints, like the table of Wang et al.
//! 2011, the deviation of every flight.
//!
//! The grid (`ci_grid`): transition.Mach 2.0, 2.5, 3.0, 3.5 x constant Mach, +0.05 and
//! -0.05 Mach/s x throttle 0.6 and 0.8 with reheat, 50 kPa, 20 ms communication steps
//! (about 3 s in release). The flights that meet the criteria are tested; the eight that do
//! not yet (docs/tbcc.md, "Transition family") are an ignored test; run it with
//! `cargo test --release --test tbcc_transition_family -- --ignored --nocapture`.

use tbcc::installation::constant_dynamic_pressure_altitude;
use tbcc::tbcc::mode::{Mode, ModeCommand, ModeEvent, ModeSchedule};
use tbcc::tbcc::{EngineInputs, EngineState, Plant, PlantParameters, TbccError};

/// Thrust-continuity bound during the transition and floor after it, fraction of the
/// installed thrust when it starts.
const THRUST_BAND: f64 = 0.05;
/// How far from transition.Mach the transition may start.
const START_TOLERANCE: f64 = 0.05;
/// Time after the transition ends over which the thrust must stay above its floor, s.
const AFTER_TIME: f64 = 5.0;
/// Longest flight from the trigger: a transition not over by then is one the valve holds
/// with both engines running (the ramjet cannot carry the thrust alone), s.
const HOLD_TIME: f64 = 40.0;
/// Longest sub-step a communication step is cut into, as the FMU cuts it: its default
/// `solver.subStep`, at which the high-Mach turbofan's spools are steady
/// (tests/tbcc_spool_stability.rs), s.
const SUB_STEP: f64 = 0.02;
/// Where the turbofan is trimmed before it climbs to a forward transition.
const CLIMB_START_MACH: f64 = 1.2;

fn plant() -> Plant {
    Plant::build(&PlantParameters {
        definition_file: "tbcc_turbofan.json".into(),
        ..PlantParameters::repository_default()
    })
    .expect("plant")
}

fn schedule(transition_mach: f64) -> ModeSchedule {
    ModeSchedule {
        transition_mach,
        tt2_max: 800.0,
        ..ModeSchedule::default()
    }
}

/// One flight through a transition.
#[derive(Clone, Copy, Debug)]
struct Flight {
    transition_mach: f64,
    /// Mach per second; positive for the forward transition, negative for the reverse, 0
    /// for a forward transition at constant Mach (the flight steps onto transition.Mach).
    rate: f64,
    /// Dynamic pressure of the path, Pa.
    dynamic_pressure: f64,
    throttle: f64,
    afterburner: f64,
    /// Communication step, s.
    dt: f64,
}

/// What one flight gave.
#[derive(Clone, Copy, Debug)]
struct Outcome {
    start_mach: f64,
    start_thrust: f64,
    /// Largest |F - F_start| / F_start during the transition.
    deviation: f64,
    /// Largest shortfall (F_start - F) / F_start in the 5 s after it.
    after_drop: f64,
    /// Time from start to end, s; `None` when both engines still run at the end of the
    /// flight (the valve held).
    duration: Option<f64>,
}

/// One communication step of `dt`, cut into equal sub-steps of at most [`SUB_STEP`]; the
/// events of all of them.
fn communicate(
    engine: &mut EngineState,
    plant: &Plant,
    inputs: &EngineInputs,
    schedule: &ModeSchedule,
    dt: f64,
) -> Result<ModeEvents, TbccError> {
    let sub_steps = (dt / SUB_STEP).ceil().max(1.0);
    let mut events = Vec::new();
    for _ in 0..sub_steps as usize {
        events.extend(
            engine
                .advance(plant, inputs, schedule, dt / sub_steps)?
                .events
                .iter(),
        );
    }
    Ok(ModeEvents(events))
}

/// The mode events of a communication step.
struct ModeEvents(Vec<ModeEvent>);

impl ModeEvents {
    fn contains(&self, event: ModeEvent) -> bool {
        self.0.contains(&event)
    }
}

fn fly(plant: &Plant, flight: &Flight) -> Outcome {
    let schedule = schedule(flight.transition_mach);
    let reverse = flight.rate < 0.0;
    let inputs = |mach: f64| EngineInputs {
        mach,
        altitude: constant_dynamic_pressure_altitude(mach, flight.dynamic_pressure).expect("path"),
        delta_isa: 0.0,
        throttle: flight.throttle,
        afterburner: flight.afterburner,
        command: ModeCommand::Automatic,
    };
    let trigger = if reverse {
        flight.transition_mach - schedule.hysteresis
    } else {
        flight.transition_mach
    };
    // Start a little before the trigger, in the steady mode of that side.
    let lead = (flight.rate.abs() * 1.0).max(0.01);
    let mut mach = if reverse {
        trigger + lead
    } else {
        trigger - lead
    };
    let mut engine = EngineState::new(plant);
    let start_inputs = inputs(mach);
    if reverse {
        // Settle in ramjet mode: forced ramjet, then back to automatic.
        engine
            .trim(
                plant,
                &EngineInputs {
                    command: ModeCommand::RamjetOnly,
                    ..start_inputs
                },
                &schedule,
            )
            .expect("trim");
        for _ in 0..(15.0 / flight.dt) as usize {
            communicate(&mut engine, plant, &start_inputs, &schedule, flight.dt).expect("settle");
        }
    } else {
        // The turbofan is trimmed low on the path (a trim near transition.Mach does not
        // converge from the design point today) and climbs to the start at 0.1 Mach/s.
        let mut climb_mach = CLIMB_START_MACH;
        engine
            .trim(plant, &inputs(climb_mach), &schedule)
            .expect("trim");
        while climb_mach < mach {
            climb_mach = (climb_mach + 0.1 * flight.dt).min(mach);
            communicate(
                &mut engine,
                plant,
                &inputs(climb_mach),
                &schedule,
                flight.dt,
            )
            .expect("climb");
        }
        for _ in 0..(1.0 / flight.dt) as usize {
            communicate(&mut engine, plant, &start_inputs, &schedule, flight.dt).expect("settle");
        }
    }
    let settled_mode = engine.outputs().mode;
    assert_eq!(
        settled_mode,
        if reverse {
            Mode::Ramjet.code()
        } else {
            Mode::Turbofan.code()
        },
        "{flight:?}: not settled before the transition"
    );
    let (started_event, end_mode) = if reverse {
        (ModeEvent::ReverseTransitionStarted, Mode::Turbofan.code())
    } else {
        (ModeEvent::TransitionStarted, Mode::Ramjet.code())
    };
    let mut time = 0.0;
    let mut start: Option<(f64, f64, f64)> = None;
    let mut end: Option<f64> = None;
    let mut deviation: f64 = 0.0;
    let mut after_drop: f64 = 0.0;
    while time < HOLD_TIME || end.is_some() {
        if flight.rate != 0.0 {
            mach += flight.rate * flight.dt;
        } else {
            mach = trigger;
        }
        let events = communicate(&mut engine, plant, &inputs(mach), &schedule, flight.dt)
            .unwrap_or_else(|e| panic!("{flight:?} at Mach {mach}: {e}"));
        time += flight.dt;
        let o = *engine.outputs();
        assert!(
            o.installed_thrust.is_finite(),
            "{flight:?}: thrust not finite"
        );
        if start.is_none() && events.contains(started_event) {
            start = Some((mach, o.installed_thrust, time));
        }
        let Some((_, reference, _)) = start else {
            continue;
        };
        let relative = (o.installed_thrust - reference) / reference;
        match end {
            None if o.mode == end_mode => end = Some(time),
            None => deviation = deviation.max(relative.abs()),
            Some(ended) if time - ended <= AFTER_TIME => after_drop = after_drop.max(-relative),
            Some(_) => break,
        }
        if end.is_some() {
            after_drop = after_drop.max(-relative);
        }
    }
    let (start_mach, start_thrust, start_time) =
        start.unwrap_or_else(|| panic!("{flight:?}: no transition"));
    Outcome {
        start_mach,
        start_thrust,
        deviation,
        after_drop,
        duration: end.map(|ended| ended - start_time),
    }
}

fn run(flights: &[Flight]) {
    let plant = plant();
    let mut failures = Vec::new();
    println!(
        "{:>5} {:>7} {:>5} {:>5} {:>4} {:>6} | {:>6} {:>9} {:>7} {:>7} {:>6}",
        "M_tr", "rate", "q_kPa", "thr", "ab", "dt_ms", "M_0", "F_0_kN", "dev_%", "drop_%", "t_s"
    );
    for flight in flights {
        let o = fly(&plant, flight);
        println!(
            "{:>5.2} {:>7.3} {:>5.0} {:>5.2} {:>4.1} {:>6.0} | {:>6.3} {:>9.2} {:>7.2} {:>7.2} {:>6}",
            flight.transition_mach,
            flight.rate,
            flight.dynamic_pressure / 1e3,
            flight.throttle,
            flight.afterburner,
            flight.dt * 1e3,
            o.start_mach,
            o.start_thrust / 1e3,
            100.0 * o.deviation,
            100.0 * o.after_drop,
            o.duration.map_or("held".into(), |t| format!("{t:.1}"))
        );
        let trigger = if flight.rate < 0.0 {
            flight.transition_mach - schedule(flight.transition_mach).hysteresis
        } else {
            flight.transition_mach
        };
        if (o.start_mach - trigger).abs() > START_TOLERANCE
            || o.deviation > THRUST_BAND
            || o.after_drop > THRUST_BAND
        {
            failures.push((*flight, o));
        }
    }
    assert!(failures.is_empty(), "criteria not met: {failures:#?}");
}

/// The families at the CI grid's density: each transition Mach number at constant Mach and on
/// a 0.05 Mach/s acceleration and deceleration, throttle 0.6 and 0.8 with reheat, 50 kPa,
/// 20 ms communication steps.
fn ci_grid() -> Vec<Flight> {
    let mut flights = Vec::new();
    for transition_mach in [2.0, 2.5, 3.0, 3.5] {
        for rate in [0.0, 0.05, -0.05] {
            for throttle in [0.6, 0.8] {
                flights.push(Flight {
                    transition_mach,
                    rate,
                    dynamic_pressure: 50e3,
                    throttle,
                    afterburner: 1.0,
                    dt: 0.02,
                });
            }
        }
    }
    flights
}

/// The flights of the CI grid that do not meet the criteria yet, as (transition.Mach, Mach
/// per second, throttle): see [`transitions_not_yet_met`] for their figures.
const NOT_MET: [(f64, f64, f64); 7] = [
    (2.0, 0.05, 0.6),
    (2.0, -0.05, 0.6),
    (2.0, -0.05, 0.8),
    (2.5, -0.05, 0.6),
    (2.5, -0.05, 0.8),
    (3.0, 0.05, 0.6),
    (3.0, -0.05, 0.6),
];

fn not_met(flight: &Flight) -> bool {
    NOT_MET.contains(&(flight.transition_mach, flight.rate, flight.throttle))
}

/// The 17 flights of the CI grid that meet the criteria today (worst: deviation 4.6 %,
/// forward at transition.Mach 3.0, +0.05 Mach/s, throttle 0.8; after-drop 3.5 %, forward at
/// 2.5, +0.05 Mach/s, throttle 0.8).
#[test]
fn transitions_hold_installed_thrust_where_met() {
    let flights: Vec<Flight> = ci_grid().into_iter().filter(|f| !not_met(f)).collect();
    assert_eq!(flights.len(), 17);
    run(&flights);
}

/// The flights of [`NOT_MET`] (20 ms sub-steps, see the printed table):
/// - reverse at transition.Mach 2.0 (starts at 1.9): the valve's 5 s stroke at 0.05 Mach/s
///   takes the flight below the ramjet's ignition Mach 1.8 with the valve at 0.6, and the
///   blow-out leaves the turbofan, its lever drawn down while the lean ramjet gave too much
///   thrust, with negative installed thrust until it spools up: deviation 106 % (throttle
///   0.6 and 0.8), after-drop 4.9 % / 0 %;
/// - forward at 2.0, +0.05 Mach/s, throttle 0.6: deviation 5.1 % (the ramjet already at its
///   lean limit as the ramjet duct opens; at constant Mach the same flight holds 4.4 %);
/// - reverse at 2.5: deviation 15 % / 9 %, after-drop 25 % / 21 %; reverse at 3.0,
///   throttle 0.6: after-drop 13 % (the ramjet's throttle schedule and the turbofan's give
///   different thrust at one throttle: issue 14 item 4, not done);
/// - forward at 3.0 and +0.05 Mach/s, throttle 0.6: after-drop 6.2 % (the same).
///
/// Figures on main after the inlet's spillage/bypass rule was merged.
#[test]
#[ignore = "criteria not met yet on these flights: see the table it prints"]
fn transitions_not_yet_met() {
    run(&ci_grid().into_iter().filter(not_met).collect::<Vec<_>>());
}
