#!/usr/bin/env python3
"""Makes tests/data/pycycle_highmach/{design,design_stations,mach_50kPa_up,mach_50kPa_down}.json: pyCycle on the
high-Mach TBCC turbofan resources/engines/tbcc_turbofan.json (issue 12, part 3).

The cycle is pyCycle's mixed-flow turbofan as scripts/pycycle_reference.py builds it (same
elements, bleeds, ducts, CEA Jet-A(g) chemistry), given the definition's numbers as read
from the JSON: maps (FanMap, NCP01, HPCMap, HPTMap, LPTMap), pressure ratios, efficiencies,
Mach numbers, losses, spool speeds, HPX, mixer extraction ratio, nozzle Cfg; the design is
sized by the definition's airflow (100 kg/s) at its design flight (Mach 2.5, 15370 m
geometric, given to pyCycle as the geopotential 15333 m) and Tt4 1800 K, afterburner unlit.

Off design: a Mach sweep along the 50 kPa constant dynamic-pressure path (standard day,
q0 = 0.7 p M^2, sea level where the path would be below it), up at the design Tt4 and down
at the definition's maximum-dry Tt4 (the design's above the theta break, Tt2 420 K near Mach
2.2, falling with Tt2 below it: `max_dry_t4_r`), recorded every
0.05 (MACHS; 0.1 in Mach 2.2-3.3) from the design point up to Mach 3.6 and down to 0.5, each direction on a
freshly built problem, as a continuation (`sweep`: failed steps undone and halved). A point counts as converged when the off-design residual norm is below 1e-6; the
first Mach number at which the smallest step does not converge ends its direction and is
recorded with "converged": false -- that is where pyCycle stops.

    python3 scripts/pycycle_highmach.py [design|up|down ...]   (all by default; 35-150 s per
                                                                point on the shared machine)

Run with a Python that has om-pycycle 4.4.0 and numpy<2.4 (else it makes target/pycycle-venv,
as pycycle_reference.py does). Last run (bypass at Mach 0.35): pyCycle converges from Mach
2.2 to 3.1; the steps to 3.15 / 3.2 and to 2.15 / 2.175 fail (the halving was cut at the
session's deadline there).
"""

import json
import math
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import pycycle_reference as reference  # noqa: E402
import pycycle_sweeps as sweeps  # noqa: E402

DEFINITION = reference.ROOT / "resources" / "engines" / "tbcc_turbofan.json"
OUT_DIR = reference.ROOT / "tests" / "data" / "pycycle_highmach"
FOOT, LBM, RANKINE, HP = 0.3048, 0.45359237, 5.0 / 9.0, 745.69987158227022
EARTH_RADIUS_M = 6356766.0  # US Standard Atmosphere 1976, for geometric -> geopotential
PATH_Q_PA = 50000.0
# The recorded Mach numbers of each direction: every 0.1 in Mach 2.2-3.3 (where the first
# runs converged in 0.1 steps), then every 0.05 to the end of the turbine leg (3.6) and down
# to 0.5; between two of them the continuation steps adaptively (`sweep`).
MACHS = {"up": [round(2.5 + 0.1 * i, 2) for i in range(9)]
               + [round(3.35 + 0.05 * i, 2) for i in range(6)],
         "down": [2.5, 2.4, 2.3, 2.2] + [round(2.15 - 0.05 * i, 2) for i in range(34)]}
# The continuation's smallest Mach step: below it a direction ends where it failed.
MIN_MACH_STEP = 0.05 / 16


def geopotential_m(geometric_m):
    return EARTH_RADIUS_M * geometric_m / (EARTH_RADIUS_M + geometric_m)


def standard_pressure_pa(h):
    """US Standard Atmosphere 1976 pressure at geopotential altitude h (0-32 km), Pa."""
    if h <= 11000.0:
        return 101325.0 * (1.0 - 0.0065 * h / 288.15) ** 5.255877
    if h <= 20000.0:
        return 22632.06 * math.exp(-9.80665 * (h - 11000.0) / (287.05287 * 216.65))
    return 5474.889 * (1.0 + 0.001 * (h - 20000.0) / 216.65) ** -34.16319


