//! Convergent-divergent (and convergent) nozzle, quasi-one-dimensional, for both gas
//! models.
//!
//! Given the inlet total state, throat area A8, exit area A9 and back pressure pb
//! (Anderson, *Modern Compressible Flow*, 3rd ed., 2003, section 5.4; Zucrow & Hoffman,
//! *Gas Dynamics*, 1976, ch. 5):
//!
//! * p_sub, p_sup: exit pressures of the isentropic subsonic and supersonic solutions
//!   for A9 with a choked throat; p_ne: the pressure behind a normal shock at the exit.
//! * pb >= p_sub: unchoked, subsonic throughout, exit pressure pb.
//! * p_ne < pb < p_sub: a normal shock stands in the divergent part at the area As where
//!   the subsonic flow behind it (with the reduced total pressure) reaches pb at the
//!   exit; As is found by regula falsi (Illinois).
//! * p_sup < pb <= p_ne: over-expanded (shocks outside); pb = p_sup (within 1e-6):
//!   design; pb < p_sup: under-expanded.
//!
//! Mass flow is the nozzle's capacity at the inlet total state (the choked flow, or
//! the subsonic flow for pb), not the inlet station's mass flow: a cycle solver
//! drives the difference to zero. Gross thrust
//! `F = Cfg [W V9 + (p9 - pb) A9]`, thrust coefficient `C_F = [W V9 + (p9 - pb) A9]/(pt A8)`.
//!
//! Chemistry ([`Nozzle::with_chemistry`]): frozen products by default (the station's
//! gas); with [`Chemistry::Equilibrium`] the expansion follows the isentrope with
//! shifting equilibrium ([`Isentrope`], [`ShiftingIsentrope`]): throat at the
//! equilibrium sonic point, exit at the area ratio, for the unchoked, over-, under- and
//! design-expanded regimes. The pressure that puts a normal shock at the exit is that of
//! the frozen shock at the equilibrium exit Mach number, and a shock standing in the
//! divergent part is solved with frozen products (the shock's own chemistry is not
//! modelled; sized nozzles run choked and near design, where the shock does not occur).

use super::equilibrium::ShiftingIsentrope;
use super::error::{GasError, GasResult};
use super::model::Chemistry;
use super::shock::normal_shock;
use super::solve::illinois;
use super::station::{FlowBranch, FlowStation, StaticState};
use crate::error::RangeError;

/// Relative difference of exit and back pressure below which the nozzle is at design.
pub const DESIGN_PRESSURE_TOLERANCE: f64 = 1e-6;

/// Relative margin below the supersonic exit pressure p_sup under which the exit shock's
/// pressure p_ne (> p_sup) is not computed: far above the round-off (about 1e-13) between
/// p_sup from the area and the shock's upstream state from the exit Mach number.
const SHOCK_CHECK_MARGIN: f64 = 1e-9;

/// Flow regime of a convergent-divergent nozzle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NozzleRegime {
    /// Throat not choked; subsonic throughout.
    Unchoked,
    /// Choked, with a normal shock in the divergent part; subsonic exit at pb.
    ShockInDivergent,
    /// Choked, supersonic exit below the back pressure (oblique shocks outside).
    OverExpanded,
    /// Choked, exit pressure equal to the back pressure.
    Design,
    /// Choked, exit pressure above the back pressure (expansion outside).
    UnderExpanded,
}

/// Nozzle geometry and gross thrust coefficient.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nozzle {
    throat_area: f64,
    exit_area: f64,
    gross_thrust_coefficient: f64,
    chemistry: Chemistry,
}

/// The isentrope of a stream's total state, frozen or with shifting equilibrium: the
/// relations nozzle sizing and solution need.
#[derive(Debug, Clone, Copy)]
pub enum Isentrope {
    /// The station's frozen gas.
    Frozen(FlowStation),
    /// Shifting equilibrium at the station's fuel-air ratio.
    Shifting(ShiftingIsentrope),
}

impl Isentrope {
    /// The isentrope of `station` with `chemistry`.
    pub fn new(station: &FlowStation, chemistry: Chemistry) -> GasResult<Isentrope> {
        Ok(match chemistry {
            Chemistry::Frozen => Isentrope::Frozen(*station),
            Chemistry::Equilibrium => Isentrope::Shifting(ShiftingIsentrope::new(station)?),
        })
    }

