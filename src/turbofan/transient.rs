//! Spool dynamics: the two shaft speeds become states,
//!
//! ```text
//! I dw/dt = P_net / w,   P_net = eta_m P_turbine - P_compressors - HPX,   w = 2 pi N / 60
//! ```
//!
//! (the rotor's angular-momentum balance; Walsh & Fletcher, *Gas Turbine Performance*,
//! 2nd ed., 2004, ch. 8, transient performance; Saravanamuttoo et al., *Gas Turbine
//! Theory*, 6th ed., 2009, ch. 9), with each rotor's polar moment of inertia I from the
//! engine definition. At each evaluation the flow balance is solved at the given
//! speeds (7 unknowns: W, BPR, three R-lines, two turbine pressure ratios; residuals:
//! nozzle throat, mixer, map flows; volume dynamics neglected, the usual
//! quasi-steady-flow assumption). Integration by Heun's method (explicit trapezoidal,
//! second order). The offtake enters as in the steady balance (only if the definition
//! puts it in the power balance), so a transient ends on the steady solution.

use nalgebra::DVector;
use serde::Serialize;

use super::cycle::CycleState;
use super::engine::{OffDesignSolver, OperatingPoint, Turbofan};
use super::error::{TurbofanError, TurbofanResult};
use super::unknowns::{FlowUnknowns, Layout, OffDesignUnknowns, SolverVector, SpoolPair};
use crate::error::RangeError;
use crate::solver::{NewtonOptions, NewtonSolver};

const RPM_TO_RAD_S: f64 = std::f64::consts::PI / 30.0;

/// One time of a transient.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TransientSample {
    pub time_s: f64,
    pub n1_rpm: f64,
    pub n2_rpm: f64,
    /// Spool accelerations at this time, rpm/s.
    pub n1_rate_rpm_s: f64,
    pub n2_rate_rpm_s: f64,
    pub net_thrust_n: f64,
    pub fuel_flow_kg_s: f64,
}

/// A running transient of one engine: the spool speeds and the solver state of the flow
/// balance, owned (the engine is passed to each call), so that it can be cloned and saved.
#[derive(Debug, Clone, Serialize, serde::Deserialize)]
pub struct Transient {
    newton: NewtonSolver,
    /// The flow unknowns, as the solver's vector.
    flow: DVector<f64>,
    /// The flow unknowns solved by the Euler step before the last (the predictor's second
    /// point; the last solution itself after a start).
    earlier_flow: DVector<f64>,
    /// The off-design unknowns of the last flow solution.
    unknowns: OffDesignUnknowns<f64>,
    /// Rotor polar moments of inertia, kg m^2.
    inertias: SpoolPair<f64>,
    time_s: f64,
    /// Spool speeds N1, N2, rpm.
    speeds: SpoolPair<f64>,
}

impl Turbofan {
    /// A transient starting from the steady point last converged by `steady`.
    pub fn transient(&self, steady: &OffDesignSolver) -> TurbofanResult<Transient> {
        let start = steady.converged_unknowns();
        let spools = &self.definition().spools;
        let inertias = SpoolPair {
            low: RangeError::check(
                "LP rotor inertia, kg m^2",
                spools.low_pressure.rotor_inertia_kg_m2,
                f64::MIN_POSITIVE,
                f64::MAX,
            )?,
            high: RangeError::check(
                "HP rotor inertia, kg m^2",
                spools.high_pressure.rotor_inertia_kg_m2,
                f64::MIN_POSITIVE,
                f64::MAX,
            )?,
        };
        let newton = self
            .limits()
            .map(|bound| bound.flow())
            .solver(NewtonOptions {
                max_step_fraction: 0.2,
                ..NewtonOptions::default()
            })
            .map_err(|e| TurbofanError::from_solve("transient flow balance setup", e))?;
        let flow = start.flow().to_vector();
        Ok(Transient {
            newton,
            earlier_flow: flow.clone(),
            flow,
            unknowns: *start,
            inertias,
            time_s: 0.0,
            speeds: start.speeds,
        })
    }
}

impl Transient {
    /// Time since the start, s.
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// The off-design unknowns of the last flow solution (speeds included).
    pub fn unknowns(&self) -> &OffDesignUnknowns<f64> {
        &self.unknowns
    }

    /// Spool speeds N1, N2, rpm.
    pub fn speeds_rpm(&self) -> SpoolPair<f64> {
        self.speeds
    }

    /// Solves the flow at `speeds` (rpm) and returns the spool accelerations (rpm/s),
    /// net thrust and fuel flow.
    fn derivatives(
        &mut self,
        engine: &Turbofan,
        point: &OperatingPoint,
        speeds: SpoolPair<f64>,
    ) -> TurbofanResult<(SpoolPair<f64>, f64, f64)> {
        let state = self.flow_state(engine, point, speeds)?;
        Ok((
            self.accelerations(engine, &state, speeds)?,
            state.net_thrust(),
            state.fuel_flow(),
        ))
    }

    /// Spool accelerations (rpm/s) of a balanced `state` at `speeds` (rpm).
    fn accelerations(
        &self,
        engine: &Turbofan,
        state: &CycleState,
        speeds: SpoolPair<f64>,
    ) -> TurbofanResult<SpoolPair<f64>> {
        let powers = engine.spool_net_powers(state)?;
        let rate = |power: f64, inertia: f64, speed: f64| {
            let omega = speed * RPM_TO_RAD_S;
            power / (inertia * omega) / RPM_TO_RAD_S
        };
        Ok(SpoolPair {
            low: rate(powers.low, self.inertias.low, speeds.low),
            high: rate(powers.high, self.inertias.high, speeds.high),
        })
    }