def path_altitude_m(mach, q_pa=PATH_Q_PA):
    """Geopotential altitude of the q_pa path at `mach` (0 where it would be below sea level)."""
    target = q_pa / (0.7 * mach * mach)
    if target >= standard_pressure_pa(0.0):
        return 0.0
    low, high = 0.0, 32000.0
    for _ in range(80):
        mid = 0.5 * (low + high)
        low, high = (mid, high) if standard_pressure_pa(mid) > target else (low, mid)
    return 0.5 * (low + high)


def max_dry_t4_r(definition, mach, altitude_m):
    """The definition's maximum-dry Tt4 (R) at a flight point: Tt4,max dry, times Tt2 / Tt2,break
    below the theta break (not below idle; src/turbofan/power.rs), with Tt2 = T0 (1 + 0.2 M^2)
    of the standard day (the test reads the T4 recorded, so both codes run the same one)."""
    schedule = definition["power_setting"]
    t4 = schedule["max_dry_tt4_k"]
    break_tt2 = schedule.get("max_dry_break_tt2_k")
    if break_tt2 is not None:
        tt2 = standard_temperature_k(altitude_m) * (1.0 + 0.2 * mach * mach)
        t4 = max(t4 * min(tt2 / break_tt2, 1.0), schedule["idle_tt4_k"])
    return t4 / RANKINE


def standard_temperature_k(h):
    """US Standard Atmosphere 1976 temperature at geopotential altitude h (0-32 km), K."""
    if h <= 11000.0:
        return 288.15 - 0.0065 * h
    if h <= 20000.0:
        return 216.65
    return 216.65 + 0.001 * (h - 20000.0)


