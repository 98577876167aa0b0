//! U.S. Standard Atmosphere 1976 below 86 km geometric altitude.
//!
//! Source: COESA, *U.S. Standard Atmosphere, 1976*, NOAA-S/T 76-1562 (NASA-TM-X-74335),
//! U.S. Government Printing Office, Washington D.C., October 1976, Part 1. Equation and table
//! numbers below are the standard's own:
//!
//! * geopotential altitude from geometric altitude, eq. (18): `H = r0 Z / (r0 + Z)`, and its
//!   inverse, eq. (19): `Z = r0 H / (r0 - H)`;
//! * molecular-scale temperature, eq. (23) with the seven layers of Table 4:
//!   `T_M = T_M,b + L_M,b (H - H_b)`;
//! * hydrostatic pressure, eq. (33a) for `L_M,b != 0`:
//!   `P = P_b [T_M,b / T_M]^(g0' M0 / (R* L_M,b))`, and eq. (33b) for `L_M,b = 0`:
//!   `P = P_b exp(-g0' M0 (H - H_b) / (R* T_M,b))`;
//! * kinetic temperature `T = T_M M / M0`, with the mean-molecular-weight ratio `M / M0` of
//!   Table 8 (1 below 80 km, tabulated every 0.5 km from 80 to 86 km; linearly interpolated
//!   here between its rows). The printed Table I temperature column between 80 and 86 km
//!   carries T_M instead (188.893 K at 85 km against a kinetic 188.835 K); this module returns
//!   the kinetic temperature, which meets the printed 186.87 K at 86 km;
//! * density, eq. (42): `rho = P M0 / (R* T_M)`;
//! * speed of sound, eq. (50): `C_s = sqrt(gamma R* T_M / M0)` with `gamma = 1.40`;
//! * dynamic viscosity, eq. (51), Sutherland's law: `mu = beta T^(3/2) / (T + S)` with
//!   `beta = 1.458e-6 kg/(s m K^1/2)` and `S = 110.4 K`.
//!
//! Constants are those of Table 2 and the Part 1 text: `R* = 8314.32 J/(kmol K)`,
//! `M0 = 28.9644 kg/kmol`, `g0 = g0' = 9.80665 m/s^2`, `r0 = 6 356 766 m`, `P0 = 101 325 Pa`,
//! `T0 = 288.15 K`.
//!
//! Valid range: geometric altitude -5 km to 86 km (the standard defines layer 0 down to
//! -5 km), i.e. geopotential altitude `H(-5 km)` to `H(86 km)`.
//!
//! Off-standard days use the usual temperature-offset ("delta ISA") convention: the kinetic
//! temperature is `T_std(H) + dT`, the pressure stays the standard pressure at that altitude,
//! and density and speed of sound follow from the offset temperature through the same
//! eqs. (42) and (50) (with `T_M = T M0 / M`); viscosity uses the offset temperature.
//!
//! Constant dynamic-pressure path ([`constant_q_point`]): the altitude where
//! `q = gamma p M^2 / 2` has a given value, by Newton steps on `ln p` with the hydrostatic
//! `dp/dh = -p / H_p`, `H_p = R T_std / g(Z)`, `g(Z) = g0 (r0 / (r0 + Z))^2`
//! ([`gravity`], the inverse-square law behind eq. (17)); the density scale height there
//! follows from `rho = p / (R T)`: `1/H_rho = 1/H_p + (dT/dZ) / T`.

use thiserror::Error;

use crate::error::RangeError;

