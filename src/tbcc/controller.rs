//! Ramjet fuel control of the combined engine.
//!
//! * During a transition (either way) the controller holds the installed thrust at its
//!   value when the transition started, F_ref, the thrust-continuity criterion of
//!   Wang et al. 2011 (installed thrust within 10 % through the transition at constant
//!   throttle). Integral action on the relative thrust error:
//!   `d(phi)/dt = k_i (F_ref - F_ins) / |F_ref|`, phi limited to the ramjet's lean and
//!   rich limits (clamping is the anti-windup). With dF/d(phi) of the order of F_ref the
//!   loop's time constant is about 1/k_i, and the error that follows the turbofan's
//!   thrust ramp of F_ref/T_valve is about 1/(k_i T_valve) of F_ref
//!   (k_i = [`THRUST_HOLD_GAIN`], T_valve the valve's full-stroke time).
//! * Outside transitions the lit ramjet follows its fuel schedule
//!   `phi = phi_lean + s (phi_rich - phi_lean)`, approached at the fuel valve's rate limit
//!   [`FUEL_RATE_LIMIT`], so that the end of a transition has no step. The schedule position
//!   `s` is the throttle itself ([`super::ThrottleMeaning::PerEngine`]) or the position that
//!   gives the throttle's thrust demand ([`super::thrust_demand`]: the same installed thrust
//!   the turbofan is set to give at that throttle and flight condition), so that the hold's
//!   reference and the schedule ask for about the same thrust when a transition ends.
//! * The turbofan's lever takes the part of the hold the ramjet cannot: with the ramjet at
//!   its lean limit and the thrust above F_ref (the turbofan's share of the air giving more
//!   thrust than the leanest ramjet would of it), the lever is drawn below the throttle's lever
//!   ([`super::engine::engine_settings`]) by the same integral law, `d(lever)/dt = k_l (F_ref - F_ins) / |F_ref|`
//!   (k_l = [`LEVER_HOLD_GAIN`], slower than the ramjet's loop: the spools take about a second
//!   to follow), and rises back with the error while below it; after the transition it
//!   returns to the throttle's lever at [`LEVER_RETURN_RATE`], never above it.
//! * An unlit ramjet waits at the light-off equivalence ratio [`LIGHT_OFF_EQUIVALENCE`].
//! * The controller tells the mode logic when the air valve must wait
//!   ([`FuelController::valve_wait`]): thrust short of the reference by more than
//!   [`THRUST_SHORTFALL`] with the engine the valve turns toward having the slower fully
//!   expanded jet, or, on the reverse transition, over it by as much while the lever comes
//!   down.

use serde::{Deserialize, Serialize};

use super::engine::EngineSettings;
use super::mode::{ModeEvent, ModeEvents, ModeLogic};
use super::plant::Plant;

/// Integral gain of the thrust hold, 1/s (assumed; time constant 0.1 s).
pub const THRUST_HOLD_GAIN: f64 = 10.0;
/// Rate limit of the scheduled equivalence ratio, 1/s (assumed: after a transition the ramjet moves from the thrust hold to the throttle schedule over seconds, not as a step).
pub const FUEL_RATE_LIMIT: f64 = 0.1;
/// Integral gain of the turbofan lever's share of the thrust hold, 1/s (assumed: a time
/// constant of 0.2 s, so that the lever keeps up with the valve; the spools lag it by about a
/// second).
pub const LEVER_HOLD_GAIN: f64 = 5.0;
/// Rate at which the turbofan lever returns to the pilot's throttle after a transition,
/// full stroke per second (assumed, the order of [`FUEL_RATE_LIMIT`]).
pub const LEVER_RETURN_RATE: f64 = 0.1;
/// Equivalence ratio at light-off (assumed, above the usual lean limits).
pub const LIGHT_OFF_EQUIVALENCE: f64 = 0.4;
/// Shortfall of installed thrust below the transition's reference, as a fraction of it,
/// beyond which the valve may wait for the ramjet (assumed: a fifth of the 5 % thrust-continuity
/// band, above the loop's round-off).
pub const THRUST_SHORTFALL: f64 = 0.01;

/// The ramjet fuel controller's state.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FuelController {
    equivalence_ratio: f64,
    /// Installed thrust when the running transition started, N.
    reference_thrust: Option<f64>,
    lean_limit: f64,
    rich_limit: f64,
    /// The last update asked the valve to wait ([`FuelController::valve_wait`]).
    #[serde(default)]
    valve_wait: bool,
    /// The turbofan lever while it is below the pilot's throttle (`None`: at the throttle).
    #[serde(default)]
    turbofan_lever: Option<f64>,
}

impl FuelController {
    pub fn new(plant: &Plant) -> FuelController {
        let parameters = plant.ramjet.parameters();
        FuelController {
            equivalence_ratio: LIGHT_OFF_EQUIVALENCE
                .clamp(parameters.lean_limit, parameters.rich_limit),
            reference_thrust: None,
            lean_limit: parameters.lean_limit,
            rich_limit: parameters.rich_limit,
            valve_wait: false,
            turbofan_lever: None,
        }
    }

