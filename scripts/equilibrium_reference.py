#!/usr/bin/env python3
"""Makes tests/data/equilibrium_pycycle.csv: chemical-equilibrium states of air and Jet-A
products computed by pyCycle's CEA-method solver (om-pycycle 4.4.0, Gibbs minimisation on the
NASA Glenn species data), the reference of tests/gas_equilibrium.rs.

Three kinds of case, each on the same reactants:
* hp: adiabatic flame, air at T_in (frozen US 1976 dry air) burning Jet-A(g) at 298.15 K at
  fuel-air ratio f and pressure p; fuel-air ratio 0.01-0.067, inlet 300-1200 K, 1-10 atm;
* tp: equilibrium at given T and p (1000-3000 K, 0.1-10 atm) for f = 0, 0.03, 0.0676;
* sp: isentropic expansion of the hp state at 900 K, 10 atm to lower pressures.

pyCycle's standard-state pressure is 1 atm (pycycle.constants.P_REF) where the NASA species
data and CEA use 1 bar, so its entropies differ from the model's by R ln(1.01325) per mole
and its dissociation is that of a 1.3 % higher pressure; the test therefore compares end
temperatures of expansions rather than entropies.

Reactant definitions (the Rust test builds the same ones):
* air: N2 0.78084, O2 0.209476, Ar 0.00934, CO2 0.000314 by mole, normalised (US 1976);
* fuel: C12H23, enthalpy of formation -249720.7 J/mol at 298.15 K (the Jet-A(g) "L 6/88"
  record of the NASA Glenn / Burcat data as shipped in Cantera's nasa_gas.yaml);
* atomic weights C 12.0107, H 1.00794, O 15.9994, N 14.0067, Ar 39.948 (IUPAC 2007).
Enthalpies are absolute (with heats of formation), J/kg. The element amounts b0 (mol/kg) and
the mixture enthalpy or entropy are written with each case, so the test can also pose
exactly the problem pyCycle solved.

    target/pyc-venv/bin/python scripts/equilibrium_reference.py
(the venv: python3 -m venv target/pyc-venv; target/pyc-venv/bin/pip install
om-pycycle==4.4.0 'numpy<2.4'). Takes about 15 s.
"""

import csv
import math
from pathlib import Path

import numpy as np
import openmdao.api as om
from pycycle.thermo.cea import species_data
from pycycle.thermo.cea.thermo_data import janaf
from pycycle.thermo.thermo import Thermo

OUT = Path(__file__).resolve().parents[1] / "tests" / "data" / "equilibrium_pycycle.csv"
R = 8.314462618  # J/(mol K), CODATA 2018 (pyCycle's own constant differs by < 1e-6)
ATM = 101325.0
WEIGHT = {"C": 12.0107, "H": 1.00794, "O": 15.9994, "N": 14.0067, "Ar": 39.948}
AIR = {"N2": 0.78084, "O2": 0.209476, "Ar": 0.00934, "CO2": 0.000314}
FUEL_ATOMS = {"C": 12.0, "H": 23.0}
FUEL_FORMATION_ENTHALPY = -249720.7  # J/mol
ELEMENTS = ["Ar", "C", "H", "N", "O"]  # pyCycle's (sorted) element order
SPECIES_OUT = ["N2", "O2", "Ar", "CO2", "H2O", "CO", "H2", "OH", "H", "O", "NO", "NO2"]


def species_h_over_r(name, t):
    """Absolute enthalpy / R of one species (K), NASA 9-coefficient form."""
    record = janaf.products[name]
    a = record["coeffs"][0 if t < 1000.0 else 1]
    return (-a[0] / t + a[1] * math.log(t) + a[2] * t + a[3] * t**2 / 2 + a[4] * t**3 / 3
            + a[5] * t**4 / 4 + a[6] * t**5 / 5 + a[7])


def reactants(t_in, far):
    """Element amounts (mol/kg mixture) and enthalpy (J/kg) of air at t_in plus fuel."""
    total = sum(AIR.values())
    air = {name: x / total for name, x in AIR.items()}
    air_molar_mass = sum(
        x * sum(WEIGHT[e] * k for e, k in janaf.products[name]["elements"].items())
        for name, x in air.items()) * 1e-3
    b0 = dict.fromkeys(ELEMENTS, 0.0)
    for name, x in air.items():
        for e, k in janaf.products[name]["elements"].items():
            b0[e] += x * k / air_molar_mass
    h_air = sum(x * species_h_over_r(name, t_in) for name, x in air.items()) * R / air_molar_mass
    fuel_molar_mass = sum(WEIGHT[e] * k for e, k in FUEL_ATOMS.items()) * 1e-3
    for e, k in FUEL_ATOMS.items():
        b0[e] += far * k / fuel_molar_mass
    h_fuel = FUEL_FORMATION_ENTHALPY / fuel_molar_mass
    scale = 1.0 / (1.0 + far)
    return ({e: v * scale for e, v in b0.items()}, (h_air + far * h_fuel) * scale)


