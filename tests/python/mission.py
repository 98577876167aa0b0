"""The default mission (ssp/TbccMission, packed as target/fmu/TbccMission.ssp) outside the
Rust master: its system read from SystemStructure.ssd, a Python fixed-step master on fmpy's
FMU2Slave, libcosim (libcosimpy) from the .ssp file itself, the main job's CSV and summary, and
the summary figures computed the same way from any of them.

Both masters couple as the Rust master (fmu/src/mission/mod.rs) and libcosim's fixed-step
algorithm do: SSP values set in the Instantiated state, setup and enter initialization, one
exchange pass per component, exit initialization, one more pass; then every step all
components step from the same time with the last inputs (Jacobi) and one pass follows.
"""

import csv
import json
import os
import subprocess
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np

SSD_NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
}
NANOSECONDS = 1_000_000_000
MODE_TRANSITION = 1
MODE_RAMJET = 2

# What the comparisons read: the main signals of the mission.
COMPARED = [
    "HypersonicVehicle.flight.Mach",
    "HypersonicVehicle.flight.altitude",
    "HypersonicVehicle.flight.velocity",
    "HypersonicVehicle.vehicle.mass",
    "HypersonicVehicle.vehicle.fuelBurned",
    "HypersonicVehicle.control.throttle",
    "TbccEngine.thrust.installed",
    "TbccEngine.fuel.massFlow",
    "TbccEngine.transition.fraction",
    "TbccEngine.mode.current",
]


def target_dir():
    root = Path(__file__).resolve().parents[2]
    return Path(os.environ.get("CARGO_TARGET_DIR", root / "target"))


class System:
    """SystemStructure.ssd: components (name -> FMU source, parameter values), connections
    and the default experiment."""

    def __init__(self, ssd_text):
        root = ET.fromstring(ssd_text)
        self.components = {}
        for c in root.iter(f"{{{SSD_NS['ssd']}}}Component"):
            parameters = {}
            binding = c.find("ssd:ParameterBindings/ssd:ParameterBinding", SSD_NS)
            if binding is not None:
                for p in binding.iter(f"{{{SSD_NS['ssv']}}}Parameter"):
                    (value,) = list(p)
                    kind = value.tag.split("}")[1]
                    text = value.attrib["value"]
                    parameters[p.attrib["name"]] = (
                        kind,
                        float(text) if kind == "Real"
                        else int(text) if kind == "Integer"
                        else text == "true",
                    )
            self.components[c.attrib["name"]] = (c.attrib["source"], parameters)
        self.connections = [
            ((k.attrib["startElement"], k.attrib["startConnector"]),
             (k.attrib["endElement"], k.attrib["endConnector"]))
            for k in root.iter(f"{{{SSD_NS['ssd']}}}Connection")
        ]
        experiment = root.find("ssd:DefaultExperiment", SSD_NS)
        self.start_time = float(experiment.attrib.get("startTime", 0.0))
        self.stop_time = float(experiment.attrib["stopTime"])
        algorithm = experiment.find(".//osp:FixedStepAlgorithm", SSD_NS)
        self.step_size = float(algorithm.attrib["baseStepSize"])
        self.steps = round((self.stop_time - self.start_time) / self.step_size)

    def parameter(self, component, name):
        return self.components[component][1][name][1]


def read_system(ssp_path):
    with zipfile.ZipFile(ssp_path) as z:
        return System(z.read("SystemStructure.ssd"))