    /// Static state at M = 1.
    pub fn sonic_state(&self) -> GasResult<StaticState> {
        match self {
            Isentrope::Frozen(station) => station.sonic_state(),
            Isentrope::Shifting(isentrope) => isentrope.sonic_state(),
        }
    }

    /// Static state at static pressure `pressure` (Pa).
    pub fn static_from_pressure(&self, pressure: f64) -> GasResult<StaticState> {
        match self {
            Isentrope::Frozen(station) => station.static_from_pressure(pressure),
            Isentrope::Shifting(isentrope) => isentrope.static_from_pressure(pressure),
        }
    }

    /// Static state where `mass_flow` (kg/s) passes through `area` (m^2) on `branch`.
    pub fn static_from_area(
        &self,
        mass_flow: f64,
        area: f64,
        branch: FlowBranch,
    ) -> GasResult<StaticState> {
        match self {
            Isentrope::Frozen(station) => station
                .with_mass_flow(mass_flow)?
                .static_from_area(area, branch),
            Isentrope::Shifting(isentrope) => isentrope.static_from_area(mass_flow, area, branch),
        }
    }
}

/// Solution of a nozzle at one operating point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NozzleSolution {
    /// Flow regime.
    pub regime: NozzleRegime,
    /// Whether the throat is sonic.
    pub choked: bool,
    /// Mass flow the nozzle passes at the inlet total state, kg/s.
    pub mass_flow: f64,
    /// Static state at the throat.
    pub throat: StaticState,
    /// Static state at the exit plane.
    pub exit: StaticState,
    /// Total pressure at the exit (below the inlet's behind a shock), Pa.
    pub exit_total_pressure: f64,
    /// Area ratio As/A8 of the normal shock in the divergent part, if one stands there.
    pub shock_area_ratio: Option<f64>,
    /// Ideal gross thrust W V9 + (p9 - pb) A9, N.
    pub ideal_gross_thrust: f64,
    /// Gross thrust Cfg times the ideal gross thrust, N.
    pub gross_thrust: f64,
    /// Thrust coefficient (ideal gross thrust)/(pt A8).
    pub thrust_coefficient: f64,
}

impl Nozzle {
    /// The nozzle that passes `inlet`'s flow with a sonic throat and expands it fully to
    /// `back_pressure` (Pa) with `chemistry` (convergent, A8 = A9, when the pressure ratio is
    /// below critical), gross thrust coefficient Cfg, with its solution at that point: the
    /// sizing's own throat and exit states, which [`Nozzle::solve`] of the sized nozzle
    /// finds again to its iterations' tolerance.
    pub fn fully_expanded(
        inlet: &FlowStation,
        back_pressure: f64,
        gross_thrust_coefficient: f64,
        chemistry: Chemistry,
    ) -> GasResult<(Nozzle, NozzleSolution)> {
        let isentrope = Isentrope::new(inlet, chemistry)?;
        let sonic = isentrope.sonic_state()?;
        let exit = isentrope.static_from_pressure(back_pressure)?;
        let (throat, regime) = if back_pressure < sonic.pressure {
            (sonic, NozzleRegime::Design)
        } else {
            (exit, NozzleRegime::Unchoked)
        };
        let mass_flow = inlet.mass_flow();
        let nozzle = Nozzle::new(
            throat.flow_area(mass_flow)?,
            exit.flow_area(mass_flow)?,
            gross_thrust_coefficient,
        )?
        .with_chemistry(chemistry);
        let pt = inlet.total_pressure();
        let solution = nozzle.finish(regime, inlet, throat, exit, pt, None, back_pressure);
        Ok((nozzle, solution))
    }

    /// Nozzle of throat area A8 and exit area A9 >= A8 (m^2), gross thrust coefficient
    /// Cfg in (0, 1.2].
    pub fn new(
        throat_area: f64,
        exit_area: f64,
        gross_thrust_coefficient: f64,
    ) -> GasResult<Nozzle> {
        RangeError::check_positive("nozzle throat area, m^2", throat_area)?;
        RangeError::check("nozzle exit area, m^2", exit_area, throat_area, f64::MAX)?;
        RangeError::check(
            "gross thrust coefficient",
            gross_thrust_coefficient,
            f64::MIN_POSITIVE,
            1.2,
        )?;
        Ok(Nozzle {
            throat_area,
            exit_area,
            gross_thrust_coefficient,
            chemistry: Chemistry::Frozen,
        })
    }

    /// This nozzle expanding with `chemistry` (frozen by default; module notes).
    pub fn with_chemistry(self, chemistry: Chemistry) -> Nozzle {
        Nozzle { chemistry, ..self }
    }

