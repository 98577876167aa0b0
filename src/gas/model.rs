//! Working-fluid model: air plus the frozen, complete lean-combustion products of a
//! hydrocarbon fuel CH_y at any fuel-air ratio up to stoichiometric.
//!
//! Lean complete combustion, per mole of carbon:
//! `CH_y + (1 + y/4) O2 -> CO2 + (y/2) H2O`, with the air's N2, Ar and CO2 inert and
//! the remaining O2 left over. The products of 1 kg of air burning f kg of fuel are a
//! mass blend of unburnt air and stoichiometric products, with the mass fraction of
//! the latter `w = f (1 + f_st) / (f_st (1 + f))`; mass-specific properties are linear
//! in mass fractions, so the mixture's polynomial coefficients are the same blend of
//! the two precomputed sets (16 multiply-adds per fuel-air ratio).
//!
//! Default fuel, Jet-A: the C12H23 surrogate of the NASA Glenn/CEA database (McBride,
//! Zehe & Gordon, NASA/TP-2002-211556, species "Jet-A(L)"), H/C = 23/12 = 1.9167, and a
//! lower heating value of 43.2 MJ/kg, the typical value of the CRC *Handbook of
//! Aviation Fuel Properties* (CRC Report 635, 2004; ASTM D1655 requires at least
//! 42.8 MJ/kg).
//!
//! [`Chemistry`] selects the chemistry: these frozen products (the default) or chemical
//! equilibrium from the burners on ([`super::burner`], [`super::FlowStation`]).

use super::error::{GasError, GasResult};
use super::species::{dry_air_mole_fractions, CARBON_MOLAR_MASS, HYDROGEN_MOLAR_MASS};
use super::thermo::Gas;
use crate::error::RangeError;
use serde::{Deserialize, Serialize};

/// Which chemistry the burners and nozzles of a [`GasModel`] use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Chemistry {
    /// Frozen complete lean-combustion products (this module), heat release from the
    /// fuel's lower heating value: fast, and the default.
    #[default]
    Frozen,
    /// Chemical equilibrium (`gas::equilibrium`, NASA CEA's method, tabulated). Each
    /// burner's exit temperature is that of the equilibrium products, with the heat
    /// release from the absolute enthalpies of air, fuel (Jet-A(g) of the NASA Glenn
    /// data, 43.35 MJ/kg) and products ([`super::burner`]); in the turbofan every station
    /// from the burner on carries equilibrium thermodynamics ([`super::FlowStation`]:
    /// turbines expand with shifting equilibrium, the mixer and ducts balance equilibrium
    /// enthalpies); the turbofan, ramjet and shared nozzles expand with shifting
    /// equilibrium from their total state ([`super::nozzle`]). The ramjet's Rayleigh heat
    /// addition and the shared nozzle's mixing still work on the frozen products of the
    /// equilibrium temperature.
    Equilibrium,
}

impl Chemistry {
    /// True for [`Chemistry::Frozen`] (the default, left out of written definitions).
    pub fn is_frozen(&self) -> bool {
        *self == Chemistry::Frozen
    }
}

/// A hydrocarbon fuel CH_y described by its hydrogen-to-carbon molar ratio y and its
/// lower heating value (water as vapour, at 298.15 K).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fuel {
    hydrogen_carbon_ratio: f64,
    lower_heating_value: f64,
}

impl Fuel {
    /// Jet-A: H/C = 23/12 (C12H23), LHV = 43.2 MJ/kg (sources in the module notes).
    pub const JET_A: Fuel = Fuel {
        hydrogen_carbon_ratio: 23.0 / 12.0,
        lower_heating_value: 43.2e6,
    };

