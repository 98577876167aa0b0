//! Gas property models: calorically perfect and thermally perfect ideal gases.
//!
//! Both obey p = rho R T. The calorically perfect gas has constant cp and gamma. The
//! thermally perfect gas has cp(T) of a frozen mixture of N2, O2, Ar, CO2 and H2O from
//! the NASA 7-coefficient polynomials of [`super::species`]: since mixture properties
//! are linear in the mass fractions, the mixture's mass-specific coefficients are
//! summed once when the mixture is built, and each property call is then a single
//! polynomial evaluation.
//!
//! Conventions (both models):
//! * enthalpy `h(T)` is the *sensible* enthalpy, J/kg, zero at 298.15 K for every
//!   species (heats of formation are left to the fuel's lower heating value, see
//!   [`super::burner`]);
//! * the entropy function `s0(T)` = integral of cp/T dT, J/(kg K), so that an isentropic
//!   change obeys `s0(T2) - s0(T1) = R ln(p2/p1)`. For the thermally perfect gas it is
//!   the mass-weighted standard-state (1 bar) entropy of the species without the
//!   mixing term; for the calorically perfect gas `cp ln(T/298.15)`. Only differences
//!   at fixed composition carry meaning.
//!
//! Range: the thermally perfect gas is valid from 180 K to 3000 K. Between 180 K and
//! the polynomials' 200 K limit it continues with cp held at cp(200 K) (h and s0
//! continuous), which for air is within 0.1 % of tabulated data; outside the range an
//! error is returned. Dissociation is not modelled: above about 2000 K at low pressure
//! (lower for rich products) equilibrium dissociation of CO2, H2O and O2 makes the
//! frozen composition inaccurate. The calorically perfect gas accepts 1 K to 10 000 K
//! (a guard against zero and infinity, not a physical limit).
//!
//! The high-range constants a6, a7 of each species are shifted by the (at most
//! 1e-6 relative) mismatch of the published fits at 1000 K so that h and s0 are exactly
//! continuous there; this keeps h(T) and s0(T) strictly increasing, which the inverses
//! rely on.

use super::error::{GasError, GasResult};
use super::solve::newton_with_exit;
use super::species::{
    Species, MID_TEMPERATURE, POLYNOMIAL_MIN_TEMPERATURE, UNIVERSAL_GAS_CONSTANT,
};
use crate::error::RangeError;
use serde::{Deserialize, Serialize};

/// Reference temperature of the sensible enthalpy, K.
pub const REFERENCE_TEMPERATURE: f64 = 298.15;
/// Lowest temperature of the thermally perfect gas, K.
pub const THERMALLY_PERFECT_MIN_TEMPERATURE: f64 = 120.0;
/// Highest temperature of the thermally perfect gas, K.
pub const THERMALLY_PERFECT_MAX_TEMPERATURE: f64 = 3000.0;
/// Temperature range accepted by the calorically perfect gas, K.
pub const CALORICALLY_PERFECT_TEMPERATURE_RANGE: (f64, f64) = (1.0, 10_000.0);

/// Relative Halley step that ends the inverses T(h), T(s0). Halley's method (Halley's
/// rational step, e.g. Press et al., *Numerical Recipes*, 3rd ed., section 9.4) has the
/// error after a step of relative size d of about |f'''/(6 f') - (f''/(2 f'))^2| T^2 d^3;
/// with |f''/f'| T at most 3 (cp'/cp < 1e-3/K up to 3000 K for h; 1 + T cp'/cp for s0) and
/// |f'''/f'| T^2 of the same order, that is under 10 d^3 = 1e-14 relative.
/// tests/gas_thermo.rs scans the range densely and asserts 1e-12.
const INVERSE_HALLEY_EXIT: f64 = 1e-5;

/// The slope that turns a Newton step into Halley's: x - f / (f' - f f'' / (2 f')).
/// The bracketed Newton kernel then takes cubically converging steps, keeping its
/// bisection safeguard. Far from the root (the correction over half the slope) the plain
/// Newton slope is kept, so a poor guess never turns into bisection steps.
#[inline]
fn halley_slope(value: f64, slope: f64, curvature: f64) -> f64 {
    let correction = value * curvature / (2.0 * slope);
    if correction.abs() < 0.5 * slope.abs() {
        slope - correction
    } else {
        slope
    }
}

