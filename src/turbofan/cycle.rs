//! The element chain of the two-spool mixed-flow afterburning turbofan, in pyCycle's
//! `mixedflow_turbofan` order (Hendricks & Gray, Aerospace 6(8) 87, 2019):
//!
//! ```text
//! 0 free stream -> inlet (1) -> inlet duct (2) -> fan (21) -> splitter
//!   core:   core duct -> LPC -> LPC duct (25) -> HPC (3, interstage bleed to the LPT)
//!           -> bleed-out (31, HPT cooling) -> burner (4) -> HPT (44) -> HPT duct (45)
//!           -> LPT (5) -> LPT duct (55)
//!   bypass: splitter (13) -> bypass duct (16)
//! mixer (6) -> mixer duct -> afterburner (7) -> CD nozzle (8 throat, 9 exit)
//! ```
//!
//! One function runs the chain in both modes: *design* sizes every exit area from its
//! element Mach number (the sizing is kept for off-design), *off-design* takes those
//! areas. Compressor and turbine pressure ratios and efficiencies come from a
//! [`StageSchedule`]: fixed design values (design) or the scaled maps (off-design).
//! The nozzle is pyCycle's CD nozzle with the exit area free: its throat and exit are
//! sized for full expansion to ambient at every point (`crate::cycle::nozzle::design`),
//! and the cycle balances the required throat area against the scheduled one.
//! Element equations: `docs/cycle.md`.

use crate::cycle::afterburner::{Afterburner, Reheat};
use crate::cycle::bleed::{BleedOut, BleedOutSolution, CompressorBleed, CoolingInflow};
use crate::cycle::combustor::{Combustor, CombustorSolution, FuelSchedule};
use crate::cycle::compressor::{Compressor, CompressorSolution};
use crate::cycle::duct::Duct;
use crate::cycle::inlet::{FreeStream, RamRecoveryInlet, RamRecoveryInletSolution};
use crate::cycle::mixer::{self, MixerDesign, MixerSolution};
use crate::cycle::nozzle::{self, ExhaustSolution};
use crate::cycle::shaft::{Shaft, ShaftBalance};
use crate::cycle::sizing::DesignCarry;
use crate::cycle::splitter::{self, SplitterSolution};
use crate::cycle::turbine::{self, TurbineSolution};
use crate::cycle::SizedStation;
use crate::gas::{FlowStation, GasModel, GasResult, Nozzle, StaticState};
use serde::Serialize;

use super::definition::{DuctDefinition, EngineDefinition, SpoolDefinition};
use super::error::TurbofanResult;
use super::unknowns::SpoolPair;

/// The design sizing carried into off-design: the design point's element solutions, from
/// which each element takes what it declares it carries ([`DesignCarry`]).
#[derive(Debug, Clone, Copy)]
pub struct Sizing {
    design: CycleState,
}

impl Sizing {
    /// The sizing of a design-mode run.
    pub(crate) fn from_design(state: &CycleState) -> Sizing {
        Sizing { design: *state }
    }

    /// The design point's element solutions.
    pub fn design_state(&self) -> &CycleState {
        &self.design
    }

    /// Design nozzle throat area A8, m^2.
    pub fn nozzle_throat_area(&self) -> f64 {
        self.design.nozzle.throat_area()
    }

    /// Nozzle inlet total temperature at design, K (the throat schedule's reference).
    pub fn nozzle_design_temperature(&self) -> f64 {
        self.design.afterburner.exit.total.total_temperature()
    }
}

/// Design (size the areas) or off-design (use them).
#[derive(Debug, Clone, Copy)]
pub(crate) enum SizingMode<'a> {
    Design,
    OffDesign {
        sizing: &'a Sizing,
        /// Solve static states at every element exit (otherwise only at the mixer and
        /// nozzle, which need them).
        statics: bool,
    },
}

/// The compressors, in flow order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CompressorStage {
    Fan,
    Lpc,
    Hpc,
}

/// The turbines, in flow order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TurbineStage {
    Hpt,
    Lpt,
}

/// Pressure ratio, efficiency and map flow of one compressor or turbine.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct StagePoint {
    pub pressure_ratio: f64,
    pub efficiency: f64,
    /// Map corrected flow (compressor) or flow parameter (turbine) at this point; at
    /// design the actual value.
    pub map_flow: Option<f64>,
}

/// Where the compressors' and turbines' pressure ratios and efficiencies come from.
pub(crate) trait StageSchedule {
    fn compressor(&self, stage: CompressorStage, inlet: &FlowStation)
        -> TurbofanResult<StagePoint>;
    fn turbine(&self, stage: TurbineStage, inlet: &FlowStation) -> TurbofanResult<StagePoint>;
}

