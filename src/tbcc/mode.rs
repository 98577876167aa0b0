//! Mode logic of the combined engine: when the turbofan hands over to the ramjet and back.
//!
//! Wang et al. 2011 (Journal of Propulsion Technology 32(3), see `shared/reference`): the
//! turbofan flies the vehicle up to the transition Mach number (2.0 to 3.5, 2.5 chosen
//! there); two constraints set it, the turbofan's inlet total temperature limit (transition
//! cannot be late) and the thrust-continuity criterion (installed thrust may move by at most
//! 10 % during the transition). During the transition the ramjet is lit and brought up while
//! the air valve turns the inlet flow from the turbofan duct to the ramjet duct; the
//! turbofan, starved of air by the valve (its flow and fuel fall with its share), is shut
//! down once its duct is closed.
//!
//! This module is the sequence alone, as a state machine advanced in time:
//!
//! ```text
//!            M >= M_tr or Tt2 >= Tt2max                 valve at ramjet stop
//! Turbofan ──────────────────────────────▶ Transition ───────────────────────▶ Ramjet
//!    ▲                                      │     ▲                              │
//!    │ valve at turbofan stop               │     │ M >= M_tr again              │
//!    └──────────────── Reverse ◀────────────┘     └────────── Reverse ◀──────────┘
//!                                 M < M_tr - hysteresis (and Tt2 below its limit)
//! ```
//!
//! The air valve moves at its rate limit toward the side the phase wants, and in the
//! automatic sequence waits, both engines running in parallel, while the fuel controller
//! finds the thrust short of the transition's reference and more air for the engine the
//! valve turns toward would not raise it (where the ramjet cannot carry the turbofan's
//! thrust); the wait ends at the fan-face temperature limit. The ramjet is lit
//! an ignition delay after fuel is first scheduled and only at or above its ignition Mach
//! number; the turbofan is shut down once the valve has closed its duct. Below
//! transition.Mach, inside the hysteresis band, the automatic sequence relights it from
//! windmill on standby behind its closed duct (mode still ramjet), so that it has spooled up
//! when the reverse transition starts (a deceleration that reaches the reverse trigger
//! sooner than the spool-up takes, at the Mach rate estimated from the inputs, relights it
//! that much earlier, above transition.Mach if need be): on the way back the valve opens
//! the turbofan's duct only once it has spooled up to its lever (Wang et al. 2011 bring the
//! turbofan down to idle and stop it while the ramjet takes over; the reverse brings it up
//! before the ramjet gives way), and the ramjet holds the thrust meanwhile. In automatic mode the valve waits
//! for the ramjet's flame; a forced mode (`TurbofanOnly`, `RamjetOnly`) shuts the other
//! engine down at once and strokes the valve regardless, so that ramjet-only below the
//! ignition Mach number leaves no engine burning (`Mode::ShutDown`). The fuel schedules that
//! keep the thrust continuous belong to the engine's controller, which reads this state.

use serde::{Deserialize, Serialize};

use super::engine::{AFTERBURNER_FILL_TIME, RELIGHT_ACCELERATION_RATE};

/// Tolerance of the ignition timer against the delay, s.
const IGNITION_TIME_TOLERANCE: f64 = 1e-9;
/// Time constant of the flight Mach rate's estimate, s (assumed: long against the input's
/// staircase of communication steps of up to 50 ms, short against the seconds a
/// spool-up takes).
const MACH_RATE_TIME_CONSTANT: f64 = 0.5;
/// How long before a decelerating flight reaches the reverse transition's trigger the
/// turbofan is relit on standby: its spool-up from relight to full throttle
/// ([`RELIGHT_ACCELERATION_RATE`], 5 s) and the reheat manifold's fill
/// ([`AFTERBURNER_FILL_TIME`]), with the Mach rate estimate's time constant as margin, s.
const STANDBY_LEAD_TIME: f64 =
    1.0 / RELIGHT_ACCELERATION_RATE + AFTERBURNER_FILL_TIME + MACH_RATE_TIME_CONSTANT;

/// `control.mode`: what the vehicle asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ModeCommand {
    /// The schedule decides (0).
    Automatic,
    /// Turbofan only, whatever the Mach number (1).
    TurbofanOnly,
    /// Ramjet only (2); below its ignition Mach number it cannot burn.
    RamjetOnly,
}