/// Which gas model a [`Gas`] uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GasKind {
    /// Constant cp and gamma.
    CaloricallyPerfect,
    /// cp(T) from NASA polynomials, frozen composition.
    ThermallyPerfect,
}

/// Thermodynamic properties of one gas of fixed composition (air or frozen
/// combustion products at one fuel-air ratio). `Copy`, about 200 bytes; all property
/// calls are allocation-free.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Gas {
    thermo: Thermo,
    fuel_air_ratio: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
enum Thermo {
    CaloricallyPerfect(ConstantCp),
    ThermallyPerfect(Polynomials),
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct ConstantCp {
    cp: f64,
    gamma: f64,
    gas_constant: f64,
}

/// Mass-specific NASA coefficients of a mixture: a_i multiplied by R (J/(kg K)), a6
/// shifted to the sensible-enthalpy reference, plus the constant-cp extension below
/// 200 K and the property values at the range limits.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct Polynomials {
    gas_constant: f64,
    low: [f64; 7],
    high: [f64; 7],
    /// cp, h, s0 at 200 K, used by the constant-cp extension down to 180 K.
    floor: [f64; 3],
    /// h and s0 at 180 K and 3000 K: `[h_min, h_max, s0_min, s0_max]`.
    limits: [f64; 4],
}

/// cp, h and s0 at one temperature, plus dcp/dT (used by Newton iterations).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Props {
    pub cp: f64,
    pub h: f64,
    pub s0: f64,
    pub dcp_dt: f64,
}

fn cp_poly(a: &[f64; 7], t: f64) -> f64 {
    a[0] + t * (a[1] + t * (a[2] + t * (a[3] + t * a[4])))
}

fn dcp_poly(a: &[f64; 7], t: f64) -> f64 {
    a[1] + t * (2.0 * a[2] + t * (3.0 * a[3] + t * 4.0 * a[4]))
}

fn h_poly(a: &[f64; 7], t: f64) -> f64 {
    t * (a[0] + t * (0.5 * a[1] + t * (a[2] / 3.0 + t * (0.25 * a[3] + t * 0.2 * a[4])))) + a[5]
}

fn s0_poly(a: &[f64; 7], t: f64) -> f64 {
    a[0] * t.ln() + t * (a[1] + t * (0.5 * a[2] + t * (a[3] / 3.0 + t * 0.25 * a[4]))) + a[6]
}

impl Polynomials {
    /// Mixture of `moles` of each species (any normalisation).
    fn from_moles(moles: &[(Species, f64)]) -> Self {
        let mass: f64 = moles.iter().map(|(s, n)| n * s.molar_mass * 1e-3).sum();
        let mut low = [0.0; 7];
        let mut high = [0.0; 7];
        for (species, n) in moles {
            let scale = n * UNIVERSAL_GAS_CONSTANT / mass;
            let (species_low, species_high) = continuous_sensible(species);
            for i in 0..7 {
                low[i] += scale * species_low[i];
                high[i] += scale * species_high[i];
            }
        }
        let gas_constant =
            moles.iter().map(|(_, n)| n).sum::<f64>() * UNIVERSAL_GAS_CONSTANT / mass;
        let mut mixture = Self {
            gas_constant,
            low,
            high,
            floor: [0.0; 3],
            limits: [0.0; 4],
        };
        let t = POLYNOMIAL_MIN_TEMPERATURE;
        mixture.floor = [cp_poly(&low, t), h_poly(&low, t), s0_poly(&low, t)];
        let (t_min, t_max) = (
            THERMALLY_PERFECT_MIN_TEMPERATURE,
            THERMALLY_PERFECT_MAX_TEMPERATURE,
        );
        mixture.limits = [
            mixture.props(t_min).h,
            mixture.props(t_max).h,
            mixture.props(t_min).s0,
            mixture.props(t_max).s0,
        ];
        mixture
    }

    fn blend(&self, other: &Self, weight: f64) -> Self {
        let mix = |a: f64, b: f64| a + weight * (b - a);
        Self {
            gas_constant: mix(self.gas_constant, other.gas_constant),
            low: std::array::from_fn(|i| mix(self.low[i], other.low[i])),
            high: std::array::from_fn(|i| mix(self.high[i], other.high[i])),
            floor: std::array::from_fn(|i| mix(self.floor[i], other.floor[i])),
            limits: std::array::from_fn(|i| mix(self.limits[i], other.limits[i])),
        }
    }

