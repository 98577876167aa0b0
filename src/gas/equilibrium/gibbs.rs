//! The Gibbs-energy minimisation: NASA CEA's Newton iteration on the element potentials.
//!
//! Gordon & McBride, NASA RP-1311 (1994). For gases only, with n_j the moles of species
//! j per kg, n their (iterated) total, pi_i the element potentials divided by -RT, the
//! corrections satisfy (eqs. 2.24, 2.26, 2.27, 2.28, with mu_j/RT = H_j/RT - S0_j/R +
//! ln(n_j/n) + ln(p/p0)):
//!
//! ```text
//! sum_i (sum_j a_kj a_ij n_j) pi_i + b_k dln n + (sum_j a_kj n_j H_j/RT) dln T
//!     = b0_k - b_k + sum_j a_kj n_j mu_j/RT                          (each element k)
//! sum_i b_i pi_i + (sum_j n_j - n) dln n + (sum_j n_j H_j/RT) dln T
//!     = n - sum_j n_j + sum_j n_j mu_j/RT
//! HP: sum_i (sum_j a_ij n_j H_j/RT) pi_i + (sum_j n_j H_j/RT) dln n
//!     + (sum_j n_j cp_j/R + sum_j n_j (H_j/RT)^2) dln T
//!     = h0/RT - sum_j n_j H_j/RT + sum_j n_j (H_j/RT) mu_j/RT
//! SP: sum_i (sum_j a_ij n_j S_j/R) pi_i + (sum_j n_j S_j/R) dln n
//!     + (sum_j n_j cp_j/R + sum_j n_j (H_j/RT) S_j/R) dln T
//!     = (s0 - s)/R + n - sum_j n_j + sum_j n_j (S_j/R) mu_j/RT
//! dln n_j = -mu_j/RT + sum_i a_ij pi_i + dln n + (H_j/RT) dln T      (eq. 2.18)
//! ```
//!
//! with S_j = S0_j - R ln(n_j/n) - R ln(p/p0). The step is damped by CEA's control
//! factor (eqs. 3.1-3.3): no major species, n or T changes by more than a factor e^2
//! (e^0.4 for n and T) per iteration, and a trace species (mole fraction below 1e-8)
//! rises at most to 1e-4. The iteration starts from a given neighbouring state, or for a
//! lean mixture from its complete-combustion products at 2000 K; should that not
//! converge, from CEA's own start, equal amounts of all species at 3800 K. Converged when the weighted
//! corrections fall below 1e-9 and dln T below 1e-7 (CEA's 0.5e-5 and 1e-4, tightened
//! since each further Newton step is cheap), after which the trace species take their
//! full step.

use nalgebra::{SMatrix, SVector};

use super::data::{SPECIES, SPECIES_COUNT};
use super::species::{species_index, SpeciesProperties, ELEMENT_COUNT};
use super::state::EquilibriumState;
use super::{
    Elements, EquilibriumError, MAX_PRESSURE, MAX_TEMPERATURE, MIN_PRESSURE, MIN_TEMPERATURE,
    STANDARD_PRESSURE,
};
use crate::error::RangeError;
use crate::gas::species::UNIVERSAL_GAS_CONSTANT;

/// Unknowns of the Newton system: the element potentials, dln n and dln T.
const SIZE: usize = ELEMENT_COUNT + 2;
const MOLES_ROW: usize = ELEMENT_COUNT;
const ENERGY_ROW: usize = ELEMENT_COUNT + 1;
/// Iterations allowed (CEA converges in 10-30 from its cold start).
const MAX_ITERATIONS: usize = 200;
/// ln of the mole fraction below which a species is "trace" (RP-1311 eq. 3.2: 1e-8).
const TRACE_LN_FRACTION: f64 = -18.420_680_743_952_367;
/// ln of the mole fraction a trace species may rise to in one step (eq. 3.2: 1e-4).
const TRACE_STEP_LN_FRACTION: f64 = -9.210_340_371_976_184;
/// Smallest ln of a mole fraction kept (keeps exp(ln n_j) a normal number).
const MIN_LN_FRACTION: f64 = -600.0;
/// Convergence limit of the weighted corrections.
const CONVERGED: f64 = 1e-9;
/// Convergence limit of dln T. Looser than [`CONVERGED`] because the records' low and
/// high fits meet at 1000 K only to about 1e-9 in H/RT: an HP or SP state at the joint
/// has no exact root and the iteration steps across it by that much (1e-7 is 0.1 mK at
/// 1000 K).
const CONVERGED_TEMPERATURE: f64 = 1e-7;
/// Temperature of CEA's cold start, K.
const START_TEMPERATURE: f64 = 3800.0;
/// Total moles of the cold start, mol/kg (CEA's 0.1 mol/g).
const START_TOTAL_MOLES: f64 = 100.0;
/// Temperature of the complete-combustion start, K.
const PRODUCTS_START_TEMPERATURE: f64 = 2000.0;