impl ModeCommand {
    /// Every command with its name, at the index of its code (the FMU's Integer input).
    const CODES: [(ModeCommand, &'static str); 3] = [
        (ModeCommand::Automatic, "automatic"),
        (ModeCommand::TurbofanOnly, "turbofan only"),
        (ModeCommand::RamjetOnly, "ramjet only"),
    ];

    /// From the FMU's Integer input; `None` for a value outside 0..=2.
    pub fn from_code(code: i32) -> Option<Self> {
        let index = usize::try_from(code).ok()?;
        Self::CODES.get(index).map(|&(command, _)| command)
    }

    fn index(self) -> usize {
        Self::CODES
            .iter()
            .position(|&(command, _)| command == self)
            .expect("every command is listed")
    }

    /// The FMU's Integer input `control.mode` for this command.
    pub fn code(self) -> i32 {
        self.index() as i32
    }

    /// What the command asks for, in words (for messages).
    pub fn name(self) -> &'static str {
        Self::CODES[self.index()].1
    }
}

/// `mode.current`: which engine makes the thrust.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mode {
    /// The turbofan alone (0).
    Turbofan,
    /// Both, the air valve moving (1).
    Transition,
    /// The ramjet alone (2).
    Ramjet,
    /// No engine burns (3): ramjet only was asked for below its ignition Mach number.
    ShutDown,
}

impl Mode {
    pub fn code(self) -> i32 {
        match self {
            Mode::Turbofan => 0,
            Mode::Transition => 1,
            Mode::Ramjet => 2,
            Mode::ShutDown => 3,
        }
    }
}

/// The schedule's settings (parameters of the FMU).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModeSchedule {
    /// Flight Mach number at which the transition starts (Wang et al.: 2.0 to 3.5, 2.5).
    pub transition_mach: f64,
    /// The reverse transition starts this far below `transition_mach`, so that a vehicle
    /// hovering at the transition Mach number does not chatter between modes.
    pub hysteresis: f64,
    /// Fan-face total temperature at which the transition starts early [K].
    pub tt2_max: f64,
    /// Air-valve rate limit, full stroke per second [1/s].
    pub valve_rate: f64,
    /// From the first ramjet fuel to a stable flame [s].
    pub ignition_delay: f64,
    /// Lowest flight Mach number at which the ramjet can burn.
    pub ramjet_ignition_mach: f64,
}

impl Default for ModeSchedule {
    fn default() -> Self {
        ModeSchedule {
            transition_mach: 2.5,
            hysteresis: 0.1,
            tt2_max: super::plant::DEFAULT_TT2_MAX_K,
            valve_rate: 0.2,
            ignition_delay: 0.5,
            ramjet_ignition_mach: 1.8,
        }
    }
}

/// Which way the sequence is heading.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
enum Heading {
    ToTurbofan,
    ToRamjet,
}

/// What the sequence needs to know of the flight each step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModeInputs {
    pub command: ModeCommand,
    pub flight_mach: f64,
    /// Fan-face total temperature [K].
    pub tt2: f64,
    /// The fuel controller asks the valve to wait
    /// ([`super::controller::FuelController::valve_wait`]: thrust short of the transition's
    /// reference, and more air for the ramjet would not help): both engines run in parallel.
    pub valve_wait: bool,
    /// The running turbofan has spooled up from its relight to its lever (always true for
    /// one that was never shut down): on the reverse transition the valve opens its duct
    /// only then.
    pub turbofan_ready: bool,
}

/// The sequence's state: a dynamic state of the engine, captured by FMU states.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModeLogic {
    heading: Heading,
    /// The heading was forced by the command rather than chosen by the schedule.
    forced: bool,
    /// Air-valve position: 0 all flow to the turbofan duct, 1 all to the ramjet duct.
    valve: f64,
    /// Time the ramjet has had fuel while unlit [s].
    ignition_timer: f64,
    ramjet_lit: bool,
    /// The turbofan burns (false once shut down behind a closed duct, until relit).
    turbofan_running: bool,
    /// Flight Mach number of the last update with time (`None` before the first).
    #[serde(default)]
    last_mach: Option<f64>,
    /// Estimate of the flight Mach number's rate of change, 1/s (first-order filter of the
    /// inputs' differences, [`MACH_RATE_TIME_CONSTANT`]).
    #[serde(default)]
    mach_rate: f64,
}