    /// Properties at any T > 0: polynomials from 200 K up (the high range is used
    /// beyond its 6000 K limit only by solver probes, never for a returned result),
    /// constant cp below.
    #[inline]
    fn props(&self, t: f64) -> Props {
        if t < POLYNOMIAL_MIN_TEMPERATURE {
            let [cp, h, s0] = self.floor;
            return Props {
                cp,
                h: h + cp * (t - POLYNOMIAL_MIN_TEMPERATURE),
                s0: s0 + cp * (t / POLYNOMIAL_MIN_TEMPERATURE).ln(),
                dcp_dt: 0.0,
            };
        }
        let a = if t < MID_TEMPERATURE {
            &self.low
        } else {
            &self.high
        };
        Props {
            cp: cp_poly(a, t),
            h: h_poly(a, t),
            s0: s0_poly(a, t),
            dcp_dt: dcp_poly(a, t),
        }
    }

    /// h, cp and dcp/dT at any T > 0 (as [`Self::props`], without the logarithm of s0).
    #[inline]
    fn enthalpy_and_derivatives(&self, t: f64) -> (f64, f64, f64) {
        match self.coefficients(t) {
            Some(a) => (h_poly(a, t), cp_poly(a, t), dcp_poly(a, t)),
            None => (self.h(t), self.floor[0], 0.0),
        }
    }

    /// s0, cp and dcp/dT at any T > 0 (as [`Self::props`], without h).
    #[inline]
    fn entropy_function_and_derivatives(&self, t: f64) -> (f64, f64, f64) {
        match self.coefficients(t) {
            Some(a) => (s0_poly(a, t), cp_poly(a, t), dcp_poly(a, t)),
            None => (self.s0(t), self.floor[0], 0.0),
        }
    }

    #[inline]
    fn coefficients(&self, t: f64) -> Option<&[f64; 7]> {
        if t < POLYNOMIAL_MIN_TEMPERATURE {
            None
        } else if t < MID_TEMPERATURE {
            Some(&self.low)
        } else {
            Some(&self.high)
        }
    }

    #[inline]
    fn cp(&self, t: f64) -> f64 {
        self.coefficients(t)
            .map_or(self.floor[0], |a| cp_poly(a, t))
    }

    #[inline]
    fn h(&self, t: f64) -> f64 {
        match self.coefficients(t) {
            Some(a) => h_poly(a, t),
            None => self.floor[1] + self.floor[0] * (t - POLYNOMIAL_MIN_TEMPERATURE),
        }
    }

    #[inline]
    fn s0(&self, t: f64) -> f64 {
        match self.coefficients(t) {
            Some(a) => s0_poly(a, t),
            None => self.floor[2] + self.floor[0] * (t / POLYNOMIAL_MIN_TEMPERATURE).ln(),
        }
    }

    /// Initial temperature for the inverses: the constant-cp estimate with cp taken
    /// at the midpoint of the reference and the estimate itself (one fixed-point step).
    #[inline]
    fn guess_from_enthalpy(&self, h: f64) -> f64 {
        let first = REFERENCE_TEMPERATURE + h / self.cp(REFERENCE_TEMPERATURE);
        let mid = 0.5 * (REFERENCE_TEMPERATURE + first.clamp(1.0, 6000.0));
        REFERENCE_TEMPERATURE + h / self.cp(mid)
    }
}

/// A species' coefficients with a6 shifted so that h(298.15 K) = 0 and the high-range
/// a6, a7 shifted so that h and s0 are continuous at 1000 K.
fn continuous_sensible(species: &Species) -> ([f64; 7], [f64; 7]) {
    let mut low = species.low;
    let mut high = species.high;
    low[5] -= h_poly(&low, REFERENCE_TEMPERATURE);
    let t = MID_TEMPERATURE;
    high[5] += h_poly(&low, t) - h_poly(&high, t);
    high[6] += s0_poly(&low, t) - s0_poly(&high, t);
    (low, high)
}

impl Gas {
    /// Calorically perfect gas with constant `cp` (J/(kg K)) and `gamma`; R = cp (gamma-1)/gamma.
    pub fn calorically_perfect(cp: f64, gamma: f64) -> GasResult<Gas> {
        RangeError::check("cp, J/(kg K)", cp, 1.0, 1e6)?;
        RangeError::check(
            "ratio of specific heats gamma",
            gamma,
            1.0 + 1e-6,
            5.0 / 3.0,
        )?;
        Ok(Gas {
            thermo: Thermo::CaloricallyPerfect(ConstantCp {
                cp,
                gamma,
                gas_constant: cp * (gamma - 1.0) / gamma,
            }),
            fuel_air_ratio: 0.0,
        })
    }

