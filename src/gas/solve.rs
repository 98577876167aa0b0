//! Small numerical kernels shared by the gas-dynamics solvers: a bracketed
//! (safeguarded) Newton iteration, the Illinois variant of regula falsi, a golden-section
//! maximiser and composite Gauss-Legendre quadrature.
//!
//! References: Press, Teukolsky, Vetterling & Flannery, *Numerical Recipes*, 3rd ed.
//! (2007), sections 9.4 (Newton with bracketing, `rtsafe`), 9.2 (false position),
//! 10.2 (golden section) and 4.6 (Gauss-Legendre nodes by Newton on P_n);
//! Dowell & Jarratt, BIT 11 (1971) 168-174 for the Illinois modification.

use super::error::{GasError, GasResult};
use crate::solver::counters;
use std::sync::OnceLock;

/// Relative step below which an iteration is taken as converged.
pub(crate) const RELATIVE_TOLERANCE: f64 = 1e-13;
const MAX_NEWTON_ITERATIONS: usize = 100;
const MAX_BRACKET_ITERATIONS: usize = 200;

/// Root of an increasing function on `[lo, hi]`, given `f(lo) <= 0 <= f(hi)`.
///
/// `f` returns the value and the derivative. Newton steps that leave the current
/// bracket, have a non-positive derivative or are not under half the step before the last
/// are replaced by bisection, so the iteration cannot diverge or cycle. Converges when the step is below
/// [`RELATIVE_TOLERANCE`] times the root.
pub(crate) fn newton_increasing(
    quantity: &'static str,
    f: impl FnMut(f64) -> (f64, f64),
    lo: f64,
    hi: f64,
    guess: f64,
) -> GasResult<f64> {
    newton_with_exit(quantity, f, lo, hi, guess, RELATIVE_TOLERANCE)
}

/// As [`newton_increasing`], but a Newton step (not a bisection) smaller than
/// `newton_exit` times the root already ends the iteration, returning the new
/// iterate. For a smooth function Newton's error after a step of relative size d is
/// about `|f''/(2 f')| x d^2`, so callers choose `newton_exit` from that bound.
pub(crate) fn newton_with_exit(
    quantity: &'static str,
    mut f: impl FnMut(f64) -> (f64, f64),
    lo: f64,
    hi: f64,
    guess: f64,
    newton_exit: f64,
) -> GasResult<f64> {
    try_newton_with_exit(quantity, |x| Ok(f(x)), lo, hi, guess, newton_exit)
}

/// As [`newton_increasing`] for a function whose evaluation may fail (its error ends the
/// iteration).
pub(crate) fn try_newton_increasing(
    quantity: &'static str,
    f: impl FnMut(f64) -> GasResult<(f64, f64)>,
    lo: f64,
    hi: f64,
    guess: f64,
) -> GasResult<f64> {
    try_newton_with_exit(quantity, f, lo, hi, guess, RELATIVE_TOLERANCE)
}

/// [`newton_with_exit`] for a fallible function, counted.
fn try_newton_with_exit(
    quantity: &'static str,
    mut f: impl FnMut(f64) -> GasResult<(f64, f64)>,
    lo: f64,
    hi: f64,
    guess: f64,
    newton_exit: f64,
) -> GasResult<f64> {
    let mut evaluations = 0;
    let counted = |x: f64| {
        evaluations += 1;
        f(x)
    };
    let root = bracketed_newton(quantity, counted, lo, hi, guess, newton_exit);
    counters::record_gas_inversion(evaluations);
    root
}

