//! Reactants of the equilibrium model: element amounts and absolute enthalpy of air at
//! an inlet temperature burning a hydrocarbon fuel C_c H_h at a fuel-air ratio.
//!
//! Air is the frozen US 1976 dry-air mixture of [`crate::gas::species`] (N2, O2, Ar,
//! CO2); its enthalpy is the mole-weighted sum of the species' assigned enthalpies of
//! NASA/TP-2002-211556 at the inlet temperature. The fuel enters at 298.15 K with its
//! enthalpy of formation, so that the products' enthalpy per kg of mixture is
//! `h = (h_air(T_in) + f h_f,fuel) / (1 + f)` (the energy balance of an adiabatic
//! burner, Gordon & McBride, NASA RP-1311, section 2.8).

use super::data::SPECIES;
use super::species::{element_molar_mass, species_index, SpeciesProperties, ELEMENT_COUNT};
use super::{Elements, EquilibriumError, MAX_TEMPERATURE, MIN_TEMPERATURE};
use crate::error::RangeError;
use crate::gas::species::{dry_air_mole_fractions, UNIVERSAL_GAS_CONSTANT};

/// Largest fuel-air ratio accepted (about 2.2 times stoichiometric for Jet-A).
pub const MAX_FUEL_AIR_RATIO: f64 = 0.15;

/// A hydrocarbon fuel C_c H_h by its molecule and its enthalpy of formation at 298.15 K.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EquilibriumFuel {
    carbon_atoms: f64,
    hydrogen_atoms: f64,
    formation_enthalpy: f64,
}

impl EquilibriumFuel {
    /// Jet-A(g) of the NASA Glenn database, C12H23, enthalpy of formation
    /// -249 720.7 J/mol at 298.15 K (record "L 6/88" as carried in Cantera's
    /// nasa_gas.yaml; the enthalpy of its polynomial at 298.15 K). Its lower heating
    /// value with these species data is 43.35 MJ/kg.
    pub const JET_A: EquilibriumFuel = EquilibriumFuel {
        carbon_atoms: 12.0,
        hydrogen_atoms: 23.0,
        formation_enthalpy: -249_720.7,
    };

    /// Fuel C_c H_h with `carbon_atoms` c in (0, 100], `hydrogen_atoms` h in [0, 400]
    /// and enthalpy of formation in J/mol, [-1e7, 1e7].
    pub fn new(
        carbon_atoms: f64,
        hydrogen_atoms: f64,
        formation_enthalpy: f64,
    ) -> Result<Self, RangeError> {
        RangeError::check("fuel carbon atoms per molecule", carbon_atoms, 1e-6, 100.0)?;
        RangeError::check(
            "fuel hydrogen atoms per molecule",
            hydrogen_atoms,
            0.0,
            400.0,
        )?;
        RangeError::check(
            "fuel enthalpy of formation, J/mol",
            formation_enthalpy,
            -1e7,
            1e7,
        )?;
        Ok(Self {
            carbon_atoms,
            hydrogen_atoms,
            formation_enthalpy,
        })
    }

    /// Molar mass, g/mol.
    pub fn molar_mass(&self) -> f64 {
        self.carbon_atoms * element_molar_mass(0) + self.hydrogen_atoms * element_molar_mass(1)
    }

    /// Enthalpy of formation per kg, J/kg.
    pub fn formation_enthalpy_per_kg(&self) -> f64 {
        self.formation_enthalpy / (self.molar_mass() * 1e-3)
    }

    /// Stoichiometric fuel-air ratio with the dry air of [`Reactants::air_and_fuel`]:
    /// the fuel burns to CO2 and H2O with the air's oxygen not bound in its CO2.
    pub fn stoichiometric_fuel_air_ratio(&self) -> f64 {
        let (air, air_molar_mass) = air_composition();
        let free_oxygen: f64 = air
            .iter()
            .map(|&(j, x)| {
                x * 1e3 / air_molar_mass * (SPECIES[j].atoms[2] - 2.0 * SPECIES[j].atoms[0])
            })
            .sum();
        let oxygen_per_kg_fuel =
            (2.0 * self.carbon_atoms + 0.5 * self.hydrogen_atoms) * 1e3 / self.molar_mass();
        free_oxygen / oxygen_per_kg_fuel
    }

    /// Element amounts of 1 kg of fuel, mol/kg.
    fn elements_per_kg(&self) -> [f64; ELEMENT_COUNT] {
        let molecules = 1e3 / self.molar_mass();
        [
            self.carbon_atoms * molecules,
            self.hydrogen_atoms * molecules,
            0.0,
            0.0,
            0.0,
        ]
    }
}

/// Element amounts (mol/kg) and absolute enthalpy (J/kg) of the reactants.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reactants {
    /// Element amounts per kg of mixture.
    pub elements: Elements,
    /// Absolute enthalpy of the mixture, J/kg.
    pub enthalpy: f64,
}

/// Element amounts per kg of dry air and its molar mass (g/mol), with the species
/// indices and mole fractions.
fn air_composition() -> ([(usize, f64); 4], f64) {
    let air = dry_air_mole_fractions().map(|(species, x)| {
        let index = species_index(species.name).expect("air species are in the table");
        (index, x)
    });
    let molar_mass = air
        .iter()
        .map(|&(j, x)| {
            x * (0..ELEMENT_COUNT)
                .map(|e| SPECIES[j].atoms[e] * element_molar_mass(e))
                .sum::<f64>()
        })
        .sum();
    (air, molar_mass)
}

impl Reactants {
    /// Dry air at `air_temperature` (K, 200-6000) burning `fuel` at `fuel_air_ratio`
    /// (kg fuel per kg air, 0-0.15).
    pub fn air_and_fuel(
        air_temperature: f64,
        fuel: &EquilibriumFuel,
        fuel_air_ratio: f64,
    ) -> Result<Self, EquilibriumError> {
        RangeError::check(
            "air temperature, K",
            air_temperature,
            MIN_TEMPERATURE,
            MAX_TEMPERATURE,
        )?;
        RangeError::check("fuel-air ratio", fuel_air_ratio, 0.0, MAX_FUEL_AIR_RATIO)?;
        let (air, air_molar_mass) = air_composition();
        let species = SpeciesProperties::at(air_temperature);
        let mut amounts = [0.0; ELEMENT_COUNT];
        let mut air_enthalpy = 0.0;
        for &(j, x) in &air {
            let moles = x * 1e3 / air_molar_mass;
            for (amount, atoms) in amounts.iter_mut().zip(SPECIES[j].atoms) {
                *amount += moles * atoms;
            }
            air_enthalpy += moles * species.h[j] * UNIVERSAL_GAS_CONSTANT * air_temperature;
        }
        let fuel_elements = fuel.elements_per_kg();
        let scale = 1.0 / (1.0 + fuel_air_ratio);
        let amounts =
            std::array::from_fn(|e| (amounts[e] + fuel_air_ratio * fuel_elements[e]) * scale);
        Ok(Self {
            elements: Elements::new(amounts)?,
            enthalpy: (air_enthalpy + fuel_air_ratio * fuel.formation_enthalpy_per_kg()) * scale,
        })
    }
}
