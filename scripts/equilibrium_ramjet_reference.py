#!/usr/bin/env python3
"""Makes tests/data/equilibrium_ramjet.json: a chemical-equilibrium ramjet cycle at Mach 2-5
computed with Cantera's equilibrium solver (not the Rust code path) on the NASA Glenn species
data (Cantera's nasa_gas.yaml: the 19 C-H-O-N-Ar gases of the Rust model plus Jet-A(g)), with
the loss set of tbcc::ramjet's defaults. The reference of tests/ramjet_equilibrium_reference.rs.

Cycle (the same losses as src/ramjet/mod.rs; stations 2 entry, 3 combustor entry, 4 exit,
8 throat, 9 exit):
* free stream: dry air (N2 0.78084, O2 0.209476, Ar 0.00934, CO2 0.000314 by mole) at T0 =
  216.65 K on the 50 kPa constant-dynamic-pressure path (p0 = 2 q / (1.4 M0^2)), frozen;
  Tt2 = Tt0, pt2 = 0.9 pt0 (a fixed inlet recovery: only the ramjet is compared);
* diffuser pt3 = 0.98 pt2; combustor area A3 from the entry Mach number 0.15 at Mach 2
  (kept for all points, written out); entry static state on A3 (subsonic);
* flame holders pt3' = pt3 - 1.2 q3;
* burner: exit absolute enthalpy (1 + f) h4 = h_air(Tt3) + f (dHf_JetA - (1 - eta) LHV),
  eta = 0.95, LHV = 43.2 MJ/kg (the model's efficiency convention); f for Tt4 = 1900 K (the
  equilibrium HP temperature at pt3');
* constant-area heat addition: the fuel mixed at entry (complete-combustion products at the
  air's sensible total enthalpy, on A3), then mass, momentum and energy to an exit in
  chemical equilibrium (Rayleigh line of the reacting gas), subsonic root;
* nozzle: shifting equilibrium (SP) from the exit state, throat where the mass flux is
  largest, exit for full expansion to p0 up to an area ratio of 12, Cfg 0.98;
* net thrust F = Fg - W0 V0; specific thrust F / W0.

    target/pyc-venv/bin/python scripts/equilibrium_ramjet_reference.py
(venv: python3.11 -m venv target/pyc-venv; target/pyc-venv/bin/pip install cantera). A few
seconds.
"""

import json
import math
import pathlib

import cantera as ct
from scipy.optimize import brentq, minimize_scalar

SPECIES = ["Ar", "CH4", "C2H4", "CO", "CO2", "H", "HO2", "H2", "H2O", "H2O2", "N", "NH3",
           "NO", "NO2", "NO3", "N2", "O", "OH", "O2", "Jet-A(g)"]
AIR = {"N2": 0.78084, "O2": 0.209476, "Ar": 0.00934, "CO2": 0.000314}
T_REF = 298.15
Q0 = 50e3
T0 = 216.65
RECOVERY = 0.9
DIFFUSER = 0.98
FLAME_HOLDER_K = 1.2
ETA = 0.95
LHV = 43.2e6
TT4 = 1900.0
CFG = 0.98
MAX_AREA_RATIO = 12.0
ENTRY_MACH_AT_SIZING = 0.15
MACHS = [2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0]

all_species = {s.name: s for s in ct.Species.list_from_file("nasa_gas.yaml")}
gas = ct.Solution(thermo="ideal-gas", species=[all_species[n] for n in SPECIES])
i_fuel = gas.species_index("Jet-A(g)")
w_fuel = gas.molecular_weights[i_fuel]


def set_air(t, p):
    gas.TPX = t, p, AIR


def air_mass_fractions():
    set_air(300.0, 1e5)
    return gas.Y.copy()


Y_AIR = air_mass_fractions()
Y_FUEL = [0.0] * gas.n_species
Y_FUEL[i_fuel] = 1.0
gas.TPY = T_REF, 1e5, Y_FUEL
H_FUEL = gas.enthalpy_mass  # Jet-A(g) enthalpy of formation per kg at 298.15 K


def reactants(f):
    return [(a + f * b) / (1.0 + f) for a, b in zip(Y_AIR, Y_FUEL)]


def products(f):
    """Complete-combustion products of f (equilibrium at 400 K: CO2, H2O, O2, N2, Ar)."""
    gas.TPY = 400.0, 1e5, reactants(f)
    gas.equilibrate("TP")
    return gas.Y.copy()


def frozen_static(y, ht, pt, st, v):
    """Frozen static state of composition y, total enthalpy ht, entropy st at speed v."""
    h = ht - 0.5 * v * v
    # pressure from entropy at that enthalpy
    def s_of(p):
        gas.HPY = h, p, y
        return gas.entropy_mass - st
    p = brentq(s_of, 1e-6 * pt, pt * 1.0000001)
    gas.HPY = h, p, y
    return gas.T, p, gas.density, gas.sound_speed


def frozen_on_area(y, ht, pt, st, flow, area):
    """Subsonic static state where `flow` passes `area` (frozen)."""
    flux = flow / area
    def excess(v):
        _, _, rho, _ = frozen_static(y, ht, pt, st, v)
        return rho * v - flux
    # subsonic: flux rises from 0 with v; bracket up to 0.8 of the total-state sound speed
    gas.HPY = ht, pt, y
    v_hi = 0.9 * gas.sound_speed
    v = brentq(excess, 1e-6, v_hi)
    t, p, rho, a = frozen_static(y, ht, pt, st, v)
    return t, p, rho, v, a


def total_entropy(y, t, p):
    gas.TPY = t, p, y
    return gas.entropy_mass


