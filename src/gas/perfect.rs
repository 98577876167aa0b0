//! Closed-form relations of a calorically perfect gas (constant gamma), as tabulated in
//! NACA Report 1135, *Equations, Tables, and Charts for Compressible Flow* (Ames
//! Research Staff, 1953), and in Anderson, *Modern Compressible Flow*, 3rd ed. (2003):
//!
//! * isentropic flow: T/Tt = 1/(1 + (g-1)/2 M^2), p/pt = (T/Tt)^(g/(g-1)),
//!   A/A* = (1/M) [2/(g+1) (1 + (g-1)/2 M^2)]^((g+1)/(2(g-1)))  (NACA 1135 eqs. 43-45, 80);
//! * normal shock (NACA 1135 eqs. 93-100);
//! * oblique shock theta-beta-M relation tan(theta) = 2 cot(beta) (M^2 sin^2 beta - 1) /
//!   (M^2 (g + cos 2 beta) + 2) (eq. 139 in equivalent form), the weak solution in the
//!   explicit trigonometric form of the cubic in tan(beta) (Anderson eq. 4.19,
//!   after Thompson 1972), and the maximum deflection from sin^2 beta_max (eq. 168);
//! * Prandtl-Meyer function (eq. 171);
//! * Rayleigh flow (heat addition, constant area) and Fanno flow (friction, constant
//!   area) referred to their sonic states (Anderson sections 3.8-3.9, tables A.3-A.4).
//!
//! Angles in radians. These functions serve the calorically perfect [`super::Gas`] and
//! are the reference the thermally perfect solvers are tested against.

use super::error::{GasError, GasResult};
use super::solve::newton_increasing;
use super::station::{FlowBranch, MAX_MACH};
use crate::error::RangeError;
use std::f64::consts::FRAC_PI_2;

fn check_gamma(gamma: f64) -> GasResult<f64> {
    Ok(RangeError::check(
        "ratio of specific heats gamma",
        gamma,
        1.0 + 1e-6,
        5.0 / 3.0,
    )?)
}

fn check_mach(mach: f64, min: f64) -> GasResult<f64> {
    Ok(RangeError::check("Mach number", mach, min, MAX_MACH)?)
}

/// How far below 1 a Mach number may be and still be taken as sonic (round-off of the
/// station relations, which carry a few ulps).
pub(crate) const SONIC_ROUND_OFF: f64 = 1e-12;

/// A supersonic Mach number (>= 1), with a value below 1 by round-off only taken as 1: flight
/// at Mach 1 carried through the station relations must reach the sonic limit, not an error.
fn check_supersonic(mach: f64) -> GasResult<f64> {
    let sonic = mach < 1.0 && mach > 1.0 - SONIC_ROUND_OFF;
    check_mach(if sonic { 1.0 } else { mach }, 1.0)
}

/// Static-to-total temperature ratio T/Tt at Mach `mach`.
pub fn temperature_ratio(gamma: f64, mach: f64) -> GasResult<f64> {
    check_gamma(gamma)?;
    check_mach(mach, 0.0)?;
    Ok(1.0 / (1.0 + 0.5 * (gamma - 1.0) * mach * mach))
}

/// Static-to-total pressure ratio p/pt at Mach `mach`.
pub fn pressure_ratio(gamma: f64, mach: f64) -> GasResult<f64> {
    Ok(temperature_ratio(gamma, mach)?.powf(gamma / (gamma - 1.0)))
}

/// Static-to-total density ratio rho/rho_t at Mach `mach`.
pub fn density_ratio(gamma: f64, mach: f64) -> GasResult<f64> {
    Ok(temperature_ratio(gamma, mach)?.powf(1.0 / (gamma - 1.0)))
}

/// Critical area ratio A/A* at Mach `mach` (> 0).
pub fn area_ratio(gamma: f64, mach: f64) -> GasResult<f64> {
    check_gamma(gamma)?;
    check_mach(mach, f64::MIN_POSITIVE)?;
    let stagnation = 2.0 / (gamma + 1.0) * (1.0 + 0.5 * (gamma - 1.0) * mach * mach);
    Ok(stagnation.powf(0.5 * (gamma + 1.0) / (gamma - 1.0)) / mach)
}

