#!/usr/bin/env python3
"""Frozen against equilibrium expansion through the high-Mach turbofan's turbines at pyCycle's
design point (tests/data/pycycle_highmach/design_stations.json, issue 12 item 3): how much of
the turbine-exit temperature and bypass-ratio difference between tbcc_turbofan.json in Rust
and in pyCycle is the turbines' chemistry.

pyCycle's CEA gas is in chemical equilibrium everywhere, so its turbines expand a gas that
recombines (CO, OH, H, O back into CO2, H2O, O2) as it cools; our turbines expand the burner's
products frozen (docs/gas.md). Here Cantera (GRI-Mech 3.0 species set, its thermodynamic
data) expands the same streams both ways at pyCycle's pressure ratios and efficiencies:
burner exit (Tt4, Pt4, pyCycle's fuel-air ratio, Jet-A H/C 1.9167 burned in dry air) mixed with
the HPT cooling air at the HPT inlet, then the HPT; pyCycle's LPT inlet (station 45) mixed with
the LPT cooling air, then the LPT (both bleeds enter at the inlet pressure, frac_P 1). Each
expansion: isentropic exit state at Pt_in / PR (SP), actual enthalpy drop eff times the
isentropic one, exit temperature from (h, P). Printed: exit temperature and specific work,
frozen and equilibrium, beside pyCycle's exit temperature.

    /work/main/target/pyc-venv/bin/python scripts/pycycle_highmach_turbines.py   (needs cantera)

Last run: HPT exit 1469.01 K frozen, 1474.63 K equilibrium (pyCycle 1475.28 K), work +0.25 %
at equilibrium; LPT exit 1207.83 / 1209.43 K (pyCycle 1209.93 K), work +0.09 %.
"""

import json
from pathlib import Path

import cantera as ct

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "tests" / "data" / "pycycle_highmach" / "design_stations.json"
# Dry air by mole, as CEA's / pyCycle's "Air" (N2, O2, Ar, CO2).
AIR = {"N2": 0.78084, "O2": 0.209476, "AR": 0.00934, "CO2": 0.000314}
HYDROGEN_CARBON = 1.9167  # Jet-A(g), C12H23
MECHANISM = "gri30.yaml"


def gas(temperature, pressure, composition, equilibrium):
    state = ct.Solution(MECHANISM)
    state.TPX = temperature, pressure, composition
    if equilibrium:
        state.equilibrate("TP")
    return state


def products(fuel_air_ratio):
    """Complete-combustion products of CH_1.9167 burned in AIR at `fuel_air_ratio` (mass)."""
    air = gas(300.0, 1e5, AIR, False)
    fuel_moles = fuel_air_ratio / (12.011 + HYDROGEN_CARBON * 1.008) * air.mean_molecular_weight
    x = dict(AIR)
    x["CO2"] += fuel_moles
    x["H2O"] = fuel_moles * HYDROGEN_CARBON / 2.0
    x["O2"] -= fuel_moles * (1.0 + HYDROGEN_CARBON / 4.0)
    return x


def mixed(main, main_flow, cooling, cooling_flow, equilibrium):
    """Adiabatic constant-pressure mixing of two streams (Cantera states), as (X, T)."""
    total = (ct.Quantity(main, mass=main_flow, constant="HP")
             + ct.Quantity(cooling, mass=cooling_flow, constant="HP"))
    if equilibrium:
        total.equilibrate("HP")
    return total.phase.X, total.phase.T


def expand(composition, temperature, pressure, pressure_ratio, efficiency, equilibrium):
    """Exit temperature and specific work of a turbine expansion."""
    state = gas(temperature, pressure, composition, equilibrium)
    h_in, s_in = state.h, state.s
    exit_pressure = pressure / pressure_ratio
    state.SP = s_in, exit_pressure
    if equilibrium:
        state.equilibrate("SP")
    h_out = h_in - efficiency * (h_in - state.h)
    state.HP = h_out, exit_pressure
    if equilibrium:
        state.equilibrate("HP")
    return state.T, h_in - h_out


def main():
    data = json.loads(DATA.read_text())
    stations = {s["station"]: s for s in data["stations"]}
    machines, bleeds = data["machines"], data["bleeds"]
    results = {}
    for equilibrium in (False, True):
        burner = stations["4"]
        cooling = bleeds["hpt_cooling"]
        x, t = mixed(gas(burner["Tt_K"], burner["Pt_Pa"], products(data["burner_FAR"]), equilibrium),
                     burner["W_kg_s"], gas(cooling["Tt_K"], burner["Pt_Pa"], AIR, False),
                     cooling["W_kg_s"], equilibrium)
        hpt = expand(x, t, burner["Pt_Pa"], machines["hpt"]["PR"], machines["hpt"]["eff"], equilibrium)
        # The LPT from pyCycle's own station 45 (its gas: the HPT exit's composition).
        lpt_in = stations["45"]
        cooling = bleeds["lpt_cooling"]
        x, t = mixed(gas(lpt_in["Tt_K"], lpt_in["Pt_Pa"], x, equilibrium), lpt_in["W_kg_s"],
                     gas(cooling["Tt_K"], lpt_in["Pt_Pa"], AIR, False), cooling["W_kg_s"],
                     equilibrium)
        lpt = expand(x, t, lpt_in["Pt_Pa"], machines["lpt"]["PR"], machines["lpt"]["eff"], equilibrium)
        results[equilibrium] = (hpt, lpt)
        print(f"{'equilibrium' if equilibrium else 'frozen':11}: "
              f"HPT exit {hpt[0]:.2f} K (pyCycle {stations['44']['Tt_K']:.2f}), work {hpt[1]:.0f} J/kg; "
              f"LPT exit {lpt[0]:.2f} K (pyCycle {stations['5']['Tt_K']:.2f}), work {lpt[1]:.0f} J/kg")
    for name, index in (("HPT", 0), ("LPT", 1)):
        frozen, equilibrium = results[False][index], results[True][index]
        print(f"{name}: equilibrium / frozen - 1: exit temperature {100 * (equilibrium[0] / frozen[0] - 1):+.3f} %, "
              f"work {100 * (equilibrium[1] / frozen[1] - 1):+.3f} %")


if __name__ == "__main__":
    main()