    /// Fuel CH_y with `hydrogen_carbon_ratio` y in [0, 4] and `lower_heating_value`
    /// in J/kg, (0, 1.5e8].
    pub fn new(hydrogen_carbon_ratio: f64, lower_heating_value: f64) -> GasResult<Fuel> {
        RangeError::check(
            "hydrogen-to-carbon molar ratio",
            hydrogen_carbon_ratio,
            0.0,
            4.0,
        )?;
        RangeError::check("lower heating value, J/kg", lower_heating_value, 1.0, 1.5e8)?;
        Ok(Fuel {
            hydrogen_carbon_ratio,
            lower_heating_value,
        })
    }

    /// Hydrogen-to-carbon molar ratio y of CH_y.
    pub fn hydrogen_carbon_ratio(&self) -> f64 {
        self.hydrogen_carbon_ratio
    }

    /// Lower heating value, J/kg.
    pub fn lower_heating_value(&self) -> f64 {
        self.lower_heating_value
    }

    /// Molar mass of CH_y per carbon atom, g/mol.
    fn molar_mass_per_carbon(&self) -> f64 {
        CARBON_MOLAR_MASS + self.hydrogen_carbon_ratio * HYDROGEN_MOLAR_MASS
    }

    /// Moles of carbon burnt stoichiometrically per mole of dry air.
    fn stoichiometric_carbon_per_mole_air(&self) -> f64 {
        let oxygen = dry_air_mole_fractions()[1].1;
        oxygen / (1.0 + 0.25 * self.hydrogen_carbon_ratio)
    }

    /// Stoichiometric fuel-air ratio with dry air, kg fuel per kg air.
    pub fn stoichiometric_fuel_air_ratio(&self) -> f64 {
        let air_molar_mass: f64 = dry_air_mole_fractions()
            .iter()
            .map(|(s, x)| s.molar_mass * x)
            .sum();
        self.stoichiometric_carbon_per_mole_air() * self.molar_mass_per_carbon() / air_molar_mass
    }
}

/// The working fluid of an engine: which gas model, and the fuel whose products it
/// carries. Produces the [`Gas`] of any fuel-air ratio from 0 to stoichiometric.
///
/// With the calorically perfect model the gas properties do not depend on the
/// fuel-air ratio (the fuel still sets the stoichiometric limit and the heating value).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GasModel {
    air: Gas,
    stoichiometric_products: Gas,
    fuel: Fuel,
    stoichiometric_fuel_air_ratio: f64,
    chemistry: Chemistry,
}

impl GasModel {
    /// Thermally perfect air and frozen lean products of `fuel`.
    pub fn thermally_perfect(fuel: Fuel) -> GasModel {
        let air = dry_air_mole_fractions();
        let carbon = fuel.stoichiometric_carbon_per_mole_air();
        let [(n2, x_n2), _oxygen, (ar, x_ar), (co2, x_co2)] = air;
        let products = [
            (n2, x_n2),
            (ar, x_ar),
            (co2, x_co2 + carbon),
            (
                super::species::H2O,
                0.5 * fuel.hydrogen_carbon_ratio * carbon,
            ),
        ];
        let stoichiometric_fuel_air_ratio = fuel.stoichiometric_fuel_air_ratio();
        GasModel {
            air: Gas::thermally_perfect_air(),
            stoichiometric_products: Gas::from_moles(&products, stoichiometric_fuel_air_ratio),
            fuel,
            stoichiometric_fuel_air_ratio,
            chemistry: Chemistry::Frozen,
        }
    }

    /// Thermally perfect air with Jet-A products: the default working fluid.
    pub fn thermally_perfect_jet_a() -> GasModel {
        GasModel::thermally_perfect(Fuel::JET_A)
    }

    /// Calorically perfect gas of constant `cp` and `gamma` for air and products alike.
    pub fn calorically_perfect(cp: f64, gamma: f64, fuel: Fuel) -> GasResult<GasModel> {
        let gas = Gas::calorically_perfect(cp, gamma)?;
        Ok(GasModel {
            air: gas,
            stoichiometric_products: gas,
            fuel,
            stoichiometric_fuel_air_ratio: fuel.stoichiometric_fuel_air_ratio(),
            chemistry: Chemistry::Frozen,
        })
    }