/// Ratios across a normal shock (downstream over upstream).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NormalShockRatios {
    /// Downstream Mach number.
    pub mach: f64,
    /// Static pressure ratio p2/p1.
    pub pressure_ratio: f64,
    /// Static temperature ratio T2/T1.
    pub temperature_ratio: f64,
    /// Density ratio rho2/rho1.
    pub density_ratio: f64,
    /// Total pressure ratio pt2/pt1.
    pub total_pressure_ratio: f64,
}

/// Normal shock at upstream Mach `mach` (>= 1).
pub fn normal_shock(gamma: f64, mach: f64) -> GasResult<NormalShockRatios> {
    check_gamma(gamma)?;
    let mach = check_supersonic(mach)?;
    let m2 = mach * mach;
    let g = gamma;
    let pressure_ratio = 1.0 + 2.0 * g / (g + 1.0) * (m2 - 1.0);
    let density_ratio = (g + 1.0) * m2 / ((g - 1.0) * m2 + 2.0);
    let downstream_m2 = (1.0 + 0.5 * (g - 1.0) * m2) / (g * m2 - 0.5 * (g - 1.0));
    let total_pressure_ratio = density_ratio.powf(g / (g - 1.0))
        * ((g + 1.0) / (2.0 * g * m2 - (g - 1.0))).powf(1.0 / (g - 1.0));
    Ok(NormalShockRatios {
        mach: downstream_m2.sqrt(),
        pressure_ratio,
        temperature_ratio: pressure_ratio / density_ratio,
        density_ratio,
        total_pressure_ratio,
    })
}

/// Flow deflection theta produced by an oblique shock of wave angle `wave_angle`
/// (between the Mach angle and pi/2) at upstream Mach `mach`.
pub fn deflection_angle(gamma: f64, mach: f64, wave_angle: f64) -> GasResult<f64> {
    check_gamma(gamma)?;
    let mach = check_supersonic(mach)?;
    RangeError::check(
        "shock wave angle, rad",
        wave_angle,
        (1.0 / mach).asin(),
        FRAC_PI_2,
    )?;
    let m2 = mach * mach;
    let sin2 = wave_angle.sin().powi(2);
    let numerator = 2.0 * (m2 * sin2 - 1.0) * wave_angle.cos();
    let denominator = wave_angle.sin() * (m2 * (gamma + (2.0 * wave_angle).cos()) + 2.0);
    Ok((numerator / denominator).atan().max(0.0))
}

/// Largest deflection of an attached oblique shock at Mach `mach`, and the wave angle
/// at which it occurs: `(theta_max, beta_at_theta_max)`.
pub fn max_deflection(gamma: f64, mach: f64) -> GasResult<(f64, f64)> {
    check_gamma(gamma)?;
    let mach = check_supersonic(mach)?;
    let (g, m2) = (gamma, mach * mach);
    let root = ((g + 1.0) * ((g + 1.0) * m2 * m2 + 8.0 * (g - 1.0) * m2 + 16.0)).sqrt();
    let sin2 = ((g + 1.0) * m2 - 4.0 + root) / (4.0 * g * m2);
    let beta = sin2.clamp(0.0, 1.0).sqrt().asin();
    Ok((deflection_angle(gamma, mach, beta)?, beta))
}

/// Weak-solution wave angle beta of the oblique shock deflecting a Mach `mach` stream
/// by `deflection` (rad, >= 0). [`GasError::ShockDetached`] beyond the maximum deflection.
pub fn oblique_shock_wave_angle(gamma: f64, mach: f64, deflection: f64) -> GasResult<f64> {
    let (theta_max, beta_max) = max_deflection(gamma, mach)?;
    RangeError::check("flow deflection, rad", deflection, 0.0, FRAC_PI_2)?;
    if deflection > theta_max {
        return Err(GasError::ShockDetached {
            mach,
            deflection,
            max_deflection: theta_max,
        });
    }
    let mach_angle = (1.0 / mach).asin();
    if deflection == 0.0 {
        return Ok(mach_angle);
    }
    let (g, m2) = (gamma, mach * mach);
    let tan_theta = deflection.tan();
    let a = 1.0 + 0.5 * (g - 1.0) * m2;
    let lambda2 =
        (m2 - 1.0).powi(2) - 3.0 * a * (1.0 + 0.5 * (g + 1.0) * m2) * tan_theta * tan_theta;
    let lambda = lambda2.max(0.0).sqrt();
    let chi = if lambda > 0.0 {
        ((m2 - 1.0).powi(3) - 9.0 * a * (a + 0.25 * (g + 1.0) * m2 * m2) * tan_theta * tan_theta)
            / lambda.powi(3)
    } else {
        1.0
    };
    // Weak root of the cubic (delta = 1 in Anderson's eq. 4.19).
    let angle = (4.0 * std::f64::consts::PI + chi.clamp(-1.0, 1.0).acos()) / 3.0;
    let tan_beta = (m2 - 1.0 + 2.0 * lambda * angle.cos()) / (3.0 * a * tan_theta);
    Ok(tan_beta.atan().clamp(mach_angle, beta_max))
}

