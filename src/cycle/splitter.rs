//! Flow splitter behind the fan: `W_core = W/(1 + BPR)`, `W_bypass = W BPR/(1 + BPR)`,
//! both streams at the inlet total state (no loss; pyCycle `Splitter` element, outputs
//! Fl_O1 core and Fl_O2 bypass).
//!
//! Design sizes both exit areas from their Mach numbers (pyCycle `MN1`, `MN2`);
//! off-design takes those areas. In an off-design cycle the bypass ratio is an unknown
//! of the balance (pyCycle balances it on the mixer static-pressure match).

use super::sizing::{DesignCarry, ExitArea, ExitSizing, SizedStation};
use crate::error::RangeError;
use crate::gas::{FlowStation, GasResult};

/// Largest accepted bypass ratio.
pub const MAX_BYPASS_RATIO: f64 = 1e3;

/// Core and bypass exits of a splitter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SplitterSolution {
    /// Core stream (station 21 side).
    pub core: SizedStation,
    /// Bypass stream (station 13).
    pub bypass: SizedStation,
}

/// Exit areas of a sized splitter (and whether to solve their static states).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SplitterAreas {
    /// Core exit.
    pub core: ExitArea,
    /// Bypass exit.
    pub bypass: ExitArea,
}

impl SplitterSolution {
    /// The exit areas (the sizing carried into off-design), statics solved.
    pub fn areas(&self) -> SplitterAreas {
        SplitterAreas {
            core: self.core.area.into(),
            bypass: self.bypass.area.into(),
        }
    }
}

/// A splitter carries both exit areas.
impl DesignCarry for SplitterSolution {
    type Carried = SplitterAreas;
    fn carried(&self, statics: bool) -> SplitterAreas {
        SplitterAreas {
            core: self.core.carried(statics),
            bypass: self.bypass.carried(statics),
        }
    }
}

/// Core and bypass total states for `bypass_ratio`.
fn split(inlet: &FlowStation, bypass_ratio: f64) -> GasResult<(FlowStation, FlowStation)> {
    RangeError::check("bypass ratio", bypass_ratio, 0.0, MAX_BYPASS_RATIO)?;
    let core_flow = inlet.mass_flow() / (1.0 + bypass_ratio);
    Ok((
        inlet.with_mass_flow(core_flow)?,
        inlet.with_mass_flow(inlet.mass_flow() - core_flow)?,
    ))
}

/// Design: splits at `bypass_ratio` and sizes the exits at `core_mach`, `bypass_mach`.
pub fn design(
    inlet: &FlowStation,
    bypass_ratio: f64,
    core_mach: f64,
    bypass_mach: f64,
) -> GasResult<SplitterSolution> {
    run(
        inlet,
        bypass_ratio,
        ExitSizing::DesignMach(core_mach),
        ExitSizing::DesignMach(bypass_mach),
    )
}

/// Off-design in the design exit areas.
pub fn off_design(
    inlet: &FlowStation,
    bypass_ratio: f64,
    areas: &SplitterAreas,
) -> GasResult<SplitterSolution> {
    run(
        inlet,
        bypass_ratio,
        ExitSizing::Area(areas.core),
        ExitSizing::Area(areas.bypass),
    )
}

fn run(
    inlet: &FlowStation,
    bypass_ratio: f64,
    core_sizing: ExitSizing,
    bypass_sizing: ExitSizing,
) -> GasResult<SplitterSolution> {
    let (core, bypass) = split(inlet, bypass_ratio)?;
    Ok(SplitterSolution {
        core: core_sizing.apply(core)?,
        bypass: bypass_sizing.apply(bypass)?,
    })
}