    /// Calorically perfect air: cp = 1004.5 J/(kg K), gamma = 1.4 (so R = 287.0 J/(kg K)),
    /// the usual textbook values (e.g. Mattingly, *Elements of Propulsion*, 2006).
    pub fn calorically_perfect_air() -> Gas {
        Gas {
            thermo: Thermo::CaloricallyPerfect(ConstantCp {
                cp: 1004.5,
                gamma: 1.4,
                gas_constant: 1004.5 * 0.4 / 1.4,
            }),
            fuel_air_ratio: 0.0,
        }
    }

    /// Thermally perfect dry air (US 1976 composition, see [`super::species`]).
    pub fn thermally_perfect_air() -> Gas {
        Gas::from_moles(&super::species::dry_air_mole_fractions(), 0.0)
    }

    /// Thermally perfect frozen mixture of the given species amounts (mol, any
    /// normalisation), labelled with its fuel-air ratio.
    pub(crate) fn from_moles(moles: &[(Species, f64)], fuel_air_ratio: f64) -> Gas {
        Gas {
            thermo: Thermo::ThermallyPerfect(Polynomials::from_moles(moles)),
            fuel_air_ratio,
        }
    }

    /// Mass-weighted blend `(1 - weight) self + weight other` (mass fraction `weight`
    /// of `other`), labelled with `fuel_air_ratio`. Both must be of the same kind;
    /// for calorically perfect gases `self` is returned relabelled.
    pub(crate) fn blend(&self, other: &Gas, weight: f64, fuel_air_ratio: f64) -> Gas {
        let thermo = match (&self.thermo, &other.thermo) {
            (Thermo::ThermallyPerfect(a), Thermo::ThermallyPerfect(b)) => {
                Thermo::ThermallyPerfect(a.blend(b, weight))
            }
            _ => self.thermo,
        };
        Gas {
            thermo,
            fuel_air_ratio,
        }
    }

    /// Which model this gas uses.
    pub fn kind(&self) -> GasKind {
        match self.thermo {
            Thermo::CaloricallyPerfect(_) => GasKind::CaloricallyPerfect,
            Thermo::ThermallyPerfect(_) => GasKind::ThermallyPerfect,
        }
    }

    /// The constant gamma of a calorically perfect gas, `None` for a thermally perfect one.
    pub fn constant_gamma(&self) -> Option<f64> {
        match self.thermo {
            Thermo::CaloricallyPerfect(c) => Some(c.gamma),
            Thermo::ThermallyPerfect(_) => None,
        }
    }

    /// Fuel-air ratio (kg fuel per kg air) of the products this gas represents; 0 for air.
    pub fn fuel_air_ratio(&self) -> f64 {
        self.fuel_air_ratio
    }

    /// Specific gas constant R, J/(kg K).
    pub fn gas_constant(&self) -> f64 {
        match &self.thermo {
            Thermo::CaloricallyPerfect(c) => c.gas_constant,
            Thermo::ThermallyPerfect(p) => p.gas_constant,
        }
    }

    /// Valid temperature range `(min, max)`, K.
    pub fn temperature_range(&self) -> (f64, f64) {
        match self.thermo {
            Thermo::CaloricallyPerfect(_) => CALORICALLY_PERFECT_TEMPERATURE_RANGE,
            Thermo::ThermallyPerfect(_) => (
                THERMALLY_PERFECT_MIN_TEMPERATURE,
                THERMALLY_PERFECT_MAX_TEMPERATURE,
            ),
        }
    }

    /// Checks a temperature against the valid range; `quantity` names it in the error.
    pub fn check_temperature(&self, quantity: &'static str, t: f64) -> GasResult<f64> {
        let (min, max) = self.temperature_range();
        Ok(RangeError::check(quantity, t, min, max)?)
    }

    /// Specific heat at constant pressure cp(T), J/(kg K).
    #[inline]
    pub fn cp(&self, t: f64) -> GasResult<f64> {
        self.check_temperature("temperature, K", t)?;
        Ok(self.cp_unchecked(t))
    }