/// Which pair of state variables is given besides the pressure.
#[derive(Debug, Clone, Copy)]
enum Constraint {
    Temperature(f64),
    /// Absolute enthalpy, J/kg.
    Enthalpy(f64),
    /// Entropy, J/(kg K).
    Entropy(f64),
}

/// Equilibrium at temperature `temperature` (K) and pressure `pressure` (Pa).
/// `start` (optional) is a neighbouring state to start the iteration from.
pub fn equilibrate_tp(
    elements: &Elements,
    temperature: f64,
    pressure: f64,
    start: Option<&EquilibriumState>,
) -> Result<EquilibriumState, EquilibriumError> {
    RangeError::check(
        "temperature, K",
        temperature,
        MIN_TEMPERATURE,
        MAX_TEMPERATURE,
    )?;
    solve(
        elements,
        pressure,
        Constraint::Temperature(temperature),
        start,
    )
}

/// Equilibrium at absolute enthalpy `enthalpy` (J/kg, with heats of formation) and
/// pressure `pressure` (Pa): the adiabatic flame.
pub fn equilibrate_hp(
    elements: &Elements,
    enthalpy: f64,
    pressure: f64,
    start: Option<&EquilibriumState>,
) -> Result<EquilibriumState, EquilibriumError> {
    RangeError::check("enthalpy, J/kg", enthalpy, -1e8, 1e8)?;
    solve(elements, pressure, Constraint::Enthalpy(enthalpy), start)
}

/// Equilibrium at entropy `entropy` (J/(kg K)) and pressure `pressure` (Pa): the
/// isentropic expansion with shifting equilibrium.
pub fn equilibrate_sp(
    elements: &Elements,
    entropy: f64,
    pressure: f64,
    start: Option<&EquilibriumState>,
) -> Result<EquilibriumState, EquilibriumError> {
    RangeError::check("entropy, J/(kg K)", entropy, -1e6, 1e6)?;
    solve(elements, pressure, Constraint::Entropy(entropy), start)
}

/// Iterate state: ln n_j, ln n and T.
struct Iterate {
    ln_moles: [f64; SPECIES_COUNT],
    ln_total: f64,
    temperature: f64,
}

fn solve(
    elements: &Elements,
    pressure: f64,
    constraint: Constraint,
    start: Option<&EquilibriumState>,
) -> Result<EquilibriumState, EquilibriumError> {
    RangeError::check("pressure, Pa", pressure, MIN_PRESSURE, MAX_PRESSURE)?;
    let b0 = elements.amounts();
    let present: [bool; SPECIES_COUNT] = std::array::from_fn(|j| {
        (0..ELEMENT_COUNT).all(|e| SPECIES[j].atoms[e] == 0.0 || b0[e] > 0.0)
    });
    let starts = match start {
        Some(state) => [Some(neighbour_start(state, constraint)), None],
        None => [products_start(&b0, &present, constraint), None],
    };
    let mut result = Err(EquilibriumError::NotConverged { iterations: 0 });
    // The given or estimated start first; CEA's cold start if that does not converge.
    for first in starts
        .into_iter()
        .flatten()
        .chain(std::iter::once(cea_start(&present, constraint)))
    {
        result = iterate(elements, pressure, constraint, &present, first);
        if !matches!(result, Err(EquilibriumError::NotConverged { .. })) {
            break;
        }
    }
    result
}

