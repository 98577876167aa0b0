//! A converged equilibrium state and its thermodynamic properties.
//!
//! Gordon & McBride, NASA RP-1311 (1994), section 2.5. Per kg of mixture, with n_j the
//! moles of species j, n = sum n_j and R the universal gas constant:
//!
//! ```text
//! h = R T sum_j n_j H_j/RT                     (absolute, with heats of formation)
//! s = R sum_j n_j (S0_j/R - ln(n_j/n) - ln(p/p0))
//! cp_frozen = R sum_j n_j cp_j/R
//! ```
//!
//! The equilibrium derivatives solve (eqs. 2.56-2.58, gases only)
//!
//! ```text
//! sum_i (sum_j a_kj a_ij n_j) pi_i' + b_k (dln n)' = -sum_j a_kj n_j H_j/RT  | sum_j a_kj n_j
//! sum_i b_i pi_i'                                  = -sum_j n_j H_j/RT      | n
//! ```
//!
//! for the temperature derivative (left right-hand side, ' = d/dln T at constant p)
//! and the pressure derivative (right one, ' = d/dln p at constant T). Then (eqs.
//! 2.50, 2.51, 2.59, 2.70, 2.71)
//!
//! ```text
//! (dln V/dln T)_p = 1 + (dln n/dln T)_p,   (dln V/dln p)_T = -1 + (dln n/dln p)_T
//! cp_eq/R = sum_i (sum_j a_ij n_j H_j/RT) pi_T,i + (sum_j n_j H_j/RT) (dln n/dln T)_p
//!           + sum_j n_j cp_j/R + sum_j n_j (H_j/RT)^2
//! cv = cp_eq + n R (dln V/dln T)^2 / (dln V/dln p)
//! gamma_s = -(cp_eq/cv) / (dln V/dln p)_T,  a^2 = n R T gamma_s
//! ```

use nalgebra::{SMatrix, SVector};

use super::data::{SPECIES, SPECIES_COUNT};
use super::gibbs::element_block;
use super::species::{species_index, SpeciesProperties, ELEMENT_COUNT};
use super::{Elements, STANDARD_PRESSURE};
use crate::gas::species::UNIVERSAL_GAS_CONSTANT;

const SIZE: usize = ELEMENT_COUNT + 1;

/// Chemical-equilibrium state of a gas mixture with its properties. Mass-specific
/// quantities are per kg of mixture; `Copy`, no heap.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EquilibriumState {
    elements: Elements,
    temperature: f64,
    pressure: f64,
    moles: [f64; SPECIES_COUNT],
    total_moles: f64,
    enthalpy: f64,
    entropy: f64,
    cp_frozen: f64,
    cp_equilibrium: f64,
    dlnv_dlnt: f64,
    dlnv_dlnp: f64,
}

impl EquilibriumState {
    /// The state and its properties from the converged amounts (ln n_j, mol/kg).
    pub(crate) fn from_converged(
        elements: Elements,
        temperature: f64,
        pressure: f64,
        present: &[bool; SPECIES_COUNT],
        ln_moles: [f64; SPECIES_COUNT],
    ) -> Self {
        let moles: [f64; SPECIES_COUNT] =
            std::array::from_fn(|j| if present[j] { ln_moles[j].exp() } else { 0.0 });
        let total: f64 = moles.iter().sum();
        let species = SpeciesProperties::at(temperature);
        let ln_p = (pressure / STANDARD_PRESSURE).ln();
        let r = UNIVERSAL_GAS_CONSTANT;
        let mut enthalpy = 0.0;
        let mut entropy = 0.0;
        let mut cp_frozen = 0.0;
        let mut enthalpy_squared = 0.0;
        for j in (0..SPECIES_COUNT).filter(|&j| moles[j] > 0.0) {
            let nj = moles[j];
            enthalpy += nj * species.h[j];
            entropy += nj * (species.s0[j] - (nj / total).ln() - ln_p);
            cp_frozen += nj * species.cp[j];
            enthalpy_squared += nj * species.h[j] * species.h[j];
        }
        let (d_t, d_p) = derivatives(&elements, &moles, &species);
        let mut reaction_cp = d_t[ELEMENT_COUNT] * enthalpy + enthalpy_squared;
        for j in 0..SPECIES_COUNT {
            let potentials: f64 = (0..ELEMENT_COUNT)
                .map(|i| SPECIES[j].atoms[i] * d_t[i])
                .sum();
            reaction_cp += moles[j] * species.h[j] * potentials;
        }
        Self {
            elements,
            temperature,
            pressure,
            moles,
            total_moles: total,
            enthalpy: enthalpy * r * temperature,
            entropy: entropy * r,
            cp_frozen: cp_frozen * r,
            cp_equilibrium: (cp_frozen + reaction_cp) * r,
            dlnv_dlnt: 1.0 + d_t[ELEMENT_COUNT],
            dlnv_dlnp: -1.0 + d_p[ELEMENT_COUNT],
        }
    }