/// Events of one update, for the engine's log.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum ModeEvent {
    TransitionStarted,
    ReverseTransitionStarted,
    RamjetLit,
    /// The flight Mach number fell below the ramjet's ignition Mach number.
    RamjetBlownOut,
    /// Its fuel was cut: the reverse transition finished, or turbofan-only was asked for.
    RamjetShutDown,
    TurbofanShutDown,
    TurbofanRelit,
}

impl ModeEvent {
    const ALL: [ModeEvent; 7] = [
        ModeEvent::TransitionStarted,
        ModeEvent::ReverseTransitionStarted,
        ModeEvent::RamjetLit,
        ModeEvent::RamjetBlownOut,
        ModeEvent::RamjetShutDown,
        ModeEvent::TurbofanShutDown,
        ModeEvent::TurbofanRelit,
    ];
}

/// The events of one update as a set (no allocation in the step path), in a fixed order.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ModeEvents(u8);

impl ModeEvents {
    fn push(&mut self, event: ModeEvent) {
        self.0 |= 1 << event as u8;
    }

    pub fn is_empty(&self) -> bool {
        self.0 == 0
    }

    pub fn contains(&self, event: ModeEvent) -> bool {
        self.0 & (1 << event as u8) != 0
    }

    pub fn iter(self) -> impl Iterator<Item = ModeEvent> {
        ModeEvent::ALL
            .into_iter()
            .filter(move |&e| self.contains(e))
    }
}

impl ModeLogic {
    /// The state at take-off: turbofan running, valve on the turbofan side.
    pub fn turbofan_start() -> Self {
        ModeLogic {
            heading: Heading::ToTurbofan,
            forced: false,
            valve: 0.0,
            ignition_timer: 0.0,
            ramjet_lit: false,
            turbofan_running: true,
            last_mach: None,
            mach_rate: 0.0,
        }
    }

    /// Updates the Mach rate estimate with the flight Mach number after `dt` seconds (a
    /// zero step, an initialization or evaluation, moves only the reference).
    fn estimate_mach_rate(&mut self, dt: f64, mach: f64) {
        if let Some(last) = self.last_mach.filter(|_| dt > 0.0) {
            let gain = (dt / MACH_RATE_TIME_CONSTANT).min(1.0);
            self.mach_rate += gain * ((mach - last) / dt - self.mach_rate);
        }
        self.last_mach = Some(mach);
    }

    /// Whether a decelerating flight reaches the reverse transition's trigger within
    /// [`STANDBY_LEAD_TIME`] at the estimated Mach rate.
    fn reverse_due(&self, inputs: &ModeInputs, schedule: &ModeSchedule) -> bool {
        let to_trigger = inputs.flight_mach - (schedule.transition_mach - schedule.hysteresis);
        self.mach_rate < 0.0 && to_trigger < -self.mach_rate * STANDBY_LEAD_TIME
    }

    pub fn valve_position(&self) -> f64 {
        self.valve
    }

    /// `transition.fraction`: progress from turbofan (0) to ramjet (1).
    pub fn transition_fraction(&self) -> f64 {
        self.valve
    }

    /// Whether the sequence heads for the ramjet (the valve opening its duct).
    pub fn toward_ramjet(&self) -> bool {
        self.heading == Heading::ToRamjet
    }

    pub fn ramjet_lit(&self) -> bool {
        self.ramjet_lit
    }

    pub fn turbofan_running(&self) -> bool {
        self.turbofan_running
    }

    /// Whether the ramjet is being fuelled (lit or waiting for its flame): on the way to it,
    /// and on the automatic way back until the valve has closed its duct.
    pub fn ramjet_fuelled(&self) -> bool {
        self.heading == Heading::ToRamjet || (!self.forced && self.valve > 0.0)
    }

