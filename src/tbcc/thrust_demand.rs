//! One meaning of `control.throttle` in every mode (issue 14 item 4), selected by
//! [`ThrottleMeaning::ThrustDemand`] (experimental; the default is
//! [`ThrottleMeaning::PerEngine`], each engine's own setting): a demand for a fraction of the
//! installed thrust available at the flight condition, the same for both engines,
//!
//! ```text
//! F_dem = F_min + throttle (F_max - F_min)
//! ```
//!
//! F_max the most installed thrust an engine that can run there gives (the turbofan at full
//! lever with the reheat of control.afterburner, the ramjet at its rich limit), F_min the
//! least (the turbofan at idle, the ramjet at its lean limit). The ramjet joins the envelope
//! above ramjet.ignitionMach over [`RAMJET_ENTRY_BAND`] and the turbofan leaves it above its
//! highest Mach number over [`TURBOFAN_EXIT_BAND`] (smoothsteps). Each engine's setting is read feed-forward from its
//! tabulated steady thrust: the turbofan's lever and the ramjet's fuel-schedule position `s`
//! (equivalence ratio `phi_lean + s (phi_rich - phi_lean)`) that give F_dem, clamped to
//! [0, 1] where the engine cannot give it. While the ramjet joins the envelope its own
//! maximum may lie above F_max: above the throttle [`KNEE`] (0.9) it is asked for
//! `F_dem(0.9) + (throttle - 0.9)/0.1 (F_max,ramjet - F_dem(0.9))` instead (the turbofan's
//! maximum is never above F_max below its highest Mach number). Throttle 1 is therefore each engine's maximum
//! (lever 1, the rich limit) and throttle 0 its minimum in every mode, as before, and at one
//! flight condition both engines are asked for the same thrust: a throttle held through a
//! transition asks the ramjet for what the turbofan gave, where both can give it (where one
//! cannot, it runs at the end of its range: the dry turbofan below the ramjet's maximum, the
//! ramjet above the dry turbofan's idle; docs/tbcc.md).
//!
//! The tables: the steady installed thrust of the settled engine in the forced mode
//! ([`super::EngineState::trim`] at fixed settings) at the settings 0, 1/8, ..., 1, as
//! F/delta (delta = p0/101325) on nodes of flight Mach number (0 to 5 by 0.1) and ambient
//! temperature (180 to 330 K by 10 K): by corrected-flow similarity the installed thrust
//! over delta depends on the Mach number and the ambient temperature alone (Walsh and
//! Fletcher, Gas Turbine Performance, 2nd ed., ch. 4, dimensionless groups; the inlet, the
//! ramjet and the drags scale with p0 at a given Mach number and T0, the turbofan's power
//! offtake is the one term that does not). A node is trimmed at its Mach number on the
//! 50 kPa constant dynamic-pressure path ([`NODE_DYNAMIC_PRESSURE`]) with the temperature
//! offset that gives its temperature; a turbofan node that does not trim from the design
//! point is reached by continuation in Mach number from 1 below. Nodes are trimmed lazily,
//! on first use, and shared by every instance of the plant. Between nodes the thrust is
//! interpolated bilinearly in (Mach, T0) and linearly in the setting (a convex combination
//! of monotone curves stays monotone, so that thrust is monotone in throttle); a node where
//! the engine cannot be trimmed takes the curve of the nearest node in Mach number that can
//! (continuous: no step where an engine's range ends).

use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

use super::engine::{EngineInputs, EngineSettings, EngineState};
use super::mode::{ModeCommand, ModeSchedule};
use super::plant::Plant;
use crate::atmosphere::at_geometric_altitude;
use crate::flight::FlightState;
use crate::installation::constant_dynamic_pressure_altitude;
use crate::turbofan::engine::MAX_FLIGHT_MACH as TURBOFAN_MAX_MACH;