/// The iteration of [`newton_with_exit`].
fn bracketed_newton(
    quantity: &'static str,
    mut f: impl FnMut(f64) -> GasResult<(f64, f64)>,
    mut lo: f64,
    mut hi: f64,
    guess: f64,
    newton_exit: f64,
) -> GasResult<f64> {
    let mut x = if guess > lo && guess < hi {
        guess
    } else {
        0.5 * (lo + hi)
    };
    let mut residual = f64::NAN;
    // The last two steps; a Newton step not under half the one before the last is no
    // progress (rtsafe's rule): where round-off in f is larger than f' times the tolerance,
    // Newton's steps bounce across the root at that size and only bisection ends.
    let (mut last_step, mut step_before) = (hi - lo, hi - lo);
    for _ in 0..MAX_NEWTON_ITERATIONS {
        let (value, slope) = f(x)?;
        residual = value;
        if value == 0.0 {
            return Ok(x);
        }
        if value < 0.0 {
            lo = x;
        } else {
            hi = x;
        }
        let newton = x - value / slope;
        let is_newton =
            slope > 0.0 && newton > lo && newton < hi && (newton - x).abs() < 0.5 * step_before;
        let next = if is_newton { newton } else { 0.5 * (lo + hi) };
        let step = (next - x).abs();
        (step_before, last_step) = (last_step, step);
        x = next;
        let tolerance = if is_newton {
            newton_exit.max(RELATIVE_TOLERANCE)
        } else {
            RELATIVE_TOLERANCE
        };
        if step <= tolerance * x.abs() || hi - lo <= RELATIVE_TOLERANCE * x.abs() {
            return Ok(x);
        }
    }
    Err(GasError::NoConvergence { quantity, residual })
}

/// Root of `f` between `a` and `b`, where `fa = f(a)` and `fb = f(b)` have opposite
/// signs (or one is zero), by the Illinois variant of regula falsi. `x_tolerance` is
/// the absolute width at which the bracket counts as converged.
pub(crate) fn illinois(
    quantity: &'static str,
    mut f: impl FnMut(f64) -> GasResult<f64>,
    a: f64,
    fa: f64,
    b: f64,
    fb: f64,
    x_tolerance: f64,
) -> GasResult<f64> {
    let mut evaluations = 0;
    let counted = |x: f64| {
        evaluations += 1;
        f(x)
    };
    let root = regula_falsi(quantity, counted, a, fa, b, fb, x_tolerance);
    counters::record_gas_inversion(evaluations);
    root
}

/// The iteration of [`illinois`].
fn regula_falsi(
    quantity: &'static str,
    mut f: impl FnMut(f64) -> GasResult<f64>,
    mut a: f64,
    mut fa: f64,
    mut b: f64,
    mut fb: f64,
    x_tolerance: f64,
) -> GasResult<f64> {
    if fa == 0.0 {
        return Ok(a);
    }
    if fb == 0.0 {
        return Ok(b);
    }
    if fa.signum() == fb.signum() || !(fa.is_finite() && fb.is_finite()) {
        return Err(GasError::NoConvergence {
            quantity,
            residual: fa.abs().min(fb.abs()),
        });
    }
    // Which end was kept last time; regula falsi stalls when one end never moves.
    let mut kept_side = 0i8;
    for _ in 0..MAX_BRACKET_ITERATIONS {
        let mut c = (a * fb - b * fa) / (fb - fa);
        let (low, high) = if a < b { (a, b) } else { (b, a) };
        if !(c > low && c < high) {
            c = 0.5 * (a + b);
        }
        let fc = f(c)?;
        if fc == 0.0 {
            return Ok(c);
        }
        if fc.signum() == fb.signum() {
            // The new point replaces b; a stays: halve its weight if a stayed before.
            b = c;
            fb = fc;
            if kept_side == -1 {
                fa *= 0.5;
            }
            kept_side = -1;
        } else {
            a = b;
            fa = fb;
            b = c;
            fb = fc;
            kept_side = 1;
        }
        if (b - a).abs() <= x_tolerance {
            return Ok(b);
        }
    }
    Err(GasError::NoConvergence {
        quantity,
        residual: fb,
    })
}

