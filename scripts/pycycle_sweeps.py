#!/usr/bin/env python3
"""Makes tests/data/pycycle_sweeps/SWEEP.json: NASA pyCycle's mixed-flow turbofan
(the case of ../shared/reference/pycycle-mixedflow-turbofan.json, built by
scripts/pycycle_reference.py) solved off design along three independent sweeps, the
reference for the cycle's fidelity with equilibrium chemistry (issue 13, item 3):

* T4 at Mach 0.8 / 35 kft: 2700, 2900, 3100, 3300 R;
* Mach 0.9, 1.2, 1.5, 1.8, 2.0 at 35 kft, T4 = 3100 R;
* altitude 0, 10, 20, 30 kft at Mach 0.8, T4 = 3100 R.

Afterburner exit temperature held at the case's 3400 R throughout. Each sweep is solved
on a freshly built problem (pyCycle does not recover from a reset of its guesses after a
converged solution) as a continuation path from the recorded off-design point (Mach 0.8,
35 kft, 3100 R) in small steps, of which only the listed points are recorded; the off-design Newton may take up to
40 iterations (pyCycle's case allows 10, which fails on the larger steps). A point counts
as converged when the off-design residual norm is below 1e-6; unconverged points are
recorded with "converged": false and must not be used.

    python3 scripts/pycycle_sweeps.py [SWEEP ...]   (all three by default; 20-300 s per
                                                     point on the shared machine)
    python3 scripts/pycycle_sweeps.py --design-stations

The second form writes tests/data/pycycle_sweeps/design_stations.json instead: total
pressure, total temperature and mass flow at every station of the DESIGN point (SAE AS755
numbers beside pyCycle's port names), the station-by-station reference of the design
(about 100 s).
"""

import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import pycycle_reference as reference  # noqa: E402

OUT_DIR = reference.ROOT / "tests" / "data" / "pycycle_sweeps"
BASE = (0.8, 35000.0, 3100.0)
# (Mach, altitude ft, T4 R) along each path; the recorded points are in RECORDED.
PATHS = {
    "T4_at_M0.8_35kft": [(0.8, 35000.0, t4) for t4 in (2900.0, 2700.0, 2900.0, 3100.0, 3300.0)],
    "Mach_at_35kft": [(round(0.8 + 0.1 * i, 1), 35000.0, 3100.0) for i in range(1, 13)],
    "altitude_at_M0.8": [(0.8, 35000.0 - 5000.0 * i, 3100.0) for i in range(1, 8)],
}
RECORDED = {
    "T4_at_M0.8_35kft": [(0.8, 35000.0, t4) for t4 in (2700.0, 2900.0, 3100.0, 3300.0)],
    "Mach_at_35kft": [(m, 35000.0, 3100.0) for m in (0.9, 1.2, 1.5, 1.8, 2.0)],
    "altitude_at_M0.8": [(0.8, alt, 3100.0) for alt in (0.0, 10000.0, 20000.0, 30000.0)],
}


def solve(problem, mach, alt, t4):
    problem.set_val("OD.fc.MN", mach)
    problem.set_val("OD.fc.alt", alt, units="ft")
    problem.set_val("OD.balance.rhs:FAR_core", t4, units="degR")
    start = time.perf_counter()
    row = {"MN": mach, "alt_ft": alt, "T4_R": t4}
    try:
        problem.run_model()
        row.update(reference.results(problem, "OD"))
        residual = float(problem.model.OD._residuals.get_norm())
        row["residual_norm"] = residual
        row["converged"] = bool(residual < 1e-6)
    except Exception as error:  # recorded, so a gap in the data is visible
        row["error"] = f"{type(error).__name__}: {error}"[:300]
        row["converged"] = False
    row["seconds"] = time.perf_counter() - start
    return row


