#!/usr/bin/env python3
"""Runs NASA pyCycle's published mixed-flow turbofan case on this machine and times it.

The case (inputs, DESIGN and one off-design point) is the one recorded in
../shared/reference/pycycle-mixedflow-turbofan.json; this script builds the same cycle with
pyCycle's public API (om-pycycle 4.4.0 from PyPI), solves it, checks its answers against the
recorded ones and prints how long pyCycle takes. It is the pyCycle half of the side-by-side
benchmark: our model's figures for the same points come from the turbofan tools.

    python3 scripts/pycycle_reference.py [--repeats N] [--json OUT]

On first use it creates target/pycycle-venv with om-pycycle==4.4.0 and numpy<2.4 (pyCycle's
requirement) and re-runs itself there.
"""

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
REFERENCE = ROOT.parent / "shared" / "reference" / "pycycle-mixedflow-turbofan.json"
VENV = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target")) / "pycycle-venv"
PACKAGES = ["om-pycycle==4.4.0", "numpy<2.4"]


def ensure_pycycle():
    try:
        import pycycle  # noqa: F401
        return
    except ImportError:
        pass
    python = VENV / "bin" / "python"
    if not python.exists():
        print(f"creating {VENV} with {' '.join(PACKAGES)} (first run only)", file=sys.stderr)
        subprocess.run([sys.executable, "-m", "venv", str(VENV)], check=True)
        subprocess.run([str(python), "-m", "pip", "install", "--quiet",
                        "--disable-pip-version-check", *PACKAGES], check=True)
    os.execv(str(python), [str(python), *sys.argv])


# The flow path: (element, upstream port). Element names are pyCycle's, so that the recorded
# design inputs (Mach numbers, pressure losses) apply by name.
FLOW_PATH = [
    ("inlet", "fc.Fl_O"), ("inlet_duct", "inlet.Fl_O"), ("fan", "inlet_duct.Fl_O"),
    ("splitter", "fan.Fl_O"), ("splitter_core_duct", "splitter.Fl_O1"),
    ("lpc", "splitter_core_duct.Fl_O"), ("lpc_duct", "lpc.Fl_O"), ("hpc", "lpc_duct.Fl_O"),
    ("bld3", "hpc.Fl_O"), ("burner", "bld3.Fl_O"), ("hpt", "burner.Fl_O"),
    ("hpt_duct", "hpt.Fl_O"), ("lpt", "hpt_duct.Fl_O"), ("lpt_duct", "lpt.Fl_O"),
    ("bypass_duct", "splitter.Fl_O2"), ("mixer_duct", "mixer.Fl_O"),
    ("afterburner", "mixer_duct.Fl_O"), ("mixed_nozz", "afterburner.Fl_O"),
]
# The published case's maps; another definition names its own in inputs["map_names"].
MAP_NAMES = {"fan": "AXI5", "lpc": "LPCMap", "hpc": "HPCMap", "hpt": "HPTMap", "lpt": "LPTMap"}
# Areas sized at design and fixed off design.
SIZED_AREAS = ["inlet", "fan", "splitter_core_duct", "lpc", "lpc_duct", "hpc", "bld3",
               "burner", "hpt", "hpt_duct", "lpt", "lpt_duct", "bypass_duct", "mixer",
               "mixer_duct", "afterburner"]