    /// Element amounts, mol/kg.
    pub fn elements(&self) -> &Elements {
        &self.elements
    }

    /// Temperature, K.
    pub fn temperature(&self) -> f64 {
        self.temperature
    }

    /// Pressure, Pa.
    pub fn pressure(&self) -> f64 {
        self.pressure
    }

    /// Moles of each species per kg, in the order of [`super::data::SPECIES`].
    pub fn moles(&self) -> [f64; SPECIES_COUNT] {
        self.moles
    }

    /// Total moles per kg, mol/kg.
    pub fn total_moles(&self) -> f64 {
        self.total_moles
    }

    /// Mole fraction of each species, in the order of [`super::data::SPECIES`].
    pub fn mole_fractions(&self) -> [f64; SPECIES_COUNT] {
        self.moles.map(|n| n / self.total_moles)
    }

    /// Mole fraction of the species `name` (zero for a name not in the model).
    pub fn mole_fraction(&self, name: &str) -> f64 {
        species_index(name).map_or(0.0, |j| self.moles[j] / self.total_moles)
    }

    /// Molar mass, g/mol.
    pub fn molar_mass(&self) -> f64 {
        1e3 / self.total_moles
    }

    /// Specific gas constant, J/(kg K).
    pub fn gas_constant(&self) -> f64 {
        self.total_moles * UNIVERSAL_GAS_CONSTANT
    }

    /// Density, kg/m^3.
    pub fn density(&self) -> f64 {
        self.pressure / (self.gas_constant() * self.temperature)
    }

    /// Absolute enthalpy (heats of formation included), J/kg.
    pub fn enthalpy(&self) -> f64 {
        self.enthalpy
    }

    /// Entropy, J/(kg K) (NASA/TP-2002-211556 standard-state entropies, 1 bar).
    pub fn entropy(&self) -> f64 {
        self.entropy
    }

    /// Frozen specific heat at constant pressure, J/(kg K).
    pub fn cp_frozen(&self) -> f64 {
        self.cp_frozen
    }

    /// Frozen ratio of specific heats.
    pub fn gamma_frozen(&self) -> f64 {
        self.cp_frozen / (self.cp_frozen - self.gas_constant())
    }

    /// Equilibrium (shifting) specific heat at constant pressure, J/(kg K).
    pub fn cp_equilibrium(&self) -> f64 {
        self.cp_equilibrium
    }

    /// Equilibrium specific heat at constant volume, J/(kg K) (RP-1311 eq. 2.70).
    pub fn cv_equilibrium(&self) -> f64 {
        self.cp_equilibrium + self.gas_constant() * self.dlnv_dlnt.powi(2) / self.dlnv_dlnp
    }

    /// Isentropic exponent with shifting equilibrium, gamma_s = -(dln p/dln V)_s
    /// (RP-1311 eq. 2.71).
    pub fn gamma_s(&self) -> f64 {
        -self.cp_equilibrium / self.cv_equilibrium() / self.dlnv_dlnp
    }

    /// (dln V/dln T) at constant pressure.
    pub fn dlnv_dlnt(&self) -> f64 {
        self.dlnv_dlnt
    }

    /// (dln V/dln p) at constant temperature.
    pub fn dlnv_dlnp(&self) -> f64 {
        self.dlnv_dlnp
    }

    /// Equilibrium speed of sound, m/s.
    pub fn speed_of_sound(&self) -> f64 {
        (self.gamma_s() * self.gas_constant() * self.temperature).sqrt()
    }
}

/// Solutions (pi_i', dln n') of the temperature and pressure derivative systems.
fn derivatives(
    elements: &Elements,
    moles: &[f64; SPECIES_COUNT],
    species: &SpeciesProperties,
) -> ([f64; SIZE], [f64; SIZE]) {
    let a: SMatrix<f64, SIZE, SIZE> = element_block(&elements.amounts(), moles);
    let mut rhs_t = SVector::<f64, SIZE>::zeros();
    let mut rhs_p = SVector::<f64, SIZE>::zeros();
    for (j, record) in SPECIES.iter().enumerate() {
        let nj = moles[j];
        for k in 0..ELEMENT_COUNT {
            rhs_t[k] -= record.atoms[k] * nj * species.h[j];
            rhs_p[k] += record.atoms[k] * nj;
        }
        rhs_t[ELEMENT_COUNT] -= nj * species.h[j];
        rhs_p[ELEMENT_COUNT] += nj;
    }
    let lu = a.lu();
    // The matrix is the element block of the converged Newton system, regular there.
    let solve = |rhs: &SVector<f64, SIZE>| {
        let x = lu.solve(rhs).unwrap_or_else(SVector::zeros);
        std::array::from_fn(|i| x[i])
    };
    (solve(&rhs_t), solve(&rhs_p))
}
