"""The work of one Dask task: one mission or one deck point, run by the project's own
binaries in a subprocess. A task never raises for a run that fails: it returns the row with
status "failed" and the binary's message, so the study records it and goes on.

The functions take and return plain values (str, float, dict) and import nothing beyond
the standard library, so that any worker with the same files at the same paths (this
machine, or a cluster on a shared file system) and the checkout on its PYTHONPATH can run
them.
"""

import json
import math
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

# The summary.json figures of fmu/src/mission/report.rs a mission row carries.
MISSION_FIGURES = [
    "time_to_mach4",
    "fuel_to_mach4",
    "fuel_burned",
    "transition_start_mach",
    "transition_start_time",
    "transition_end_mach",
    "transition_end_time",
    "thrust_at_transition",
    "thrust_deviation",
    "tt2_max_before_transition",
    "surge_margin_min",
    "over_temperature",
    "final_time",
    "final_mach",
    "final_altitude",
]

# The deck's columns from the JSON outputs of `tbcc-turbofan combined`: the FMU's variable
# name and unit (the header reads `name [unit]`) for each output.
DECK_OUTPUTS = [
    ("thrust.installed", "N", "installed_thrust"),
    ("thrust.net", "N", "net_thrust"),
    ("thrust.gross", "N", "gross_thrust"),
    ("fuel.massFlow", "kg/s", "fuel_flow"),
    ("performance.sfcInstalled", "kg/(N.h)", "installed_sfc"),
    ("performance.ispInstalled", "s", "installed_isp"),
    ("airflow.captured", "kg/s", "captured_flow"),
    ("airflow.turbofan", "kg/s", "turbofan_flow"),
    ("airflow.ramjet", "kg/s", "ramjet_flow"),
    ("airflow.spilled", "kg/s", "spilled_flow"),
    ("airflow.bypass", "kg/s", "bypass_door_flow"),
    ("drag.spillage", "N", "spillage_drag"),
    ("drag.bleed", "N", "bleed_drag"),
    ("drag.bypass", "N", "bypass_drag"),
    ("drag.base", "N", "base_drag"),
    ("drag.total", "N", "total_drag"),
    ("inlet.Tt2", "K", "tt2"),
    ("turbofan.surgeMargin", "1", "surge_margin"),
    ("mode.current", "", "mode"),
]

# How long one run may take before it is stopped and recorded as failed [s].
MISSION_TIMEOUT = 900.0
DECK_POINT_TIMEOUT = 120.0


def _message(done):
    """The last line the binary wrote to standard error (its error), else its exit status."""
    lines = [line for line in done.stderr.splitlines() if line.strip()]
    return lines[-1].strip() if lines else f"exit status {done.returncode}"


def _finite_or_none(x):
    return x if isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) \
        else None


def _run(command, timeout, blank, parse):
    """Runs `command`; `parse(stdout)` gives the figures of a run that exits 0 (and a
    message, e.g. warnings). Returns `blank` updated with them, status ("ok", "warning"
    with the message, "failed"), message and wall time; a failure of any kind is a row
    with status "failed"."""
    started = time.perf_counter()
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
        if done.returncode != 0:
            status, message = "failed", _message(done)
        else:
            figures, message = parse(done.stdout)
            blank = {**blank, **figures}
            # A run that ended but warned (e.g. a deck point where the turbofan could not
            # be solved and shut down) is not a plain "ok".
            status = "warning" if message else "ok"
    except subprocess.TimeoutExpired:
        status, message = "failed", f"timed out after {timeout} s"
    except (OSError, ValueError, KeyError, TypeError) as e:
        status, message = "failed", f"{type(e).__name__}: {e}"
    return {**blank, "status": status, "message": message,
            "wall_time": time.perf_counter() - started}


def run_mission(overrides, fmu_binary, stop_time=None, timeout=MISSION_TIMEOUT):
    """One mission of the packed SSP with `overrides` ({"component.variable": value}),
    ending at the vehicle's target Mach or at `stop_time` [s] (default: the SSP's);
    returns the summary figures, the status ("ok" or "failed"), the message and the wall
    time. The results go to a temporary folder that is removed afterwards."""
    out = Path(tempfile.mkdtemp(prefix="tbcc-study-"))
    command = [str(fmu_binary), "--mission-only", "--no-plots", "--out", str(out)]
    if stop_time is not None:
        command += ["--stop-time", repr(float(stop_time))]
    for name, value in overrides.items():
        command += ["--set", f"{name}={value}"]

    def parse(_stdout):
        summary = json.loads((out / "summary.json").read_text())
        figures = {}
        for name in MISSION_FIGURES:
            value = summary[name]
            figures[name] = value if isinstance(value, bool) else _finite_or_none(value)
        return figures, ""

    try:
        return _run(command, timeout, {name: None for name in MISSION_FIGURES}, parse)
    finally:
        shutil.rmtree(out, ignore_errors=True)


def deck_columns():
    return [f"{name} [{unit}]" for name, unit, _ in DECK_OUTPUTS]


def run_deck_point(point, turbofan_binary, seconds, timeout=DECK_POINT_TIMEOUT):
    """One settled point of the combined engine: `point` holds mode (1 turbofan, 2 ramjet),
    Mach, geometric altitude [m], throttle and afterburner, plus the engine options
    (scale, inlet design Mach, definition file); the same physics as the FMU
    (`tbcc-turbofan combined`, flown `seconds` at fixed inputs)."""
    command = [
        str(turbofan_binary), "combined", "--geometric",
        "--mode", str(point["mode"]),
        "--mach", repr(float(point["Mach"])),
        "--altitude-m", repr(float(point["altitude"])),
        "--throttle", repr(float(point["throttle"])),
        "--afterburner", repr(float(point["afterburner"])),
        "--seconds", repr(float(seconds)),
    ]
    for option in ("scale", "inlet-design-mach", "engine"):
        if point.get(option) is not None:
            command += [f"--{option}", str(point[option])]

    def parse(stdout):
        result = json.loads(stdout)
        outputs = result["outputs"]
        figures = {column: _finite_or_none(outputs[key])
                   for (_, _, key), column in zip(DECK_OUTPUTS, deck_columns())}
        return figures, "; ".join(result.get("warnings", []))

    return _run(command, timeout, {column: None for column in deck_columns()}, parse)