def build(inputs):
    """The DESIGN + OD problem of `inputs` (the reference's design_inputs format). Optional
    keys for other definitions: "map_names" (as MAP_NAMES), "W_design_lbm_s" (design sized
    by airflow instead of Fn_target_lbf), "W_max_lbm_s" (the off-design airflow balance's
    upper bound, 200 by default), "BPR_min" (the off-design bypass ratio's lower bound, 0.25
    by default), T_afterburner_target_R None (afterburner unlit, FAR 0)."""
    import openmdao.api as om
    import pycycle.api as pyc

    maps = {machine: getattr(pyc, name)
            for machine, name in {**MAP_NAMES, **inputs.get("map_names", {})}.items()}
    afterburner_lit = inputs["T_afterburner_target_R"] is not None
    sized_by_airflow = "W_design_lbm_s" in inputs

    class Engine(pyc.Cycle):
        def setup(self):
            design = self.options["design"]
            self.options["thermo_method"] = "CEA"
            self.options["thermo_data"] = pyc.species_data.janaf
            fuel = "Jet-A(g)"
            lp, hp = [("Nmech", "LP_Nmech")], [("Nmech", "HP_Nmech")]
            # Added in flow order: OpenMDAO runs subsystems in the order they were added,
            # and pyCycle's Newton relies on that first pass.
            elements = {
                "fc": (pyc.FlightConditions(), None),
                "inlet": (pyc.Inlet(), None),
                "fan": (pyc.Compressor(map_data=maps["fan"], map_extrap=True), lp),
                "splitter": (pyc.Splitter(), None),
                "lpc": (pyc.Compressor(map_data=maps["lpc"], map_extrap=True), lp),
                "hpc": (pyc.Compressor(map_data=maps["hpc"], bleed_names=["cool1"],
                                       map_extrap=True), hp),
                "bld3": (pyc.BleedOut(bleed_names=["cool3"]), None),
                "burner": (pyc.Combustor(fuel_type=fuel), None),
                "hpt": (pyc.Turbine(map_data=maps["hpt"], bleed_names=["cool3"],
                                    map_extrap=True), hp),
                "lpt": (pyc.Turbine(map_data=maps["lpt"], bleed_names=["cool1"],
                                    map_extrap=True), lp),
                "mixer": (pyc.Mixer(designed_stream=1), None),
                "afterburner": (pyc.Combustor(fuel_type=fuel), None),
                "mixed_nozz": (pyc.Nozzle(nozzType="CD", lossCoef="Cfg"), None),
            }
            order = ["fc", "inlet", "inlet_duct", "fan", "splitter", "splitter_core_duct",
                     "lpc", "lpc_duct", "hpc", "bld3", "burner", "hpt", "hpt_duct", "lpt",
                     "lpt_duct", "bypass_duct", "mixer", "mixer_duct", "afterburner",
                     "mixed_nozz"]
            for name in order:
                element, promotes = elements.get(name, (None, None))
                if element is None:
                    element = pyc.Duct()
                if promotes:
                    self.add_subsystem(name, element, promotes_inputs=promotes)
                else:
                    self.add_subsystem(name, element)
            add = self.add_subsystem
            add("lp_shaft", pyc.Shaft(num_ports=3), promotes_inputs=lp)
            add("hp_shaft", pyc.Shaft(num_ports=2), promotes_inputs=hp)
            add("perf", pyc.Performance(num_nozzles=1, num_burners=2))

            for element, upstream in FLOW_PATH:
                self.pyc_connect_flow(upstream, f"{element}.Fl_I")
            self.pyc_connect_flow("lpt_duct.Fl_O", "mixer.Fl_I1")
            self.pyc_connect_flow("bypass_duct.Fl_O", "mixer.Fl_I2")
            self.pyc_connect_flow("hpc.cool1", "lpt.cool1", connect_stat=False)
            self.pyc_connect_flow("bld3.cool3", "hpt.cool3", connect_stat=False)
            for source, target in [
                ("inlet.Fl_O:tot:P", "perf.Pt2"), ("hpc.Fl_O:tot:P", "perf.Pt3"),
                ("burner.Wfuel", "perf.Wfuel_0"), ("afterburner.Wfuel", "perf.Wfuel_1"),
                ("inlet.F_ram", "perf.ram_drag"), ("mixed_nozz.Fg", "perf.Fg_0"),
                ("fan.trq", "lp_shaft.trq_0"), ("lpc.trq", "lp_shaft.trq_1"),
                ("lpt.trq", "lp_shaft.trq_2"), ("hpc.trq", "hp_shaft.trq_0"),
                ("hpt.trq", "hp_shaft.trq_1"), ("fc.Fl_O:stat:P", "mixed_nozz.Ps_exhaust")]:
                self.connect(source, target)

            balance = add("balance", om.BalanceComp())

            def close(name, target, lhs, rhs=None, **options):
                balance.add_balance(name, **options)
                self.connect(f"balance.{name}", target)
                self.connect(lhs, f"balance.lhs:{name}")
                if rhs:
                    self.connect(rhs, f"balance.rhs:{name}")

            burners = [("burner", "FAR_core")] + ([("afterburner", "FAR_ab")] if afterburner_lit else [])
            for burner, name in burners:
                close(name, f"{burner}.Fl_I:FAR", f"{burner}.Fl_O:tot:T", eq_units="degR",
                      lower=1e-4, val=0.017, **({} if design else {"upper": 0.06}))
            if design:
                if not sized_by_airflow:
                    close("W", "fc.W", "perf.Fn", lower=1e-3, upper=200.0, units="lbm/s",
                          eq_units="lbf")
                close("BPR", "splitter.BPR", "mixer.ER", eq_units=None, lower=0.25, val=5.0)
                for shaft, turbine in [("lp_shaft", "lpt"), ("hp_shaft", "hpt")]:
                    close(f"{turbine}_PR", f"{turbine}.PR", f"{shaft}.pwr_in",
                          f"{shaft}.pwr_out", val=1.5, lower=1.001, upper=8, eq_units="hp",
                          use_mult=True, mult_val=-1)
            else:
                close("W", "fc.W", "mixed_nozz.Throat:stat:area", lower=1e-3,
                      upper=inputs.get("W_max_lbm_s", 200.0),
                      units="lbm/s", eq_units="inch**2")
                close("BPR", "splitter.BPR", "mixer.Fl_I1_calc:stat:P",
                      "bypass_duct.Fl_O:stat:P", lower=inputs.get("BPR_min", 0.25), upper=5.0,
                      eq_units="psi")
                for shaft, speed in [("lp_shaft", "LP_Nmech"), ("hp_shaft", "HP_Nmech")]:
                    close(speed, speed, f"{shaft}.pwr_in", f"{shaft}.pwr_out", val=1.0,
                          units="rpm", lower=500.0, eq_units="hp", use_mult=True, mult_val=-1)

            newton = self.nonlinear_solver = om.NewtonSolver()
            newton.options.update(dict(atol=1e-6, rtol=1e-10, maxiter=10, solve_subsystems=True,
                                       max_sub_solves=100, reraise_child_analysiserror=False))
            newton.linesearch = om.BoundsEnforceLS()
            newton.linesearch.options["bound_enforcement"] = "scalar"
            self.linear_solver = om.DirectSolver(assemble_jac=True)
            super().setup()

    class Points(pyc.MPCycle):
        def setup(self):
            self.pyc_add_pnt("DESIGN", Engine(design=True, thermo_method="CEA"))
            self.set_input_defaults("DESIGN.balance.rhs:BPR", inputs["mixer_ER_target (Pt core / Pt bypass, 'defined as 1 over 2')"])
            for element, mach in inputs["element_design_MN"].items():
                self.set_input_defaults(f"DESIGN.{element}" + ("" if "." in element else ".MN"), mach)
            self.set_input_defaults("DESIGN.LP_Nmech", inputs["LP_Nmech_design_rpm"], units="rpm")
            self.set_input_defaults("DESIGN.HP_Nmech", inputs["HP_Nmech_design_rpm"], units="rpm")
            if afterburner_lit:
                self.pyc_add_cycle_param("balance.rhs:FAR_ab", inputs["T_afterburner_target_R"], units="degR")
            else:
                self.pyc_add_cycle_param("afterburner.Fl_I:FAR", 0.0)
            self.pyc_add_cycle_param("hp_shaft.HPX", inputs["HPX_hp"], units="hp")
            self.pyc_add_cycle_param("inlet.ram_recovery", inputs["inlet_ram_recovery"])
            for element, loss in inputs["dPqP"].items():
                self.pyc_add_cycle_param(f"{element}.dPqP", loss)
            self.pyc_add_cycle_param("mixed_nozz.Cfg", inputs["mixed_nozz"]["Cfg"])
            cool1, cool3 = inputs["bleeds"]["hpc.cool1"], inputs["bleeds"]["bld3.cool3"]
            for key in ("frac_W", "frac_P", "frac_work"):
                self.pyc_add_cycle_param(f"hpc.cool1:{key}", cool1[key])
            self.pyc_add_cycle_param("bld3.cool3:frac_W", cool3["frac_W"])
            self.pyc_add_cycle_param("hpt.cool3:frac_P", 1.0)
            self.pyc_add_cycle_param("lpt.cool1:frac_P", 1.0)

            od = inputs["od_point"]
            self.pyc_add_pnt("OD", Engine(design=False, thermo_method="CEA"))
            self.set_input_defaults("OD.balance.rhs:FAR_core", od["T4_R"], units="degR")
            self.set_input_defaults("OD.fc.alt", od["alt_ft"], units="ft")
            self.set_input_defaults("OD.fc.MN", od["MN"])

            for machine in ("fan", "lpc", "hpc"):
                for scalar in ("s_PR", "s_Wc", "s_eff", "s_Nc"):
                    self.pyc_connect_des_od(f"{machine}.{scalar}", f"{machine}.{scalar}")
            for machine in ("hpt", "lpt"):
                for scalar in ("s_PR", "s_Wp", "s_eff", "s_Np"):
                    self.pyc_connect_des_od(f"{machine}.{scalar}", f"{machine}.{scalar}")
            self.pyc_connect_des_od("mixed_nozz.Throat:stat:area", "balance.rhs:W")
            for element in SIZED_AREAS:
                self.pyc_connect_des_od(f"{element}.Fl_O:stat:area", f"{element}.area")
            self.pyc_connect_des_od("splitter.Fl_O1:stat:area", "splitter.area1")
            self.pyc_connect_des_od("splitter.Fl_O2:stat:area", "splitter.area2")
            self.pyc_connect_des_od("mixer.Fl_I1_calc:stat:area", "mixer.Fl_I1_stat_calc.area")
            super().setup()

    problem = om.Problem()
    problem.model = Points()
    problem.setup()
    for machine in ("fan", "lpc", "hpc"):
        problem.set_val(f"DESIGN.{machine}.PR", inputs[machine]["PR"])
        problem.set_val(f"DESIGN.{machine}.eff", inputs[machine]["eff"])
    problem.set_val("DESIGN.hpt.eff", inputs["hpt_eff"])
    problem.set_val("DESIGN.lpt.eff", inputs["lpt_eff"])
    problem.set_val("DESIGN.fc.alt", inputs["alt_ft"], units="ft")
    problem.set_val("DESIGN.fc.MN", inputs["MN"])
    if sized_by_airflow:
        problem.set_val("DESIGN.fc.W", inputs["W_design_lbm_s"], units="lbm/s")
    else:
        problem.set_val("DESIGN.balance.rhs:W", inputs["Fn_target_lbf"], units="lbf")
    problem.set_val("DESIGN.balance.rhs:FAR_core", inputs["T4_target_R"], units="degR")
    return problem


