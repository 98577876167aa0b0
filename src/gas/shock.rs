//! Normal and oblique shocks for both gas models.
//!
//! Across a shock, with u the velocity component normal to the wave and the tangential
//! component unchanged (Anderson, *Modern Compressible Flow*, 3rd ed., 2003,
//! sections 3.6 and 4.3):
//!
//! ```text
//! rho1 u1 = rho2 u2,   p1 + rho1 u1^2 = p2 + rho2 u2^2,   h(T1) + u1^2/2 = h(T2) + u2^2/2
//! ```
//!
//! Calorically perfect gas: the closed forms of [`super::perfect`] (NACA Report 1135).
//! Thermally perfect gas: with the density ratio eps = rho1/rho2, mass and momentum give
//! `T2(eps) = (p1 + rho1 u1^2 (1 - eps)) eps / (rho1 R)`, and since
//! `T2 - T1 = (1 - eps)(rho1 u1^2 eps - p1)/(rho1 R)` the energy equation divided by the
//! trivial root's factor (1 - eps) is
//! `G(eps) = [h(T2) - h(T1)]/(T2 - T1) (rho1 u1^2 eps - p1)/(rho1 R) - u1^2 (1 + eps)/2 = 0`,
//! whose only root in (R T1/u1^2, 1) is the shock (G < 0 at the lower end, G -> (u1^2 - a1^2)/(gamma1 - 1) > 0
//! at eps -> 1). It is solved by safeguarded Newton iteration (the calorically perfect G
//! is linear in eps, so the iteration starts from an almost exact guess). The oblique
//! shock solves theta(beta) = beta - atan(eps(beta) tan beta) for the weak wave angle on
//! the rising branch between the Mach angle and the angle of maximum deflection.

use super::error::{GasError, GasResult};
use super::perfect::{self, SONIC_ROUND_OFF};
use super::solve::{illinois, newton_with_exit, try_newton_increasing};
use super::station::{FlowStation, StaticState};
use super::thermo::Gas;
use crate::error::RangeError;
use std::f64::consts::FRAC_PI_2;

/// State on both sides of a shock.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShockSolution {
    /// Static state upstream of the shock.
    pub upstream_static: StaticState,
    /// Static state downstream of the shock.
    pub downstream_static: StaticState,
    /// Total state downstream (same mass flow and total enthalpy, lower total pressure).
    pub downstream: FlowStation,
    /// Wave angle beta between the shock and the upstream flow, rad (pi/2 for a normal shock).
    pub wave_angle: f64,
    /// Flow deflection theta, rad (0 for a normal shock).
    pub deflection: f64,
    /// Total pressure ratio pt2/pt1.
    pub total_pressure_ratio: f64,
}

/// The largest deflection an attached oblique shock can produce.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MaxDeflection {
    /// Maximum deflection theta_max, rad.
    pub deflection: f64,
    /// Wave angle at maximum deflection, rad.
    pub wave_angle: f64,
}

/// Static state downstream of the jump in the normal velocity component.
#[derive(Debug, Clone, Copy)]
struct NormalJump {
    temperature: f64,
    pressure: f64,
    density: f64,
    normal_velocity: f64,
}

/// Normal shock of a stream of total state `upstream` at Mach `mach` (>= 1).
pub fn normal_shock(upstream: &FlowStation, mach: f64) -> GasResult<ShockSolution> {
    // A Mach number that is 1 up to round-off (a sonic nozzle exit, flight at Mach 1 carried
    // through the station relations) is the vanishing shock at Mach 1, not an error.
    let mach = if mach < 1.0 && mach > 1.0 - SONIC_ROUND_OFF {
        1.0
    } else {
        mach
    };
    RangeError::check(
        "upstream Mach number of a normal shock",
        mach,
        1.0,
        super::station::MAX_MACH,
    )?;
    let before = upstream.static_from_mach(mach)?;
    let jump = normal_jump(upstream.gas(), &before, before.velocity)?;
    assemble(upstream, before, jump, 0.0, FRAC_PI_2, 0.0)
}

