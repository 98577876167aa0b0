//! U.S. Standard Atmosphere 1976 checked against its published tables.
//!
//! Reference: COESA, *U.S. Standard Atmosphere, 1976*, NOAA-S/T 76-1562 (NASA-TM-X-74335),
//! Part 4, Table I ("Temperature, pressure, and density for geometric and geopotential
//! altitudes in metric units"). Pressures there are printed in millibar (1 mb = 100 Pa).
//!
//! Tolerance: every tabulated figure must be matched to within one unit of its last printed
//! digit (Table I prints T to 0.001 K and P, rho to five significant figures; its P column is
//! truncated rather than rounded, so rounding alone cannot be used as the bound).

use tbcc::atmosphere::{
    at_geometric_altitude, at_geopotential_altitude, AtmosphereError, AtmosphereState,
    GEOMETRIC_ALTITUDE, GEOMETRIC_ALTITUDE_MAX, GEOMETRIC_ALTITUDE_MIN, GEOPOTENTIAL_ALTITUDE,
    GEOPOTENTIAL_ALTITUDE_MAX, GEOPOTENTIAL_ALTITUDE_MIN, MINIMUM_TEMPERATURE, TEMPERATURE_OFFSET,
    TEMPERATURE_OFFSET_LIMIT,
};
use tbcc::error::RangeError;

const PASCAL_PER_MILLIBAR: f64 = 100.0;

/// Value of one unit in the last printed digit of a table entry such as "8.9876e2" or "288.150".
fn last_digit_unit(printed: &str) -> f64 {
    let (mantissa, exponent) = match printed.split_once('e') {
        Some((mantissa, exponent)) => (mantissa, exponent.parse::<i32>().expect("exponent")),
        None => (printed, 0),
    };
    let decimals = mantissa
        .split_once('.')
        .map_or(0, |(_, fraction)| fraction.len()) as i32;
    10f64.powi(exponent - decimals)
}

fn parse(printed: &str) -> f64 {
    printed.parse().expect("table entry")
}

/// Largest deviation seen for one quantity, in units of the last printed digit and relative.
#[derive(Default)]
struct Deviation {
    in_last_digit_units: f64,
    in_last_digit_units_at: f64,
    relative: f64,
    relative_at: f64,
}

impl Deviation {
    /// Records `computed` against the printed `table` entry (given in `scale` times the
    /// computed unit) and asserts it is within one unit of the last printed digit.
    fn check(&mut self, quantity: &str, altitude: f64, computed: f64, table: &str, scale: f64) {
        let printed = parse(table) * scale;
        let unit = last_digit_unit(table) * scale;
        let units = (computed - printed).abs() / unit;
        assert!(
            units <= 1.0,
            "{quantity} at {altitude} m: computed {computed}, table {table} (x{scale}), \
             {units:.3} units of the last digit"
        );
        if units > self.in_last_digit_units {
            self.in_last_digit_units = units;
            self.in_last_digit_units_at = altitude;
        }
        let relative = (computed / printed - 1.0).abs();
        if relative > self.relative {
            self.relative = relative;
            self.relative_at = altitude;
        }
    }

    fn report(&self, quantity: &str) {
        println!(
            "{quantity}: max {:.3} units of last printed digit (at {} m), \
             max relative {:.2e} (at {} m)",
            self.in_last_digit_units, self.in_last_digit_units_at, self.relative, self.relative_at
        );
    }
}

fn standard_geometric(altitude: f64) -> AtmosphereState {
    at_geometric_altitude(altitude, 0.0).expect("altitude in range")
}

fn standard_geopotential(altitude: f64) -> AtmosphereState {
    at_geopotential_altitude(altitude, 0.0).expect("altitude in range")
}

