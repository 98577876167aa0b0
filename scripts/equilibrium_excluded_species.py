#!/usr/bin/env python3
"""Checks which gases the equilibrium model leaves out matter: solves the equilibrium of
air and Jet-A(g) with Cantera (3.2, PyPI) over all 147 C-H-O-N-Ar gases of its
nasa_gas.yaml (the NASA Glenn database) at the adiabatic flame and at 3000 K, inlet
300 and 1200 K, fuel-air ratio 0.01-0.0676, 0.1-10 atm, and prints the largest mole
fractions of the species not among the model's 19 (docs/gas.md, section 9.6).

    target/pyc-venv/bin/python scripts/equilibrium_excluded_species.py
(the venv as in scripts/equilibrium_reference.py, plus: pip install cantera)
"""

import cantera as ct

MODEL = {"Ar", "CH4", "C2H4", "CO", "CO2", "H", "HO2", "H2", "H2O", "H2O2", "N", "NH3", "NO",
         "NO2", "NO3", "N2", "O", "OH", "O2"}
AIR = {"N2": 0.78084, "O2": 0.209476, "Ar": 0.00934, "CO2": 0.000314}
FUEL = "Jet-A(g)"


def main():
    species = [s for s in ct.Species.list_from_file("nasa_gas.yaml")
               if set(s.composition) <= {"C", "H", "O", "N", "Ar"}]
    gas = ct.Solution(thermo="ideal-gas", species=species)
    largest = {}
    for t_in in (300.0, 1200.0):
        for far in (0.01, 0.03, 0.05, 0.0676):
            for p_atm in (0.1, 1.0, 10.0):
                p = p_atm * ct.one_atm
                gas.TPX = t_in, p, AIR
                moles = {name: x / gas.mean_molecular_weight for name, x in AIR.items()}
                moles[FUEL] = far / gas.molecular_weights[gas.species_index(FUEL)]
                gas.TPX = t_in, p, moles
                gas.equilibrate("HP")
                for t in (gas.T, 3000.0):
                    gas.TP = t, p
                    gas.equilibrate("TP")
                    for name, x in zip(gas.species_names, gas.X):
                        if name not in MODEL and x > largest.get(name, (0.0,))[0]:
                            largest[name] = (x, t_in, far, p_atm, round(t))
    print(f"{len(species)} species; largest mole fractions of those left out:")
    for name, (x, t_in, far, p_atm, t) in sorted(largest.items(), key=lambda kv: -kv[1][0])[:8]:
        print(f"  {name:6} {x:.2e}  (T_in {t_in:.0f} K, f {far}, {p_atm} atm, T {t} K)")


if __name__ == "__main__":
    main()