def design_inputs(definition):
    """The definition in the reference's design_inputs format (English units)."""
    d = definition
    # pyCycle's mixer (designed_stream=1) takes the bypass stream at the bypass duct's exit,
    # at that duct's design Mach number; the definition names the mixer's own.
    if d["mixer_bypass_mach"] != d["ducts"]["bypass_duct"]["exit_mach"]:
        raise SystemExit("mixer_bypass_mach differs from the bypass duct's exit Mach: "
                         "pyCycle cannot build that cycle")
    ducts = {"inlet_duct": "inlet_duct", "splitter_core_duct": "core_duct",
             "lpc_duct": "lpc_duct", "hpt_duct": "hpt_duct", "lpt_duct": "lpt_duct",
             "bypass_duct": "bypass_duct", "mixer_duct": "mixer_duct"}
    flight = d["design_flight"]
    altitude = flight["altitude_m"]
    if flight["altitude_kind"] == "geometric":
        altitude = geopotential_m(altitude)
    bleeds = d["bleeds"]
    afterburner_t = d["afterburner"]["design_exit_temperature_k"]
    return {
        "alt_ft": altitude / FOOT,
        "MN": flight["mach"],
        "W_design_lbm_s": d["airflow_sizing"]["airflow_kg_s"] / LBM,
        "T4_target_R": d["burner"]["design_exit_temperature_k"] / RANKINE,
        "T_afterburner_target_R": None if afterburner_t is None else afterburner_t / RANKINE,
        "mixer_ER_target (Pt core / Pt bypass, 'defined as 1 over 2')":
            d["bypass_sizing"]["mixer_extraction_ratio"],
        "map_names": {m: d[m]["map"] for m in ("fan", "lpc", "hpc", "hpt", "lpt")},
        **{m: {"PR": d[m]["pressure_ratio"], "eff": d[m]["isentropic_efficiency"]}
           for m in ("fan", "lpc", "hpc")},
        "hpt_eff": d["hpt"]["isentropic_efficiency"],
        "lpt_eff": d["lpt"]["isentropic_efficiency"],
        "LP_Nmech_design_rpm": d["spools"]["low_pressure"]["design_speed_rpm"],
        "HP_Nmech_design_rpm": d["spools"]["high_pressure"]["design_speed_rpm"],
        "HPX_hp": d["spools"]["high_pressure"]["power_offtake_w"] / HP,
        "inlet_ram_recovery": d["inlet"]["ram_recovery"],
        "dPqP": {**{p: d["ducts"][j]["pressure_loss"] for p, j in ducts.items()},
                 "burner": d["burner"]["pressure_loss"],
                 "afterburner": d["afterburner"]["pressure_loss"]},
        "mixed_nozz": {"Cfg": d["nozzle"]["gross_thrust_coefficient"]},
        "bleeds": {"hpc.cool1": {"frac_W": bleeds["lpt_cooling_flow_fraction"],
                                 "frac_P": bleeds["lpt_cooling_pressure_fraction"],
                                 "frac_work": bleeds["lpt_cooling_work_fraction"]},
                   "bld3.cool3": {"frac_W": bleeds["hpt_cooling_flow_fraction"]}},
        "element_design_MN": {
            "inlet": d["inlet"]["exit_mach"],
            **{p: d["ducts"][j]["exit_mach"] for p, j in ducts.items()},
            "fan": d["fan"]["exit_mach"], "splitter.MN1": d["splitter"]["core_exit_mach"],
            "splitter.MN2": d["splitter"]["bypass_exit_mach"], "lpc": d["lpc"]["exit_mach"],
            "hpc": d["hpc"]["exit_mach"], "bld3": bleeds["bleed_exit_mach"],
            "burner": d["burner"]["exit_mach"], "hpt": d["hpt"]["exit_mach"],
            "lpt": d["lpt"]["exit_mach"], "afterburner": d["afterburner"]["exit_mach"]},
        # The OD point starts at the design point; the sweep moves it.
        "od_point": {"MN": flight["mach"], "alt_ft": altitude / FOOT,
                     "T4_R": d["burner"]["design_exit_temperature_k"] / RANKINE},
    }


def with_speeds(problem, point, row):
    """Adds the spool speeds (rpm) pyCycle solved at `point`."""
    for spool in ("LP_Nmech", "HP_Nmech"):
        row[f"{spool}_rpm"] = float(problem.get_val(f"{point}.{spool}", units="rpm")[0])
    return row


# Starting values of this cycle's magnitude at its design point (Mach 2.5: Pt2 28 psi,
# Tt2 877 R, 220 lbm/s, bypass ratio 0.36), over the mixed-flow case's ones.
GUESSES = {"fc.balance.Pt": 28.0, "fc.balance.Tt": 877.0, "mixer.balance.P_tot": 55.0,
           "balance.FAR_core": 0.02}
DESIGN_GUESSES = {"balance.BPR": 0.36, "balance.lpt_PR": 2.5, "balance.hpt_PR": 2.0}
OD_GUESSES = {"balance.BPR": 0.36, "balance.W": 220.0, "balance.HP_Nmech": 14700.0,
              "balance.LP_Nmech": 4670.0, "hpt.PR": 2.0, "lpt.PR": 2.5}


def fresh_problem(inputs):
    # Bounds of the off-design balances widened for this cycle (airflow up to 275 lbm/s,
    # bypass ratio down to 0.3 on the sweep).
    problem = reference.build({**inputs, "W_max_lbm_s": 600.0, "BPR_min": 0.05})
    problem.set_solver_print(level=-1)
    problem.model.OD.nonlinear_solver.options["maxiter"] = 40
    problem.model.DESIGN.nonlinear_solver.options["maxiter"] = 40
    reference.initial_guess(problem)
    for point, guesses in (("DESIGN", DESIGN_GUESSES), ("OD", OD_GUESSES)):
        for name, value in {**GUESSES, **guesses}.items():
            problem[f"{point}.{name}"] = value
    return problem