/// Universal gas constant R* [J/(kmol K)] (the standard's value, Part 1 text, p. 3).
pub const UNIVERSAL_GAS_CONSTANT: f64 = 8314.32;
/// Sea-level mean molecular weight of air M0 [kg/kmol].
pub const SEA_LEVEL_MOLECULAR_WEIGHT: f64 = 28.9644;
/// Standard gravity g0 [m/s^2]; also g0' [m^2/(s^2 m')], which defines the geopotential metre.
pub const STANDARD_GRAVITY: f64 = 9.80665;
/// Effective Earth radius r0 [m] used for the geometric/geopotential conversion.
pub const EARTH_RADIUS: f64 = 6_356_766.0;
/// Sea-level pressure P0 [Pa].
pub const SEA_LEVEL_PRESSURE: f64 = 101_325.0;
/// Sea-level temperature T0 [K].
pub const SEA_LEVEL_TEMPERATURE: f64 = 288.15;
/// Specific gas constant of air R*/M0 [J/(kg K)].
pub const AIR_GAS_CONSTANT: f64 = UNIVERSAL_GAS_CONSTANT / SEA_LEVEL_MOLECULAR_WEIGHT;
/// Ratio of specific heats of air used for the speed of sound.
pub const HEAT_CAPACITY_RATIO: f64 = 1.40;
/// Sutherland coefficient beta [kg/(s m K^1/2)].
pub const SUTHERLAND_COEFFICIENT: f64 = 1.458e-6;
/// Sutherland constant S [K].
pub const SUTHERLAND_TEMPERATURE: f64 = 110.4;

/// Lowest geometric altitude of the standard [m].
pub const GEOMETRIC_ALTITUDE_MIN: f64 = -5_000.0;
/// Highest geometric altitude handled here [m]; above it the standard's upper model starts.
pub const GEOMETRIC_ALTITUDE_MAX: f64 = 86_000.0;
/// Geopotential altitude of [`GEOMETRIC_ALTITUDE_MIN`] [m'].
pub const GEOPOTENTIAL_ALTITUDE_MIN: f64 =
    EARTH_RADIUS * GEOMETRIC_ALTITUDE_MIN / (EARTH_RADIUS + GEOMETRIC_ALTITUDE_MIN);
/// Geopotential altitude of [`GEOMETRIC_ALTITUDE_MAX`] [m'] (84 852.05 m').
pub const GEOPOTENTIAL_ALTITUDE_MAX: f64 =
    EARTH_RADIUS * GEOMETRIC_ALTITUDE_MAX / (EARTH_RADIUS + GEOMETRIC_ALTITUDE_MAX);
/// Largest accepted magnitude of the temperature offset [K].
pub const TEMPERATURE_OFFSET_LIMIT: f64 = 100.0;
/// Lowest accepted offset temperature [K]; colder air is outside what this model represents.
pub const MINIMUM_TEMPERATURE: f64 = 100.0;

/// `g0' M0 / R*` [K/m'], the factor shared by both hydrostatic pressure laws.
const HYDROSTATIC_CONSTANT: f64 =
    STANDARD_GRAVITY * SEA_LEVEL_MOLECULAR_WEIGHT / UNIVERSAL_GAS_CONSTANT;

/// One layer of Table 4: linear molecular-scale temperature in geopotential altitude.
#[derive(Debug, Clone, Copy)]
struct Layer {
    /// H_b [m'].
    base_altitude: f64,
    /// T_M,b [K].
    base_temperature: f64,
    /// L_M,b [K/m'].
    lapse_rate: f64,
    /// P_b [Pa]: eq. (33a)/(33b) carried from P0 through the layers below, evaluated once in
    /// 40-digit arithmetic and rounded to f64 (the unit test `base_pressures_follow_from_sea_level`
    /// re-derives them).
    base_pressure: f64,
}

impl Layer {
    /// Pressure [Pa] and molecular-scale temperature [K] at geopotential altitude `h` [m'].
    fn pressure_and_temperature(&self, h: f64) -> (f64, f64) {
        let height_above_base = h - self.base_altitude;
        let temperature = self.base_temperature + self.lapse_rate * height_above_base;
        let pressure = if self.lapse_rate == 0.0 {
            self.base_pressure
                * (-HYDROSTATIC_CONSTANT * height_above_base / self.base_temperature).exp()
        } else {
            self.base_pressure
                * (self.base_temperature / temperature).powf(HYDROSTATIC_CONSTANT / self.lapse_rate)
        };
        (pressure, temperature)
    }
}