# SAE AS755 station and the pyCycle port whose flow it is.
DESIGN_STATIONS = [
    ("0", "fc.Fl_O"), ("1", "inlet.Fl_O"), ("2", "inlet_duct.Fl_O"), ("21", "fan.Fl_O"),
    ("22", "splitter.Fl_O1"), ("13", "splitter.Fl_O2"), ("23", "splitter_core_duct.Fl_O"),
    ("24", "lpc.Fl_O"), ("25", "lpc_duct.Fl_O"), ("3", "hpc.Fl_O"), ("31", "bld3.Fl_O"),
    ("4", "burner.Fl_O"), ("44", "hpt.Fl_O"), ("45", "hpt_duct.Fl_O"), ("5", "lpt.Fl_O"),
    ("55", "lpt_duct.Fl_O"), ("16", "bypass_duct.Fl_O"), ("6", "mixer.Fl_O"),
    ("61", "mixer_duct.Fl_O"), ("7", "afterburner.Fl_O"),
]


def design_stations(case):
    problem = reference.build(case["design_inputs"])
    problem.set_solver_print(level=-1)
    reference.initial_guess(problem)
    problem.run_model()
    value = lambda name, units=None: float(problem.get_val(f"DESIGN.{name}", units=units)[0])
    stations = [{"station": station, "port": port,
                 "Pt_Pa": value(f"{port}:tot:P", "Pa"), "Tt_K": value(f"{port}:tot:T", "K"),
                 "W_kg_s": value(f"{port}:stat:W", "kg/s"),
                 "Ps_Pa": value(f"{port}:stat:P", "Pa"), "MN": value(f"{port}:stat:MN")}
                for station, port in DESIGN_STATIONS]
    mixer_core_entry = {"Ps_Pa": value("mixer.Fl_I1_calc:stat:P", "Pa"),
                        "MN": value("mixer.Fl_I1_calc:stat:MN"),
                        "area_m2": value("mixer.Fl_I1_calc:stat:area", "m**2")}
    out = {"what": "pyCycle's mixed-flow turbofan, DESIGN point, every station "
                   "(scripts/pycycle_sweeps.py --design-stations)",
           "units": "SI", "stations": stations, "mixer_core_entry": mixer_core_entry,
           "BPR": value("balance.BPR"), "nozzle_throat_area_m2":
               value("mixed_nozz.Throat:stat:area", "m**2"),
           "Fn_N": value("perf.Fn", "N")}
    path = OUT_DIR / "design_stations.json"
    path.write_text(json.dumps(out, indent=1))
    print(f"wrote {path}")


def main():
    reference.ensure_pycycle()
    import os
    os.chdir(reference.ROOT / "target")  # OpenMDAO writes its report folders to the cwd
    case = json.loads(reference.REFERENCE.read_text())
    OUT_DIR.mkdir(parents=True, exist_ok=True)
    if sys.argv[1:] == ["--design-stations"]:
        design_stations(case)
        return
    for sweep in sys.argv[1:] or list(PATHS):
        problem = reference.build(case["design_inputs"])
        problem.set_solver_print(level=-1)
        problem.model.OD.nonlinear_solver.options["maxiter"] = 40
        reference.initial_guess(problem)
        base = solve(problem, *BASE)
        print(sweep, "base", base, flush=True)
        rows = [base] if BASE in RECORDED[sweep] else []
        for point in PATHS[sweep]:
            row = solve(problem, *point)
            print(sweep, row, flush=True)
            done = [(r["MN"], r["alt_ft"], r["T4_R"]) for r in rows]
            if point in RECORDED[sweep] and point not in done:
                rows.append(row)
        out = {"what": __doc__.splitlines()[0], "sweep": sweep,
               "units": "pyCycle's English units (lbf, lbm/s, R)", "points": rows}
        path = OUT_DIR / f"{sweep}.json"
        path.write_text(json.dumps(out, indent=1))
        print(f"wrote {path}")

if __name__ == "__main__":
    main()