    /// Sensible enthalpy h(T) relative to 298.15 K, J/kg.
    #[inline]
    pub fn enthalpy(&self, t: f64) -> GasResult<f64> {
        self.check_temperature("temperature, K", t)?;
        Ok(self.h_unchecked(t))
    }

    /// Ratio of specific heats gamma(T) = cp/(cp - R).
    #[inline]
    pub fn gamma(&self, t: f64) -> GasResult<f64> {
        let cp = self.cp(t)?;
        Ok(cp / (cp - self.gas_constant()))
    }

    /// Entropy function s0(T) = integral of cp/T dT, J/(kg K) (see the module notes).
    #[inline]
    pub fn entropy_function(&self, t: f64) -> GasResult<f64> {
        self.check_temperature("temperature, K", t)?;
        Ok(self.s0_unchecked(t))
    }

    /// Speed of sound sqrt(gamma R T), m/s.
    pub fn speed_of_sound(&self, t: f64) -> GasResult<f64> {
        Ok((self.gamma(t)? * self.gas_constant() * t).sqrt())
    }

    /// Temperature with sensible enthalpy `h` (J/kg), by safeguarded Halley iteration.
    pub fn temperature_from_enthalpy(&self, h: f64) -> GasResult<f64> {
        match &self.thermo {
            Thermo::CaloricallyPerfect(c) => {
                let t = REFERENCE_TEMPERATURE + h / c.cp;
                self.check_temperature("temperature from enthalpy, K", t)
                    .map_err(|_| self.enthalpy_range_error(h))
            }
            Thermo::ThermallyPerfect(p) => {
                let [h_min, h_max, _, _] = p.limits;
                let (lo, hi) = self.temperature_range();
                // A blend's stored limits can differ from its polynomials' by rounding.
                let inside = |low: f64, high: f64| h >= low && h <= high;
                if !(inside(h_min, h_max) || inside(p.h(lo), p.h(hi))) {
                    return Err(self.enthalpy_range_error(h));
                }
                newton_with_exit(
                    "temperature from enthalpy",
                    |t| {
                        let (value, cp, dcp_dt) = p.enthalpy_and_derivatives(t);
                        let residual = value - h;
                        (residual, halley_slope(residual, cp, dcp_dt))
                    },
                    lo,
                    hi,
                    p.guess_from_enthalpy(h),
                    INVERSE_HALLEY_EXIT,
                )
            }
        }
    }

    fn enthalpy_range_error(&self, h: f64) -> GasError {
        let (lo, hi) = self.temperature_range();
        GasError::OutOfRange(RangeError {
            quantity: "sensible enthalpy, J/kg",
            value: h,
            min: self.h_unchecked(lo),
            max: self.h_unchecked(hi),
        })
    }

    /// Temperature with entropy function `s0` (J/(kg K)), by safeguarded Halley iteration.
    pub fn temperature_from_entropy_function(&self, s0: f64) -> GasResult<f64> {
        let (lo, hi) = self.temperature_range();
        let range_error = || {
            GasError::OutOfRange(RangeError {
                quantity: "entropy function, J/(kg K)",
                value: s0,
                min: self.s0_unchecked(lo),
                max: self.s0_unchecked(hi),
            })
        };
        match &self.thermo {
            Thermo::CaloricallyPerfect(c) => {
                let t = REFERENCE_TEMPERATURE * (s0 / c.cp).exp();
                self.check_temperature("temperature", t)
                    .map_err(|_| range_error())
            }
            Thermo::ThermallyPerfect(p) => {
                let [_, _, s_min, s_max] = p.limits;
                let inside = |low: f64, high: f64| s0 >= low && s0 <= high;
                if !(inside(s_min, s_max) || inside(p.s0(lo), p.s0(hi))) {
                    return Err(range_error());
                }
                // Constant-cp estimate from the lower limit, refined by Halley steps.
                let cp_guess = p.cp(600.0);
                let guess = lo * ((s0 - s_min) / cp_guess).exp();
                newton_with_exit(
                    "temperature from entropy function",
                    |t| {
                        let (value, cp, dcp_dt) = p.entropy_function_and_derivatives(t);
                        let residual = value - s0;
                        let slope = cp / t;
                        (
                            residual,
                            halley_slope(residual, slope, (dcp_dt - slope) / t),
                        )
                    },
                    lo,
                    hi,
                    guess,
                    INVERSE_HALLEY_EXIT,
                )
            }
        }
    }