    /// Chemistry of the expansion.
    pub fn chemistry(&self) -> Chemistry {
        self.chemistry
    }

    /// Throat area A8, m^2.
    pub fn throat_area(&self) -> f64 {
        self.throat_area
    }
    /// Exit area A9, m^2.
    pub fn exit_area(&self) -> f64 {
        self.exit_area
    }
    /// Gross thrust coefficient Cfg.
    pub fn gross_thrust_coefficient(&self) -> f64 {
        self.gross_thrust_coefficient
    }

    /// Solves the nozzle fed by the total state `inlet` into back pressure
    /// `back_pressure` (Pa, from 0 to the inlet total pressure).
    pub fn solve(&self, inlet: &FlowStation, back_pressure: f64) -> GasResult<NozzleSolution> {
        let pt = inlet.total_pressure();
        RangeError::check("nozzle back pressure, Pa", back_pressure, 0.0, pt)?;
        self.solve_along(
            &Isentrope::new(inlet, self.chemistry)?,
            inlet,
            back_pressure,
        )
    }

    /// [`Nozzle::solve`] on `isentrope`, the isentrope of `inlet` that the caller has
    /// already built for sizing (its sonic state is solved once); its chemistry decides.
    pub fn solve_along(
        &self,
        isentrope: &Isentrope,
        inlet: &FlowStation,
        back_pressure: f64,
    ) -> GasResult<NozzleSolution> {
        let pt = inlet.total_pressure();
        RangeError::check("nozzle back pressure, Pa", back_pressure, 0.0, pt)?;
        match isentrope {
            Isentrope::Shifting(isentrope) => self.solve_shifting(isentrope, inlet, back_pressure),
            Isentrope::Frozen(_) => self.solve_frozen(inlet, back_pressure),
        }
    }

    fn solve_frozen(&self, inlet: &FlowStation, back_pressure: f64) -> GasResult<NozzleSolution> {
        let pt = inlet.total_pressure();
        let (a8, a9) = (self.throat_area, self.exit_area);
        let sonic = inlet.sonic_state()?;
        let choked_flow = inlet.with_mass_flow(sonic.mass_flux * a8)?;
        let subsonic_exit = choked_flow.static_from_area(a9, FlowBranch::Subsonic)?;
        if back_pressure >= subsonic_exit.pressure {
            let exit = inlet.static_from_pressure(back_pressure)?;
            let flow = inlet.with_mass_flow(exit.mass_flux * a9)?;
            let throat = flow.static_from_area(a8, FlowBranch::Subsonic)?;
            return Ok(self.finish(
                NozzleRegime::Unchoked,
                &flow,
                throat,
                exit,
                pt,
                None,
                back_pressure,
            ));
        }
        let supersonic_exit = choked_flow.static_from_area(a9, FlowBranch::Supersonic)?;
        // p_ne lies above p_sup, so below p_sup (by more than the round-off of the two
        // routes to the exit state) no shock can stand inside and p_ne is not needed.
        if back_pressure > supersonic_exit.pressure * (1.0 - SHOCK_CHECK_MARGIN) {
            let exit_shock = normal_shock(&choked_flow, supersonic_exit.mach)?;
            let shock_exit_pressure = exit_shock.downstream_static.pressure;
            if back_pressure > shock_exit_pressure {
                return self.shock_in_divergent(
                    &choked_flow,
                    sonic,
                    subsonic_exit.pressure,
                    shock_exit_pressure,
                    back_pressure,
                );
            }
        }
        Ok(self.finish(
            expanded_regime(supersonic_exit.pressure, back_pressure),
            &choked_flow,
            sonic,
            supersonic_exit,
            pt,
            None,
            back_pressure,
        ))
    }