/// Settings (lever or fuel-schedule position) at which each engine's thrust is tabulated:
/// 0, 1/8, ..., 1.
pub const SETTINGS: usize = 9;
/// Mach number step of the nodes.
pub const MACH_STEP: f64 = 0.1;
/// Highest node Mach number.
pub const MACH_MAX: f64 = 5.0;
/// Lowest node ambient temperature, K (the gas model's 180 K).
pub const TEMPERATURE_MIN: f64 = 180.0;
/// Ambient temperature step of the nodes, K.
pub const TEMPERATURE_STEP: f64 = 10.0;
/// Highest node ambient temperature, K (sea level at deltaISA 35 K is 323 K).
pub const TEMPERATURE_MAX: f64 = 330.0;
/// Dynamic pressure of the path the nodes are trimmed on, Pa (the default climb's).
pub const NODE_DYNAMIC_PRESSURE: f64 = 50_000.0;
/// Mach number band over which the ramjet joins the envelope above ramjet.ignitionMach
/// (smoothstep; assumed: wide enough that the ramjet's maximum, which rises steeply above
/// its ignition, does not step the demand of a dry part-throttle turbofan on a 0.1 Mach/s
/// climb, tests/tbcc_no_steps.rs: over 1.0 Mach it gave 1.3-1.8 % at Mach 2.0-2.2).
pub const RAMJET_ENTRY_BAND: f64 = 2.0;
/// Throttle above which an engine whose maximum lies above F_max (the ramjet while it joins
/// the envelope) goes on to that maximum (module notes).
pub const KNEE: f64 = 0.9;
/// Mach number band over which the turbofan leaves the envelope above its highest Mach
/// number, 3.6 (smoothstep, assumed).
pub const TURBOFAN_EXIT_BAND: f64 = 1.0;
/// Mach number below a turbofan node that does not trim from the design point from which
/// it is reached by continuation.
const CONTINUATION_MACH: f64 = 1.0;
/// Reference pressure of delta, Pa.
const REFERENCE_PRESSURE: f64 = 101_325.0;
/// The lowest ramjet.ignitionMach an instance may have (the FMU's range): the ramjet's
/// nodes are trimmed with it, so that they serve every instance.
const LOWEST_IGNITION_MACH: f64 = 1.2;

/// What `control.throttle` means (the FMU's `control.throttleMeaning`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum ThrottleMeaning {
    /// Each engine's own setting: the turbofan's lever (idle 0 to maximum dry 1) and the
    /// ramjet's fuel-schedule position (lean 0 to rich limit 1); no table is built.
    #[default]
    PerEngine,
    /// The demand of this module (experimental: docs/tbcc.md, Throttle).
    ThrustDemand,
}

/// Which engine a curve is of.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
enum Engine {
    /// The turbofan, dry.
    TurbofanDry,
    /// The turbofan at full reheat (control.afterburner 1).
    TurbofanReheat,
    Ramjet,
}

/// Steady installed thrust over delta, N, at the settings 0, 1/8, ..., 1 (non-decreasing).
type Curve = [f64; SETTINGS];

/// A node: an engine's curve at Mach node i and temperature node j, trimmed once (`None`:
/// it cannot be trimmed there).
type Node = Arc<OnceLock<Option<Curve>>>;

/// The lazily trimmed thrust tables of one plant (module notes).
#[derive(Default)]
pub struct ThrustDemand {
    nodes: Mutex<HashMap<(Engine, usize, usize), Node>>,
}

impl std::fmt::Debug for ThrustDemand {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let count = self.nodes.lock().map_or(0, |nodes| nodes.len());
        write!(f, "ThrustDemand({count} nodes)")
    }
}

/// The demand at a flight condition: the installed thrust asked of both engines (of one
/// whose maximum lies above F_max, only up to the knee) and the envelope (F_min, F_max), N,
/// and the settings that give it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Demand {
    pub thrust: f64,
    pub range: (f64, f64),
    pub settings: EngineSettings,
}

fn mach_nodes() -> usize {
    (MACH_MAX / MACH_STEP).round() as usize
}

fn temperature_nodes() -> usize {
    ((TEMPERATURE_MAX - TEMPERATURE_MIN) / TEMPERATURE_STEP).round() as usize
}

