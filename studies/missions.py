"""Mission studies: a grid of parameter overrides of the default mission (any engine or
vehicle parameter, `component.variable`), and the paper's transition-Mach study on it.

Wang et al. 2011 chose the transition Mach number from two constraints: the turbofan's
fan-face total temperature must stay below its limit until the transition (not too late),
and the installed thrust may deviate at most 10 % through it. The study flies the default
mission (the 50 kPa climb of ssp/TbccMission) and the 30 and 70 kPa climbs with
`TbccEngine.transition.Mach` from 2.0 to 3.5 by 0.1 and applies both constraints to the summary
figures of each mission.
"""

import itertools
import zipfile

import numpy as np

from . import paths, tasks
from .runner import Run, key_of

TRANSITION = "TbccEngine.transition.Mach"
DYNAMIC_PRESSURE = "HypersonicVehicle.guidance.dynamicPressure"
TT2_LIMIT = "TbccEngine.limits.Tt2Max"
THRUST_DEVIATION_LIMIT = 0.10  # Wang et al. 2011: at most 10 % through the transition
# The transition starts at the first communication point at or above transition.Mach;
# a start this far below it was forced early by the fan-face temperature limit.
EARLY_START = 0.02

PAPER_MACHS = [round(2.0 + 0.1 * i, 1) for i in range(16)]
PAPER_PRESSURES = [30_000.0, 50_000.0, 70_000.0]


def parse_values(text):
    """`name=v1,v2,...` as (name, [values]); numbers stay text as given, so the key of a
    run reads as the command line."""
    name, sep, values = text.partition("=")
    if not sep or "." not in name or not values:
        raise ValueError(f"{text!r} is not component.variable=value[,value...]")
    return name, [v.strip() for v in values.split(",") if v.strip()]


def grid(sweeps):
    """Every combination of the (name, values) sweeps, as ordered dicts of overrides."""
    names = [name for name, _ in sweeps]
    return [dict(zip(names, combo)) for combo in itertools.product(*(v for _, v in sweeps))]


# The SSP's stopTime (400 s) ends the 30 kPa climb before Mach 4: the study's missions may
# fly this long, and still end where the vehicle reaches its target Mach.
STUDY_STOP_TIME = 1200.0


def mission_runs(overrides_list, stop_time=None, target=None):
    fmu = str(paths.binary("fmu", target))
    return [Run(key_of(o), dict(o), tasks.run_mission, (o, fmu, stop_time))
            for o in overrides_list]


def paper_runs(machs=PAPER_MACHS, pressures=PAPER_PRESSURES, target=None):
    """The transition-Mach study: every transition Mach on every climb."""
    return mission_runs(
        [{DYNAMIC_PRESSURE: f"{q:g}", TRANSITION: f"{m:g}"} for q in pressures for m in machs],
        STUDY_STOP_TIME, target)


def engine_parameter_start(name, target=None):
    """The start value of a TbccEngine parameter from the packed FMU's modelDescription."""
    import xml.etree.ElementTree as ET

    fmu = (target or paths.target_dir()) / "fmu" / "TbccEngine.fmu"
    with zipfile.ZipFile(fmu) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    for v in root.iter("ScalarVariable"):
        if v.attrib["name"] == name:
            return float(next(iter(v)).attrib["start"])
    raise KeyError(f"{fmu} has no variable {name}")


def number(row, name):
    text = row.get(name, "")
    return float(text) if text not in ("", None) else np.nan


def assess(rows, tt2_limit):
    """Per mission of the paper study: the constraints met or not, from its row of the
    table. Returns a list of dicts sorted by climb and transition Mach."""
    out = []
    for row in rows:
        scheduled = number(row, TRANSITION)
        ok = row["status"] == "ok"
        start = number(row, "transition_start_mach")
        deviation = number(row, "thrust_deviation")
        tt2 = number(row, "tt2_max_before_transition")
        early = ok and np.isfinite(start) and start < scheduled - EARLY_START
        reached = ok and np.isfinite(number(row, "time_to_mach4"))
        over = row.get("over_temperature") == "true"
        thrust_ok = ok and np.isfinite(deviation) and deviation <= THRUST_DEVIATION_LIMIT
        temperature_ok = ok and not early and not over and tt2 <= tt2_limit
        out.append({
            "q": number(row, DYNAMIC_PRESSURE), "mach": scheduled, "status": row["status"],
            "message": row.get("message", ""), "start": start, "deviation": deviation,
            "tt2": tt2, "early": early, "over_temperature": over, "reached": reached,
            "thrust_ok": thrust_ok, "temperature_ok": temperature_ok,
            "allowed": thrust_ok and temperature_ok and reached,
            "time": number(row, "time_to_mach4"), "fuel": number(row, "fuel_to_mach4"),
            "fuel_burned": number(row, "fuel_burned"), "final_time": number(row, "final_time"),
        })
    return sorted(out, key=lambda a: (a["q"], a["mach"]))


