//! Species of the equilibrium model: NASA Glenn 9-coefficient polynomials with absolute
//! enthalpies (heats of formation included) and the element matrix.
//!
//! The polynomial form of McBride, Zehe & Gordon, NASA/TP-2002-211556 (2002), eqs. 1-3,
//! the form NASA CEA uses (Gordon & McBride, NASA RP-1311, 1994, eqs. 4.6-4.8):
//!
//! ```text
//! cp/R  = a1 T^-2 + a2 T^-1 + a3 + a4 T + a5 T^2 + a6 T^3 + a7 T^4
//! H/RT  = -a1 T^-2 + a2 ln(T)/T + a3 + a4 T/2 + a5 T^2/3 + a6 T^3/4 + a7 T^4/5 + b1/T
//! S0/R  = -a1 T^-2/2 - a2 T^-1 + a3 ln T + a4 T + a5 T^2/2 + a6 T^3/3 + a7 T^4/4 + b2
//! ```
//!
//! H is the assigned enthalpy of NASA/TP-2002-211556 (the heat of formation at
//! 298.15 K plus the sensible part), S0 the entropy at the standard pressure of 1 bar.
//! The records themselves are in [`super::data`].

use super::data::{SPECIES, SPECIES_COUNT};

/// Elements of the model, in the order of the element arrays.
pub const ELEMENTS: [&str; ELEMENT_COUNT] = ["C", "H", "O", "N", "Ar"];
/// Number of elements.
pub const ELEMENT_COUNT: usize = 5;

/// One species: name, molar mass, atoms per molecule of each element and the
/// coefficients a1..a7, b1, b2 for 200-1000 K and 1000-6000 K.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeciesRecord {
    /// Chemical formula.
    pub name: &'static str,
    /// Molar mass, g/mol.
    pub molar_mass: f64,
    /// Atoms of C, H, O, N, Ar per molecule.
    pub atoms: [f64; ELEMENT_COUNT],
    /// Coefficients for 200-1000 K.
    pub low: [f64; 9],
    /// Coefficients for 1000-6000 K.
    pub high: [f64; 9],
}

/// Dimensionless properties of every species at one temperature: cp/R, H/RT, S0/R.
#[derive(Debug, Clone, Copy)]
pub(crate) struct SpeciesProperties {
    pub cp: [f64; SPECIES_COUNT],
    pub h: [f64; SPECIES_COUNT],
    pub s0: [f64; SPECIES_COUNT],
}

impl SpeciesProperties {
    /// Properties of all species at `t` (K, within the records' 200-6000 K).
    pub fn at(t: f64) -> Self {
        let ln_t = t.ln();
        let inv = 1.0 / t;
        let inv2 = inv * inv;
        let mut out = Self {
            cp: [0.0; SPECIES_COUNT],
            h: [0.0; SPECIES_COUNT],
            s0: [0.0; SPECIES_COUNT],
        };
        for (j, species) in SPECIES.iter().enumerate() {
            let a = if t < 1000.0 {
                &species.low
            } else {
                &species.high
            };
            out.cp[j] =
                a[0] * inv2 + a[1] * inv + a[2] + t * (a[3] + t * (a[4] + t * (a[5] + t * a[6])));
            out.h[j] = -a[0] * inv2
                + a[1] * ln_t * inv
                + a[2]
                + t * (a[3] / 2.0 + t * (a[4] / 3.0 + t * (a[5] / 4.0 + t * a[6] / 5.0)))
                + a[7] * inv;
            out.s0[j] = -0.5 * a[0] * inv2 - a[1] * inv
                + a[2] * ln_t
                + t * (a[3] + t * (a[4] / 2.0 + t * (a[5] / 3.0 + t * a[6] / 4.0)))
                + a[8];
        }
        out
    }
}

/// Index of a species by name.
pub fn species_index(name: &str) -> Option<usize> {
    SPECIES.iter().position(|s| s.name == name)
}

/// Molar mass of an element, g/mol (IUPAC 2007, as in [`crate::gas::species`]).
pub fn element_molar_mass(element: usize) -> f64 {
    [12.0107, 1.00794, 15.9994, 14.0067, 39.948][element]
}