/// Table I, geometric-altitude pages: (Z [m], T [K], P [mb], rho [kg/m^3]) as printed,
/// spanning all seven Table 4 layers. Document pages 53-67 (rows -500 to 80 000 m) and 68
/// (86 km, the first row of the upper-atmosphere pages, T printed to 0.01 K and rho to four
/// figures; its pressure is the Table I value at H = 84.852 km', the same point). Read from
/// the scan (NASA NTRS 19770009539) in page-referenced transcriptions: most rows from one, the
/// -500, 3000 and 4500 m rows from a second, the 500 and 77 000 m rows from the test suite
/// of the poliastro package (tests/tests_earth/tests_atmosphere/test_coesa76.py).
const TABLE_I_GEOMETRIC: [(f64, &str, &str, &str); 28] = [
    (-500.0, "291.400", "1.0747e3", "1.2849e0"),
    (0.0, "288.150", "1.01325e3", "1.2250e0"),
    (500.0, "284.90", "9.5461e2", "1.1673e0"),
    (1000.0, "281.651", "8.9876e2", "1.1117e0"),
    (2000.0, "275.154", "7.9501e2", "1.0066e0"),
    (3000.0, "268.659", "7.0121e2", "9.0925e-1"),
    (4500.0, "258.921", "5.7752e2", "7.7704e-1"),
    (5000.0, "255.676", "5.4048e2", "7.3643e-1"),
    (10000.0, "223.252", "2.6499e2", "4.1351e-1"),
    (11000.0, "216.774", "2.2699e2", "3.6480e-1"),
    (15000.0, "216.650", "1.2111e2", "1.9476e-1"),
    (20000.0, "216.650", "5.5293e1", "8.8910e-2"),
    (25000.0, "221.552", "2.5492e1", "4.0084e-2"),
    (30000.0, "226.509", "1.1970e1", "1.8410e-2"),
    (32000.0, "228.490", "8.8906e0", "1.3555e-2"),
    (36000.0, "239.282", "4.9852e0", "7.2579e-3"),
    (40000.0, "250.350", "2.8714e0", "3.9957e-3"),
    (45000.0, "264.164", "1.4910e0", "1.9663e-3"),
    (47400.0, "270.650", "1.1022e0", "1.4187e-3"),
    (50000.0, "270.650", "7.9779e-1", "1.0269e-3"),
    (55000.0, "260.771", "4.2525e-1", "5.6810e-4"),
    (60000.0, "247.021", "2.1958e-1", "3.0968e-4"),
    (65000.0, "233.292", "1.0929e-1", "1.6321e-4"),
    (70000.0, "219.585", "5.2209e-2", "8.2829e-5"),
    (75000.0, "208.399", "2.3881e-2", "3.9921e-5"),
    (77000.0, "204.493", "1.7286e-2", "2.9448e-5"),
    (80000.0, "198.639", "1.0524e-2", "1.8458e-5"),
    (86000.0, "186.87", "3.7338e-3", "6.958e-6"),
];

#[test]
fn geometric_altitudes_match_table_i() {
    let (mut temperature, mut pressure, mut density) = (
        Deviation::default(),
        Deviation::default(),
        Deviation::default(),
    );
    for (altitude, t, p, rho) in TABLE_I_GEOMETRIC {
        let state = standard_geometric(altitude);
        temperature.check("T", altitude, state.temperature, t, 1.0);
        pressure.check("P", altitude, state.pressure, p, PASCAL_PER_MILLIBAR);
        density.check("rho", altitude, state.density, rho, 1.0);
    }
    temperature.report("Table I geometric T");
    pressure.report("Table I geometric P");
    density.report("Table I geometric rho");
}

/// Between 80 and 86 km the printed Table I temperature column (and the Table III viscosity
/// computed from it) carries the molecular-scale temperature T_M: 188.893 K at 85 km
/// (document p. 67) is T_M there, while the standard's kinetic temperature is
/// T = T_M M/M0 with M/M0 = 0.999694 from Table 8. This model returns the kinetic
/// temperature, which is what makes it meet the printed 86 km value (186.87 K) above; pressure
/// and density depend on T_M only and are checked directly.
#[test]
fn mesopause_band_applies_table_8_to_the_printed_temperature() {
    let (altitude, printed_molecular_temperature, p, rho, table_8_ratio) =
        (85000.0, "188.893", "4.4568e-3", "8.2196e-6", 0.999694);
    let state = standard_geometric(altitude);
    let kinetic_from_table = parse(printed_molecular_temperature) * table_8_ratio;
    let unit = last_digit_unit(printed_molecular_temperature);
    assert!(
        (state.temperature - kinetic_from_table).abs() <= unit,
        "T at 85 km: {} vs {kinetic_from_table}",
        state.temperature
    );
    let (mut pressure, mut density) = (Deviation::default(), Deviation::default());
    pressure.check("P", altitude, state.pressure, p, PASCAL_PER_MILLIBAR);
    density.check("rho", altitude, state.density, rho, 1.0);
}