/// Weak oblique shock turning a stream of total state `upstream` at Mach `mach` by
/// `deflection` (rad, >= 0). Beyond the maximum deflection the error
/// [`GasError::ShockDetached`] carries the maximum.
pub fn oblique_shock(
    upstream: &FlowStation,
    mach: f64,
    deflection: f64,
) -> GasResult<ShockSolution> {
    RangeError::check(
        "upstream Mach number of an oblique shock",
        mach,
        1.0,
        super::station::MAX_MACH,
    )?;
    RangeError::check("flow deflection, rad", deflection, 0.0, FRAC_PI_2)?;
    let before = upstream.static_from_mach(mach)?;
    let gas = upstream.gas();
    let wave_angle = match gas.constant_gamma() {
        Some(gamma) => perfect::oblique_shock_wave_angle(gamma, mach, deflection)?,
        None => thermally_perfect_wave_angle(gas, &before, deflection)?,
    };
    let jump = normal_jump(gas, &before, before.velocity * wave_angle.sin())?;
    let tangential = before.velocity * wave_angle.cos();
    assemble(upstream, before, jump, tangential, wave_angle, deflection)
}

/// Maximum deflection of an attached oblique shock for a stream of total state
/// `upstream` at Mach `mach` (>= 1).
pub fn max_deflection(upstream: &FlowStation, mach: f64) -> GasResult<MaxDeflection> {
    RangeError::check(
        "upstream Mach number of an oblique shock",
        mach,
        1.0,
        super::station::MAX_MACH,
    )?;
    let gas = upstream.gas();
    if let Some(gamma) = gas.constant_gamma() {
        let (deflection, wave_angle) = perfect::max_deflection(gamma, mach)?;
        return Ok(MaxDeflection {
            deflection,
            wave_angle,
        });
    }
    let before = upstream.static_from_mach(mach)?;
    thermally_perfect_max_deflection(gas, &before)
}

fn assemble(
    upstream: &FlowStation,
    before: StaticState,
    jump: NormalJump,
    tangential: f64,
    wave_angle: f64,
    deflection: f64,
) -> GasResult<ShockSolution> {
    let gas = upstream.gas();
    gas.check_temperature("static temperature behind the shock, K", jump.temperature)?;
    let velocity = jump.normal_velocity.hypot(tangential);
    let mach = velocity / gas.speed_of_sound(jump.temperature)?;
    let downstream_static = StaticState {
        mach,
        temperature: jump.temperature,
        pressure: jump.pressure,
        density: jump.density,
        velocity,
        enthalpy: gas.h_unchecked(jump.temperature),
        mass_flux: jump.density * velocity,
    };
    let downstream = FlowStation::from_static(
        *gas,
        upstream.mass_flow(),
        jump.pressure,
        jump.temperature,
        mach,
    )?;
    Ok(ShockSolution {
        upstream_static: before,
        downstream_static,
        downstream,
        wave_angle,
        deflection,
        total_pressure_ratio: downstream.total_pressure() / upstream.total_pressure(),
    })
}

/// Jump of the normal velocity component `normal_velocity` at the static state `before`.
fn normal_jump(gas: &Gas, before: &StaticState, normal_velocity: f64) -> GasResult<NormalJump> {
    let r = gas.gas_constant();
    let (t1, p1, rho1) = (before.temperature, before.pressure, before.density);
    let density_ratio = match gas.constant_gamma() {
        Some(gamma) => {
            let normal_mach = normal_velocity / (gamma * r * t1).sqrt();
            if normal_mach <= 1.0 {
                1.0
            } else {
                1.0 / perfect::normal_shock(gamma, normal_mach)?.density_ratio
            }
        }
        None => thermally_perfect_density_ratio(gas, t1, p1, rho1, normal_velocity)?.0,
    };
    let momentum_flux = rho1 * normal_velocity * normal_velocity;
    let pressure = p1 + momentum_flux * (1.0 - density_ratio);
    let density = rho1 / density_ratio;
    Ok(NormalJump {
        temperature: pressure / (density * r),
        pressure,
        density,
        normal_velocity: normal_velocity * density_ratio,
    })
}