    /// One explicit Euler step of `dt_s` (0 to 1 s): the flow balanced at the current
    /// speeds, returned as the state of this step, then the speeds advanced with the
    /// accelerations there. One flow solve per step (Heun's [`Transient::step`] takes two
    /// and a third for the end state): the choice of the FMU, whose sub-steps are short
    /// against the spool time constants.
    pub fn euler_step(
        &mut self,
        engine: &Turbofan,
        point: &OperatingPoint,
        dt_s: f64,
    ) -> TurbofanResult<CycleState> {
        RangeError::check("time step, s", dt_s, 0.0, 1.0)?;
        let speeds = self.speeds;
        self.predict_flow();
        let state = self.flow_state(engine, point, speeds)?;
        let rate = self.accelerations(engine, &state, speeds)?;
        self.speeds = speeds.zip(rate, |speed, rate| speed + dt_s * rate);
        self.time_s += dt_s;
        Ok(state)
    }

    /// The engine at the current speeds with the flow balanced: the state a caller
    /// reads after [`Transient::step`].
    pub fn state(
        &mut self,
        engine: &Turbofan,
        point: &OperatingPoint,
    ) -> TurbofanResult<CycleState> {
        self.flow_state(engine, point, self.speeds)
    }

    /// Sets the spool speeds (rpm), e.g. to a steady solution after a failed step.
    pub fn set_start(&mut self, steady: &OffDesignSolver) {
        let start = steady.converged_unknowns();
        self.unknowns = *start;
        start.flow().write(self.flow.as_mut_slice());
        self.earlier_flow.copy_from(&self.flow);
        self.speeds = start.speeds;
        self.newton.reset_jacobian();
    }

    /// The Euler step's start: the line through the last two steps' solutions extended by
    /// one step, `2 x_n - x_(n-1)` (exact for flow unknowns that change linearly in time, as
    /// in a steady climb or the valve's travel; the last solution itself, bit for bit, in a
    /// quasi-steady step). It leaves the last solution as the next step's earlier one.
    fn predict_flow(&mut self) {
        std::mem::swap(&mut self.earlier_flow, &mut self.flow);
        self.flow.axpy(2.0, &self.earlier_flow, -1.0);
    }

    /// Solves the flow balance at `speeds` (rpm) and returns the cycle state.
    fn flow_state(
        &mut self,
        engine: &Turbofan,
        point: &OperatingPoint,
        speeds: SpoolPair<f64>,
    ) -> TurbofanResult<CycleState> {
        let (free_stream, ram_recovery) = engine.flight_state(point)?;
        let at_speeds = |flow: &DVector<f64>| {
            OffDesignUnknowns::from_flow(FlowUnknowns::from_vector(flow), speeds)
        };
        // The chain at the last point the solver tried: a converged solve ends on an
        // evaluation at its solution, which is then the state returned (not evaluated again).
        let mut last: Option<(OffDesignUnknowns<f64>, CycleState)> = None;
        let residuals = |x: &DVector<f64>, f: &mut DVector<f64>| -> TurbofanResult<()> {
            let unknowns = at_speeds(x);
            last = None;
            let state = engine.evaluate(&free_stream, ram_recovery, point, &unknowns, false)?;
            engine.flow_residuals(&state).write(f.as_mut_slice());
            last = Some((unknowns, state));
            Ok(())
        };
        let solved = self.newton.solve(residuals, &mut self.flow);
        self.unknowns = at_speeds(&self.flow);
        solved.map_err(|e| TurbofanError::from_solve("transient flow balance", e))?;
        match last {
            Some((unknowns, state)) if unknowns == self.unknowns => Ok(state),
            _ => engine.evaluate(&free_stream, ram_recovery, point, &self.unknowns, false),
        }
    }

    /// Advances by `dt_s` at the operating point `point` (its Tt4 and T_ab are the
    /// fuel control's commands), returning the state at the start of the step.
    pub fn step(
        &mut self,
        engine: &Turbofan,
        point: &OperatingPoint,
        dt_s: f64,
    ) -> TurbofanResult<TransientSample> {
        RangeError::check("time step, s", dt_s, 1e-6, 1.0)?;
        let start = self.speeds;
        let (rate, net_thrust_n, fuel_flow_kg_s) = self.derivatives(engine, point, start)?;
        let predicted = start.zip(rate, |speed, rate| speed + dt_s * rate);
        let (corrected, _, _) = self.derivatives(engine, point, predicted)?;
        let mean_rate = rate.zip(corrected, |rate, corrected| rate + corrected);
        self.speeds = start.zip(mean_rate, |speed, rates| speed + 0.5 * dt_s * rates);
        let sample = TransientSample {
            time_s: self.time_s,
            n1_rpm: start.low,
            n2_rpm: start.high,
            n1_rate_rpm_s: rate.low,
            n2_rate_rpm_s: rate.high,
            net_thrust_n,
            fuel_flow_kg_s,
        };
        self.time_s += dt_s;
        Ok(sample)
    }
}