    /// [`Nozzle::solve`] with shifting equilibrium along `isentrope` (module notes).
    fn solve_shifting(
        &self,
        isentrope: &ShiftingIsentrope,
        inlet: &FlowStation,
        back_pressure: f64,
    ) -> GasResult<NozzleSolution> {
        let pt = inlet.total_pressure();
        let (a8, a9) = (self.throat_area, self.exit_area);
        let sonic = isentrope.sonic_state()?;
        let choked_flow = sonic.mass_flux * a8;
        // The subsonic exit pressure is at least the sonic one: below that the nozzle is
        // choked without solving for it.
        let unchoked = back_pressure >= sonic.pressure
            && back_pressure
                >= isentrope
                    .static_from_area(choked_flow, a9, FlowBranch::Subsonic)?
                    .pressure;
        if unchoked {
            let exit = isentrope.static_from_pressure(back_pressure)?;
            let flow = exit.mass_flux * a9;
            let throat = isentrope.static_from_area(flow, a8, FlowBranch::Subsonic)?;
            return Ok(self.finish(
                NozzleRegime::Unchoked,
                &inlet.with_mass_flow(flow)?,
                throat,
                exit,
                pt,
                None,
                back_pressure,
            ));
        }
        let supersonic_exit =
            isentrope.static_from_area(choked_flow, a9, FlowBranch::Supersonic)?;
        let frozen_choked = inlet.with_mass_flow(choked_flow)?;
        let exit_shock = normal_shock(&frozen_choked, supersonic_exit.mach)?;
        if back_pressure > exit_shock.downstream_static.pressure {
            return self.solve_frozen(inlet, back_pressure);
        }
        Ok(self.finish(
            expanded_regime(supersonic_exit.pressure, back_pressure),
            &frozen_choked,
            sonic,
            supersonic_exit,
            pt,
            None,
            back_pressure,
        ))
    }

    /// Exit pressure with a normal shock at area `shock_area` and the exit state.
    fn exit_behind_shock(
        &self,
        choked_flow: &FlowStation,
        shock_area: f64,
    ) -> GasResult<(StaticState, f64)> {
        let before = choked_flow.static_from_area(shock_area, FlowBranch::Supersonic)?;
        let shock = normal_shock(choked_flow, before.mach)?;
        let exit = shock
            .downstream
            .static_from_area(self.exit_area, FlowBranch::Subsonic)?;
        Ok((exit, shock.downstream.total_pressure()))
    }

    fn shock_in_divergent(
        &self,
        choked_flow: &FlowStation,
        throat: StaticState,
        subsonic_exit_pressure: f64,
        shock_exit_pressure: f64,
        back_pressure: f64,
    ) -> GasResult<NozzleSolution> {
        let (a8, a9) = (self.throat_area, self.exit_area);
        let shock_area = illinois(
            "normal shock position in the nozzle",
            |area| Ok(self.exit_behind_shock(choked_flow, area)?.0.pressure - back_pressure),
            a8,
            subsonic_exit_pressure - back_pressure,
            a9,
            shock_exit_pressure - back_pressure,
            1e-12 * a9,
        )?;
        let (exit, exit_total_pressure) = self.exit_behind_shock(choked_flow, shock_area)?;
        if !(shock_area > a8 && shock_area <= a9) {
            return Err(GasError::NoConvergence {
                quantity: "normal shock position in the nozzle",
                residual: exit.pressure - back_pressure,
            });
        }
        Ok(self.finish(
            NozzleRegime::ShockInDivergent,
            choked_flow,
            throat,
            exit,
            exit_total_pressure,
            Some(shock_area / a8),
            back_pressure,
        ))
    }

    #[allow(clippy::too_many_arguments)]
    fn finish(
        &self,
        regime: NozzleRegime,
        flow: &FlowStation,
        throat: StaticState,
        exit: StaticState,
        exit_total_pressure: f64,
        shock_area_ratio: Option<f64>,
        back_pressure: f64,
    ) -> NozzleSolution {
        let ideal_gross_thrust =
            flow.mass_flow() * exit.velocity + (exit.pressure - back_pressure) * self.exit_area;
        NozzleSolution {
            regime,
            choked: regime != NozzleRegime::Unchoked,
            mass_flow: flow.mass_flow(),
            throat,
            exit,
            exit_total_pressure,
            shock_area_ratio,
            ideal_gross_thrust,
            gross_thrust: self.gross_thrust_coefficient * ideal_gross_thrust,
            thrust_coefficient: ideal_gross_thrust / (flow.total_pressure() * self.throat_area),
        }
    }
}

/// Regime of a choked nozzle with a supersonic exit at `exit_pressure` into
/// `back_pressure`.
fn expanded_regime(exit_pressure: f64, back_pressure: f64) -> NozzleRegime {
    let mismatch = (exit_pressure - back_pressure) / exit_pressure;
    if mismatch.abs() <= DESIGN_PRESSURE_TOLERANCE {
        NozzleRegime::Design
    } else if mismatch < 0.0 {
        NozzleRegime::OverExpanded
    } else {
        NozzleRegime::UnderExpanded
    }
}
