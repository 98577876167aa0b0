//! A two-spool mixed-flow afterburning turbofan assembled from the cycle elements with
//! the inputs of NASA pyCycle's `mixedflow_turbofan` example (35 000 ft, M 0.8; see
//! /work/shared/reference/pycycle-mixedflow-turbofan.json), but with the compressors
//! held at their design pressure ratios and efficiencies (no maps yet) and the turbine
//! pressure ratios free. Shared by the solver test and the benchmark.
//!
//! Unknowns: inlet mass flow W (kg/s), bypass ratio, HPT and LPT pressure ratios.
//! Residuals: HP and LP shaft power balances, mixer static-pressure match, nozzle flow
//! capacity (the pyCycle off-design balances without the map unknowns).

use nalgebra::DVector;
use tbcc::cycle::afterburner::{Afterburner, Reheat};
use tbcc::cycle::bleed::{BleedOut, CompressorBleed, CoolingInflow};
use tbcc::cycle::combustor::{Combustor, FuelSchedule};
use tbcc::cycle::compressor::Compressor;
use tbcc::cycle::duct::Duct;
use tbcc::cycle::inlet::{FreeStream, RamRecoveryInlet};
use tbcc::cycle::mixer::MixerAreas;
use tbcc::cycle::shaft::Shaft;
use tbcc::cycle::sizing::ExitArea;
use tbcc::cycle::splitter::SplitterAreas;
use tbcc::cycle::{mixer, nozzle, splitter, turbine};
use tbcc::gas::GasError;
use tbcc::gas::{GasModel, GasResult, Nozzle};
use tbcc::solver::{NewtonOptions, NewtonSolver, SolveError};

const RANKINE: f64 = 5.0 / 9.0;
const PSI: f64 = 6_894.757_293_168_361;

/// Number of unknowns and residuals.
pub const UNKNOWNS: usize = 4;
/// Design main-burner exit temperature (3200 R), K.
pub const DESIGN_T4: f64 = 3200.0 * RANKINE;
/// Afterburner exit temperature (3400 R), K.
pub const AFTERBURNER_TEMPERATURE: f64 = 3400.0 * RANKINE;

/// Exit areas of every element, m^2 (the design sizing).
#[derive(Debug, Clone, Copy)]
struct Sizing {
    inlet: f64,
    inlet_duct: f64,
    fan: f64,
    splitter: SplitterAreas,
    core_duct: f64,
    lpc: f64,
    lpc_duct: f64,
    hpc: f64,
    bld3: f64,
    burner: f64,
    hpt: f64,
    hpt_duct: f64,
    lpt: f64,
    lpt_duct: f64,
    bypass_duct: f64,
    mixer: MixerAreas,
    mixer_duct: f64,
    afterburner: f64,
    nozzle: Nozzle,
}

/// Net thrust and fuel flow at one operating point.
#[derive(Debug, Clone, Copy)]
pub struct Performance {
    /// Gross thrust minus ram drag, N.
    pub net_thrust: f64,
    /// Main burner plus afterburner fuel, kg/s.
    pub fuel_flow: f64,
}

/// The engine: elements, flight condition and sizing.
pub struct Turbofan {
    /// Solve the static state at every element exit off-design (otherwise only where
    /// the mixer and nozzle need it).
    statics: bool,
    elements: Elements,
    model: GasModel,
    free_stream: FreeStream,
    inlet: RamRecoveryInlet,
    sizing: Sizing,
}

/// Elements with the pyCycle example's parameters.
struct Elements {
    inlet_duct: Duct,
    core_duct: Duct,
    lpc_duct: Duct,
    hpt_duct: Duct,
    lpt_duct: Duct,
    bypass_duct: Duct,
    mixer_duct: Duct,
    unbled: Compressor<0>,
    hpc: Compressor<1>,
    bld3: BleedOut<1>,
    burner: Combustor,
    afterburner: Afterburner,
    hp_shaft: Shaft,
    lp_shaft: Shaft,
}

