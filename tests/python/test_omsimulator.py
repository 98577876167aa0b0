"""The FMUs in OMSimulator 3 (OpenModelica's SSP simulator, ../shared/tools/checkers/
omsimulator), each run in a process of its own by oms_run.py:

* the packed mission target/fmu/TbccMission.ssp, as it is, reaches the main job's figures
  (time to Mach 4, fuel burned, final Mach number; target/mission/summary.json of
  `cargo run --release -p fmu`) within 1e-3 relative, and OMSimulator logs no error: its
  names resolve (no component is named like the first part of a variable) and, with the
  dependencies the FMUs declare, it finds no algebraic loop to iterate on. OMSimulator orders
  the two FMUs by those dependencies (the vehicle first, the engine then sees the vehicle's
  new outputs) where the main job steps both from the same inputs (Jacobi), so the figures
  agree to the coupling's first order in the step, not to round-off. OMSimulator ends a run
  on any fmi2Warning from fmi2DoStep; the TbccEngine logs its warnings and returns fmi2OK.
* a single-FMU SSP of each model (written here: SystemStructure.ssd and the FMU) runs the
  model's default experiment to the outputs fmpy gets stepping the same FMU with the same
  communication step, within 1e-9 relative.
"""

import csv
import json
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

import interop
import mission

REPO = Path(__file__).resolve().parents[2]
SUMMARY_REL = 1e-3
SINGLE_REL = 1e-9


def omsimulator_path():
    path = Path(os.environ.get("OMS_PYTHONPATH", REPO.parent / "shared" / "tools" / "checkers"
                               / "omsimulator"))
    if not (path / "OMSimulator").is_dir():
        pytest.fail(f"OMSimulator's Python package is not in {path} (set OMS_PYTHONPATH)",
                    pytrace=False)
    return path


def run_oms(ssp, stop, step, workdir):
    """Runs `ssp` to `stop`; returns the result columns (name without the system prefix ->
    array) and the log's error lines."""
    result, log = workdir / "result.csv", workdir / "oms.log"
    env = dict(os.environ, PYTHONPATH=str(omsimulator_path()))
    done = subprocess.run(
        [sys.executable, str(Path(__file__).parent / "oms_run.py"), str(ssp), repr(stop),
         repr(step), str(result), str(log)],
        capture_output=True, text=True, timeout=900, env=env, cwd=workdir)
    text = log.read_text(errors="replace") if log.exists() else ""
    assert done.returncode == 0, (f"OMSimulator failed ({done.returncode}): "
                                  f"{done.stdout[-1500:]}{done.stderr[-1500:]}{text[-1500:]}")
    with open(result, newline="") as f:
        rows = list(csv.reader(f))
    header = [h.split(".", 1)[1] if "." in h else h for h in rows[0]]
    data = np.array(rows[1:], dtype=float)
    errors = [line for line in text.splitlines() if line.lstrip().lower().startswith("error")]
    return {name: data[:, i] for i, name in enumerate(header)}, errors


@pytest.fixture(scope="module")
def main_summary():
    """The main job's summary: summary.json when it is newer than the packed SSP, else the
    main job is run here."""
    target = mission.target_dir()
    summary = target / "mission" / "summary.json"
    ssp = target / "fmu" / "TbccMission.ssp"
    if summary.is_file() and ssp.is_file() and summary.stat().st_mtime > ssp.stat().st_mtime:
        return json.loads(summary.read_text())
    _, figures, _ = mission.run_main_job(target)
    return figures


def test_mission_ssp_reaches_the_main_jobs_figures(main_summary, tmp_path):
    ssp = interop.fmu_file("HypersonicVehicle").with_name("TbccMission.ssp")
    system = mission.read_system(ssp)
    series, errors = run_oms(ssp, main_summary["final_time"], system.step_size, tmp_path)
    assert not errors, f"OMSimulator logged {len(errors)} errors, the first: {errors[0]}"
    ours = mission.summary_of(series)
    for key in ("time_to_mach4", "fuel_burned", "final_mach"):
        reference = main_summary[key]
        deviation = abs(ours[key] - reference) / abs(reference)
        print(f"OMSimulator {key}: {ours[key]!r}, main job {reference!r}, relative "
              f"deviation {deviation:.2e}")
        assert deviation <= SUMMARY_REL, key


SINGLE_SSD = """<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" name="{model}Alone" version="1.0">
  <ssd:System name="{model}Alone">
    <ssd:Elements>
      <ssd:Component name="{model}" type="application/x-fmu-sharedlibrary" source="resources/{model}.fmu"/>
    </ssd:Elements>
  </ssd:System>
  <ssd:DefaultExperiment startTime="{start}" stopTime="{stop}"/>
</ssd:SystemStructureDescription>
"""


@pytest.mark.parametrize("model", interop.MODELS)
def test_single_fmu_ssp_gives_the_outputs_fmpy_gets(model, tmp_path):
    packed = interop.Packed(model, tmp_path / "fmpy")
    experiment = packed.description.defaultExperiment
    start, stop, step = (float(x) for x in (experiment.startTime, experiment.stopTime,
                                            experiment.stepSize))
    ssp = tmp_path / f"{model}Alone.ssp"
    with zipfile.ZipFile(ssp, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", SINGLE_SSD.format(model=model, start=start, stop=stop))
        z.write(packed.path, f"resources/{model}.fmu")
    series, errors = run_oms(ssp, stop, step, tmp_path)
    assert not errors, f"OMSimulator logged {len(errors)} errors, the first: {errors[0]}"

    outputs = [v.name for v in packed.description.modelVariables
               if v.causality == "output" and v.type == "Real"]
    s = packed.instance()
    try:
        s.initialize(stop_time=stop)
        s.step(step, round((stop - start) / step))
        reference = s.get(outputs)
    finally:
        s.free()
    assert abs(series["time"][-1] - stop) <= 1e-9 * max(1.0, stop)
    worst = (0.0, None)
    for name in outputs:
        column = series[f"{model}.{name}"]
        scale = np.max(np.abs(column))
        deviation = abs(column[-1] - reference[name]) / (abs(reference[name]) + scale + 1e-300)
        worst = max(worst, (deviation, name), key=lambda w: w[0])
    print(f"{model} alone in OMSimulator against fmpy: {len(outputs)} outputs at t = {stop} s, "
          f"worst relative deviation {worst[0]:.2e} ({worst[1]})")
    assert worst[0] <= SINGLE_REL, worst