/// Table I, geopotential-altitude pages: (H [m'], P [mb]). The 1, 3 and 4.5 km' rows were read
/// from document pp. 52 and 54; the others are the printed values at the Table 4 layer bases
/// (secondary transcriptions of the same table).
const TABLE_I_GEOPOTENTIAL: [(f64, &str); 10] = [
    (1000.0, "8.9874e2"),
    (3000.0, "7.0108e2"),
    (4500.0, "5.7728e2"),
    (11000.0, "2.2632e2"),
    (20000.0, "5.4748e1"),
    (32000.0, "8.6801e0"),
    (47000.0, "1.1090e0"),
    (51000.0, "6.6938e-1"),
    (71000.0, "3.9564e-2"),
    (84852.0, "3.7338e-3"),
];

#[test]
fn geopotential_altitudes_match_table_i() {
    let mut pressure = Deviation::default();
    for (altitude, p) in TABLE_I_GEOPOTENTIAL {
        let state = standard_geopotential(altitude);
        pressure.check("P", altitude, state.pressure, p, PASCAL_PER_MILLIBAR);
    }
    pressure.report("Table I geopotential P");
}

/// Table 4 of the standard: molecular-scale temperature T_M,b at the layer bases H_b, which is
/// the kinetic temperature below 80 km.
#[test]
fn layer_base_temperatures_match_table_4() {
    let bases = [
        (0.0, 288.15),
        (11000.0, 216.65),
        (20000.0, 216.65),
        (32000.0, 228.65),
        (47000.0, 270.65),
        (51000.0, 270.65),
        (71000.0, 214.65),
    ];
    for (altitude, temperature) in bases {
        let state = standard_geopotential(altitude);
        assert!(
            (state.temperature - temperature).abs() < 1e-9,
            "T at {altitude} m': {}",
            state.temperature
        );
    }
}

/// Checks speed of sound and (where given) dynamic viscosity rows (Z [m], C_s [m/s], mu [Pa s]).
fn check_sound_speed_and_viscosity(rows: &[(f64, &str, Option<&str>)], source: &str) {
    let (mut sound_speed, mut viscosity) = (Deviation::default(), Deviation::default());
    for &(altitude, speed, mu) in rows {
        let state = standard_geometric(altitude);
        sound_speed.check("C_s", altitude, state.speed_of_sound, speed, 1.0);
        if let Some(mu) = mu {
            viscosity.check("mu", altitude, state.dynamic_viscosity, mu, 1.0);
        }
    }
    sound_speed.report(&format!("{source} C_s"));
    viscosity.report(&format!("{source} mu"));
}

/// Table III of the standard (geometric altitude: sound speed, dynamic viscosity), as
/// transcribed in the poliastro test suite (tests/tests_earth/tests_atmosphere/
/// test_coesa76.py). Its 85 km viscosity, 1.2647e-5, is left out: like the Table I
/// temperature there it is evaluated at T_M (see `mesopause_band_applies_table_8_to_the_printed_temperature`); Sutherland's law at
/// the kinetic temperature gives 0.03 % less. C_s depends on T_M only and is checked.
const TABLE_III: [(f64, &str, Option<&str>); 7] = [
    (500.0, "338.37", Some("1.7737e-5")),
    (10000.0, "299.53", Some("1.4577e-5")),
    (24000.0, "297.72", Some("1.4430e-5")),
    (41000.0, "318.94", Some("1.6151e-5")),
    (50000.0, "329.80", Some("1.7037e-5")),
    (67000.0, "302.57", Some("1.4823e-5")),
    (85000.0, "275.52", None),
];

#[test]
fn sound_speed_and_viscosity_match_table_iii() {
    check_sound_speed_and_viscosity(&TABLE_III, "Table III");
}