fn elements() -> GasResult<Elements> {
    Ok(Elements {
        inlet_duct: Duct::new(0.0107)?,
        core_duct: Duct::new(0.0048)?,
        lpc_duct: Duct::new(0.0101)?,
        hpt_duct: Duct::new(0.0051)?,
        lpt_duct: Duct::new(0.0107)?,
        bypass_duct: Duct::new(0.0107)?,
        mixer_duct: Duct::new(0.0107)?,
        unbled: Compressor::new([])?,
        hpc: Compressor::new([CompressorBleed::new(0.050708, 0.5, 0.5)?])?,
        bld3: BleedOut::new([0.067214])?,
        burner: Combustor::new(1.0, 0.054)?,
        afterburner: Afterburner::new(1.0, 0.054)?,
        // pyCycle's published powers balance without the example's 250 hp offtake
        // (HPT power equals HPC power), so none is taken here.
        hp_shaft: Shaft::new(1.0, 0.0)?,
        lp_shaft: Shaft::new(1.0, 0.0)?,
    })
}

// Design pressure ratios and efficiencies (fan, LPC, HPC; turbine efficiencies).
const FAN: (f64, f64) = (3.3, 0.8948);
const LPC: (f64, f64) = (1.935, 0.9243);
const HPC: (f64, f64) = (4.9, 0.8707);
const HPT_EFFICIENCY: f64 = 0.8888;
const LPT_EFFICIENCY: f64 = 0.8996;
const CFG: f64 = 0.9933;

/// A Newton solver set up for the off-design unknowns: steps limited to 20 % of each
/// unknown, bounds from [`Turbofan::limits`].
pub fn off_design_solver() -> NewtonSolver {
    let mut solver = NewtonSolver::new(
        UNKNOWNS,
        NewtonOptions {
            max_step_fraction: 0.2,
            ..NewtonOptions::default()
        },
    );
    let (lower, upper, typical) = Turbofan::limits();
    solver
        .set_limits::<GasError>(&lower, &upper, &typical)
        .expect("the engine's limits are valid");
    solver
}

/// The design balance's failure as a gas error (the residual function's own error is
/// passed through).
fn design_failure(error: SolveError<GasError>) -> GasError {
    match error {
        SolveError::Residual(error) => error,
        SolveError::NotConverged { report } => GasError::NoConvergence {
            quantity: "turbofan design spool balance",
            residual: report.residual_norm,
        },
        _ => GasError::NoConvergence {
            quantity: "turbofan design spool balance setup",
            residual: f64::INFINITY,
        },
    }
}