def sweep(inputs, direction, record, t4_r):
    """The Mach sweep from the design Mach towards one end of the range (MACHS), a
    continuation: each step starts from the last converged solution, and a step that does not
    converge is undone (every output of the problem restored) and halved, down to
    MIN_MACH_STEP; `record(rows)` after every recorded point, so a sweep cut short keeps what
    it solved. The last row is where pyCycle stops: the Mach number its smallest step failed
    at, "converged": false. (A linear predictor from the last two solutions was tried and
    dropped: it pushed CEA's species amounts below their bounds.)"""
    problem = fresh_problem(inputs)
    outputs = lambda: problem.model._outputs  # made by the first run_model (final setup)
    rows = []
    solved = None  # (Mach, outputs) of the last converged step
    for target in MACHS[direction]:
        step = target - solved[0] if solved else 0.0
        while True:
            mach = round(solved[0] + step, 6) if solved else target
            altitude = path_altitude_m(mach)
            row = sweeps.solve(problem, mach, altitude / FOOT, t4_r(mach, altitude))
            if row["converged"]:
                solved = (mach, outputs().asarray(copy=True))
                if mach == target:
                    break
                step = target - mach
                continue
            print(direction, "not converged", row, flush=True)
            if not solved or abs(step) / 2 < MIN_MACH_STEP:
                row["smallest_step"] = step
                rows.append(row)
                record(rows)
                return rows
            outputs().set_val(solved[1])
            step /= 2
        row = with_speeds(problem, "OD", row)
        print(direction, row, flush=True)
        rows.append(row)
        record(rows)
    return rows


# The design-point quantities beside the stations: per machine its pressure ratio,
# efficiency, shaft power and map scalers (pyCycle's s_* outputs), per bleed its flow.
MACHINE_SCALERS = {"fan": ("s_PR", "s_Wc", "s_eff", "s_Nc"), "lpc": ("s_PR", "s_Wc", "s_eff", "s_Nc"),
                   "hpc": ("s_PR", "s_Wc", "s_eff", "s_Nc"), "hpt": ("s_PR", "s_Wp", "s_eff", "s_Np"),
                   "lpt": ("s_PR", "s_Wp", "s_eff", "s_Np")}
BLEED_PORTS = {"lpt_cooling": "hpc.cool1", "hpt_cooling": "bld3.cool3"}


def design_stations(problem):
    """The solved DESIGN point station by station (SI): Pt, Tt, W, Ps, Mach, area at every
    station (pycycle_sweeps.DESIGN_STATIONS), the mixer's core entry (its static pressure
    against the bypass stream's), the machines and the bleeds."""
    value = lambda name, units=None: float(problem.get_val(f"DESIGN.{name}", units=units)[0])
    stations = [{"station": station, "port": port,
                 "Pt_Pa": value(f"{port}:tot:P", "Pa"), "Tt_K": value(f"{port}:tot:T", "K"),
                 "W_kg_s": value(f"{port}:stat:W", "kg/s"),
                 "Ps_Pa": value(f"{port}:stat:P", "Pa"), "MN": value(f"{port}:stat:MN"),
                 "area_m2": None if port == "fc.Fl_O" else value(f"{port}:stat:area", "m**2")}
                for station, port in sweeps.DESIGN_STATIONS]
    machines = {}
    for machine, scalers in MACHINE_SCALERS.items():
        machines[machine] = {"PR": value(f"{machine}.PR"), "eff": value(f"{machine}.eff"),
                             "power_W": value(f"{machine}.power", "W"),
                             **{s: value(f"{machine}.{s}") for s in scalers}}
    bleeds = {name: {"W_kg_s": value(f"{port}:stat:W", "kg/s"),
                     "Pt_Pa": value(f"{port}:tot:P", "Pa"), "Tt_K": value(f"{port}:tot:T", "K")}
              for name, port in BLEED_PORTS.items()}
    return {"what": "pyCycle on tbcc_turbofan.json, DESIGN point, every station "
                    "(scripts/pycycle_highmach.py design)",
            "units": "SI", "residual_norm": float(problem.model.DESIGN._residuals.get_norm()),
            "stations": stations,
            "mixer_core_entry": {"Ps_Pa": value("mixer.Fl_I1_calc:stat:P", "Pa"),
                                 "MN": value("mixer.Fl_I1_calc:stat:MN"),
                                 "area_m2": value("mixer.Fl_I1_calc:stat:area", "m**2")},
            "mixer_ER": value("mixer.ER"), "BPR": value("balance.BPR"),
            "machines": machines, "bleeds": bleeds,
            "burner_FAR": value("burner.Fl_I:FAR"), "Wfuel_kg_s": value("perf.Wfuel", "kg/s"),
            "nozzle_throat_area_m2": value("mixed_nozz.Throat:stat:area", "m**2"),
            "Fg_N": value("perf.Fg", "N"), "Fn_N": value("perf.Fn", "N")}


