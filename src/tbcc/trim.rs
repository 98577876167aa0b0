//! Initialization anywhere (issue 14 item 1): the end state of the mode sequence and of the
//! ramjet's fuel schedule at constant inputs, so that leaving initialization mode starts the
//! engine in the steady state of the mode the logic selects at the flight condition, and the
//! error when the selected mode cannot run there.
//!
//! Automatic: the sequence starts from its take-off state (turbofan, valve on its side) and
//! is run to its end at the initial inputs: turbofan below transition.Mach (and below the
//! fan-face temperature limit), ramjet at or above it. Inside the hysteresis band
//! [transition.Mach - hysteresis, transition.Mach) the sequence keeps the turbofan, as a
//! vehicle that has climbed into the band has it (the band only delays the reverse
//! transition; with no history the take-off state decides). Forced modes shut the other
//! engine at once ([`super::mode`]).

use super::controller::FuelController;
use super::engine::EngineSettings;
use super::mode::{Mode, ModeCommand, ModeEvents, ModeInputs, ModeLogic, ModeSchedule};
use crate::flight::FlightState;

/// Longer than every time the sequence and the fuel schedule take at constant inputs (the
/// ignition delay, a full valve stroke, the equivalence ratio's rate-limited approach to
/// its schedule, the spool run-down of a shut-down turbofan), s: one update of this length
/// leaves each at its end.
pub const SETTLING_TIME: f64 = 1.0e4;

/// The first stroke of the approach to the choking limit, s of the fuel schedule's rate
/// limit (the strokes halve; [`CHOKING_APPROACH_STEPS`] of them end within 0.1 % of a second's
/// stroke).
pub const CHOKING_APPROACH_TIME: f64 = 1.0;
/// Strokes of the approach to the choking limit.
pub const CHOKING_APPROACH_STEPS: usize = 10;

/// A mode asked for (or selected) at initialization that cannot run at the flight
/// condition: an error for a forced mode, a warning in automatic ([`super::EngineState::trim`]).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "control.mode = {} ({}) cannot run at flight.Mach = {mach}, flight.altitude = {altitude} m: \
     {why}",
    command.code(),
    command.name()
)]
pub struct ModeCannotRun {
    pub command: ModeCommand,
    pub mach: f64,
    /// m.
    pub altitude: f64,
    pub why: String,
}

/// The sequence at its end for `command` in `flight`, from its take-off state; an error
/// when it ends with no engine burning (ramjet only below its ignition Mach number: only a
/// forced mode gets there).
pub fn settled_sequence(
    command: ModeCommand,
    flight: &FlightState,
    schedule: &ModeSchedule,
) -> Result<ModeLogic, ModeCannotRun> {
    let mut logic = ModeLogic::turbofan_start();
    logic.update(
        SETTLING_TIME,
        &ModeInputs {
            command,
            flight_mach: flight.mach,
            tt2: flight.total_temperature,
            // A settled sequence runs no transition, so nothing holds the valve.
            valve_wait: false,
            // Nor a relight: the turbofan that runs at the end was never shut down.
            turbofan_ready: true,
        },
        schedule,
    );
    if logic.mode() == Mode::ShutDown {
        return Err(ModeCannotRun {
            command,
            mach: flight.mach,
            altitude: flight.altitude,
            why: format!(
                "the ramjet burns only at or above ramjet.ignitionMach = {} and the turbofan is \
                 shut down",
                schedule.ramjet_ignition_mach
            ),
        });
    }
    Ok(logic)
}

/// Moves `fuel` along its schedule for `logic` at `settings` for `seconds` at constant
/// inputs (no transition runs in a settled sequence, so the installed thrust is not read;
/// thermal choking, which caps the schedule, is found by the engine's evaluation).
pub fn advance_fuel_schedule(
    fuel: &mut FuelController,
    logic: &ModeLogic,
    settings: EngineSettings,
    seconds: f64,
) {
    // No transition runs, so which jet is faster does not matter.
    fuel.update(
        seconds,
        logic,
        &ModeEvents::default(),
        settings,
        0.0,
        None,
        false,
    );
}