impl Turbofan {
    /// Sizes the engine at pyCycle's design point (W = 53.834 lbm/s, BPR 2.4033),
    /// balancing both spools through the turbine pressure ratios. Returns the engine
    /// and the design unknowns.
    pub fn design() -> GasResult<(Turbofan, DVector<f64>)> {
        let model = GasModel::thermally_perfect_jet_a();
        let free_stream = FreeStream::new(
            model.air(),
            24.418_690_356_367_865,
            3.45803 * PSI,
            393.854 * RANKINE,
            0.8,
        )?;
        let inlet = RamRecoveryInlet::new(0.999)?;
        let e = elements()?;
        let bypass_ratio = 2.403_273_923_278_631;
        let mut design = None;
        let mut turbine_ratios = DVector::from_vec(vec![2.0, 4.0]);
        let mut solver = NewtonSolver::new(2, NewtonOptions::default());
        solver
            .set_limits(&[1.01, 1.01], &[20.0, 20.0], &[1.0, 1.0])
            .map_err(design_failure)?;
        let mut chain = |x: &DVector<f64>, f: &mut DVector<f64>| -> GasResult<()> {
            let i = inlet.design(&free_stream, 0.751)?;
            let id = e.inlet_duct.design(&i.exit.total, 0.4463)?;
            let fan = e.unbled.design(&id.total, FAN.0, FAN.1, 0.4578)?;
            let split = splitter::design(&fan.exit.total, bypass_ratio, 0.3104, 0.4518)?;
            let cd = e.core_duct.design(&split.core.total, 0.3121)?;
            let lpc = e.unbled.design(&cd.total, LPC.0, LPC.1, 0.3059)?;
            let ld = e.lpc_duct.design(&lpc.exit.total, 0.3563)?;
            let hpc = e.hpc.design(&ld.total, HPC.0, HPC.1, 0.2442)?;
            let bld3 = e.bld3.design(&hpc.exit.total, 0.3)?;
            let burner = e.burner.design(
                &model,
                &bld3.exit.total,
                FuelSchedule::ExitTemperature(DESIGN_T4),
                0.1025,
            )?;
            let cool3 = CoolingInflow::new(bld3.bleeds[0], 1.0)?;
            let hpt = turbine::design(
                &model,
                &burner.exit.total,
                &[cool3],
                x[0],
                HPT_EFFICIENCY,
                0.365,
            )?;
            let hd = e.hpt_duct.design(&hpt.exit.total, 0.3063)?;
            let cool1 = CoolingInflow::new(hpc.bleeds[0], 1.0)?;
            let lpt = turbine::design(&model, &hd.total, &[cool1], x[1], LPT_EFFICIENCY, 0.4127)?;
            let lptd = e.lpt_duct.design(&lpt.exit.total, 0.4463)?;
            let bd = e.bypass_duct.design(&split.bypass.total, 0.4463)?;
            let mixed = mixer::design(&model, &lptd.total, &bd.total, 0.4463)?;
            let md = e.mixer_duct.design(&mixed.exit.total, 0.4463)?;
            let ab = e.afterburner.design(
                &model,
                &md.total,
                Reheat::Lit(FuelSchedule::ExitTemperature(AFTERBURNER_TEMPERATURE)),
                0.1025,
            )?;
            let (nozzle, _) = nozzle::design(&ab.exit.total, free_stream.static_pressure, CFG)?;
            f[0] = e.hp_shaft.balance(&[hpt.power], &[hpc.power])?.residual;
            f[1] = e
                .lp_shaft
                .balance(&[lpt.power], &[fan.power, lpc.power])?
                .residual;
            design = Some(Sizing {
                inlet: i.exit.area,
                inlet_duct: id.area,
                fan: fan.exit.area,
                splitter: split.areas(),
                core_duct: cd.area,
                lpc: lpc.exit.area,
                lpc_duct: ld.area,
                hpc: hpc.exit.area,
                bld3: bld3.exit.area,
                burner: burner.exit.area,
                hpt: hpt.exit.area,
                hpt_duct: hd.area,
                lpt: lpt.exit.area,
                lpt_duct: lptd.area,
                bypass_duct: bd.area,
                mixer: mixed.areas(),
                mixer_duct: md.area,
                afterburner: ab.exit.area,
                nozzle,
            });
            Ok(())
        };
        solver
            .solve(&mut chain, &mut turbine_ratios)
            .map_err(design_failure)?;
        // Once more at the solution, so that the sizing kept is the converged one.
        let mut balance = DVector::zeros(2);
        chain(&turbine_ratios, &mut balance)?;
        // The last call succeeded, so it recorded the sizing.
        let sizing = design.ok_or(GasError::NoConvergence {
            quantity: "turbofan design sizing",
            residual: f64::INFINITY,
        })?;
        let engine = Turbofan {
            statics: true,
            elements: e,
            model,
            free_stream,
            inlet,
            sizing,
        };
        let unknowns = DVector::from_vec(vec![
            free_stream.station.mass_flow(),
            bypass_ratio,
            turbine_ratios[0],
            turbine_ratios[1],
        ]);
        Ok((engine, unknowns))
    }

    /// The same engine with or without static states at the element exits off-design.
    pub fn with_statics(self, statics: bool) -> Turbofan {
        Turbofan { statics, ..self }
    }

    fn exit(&self, area: f64) -> ExitArea {
        ExitArea {
            area,
            statics: self.statics,
        }
    }

    fn splitter_areas(&self) -> SplitterAreas {
        let areas = self.sizing.splitter;
        SplitterAreas {
            core: self.exit(areas.core.area),
            bypass: self.exit(areas.bypass.area),
        }
    }

    /// Lower and upper bounds and typical magnitudes of the unknowns.
    pub fn limits() -> ([f64; UNKNOWNS], [f64; UNKNOWNS], [f64; UNKNOWNS]) {
        (
            [1.0, 0.1, 1.01, 1.01],
            [100.0, 20.0, 20.0, 20.0],
            [20.0, 1.0, 2.0, 4.0],
        )
    }

