//! Chemical equilibrium of air and hydrocarbon-fuel products by minimum Gibbs energy.
//!
//! The method is that of NASA CEA (Gordon & McBride, *Computer Program for Calculation
//! of Complex Chemical Equilibrium Compositions and Applications*, NASA RP-1311, 1994):
//! the element-potential (Lagrange multiplier) formulation of the Gibbs minimisation,
//! solved by Newton's method on the corrections of ln n_j, ln n and ln T (RP-1311
//! eqs. 2.24-2.28, reduced to the element potentials), with CEA's step control
//! (eqs. 3.1-3.3). Problems: temperature and pressure given ([`equilibrate_tp`]),
//! enthalpy and pressure ([`equilibrate_hp`], the adiabatic burner) and entropy and
//! pressure ([`equilibrate_sp`], the isentropic nozzle expansion with shifting
//! equilibrium). The equilibrium state ([`EquilibriumState`]) carries h, s, frozen and
//! equilibrium cp, gamma_s, the molar mass and the composition; the equilibrium
//! derivatives are RP-1311 eqs. 2.50-2.71.
//!
//! Species: the 19 C-H-O-N-Ar gases of pyCycle's CEA thermodynamics (Ar, CH4, C2H4, CO,
//! CO2, H, HO2, H2, H2O, H2O2, N, NH3, NO, NO2, NO3, N2, O, OH, O2), NASA Glenn
//! 9-coefficient records (McBride, Zehe & Gordon, NASA/TP-2002-211556), see
//! [`species`] and [`data`]. Condensed species are not included (no soot: the model is
//! valid for fuel-air mixtures that are not far rich of stoichiometric).
//!
//! Valid range: 200-6000 K (the species records), 10 Pa-100 MPa. Outside, and for
//! non-finite inputs, a [`RangeError`] is returned; nothing panics. A solve is
//! allocation-free: all arrays are fixed-size.
//!
//! [`table`] tabulates the equilibrium properties over temperature, pressure and
//! fuel-air ratio for the hot path, with a tested error bound; [`sensible`] puts them on
//! the frozen model's sensible-enthalpy scale for the flow stations; [`isentrope`] and
//! [`rayleigh`] are the nozzle expansion and the constant-area heat addition of the
//! reacting gas.

pub mod data;
mod gibbs;
pub mod isentrope;
pub mod rayleigh;
pub mod reactants;
pub(crate) mod sensible;
pub mod species;
mod state;
pub mod table;

pub use gibbs::{equilibrate_hp, equilibrate_sp, equilibrate_tp};
pub use isentrope::ShiftingIsentrope;
pub use rayleigh::{reacting_rayleigh_heat_addition, ReactingRayleighExit};
pub use reactants::{EquilibriumFuel, Reactants, MAX_FUEL_AIR_RATIO};
pub use state::EquilibriumState;
pub(crate) use table::shared_table;
pub use table::{EquilibriumTable, TableGrid, TabulatedState};

use crate::error::RangeError;
use species::ELEMENT_COUNT;

/// Lowest temperature of the species records, K.
pub const MIN_TEMPERATURE: f64 = 200.0;
/// Highest temperature of the species records, K.
pub const MAX_TEMPERATURE: f64 = 6000.0;
/// Lowest pressure accepted, Pa.
pub const MIN_PRESSURE: f64 = 10.0;
/// Highest pressure accepted, Pa.
pub const MAX_PRESSURE: f64 = 1e8;
/// Standard-state pressure of the species data, Pa (1 bar).
pub const STANDARD_PRESSURE: f64 = 1e5;

/// Why an equilibrium could not be computed.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum EquilibriumError {
    /// An input, or the temperature its solution needs, is outside the valid range.
    #[error(transparent)]
    OutOfRange(#[from] RangeError),
    /// The Newton iteration did not converge (not seen in the tested ranges).
    #[error("chemical equilibrium did not converge in {iterations} iterations")]
    NotConverged {
        /// Iterations made.
        iterations: usize,
    },
}

/// Element amounts of a mixture, mol per kg of mixture, in the order of
/// [`species::ELEMENTS`] (C, H, O, N, Ar).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Elements {
    amounts: [f64; ELEMENT_COUNT],
}

impl Elements {
    /// Element amounts in mol/kg: each finite and not negative, O present (an
    /// oxidiser-free mixture is outside the model), all below 1e3 mol/kg (hydrogen,
    /// the lightest, has 992 mol/kg).
    pub fn new(amounts: [f64; ELEMENT_COUNT]) -> Result<Self, RangeError> {
        for amount in amounts {
            RangeError::check("element amount, mol/kg", amount, 0.0, 1e3)?;
        }
        RangeError::check("oxygen amount, mol/kg", amounts[2], 1e-3, 1e3)?;
        Ok(Self { amounts })
    }

    /// Amounts in mol/kg (C, H, O, N, Ar).
    pub fn amounts(&self) -> [f64; ELEMENT_COUNT] {
        self.amounts
    }
}
