//! SI units a model may declare at its FMU boundary, with the display units engineers read
//! (kN, lbf, ft, degC, ...). Conversion factors are exact where defined so (international
//! foot and pound, NIST SP 811 appendix B).

use crate::Unit;

const POUND_FORCE: f64 = 4.448_221_615_260_5; // N
const POUND_MASS: f64 = 0.453_592_37; // kg
const FOOT: f64 = 0.3048; // m
const PSI: f64 = POUND_FORCE / (0.0254 * 0.0254); // Pa

/// The common units (a model may declare the whole list; unused ones are harmless in
/// modelDescription.xml).
pub fn all() -> Vec<Unit> {
    // Exponents of kg, m, s, A, K, mol, cd, rad.
    vec![
        Unit::new("1", [0; 8]).display("%", 100.0, 0.0),
        Unit::new("m", [0, 1, 0, 0, 0, 0, 0, 0])
            .display("km", 1e-3, 0.0)
            .display("ft", 1.0 / FOOT, 0.0),
        Unit::new("m2", [0, 2, 0, 0, 0, 0, 0, 0]).display("ft2", 1.0 / (FOOT * FOOT), 0.0),
        Unit::new("s", [0, 0, 1, 0, 0, 0, 0, 0]),
        Unit::new("1/s", [0, 0, -1, 0, 0, 0, 0, 0]),
        Unit::new("K", [0, 0, 0, 0, 1, 0, 0, 0])
            .display("degC", 1.0, -273.15)
            .display("degR", 1.8, 0.0),
        Unit::new("Pa", [1, -1, -2, 0, 0, 0, 0, 0])
            .display("kPa", 1e-3, 0.0)
            .display("bar", 1e-5, 0.0)
            .display("psi", 1.0 / PSI, 0.0),
        Unit::new("kg/m3", [1, -3, 0, 0, 0, 0, 0, 0]),
        Unit::new("m/s", [0, 1, -1, 0, 0, 0, 0, 0])
            .display("km/h", 3.6, 0.0)
            .display("ft/s", 1.0 / FOOT, 0.0),
        Unit::new("kg", [1, 0, 0, 0, 0, 0, 0, 0]).display("lbm", 1.0 / POUND_MASS, 0.0),
        Unit::new("kg/s", [1, 0, -1, 0, 0, 0, 0, 0]).display("lbm/s", 1.0 / POUND_MASS, 0.0),
        Unit::new("N", [1, 1, -2, 0, 0, 0, 0, 0])
            .display("kN", 1e-3, 0.0)
            .display("lbf", 1.0 / POUND_FORCE, 0.0),
        // kg/(N h) = (1/3600) s/m: the customary unit of specific fuel consumption.
        Unit::new("kg/(N.h)", [0, -1, 1, 0, 0, 0, 0, 0])
            .scaled(1.0 / 3600.0)
            .display("lbm/(lbf.h)", POUND_FORCE / POUND_MASS, 0.0),
        Unit::new("rad", [0, 0, 0, 0, 0, 0, 0, 1]).display(
            "deg",
            180.0 / std::f64::consts::PI,
            0.0,
        ),
        Unit::new("rad/s", [0, 0, -1, 0, 0, 0, 0, 1]).display(
            "rpm",
            30.0 / std::f64::consts::PI,
            0.0,
        ),
        Unit::new("W", [1, 2, -3, 0, 0, 0, 0, 0]).display("kW", 1e-3, 0.0),
    ]
}