/// Prandtl-Meyer angle nu(M), rad, for `mach` >= 1.
pub fn prandtl_meyer_angle(gamma: f64, mach: f64) -> GasResult<f64> {
    check_gamma(gamma)?;
    let mach = check_supersonic(mach)?;
    let k = ((gamma + 1.0) / (gamma - 1.0)).sqrt();
    let root = (mach * mach - 1.0).sqrt();
    Ok(k * (root / k).atan() - root.atan())
}

/// Mach number with Prandtl-Meyer angle `angle` (rad), by safeguarded Newton iteration.
pub fn mach_from_prandtl_meyer_angle(gamma: f64, angle: f64) -> GasResult<f64> {
    let largest = prandtl_meyer_angle(gamma, MAX_MACH)?;
    RangeError::check("Prandtl-Meyer angle, rad", angle, 0.0, largest)?;
    newton_increasing(
        "Mach number from Prandtl-Meyer angle",
        |mach| {
            let m2 = mach * mach;
            let slope = (m2 - 1.0).max(0.0).sqrt() / (mach * (1.0 + 0.5 * (gamma - 1.0) * m2));
            // Range already checked: the evaluation cannot fail.
            let nu = prandtl_meyer_angle(gamma, mach).unwrap_or(f64::NAN);
            (nu - angle, slope)
        },
        1.0,
        MAX_MACH,
        1.0 + 1.5 * angle.powf(2.0 / 3.0),
    )
}

/// Rayleigh-flow ratios to the sonic (thermally choked) state at the same mass flux
/// and impulse.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RayleighRatios {
    /// Total temperature ratio Tt/Tt*.
    pub total_temperature_ratio: f64,
    /// Static temperature ratio T/T*.
    pub temperature_ratio: f64,
    /// Static pressure ratio p/p*.
    pub pressure_ratio: f64,
    /// Total pressure ratio pt/pt*.
    pub total_pressure_ratio: f64,
    /// Velocity ratio V/V*.
    pub velocity_ratio: f64,
}

/// Rayleigh-flow ratios at Mach `mach` (> 0).
pub fn rayleigh(gamma: f64, mach: f64) -> GasResult<RayleighRatios> {
    check_gamma(gamma)?;
    check_mach(mach, f64::MIN_POSITIVE)?;
    let (g, m2) = (gamma, mach * mach);
    let impulse = 1.0 + g * m2;
    let pressure_ratio = (1.0 + g) / impulse;
    Ok(RayleighRatios {
        total_temperature_ratio: 2.0 * (g + 1.0) * m2 * (1.0 + 0.5 * (g - 1.0) * m2)
            / (impulse * impulse),
        temperature_ratio: m2 * pressure_ratio * pressure_ratio,
        pressure_ratio,
        total_pressure_ratio: pressure_ratio
            * ((2.0 + (g - 1.0) * m2) / (g + 1.0)).powf(g / (g - 1.0)),
        velocity_ratio: (1.0 + g) * m2 / impulse,
    })
}

/// Fanno-flow friction length and ratios to the sonic (friction-choked) state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FannoRatios {
    /// Friction parameter 4 f L*/D to reach Mach 1 (f: Fanning friction factor).
    pub friction_parameter: f64,
    /// Static temperature ratio T/T*.
    pub temperature_ratio: f64,
    /// Static pressure ratio p/p*.
    pub pressure_ratio: f64,
    /// Total pressure ratio pt/pt*.
    pub total_pressure_ratio: f64,
    /// Velocity ratio V/V*.
    pub velocity_ratio: f64,
}