def free_stream(mach):
    p0 = 2.0 * Q0 / (1.4 * mach * mach)
    set_air(T0, p0)
    a0 = gas.sound_speed
    s0 = gas.entropy_mass
    v0 = mach * a0
    ht = gas.enthalpy_mass + 0.5 * v0 * v0
    def s_of(p):
        gas.HPY = ht, p, Y_AIR
        return gas.entropy_mass - s0
    pt0 = brentq(s_of, p0, 1e4 * p0)
    gas.HPY = ht, pt0, Y_AIR
    return p0, v0, gas.T, pt0, ht


def combustor_area():
    p0, v0, tt2, pt0, ht = free_stream(MACHS[0])
    pt3 = DIFFUSER * RECOVERY * pt0
    st = total_entropy(Y_AIR, tt2, pt3)
    # static state at the sizing entry Mach number
    def mach_excess(v):
        t, p, rho, a = frozen_static(Y_AIR, ht, pt3, st, v)
        return v / a - ENTRY_MACH_AT_SIZING
    v = brentq(mach_excess, 1.0, 400.0)
    t, p, rho, a = frozen_static(Y_AIR, ht, pt3, st, v)
    return 1.0 / (rho * v)


def equilibrium_h_p(h, p, y):
    gas.HPY = h, p, y
    gas.equilibrate("HP")


def burner_exit_enthalpy(h_air_total, f):
    return (h_air_total + f * (H_FUEL - (1.0 - ETA) * LHV)) / (1.0 + f)


def point(mach, area):
    p0, v0, tt2, pt0, ht_air = free_stream(mach)
    pt2 = RECOVERY * pt0
    pt3 = DIFFUSER * pt2
    s3 = total_entropy(Y_AIR, tt2, pt3)
    t3, p3, rho3, v3, _ = frozen_on_area(Y_AIR, ht_air, pt3, s3, 1.0, area)
    pt3h = pt3 - FLAME_HOLDER_K * 0.5 * rho3 * v3 * v3

    def tt4_excess(f):
        equilibrium_h_p(burner_exit_enthalpy(ht_air, f), pt3h, reactants(f))
        return gas.T - TT4
    f = brentq(tt4_excess, 1e-4, 0.0681)
    w4 = 1.0 + f
    ht4 = burner_exit_enthalpy(ht_air, f)

    # Fuel mixed at entry: products at the air's sensible total enthalpy, on A3.
    y_cold = products(f)
    set_air(tt2, 1e5)
    h_air_hot = gas.enthalpy_mass
    set_air(T_REF, 1e5)
    h_air_sensible = h_air_hot - gas.enthalpy_mass
    gas.TPY = T_REF, 1e5, y_cold
    h_ref_products = gas.enthalpy_mass
    ht_mix = h_ref_products + h_air_sensible / w4
    gas.HPY = ht_mix, pt3h, y_cold
    s_mix = gas.entropy_mass
    _, p3m, rho3m, v3m, a3m = frozen_on_area(y_cold, ht_mix, pt3h, s_mix, w4, area)
    g = w4 / area
    impulse = p3m + g * v3m

    # Rayleigh line of the reacting gas: subsonic exit in equilibrium.
    def rayleigh(v4):
        p4 = impulse - g * v4
        equilibrium_h_p(ht4 - 0.5 * v4 * v4, p4, reactants(f))
        return gas.density * v4 - g
    v_low = v_high = v3m * 1.001
    while rayleigh(v_high) < 0.0:
        v_low, v_high = v_high, 1.05 * v_high
    v4 = brentq(rayleigh, v_low, v_high)
    p4 = impulse - g * v4
    equilibrium_h_p(ht4 - 0.5 * v4 * v4, p4, reactants(f))
    s4 = gas.entropy_mass
    mach4 = v4 / gas.sound_speed

    def expanded(p):
        gas.SPY = s4, p, reactants(f)
        gas.equilibrate("SP")
        v = math.sqrt(max(2.0 * (ht4 - gas.enthalpy_mass), 0.0))
        return v, gas.density * v

    throat = minimize_scalar(lambda lp: -expanded(math.exp(lp))[1],
                             bounds=(math.log(0.3 * p4), math.log(p4)), method="bounded",
                             options={"xatol": 1e-10})
    g8 = expanded(math.exp(throat.x))[1]
    v9, g9 = expanded(p0)
    p9 = p0
    if g8 / g9 > MAX_AREA_RATIO:
        lp = brentq(lambda lp: g8 / expanded(math.exp(lp))[1] - MAX_AREA_RATIO,
                    math.log(p0), throat.x)
        p9 = math.exp(lp)
        v9, g9 = expanded(p9)
    a9 = w4 / g9
    fg = CFG * (w4 * v9 + (p9 - p0) * a9)
    return {
        "mach": mach, "ambient_pressure": p0, "flight_velocity": v0,
        "entry_total_temperature": tt2, "entry_total_pressure": pt2,
        "fuel_air_ratio": f, "combustor_exit_mach": mach4,
        "nozzle_area_ratio": g8 / g9, "exit_pressure": p9,
        "specific_thrust": fg - v0,
    }


def main():
    area = combustor_area()
    points = [point(m, area) for m in MACHS]
    out = {
        "what": __doc__.split("\n")[0],
        "combustor_area_per_kg_s": area,
        "total_temperature_4": TT4,
        "points": points,
    }
    path = pathlib.Path(__file__).resolve().parent.parent / "tests/data/equilibrium_ramjet.json"
    path.write_text(json.dumps(out, indent=1) + "\n")
    for p in points:
        print(f"M {p['mach']}: f {p['fuel_air_ratio']:.5f}, F/W0 {p['specific_thrust']:.2f} "
              f"N s/kg, M4 {p['combustor_exit_mach']:.3f}, A9/A8 {p['nozzle_area_ratio']:.2f}")


if __name__ == "__main__":
    main()