class Solver:
    """One pyCycle thermo problem per mode, reused for every case."""

    def __init__(self, mode):
        self.mode = mode
        self.build()

    def build(self):
        """A fresh problem (pyCycle restarts from its own initial composition)."""
        composition = {e: 1.0 for e in ELEMENTS}
        self.problem = om.Problem()
        self.problem.model.add_subsystem(
            "thermo", Thermo(mode=self.mode, fl_name="flow", method="CEA",
                             thermo_kwargs={"composition": composition,
                                            "spec": species_data.janaf}),
            promotes=["*"])
        self.problem.setup(check=False)
        self.problem.set_solver_print(level=-1)
        self.products = species_data.Properties(species_data.janaf,
                                                init_elements=composition).products

    def solve(self, b0, p, t=None, h=None, s=None, guess=None):
        """The equilibrium state; a failed solve is retried from a fresh start."""
        for attempt in range(4):
            try:
                return self.attempt(b0, p, t, h, s, guess)
            except Exception as error:  # pyCycle raises singular-matrix and analysis errors
                print(f"retrying after: {type(error).__name__}", flush=True)
                self.build()
                if guess is not None:
                    guess *= 1.1 if attempt % 2 == 0 else 0.85
        raise RuntimeError("pyCycle failed on this case four times")

    def attempt(self, b0, p, t, h, s, guess):
        prob = self.problem
        # pyCycle's composition is in mol/g.
        prob.set_val("composition", np.array([b0[e] * 1e-3 for e in ELEMENTS]))
        prob.set_val("P", p, units="Pa")
        if t is not None:
            prob.set_val("T", t, units="degK")
        if h is not None:
            prob.set_val("h", h, units="J/kg")
            prob.set_val("T", guess or 2000.0, units="degK")
        if s is not None:
            prob.set_val("S", s, units="J/(kg*degK)")
            prob.set_val("T", guess or 2000.0, units="degK")
        prob.run_model()
        n = prob.get_val("thermo.base_thermo.n")  # mol/g
        total = n.sum()
        fractions = {name: n[i] / total for i, name in enumerate(self.products)}
        return {
            "T": float(prob.get_val("T", units="degK")[0]),
            "h": float(prob.get_val("h", units="J/kg")[0]),
            "s": float(prob.get_val("S", units="J/(kg*degK)")[0]),
            "cp": float(prob.get_val("Cp", units="J/(kg*degK)")[0]),
            "gamma_s": float(prob.get_val("gamma")[0]),
            "molar_mass": 1.0 / total,  # g/mol
            "fractions": fractions,
        }


def row(kind, t_in, p, far, b0, state):
    out = {"kind": kind, "t_in": t_in, "p": p, "far": far}
    out.update({f"b0_{e}": b0[e] for e in ELEMENTS})
    for key in ("T", "h", "s", "cp", "gamma_s", "molar_mass"):
        out[key] = state[key]
    for name in SPECIES_OUT:
        out[f"x_{name}"] = state["fractions"].get(name, 0.0)
    return out


def main():
    rows = []
    hp, tp, sp = Solver("total_hP"), Solver("total_TP"), Solver("total_SP")
    fars = [0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.067]
    hp_states = {}
    for t_in in [300.0, 600.0, 900.0, 1200.0]:
        for p_atm in [1.0, 3.0, 10.0]:
            for far in fars:
                b0, h = reactants(t_in, far)
                state = hp.solve(b0, p_atm * ATM, h=h, guess=t_in + 2.2e4 * far + 300.0)
                rows.append(row("hp", t_in, p_atm * ATM, far, b0, state))
                hp_states[(t_in, p_atm, far)] = (b0, state)
                print(f"hp T_in {t_in} p {p_atm} atm f {far}: T {state['T']:.2f} K", flush=True)
    for far in [0.0, 0.03, 0.0676]:
        b0, _ = reactants(300.0, far)
        # Air: a trace of hydrogen (1e-8 mol/g, as pyCycle's own air-fuel start) keeps
        # pyCycle's matrix regular; the written b0 carries it.
        b0["H"] = max(b0["H"], 1e-5)
        for p_atm in [0.1, 1.0, 10.0]:
            for t in [1000.0, 1500.0, 2000.0, 2500.0, 3000.0]:
                state = tp.solve(b0, p_atm * ATM, t=t)
                rows.append(row("tp", 0.0, p_atm * ATM, far, b0, state))
    for far in [0.03, 0.067]:
        b0, start = hp_states[(900.0, 10.0, far)]
        for p_atm in [5.0, 1.0, 0.2]:
            state = sp.solve(b0, p_atm * ATM, s=start["s"], guess=start["T"] * 0.8)
            rows.append(row("sp", 900.0, p_atm * ATM, far, b0, state))
            print(f"sp f {far} p {p_atm} atm: T {state['T']:.2f} K", flush=True)
    OUT.parent.mkdir(parents=True, exist_ok=True)
    with OUT.open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        for r in rows:
            writer.writerow({k: (f"{v:.10g}" if isinstance(v, float) else v) for k, v in r.items()})
    print(f"wrote {len(rows)} cases to {OUT}")


if __name__ == "__main__":
    main()