    /// Temperature reached isentropically from `t1` when the pressure changes by the
    /// factor `pressure_ratio = p2/p1`: s0(T2) = s0(T1) + R ln(p2/p1).
    pub fn isentropic_temperature(&self, t1: f64, pressure_ratio: f64) -> GasResult<f64> {
        RangeError::check_positive("pressure ratio", pressure_ratio)?;
        let s1 = self.entropy_function(t1)?;
        self.temperature_from_entropy_function(s1 + self.gas_constant() * pressure_ratio.ln())
    }

    /// Pressure ratio p2/p1 of the isentropic change from `t1` to `t2`.
    pub fn isentropic_pressure_ratio(&self, t1: f64, t2: f64) -> GasResult<f64> {
        let ds0 = self.entropy_function(t2)? - self.entropy_function(t1)?;
        Ok((ds0 / self.gas_constant()).exp())
    }

    // Unchecked evaluations for T > 0, used inside solvers whose final results are
    // range-checked by the caller.

    #[inline]
    pub(crate) fn cp_unchecked(&self, t: f64) -> f64 {
        match &self.thermo {
            Thermo::CaloricallyPerfect(c) => c.cp,
            Thermo::ThermallyPerfect(p) => p.cp(t),
        }
    }

    #[inline]
    pub(crate) fn h_unchecked(&self, t: f64) -> f64 {
        match &self.thermo {
            Thermo::CaloricallyPerfect(c) => c.cp * (t - REFERENCE_TEMPERATURE),
            Thermo::ThermallyPerfect(p) => p.h(t),
        }
    }

    #[inline]
    pub(crate) fn s0_unchecked(&self, t: f64) -> f64 {
        match &self.thermo {
            Thermo::CaloricallyPerfect(c) => c.cp * (t / REFERENCE_TEMPERATURE).ln(),
            Thermo::ThermallyPerfect(p) => p.s0(t),
        }
    }

    /// h, cp and dcp/dT at T > 0: [`Self::props_unchecked`] without s0 (and its logarithm).
    #[inline]
    pub(crate) fn enthalpy_and_derivatives_unchecked(&self, t: f64) -> (f64, f64, f64) {
        match &self.thermo {
            Thermo::CaloricallyPerfect(c) => (c.cp * (t - REFERENCE_TEMPERATURE), c.cp, 0.0),
            Thermo::ThermallyPerfect(p) => p.enthalpy_and_derivatives(t),
        }
    }

    #[inline]
    pub(crate) fn props_unchecked(&self, t: f64) -> Props {
        match &self.thermo {
            Thermo::CaloricallyPerfect(c) => Props {
                cp: c.cp,
                h: c.cp * (t - REFERENCE_TEMPERATURE),
                s0: c.cp * (t / REFERENCE_TEMPERATURE).ln(),
                dcp_dt: 0.0,
            },
            Thermo::ThermallyPerfect(p) => p.props(t),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gas::species::{AR, CO2, H2O, N2, O2};

    /// Relative jumps of h and s0 of the published fits at 1000 K (removed by
    /// `continuous_sensible`).
    fn mid_range_mismatch(species: &Species) -> (f64, f64) {
        let t = MID_TEMPERATURE;
        let (low, high) = (&species.low, &species.high);
        (
            (h_poly(low, t) - h_poly(high, t)) / h_poly(low, t),
            (s0_poly(low, t) - s0_poly(high, t)) / s0_poly(low, t),
        )
    }

    #[test]
    fn published_fits_are_continuous_at_1000_k_to_1e6() {
        // Size of the correction made by `continuous_sensible` (documented as <= 1e-6).
        for species in [N2, O2, AR, CO2, H2O] {
            let (dh, ds) = mid_range_mismatch(&species);
            assert!(
                dh.abs() < 1e-6 && ds.abs() < 1e-6,
                "{}: {dh} {ds}",
                species.name
            );
        }
    }

    #[test]
    fn extension_below_200_k_is_continuous() {
        let air = Gas::thermally_perfect_air();
        // Across 2e-9 K the smooth change is cp * 2e-9 in h and cp/T * 2e-9 in s0.
        let below = 200.0 - 1e-9;
        let above = 200.0 + 1e-9;
        assert!((air.h_unchecked(below) - air.h_unchecked(above)).abs() < 1e-5);
        assert!((air.s0_unchecked(below) - air.s0_unchecked(above)).abs() < 2e-8);
    }
}