/// The operating inputs of one chain evaluation.
#[derive(Debug, Clone, Copy)]
pub(crate) struct CycleInput {
    /// Free stream with the engine's airflow.
    pub free_stream: FreeStream,
    /// Inlet total-pressure recovery at this flight Mach number.
    pub ram_recovery: f64,
    pub bypass_ratio: f64,
    /// Main-burner exit temperature, K.
    pub tt4: f64,
    pub reheat: Reheat,
}

/// Every element's solution at one evaluation.
#[derive(Debug, Clone, Copy)]
pub struct CycleState {
    pub free_stream: FreeStream,
    pub inlet: RamRecoveryInletSolution,
    pub inlet_duct: SizedStation,
    pub fan: CompressorSolution<0>,
    pub splitter: SplitterSolution,
    pub core_duct: SizedStation,
    pub lpc: CompressorSolution<0>,
    pub lpc_duct: SizedStation,
    pub hpc: CompressorSolution<1>,
    pub bleed: BleedOutSolution<1>,
    pub burner: CombustorSolution,
    pub hpt: TurbineSolution,
    pub hpt_duct: SizedStation,
    pub lpt: TurbineSolution,
    pub lpt_duct: SizedStation,
    pub bypass_duct: SizedStation,
    pub mixer: MixerSolution,
    pub mixer_duct: SizedStation,
    pub afterburner: CombustorSolution,
    /// The nozzle sized for full expansion at this point.
    pub nozzle: Nozzle,
    pub exhaust: ExhaustSolution,
    /// Stage points in the order fan, LPC, HPC, HPT, LPT.
    pub(crate) stages: [StagePoint; 5],
}

impl CycleState {
    /// Gross thrust minus ram drag, N.
    pub fn net_thrust(&self) -> f64 {
        self.exhaust.flow.gross_thrust - self.inlet.ram_drag
    }

    /// Main-burner plus afterburner fuel flow, kg/s.
    pub fn fuel_flow(&self) -> f64 {
        self.burner.fuel_flow + self.afterburner.fuel_flow
    }
}

/// An element with its design exit Mach number(s).
#[derive(Debug, Clone)]
struct Element<E, M = f64> {
    element: E,
    design_mach: M,
}

fn element<E, M>(element: E, design_mach: M) -> Element<E, M> {
    Element {
        element,
        design_mach,
    }
}

impl<E, M: Copy> Element<E, M> {
    /// Runs `design` with the design Mach number, or `off_design` with what the element's
    /// solution at the design point (`at_design` of the design state) carries.
    fn run<S: DesignCarry, T>(
        &self,
        mode: SizingMode,
        at_design: impl FnOnce(&CycleState) -> &S,
        design: impl FnOnce(&E, M) -> GasResult<T>,
        off_design: impl FnOnce(&E, S::Carried) -> GasResult<T>,
    ) -> GasResult<T> {
        match mode {
            SizingMode::Design => design(&self.element, self.design_mach),
            SizingMode::OffDesign { sizing, statics } => {
                off_design(&self.element, at_design(&sizing.design).carried(statics))
            }
        }
    }
}

impl Element<Duct> {
    fn flow(
        &self,
        mode: SizingMode,
        at_design: impl FnOnce(&CycleState) -> &SizedStation,
        inlet: &FlowStation,
    ) -> GasResult<SizedStation> {
        self.run(
            mode,
            at_design,
            |duct, mach| duct.design(inlet, mach),
            |duct, area| duct.off_design(inlet, area),
        )
    }
}

impl<const N: usize> Element<Compressor<N>> {
    fn compress(
        &self,
        mode: SizingMode,
        at_design: impl FnOnce(&CycleState) -> &CompressorSolution<N>,
        inlet: &FlowStation,
        point: StagePoint,
    ) -> GasResult<CompressorSolution<N>> {
        let (pr, eff) = (point.pressure_ratio, point.efficiency);
        self.run(
            mode,
            |design| &at_design(design).exit,
            |compressor, mach| compressor.design(inlet, pr, eff, mach),
            |compressor, area| compressor.off_design(inlet, pr, eff, area),
        )
    }
}

impl Element<()> {
    fn expand(
        &self,
        mode: SizingMode,
        at_design: impl FnOnce(&CycleState) -> &TurbineSolution,
        model: &GasModel,
        inlet: &FlowStation,
        cooling: CoolingInflow,
        point: StagePoint,
    ) -> GasResult<TurbineSolution> {
        let (pr, eff) = (point.pressure_ratio, point.efficiency);
        let cooling = [cooling];
        self.run(
            mode,
            |design| &at_design(design).exit,
            |_, mach| turbine::design(model, inlet, &cooling, pr, eff, mach),
            |_, area| turbine::off_design(model, inlet, &cooling, pr, eff, area),
        )
    }
}