    /// Calorically perfect air (cp = 1004.5 J/(kg K), gamma = 1.4) burning Jet-A.
    pub fn calorically_perfect_jet_a() -> GasModel {
        let gas = Gas::calorically_perfect_air();
        GasModel {
            air: gas,
            stoichiometric_products: gas,
            fuel: Fuel::JET_A,
            stoichiometric_fuel_air_ratio: Fuel::JET_A.stoichiometric_fuel_air_ratio(),
            chemistry: Chemistry::Frozen,
        }
    }

    /// The same working fluid with `chemistry`.
    pub fn with_chemistry(self, chemistry: Chemistry) -> GasModel {
        GasModel { chemistry, ..self }
    }

    /// The chemistry of the burners and of the stations downstream of them.
    pub fn chemistry(&self) -> Chemistry {
        self.chemistry
    }

    /// The gas of fuel-air ratio `fuel_air_ratio` (kg fuel per kg air, 0 = air).
    /// Above stoichiometric an error is returned (rich products are out of scope).
    #[inline]
    pub fn gas(&self, fuel_air_ratio: f64) -> GasResult<Gas> {
        let stoichiometric = self.stoichiometric_fuel_air_ratio;
        // A stoichiometric mixture rebuilt from flows (W_f / W_a) may land an ulp above.
        let fuel_air_ratio = if fuel_air_ratio > stoichiometric
            && fuel_air_ratio <= stoichiometric * (1.0 + 1e-12)
        {
            stoichiometric
        } else {
            fuel_air_ratio
        };
        if !(fuel_air_ratio >= 0.0 && fuel_air_ratio <= stoichiometric) {
            return Err(GasError::OutOfRange(RangeError {
                quantity: "fuel-air ratio",
                value: fuel_air_ratio,
                min: 0.0,
                max: stoichiometric,
            }));
        }
        let products_mass_fraction = self.products_mass_fraction(fuel_air_ratio);
        Ok(self.air.blend(
            &self.stoichiometric_products,
            products_mass_fraction,
            fuel_air_ratio,
        ))
    }

    /// Mass fraction of stoichiometric products in the products of `fuel_air_ratio`.
    fn products_mass_fraction(&self, fuel_air_ratio: f64) -> f64 {
        let stoichiometric = self.stoichiometric_fuel_air_ratio;
        fuel_air_ratio * (1.0 + stoichiometric) / (stoichiometric * (1.0 + fuel_air_ratio))
    }

    /// The gas of zero fuel-air ratio.
    pub fn air(&self) -> Gas {
        self.air
    }

    /// The fuel burnt by this model.
    pub fn fuel(&self) -> Fuel {
        self.fuel
    }

    /// Stoichiometric fuel-air ratio, kg fuel per kg air.
    pub fn stoichiometric_fuel_air_ratio(&self) -> f64 {
        self.stoichiometric_fuel_air_ratio
    }

    /// Sensible enthalpy at `t` of the products of 1 kg of air burning `f` kg of
    /// fuel, `(1 + f) h(f, T)`, written as `h_air(T) + f k(T)`; returns `(h_air, k)`.
    /// The burner's energy balance is linear in f through this split.
    pub(crate) fn enthalpy_per_kg_air(&self, t: f64) -> GasResult<(f64, f64)> {
        let h_air = self.air.enthalpy(t)?;
        let h_products = self.stoichiometric_products.enthalpy(t)?;
        let stoichiometric = self.stoichiometric_fuel_air_ratio;
        // (1+f)[h_air + w (h_p - h_air)] with w (1+f) = f (1+f_st)/f_st.
        let k = h_air + (1.0 + stoichiometric) / stoichiometric * (h_products - h_air);
        Ok((h_air, k))
    }
}