    /// Whether a transition (either way) is under way: from the schedule's decision to
    /// head for the other engine until that engine alone runs.
    pub fn transition_running(&self) -> bool {
        match self.heading {
            Heading::ToRamjet => self.valve < 1.0,
            Heading::ToTurbofan => self.ramjet_lit || self.valve > 0.0,
        }
    }

    pub fn mode(&self) -> Mode {
        match (self.turbofan_running, self.ramjet_lit) {
            (true, false) if self.valve == 0.0 => Mode::Turbofan,
            (false, true) if self.valve == 1.0 => Mode::Ramjet,
            // The turbofan on standby behind its closed duct.
            (true, true) if self.valve == 1.0 && self.heading == Heading::ToRamjet => Mode::Ramjet,
            (false, false) => Mode::ShutDown,
            _ => Mode::Transition,
        }
    }

    /// Where the schedule wants the sequence to head now.
    fn wanted(&self, inputs: &ModeInputs, schedule: &ModeSchedule) -> Heading {
        match inputs.command {
            ModeCommand::TurbofanOnly => Heading::ToTurbofan,
            ModeCommand::RamjetOnly => Heading::ToRamjet,
            ModeCommand::Automatic => {
                let hot = inputs.tt2 >= schedule.tt2_max;
                match self.heading {
                    Heading::ToTurbofan
                        if inputs.flight_mach >= schedule.transition_mach || hot =>
                    {
                        Heading::ToRamjet
                    }
                    Heading::ToRamjet
                        if inputs.flight_mach < schedule.transition_mach - schedule.hysteresis
                            && !hot =>
                    {
                        Heading::ToTurbofan
                    }
                    heading => heading,
                }
            }
        }
    }