/// Table 4 of the standard, with the base pressures that follow from it.
const LAYERS: [Layer; 7] = [
    Layer {
        base_altitude: 0.0,
        base_temperature: 288.15,
        lapse_rate: -6.5e-3,
        base_pressure: 101_325.0,
    },
    Layer {
        base_altitude: 11_000.0,
        base_temperature: 216.65,
        lapse_rate: 0.0,
        base_pressure: 22_632.063_973_462_93,
    },
    Layer {
        base_altitude: 20_000.0,
        base_temperature: 216.65,
        lapse_rate: 1.0e-3,
        base_pressure: 5_474.888_669_677_78,
    },
    Layer {
        base_altitude: 32_000.0,
        base_temperature: 228.65,
        lapse_rate: 2.8e-3,
        base_pressure: 868.018_684_755_227_4,
    },
    Layer {
        base_altitude: 47_000.0,
        base_temperature: 270.65,
        lapse_rate: 0.0,
        base_pressure: 110.906_305_554_965_88,
    },
    Layer {
        base_altitude: 51_000.0,
        base_temperature: 270.65,
        lapse_rate: -2.8e-3,
        base_pressure: 66.938_873_118_687_27,
    },
    Layer {
        base_altitude: 71_000.0,
        base_temperature: 214.65,
        lapse_rate: -2.0e-3,
        base_pressure: 3.956_420_428_040_728_7,
    },
];

/// Geometric altitude of the first row of Table 8 [m].
const MOLECULAR_WEIGHT_TABLE_START: f64 = 80_000.0;
/// Row spacing of Table 8 [m].
const MOLECULAR_WEIGHT_TABLE_STEP: f64 = 500.0;
/// Table 8: M/M0 at geometric altitudes 80.0, 80.5, ..., 86.0 km.
const MOLECULAR_WEIGHT_RATIO: [f64; 13] = [
    1.000000, 0.999996, 0.999989, 0.999971, 0.999941, 0.999909, 0.999870, 0.999829, 0.999786,
    0.999741, 0.999694, 0.999641, 0.999579,
];

/// The quantity of a geometric altitude out of range.
pub const GEOMETRIC_ALTITUDE: &str = "geometric altitude of the U.S. Standard Atmosphere 1976, m";
/// The quantity of a geopotential altitude out of range.
pub const GEOPOTENTIAL_ALTITUDE: &str =
    "geopotential altitude of the U.S. Standard Atmosphere 1976, m'";
/// The quantity of a temperature offset out of range.
pub const TEMPERATURE_OFFSET: &str = "temperature offset from the standard day, K";

/// Why an atmosphere state could not be computed.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum AtmosphereError {
    /// The geometric or geopotential altitude is outside the range covered here, or the
    /// temperature offset outside the accepted band.
    #[error(transparent)]
    OutOfRange(#[from] RangeError),
    /// The offset would make the air colder than this model represents.
    #[error(
        "temperature {value} K (standard {standard} K plus offset {offset} K) is below the \
         valid minimum {min} K"
    )]
    TemperatureBelowMinimum {
        value: f64,
        standard: f64,
        offset: f64,
        min: f64,
    },
}

/// Free-stream (station 0) air properties at one altitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AtmosphereState {
    /// Geometric altitude Z [m].
    pub geometric_altitude: f64,
    /// Geopotential altitude H [m'].
    pub geopotential_altitude: f64,
    /// Kinetic temperature including the offset [K].
    pub temperature: f64,
    /// Static pressure [Pa].
    pub pressure: f64,
    /// Density [kg/m^3].
    pub density: f64,
    /// Speed of sound [m/s].
    pub speed_of_sound: f64,
    /// Dynamic viscosity [Pa s].
    pub dynamic_viscosity: f64,
}

impl AtmosphereState {
    /// Kinematic viscosity mu / rho [m^2/s].
    pub fn kinematic_viscosity(&self) -> f64 {
        self.dynamic_viscosity / self.density
    }
}

/// Atmosphere at geometric altitude `geometric_altitude` [m] with the temperature offset
/// `temperature_offset` [K] (0 for the standard day).
pub fn at_geometric_altitude(
    geometric_altitude: f64,
    temperature_offset: f64,
) -> Result<AtmosphereState, AtmosphereError> {
    RangeError::check(
        GEOMETRIC_ALTITUDE,
        geometric_altitude,
        GEOMETRIC_ALTITUDE_MIN,
        GEOMETRIC_ALTITUDE_MAX,
    )?;
    let geopotential_altitude =
        EARTH_RADIUS * geometric_altitude / (EARTH_RADIUS + geometric_altitude);
    state(
        geometric_altitude,
        geopotential_altitude,
        temperature_offset,
    )
}

