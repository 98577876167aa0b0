//! Aerodynamics of the NASA Langley winged-cone generic hypersonic vehicle (J. D. Shaughnessy,
//! S. Z. Pinckney, J. D. McMinn, C. I. Cruz, M.-L. Kelley, *Hypersonic Vehicle Simulation
//! Model: Winged-Cone Configuration*, NASA TM-102610, 1990), basic vehicle without control
//! deflections, in the polynomial fits of S. Keshmiri, R. Colgren, M. Mirmirani, *Development
//! of an Aerodynamic Database for a Generic Hypersonic Air Vehicle*, AIAA 2005-6257: C_L and
//! C_D as sums of 1, M, α, αM, M², α², (αM)², M³, α³, M⁴, α⁴, M⁵, α⁵ with α in degrees,
//! referred to the winged-cone's reference area of 3603 ft² (334.73 m²).
//!
//! The fits are evaluated only inside Mach 0.3-6 and α 0-15°, where they are physical
//! (C_D > 0 and rising with α, dC_L/dα > 0; `tests/vehicle_physics.rs` checks this on a
//! grid); outside, the inputs are clamped to that range (the caller warns above Mach 6).

use super::DEGREE;

/// Lowest Mach number at which the aerodynamic fits are evaluated (held below).
pub const MACH_MIN: f64 = 0.3;
/// Highest Mach number at which the aerodynamic fits are evaluated (held above, with a
/// warning: also the end of the model's valid range).
pub const MACH_MAX: f64 = 6.0;
/// Angle-of-attack range in which the aerodynamic fits are evaluated [deg].
pub const ALPHA_MIN_DEG: f64 = 0.0;
pub const ALPHA_MAX_DEG: f64 = 15.0;

/// Winged-cone basic-vehicle fits (Keshmiri, Colgren & Mirmirani, AIAA 2005-6257), on the
/// basis of [`fit_basis`].
const LIFT_FIT: [f64; 13] = [
    -8.19e-2, 4.70e-2, 1.86e-2, -4.73e-4, -9.19e-3, -1.52e-4, 5.99e-7, 7.74e-4, 4.08e-6, -2.93e-5,
    -3.91e-7, 4.12e-7, 1.30e-8,
];
const DRAG_FIT: [f64; 13] = [
    8.717e-2, -3.307e-2, 3.179e-3, -1.250e-4, 5.036e-3, -1.100e-3, 1.405e-7, -3.658e-4, 3.175e-4,
    1.274e-5, -2.985e-5, -1.705e-7, 9.766e-7,
];

/// The fits' terms 1, M, α, αM, M², α², (αM)², M³, α³, M⁴, α⁴, M⁵, α⁵ (α in degrees) and
/// their derivatives with respect to α.
fn fit_basis(mach: f64, alpha_deg: f64) -> ([f64; 13], [f64; 13]) {
    let (m, a) = (mach, alpha_deg);
    let (m2, a2) = (m * m, a * a);
    let (m3, a3) = (m2 * m, a2 * a);
    let terms = [
        1.0,
        m,
        a,
        a * m,
        m2,
        a2,
        a2 * m2,
        m3,
        a3,
        m2 * m2,
        a2 * a2,
        m3 * m2,
        a3 * a2,
    ];
    let slopes = [
        0.0,
        0.0,
        1.0,
        m,
        0.0,
        2.0 * a,
        2.0 * a * m2,
        0.0,
        3.0 * a2,
        0.0,
        4.0 * a3,
        0.0,
        5.0 * a2 * a2,
    ];
    (terms, slopes)
}

fn dot(a: &[f64; 13], b: &[f64; 13]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Aerodynamic coefficients at one flight condition.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AeroCoefficients {
    pub lift: f64,
    pub drag: f64,
    /// dC_L/dα [1/rad].
    pub lift_slope: f64,
}

/// Winged-cone lift and drag coefficients at `mach` and `angle_of_attack` [rad], both
/// clamped to the range where the fits are used (Mach 0.3-6, α 0-15°).
pub fn aero_coefficients(mach: f64, angle_of_attack: f64) -> AeroCoefficients {
    let mach = mach.clamp(MACH_MIN, MACH_MAX);
    let alpha_deg = (angle_of_attack / DEGREE).clamp(ALPHA_MIN_DEG, ALPHA_MAX_DEG);
    let (terms, slopes) = fit_basis(mach, alpha_deg);
    AeroCoefficients {
        lift: dot(&LIFT_FIT, &terms),
        drag: dot(&DRAG_FIT, &terms),
        lift_slope: dot(&LIFT_FIT, &slopes) / DEGREE,
    }
}

/// The angle of attack in [low, high] whose lift coefficient is `lift` at `mach`, or the
/// nearer limit when it is out of reach (C_L rises monotonically with α in the fits' range).
pub fn angle_of_attack_for_lift(mach: f64, lift: f64, low: f64, high: f64) -> f64 {
    let (mut lo, mut hi) = (low, high);
    if lift <= aero_coefficients(mach, lo).lift {
        return lo;
    }
    if lift >= aero_coefficients(mach, hi).lift {
        return hi;
    }
    // Newton steps kept inside the bracket, bisection when one would leave it.
    let mut alpha = 0.5 * (lo + hi);
    for _ in 0..60 {
        let c = aero_coefficients(mach, alpha);
        let residual = c.lift - lift;
        if residual > 0.0 {
            hi = alpha;
        } else {
            lo = alpha;
        }
        let newton = alpha - residual / c.lift_slope;
        let next = if newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
        if (next - alpha).abs() < 1e-12 {
            return next;
        }
        alpha = next;
    }
    alpha
}