/// The elements built from a definition, each with its design Mach number, in flow
/// order (the chain itself is [`Elements::run`]).
#[derive(Debug, Clone)]
pub(crate) struct Elements {
    /// The inlet's recovery is an operating input: the element is built per run.
    inlet: Element<()>,
    inlet_duct: Element<Duct>,
    fan: Element<Compressor<0>>,
    splitter: Element<(), (f64, f64)>,
    core_duct: Element<Duct>,
    lpc: Element<Compressor<0>>,
    lpc_duct: Element<Duct>,
    hpc: Element<Compressor<1>>,
    bleed: Element<BleedOut<1>>,
    burner: Element<Combustor>,
    hpt: Element<()>,
    hpt_cooling_entry: f64,
    hpt_duct: Element<Duct>,
    lpt: Element<()>,
    lpt_cooling_entry: f64,
    lpt_duct: Element<Duct>,
    bypass_duct: Element<Duct>,
    mixer: Element<(), MixerDesign>,
    mixer_duct: Element<Duct>,
    afterburner: Element<Afterburner>,
    gross_thrust_coefficient: f64,
    shafts: SpoolPair<Shaft>,
}

impl Elements {
    pub(crate) fn new(d: &EngineDefinition) -> TurbofanResult<Elements> {
        let ducts = &d.ducts;
        let duct = |definition: &DuctDefinition| -> GasResult<Element<Duct>> {
            Ok(element(
                Duct::new(definition.pressure_loss)?,
                definition.exit_mach,
            ))
        };
        let b = &d.bleeds;
        let spools = d.spools.pair();
        let shaft = |spool: SpoolDefinition| {
            let offtake = if d.spools.offtake_in_power_balance {
                spool.power_offtake_w
            } else {
                0.0
            };
            Shaft::new(spool.mechanical_efficiency, offtake)
        };
        Ok(Elements {
            inlet: element((), d.inlet.exit_mach),
            inlet_duct: duct(&ducts.inlet_duct)?,
            fan: element(Compressor::new([])?, d.fan.exit_mach),
            splitter: element((), (d.splitter.core_exit_mach, d.splitter.bypass_exit_mach)),
            core_duct: duct(&ducts.core_duct)?,
            lpc: element(Compressor::new([])?, d.lpc.exit_mach),
            lpc_duct: duct(&ducts.lpc_duct)?,
            hpc: element(
                Compressor::new([CompressorBleed::new(
                    b.lpt_cooling_flow_fraction,
                    b.lpt_cooling_pressure_fraction,
                    b.lpt_cooling_work_fraction,
                )?])?,
                d.hpc.exit_mach,
            ),
            bleed: element(
                BleedOut::new([b.hpt_cooling_flow_fraction])?,
                b.bleed_exit_mach,
            ),
            burner: element(
                Combustor::new(d.burner.combustion_efficiency, d.burner.pressure_loss)?
                    .with_fuel_sensible_enthalpy(d.fuel.sensible_enthalpy_j_kg)?,
                d.burner.exit_mach,
            ),
            hpt: element((), d.hpt.exit_mach),
            hpt_cooling_entry: b.hpt_cooling_entry_pressure_fraction,
            hpt_duct: duct(&ducts.hpt_duct)?,
            lpt: element((), d.lpt.exit_mach),
            lpt_cooling_entry: b.lpt_cooling_entry_pressure_fraction,
            lpt_duct: duct(&ducts.lpt_duct)?,
            bypass_duct: duct(&ducts.bypass_duct)?,
            mixer: element((), d.mixer_design()?),
            mixer_duct: duct(&ducts.mixer_duct)?,
            afterburner: element(
                Afterburner::new(
                    d.afterburner.combustion_efficiency,
                    d.afterburner.pressure_loss,
                )?
                .with_fuel_sensible_enthalpy(d.fuel.sensible_enthalpy_j_kg)?,
                d.afterburner.exit_mach,
            ),
            gross_thrust_coefficient: d.nozzle.gross_thrust_coefficient,
            shafts: SpoolPair {
                low: shaft(spools.low)?,
                high: shaft(spools.high)?,
            },
        })
    }

