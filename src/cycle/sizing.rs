//! A station with its flow area: the total state plus the static state in that area.
//!
//! Design mode fixes the area from the element's design Mach number
//! (`A = W / (rho V)` at that Mach number, as pyCycle's elements do with their `MN`
//! input); off-design mode keeps the area and finds the subsonic static state that
//! passes the mass flow (`rho V = W / A`), both by the isentropic relations of
//! [`crate::gas::station`]. As with pyCycle's `statics=False` option, an off-design
//! exit may skip the static solve where nothing downstream needs it: about 0.8 us per
//! element, half of a cycle evaluation; the area is then not checked against choking.

use crate::gas::{FlowBranch, FlowStation, GasResult, StaticState};

/// Total state of a stream, the flow area it passes and its static state there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SizedStation {
    /// Total state.
    pub total: FlowStation,
    /// Flow area, m^2.
    pub area: f64,
    /// Static state in that area; `None` when the element ran without statics.
    pub static_state: Option<StaticState>,
}

impl SizedStation {
    /// Design: the area that passes the stream at Mach number `mach`.
    pub fn at_mach(total: FlowStation, mach: f64) -> GasResult<SizedStation> {
        let static_state = total.static_from_mach(mach)?;
        Ok(SizedStation {
            total,
            area: static_state.flow_area(total.mass_flow())?,
            static_state: Some(static_state),
        })
    }

    /// Off-design: the subsonic static state of the stream in the fixed `area` (m^2).
    /// An area below the choked area gives [`crate::gas::GasError::AreaBelowChoked`].
    pub fn in_area(total: FlowStation, area: f64) -> GasResult<SizedStation> {
        Ok(SizedStation {
            total,
            area,
            static_state: Some(subsonic_static(&total, area)?),
        })
    }

    /// The static state: the one stored, or the subsonic one in the area solved now.
    pub fn statics(&self) -> GasResult<StaticState> {
        match self.static_state {
            Some(state) => Ok(state),
            None => subsonic_static(&self.total, self.area),
        }
    }
}

fn subsonic_static(total: &FlowStation, area: f64) -> GasResult<StaticState> {
    total.static_from_area(area, FlowBranch::Subsonic)
}

/// The fixed exit area of an element off-design, m^2, and whether its static state is
/// solved (`statics`, the default from an `f64`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExitArea {
    /// Flow area from the design, m^2.
    pub area: f64,
    /// Solve the static state (and so check the area against choking).
    pub statics: bool,
}

impl ExitArea {
    /// The area without the static solve.
    pub fn without_statics(area: f64) -> ExitArea {
        ExitArea {
            area,
            statics: false,
        }
    }
}

impl From<f64> for ExitArea {
    fn from(area: f64) -> ExitArea {
        ExitArea {
            area,
            statics: true,
        }
    }
}

/// How an element's exit is sized: from a design Mach number, or a fixed area.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum ExitSizing {
    /// Design mode: Mach number at the exit.
    DesignMach(f64),
    /// Off-design mode: exit area from the design.
    Area(ExitArea),
}

impl ExitSizing {
    /// Off-design sizing from anything that converts into an [`ExitArea`].
    pub(crate) fn area(exit: impl Into<ExitArea>) -> ExitSizing {
        ExitSizing::Area(exit.into())
    }

    /// The sized exit station of the total state `total`.
    pub(crate) fn apply(self, total: FlowStation) -> GasResult<SizedStation> {
        match self {
            ExitSizing::DesignMach(mach) => SizedStation::at_mach(total, mach),
            ExitSizing::Area(ExitArea {
                area,
                statics: true,
            }) => SizedStation::in_area(total, area),
            ExitSizing::Area(ExitArea {
                area,
                statics: false,
            }) => Ok(SizedStation {
                total,
                area,
                static_state: None,
            }),
        }
    }
}

/// What an element's design solution carries into its off-design runs (pyCycle: the
/// design-mode outputs that off-design takes as inputs, the flow areas), with the static
/// states at the exits solved or not.
pub trait DesignCarry {
    /// The carried sizing.
    type Carried;
    /// The sizing an off-design run takes from this design solution.
    fn carried(&self, statics: bool) -> Self::Carried;
}

/// An element with one sized exit carries that exit's area.
impl DesignCarry for SizedStation {
    type Carried = ExitArea;
    fn carried(&self, statics: bool) -> ExitArea {
        ExitArea {
            area: self.area,
            statics,
        }
    }
}