/// Maximum of a unimodal function on `[a, b]` by golden-section search; returns the
/// abscissa and the value. `x_tolerance` is the absolute bracket width at the end.
pub(crate) fn golden_maximum(
    mut f: impl FnMut(f64) -> GasResult<f64>,
    mut a: f64,
    mut b: f64,
    x_tolerance: f64,
) -> GasResult<(f64, f64)> {
    let inverse_golden = 0.5 * (5f64.sqrt() - 1.0);
    let mut c = b - inverse_golden * (b - a);
    let mut d = a + inverse_golden * (b - a);
    let mut fc = f(c)?;
    let mut fd = f(d)?;
    while (b - a).abs() > x_tolerance {
        if fc > fd {
            b = d;
            d = c;
            fd = fc;
            c = b - inverse_golden * (b - a);
            fc = f(c)?;
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + inverse_golden * (b - a);
            fd = f(d)?;
        }
    }
    Ok(if fc > fd { (c, fc) } else { (d, fd) })
}

/// Number of Gauss-Legendre nodes per panel.
const GAUSS_NODES: usize = 16;

/// Gauss-Legendre nodes on [-1, 1] and their weights, computed once by Newton
/// iteration on the Legendre polynomial P_16.
fn gauss_legendre() -> &'static [(f64, f64); GAUSS_NODES] {
    static NODES: OnceLock<[(f64, f64); GAUSS_NODES]> = OnceLock::new();
    NODES.get_or_init(|| {
        let n = GAUSS_NODES;
        let mut nodes = [(0.0, 0.0); GAUSS_NODES];
        for (i, node) in nodes.iter_mut().enumerate() {
            let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut derivative = 1.0;
            for _ in 0..100 {
                // Recurrence (k+1) P_{k+1} = (2k+1) x P_k - k P_{k-1}.
                let (mut p_previous, mut p) = (1.0, x);
                for k in 1..n {
                    let k = k as f64;
                    let p_next = ((2.0 * k + 1.0) * x * p - k * p_previous) / (k + 1.0);
                    p_previous = p;
                    p = p_next;
                }
                derivative = n as f64 * (x * p - p_previous) / (x * x - 1.0);
                let step = p / derivative;
                x -= step;
                if step.abs() < 1e-16 {
                    break;
                }
            }
            *node = (x, 2.0 / ((1.0 - x * x) * derivative * derivative));
        }
        nodes
    })
}

/// Integral of `f` over `[a, b]` by composite 16-point Gauss-Legendre quadrature on
/// `panels` equal panels.
pub(crate) fn integrate(
    mut f: impl FnMut(f64) -> GasResult<f64>,
    a: f64,
    b: f64,
    panels: usize,
) -> GasResult<f64> {
    let width = (b - a) / panels as f64;
    let mut sum = 0.0;
    for panel in 0..panels {
        let centre = a + (panel as f64 + 0.5) * width;
        for &(x, w) in gauss_legendre() {
            sum += w * f(centre + 0.5 * width * x)?;
        }
    }
    Ok(0.5 * width * sum)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_legendre_integrates_polynomials_and_exponentials() {
        // Exact for degree <= 31 on one panel; e^x on [0, 3] to round-off.
        let p = integrate(|x| Ok(x.powi(31) + 1.0), 0.0, 1.0, 1).unwrap();
        assert!((p - (1.0 / 32.0 + 1.0)).abs() < 1e-14);
        let e = integrate(|x| Ok(x.exp()), 0.0, 3.0, 2).unwrap();
        assert!((e - (3f64.exp() - 1.0)).abs() < 1e-12);
    }

    #[test]
    fn newton_and_illinois_find_roots() {
        let newton = newton_increasing("x", |x| (x * x * x - 2.0, 3.0 * x * x), 0.0, 2.0, 1.9);
        assert!((newton.unwrap() - 2f64.cbrt()).abs() < 1e-14);
        let cubic = |x: f64| Ok(x * x * x - 2.0);
        let root = illinois("x", cubic, 0.0, -2.0, 2.0, 6.0, 1e-14).unwrap();
        assert!((root - 2f64.cbrt()).abs() < 1e-13);
        let (x, fx) = golden_maximum(|x| Ok(-(x - 0.3) * (x - 0.3)), 0.0, 1.0, 1e-10).unwrap();
        assert!((x - 0.3).abs() < 1e-9 && fx <= 0.0);
    }
}
