//! Air-valve flow split between the turbofan and ramjet ducts of the parallel TBCC
//! (Wang et al., Journal of Propulsion Technology 32(3), 2011: one inlet feeds both
//! ducts through an air valve; bypass doors dump what the engines do not take).
//!
//! Mass conservation only (the valve and the doors sit at the engine face, station 2,
//! and are taken as lossless: both ducts receive the engine-face total state):
//!
//! ```text
//! offered:  W_tf,o = (1 - x) W_2,   W_rj,o = x W_2          (x: valve position, 0..1)
//! taken:    W_tf = min(W_tf,o, C_tf),  W_rj = min(W_rj,o, C_rj)   (C: what each engine swallows)
//! dumped:   W_dump = W_2 - W_tf - W_rj
//! ```
//!
//! `W_2` is the inlet solution's engine flow. The dump leaves through the bypass doors
//! together with the inlet's own bypass flow, so the bypass drag
//! ([`crate::inlet::drag::bypass_drag`], momentum deficit of the dumped air) is charged
//! on `W_bypass + W_dump`. The valve position is a parameter here; its rate limit
//! belongs to the engine model.

use super::InstallationError;
use crate::error::RangeError;
use crate::gas::FlowStation;
use crate::inlet::drag::bypass_drag;
use crate::inlet::InletSolution;

/// How much air an engine duct swallows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DuctAcceptance {
    /// Everything the valve offers (e.g. a ramjet whose nozzle throat follows the flow).
    TakesAll,
    /// At most this physical flow, kg/s (e.g. the turbofan's flow at its operating point).
    UpTo(f64),
}

impl DuctAcceptance {
    fn taken(self, offered: f64) -> Result<f64, InstallationError> {
        match self {
            DuctAcceptance::TakesAll => Ok(offered),
            DuctAcceptance::UpTo(capacity) => {
                RangeError::check("engine duct flow capacity, kg/s", capacity, 0.0, 1e5)?;
                Ok(offered.min(capacity))
            }
        }
    }
}

/// The inlet's engine flow divided between the two ducts and the bypass doors.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlowSplit {
    /// Air-valve position: 0 all to the turbofan duct, 1 all to the ramjet duct.
    pub air_valve_position: f64,
    /// Flow the valve offers the turbofan duct, kg/s.
    pub turbofan_offered_flow: f64,
    /// Flow the valve offers the ramjet duct, kg/s.
    pub ramjet_offered_flow: f64,
    /// Turbofan duct entry (engine-face total state, the flow the turbofan takes).
    pub turbofan_duct: FlowStation,
    /// Ramjet duct entry (engine-face total state, the flow the ramjet takes).
    pub ramjet_duct: FlowStation,
    /// Engine flow taken by neither engine and dumped by the bypass doors, kg/s.
    pub dumped_flow: f64,
    /// All flow through the bypass doors: the inlet's bypass plus the dump, kg/s.
    pub bypass_door_flow: f64,
}

impl FlowSplit {
    /// Drag of the bypass-door flow at `exit_angle` (rad, e.g.
    /// [`crate::inlet::drag::DEFAULT_BYPASS_EXIT_ANGLE`]), N.
    pub fn bypass_drag(
        &self,
        solution: &InletSolution,
        exit_angle: f64,
    ) -> Result<f64, InstallationError> {
        Ok(bypass_drag(solution, self.bypass_door_flow, exit_angle)?)
    }
}

/// Splits the engine flow of `solution` at valve position `air_valve_position` (0..1)
/// between a turbofan swallowing `turbofan` and a ramjet swallowing `ramjet`.
pub fn split_engine_flow(
    solution: &InletSolution,
    air_valve_position: f64,
    turbofan: DuctAcceptance,
    ramjet: DuctAcceptance,
) -> Result<FlowSplit, InstallationError> {
    RangeError::check("air valve position", air_valve_position, 0.0, 1.0)?;
    let engine_flow = solution.engine_flow;
    let turbofan_offered_flow = (1.0 - air_valve_position) * engine_flow;
    let ramjet_offered_flow = engine_flow - turbofan_offered_flow;
    let turbofan_flow = turbofan.taken(turbofan_offered_flow)?;
    let ramjet_flow = ramjet.taken(ramjet_offered_flow)?;
    let dumped_flow = (turbofan_offered_flow - turbofan_flow) + (ramjet_offered_flow - ramjet_flow);
    Ok(FlowSplit {
        air_valve_position,
        turbofan_offered_flow,
        ramjet_offered_flow,
        turbofan_duct: solution.engine_face.with_mass_flow(turbofan_flow)?,
        ramjet_duct: solution.engine_face.with_mass_flow(ramjet_flow)?,
        dumped_flow,
        bypass_door_flow: solution.bypass_flow + dumped_flow,
    })
}
