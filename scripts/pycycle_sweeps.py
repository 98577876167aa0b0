#!/usr/bin/env python3
"""Makes tests/data/pycycle_mixedflow_sweeps.json: NASA pyCycle's mixed-flow turbofan
(the case of ../shared/reference/pycycle-mixedflow-turbofan.json, built by
scripts/pycycle_reference.py) solved off design along three independent sweeps, the
reference for the cycle's fidelity with equilibrium chemistry (issue 13, item 3):

* T4 at Mach 0.8 / 35 kft: 2700, 2900, 3100, 3300 R;
* Mach 0.9, 1.2, 1.5, 1.8, 2.0 at 35 kft, T4 = 3100 R;
* altitude 0, 10, 20, 30 kft at Mach 0.8, T4 = 3100 R.

Afterburner exit temperature held at the case's 3400 R throughout. Each point continues
from the previous one of its sweep (pyCycle's Newton needs a near start away from the
design point); a point that fails is recorded with its error rather than left out.

    python3 scripts/pycycle_sweeps.py     (about 20 s per point)
"""

import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import pycycle_reference as reference  # noqa: E402

OUT = reference.ROOT / "tests" / "data" / "pycycle_mixedflow_sweeps.json"
SWEEPS = {
    "T4_at_M0.8_35kft": [(0.8, 35000.0, t4) for t4 in (3100.0, 2900.0, 2700.0, 3300.0)],
    "Mach_at_35kft": [(mach, 35000.0, 3100.0) for mach in (0.9, 1.2, 1.5, 1.8, 2.0)],
    "altitude_at_M0.8": [(0.8, alt, 3100.0) for alt in (30000.0, 20000.0, 10000.0, 0.0)],
}


def main():
    reference.ensure_pycycle()
    import os
    os.chdir(reference.ROOT / "target")  # OpenMDAO writes its report folders to the cwd
    case = json.loads(reference.REFERENCE.read_text())
    problem = reference.build(case["design_inputs"])
    problem.set_solver_print(level=-1)
    out = {"what": __doc__.splitlines()[0], "units": "pyCycle's English units (lbf, lbm/s, R)",
           "sweeps": {}}
    for sweep, points in SWEEPS.items():
        reference.initial_guess(problem)
        rows = []
        for mach, alt, t4 in points:
            problem.set_val("OD.fc.MN", mach)
            problem.set_val("OD.fc.alt", alt, units="ft")
            problem.set_val("OD.balance.rhs:FAR_core", t4, units="degR")
            start = time.perf_counter()
            row = {"MN": mach, "alt_ft": alt, "T4_R": t4}
            try:
                problem.run_model()
                row.update(reference.results(problem, "OD"))
                converged = not problem.model.nonlinear_solver._iter_count >= 10
                row["converged"] = bool(converged)
            except Exception as error:  # recorded, so a gap in the data is visible
                row["error"] = f"{type(error).__name__}: {error}"[:300]
            row["seconds"] = time.perf_counter() - start
            rows.append(row)
            print(sweep, row, flush=True)
        out["sweeps"][sweep] = rows
        OUT.write_text(json.dumps(out, indent=1))
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