/// Atmosphere at geopotential altitude `geopotential_altitude` [m'] with the temperature
/// offset `temperature_offset` [K] (0 for the standard day).
pub fn at_geopotential_altitude(
    geopotential_altitude: f64,
    temperature_offset: f64,
) -> Result<AtmosphereState, AtmosphereError> {
    RangeError::check(
        GEOPOTENTIAL_ALTITUDE,
        geopotential_altitude,
        GEOPOTENTIAL_ALTITUDE_MIN,
        GEOPOTENTIAL_ALTITUDE_MAX,
    )?;
    let geometric_altitude =
        EARTH_RADIUS * geopotential_altitude / (EARTH_RADIUS - geopotential_altitude);
    state(
        geometric_altitude,
        geopotential_altitude,
        temperature_offset,
    )
}

/// Shared evaluation once both altitudes are known to be in range.
fn state(
    geometric_altitude: f64,
    geopotential_altitude: f64,
    temperature_offset: f64,
) -> Result<AtmosphereState, AtmosphereError> {
    RangeError::check(
        TEMPERATURE_OFFSET,
        temperature_offset,
        -TEMPERATURE_OFFSET_LIMIT,
        TEMPERATURE_OFFSET_LIMIT,
    )?;
    // Layer 0 also covers negative altitudes, so the layer is the count of higher bases passed.
    let layer_index = LAYERS[1..]
        .iter()
        .filter(|layer| geopotential_altitude >= layer.base_altitude)
        .count();
    let (pressure, standard_molecular_temperature) =
        LAYERS[layer_index].pressure_and_temperature(geopotential_altitude);
    let molecular_weight_ratio = molecular_weight_ratio(geometric_altitude);
    let standard_temperature = standard_molecular_temperature * molecular_weight_ratio;
    let temperature = standard_temperature + temperature_offset;
    if temperature < MINIMUM_TEMPERATURE {
        return Err(AtmosphereError::TemperatureBelowMinimum {
            value: temperature,
            standard: standard_temperature,
            offset: temperature_offset,
            min: MINIMUM_TEMPERATURE,
        });
    }
    let molecular_temperature = temperature / molecular_weight_ratio;
    Ok(AtmosphereState {
        geometric_altitude,
        geopotential_altitude,
        temperature,
        pressure,
        density: pressure / (AIR_GAS_CONSTANT * molecular_temperature),
        speed_of_sound: (HEAT_CAPACITY_RATIO * AIR_GAS_CONSTANT * molecular_temperature).sqrt(),
        dynamic_viscosity: SUTHERLAND_COEFFICIENT * temperature * temperature.sqrt()
            / (temperature + SUTHERLAND_TEMPERATURE),
    })
}

/// Acceleration of gravity at geometric altitude `geometric_altitude` [m], m/s^2.
pub fn gravity(geometric_altitude: f64) -> f64 {
    let ratio = EARTH_RADIUS / (EARTH_RADIUS + geometric_altitude);
    STANDARD_GRAVITY * ratio * ratio
}

/// A point of a constant-dynamic-pressure path.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConstantQPoint {
    /// Geometric altitude where q has the wanted value at the Mach number [m].
    pub altitude: f64,
    /// Density scale height there, -rho/(d rho/dZ) [m]: moving along the path at speed V,
    /// dZ/dt = 2 H_rho (dV/dt)/V keeps rho V^2/2 constant.
    pub density_scale_height: f64,
}