    /// Runs the whole chain.
    pub(crate) fn run(
        &self,
        model: &GasModel,
        mode: SizingMode,
        input: &CycleInput,
        schedule: &impl StageSchedule,
    ) -> TurbofanResult<CycleState> {
        let free_stream = input.free_stream;
        let inlet_element = RamRecoveryInlet::new(input.ram_recovery)?;
        let inlet = self.inlet.run(
            mode,
            |d| &d.inlet.exit,
            |_, mach| inlet_element.design(&free_stream, mach),
            |_, area| inlet_element.off_design(&free_stream, area),
        )?;
        let inlet_duct = self
            .inlet_duct
            .flow(mode, |d| &d.inlet_duct, &inlet.exit.total)?;
        let fan_point = schedule.compressor(CompressorStage::Fan, &inlet_duct.total)?;
        let fan = self
            .fan
            .compress(mode, |d| &d.fan, &inlet_duct.total, fan_point)?;
        let bypass_ratio = input.bypass_ratio;
        let splitter = self.splitter.run(
            mode,
            |d| &d.splitter,
            |_, (core, bypass)| splitter::design(&fan.exit.total, bypass_ratio, core, bypass),
            |_, areas| splitter::off_design(&fan.exit.total, bypass_ratio, &areas),
        )?;
        let core_duct = self
            .core_duct
            .flow(mode, |d| &d.core_duct, &splitter.core.total)?;
        let lpc_point = schedule.compressor(CompressorStage::Lpc, &core_duct.total)?;
        let lpc = self
            .lpc
            .compress(mode, |d| &d.lpc, &core_duct.total, lpc_point)?;
        let lpc_duct = self.lpc_duct.flow(mode, |d| &d.lpc_duct, &lpc.exit.total)?;
        let hpc_point = schedule.compressor(CompressorStage::Hpc, &lpc_duct.total)?;
        let hpc = self
            .hpc
            .compress(mode, |d| &d.hpc, &lpc_duct.total, hpc_point)?;
        let hpc_exit = hpc.exit.total;
        let bleed = self.bleed.run(
            mode,
            |d| &d.bleed.exit,
            |bleed, mach| bleed.design(&hpc_exit, mach),
            |bleed, area| bleed.off_design(&hpc_exit, area),
        )?;
        let fuel = FuelSchedule::ExitTemperature(input.tt4);
        let burner_inlet = bleed.exit.total;
        let burner = self.burner.run(
            mode,
            |d| &d.burner.exit,
            |burner, mach| burner.design(model, &burner_inlet, fuel, mach),
            |burner, area| burner.off_design(model, &burner_inlet, fuel, area),
        )?;
        let hpt_point = schedule.turbine(TurbineStage::Hpt, &burner.exit.total)?;
        let hpt_cooling = CoolingInflow::new(bleed.bleeds[0], self.hpt_cooling_entry)?;
        let hpt = self.hpt.expand(
            mode,
            |d| &d.hpt,
            model,
            &burner.exit.total,
            hpt_cooling,
            hpt_point,
        )?;
        let hpt_duct = self.hpt_duct.flow(mode, |d| &d.hpt_duct, &hpt.exit.total)?;
        let lpt_point = schedule.turbine(TurbineStage::Lpt, &hpt_duct.total)?;
        let lpt_cooling = CoolingInflow::new(hpc.bleeds[0], self.lpt_cooling_entry)?;
        let lpt = self.lpt.expand(
            mode,
            |d| &d.lpt,
            model,
            &hpt_duct.total,
            lpt_cooling,
            lpt_point,
        )?;
        let lpt_duct = self.lpt_duct.flow(mode, |d| &d.lpt_duct, &lpt.exit.total)?;
        let bypass_duct =
            self.bypass_duct
                .flow(mode, |d| &d.bypass_duct, &splitter.bypass.total)?;
        let (core, bypass) = (&lpt_duct.total, &bypass_duct.total);
        let mixer = self.mixer.run(
            mode,
            |d| &d.mixer,
            |_, sizing| mixer::design_with(model, core, bypass, sizing),
            |_, areas| mixer::off_design(model, core, bypass, &areas),
        )?;
        let mixer_duct = self
            .mixer_duct
            .flow(mode, |d| &d.mixer_duct, &mixer.exit.total)?;
        let reheat = input.reheat;
        let afterburner = self.afterburner.run(
            mode,
            |d| &d.afterburner.exit,
            |afterburner, mach| afterburner.design(model, &mixer_duct.total, reheat, mach),
            |afterburner, area| afterburner.off_design(model, &mixer_duct.total, reheat, area),
        )?;
        let (nozzle, exhaust) = nozzle::design_with_chemistry(
            model.chemistry(),
            &afterburner.exit.total,
            free_stream.static_pressure,
            self.gross_thrust_coefficient,
        )?;
        Ok(CycleState {
            free_stream,
            inlet,
            inlet_duct,
            fan,
            splitter,
            core_duct,
            lpc,
            lpc_duct,
            hpc,
            bleed,
            burner,
            hpt,
            hpt_duct,
            lpt,
            lpt_duct,
            bypass_duct,
            mixer,
            mixer_duct,
            afterburner,
            nozzle,
            exhaust,
            stages: [fan_point, lpc_point, hpc_point, hpt_point, lpt_point],
        })
    }