def run_main_job(target):
    """The Rust master of `cargo run -p fmu` on the packed SSP (no build, no plots); returns
    the CSV columns and the summary it wrote."""
    binary = target / "release" / "fmu"
    assert binary.is_file(), f"{binary} is missing: run `cargo run --release -p fmu` first"
    done = subprocess.run(
        [str(binary), "--mission-only", "--no-plots"],
        capture_output=True, text=True, timeout=300,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    out = target / "mission"
    with open(out / "mission.csv", newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array(rows[1:], dtype=float)
    columns = {name: data[:, i] for i, name in enumerate(header)}
    summary = json.loads((out / "summary.json").read_text())
    return columns, summary, done.stdout


def summary_of(series):
    """The summary figures of fmu/src/mission/report.rs, from full-rate series (dict of
    arrays with 'time')."""
    t = series["time"]
    mach = series["HypersonicVehicle.flight.Mach"]
    mode = series["TbccEngine.mode.current"]
    thrust = series["TbccEngine.thrust.installed"]
    out = {"time_to_mach4": None, "transition_start_mach": None, "transition_end_mach": None,
           "thrust_deviation": None}
    above = np.nonzero(mach >= 4.0)[0]
    if len(above) and above[0] > 0:
        i = above[0]
        s = (4.0 - mach[i - 1]) / (mach[i] - mach[i - 1])
        out["time_to_mach4"] = t[i - 1] + s * (t[i] - t[i - 1])
    starts = np.nonzero(mode == MODE_TRANSITION)[0]
    if len(starts):
        s = starts[0]
        ends = np.nonzero(mode[s:] == MODE_RAMJET)[0]
        last = s + ends[0] if len(ends) else len(t) - 1
        out["transition_start_mach"] = mach[s]
        out["transition_start_time"] = t[s]
        out["transition_end_mach"] = mach[last] if len(ends) else None
        out["thrust_at_transition"] = thrust[s]
        out["thrust_deviation"] = float(np.max(np.abs(thrust[s:last + 1] / thrust[s] - 1.0)))
    out["fuel_burned"] = series["HypersonicVehicle.vehicle.fuelBurned"][-1]
    out["final_mach"] = mach[-1]
    return out


# ---------------------------------------------------------------------------- fmpy master

def run_fmpy(ssp_path, workdir, signals, steps):
    """`steps` communication steps of the mission with fmpy's FMU2Slave and a Python master
    loop; returns full-rate series of `signals` (component.variable) and 'time'."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    system = read_system(ssp_path)
    with zipfile.ZipFile(ssp_path) as z:
        z.extractall(workdir)
    slaves, descriptions = {}, {}
    for name, (source, _) in system.components.items():
        fmu = str(Path(workdir) / source)
        md = read_model_description(fmu)
        descriptions[name] = {v.name: v for v in md.modelVariables}
        slaves[name] = FMU2Slave(
            guid=md.guid, unzipDirectory=extract(fmu, str(Path(workdir) / name)),
            modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    setters = {"Real": "setReal", "Integer": "setInteger", "Boolean": "setBoolean"}
    getters = {"Real": "getReal", "Integer": "getInteger", "Boolean": "getBoolean"}

    def var(component, name):
        v = descriptions[component][name]
        return v.valueReference, v.type

    for name, slave in slaves.items():
        slave.instantiate()
        for pname, (_, value) in system.components[name][1].items():
            vr, kind = var(name, pname)
            getattr(slave, setters[kind])([vr], [value])
        slave.setupExperiment(startTime=system.start_time, stopTime=system.stop_time)
        slave.enterInitializationMode()

    # Reads grouped per component and type: one get call each per pass.
    reads = {}
    for component, variable in [c[0] for c in system.connections] + [
            tuple(s.split(".", 1)) for s in signals]:
        vr, kind = var(component, variable)
        lst = reads.setdefault((component, kind), [])
        if vr not in lst:
            lst.append(vr)
    values = {}

    def read():
        for (component, kind), vrs in reads.items():
            for vr, x in zip(vrs, getattr(slaves[component], getters[kind])(vrs)):
                values[(component, vr)] = x

    links = []
    for (sc, sv), (tc, tv) in system.connections:
        source_vr, _ = var(sc, sv)
        target_vr, kind = var(tc, tv)
        links.append((sc, source_vr, tc, target_vr, kind))

    def exchange():
        read()
        for sc, svr, tc, tvr, kind in links:
            getattr(slaves[tc], setters[kind])([tvr], [values[(sc, svr)]])

    recorded = [(s.split(".", 1)[0], var(*s.split(".", 1))[0]) for s in signals]
    for _ in slaves:
        exchange()
    for slave in slaves.values():
        slave.exitInitializationMode()
    exchange()
    rows = [[values[r] for r in recorded]]
    h = system.step_size
    for k in range(steps):
        t = system.start_time + k * h
        for slave in slaves.values():
            slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        exchange()
        rows.append([values[r] for r in recorded])
    for slave in slaves.values():
        slave.terminate()
        slave.freeInstance()
    data = np.array(rows, dtype=float)
    series = {s: data[:, i] for i, s in enumerate(signals)}
    series["time"] = system.start_time + h * np.arange(steps + 1)
    return series


# ---------------------------------------------------------------------------- libcosim

def run_libcosim(ssp_path, signals, steps):
    """`steps` communication steps of the mission in libcosim, loaded from the .ssp file
    (connections, parameter values and the fixed-step algorithm all from
    SystemStructure.ssd); returns full-rate series from the first step on."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    system = read_system(ssp_path)
    execution = CosimExecution.from_ssp_file(str(ssp_path))
    observer = CosimObserver.create_time_series(buffer_size=steps + 10)
    assert execution.add_observer(observer=observer)
    index = {}
    refs = {}
    for info in execution.slave_infos():
        name = info.name.decode()
        index[name] = info.index
        for v in execution.slave_variables(info.index):
            refs[(name, v.name.decode())] = (v.reference, v.type)
    kinds = {}
    for s in signals:
        component, variable = s.split(".", 1)
        vr, kind = refs[(component, variable)]
        kinds[s] = (index[component], vr, kind)
        ctype = (CosimVariableType.REAL if kind == CosimVariableType.REAL.value
                 else CosimVariableType.INTEGER)
        assert observer.start_time_series(index[component], vr, ctype), s
    stop_ns = round((system.start_time + steps * system.step_size) * NANOSECONDS)
    assert execution.simulate_until(target_time=stop_ns), execution.status()
    series = {}
    for s, (slave, vr, kind) in kinds.items():
        get = (observer.time_series_real_samples if kind == CosimVariableType.REAL.value
               else observer.time_series_integer_samples)
        times, numbers, samples = get(slave, vr, from_step=1, sample_count=steps)
        series[s] = np.array(samples, dtype=float)
        series["time"] = np.array(times, dtype=float) / NANOSECONDS
        series[s + ":steps"] = np.array(numbers)
    return series, execution