def main():
    reference.ensure_pycycle()
    import os
    os.chdir(reference.ROOT / "target")  # OpenMDAO writes its report folders to the cwd
    definition = json.loads(DEFINITION.read_text())
    inputs = design_inputs(definition)
    OUT_DIR.mkdir(parents=True, exist_ok=True)
    common = {"definition": "resources/engines/tbcc_turbofan.json",
              "units": "pyCycle's English units (lbf, lbm/s, R, ft geopotential, rpm)"}
    def write(out, name):
        # A diverged point carries NaN, which JSON has not: written as null.
        finite = lambda v: None if isinstance(v, float) and not math.isfinite(v) else v
        out = {**out, **({"points": [{k: finite(v) for k, v in row.items()}
                                     for row in out["points"]]} if "points" in out else {})}
        (OUT_DIR / name).write_text(json.dumps(out, indent=1, allow_nan=False))

    for what in sys.argv[1:] or ["design", "up", "down"]:
        if what == "design":
            problem = fresh_problem(inputs)
            start = time.perf_counter()
            problem.run_model()
            row = with_speeds(problem, "DESIGN", reference.results(problem, "DESIGN"))
            row.update(MN=inputs["MN"], alt_ft=inputs["alt_ft"], T4_R=inputs["T4_target_R"],
                       residual_norm=float(problem.model.DESIGN._residuals.get_norm()),
                       seconds=time.perf_counter() - start)
            for machine in ("fan", "lpc", "hpc"):
                row[f"{machine}_PR"] = float(problem.get_val(f"DESIGN.{machine}.PR")[0])
            for machine in ("hpt", "lpt"):
                row[f"{machine}_PR"] = float(problem.get_val(f"DESIGN.{machine}.PR")[0])
            row["converged"] = bool(row["residual_norm"] < 1e-6)
            print("design", row, flush=True)
            write({**common, "what": "design point", "point": row}, "design.json")
            stations = design_stations(problem)
            print("stations", stations, flush=True)
            (OUT_DIR / "design_stations.json").write_text(json.dumps(stations, indent=1))
        else:
            # Up: the design Tt4 (above the theta break maximum dry is the design's). Down:
            # maximum dry, which follows Tt2 below the break.
            t4_r = ((lambda mach, altitude: inputs["T4_target_R"]) if what == "up" else
                    (lambda mach, altitude: max_dry_t4_r(definition, mach, altitude)))
            what_text = (f"Mach sweep {what} from the design Mach along the "
                         f"{PATH_Q_PA / 1000:.0f} kPa path at "
                         + ("the design Tt4" if what == "up" else "the maximum-dry Tt4"))
            sweep(inputs, what, lambda rows: write(
                {**common, "what": what_text, "points": rows}, f"mach_50kPa_{what}.json"),
                t4_r)


if __name__ == "__main__":
    main()