/// The lower node and the weight of the upper one of `value` on a grid of `count` steps.
fn bracket(value: f64, start: f64, step: f64, count: usize) -> (usize, f64) {
    let position = ((value - start) / step).clamp(0.0, count as f64);
    let lower = (position.floor() as usize).min(count.saturating_sub(1));
    (lower, position - lower as f64)
}

/// `x` smoothed from 0 to 1 (C1).
fn smoothstep(x: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

/// The setting in [0, 1] at which `curve` gives `thrust`: linear between the settings,
/// the lowest setting that reaches it on a flat part, 0 or 1 beyond the curve's ends.
fn setting_for(curve: &Curve, thrust: f64) -> f64 {
    if thrust <= curve[0] {
        return 0.0;
    }
    let last = SETTINGS - 1;
    for k in 1..=last {
        if thrust <= curve[k] {
            let span = curve[k] - curve[k - 1];
            let fraction = if span > 0.0 {
                (thrust - curve[k - 1]) / span
            } else {
                0.0
            };
            return (k as f64 - 1.0 + fraction) / last as f64;
        }
    }
    1.0
}

/// The weighted sum of curves.
fn blend(parts: &[(f64, Curve)]) -> Curve {
    let mut curve = [0.0; SETTINGS];
    for (weight, part) in parts {
        for (value, point) in curve.iter_mut().zip(part) {
            *value += weight * point;
        }
    }
    curve
}

impl ThrustDemand {
    /// The demand of `throttle` with `afterburner` in `flight` and the settings that give it
    /// (module notes); `None` where neither engine has a table.
    pub fn demand(
        &self,
        plant: &Plant,
        flight: &FlightState,
        throttle: f64,
        afterburner: f64,
        ignition_mach: f64,
    ) -> Option<Demand> {
        let delta = flight.ambient.pressure / REFERENCE_PRESSURE;
        let turbofan_weight =
            1.0 - smoothstep((flight.mach - TURBOFAN_MAX_MACH) / TURBOFAN_EXIT_BAND);
        let ramjet_weight = smoothstep((flight.mach - ignition_mach) / RAMJET_ENTRY_BAND);
        let turbofan = (turbofan_weight > 0.0)
            .then(|| self.turbofan_curve(plant, flight, afterburner))
            .flatten();
        let ramjet = (ramjet_weight > 0.0)
            .then(|| self.curve(plant, Engine::Ramjet, flight))
            .flatten();
        let last = SETTINGS - 1;
        // An engine partly in the envelope counts as the other moved toward it by its
        // weight (continuous in both weights).
        let (low, high) = match (&turbofan, &ramjet) {
            (Some(t), Some(r)) => {
                let ends = |k: usize| {
                    let turbofan = r[k] + turbofan_weight * (t[k] - r[k]);
                    let ramjet = t[k] + ramjet_weight * (r[k] - t[k]);
                    (turbofan.min(ramjet), turbofan.max(ramjet))
                };
                (ends(0).0, ends(last).1)
            }
            (Some(c), None) | (None, Some(c)) => (c[0], c[last]),
            (None, None) => return None,
        };
        let throttle = throttle.clamp(0.0, 1.0);
        let thrust = low + throttle.min(KNEE) * (high - low);
        // Above the knee each engine goes on to its own maximum where that lies above F_max
        // (the ramjet while it joins the envelope), so that throttle 1 is its maximum.
        let asked = |curve: &Curve| {
            let top = curve[last].max(high);
            thrust + (throttle - KNEE).max(0.0) / (1.0 - KNEE) * (top - thrust)
        };
        let setting = |curve: &Option<Curve>| {
            curve
                .as_ref()
                .map_or(throttle, |curve| setting_for(curve, asked(curve)))
        };
        Some(Demand {
            thrust: low * delta + throttle * (high - low) * delta,
            range: (low * delta, high * delta),
            settings: EngineSettings {
                turbofan: setting(&turbofan),
                ramjet: setting(&ramjet),
            },
        })
    }

    /// The engines' settings for `throttle` (module notes): throttle itself where neither
    /// engine could be tabulated.
    pub fn settings(
        &self,
        plant: &Plant,
        flight: &FlightState,
        throttle: f64,
        afterburner: f64,
        ignition_mach: f64,
    ) -> EngineSettings {
        if throttle >= 1.0 || throttle <= 0.0 {
            return EngineSettings::uniform(throttle);
        }
        self.demand(plant, flight, throttle, afterburner, ignition_mach)
            .map_or(EngineSettings::uniform(throttle), |demand| demand.settings)
    }

    /// The turbofan's curve at `afterburner` (linear between dry and full reheat).
    fn turbofan_curve(
        &self,
        plant: &Plant,
        flight: &FlightState,
        afterburner: f64,
    ) -> Option<Curve> {
        let dry = || self.curve(plant, Engine::TurbofanDry, flight);
        let reheat = || self.curve(plant, Engine::TurbofanReheat, flight);
        if afterburner <= 0.0 {
            dry()
        } else if afterburner >= 1.0 {
            reheat()
        } else {
            Some(blend(&[
                (1.0 - afterburner, dry()?),
                (afterburner, reheat()?),
            ]))
        }
    }

    /// `engine`'s curve at `flight`: bilinear in Mach number and ambient temperature.
    fn curve(&self, plant: &Plant, engine: Engine, flight: &FlightState) -> Option<Curve> {
        let (i, a) = bracket(flight.mach, 0.0, MACH_STEP, mach_nodes());
        let (j, b) = bracket(
            flight.ambient.temperature,
            TEMPERATURE_MIN,
            TEMPERATURE_STEP,
            temperature_nodes(),
        );
        let mut parts = Vec::with_capacity(4);
        for (di, wi) in [(0, 1.0 - a), (1, a)] {
            for (dj, wj) in [(0, 1.0 - b), (1, b)] {
                let weight = wi * wj;
                if weight > 0.0 {
                    parts.push((weight, self.nearest(plant, engine, i + di, j + dj)?));
                }
            }
        }
        Some(blend(&parts))
    }

    /// The curve of node (`i`, `j`), or of the nearest node in Mach number whose engine
    /// could be trimmed.
    fn nearest(&self, plant: &Plant, engine: Engine, i: usize, j: usize) -> Option<Curve> {
        let count = mach_nodes();
        (0..=count)
            .flat_map(|distance| [i.checked_sub(distance), Some(i + distance)])
            .flatten()
            .filter(|&node| node <= count)
            .find_map(|node| self.node(plant, engine, node, j))
    }

    /// Node (`i`, `j`) of `engine`, trimmed on first use.
    fn node(&self, plant: &Plant, engine: Engine, i: usize, j: usize) -> Option<Curve> {
        let cell = {
            let mut nodes = self.nodes.lock().unwrap_or_else(|e| e.into_inner());
            Arc::clone(nodes.entry((engine, i, j)).or_default())
        };
        *cell.get_or_init(|| {
            trim_curve(
                plant,
                engine,
                i as f64 * MACH_STEP,
                TEMPERATURE_MIN + j as f64 * TEMPERATURE_STEP,
            )
        })
    }

    /// Number of nodes trimmed so far (each engine's curve at a Mach number and temperature).
    pub fn node_count(&self) -> usize {
        self.nodes.lock().map_or(0, |nodes| nodes.len())
    }
}

/// The flight at node `mach` and ambient `temperature`: on the node path, with the
/// temperature offset that gives the temperature.
fn node_flight(mach: f64, temperature: f64) -> Option<FlightState> {
    let altitude = constant_dynamic_pressure_altitude(mach, NODE_DYNAMIC_PRESSURE).ok()?;
    let delta_isa = temperature - at_geometric_altitude(altitude, 0.0).ok()?.temperature;
    FlightState::new(mach, altitude, delta_isa).ok()
}

/// `engine_state` settled in `command` at `setting` in `flight`; its installed thrust over
/// delta, `None` where it cannot be trimmed or warns.
fn trim_setting(
    plant: &Plant,
    engine_state: &mut EngineState,
    flight: &FlightState,
    command: ModeCommand,
    afterburner: f64,
    setting: f64,
) -> Option<f64> {
    let schedule = ModeSchedule {
        ramjet_ignition_mach: LOWEST_IGNITION_MACH,
        ..ModeSchedule::default()
    };
    let inputs = EngineInputs {
        mach: flight.mach,
        altitude: flight.altitude,
        delta_isa: flight.delta_isa,
        throttle: setting,
        afterburner,
        command,
    };
    let notes = engine_state
        .trim_at(
            plant,
            &inputs,
            flight,
            EngineSettings::uniform(setting),
            &schedule,
        )
        .ok()?;
    let thrust =
        engine_state.outputs().installed_thrust / (flight.ambient.pressure / REFERENCE_PRESSURE);
    (notes.warning.is_none() && thrust.is_finite()).then_some(thrust)
}

/// The steady installed thrust over delta of `engine` in its forced mode at the settings
/// 0, 1/8, ..., 1, at `mach` and ambient `temperature` on the node path, from full setting
/// down (each trim starts from the one before); `None` where a setting cannot be trimmed
/// (the turbofan above its Mach range, the ramjet below its ignition). Made non-decreasing
/// (round-off of the trims; thermal choking flattens the ramjet's top).
fn trim_curve(plant: &Plant, engine: Engine, mach: f64, temperature: f64) -> Option<Curve> {
    let (command, afterburner) = match engine {
        Engine::TurbofanDry => (ModeCommand::TurbofanOnly, 0.0),
        Engine::TurbofanReheat => (ModeCommand::TurbofanOnly, 1.0),
        Engine::Ramjet => (ModeCommand::RamjetOnly, 0.0),
    };
    if command == ModeCommand::TurbofanOnly && mach > TURBOFAN_MAX_MACH {
        return None;
    }
    let flight = node_flight(mach, temperature)?;
    let mut engine_state = EngineState::new(plant);
    let trim = |state: &mut EngineState, flight: &FlightState, setting: f64| {
        trim_setting(plant, state, flight, command, afterburner, setting)
    };
    let mut top = trim(&mut engine_state, &flight, 1.0);
    if top.is_none() && command == ModeCommand::TurbofanOnly {
        // Continuation in Mach number at full lever, 0.1 a trim, from 1 below.
        engine_state = EngineState::new(plant);
        let steps = (CONTINUATION_MACH / MACH_STEP).round() as u32;
        for k in (0..=steps).rev() {
            let on_the_way = node_flight((mach - f64::from(k) * MACH_STEP).max(0.0), temperature)?;
            top = trim(&mut engine_state, &on_the_way, 1.0);
        }
    }
    let mut curve = [0.0; SETTINGS];
    curve[SETTINGS - 1] = top?;
    for k in (0..SETTINGS - 1).rev() {
        curve[k] = trim(&mut engine_state, &flight, k as f64 / (SETTINGS - 1) as f64)?;
    }
    for k in 1..SETTINGS {
        curve[k] = curve[k].max(curve[k - 1]);
    }
    Some(curve)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_setting_inverts_the_curve_and_clamps_beyond_it() {
        let curve: Curve = [0.0, 1.0, 2.0, 2.0, 4.0, 5.0, 6.0, 7.0, 8.0];
        assert_eq!(setting_for(&curve, -1.0), 0.0);
        assert_eq!(setting_for(&curve, 9.0), 1.0);
        assert_eq!(setting_for(&curve, 8.0), 1.0);
        assert!((setting_for(&curve, 0.5) - 0.5 / 8.0).abs() < 1e-12);
        assert!((setting_for(&curve, 2.0) - 2.0 / 8.0).abs() < 1e-12);
        assert!((setting_for(&curve, 3.0) - 3.5 / 8.0).abs() < 1e-12);
    }

    #[test]
    fn brackets_clamp_to_the_grid() {
        assert_eq!(bracket(-1.0, 0.0, 0.1, 50), (0, 0.0));
        assert_eq!(bracket(6.0, 0.0, 0.1, 50), (49, 1.0));
        let (i, a) = bracket(2.55, 0.0, 0.1, 50);
        assert_eq!(i, 25);
        assert!((a - 0.5).abs() < 1e-9);
    }
}