/// Wider coverage (-2 km to 86 km): R. L. Carmichael, Public Domain Aeronautical Software,
/// "Atmosphere to 86 km by 2 km (SI units)", an independent five-figure evaluation of the
/// standard's equations (as reproduced in the `fluids` Python package,
/// tests/test_atmosphere.py). Viscosity only up to 80 km, for the same T_M reason as above.
const PDAS_TABLE: [(f64, &str, Option<&str>); 8] = [
    (-2000.0, "347.89", Some("1.8515e-5")),
    (0.0, "340.29", Some("1.7894e-5")),
    (20000.0, "295.07", Some("1.4216e-5")),
    (30000.0, "301.71", Some("1.4753e-5")),
    (60000.0, "315.07", Some("1.5837e-5")),
    (80000.0, "282.54", Some("1.3208e-5")),
    (84000.0, "276.94", None),
    (86000.0, "274.10", None),
];

#[test]
fn sound_speed_and_viscosity_match_pdas_table() {
    check_sound_speed_and_viscosity(&PDAS_TABLE, "PDAS");
}

/// Table III of the standard at Z = 0 (document p. 101): mu = 1.7894e-5 N s/m^2 and
/// kinematic viscosity 1.4607e-5 m^2/s.
#[test]
fn sea_level_viscosities_match_table_iii() {
    let sea_level = standard_geometric(0.0);
    let mut viscosity = Deviation::default();
    viscosity.check("mu", 0.0, sea_level.dynamic_viscosity, "1.7894e-5", 1.0);
    viscosity.check("nu", 0.0, sea_level.kinematic_viscosity(), "1.4607e-5", 1.0);
}

#[test]
fn geometric_and_geopotential_entries_agree() {
    for altitude in [-5000.0, 0.0, 11000.0, 47400.0, 80000.0, 83250.0, 86000.0] {
        let by_geometric = standard_geometric(altitude);
        let by_geopotential = standard_geopotential(by_geometric.geopotential_altitude);
        assert!((by_geopotential.geometric_altitude - altitude).abs() < 1e-8);
        for (computed, reference) in [
            (by_geopotential.temperature, by_geometric.temperature),
            (by_geopotential.pressure, by_geometric.pressure),
            (by_geopotential.density, by_geometric.density),
            (by_geopotential.speed_of_sound, by_geometric.speed_of_sound),
        ] {
            assert!(
                (computed / reference - 1.0).abs() < 1e-12,
                "at {altitude} m"
            );
        }
    }
}

/// T, P and rho have no jumps at the layer bases of Table 4 nor where Table 8 starts (80 km).
#[test]
fn properties_are_continuous_at_layer_boundaries() {
    const STEP: f64 = 1e-6;
    let boundaries = [11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0];
    let eighty_km = standard_geometric(80000.0).geopotential_altitude;
    for base in boundaries.into_iter().chain([eighty_km]) {
        let below = standard_geopotential(base - STEP);
        let above = standard_geopotential(base + STEP);
        assert!(
            (below.temperature - above.temperature).abs() < 1e-7,
            "T at {base}"
        );
        assert!(
            (below.pressure / above.pressure - 1.0).abs() < 1e-9,
            "P at {base}"
        );
        assert!(
            (below.density / above.density - 1.0).abs() < 1e-9,
            "rho at {base}"
        );
    }
}

/// Over the whole range, on standard and off-standard days: finite positive values, pressure
/// and density strictly falling with altitude.
#[test]
fn sweep_is_finite_and_monotonic() {
    for offset in [
        -TEMPERATURE_OFFSET_LIMIT,
        -30.0,
        0.0,
        45.0,
        TEMPERATURE_OFFSET_LIMIT,
    ] {
        let mut previous: Option<AtmosphereState> = None;
        let mut altitude = GEOMETRIC_ALTITUDE_MIN;
        while altitude <= GEOMETRIC_ALTITUDE_MAX {
            match at_geometric_altitude(altitude, offset) {
                Ok(state) => {
                    for value in [
                        state.temperature,
                        state.pressure,
                        state.density,
                        state.speed_of_sound,
                        state.dynamic_viscosity,
                        state.kinematic_viscosity(),
                    ] {
                        assert!(value.is_finite() && value > 0.0, "{altitude} m, {offset} K");
                    }
                    if let Some(previous) = previous {
                        assert!(state.pressure < previous.pressure, "{altitude} m");
                        assert!(state.density < previous.density, "{altitude} m");
                    }
                    previous = Some(state);
                }
                // Only the coldest offset may push the mesosphere below the floor.
                Err(AtmosphereError::TemperatureBelowMinimum { value, .. }) => {
                    assert!(offset < -80.0 && value < MINIMUM_TEMPERATURE);
                    previous = None;
                }
                Err(other) => panic!("{altitude} m, {offset} K: {other}"),
            }
            altitude += 7.0;
        }
    }
}