/// Fanno-flow quantities at Mach `mach` (> 0).
pub fn fanno(gamma: f64, mach: f64) -> GasResult<FannoRatios> {
    check_gamma(gamma)?;
    check_mach(mach, f64::MIN_POSITIVE)?;
    let (g, m2) = (gamma, mach * mach);
    let stagnation = 2.0 + (g - 1.0) * m2;
    let temperature_ratio = (g + 1.0) / stagnation;
    Ok(FannoRatios {
        friction_parameter: (1.0 - m2) / (g * m2)
            + (g + 1.0) / (2.0 * g) * ((g + 1.0) * m2 / stagnation).ln(),
        temperature_ratio,
        pressure_ratio: temperature_ratio.sqrt() / mach,
        total_pressure_ratio: (stagnation / (g + 1.0)).powf(0.5 * (g + 1.0) / (g - 1.0)) / mach,
        velocity_ratio: mach * temperature_ratio.sqrt(),
    })
}

/// Mach number of the requested branch whose Rayleigh total temperature ratio
/// Tt/Tt* is `ratio` (in (0, 1]; the supersonic branch needs ratio > (g^2-1)/g^2).
pub fn mach_from_rayleigh_total_temperature_ratio(
    gamma: f64,
    ratio: f64,
    branch: FlowBranch,
) -> GasResult<f64> {
    check_gamma(gamma)?;
    let g = gamma;
    let supersonic_limit = (g * g - 1.0) / (g * g);
    let min = match branch {
        FlowBranch::Subsonic => f64::MIN_POSITIVE,
        FlowBranch::Supersonic => supersonic_limit,
    };
    RangeError::check("Rayleigh total temperature ratio Tt/Tt*", ratio, min, 1.0)?;
    // r (1 + g x)^2 = 2 (g+1) x (1 + (g-1) x / 2) in x = M^2; stable quadratic roots.
    let a = ratio * g * g - (g * g - 1.0);
    let b = 2.0 * (ratio * g - (g + 1.0));
    let c = ratio;
    let q = 0.5 * (-b + (b * b - 4.0 * a * c).max(0.0).sqrt());
    let m2 = match branch {
        FlowBranch::Subsonic => c / q,
        FlowBranch::Supersonic => q / a,
    };
    let mach = m2.sqrt();
    check_mach(mach, 0.0)
}

/// Mach number of the requested branch whose Fanno friction parameter 4fL*/D is
/// `friction_parameter` (>= 0; the supersonic branch is bounded by its M -> infinity limit).
pub fn mach_from_fanno_friction(
    gamma: f64,
    friction_parameter: f64,
    branch: FlowBranch,
) -> GasResult<f64> {
    check_gamma(gamma)?;
    let g = gamma;
    let slope = |mach: f64| {
        let m2 = mach * mach;
        4.0 * (m2 - 1.0) / (g * m2 * mach * (2.0 + (g - 1.0) * m2))
    };
    let value = |mach: f64| {
        fanno(g, mach)
            .map(|f| f.friction_parameter)
            .unwrap_or(f64::NAN)
    };
    match branch {
        FlowBranch::Subsonic => {
            let lowest_mach = 1e-6;
            RangeError::check(
                "friction parameter 4fL*/D",
                friction_parameter,
                0.0,
                value(lowest_mach),
            )?;
            // 4fL*/D decreases with M: iterate on its negative.
            newton_increasing(
                "Mach number from Fanno friction",
                |mach| (friction_parameter - value(mach), -slope(mach)),
                lowest_mach,
                1.0,
                0.5,
            )
        }
        FlowBranch::Supersonic => {
            RangeError::check(
                "friction parameter 4fL*/D",
                friction_parameter,
                0.0,
                value(MAX_MACH),
            )?;
            newton_increasing(
                "Mach number from Fanno friction",
                |mach| (value(mach) - friction_parameter, slope(mach)),
                1.0,
                MAX_MACH,
                2.0,
            )
        }
    }
}