/// Relative Newton step that ends the density ratio's iteration: the error after a step d
/// is about |G'' eps / (2 G')| d^2 (G is linear in eps for a calorically perfect gas, nearly
/// so for a thermally perfect one): below 1e-12 relative over 200-2000 K and normal Mach
/// numbers 1.01-10 (worst 3.0e-13; `density_ratio_exit_keeps_the_fully_converged_root`).
const DENSITY_RATIO_NEWTON_EXIT: f64 = 1e-7;

/// The energy equation G(eps) = 0 of a normal shock in a thermally perfect gas (module
/// notes) at the upstream static state T1, p1, rho1 and normal velocity u1.
struct JumpEquation<'a> {
    gas: &'a Gas,
    t1: f64,
    p1: f64,
    rho1: f64,
    /// h(T1) and cp(T1).
    h1: f64,
    cp1: f64,
    /// u1^2.
    u2: f64,
    /// Normal momentum flux rho1 u1^2.
    m: f64,
}

impl<'a> JumpEquation<'a> {
    /// The equation at the upstream static state T1, p1, rho1 and normal velocity u1.
    fn new(gas: &'a Gas, t1: f64, p1: f64, rho1: f64, u1: f64) -> Self {
        let (h1, cp1, _) = gas.enthalpy_and_derivatives_unchecked(t1);
        let u2 = u1 * u1;
        JumpEquation {
            gas,
            t1,
            p1,
            rho1,
            h1,
            cp1,
            u2,
            m: rho1 * u2,
        }
    }

    /// G, dG/deps at fixed u1, and dG/dm at fixed eps (m = rho1 u1^2).
    fn residual(&self, eps: f64) -> (f64, f64, f64) {
        let (t1, p1, rho1, m) = (self.t1, self.p1, self.rho1, self.m);
        let rho_r = rho1 * self.gas.gas_constant();
        let t2 = (p1 + m * (1.0 - eps)) * eps / rho_r;
        let dt2 = (p1 + m * (1.0 - 2.0 * eps)) / rho_r;
        // h, cp and dcp/dT only: the entropy function's logarithm is not needed here.
        let (h2, cp2, dcp2) = self.gas.enthalpy_and_derivatives_unchecked(t2);
        let dt = t2 - t1;
        // Divided difference of h between T1 and T2 and its derivative in T2.
        let (slope, dslope) = if dt.abs() > 1e-7 * t1 {
            let slope = (h2 - self.h1) / dt;
            (slope, (cp2 - slope) / dt)
        } else {
            (0.5 * (self.cp1 + cp2), 0.5 * dcp2)
        };
        let factor = (m * eps - p1) / rho_r;
        let value = slope * factor - 0.5 * self.u2 * (1.0 + eps);
        let derivative = dslope * dt2 * factor + slope * m / rho_r - 0.5 * self.u2;
        let by_flux = dslope * (1.0 - eps) * eps / rho_r * factor + slope * eps / rho_r
            - 0.5 * (1.0 + eps) / rho1;
        (value, derivative, by_flux)
    }
}

