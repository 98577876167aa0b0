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
use super::engine::{OffDesignSolver, OperatingPoint, Turbofan, OFF_DESIGN_UNKNOWNS};
use super::error::{TurbofanError, TurbofanResult};
use crate::error::RangeError;
use crate::solver::{NewtonOptions, NewtonSolver};

/// Flow unknowns of the transient: the off-design unknowns without N1 and N2.
const FLOW_UNKNOWNS: usize = OFF_DESIGN_UNKNOWNS - 2;
/// Positions of the flow unknowns among the off-design unknowns.
const FLOW_INDICES: [usize; FLOW_UNKNOWNS] = [0, 1, 4, 5, 6, 7, 8];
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
    flow: DVector<f64>,
    full: DVector<f64>,
    inertias: [f64; 2],
    time_s: f64,
    speeds: [f64; 2],
}

impl Turbofan {
    /// A transient starting from the steady point last converged by `steady`.
    pub fn transient(&self, steady: &OffDesignSolver) -> TurbofanResult<Transient> {
        let start = steady.converged_unknowns();
        let spools = &self.definition().spools;
        let inertias = [
            RangeError::check(
                "LP rotor inertia, kg m^2",
                spools.low_pressure.rotor_inertia_kg_m2,
                f64::MIN_POSITIVE,
                f64::MAX,
            )?,
            RangeError::check(
                "HP rotor inertia, kg m^2",
                spools.high_pressure.rotor_inertia_kg_m2,
                f64::MIN_POSITIVE,
                f64::MAX,
            )?,
        ];
        let (lower, upper, typical) = self.limits();
        let pick = |all: [f64; OFF_DESIGN_UNKNOWNS]| FLOW_INDICES.map(|i| all[i]);
        let mut newton = NewtonSolver::new(
            FLOW_UNKNOWNS,
            NewtonOptions {
                max_step_fraction: 0.2,
                ..NewtonOptions::default()
            },
        );
        newton
            .set_limits::<TurbofanError>(&pick(lower), &pick(upper), &pick(typical))
            .map_err(|e| TurbofanError::from_solve("transient flow balance setup", e))?;
        Ok(Transient {
            newton,
            flow: DVector::from_iterator(FLOW_UNKNOWNS, FLOW_INDICES.iter().map(|&i| start[i])),
            full: start.clone(),
            inertias,
            time_s: 0.0,
            speeds: [start[2], start[3]],
        })
    }
}

impl Transient {
    /// Time since the start, s.
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// The off-design unknowns of the last flow solution (speeds included).
    pub fn unknowns(&self) -> &DVector<f64> {
        &self.full
    }

    /// Spool speeds N1, N2, rpm.
    pub fn speeds_rpm(&self) -> [f64; 2] {
        self.speeds
    }

    /// Solves the flow at `speeds` (rpm) and returns the spool accelerations (rpm/s),
    /// net thrust and fuel flow.
    fn derivatives(
        &mut self,
        engine: &Turbofan,
        point: &OperatingPoint,
        speeds: [f64; 2],
    ) -> TurbofanResult<([f64; 2], f64, f64)> {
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
        speeds: [f64; 2],
    ) -> TurbofanResult<[f64; 2]> {
        let [hp, lp] = engine.spool_net_powers(state)?;
        let rate = |power: f64, inertia: f64, speed: f64| {
            let omega = speed * RPM_TO_RAD_S;
            power / (inertia * omega) / RPM_TO_RAD_S
        };
        Ok([
            rate(lp, self.inertias[0], speeds[0]),
            rate(hp, self.inertias[1], speeds[1]),
        ])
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
        let state = self.flow_state(engine, point, speeds)?;
        let rate = self.accelerations(engine, &state, speeds)?;
        self.speeds = [speeds[0] + dt_s * rate[0], speeds[1] + dt_s * rate[1]];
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
        self.full.copy_from(start);
        for (k, &i) in FLOW_INDICES.iter().enumerate() {
            self.flow[k] = start[i];
        }
        self.speeds = [start[2], start[3]];
        self.newton.reset_jacobian();
    }

    /// Solves the flow balance at `speeds` (rpm) and returns the cycle state.
    fn flow_state(
        &mut self,
        engine: &Turbofan,
        point: &OperatingPoint,
        speeds: [f64; 2],
    ) -> TurbofanResult<CycleState> {
        let (free_stream, ram_recovery) = engine.flight_state(point)?;
        let full = &mut self.full;
        full[2] = speeds[0];
        full[3] = speeds[1];
        let residuals = |x: &DVector<f64>, f: &mut DVector<f64>| -> TurbofanResult<()> {
            for (k, &i) in FLOW_INDICES.iter().enumerate() {
                full[i] = x[k];
            }
            let state = engine.evaluate(&free_stream, ram_recovery, point, full, false)?;
            for (k, value) in engine.flow_residuals(&state).iter().enumerate() {
                f[k] = *value;
            }
            Ok(())
        };
        self.newton
            .solve(residuals, &mut self.flow)
            .map_err(|e| TurbofanError::from_solve("transient flow balance", e))?;
        for (k, &i) in FLOW_INDICES.iter().enumerate() {
            self.full[i] = self.flow[k];
        }
        engine.evaluate(&free_stream, ram_recovery, point, &self.full, false)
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
        let predicted = [start[0] + dt_s * rate[0], start[1] + dt_s * rate[1]];
        let (corrected, _, _) = self.derivatives(engine, point, predicted)?;
        self.speeds = [
            start[0] + 0.5 * dt_s * (rate[0] + corrected[0]),
            start[1] + 0.5 * dt_s * (rate[1] + corrected[1]),
        ];
        let sample = TransientSample {
            time_s: self.time_s,
            n1_rpm: start[0],
            n2_rpm: start[1],
            n1_rate_rpm_s: rate[0],
            n2_rate_rpm_s: rate[1],
            net_thrust_n,
            fuel_flow_kg_s,
        };
        self.time_s += dt_s;
        Ok(sample)
    }
}