fn iterate(
    elements: &Elements,
    pressure: f64,
    constraint: Constraint,
    present: &[bool; SPECIES_COUNT],
    mut x: Iterate,
) -> Result<EquilibriumState, EquilibriumError> {
    let b0 = elements.amounts();
    let ln_p = (pressure / STANDARD_PRESSURE).ln();
    let mut pinned = 0;
    for _ in 0..MAX_ITERATIONS {
        let t = x.temperature;
        let species = SpeciesProperties::at(t);
        let moles: [f64; SPECIES_COUNT] =
            std::array::from_fn(|j| if present[j] { x.ln_moles[j].exp() } else { 0.0 });
        let mu: [f64; SPECIES_COUNT] = std::array::from_fn(|j| {
            species.h[j] - species.s0[j] + x.ln_moles[j] - x.ln_total + ln_p
        });
        let (matrix, rhs) = newton_system(&b0, &moles, &mu, &species, &x, ln_p, t, constraint);
        let Some(step) = matrix.lu().solve(&rhs) else {
            break;
        };
        if step.iter().any(|v| !v.is_finite()) {
            break;
        }
        let d_ln_total = step[MOLES_ROW];
        let d_ln_t = step[ENERGY_ROW];
        let d_ln_moles: [f64; SPECIES_COUNT] = std::array::from_fn(|j| {
            let potentials: f64 = (0..ELEMENT_COUNT)
                .map(|i| SPECIES[j].atoms[i] * step[i])
                .sum();
            -mu[j] + potentials + d_ln_total + species.h[j] * d_ln_t
        });
        let total: f64 = moles.iter().sum();
        let mut largest_weighted: f64 = (x.ln_total.exp() * d_ln_total).abs() / total;
        let mut trace_rising = false;
        for j in (0..SPECIES_COUNT).filter(|&j| present[j]) {
            let ln_fraction = x.ln_moles[j] - x.ln_total;
            if ln_fraction > TRACE_LN_FRACTION {
                largest_weighted = largest_weighted.max(moles[j] * d_ln_moles[j].abs() / total);
            } else if ln_fraction + d_ln_moles[j] > TRACE_LN_FRACTION {
                trace_rising = true;
            }
        }
        let converged =
            largest_weighted <= CONVERGED && d_ln_t.abs() <= CONVERGED_TEMPERATURE && !trace_rising;
        let lambda = if converged {
            1.0
        } else {
            control_factor(&x, present, &d_ln_moles, d_ln_total, d_ln_t)
        };
        for j in (0..SPECIES_COUNT).filter(|&j| present[j]) {
            x.ln_moles[j] =
                (x.ln_moles[j] + lambda * d_ln_moles[j]).max(x.ln_total + MIN_LN_FRACTION);
        }
        x.ln_total += lambda * d_ln_total;
        let t_new = x.temperature * (lambda * d_ln_t).exp();
        if !(MIN_TEMPERATURE..=MAX_TEMPERATURE).contains(&t_new) {
            pinned += 1;
            if pinned > 3 {
                return Err(out_of_range(elements, pressure, constraint));
            }
        }
        x.temperature = t_new.clamp(MIN_TEMPERATURE, MAX_TEMPERATURE);
        if converged {
            return Ok(EquilibriumState::from_converged(
                *elements,
                x.temperature,
                pressure,
                present,
                x.ln_moles,
            ));
        }
    }
    Err(EquilibriumError::NotConverged {
        iterations: MAX_ITERATIONS,
    })
}

/// The temperature to start from: the given one for TP, else `guess`.
fn start_temperature(constraint: Constraint, guess: f64) -> f64 {
    match constraint {
        Constraint::Temperature(t) => t,
        _ => guess,
    }
}

/// Start from a neighbouring state.
fn neighbour_start(state: &EquilibriumState, constraint: Constraint) -> Iterate {
    let ln_total = state.total_moles().ln();
    let moles = state.moles();
    Iterate {
        // A species absent from the start gets a trace amount.
        ln_moles: std::array::from_fn(|j| {
            (moles[j].max(1e-30)).ln().max(ln_total + MIN_LN_FRACTION)
        }),
        ln_total,
        temperature: start_temperature(constraint, state.temperature()),
    }
}

/// CEA's cold start: equal amounts of all species, 3800 K.
fn cea_start(present: &[bool; SPECIES_COUNT], constraint: Constraint) -> Iterate {
    let count = present.iter().filter(|&&p| p).count() as f64;
    Iterate {
        ln_moles: [(START_TOTAL_MOLES / count).ln(); SPECIES_COUNT],
        ln_total: START_TOTAL_MOLES.ln(),
        temperature: start_temperature(constraint, START_TEMPERATURE),
    }
}