    /// Advances the sequence by `dt` seconds and returns what happened.
    pub fn update(&mut self, dt: f64, inputs: &ModeInputs, schedule: &ModeSchedule) -> ModeEvents {
        let mut events = ModeEvents::default();
        self.estimate_mach_rate(dt, inputs.flight_mach);
        let heading = self.wanted(inputs, schedule);
        if heading != self.heading {
            events.push(match heading {
                Heading::ToRamjet => ModeEvent::TransitionStarted,
                Heading::ToTurbofan => ModeEvent::ReverseTransitionStarted,
            });
            self.heading = heading;
        }
        self.forced = inputs.command != ModeCommand::Automatic;
        let ramjet_can_burn = inputs.flight_mach >= schedule.ramjet_ignition_mach;
        // The ramjet: lit after the ignition delay while it is fuelled and can burn.
        if self.ramjet_lit && !self.ramjet_fuelled() {
            self.ramjet_lit = false;
            self.ignition_timer = 0.0;
            events.push(ModeEvent::RamjetShutDown);
        } else if self.ramjet_lit && !ramjet_can_burn {
            self.ramjet_lit = false;
            self.ignition_timer = 0.0;
            events.push(ModeEvent::RamjetBlownOut);
        } else if !self.ramjet_lit && self.heading == Heading::ToRamjet && ramjet_can_burn {
            self.ignition_timer += dt;
            // A timer summed from steps of 0.01 s carries round-off: the tolerance makes the
            // flame light on the same step whatever the importer's clock rounding.
            if self.ignition_timer >= schedule.ignition_delay - IGNITION_TIME_TOLERANCE {
                self.ramjet_lit = true;
                events.push(ModeEvent::RamjetLit);
            }
        } else if !self.ramjet_lit {
            self.ignition_timer = 0.0;
        }
        // The valve turns the flow toward the ramjet once it burns (or when forced), and
        // back toward the turbofan once it has been relit and has spooled up. In the
        // automatic sequence it waits while the fuel controller asks it to (the thrust short
        // of the transition's reference): both engines then run in parallel, the turbofan
        // keeping its share, until the ramjet can carry more (stronger with Mach number on
        // the way up; on the way down, until the ramjet's hold has caught up). Wang et al. 2011's first constraint ends the
        // wait: at the fan-face temperature limit the turbofan must leave, whatever the thrust.
        let hot = inputs.tt2 >= schedule.tt2_max;
        let stroke = if inputs.valve_wait && !self.forced && !hot {
            0.0
        } else {
            schedule.valve_rate * dt
        };
        match self.heading {
            Heading::ToRamjet if self.ramjet_lit || self.forced => {
                self.valve = (self.valve + stroke).min(1.0)
            }
            Heading::ToRamjet => {}
            Heading::ToTurbofan if !self.turbofan_running => {
                self.turbofan_running = true;
                events.push(ModeEvent::TurbofanRelit);
            }
            Heading::ToTurbofan if inputs.turbofan_ready || self.forced => {
                self.valve = (self.valve - stroke).max(0.0)
            }
            Heading::ToTurbofan => {}
        }
        // Below transition.Mach, inside the hysteresis band, the automatic sequence keeps the
        // turbofan on standby behind its closed duct (relit and spooled up): the reverse
        // transition then finds it ready to take the air, and the ramjet holds the thrust
        // meanwhile. A deceleration that reaches the trigger sooner than the turbofan spools
        // up relights it earlier, as soon as its time to the trigger at the estimated Mach
        // rate is shorter than the spool-up. Otherwise above transition.Mach, or at the
        // fan-face limit, it is shut down.
        let standby = self.heading == Heading::ToRamjet
            && !self.forced
            && self.ramjet_lit
            && (inputs.flight_mach < schedule.transition_mach
                || self.reverse_due(inputs, schedule))
            && !hot;
        let turbofan_done =
            self.heading == Heading::ToRamjet && (self.valve >= 1.0 || self.forced) && !standby;
        if self.turbofan_running && turbofan_done {
            self.turbofan_running = false;
            events.push(ModeEvent::TurbofanShutDown);
        } else if !self.turbofan_running && standby && self.valve >= 1.0 {
            self.turbofan_running = true;
            events.push(ModeEvent::TurbofanRelit);
        }
        events
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fly(
        logic: &mut ModeLogic,
        schedule: &ModeSchedule,
        command: ModeCommand,
        mach: f64,
        seconds: f64,
    ) -> Vec<ModeEvent> {
        let dt = 0.01;
        let mut events = Vec::new();
        for _ in 0..(seconds / dt).round() as usize {
            let inputs = ModeInputs {
                command,
                flight_mach: mach,
                tt2: 300.0,
                valve_wait: false,
                turbofan_ready: true,
            };
            events.extend(logic.update(dt, &inputs, schedule).iter());
        }
        events
    }

    #[test]
    fn automatic_transition_runs_to_ramjet_and_back() {
        let schedule = ModeSchedule::default();
        let mut logic = ModeLogic::turbofan_start();
        assert!(fly(&mut logic, &schedule, ModeCommand::Automatic, 2.4, 5.0).is_empty());
        assert_eq!(logic.mode(), Mode::Turbofan);
        let events = fly(&mut logic, &schedule, ModeCommand::Automatic, 2.5, 0.3);
        assert_eq!(events, vec![ModeEvent::TransitionStarted]);
        assert_eq!(
            logic.mode(),
            Mode::Turbofan,
            "the valve waits for the ramjet flame"
        );
        let events = fly(&mut logic, &schedule, ModeCommand::Automatic, 2.5, 0.5);
        assert_eq!(events, vec![ModeEvent::RamjetLit]);
        assert_eq!(logic.mode(), Mode::Transition);
        // Full stroke at 0.2 per second takes 5 s.
        let events = fly(&mut logic, &schedule, ModeCommand::Automatic, 2.6, 5.1);
        assert_eq!(events, vec![ModeEvent::TurbofanShutDown]);
        assert_eq!(logic.mode(), Mode::Ramjet);
        // Inside the hysteresis band the turbofan is relit on standby behind its closed duct;
        // below it the reverse transition runs.
        let events = fly(&mut logic, &schedule, ModeCommand::Automatic, 2.45, 2.0);
        assert_eq!(events, vec![ModeEvent::TurbofanRelit]);
        assert_eq!(logic.mode(), Mode::Ramjet);
        assert!(!logic.transition_running());
        let events = fly(&mut logic, &schedule, ModeCommand::Automatic, 2.3, 6.0);
        assert_eq!(
            events,
            vec![
                ModeEvent::ReverseTransitionStarted,
                ModeEvent::RamjetShutDown
            ]
        );
        assert_eq!(logic.mode(), Mode::Turbofan);
    }

    #[test]
    fn the_reverse_valve_waits_for_the_relit_turbofan_to_spool_up() {
        let schedule = ModeSchedule::default();
        let mut logic = ModeLogic::turbofan_start();
        fly(&mut logic, &schedule, ModeCommand::Automatic, 2.6, 7.0);
        assert_eq!(logic.mode(), Mode::Ramjet);
        assert!(!logic.turbofan_running());
        let mut inputs = ModeInputs {
            command: ModeCommand::Automatic,
            flight_mach: 2.3,
            tt2: 300.0,
            valve_wait: false,
            turbofan_ready: false,
        };
        let mut events = Vec::new();
        for _ in 0..100 {
            events.extend(logic.update(0.01, &inputs, &schedule).iter());
        }
        assert_eq!(
            events,
            vec![
                ModeEvent::ReverseTransitionStarted,
                ModeEvent::TurbofanRelit
            ]
        );
        assert_eq!(
            logic.valve_position(),
            1.0,
            "the valve waits for the spool-up"
        );
        assert!(
            logic.ramjet_fuelled(),
            "the ramjet holds the thrust meanwhile"
        );
        inputs.turbofan_ready = true;
        logic.update(0.01, &inputs, &schedule);
        assert!(logic.valve_position() < 1.0);
    }

    #[test]
    fn the_turbofan_is_on_standby_only_inside_the_hysteresis_band() {
        let schedule = ModeSchedule::default();
        let mut logic = ModeLogic::turbofan_start();
        fly(&mut logic, &schedule, ModeCommand::Automatic, 2.6, 7.0);
        // Held long enough at each Mach number for the rate estimate to forget the jump.
        let events = fly(&mut logic, &schedule, ModeCommand::Automatic, 2.45, 3.0);
        assert_eq!(events, vec![ModeEvent::TurbofanRelit]);
        assert_eq!(logic.mode(), Mode::Ramjet);
        assert_eq!(logic.valve_position(), 1.0);
        let events = fly(&mut logic, &schedule, ModeCommand::Automatic, 2.55, 0.1);
        assert_eq!(events, vec![ModeEvent::TurbofanShutDown]);
        // A hot fan face keeps it shut down inside the band.
        let inputs = ModeInputs {
            command: ModeCommand::Automatic,
            flight_mach: 2.45,
            tt2: schedule.tt2_max,
            valve_wait: false,
            turbofan_ready: true,
        };
        assert!(logic.update(0.01, &inputs, &schedule).is_empty());
        assert!(!logic.turbofan_running());
    }

    #[test]
    fn a_hot_fan_face_starts_the_transition_early() {
        let schedule = ModeSchedule::default();
        let mut logic = ModeLogic::turbofan_start();
        let inputs = ModeInputs {
            command: ModeCommand::Automatic,
            flight_mach: 2.2,
            tt2: schedule.tt2_max + 1.0,
            valve_wait: false,
            turbofan_ready: true,
        };
        let events: Vec<_> = logic.update(0.01, &inputs, &schedule).iter().collect();
        assert_eq!(events, vec![ModeEvent::TransitionStarted]);
    }

    #[test]
    fn ramjet_only_below_its_ignition_mach_leaves_no_engine_burning() {
        let schedule = ModeSchedule::default();
        let mut logic = ModeLogic::turbofan_start();
        let events = fly(&mut logic, &schedule, ModeCommand::RamjetOnly, 1.0, 1.0);
        assert_eq!(
            events,
            vec![ModeEvent::TransitionStarted, ModeEvent::TurbofanShutDown]
        );
        assert!(!logic.ramjet_lit());
        assert_eq!(logic.mode(), Mode::ShutDown);
        // At Mach 2 it lights; slowing below the ignition Mach number blows it out.
        let events = fly(&mut logic, &schedule, ModeCommand::RamjetOnly, 2.0, 6.0);
        assert_eq!(events, vec![ModeEvent::RamjetLit]);
        assert_eq!(logic.mode(), Mode::Ramjet);
        let events = fly(&mut logic, &schedule, ModeCommand::RamjetOnly, 1.5, 0.1);
        assert_eq!(events, vec![ModeEvent::RamjetBlownOut]);
        assert_eq!(logic.mode(), Mode::ShutDown);
        // Turbofan only cuts the ramjet at once and relights the turbofan.
        let events = fly(&mut logic, &schedule, ModeCommand::TurbofanOnly, 3.0, 6.0);
        assert_eq!(
            events,
            vec![
                ModeEvent::ReverseTransitionStarted,
                ModeEvent::TurbofanRelit
            ]
        );
        assert_eq!(logic.mode(), Mode::Turbofan);
    }

    #[test]
    fn the_valve_never_leaves_its_stroke_for_any_step() {
        let schedule = ModeSchedule::default();
        let mut logic = ModeLogic::turbofan_start();
        for (k, dt) in [1e-4, 1.0, 0.3, 7.0, 1e-3]
            .iter()
            .cycle()
            .take(200)
            .enumerate()
        {
            let mach = if k % 7 < 4 { 3.0 } else { 1.0 };
            let inputs = ModeInputs {
                command: ModeCommand::Automatic,
                flight_mach: mach,
                tt2: 400.0,
                valve_wait: false,
                turbofan_ready: true,
            };
            logic.update(*dt, &inputs, &schedule);
            assert!((0.0..=1.0).contains(&logic.valve_position()));
            assert!(
                logic.turbofan_running() || logic.ramjet_lit() || logic.mode() == Mode::ShutDown
            );
        }
    }

    #[test]
    fn the_valve_waits_while_the_thrust_is_short_unless_the_fan_face_is_hot() {
        let schedule = ModeSchedule::default();
        let mut logic = ModeLogic::turbofan_start();
        fly(&mut logic, &schedule, ModeCommand::Automatic, 2.5, 1.0);
        let valve = logic.valve_position();
        assert!(valve > 0.0, "the valve opened once the ramjet was lit");
        let mut inputs = ModeInputs {
            command: ModeCommand::Automatic,
            flight_mach: 2.5,
            tt2: 300.0,
            valve_wait: true,
            turbofan_ready: true,
        };
        for _ in 0..100 {
            logic.update(0.01, &inputs, &schedule);
        }
        assert_eq!(
            logic.valve_position(),
            valve,
            "both engines run in parallel"
        );
        inputs.tt2 = schedule.tt2_max;
        logic.update(0.01, &inputs, &schedule);
        assert!(
            logic.valve_position() > valve,
            "at the Tt2 limit the turbofan must leave"
        );
    }

    #[test]
    fn a_fast_deceleration_relights_the_turbofan_before_the_band() {
        let schedule = ModeSchedule::default();
        let mut logic = ModeLogic::turbofan_start();
        fly(&mut logic, &schedule, ModeCommand::Automatic, 3.2, 7.0);
        assert!(!logic.turbofan_running());
        let decelerate = |logic: &mut ModeLogic, rate: f64, until: f64| {
            let dt = 0.02;
            let mut mach = 3.2;
            let mut relit_at = None;
            while mach > until {
                mach -= rate * dt;
                let inputs = ModeInputs {
                    command: ModeCommand::Automatic,
                    flight_mach: mach,
                    tt2: 300.0,
                    valve_wait: false,
                    turbofan_ready: false,
                };
                let events = logic.update(dt, &inputs, &schedule);
                if events.contains(ModeEvent::TurbofanRelit) && relit_at.is_none() {
                    relit_at = Some(mach);
                }
            }
            relit_at
        };
        // At 0.1 Mach/s the trigger (2.4) is reached in 6 s from Mach 3.0: relit there,
        // above transition.Mach, in time for its spool-up.
        let relit_at = decelerate(&mut logic, 0.1, 2.45).expect("relit");
        let lead = (relit_at - 2.4) / 0.1;
        assert!(
            (STANDBY_LEAD_TIME - 0.3..=STANDBY_LEAD_TIME).contains(&lead),
            "relit {lead} s before the trigger"
        );
        assert!(relit_at > schedule.transition_mach);
        // Slowly, it waits for the band.
        let mut slow = ModeLogic::turbofan_start();
        fly(&mut slow, &schedule, ModeCommand::Automatic, 3.2, 7.0);
        let relit_at = decelerate(&mut slow, 0.005, 2.45).expect("relit");
        assert!(relit_at < schedule.transition_mach);
    }
}