    /// The power balance of each spool.
    pub(crate) fn spool_balances(
        &self,
        state: &CycleState,
    ) -> TurbofanResult<SpoolPair<ShaftBalance>> {
        Ok(SpoolPair {
            low: self
                .shafts
                .low
                .balance(&[state.lpt.power], &[state.fan.power, state.lpc.power])?,
            high: self
                .shafts
                .high
                .balance(&[state.hpt.power], &[state.hpc.power])?,
        })
    }
}

/// One engine station of a solved point, for reports (SI).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StationReport {
    /// SAE AS755 station number.
    pub station: &'static str,
    pub description: &'static str,
    pub mass_flow_kg_s: f64,
    pub total_pressure_pa: f64,
    pub total_temperature_k: f64,
    pub fuel_air_ratio: f64,
    pub area_m2: Option<f64>,
    pub static_pressure_pa: Option<f64>,
    pub static_temperature_k: Option<f64>,
    pub mach: Option<f64>,
    pub velocity_m_s: Option<f64>,
}

fn report(
    station: &'static str,
    description: &'static str,
    total: &FlowStation,
    area: Option<f64>,
    statics: Option<StaticState>,
) -> StationReport {
    StationReport {
        station,
        description,
        mass_flow_kg_s: total.mass_flow(),
        total_pressure_pa: total.total_pressure(),
        total_temperature_k: total.total_temperature(),
        fuel_air_ratio: total.fuel_air_ratio(),
        area_m2: area,
        static_pressure_pa: statics.map(|s| s.pressure),
        static_temperature_k: statics.map(|s| s.temperature),
        mach: statics.map(|s| s.mach),
        velocity_m_s: statics.map(|s| s.velocity),
    }
}

fn sized(station: &'static str, description: &'static str, s: &SizedStation) -> StationReport {
    report(station, description, &s.total, Some(s.area), s.static_state)
}

impl CycleState {
    /// Every station from free stream (0) to nozzle exit (9).
    pub fn stations(&self) -> Vec<StationReport> {
        let nozzle_inlet = &self.afterburner.exit.total;
        let flow = &self.exhaust.flow;
        let free = &self.free_stream.station;
        vec![
            report(
                "0",
                "free stream",
                free,
                None,
                free.static_from_pressure(self.free_stream.static_pressure)
                    .ok(),
            ),
            sized("1", "inlet exit", &self.inlet.exit),
            sized("2", "fan face (inlet duct exit)", &self.inlet_duct),
            sized("21", "fan exit", &self.fan.exit),
            sized("22", "splitter core exit", &self.splitter.core),
            sized("13", "splitter bypass exit", &self.splitter.bypass),
            sized("23", "LPC face (core duct exit)", &self.core_duct),
            sized("24", "LPC exit", &self.lpc.exit),
            sized("25", "HPC face (LPC duct exit)", &self.lpc_duct),
            sized("3", "HPC exit", &self.hpc.exit),
            sized(
                "31",
                "burner inlet (after HPT cooling bleed)",
                &self.bleed.exit,
            ),
            sized("4", "burner exit", &self.burner.exit),
            sized("44", "HPT exit", &self.hpt.exit),
            sized("45", "LPT face (HPT duct exit)", &self.hpt_duct),
            sized("5", "LPT exit", &self.lpt.exit),
            sized("55", "mixer core inlet (LPT duct exit)", &self.mixer.core),
            sized(
                "16",
                "mixer bypass inlet (bypass duct exit)",
                &self.mixer.bypass,
            ),
            sized("6", "mixer exit", &self.mixer.exit),
            sized(
                "61",
                "afterburner inlet (mixer duct exit)",
                &self.mixer_duct,
            ),
            sized("7", "afterburner exit", &self.afterburner.exit),
            report(
                "8",
                "nozzle throat",
                nozzle_inlet,
                Some(self.nozzle.throat_area()),
                Some(flow.throat),
            ),
            report(
                "9",
                "nozzle exit",
                &nozzle_inlet
                    .with_total_pressure(flow.exit_total_pressure)
                    .unwrap_or(*nozzle_inlet),
                Some(self.nozzle.exit_area()),
                Some(flow.exit),
            ),
        ]
    }
}