/// A lean mixture's complete-combustion products (N2, Ar, CO2, H2O, O2) with every
/// other species at a mole fraction of 1e-6, at 2000 K unless T is given; `None` for a
/// mixture with no oxygen to spare.
fn products_start(
    b0: &[f64; ELEMENT_COUNT],
    present: &[bool; SPECIES_COUNT],
    constraint: Constraint,
) -> Option<Iterate> {
    let [carbon, hydrogen, oxygen, nitrogen, argon] = *b0;
    let free_oxygen = 0.5 * (oxygen - 2.0 * carbon - 0.5 * hydrogen);
    if free_oxygen <= 0.0 {
        return None;
    }
    let major = [
        ("N2", 0.5 * nitrogen),
        ("Ar", argon),
        ("CO2", carbon),
        ("H2O", 0.5 * hydrogen),
        ("O2", free_oxygen),
    ];
    let total: f64 = major.iter().map(|(_, n)| n).sum();
    let mut moles = [1e-6 * total; SPECIES_COUNT];
    for (name, n) in major {
        if let Some(j) = species_index(name) {
            moles[j] = n.max(1e-6 * total);
        }
    }
    let total: f64 = (0..SPECIES_COUNT)
        .filter(|&j| present[j])
        .map(|j| moles[j])
        .sum();
    Some(Iterate {
        ln_moles: moles.map(f64::ln),
        ln_total: total.ln(),
        temperature: start_temperature(constraint, PRODUCTS_START_TEMPERATURE),
    })
}

/// The reduced Newton system of RP-1311 eqs. 2.24-2.28 (see the module notes).
#[allow(clippy::too_many_arguments)]
fn newton_system(
    b0: &[f64; ELEMENT_COUNT],
    moles: &[f64; SPECIES_COUNT],
    mu: &[f64; SPECIES_COUNT],
    species: &SpeciesProperties,
    x: &Iterate,
    ln_p: f64,
    t: f64,
    constraint: Constraint,
) -> (SMatrix<f64, SIZE, SIZE>, SVector<f64, SIZE>) {
    let mut a: SMatrix<f64, SIZE, SIZE> = element_block(b0, moles);
    let mut r = SVector::<f64, SIZE>::zeros();
    let total: f64 = moles.iter().sum();
    let n = x.ln_total.exp();
    for (j, record) in SPECIES.iter().enumerate() {
        let (nj, h) = (moles[j], species.h[j]);
        for k in (0..ELEMENT_COUNT).filter(|&k| record.atoms[k] != 0.0) {
            a[(k, ENERGY_ROW)] += record.atoms[k] * nj * h;
            r[k] += record.atoms[k] * nj * (mu[j] - 1.0);
        }
        a[(MOLES_ROW, ENERGY_ROW)] += nj * h;
        r[MOLES_ROW] += nj * mu[j];
    }
    for k in (0..ELEMENT_COUNT).filter(|&k| b0[k] > 0.0) {
        // b0_k - b_k + sum a_kj n_j mu_j: b_k was subtracted term by term above.
        r[k] += b0[k];
    }
    a[(MOLES_ROW, MOLES_ROW)] = total - n;
    r[MOLES_ROW] += n - total;
    match constraint {
        Constraint::Temperature(_) => a[(ENERGY_ROW, ENERGY_ROW)] = 1.0,
        Constraint::Enthalpy(h0) => {
            let mut enthalpy = 0.0;
            for (j, record) in SPECIES.iter().enumerate() {
                let (nj, h) = (moles[j], species.h[j]);
                for i in 0..ELEMENT_COUNT {
                    a[(ENERGY_ROW, i)] += record.atoms[i] * nj * h;
                }
                a[(ENERGY_ROW, ENERGY_ROW)] += nj * (species.cp[j] + h * h);
                enthalpy += nj * h;
                r[ENERGY_ROW] += nj * h * mu[j];
            }
            a[(ENERGY_ROW, MOLES_ROW)] = enthalpy;
            r[ENERGY_ROW] += h0 / (UNIVERSAL_GAS_CONSTANT * t) - enthalpy;
        }
        Constraint::Entropy(s0) => {
            let mut entropy = 0.0;
            for (j, record) in SPECIES.iter().enumerate() {
                let nj = moles[j];
                if nj == 0.0 {
                    continue;
                }
                let s = species.s0[j] - (x.ln_moles[j] - x.ln_total) - ln_p;
                for i in 0..ELEMENT_COUNT {
                    a[(ENERGY_ROW, i)] += record.atoms[i] * nj * s;
                }
                a[(ENERGY_ROW, ENERGY_ROW)] += nj * (species.cp[j] + species.h[j] * s);
                entropy += nj * s;
                r[ENERGY_ROW] += nj * s * mu[j];
            }
            a[(ENERGY_ROW, MOLES_ROW)] = entropy;
            r[ENERGY_ROW] += s0 / UNIVERSAL_GAS_CONSTANT - entropy + n - total;
        }
    }
    (a, r)
}