/// The geometric altitude where the dynamic pressure at `mach` is `dynamic_pressure` [Pa]
/// on a day `delta_isa` [K] off standard, clamped to the atmosphere's range (with a zero
/// scale height at the clamps), by Newton steps on ln p from `guess` [m] (module notes).
pub fn constant_q_point(
    dynamic_pressure: f64,
    mach: f64,
    delta_isa: f64,
    guess: f64,
) -> Result<ConstantQPoint, AtmosphereError> {
    let standard_day =
        |altitude: f64| at_geometric_altitude(altitude, 0.0).map(|s| (s.pressure, s.temperature));
    let pressure_scale_height = |altitude: f64, standard_temperature: f64| {
        AIR_GAS_CONSTANT * standard_temperature / gravity(altitude)
    };
    let mach = mach.max(1e-3);
    let target = 2.0 * dynamic_pressure / (HEAT_CAPACITY_RATIO * mach * mach);
    for (bound, beyond) in [
        (
            GEOMETRIC_ALTITUDE_MIN,
            target >= standard_day(GEOMETRIC_ALTITUDE_MIN)?.0,
        ),
        (
            GEOMETRIC_ALTITUDE_MAX,
            target <= standard_day(GEOMETRIC_ALTITUDE_MAX)?.0,
        ),
    ] {
        if beyond {
            return Ok(ConstantQPoint {
                altitude: bound,
                density_scale_height: 0.0,
            });
        }
    }
    let mut altitude = guess.clamp(GEOMETRIC_ALTITUDE_MIN, GEOMETRIC_ALTITUDE_MAX);
    // Exact in one step in the isothermal layers; a few steps in the others.
    for _ in 0..30 {
        let (pressure, temperature) = standard_day(altitude)?;
        let step = pressure_scale_height(altitude, temperature) * (pressure / target).ln();
        altitude = (altitude + step).clamp(GEOMETRIC_ALTITUDE_MIN, GEOMETRIC_ALTITUDE_MAX);
        if step.abs() < 1e-4 {
            break;
        }
    }
    let (_, temperature) = standard_day(altitude)?;
    let delta = if altitude + 10.0 <= GEOMETRIC_ALTITUDE_MAX {
        10.0
    } else {
        -10.0
    };
    let lapse = (standard_day(altitude + delta)?.1 - temperature) / delta;
    let inverse =
        1.0 / pressure_scale_height(altitude, temperature) + lapse / (temperature + delta_isa);
    Ok(ConstantQPoint {
        altitude,
        density_scale_height: 1.0 / inverse,
    })
}

/// M/M0 at geometric altitude `geometric_altitude` [m], linear between the rows of Table 8.
fn molecular_weight_ratio(geometric_altitude: f64) -> f64 {
    if geometric_altitude <= MOLECULAR_WEIGHT_TABLE_START {
        return 1.0;
    }
    let last_row = MOLECULAR_WEIGHT_RATIO.len() - 1;
    // The clamp absorbs rounding of the geopotential-to-geometric conversion at 86 km.
    let position = ((geometric_altitude - MOLECULAR_WEIGHT_TABLE_START)
        / MOLECULAR_WEIGHT_TABLE_STEP)
        .min(last_row as f64);
    let row = (position as usize).min(last_row - 1);
    let fraction = position - row as f64;
    let lower = MOLECULAR_WEIGHT_RATIO[row];
    lower + fraction * (MOLECULAR_WEIGHT_RATIO[row + 1] - lower)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The hard-coded base values must be what eqs. (23) and (33a)/(33b) give when carried up
    /// from sea level through the layers below.
    #[test]
    fn base_pressures_follow_from_sea_level() {
        for pair in LAYERS.windows(2) {
            let (lower, upper) = (pair[0], pair[1]);
            let (pressure, temperature) = lower.pressure_and_temperature(upper.base_altitude);
            assert!(
                (pressure / upper.base_pressure - 1.0).abs() < 1e-14,
                "P_b at {} m': {pressure} vs {}",
                upper.base_altitude,
                upper.base_pressure
            );
            assert!((temperature - upper.base_temperature).abs() < 1e-11);
        }
    }

    #[test]
    fn molecular_weight_ratio_hits_table_rows_and_interpolates() {
        for (row, &ratio) in MOLECULAR_WEIGHT_RATIO.iter().enumerate() {
            let altitude = MOLECULAR_WEIGHT_TABLE_START + MOLECULAR_WEIGHT_TABLE_STEP * row as f64;
            assert!((molecular_weight_ratio(altitude) - ratio).abs() < 1e-15);
        }
        let midway = molecular_weight_ratio(85_750.0);
        assert!((midway - 0.5 * (0.999641 + 0.999579)).abs() < 1e-15);
        assert_eq!(molecular_weight_ratio(79_999.0), 1.0);
        assert_eq!(molecular_weight_ratio(86_000.000_001), 0.999579);
    }
}