    /// Off-design residuals at main-burner exit temperature `t4` (K) for the unknowns
    /// `x` = [W, BPR, HPT PR, LPT PR].
    pub fn residuals(&self, t4: f64, x: &DVector<f64>, f: &mut DVector<f64>) -> GasResult<()> {
        self.evaluate(t4, x, f).map(|_| ())
    }

    /// Residuals into `f` and the engine performance at `t4` (K) and unknowns `x`.
    pub fn evaluate(
        &self,
        t4: f64,
        x: &DVector<f64>,
        f: &mut DVector<f64>,
    ) -> GasResult<Performance> {
        let (e, s, model) = (&self.elements, &self.sizing, &self.model);
        let free_stream = self.free_stream.with_mass_flow(x[0])?;
        let i = self.inlet.off_design(&free_stream, self.exit(s.inlet))?;
        let id = e
            .inlet_duct
            .off_design(&i.exit.total, self.exit(s.inlet_duct))?;
        let fan = e
            .unbled
            .off_design(&id.total, FAN.0, FAN.1, self.exit(s.fan))?;
        let split = splitter::off_design(&fan.exit.total, x[1], &self.splitter_areas())?;
        let cd = e
            .core_duct
            .off_design(&split.core.total, self.exit(s.core_duct))?;
        let lpc = e
            .unbled
            .off_design(&cd.total, LPC.0, LPC.1, self.exit(s.lpc))?;
        let ld = e
            .lpc_duct
            .off_design(&lpc.exit.total, self.exit(s.lpc_duct))?;
        let hpc = e
            .hpc
            .off_design(&ld.total, HPC.0, HPC.1, self.exit(s.hpc))?;
        let bld3 = e.bld3.off_design(&hpc.exit.total, self.exit(s.bld3))?;
        let burner = e.burner.off_design(
            model,
            &bld3.exit.total,
            FuelSchedule::ExitTemperature(t4),
            self.exit(s.burner),
        )?;
        let cool3 = CoolingInflow::new(bld3.bleeds[0], 1.0)?;
        let hpt = turbine::off_design(
            model,
            &burner.exit.total,
            &[cool3],
            x[2],
            HPT_EFFICIENCY,
            self.exit(s.hpt),
        )?;
        let hd = e
            .hpt_duct
            .off_design(&hpt.exit.total, self.exit(s.hpt_duct))?;
        let cool1 = CoolingInflow::new(hpc.bleeds[0], 1.0)?;
        let lpt = turbine::off_design(
            model,
            &hd.total,
            &[cool1],
            x[3],
            LPT_EFFICIENCY,
            self.exit(s.lpt),
        )?;
        let lptd = e
            .lpt_duct
            .off_design(&lpt.exit.total, self.exit(s.lpt_duct))?;
        let bd = e
            .bypass_duct
            .off_design(&split.bypass.total, self.exit(s.bypass_duct))?;
        let mixed = mixer::off_design(model, &lptd.total, &bd.total, &s.mixer)?;
        let md = e
            .mixer_duct
            .off_design(&mixed.exit.total, self.exit(s.mixer_duct))?;
        let ab = e.afterburner.off_design(
            model,
            &md.total,
            Reheat::Lit(FuelSchedule::ExitTemperature(AFTERBURNER_TEMPERATURE)),
            self.exit(s.afterburner),
        )?;
        let exhaust = nozzle::off_design(&s.nozzle, &ab.exit.total, free_stream.static_pressure)?;
        f[0] = e.hp_shaft.balance(&[hpt.power], &[hpc.power])?.residual;
        f[1] = e
            .lp_shaft
            .balance(&[lpt.power], &[fan.power, lpc.power])?
            .residual;
        f[2] = mixed.static_pressure_residual;
        f[3] = exhaust.flow_residual;
        Ok(Performance {
            net_thrust: exhaust.flow.gross_thrust - i.ram_drag,
            fuel_flow: burner.fuel_flow + ab.fuel_flow,
        })
    }
}