/// The element block shared by the Newton system and the derivative systems (RP-1311
/// eqs. 2.24 and 2.56): `sum_j a_kj a_ij n_j` for elements k, i and `b_k = sum_j a_kj
/// n_j` in row and column `ELEMENT_COUNT`. An element absent from the mixture gets a
/// unit diagonal, so that its potential is zero.
pub(crate) fn element_block<const N: usize>(
    b0: &[f64; ELEMENT_COUNT],
    moles: &[f64; SPECIES_COUNT],
) -> SMatrix<f64, N, N> {
    let mut a = SMatrix::<f64, N, N>::zeros();
    for (record, &nj) in SPECIES.iter().zip(moles).filter(|(_, &nj)| nj != 0.0) {
        for k in (0..ELEMENT_COUNT).filter(|&k| record.atoms[k] != 0.0) {
            let akj = record.atoms[k];
            for i in 0..ELEMENT_COUNT {
                a[(k, i)] += akj * record.atoms[i] * nj;
            }
            a[(k, ELEMENT_COUNT)] += akj * nj;
            a[(ELEMENT_COUNT, k)] += akj * nj;
        }
    }
    for k in (0..ELEMENT_COUNT).filter(|&k| b0[k] == 0.0) {
        a[(k, k)] = 1.0;
    }
    a
}

/// CEA's control factor lambda (RP-1311 eqs. 3.1-3.3).
fn control_factor(
    x: &Iterate,
    present: &[bool; SPECIES_COUNT],
    d_ln_moles: &[f64; SPECIES_COUNT],
    d_ln_total: f64,
    d_ln_t: f64,
) -> f64 {
    let mut largest = 5.0 * d_ln_t.abs().max(d_ln_total.abs());
    let mut lambda: f64 = 1.0;
    for j in (0..SPECIES_COUNT).filter(|&j| present[j]) {
        let ln_fraction = x.ln_moles[j] - x.ln_total;
        if ln_fraction > TRACE_LN_FRACTION {
            largest = largest.max(d_ln_moles[j].abs());
        } else if d_ln_moles[j] >= 0.0 {
            let rise = d_ln_moles[j] - d_ln_total;
            if rise > 0.0 {
                lambda = lambda.min(((TRACE_STEP_LN_FRACTION - ln_fraction) / rise).abs());
            }
        }
    }
    if largest > 2.0 {
        lambda = lambda.min(2.0 / largest);
    }
    lambda
}

/// The range error of an enthalpy or entropy whose equilibrium temperature lies
/// outside the species records' range: the valid range is the property's values at
/// the two temperature limits.
fn out_of_range(elements: &Elements, pressure: f64, constraint: Constraint) -> EquilibriumError {
    let at = |t| equilibrate_tp(elements, t, pressure, None);
    let (quantity, value, property): (_, _, fn(&EquilibriumState) -> f64) = match constraint {
        Constraint::Enthalpy(h) => ("enthalpy, J/kg", h, EquilibriumState::enthalpy),
        Constraint::Entropy(s) => ("entropy, J/(kg K)", s, EquilibriumState::entropy),
        Constraint::Temperature(t) => ("temperature, K", t, EquilibriumState::temperature),
    };
    match (at(MIN_TEMPERATURE), at(MAX_TEMPERATURE)) {
        (Ok(low), Ok(high)) => RangeError {
            quantity,
            value,
            min: property(&low),
            max: property(&high),
        }
        .into(),
        (Err(error), _) | (_, Err(error)) => error,
    }
}