def _span(machs):
    """Mach numbers as short ranges: 2.0-2.8, 3.1."""
    if not machs:
        return "none"
    parts, first, last = [], machs[0], machs[0]
    for m in machs[1:]:
        if m - last < 0.1 + 1e-9:
            last = m
        else:
            parts.append((first, last))
            first = last = m
    parts.append((first, last))
    return ", ".join(f"{a:.1f}" if a == b else f"{a:.1f}-{b:.1f}" for a, b in parts)


def summary_markdown(assessed, tt2_limit):
    """The study's findings: per climb which transition Mach numbers meet both constraints
    and which of them needs the least fuel to Mach 4; a table of every mission."""
    lines = [f"Constraints: installed thrust within {THRUST_DEVIATION_LIMIT:.0%} of its value at "
             f"the transition start through the transition; fan-face total temperature below "
             f"limits.Tt2Max = {tt2_limit:g} K until the scheduled transition (a transition "
             f"the limit starts early does not meet it) and limits.overTemperature never set "
             f"(the turbofan above the limit while it still runs in the transition); Mach 4 "
             f"reached.", "",
             "| climb | transition Mach allowed | least fuel to Mach 4 among them | "
             "least time to Mach 4 among them | thrust limit fails at | started early at | "
             "over Tt2Max at | Mach 4 not reached at |",
             "|---|---|---|---|---|---|---|---|"]
    def ran(a):
        return a["status"] == "ok"

    for q in sorted({a["q"] for a in assessed}):
        climb = [a for a in assessed if a["q"] == q]
        allowed = [a for a in climb if a["allowed"]]
        best = min(allowed, key=lambda a: a["fuel"]) if allowed else None
        fastest = min(allowed, key=lambda a: a["time"]) if allowed else None
        lines.append(
            f"| {q / 1000:g} kPa | {_span([a['mach'] for a in allowed])} | "
            + (f"Mach {best['mach']:.1f}: {best['fuel']:.0f} kg" if best else "none") + " | "
            + (f"Mach {fastest['mach']:.1f}: {fastest['time']:.1f} s" if fastest else "none")
            + f" | {_span([a['mach'] for a in climb if ran(a) and not a['thrust_ok']])}"
            f" | {_span([a['mach'] for a in climb if a['early']])}"
            f" | {_span([a['mach'] for a in climb if a['over_temperature']])}"
            f" | {_span([a['mach'] for a in climb if ran(a) and not a['reached']])} |")
    failed = [a for a in assessed if a["status"] != "ok"]
    if failed:
        lines += ["", "Missions that failed:", ""]
        lines += [f"- {a['q'] / 1000:g} kPa, transition.Mach {a['mach']:.1f}: {a['message']}"
                  for a in failed]
    lines += ["", "| climb | transition.Mach | starts at | largest thrust deviation | "
              "largest Tt2 before | time to Mach 4 | fuel to Mach 4 | allowed |",
              "|---|---|---|---|---|---|---|---|"]
    for a in assessed:
        if a["status"] != "ok":
            lines.append(f"| {a['q'] / 1000:g} kPa | {a['mach']:.1f} | failed | | | | | no |")
            continue
        if a["reached"]:
            time_fuel = f"{a['time']:.2f} s | {a['fuel']:.0f} kg"
        else:
            time_fuel = (f"not reached | {a['fuel_burned']:.0f} kg burned by "
                         f"t = {a['final_time']:.0f} s")
        lines.append(
            f"| {a['q'] / 1000:g} kPa | {a['mach']:.1f} | {a['start']:.3f} | "
            f"{100 * a['deviation']:.2f} % | {a['tt2']:.1f} K | {time_fuel} | "
            f"{'yes' if a['allowed'] else 'no'} |")
    return "\n".join(lines) + "\n"