    /// The commanded equivalence ratio.
    pub fn equivalence_ratio(&self) -> f64 {
        self.equivalence_ratio
    }

    /// Whether the air valve should wait: installed thrust is short of the running
    /// transition's reference by more than [`THRUST_SHORTFALL`] with the ramjet lit and the
    /// engine the valve turns toward has the slower jet, so that giving it more air would
    /// lower the thrust while the hold catches up. When that engine has the faster jet, more
    /// air for it is what raises the thrust, and the valve goes on. On the reverse
    /// transition it also waits while the thrust is over the reference by as much and the
    /// hold draws the relit turbofan's lever down.
    pub fn valve_wait(&self) -> bool {
        self.valve_wait
    }

    /// The turbofan's lever for the throttle's lever `demanded`
    /// ([`super::engine::engine_settings`]): the hold's lever, never above it.
    pub fn turbofan_throttle(&self, demanded: f64) -> f64 {
        self.turbofan_lever
            .map_or(demanded, |lever| lever.min(demanded))
    }

    /// The thrust the running transition holds, N.
    pub fn reference_thrust(&self) -> Option<f64> {
        self.reference_thrust
    }

    /// Advances the controller by `dt` after a sub-step whose installed thrust was
    /// `installed_thrust` (N) and whose ramjet could burn at most `fuel_limit` (the
    /// equivalence ratio thermal choking or the gas tables cut the command to): the command
    /// is capped there first, so that the integral does not wind up against it.
    /// `ramjet_jet_faster`: the ramjet's fully expanded jet is faster than the turbofan's (it
    /// makes more thrust of each kilogram of air). `setting`: the ramjet's fuel-schedule
    /// position and the turbofan's lever of the throttle
    /// ([`super::engine::engine_settings`]).
    #[allow(clippy::too_many_arguments)]
    pub fn update(
        &mut self,
        dt: f64,
        logic: &ModeLogic,
        events: &ModeEvents,
        setting: EngineSettings,
        installed_thrust: f64,
        fuel_limit: Option<f64>,
        ramjet_jet_faster: bool,
    ) {
        if let Some(limit) = fuel_limit {
            self.equivalence_ratio = self.equivalence_ratio.min(limit).max(self.lean_limit);
        }
        if events.contains(ModeEvent::TransitionStarted)
            || events.contains(ModeEvent::ReverseTransitionStarted)
        {
            self.reference_thrust = Some(installed_thrust);
        }
        if !logic.transition_running() {
            self.reference_thrust = None;
        }
        let (lean, rich) = (self.lean_limit, self.rich_limit);
        self.valve_wait = false;
        self.equivalence_ratio = match (logic.ramjet_lit(), self.reference_thrust) {
            (false, _) => LIGHT_OFF_EQUIVALENCE.clamp(lean, rich),
            (true, Some(reference)) => {
                let error = (reference - installed_thrust) / reference.abs().max(1.0);
                let phi = self.equivalence_ratio + dt * THRUST_HOLD_GAIN * error;
                // More air for the faster jet raises the thrust whatever the ramjet's fuel
                // (a just-lit ramjet with a sliver of the air cannot catch up by fuel).
                let toward_faster_jet = ramjet_jet_faster == logic.toward_ramjet();
                self.valve_wait = error > THRUST_SHORTFALL && !toward_faster_jet;
                phi
            }
            (true, None) => {
                let target = lean + setting.ramjet * (rich - lean);
                let stroke = FUEL_RATE_LIMIT * dt;
                self.equivalence_ratio + (target - self.equivalence_ratio).clamp(-stroke, stroke)
            }
        }
        .clamp(lean, rich);
        self.turbofan_lever = match self.reference_thrust {
            Some(reference) => {
                let throttle = setting.turbofan;
                let lever = self.turbofan_throttle(throttle);
                let error = (reference - installed_thrust) / reference.abs().max(1.0);
                let lean_limited =
                    logic.ramjet_lit() && self.equivalence_ratio <= lean && error < 0.0;
                if lean_limited || lever < throttle {
                    Some((lever + dt * LEVER_HOLD_GAIN * error).clamp(0.0, throttle))
                } else {
                    None
                }
            }
            None => self
                .turbofan_lever
                .map(|lever| lever + LEVER_RETURN_RATE * dt)
                .filter(|&lever| lever < setting.turbofan),
        };
        // On the reverse transition, thrust over the reference while the hold draws the
        // relit turbofan's lever down: the valve waits for its spools, which lag the lever,
        // instead of giving its faster jet more air meanwhile.
        if let (Some(reference), Some(lever), false) = (
            self.reference_thrust,
            self.turbofan_lever,
            logic.toward_ramjet(),
        ) {
            let error = (reference - installed_thrust) / reference.abs().max(1.0);
            self.valve_wait |= error < -THRUST_SHORTFALL && lever > 0.0;
        }
    }
}