/// delta-ISA convention: T shifts by the offset, pressure is that of the standard day, density
/// follows the ideal-gas law at the shifted temperature, C_s scales with sqrt(T).
#[test]
fn temperature_offset_shifts_temperature_only() {
    for altitude in [-5000.0, 0.0, 11000.0, 30000.0, 60000.0, 84000.0] {
        let standard = standard_geometric(altitude);
        for offset in [-60.0, -15.0, 10.0, 35.0, 100.0] {
            let shifted = at_geometric_altitude(altitude, offset).expect("in range");
            let temperature_ratio = standard.temperature / shifted.temperature;
            assert!((shifted.temperature - standard.temperature - offset).abs() < 1e-12);
            assert_eq!(shifted.pressure, standard.pressure);
            assert!((shifted.density / standard.density - temperature_ratio).abs() < 1e-14);
            assert!(
                (shifted.speed_of_sound / standard.speed_of_sound
                    - temperature_ratio.recip().sqrt())
                .abs()
                    < 1e-14
            );
            // Sutherland's law: viscosity rises with temperature.
            assert_eq!(
                shifted.dynamic_viscosity > standard.dynamic_viscosity,
                offset > 0.0
            );
        }
    }
    // ISA+15 at sea level is 303.15 K with 101 325 Pa: rho = P / (R T).
    let hot_day = at_geometric_altitude(0.0, 15.0).expect("in range");
    let expected = 101_325.0 / (8314.32 / 28.9644 * 303.15);
    assert!((hot_day.density / expected - 1.0).abs() < 1e-14);
}

#[test]
fn out_of_range_altitudes_are_errors() {
    for altitude in [
        -5000.1,
        86000.1,
        1e9,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
    ] {
        match at_geometric_altitude(altitude, 0.0) {
            Err(AtmosphereError::OutOfRange(RangeError {
                quantity: GEOMETRIC_ALTITUDE,
                value,
                min,
                max,
            })) => {
                assert!(value.to_bits() == altitude.to_bits());
                assert_eq!((min, max), (GEOMETRIC_ALTITUDE_MIN, GEOMETRIC_ALTITUDE_MAX));
            }
            other => panic!("{altitude}: {other:?}"),
        }
    }
    for altitude in [
        GEOPOTENTIAL_ALTITUDE_MIN - 0.1,
        GEOPOTENTIAL_ALTITUDE_MAX + 0.1,
        f64::NAN,
        f64::INFINITY,
    ] {
        match at_geopotential_altitude(altitude, 0.0) {
            Err(AtmosphereError::OutOfRange(RangeError {
                quantity: GEOPOTENTIAL_ALTITUDE,
                min,
                max,
                ..
            })) => {
                assert_eq!(
                    (min, max),
                    (GEOPOTENTIAL_ALTITUDE_MIN, GEOPOTENTIAL_ALTITUDE_MAX)
                );
            }
            other => panic!("{altitude}: {other:?}"),
        }
    }
    // The range ends themselves are valid.
    for altitude in [GEOMETRIC_ALTITUDE_MIN, GEOMETRIC_ALTITUDE_MAX] {
        assert!(at_geometric_altitude(altitude, 0.0).is_ok());
    }
    for altitude in [GEOPOTENTIAL_ALTITUDE_MIN, GEOPOTENTIAL_ALTITUDE_MAX] {
        assert!(at_geopotential_altitude(altitude, 0.0).is_ok());
    }
    let message = at_geometric_altitude(90000.0, 0.0).unwrap_err().to_string();
    assert!(
        message.contains("geometric altitude of the U.S. Standard Atmosphere 1976, m = 90000"),
        "{message}"
    );
    assert!(message.contains("[-5000, 86000]"), "{message}");
}