/// Density ratio rho1/rho2 across a normal shock in a thermally perfect gas (see the
/// module notes for the equation G(eps) = 0) and its derivative in the normal velocity
/// u1 (from dG = 0: deps/du1 = -(dG/dm) 2 rho1 u1 / (dG/deps)). Returns (1, 0) for a
/// sonic or subsonic normal component (no shock).
fn thermally_perfect_density_ratio(
    gas: &Gas,
    t1: f64,
    p1: f64,
    rho1: f64,
    u1: f64,
) -> GasResult<(f64, f64)> {
    let r = gas.gas_constant();
    let equation = JumpEquation::new(gas, t1, p1, rho1, u1);
    let gamma1 = equation.cp1 / (equation.cp1 - r);
    let u2 = equation.u2;
    if u2 <= gamma1 * r * t1 {
        return Ok((1.0, 0.0));
    }
    // Calorically perfect estimate with gamma at T1.
    let normal_mach2 = u2 / (gamma1 * r * t1);
    let guess = ((gamma1 - 1.0) * normal_mach2 + 2.0) / ((gamma1 + 1.0) * normal_mach2);
    let eps = newton_with_exit(
        "density ratio across a normal shock",
        |eps| {
            let (value, derivative, _) = equation.residual(eps);
            (value, derivative)
        },
        p1 / equation.m,
        1.0,
        guess,
        DENSITY_RATIO_NEWTON_EXIT,
    )?;
    let (_, derivative, by_flux) = equation.residual(eps);
    Ok((eps, -by_flux * 2.0 * rho1 * u1 / derivative))
}

/// Deflection produced by wave angle `beta` in a thermally perfect gas and its
/// derivative in `beta`: theta = beta - atan(eps tan beta), eps of the normal component
/// u1 = V sin beta.
fn thermally_perfect_deflection(
    gas: &Gas,
    before: &StaticState,
    beta: f64,
) -> GasResult<(f64, f64)> {
    let (sin, cos) = beta.sin_cos();
    let tan = sin / cos;
    let (eps, deps_du1) = thermally_perfect_density_ratio(
        gas,
        before.temperature,
        before.pressure,
        before.density,
        before.velocity * sin,
    )?;
    let q = eps * tan;
    let dq = deps_du1 * before.velocity * cos * tan + eps / (cos * cos);
    Ok((beta - q.atan(), 1.0 - dq / (1.0 + q * q)))
}

/// Width of the first step from the calorically perfect estimate of the angle of maximum
/// deflection towards the thermally perfect one, rad (doubled until it brackets it).
const MAX_DEFLECTION_SEARCH_STEP: f64 = 0.01;
/// Bracket width at which the angle of maximum deflection is taken as found, rad (the
/// deflection there is then exact to about its curvature times the square of it).
const MAX_DEFLECTION_ANGLE_TOLERANCE: f64 = 1e-10;

/// The maximum deflection: the root of d theta / d beta (positive on the weak branch,
/// negative on the strong one) by the Illinois method, bracketed outward from the
/// calorically perfect angle of maximum deflection at gamma(T1).
fn thermally_perfect_max_deflection(gas: &Gas, before: &StaticState) -> GasResult<MaxDeflection> {
    let mach_angle = (1.0 / before.mach).min(1.0).asin();
    let slope = |beta: f64| Ok(thermally_perfect_deflection(gas, before, beta)?.1);
    let gamma1 = gas.gamma(before.temperature)?;
    let (_, estimate) = perfect::max_deflection(gamma1, before.mach)?;
    let at_estimate = slope(estimate)?;
    // Towards the strong branch when the slope is still positive, else towards the weak.
    let (limit, rising) = if at_estimate > 0.0 {
        (FRAC_PI_2, true)
    } else {
        (mach_angle, false)
    };
    let mut step = MAX_DEFLECTION_SEARCH_STEP;
    let (mut inner, mut at_inner) = (estimate, at_estimate);
    let (outer, at_outer) = loop {
        // Short of the limit itself, where tan beta or the shock strength vanish.
        let outer = if rising {
            (inner + step).min(0.5 * (inner + limit))
        } else {
            (inner - step).max(0.5 * (inner + limit))
        };
        let at_outer = slope(outer)?;
        if at_outer == 0.0 || (at_outer > 0.0) != rising {
            break (outer, at_outer);
        }
        if (outer - limit).abs() <= MAX_DEFLECTION_ANGLE_TOLERANCE {
            return Err(GasError::NoConvergence {
                quantity: "angle of maximum oblique-shock deflection",
                residual: at_outer,
            });
        }
        (inner, at_inner) = (outer, at_outer);
        step *= 2.0;
    };
    let wave_angle = illinois(
        "angle of maximum oblique-shock deflection",
        slope,
        inner,
        at_inner,
        outer,
        at_outer,
        MAX_DEFLECTION_ANGLE_TOLERANCE,
    )?;
    Ok(MaxDeflection {
        deflection: thermally_perfect_deflection(gas, before, wave_angle)?.0,
        wave_angle,
    })
}