def initial_guess(problem):
    """Starting values for the balances (pyCycle needs them; these are round numbers of the
    right magnitude, set anew before every timed solve so each run starts cold)."""
    for point in ("DESIGN", "OD"):
        guesses = {"balance.FAR_core": 0.025, "balance.FAR_ab": 0.025, "fc.balance.Pt": 5.2,
                   "fc.balance.Tt": 440.0, "mixer.balance.P_tot": 15.0}
        if point == "DESIGN":
            guesses.update({"balance.BPR": 1.0, "balance.W": 100.0, "balance.lpt_PR": 3.5,
                            "balance.hpt_PR": 2.5})
        else:
            guesses.update({"balance.BPR": 2.5, "balance.W": 50.0, "balance.HP_Nmech": 14000.0,
                            "balance.LP_Nmech": 4000.0, "hpt.PR": 2.0, "lpt.PR": 4.0,
                            "fan.map.RlineMap": 2.0, "lpc.map.RlineMap": 2.0,
                            "hpc.map.RlineMap": 2.0})
        for name, value in guesses.items():
            try:
                problem[f"{point}.{name}"] = value
            except KeyError:  # a balance this configuration does not have
                pass


def results(problem, point):
    value = lambda name, units=None: float(problem.get_val(f"{point}.{name}", units=units)[0])
    return {
        "Fn_lbf": value("perf.Fn", "lbf"),
        "Fg_lbf": value("perf.Fg", "lbf"),
        "Wfuel_lbm_s": value("perf.Wfuel", "lbm/s"),
        "TSFC_lbm_h_lbf": value("perf.TSFC"),
        "W_inlet_lbm_s": value("inlet.Fl_O:stat:W", "lbm/s"),
        "BPR": value("balance.BPR"),
        "OPR": value("perf.OPR"),
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3, help="timed cold solves (default 3)")
    parser.add_argument("--json", type=Path, help="write the solved points and times here")
    args = parser.parse_args()
    ensure_pycycle()
    import openmdao.api as om  # noqa: F401  (imported after the venv is in place)

    reference = json.loads(REFERENCE.read_text())
    problem = build(reference["design_inputs"])
    problem.set_solver_print(level=-1)
    times = []
    for _ in range(max(1, args.repeats)):
        initial_guess(problem)
        start = time.perf_counter()
        problem.run_model()
        times.append(time.perf_counter() - start)
    times.sort()
    median = times[len(times) // 2]
    print(f"pyCycle mixed-flow turbofan: DESIGN + OD solved cold "
          f"{len(times)} times; median {median:.2f} s, range {times[0]:.2f}-{times[-1]:.2f} s "
          f"(about {median / 2:.2f} s per operating point)")
    solved = {}
    print(f"{'point':6} {'quantity':16} {'this run':>14} {'recorded':>14} {'delta':>10}")
    for point in ("DESIGN", "OD"):
        solved[point] = results(problem, point)
        recorded = reference["points"][point]
        for name, value in solved[point].items():
            if name in recorded:
                delta = value / recorded[name] - 1.0
                print(f"{point:6} {name:16} {value:14.6f} {recorded[name]:14.6f} {delta:10.2e}")
    if args.json:
        args.json.write_text(json.dumps({"seconds": times, "points": solved}, indent=1))


if __name__ == "__main__":
    main()