#[test]
fn unphysical_temperature_offsets_are_errors() {
    for offset in [100.5, -100.5, f64::NAN, f64::INFINITY] {
        match at_geometric_altitude(1000.0, offset) {
            Err(AtmosphereError::OutOfRange(RangeError {
                quantity: TEMPERATURE_OFFSET,
                value,
                min,
                max,
            })) => {
                assert!(value.to_bits() == offset.to_bits());
                assert_eq!(
                    (min, max),
                    (-TEMPERATURE_OFFSET_LIMIT, TEMPERATURE_OFFSET_LIMIT)
                );
            }
            other => panic!("{offset}: {other:?}"),
        }
    }
    // 86 km is 186.87 K on the standard day; 90 K colder is below the 100 K floor.
    match at_geometric_altitude(86000.0, -90.0) {
        Err(AtmosphereError::TemperatureBelowMinimum {
            value,
            standard,
            offset,
            min,
        }) => {
            assert!((standard - 186.867).abs() < 1e-3);
            assert_eq!(offset, -90.0);
            assert_eq!(min, MINIMUM_TEMPERATURE);
            assert!((value - (standard + offset)).abs() < 1e-12);
        }
        other => panic!("{other:?}"),
    }
    let message = at_geometric_altitude(0.0, 150.0).unwrap_err().to_string();
    assert!(
        message.contains("temperature offset from the standard day, K = 150"),
        "{message}"
    );
    assert!(message.contains("[-100, 100]"), "{message}");
}

#[test]
fn constant_q_points_have_the_dynamic_pressure_and_scale_height_they_claim() {
    use tbcc::atmosphere::{constant_q_point, HEAT_CAPACITY_RATIO};
    use tbcc::installation::constant_dynamic_pressure_altitude;
    // Across Mach 0.5 to 6 on 20, 50 and 90 kPa paths, from far guesses, standard and
    // off-standard days: q = gamma p M^2 / 2 at the altitude, the bisection of the
    // installation's path agrees, and the density scale height matches a central
    // difference of ln rho.
    let mut worst_q = 0.0_f64;
    let mut worst_altitude = 0.0_f64;
    let mut worst_height = 0.0_f64;
    for q in [20e3, 50e3, 90e3] {
        for i in 0..=55 {
            let mach = 0.5 + 0.1 * f64::from(i);
            for guess in [0.0, 40_000.0] {
                for delta_isa in [-20.0, 0.0, 20.0] {
                    let point = constant_q_point(q, mach, delta_isa, guess).unwrap();
                    let z = point.altitude;
                    let air = at_geometric_altitude(z, 0.0).unwrap();
                    if z <= 0.0 {
                        assert!(
                            HEAT_CAPACITY_RATIO * air.pressure * mach * mach / 2.0
                                <= q * (1.0 + 1e-9)
                        );
                        continue;
                    }
                    let achieved = 0.5 * HEAT_CAPACITY_RATIO * air.pressure * mach * mach;
                    worst_q = worst_q.max((achieved / q - 1.0).abs());
                    if delta_isa == 0.0 {
                        let bisected = constant_dynamic_pressure_altitude(mach, q).unwrap();
                        worst_altitude = worst_altitude.max((bisected - z).abs());
                    }
                    let density = |h: f64| at_geometric_altitude(h, delta_isa).unwrap().density;
                    let slope = (density(z + 1.0).ln() - density(z - 1.0).ln()) / 2.0;
                    worst_height =
                        worst_height.max((-1.0 / slope / point.density_scale_height - 1.0).abs());
                }
            }
        }
    }
    println!(
        "constant-q points: worst |q/q_target - 1| {worst_q:e}, worst altitude against the \
         bisection {worst_altitude:e} m, worst density scale height error {worst_height:e}"
    );
    assert!(worst_q < 1e-9);
    assert!(worst_altitude < 1e-6);
    // dT/dZ over the next 10 m is exact within a layer (no point of the sweep falls within
    // 10 m below a layer base); the central difference of ln rho is good to about 1e-7.
    assert!(worst_height < 1e-5);
    let clamped = constant_q_point(50e3, 0.2, 0.0, 0.0).unwrap();
    assert_eq!(clamped.altitude, GEOMETRIC_ALTITUDE_MIN);
    assert_eq!(clamped.density_scale_height, 0.0);
}