/// Weak wave angle for `deflection` in a thermally perfect gas: Newton's iteration on
/// theta(beta) (increasing on the weak branch), bracketed between the Mach angle and the
/// angle of maximum deflection, from the calorically perfect wave angle at gamma(T1).
fn thermally_perfect_wave_angle(
    gas: &Gas,
    before: &StaticState,
    deflection: f64,
) -> GasResult<f64> {
    let mach = before.mach;
    // The static state of a stream asked for at Mach 1 may come back a hair below it.
    let mach_angle = (1.0 / mach).min(1.0).asin();
    if deflection == 0.0 {
        return Ok(mach_angle);
    }
    // Bracket with the calorically perfect angle of maximum deflection at gamma(T1):
    // if the thermally perfect deflection there already exceeds the target, the weak
    // root lies below it; otherwise locate the true maximum first.
    let gamma1 = gas.gamma(before.temperature)?;
    let (perfect_max, beta_estimate) = perfect::max_deflection(gamma1, mach)?;
    let mut upper = beta_estimate;
    if thermally_perfect_deflection(gas, before, upper)?.0 <= deflection {
        let max = thermally_perfect_max_deflection(gas, before)?;
        if max.deflection < deflection {
            return Err(GasError::ShockDetached {
                mach,
                deflection,
                max_deflection: max.deflection,
            });
        }
        upper = max.wave_angle;
    }
    let midpoint = 0.5 * (mach_angle + upper);
    let guess = if deflection < perfect_max {
        perfect::oblique_shock_wave_angle(gamma1, mach, deflection).unwrap_or(midpoint)
    } else {
        midpoint
    };
    try_newton_increasing(
        "oblique shock wave angle",
        |beta| {
            let (theta, slope) = thermally_perfect_deflection(gas, before, beta)?;
            Ok((theta - deflection, slope))
        },
        mach_angle,
        upper,
        guess,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gas::solve::newton_increasing;
    use crate::gas::station::FlowStation;

    /// The numerical (thermally perfect) path run on a calorically perfect gas must
    /// reproduce the NACA 1135 closed forms: this checks the solver itself.
    #[test]
    fn numerical_normal_shock_matches_closed_form_for_constant_cp() {
        let gas = Gas::calorically_perfect_air();
        let station = FlowStation::from_total_temperature(gas, 10.0, 1e5, 600.0).unwrap();
        for mach in [1.05, 1.5, 2.0, 3.0, 5.0] {
            let before = station.static_from_mach(mach).unwrap();
            let (eps, _) = thermally_perfect_density_ratio(
                &gas,
                before.temperature,
                before.pressure,
                before.density,
                before.velocity,
            )
            .unwrap();
            let exact = perfect::normal_shock(1.4, mach).unwrap();
            assert!(
                (eps * exact.density_ratio - 1.0).abs() < 1e-12,
                "M {mach}: {eps}"
            );
        }
    }

    /// The density ratio iterated to [`newton_increasing`]'s full tolerance from `guess`.
    fn fully_converged_density_ratio(
        gas: &Gas,
        t1: f64,
        p1: f64,
        rho1: f64,
        u1: f64,
        guess: f64,
    ) -> GasResult<f64> {
        let equation = JumpEquation::new(gas, t1, p1, rho1, u1);
        let residual = |eps| {
            let (value, derivative, _) = equation.residual(eps);
            (value, derivative)
        };
        newton_increasing("density ratio", residual, p1 / equation.m, 1.0, guess)
    }

    /// The density ratio ended after a Newton step below [`DENSITY_RATIO_NEWTON_EXIT`]
    /// agrees with the fully converged root to 1e-12 relative over 200-2000 K and normal
    /// Mach numbers 1.01-10 (the bound of the constant's notes).
    #[test]
    fn density_ratio_exit_keeps_the_fully_converged_root() {
        let gas = Gas::thermally_perfect_air();
        let r = gas.gas_constant();
        let mut worst: f64 = 0.0;
        for t1 in (0..=36).map(|i| 200.0 + 50.0 * f64::from(i)) {
            for normal_mach in (0..=99).map(|i| 1.01 + 0.09 * f64::from(i)) {
                let (p1, rho1) = (1e5, 1e5 / (r * t1));
                let u1 = normal_mach * gas.speed_of_sound(t1).unwrap();
                let Ok((eps, _)) = thermally_perfect_density_ratio(&gas, t1, p1, rho1, u1) else {
                    continue;
                };
                let full = fully_converged_density_ratio(&gas, t1, p1, rho1, u1, eps).unwrap();
                worst = worst.max((eps / full - 1.0).abs());
            }
        }
        assert!(worst <= 1e-12, "worst relative difference {worst:e}");
    }

    /// The weak shock (normal Mach 1 + 1.14e-5) that stood in the mixed-flow engine's
    /// nozzle at flight Mach 0.55 (dry, throttle 0.6, 50 kPa, 0.1 Mach/s): G's round-off is
    /// about f' times 3e-13 in eps there, so Newton's steps bounced across the root at that
    /// size for 100 iterations without the bisection of slow steps; iterated to the full
    /// tolerance, not only to the exit, the root is found.
    #[test]
    fn weak_nozzle_shock_density_ratio_converges_to_full_tolerance() {
        let gas = crate::gas::GasModel::thermally_perfect_jet_a()
            .gas(0.004789620201067149)
            .unwrap();
        let (t1, p1, u1) = (431.17330090578, 96988.47230585107, 414.69975878216786);
        let rho1 = p1 / (gas.gas_constant() * t1);
        let eps = fully_converged_density_ratio(&gas, t1, p1, rho1, u1, 0.99998).unwrap();
        let (with_exit, _) = thermally_perfect_density_ratio(&gas, t1, p1, rho1, u1).unwrap();
        assert!(
            (eps / with_exit - 1.0).abs() < 1e-12,
            "{eps} vs {with_exit}"
        );
    }

    #[test]
    fn numerical_oblique_shock_matches_closed_form_for_constant_cp() {
        let gas = Gas::calorically_perfect_air();
        let station = FlowStation::from_total_temperature(gas, 10.0, 1e5, 600.0).unwrap();
        for (mach, theta_deg) in [(2.0f64, 10.0f64), (3.0, 20.0), (5.0, 30.0), (1.5, 5.0)] {
            let before = station.static_from_mach(mach).unwrap();
            let theta = theta_deg.to_radians();
            let numerical = thermally_perfect_wave_angle(&gas, &before, theta).unwrap();
            let exact = perfect::oblique_shock_wave_angle(1.4, mach, theta).unwrap();
            assert!(
                (numerical - exact).abs() < 1e-10,
                "M {mach}: {numerical} vs {exact}"
            );
            let max = thermally_perfect_max_deflection(&gas, &before).unwrap();
            let exact_max = perfect::max_deflection(1.4, mach).unwrap();
            assert!((max.deflection - exact_max.0).abs() < 1e-12);
        }
    }
}
