"""Helpers of the interoperability tests (test_dependencies.py, test_step_bounds.py,
test_omsimulator.py, test_windows.py): the packed FMUs by model name, an fmpy instance with a
message log, and what the modelDescription.xml declares of each variable's range and
dependencies.
"""

from ctypes import byref

import pytest
from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy

from conftest import fmu_directory

MODELS = ["TbccEngine", "HypersonicVehicle"]


def fmu_file(model):
    directory, origin = fmu_directory()
    path = directory / f"{model}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} (from {origin}) is missing: run `cargo run --release -p fmu -- "
                    f"--no-run` (or scripts/test) first", pytrace=False)
    return path


class Packed:
    """One packed FMU: its path, parsed description and unzipped folder."""

    def __init__(self, model, workdir):
        self.model = model
        self.path = fmu_file(model)
        self.description = read_model_description(str(self.path))
        self.unzipped = extract(str(self.path), str(workdir))
        self.variables = {v.name: v for v in self.description.modelVariables}

    def instance(self, name="dut"):
        return Slave(self, name)


class Slave:
    """fmpy's FMU2Slave with every logged message kept as (status, category, message),
    variables addressed by name whatever their type."""

    def __init__(self, packed, name):
        self.packed = packed
        self.messages = []
        self.time = 0.0
        d = packed.description
        self.slave = FMU2Slave(guid=d.guid, unzipDirectory=packed.unzipped,
                               modelIdentifier=d.coSimulation.modelIdentifier,
                               instanceName=name)
        self._callbacks = fmi2CallbackFunctions()
        self._callbacks.logger = fmi2CallbackLoggerTYPE(self._log)
        self._callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self._callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(self._callbacks))
        self.slave.instantiate(callbacks=self._callbacks, loggingOn=True)

    def _log(self, environment, instance_name, status, category, message):
        self.messages.append((status, (category or b"").decode(errors="replace"),
                              (message or b"").decode(errors="replace")))

    def set(self, name, value):
        v = self.packed.variables[name]
        setter = {"Real": self.slave.setReal, "Integer": self.slave.setInteger,
                  "Boolean": self.slave.setBoolean}[v.type]
        setter([v.valueReference], [value])

    def get(self, names):
        out = {}
        for name in names:
            v = self.packed.variables[name]
            getter = {"Real": self.slave.getReal, "Integer": self.slave.getInteger,
                      "Boolean": self.slave.getBoolean}[v.type]
            out[name] = getter([v.valueReference])[0]
        return out

    def initialize(self, knowns=None, stop_time=None):
        self.slave.setupExperiment(startTime=0.0, stopTime=stop_time)
        for name, value in (knowns or {}).items():
            self.set(name, value)
        self.slave.enterInitializationMode()
        self.slave.exitInitializationMode()

    def step(self, size, count=1):
        for _ in range(count):
            self.slave.doStep(currentCommunicationPoint=self.time, communicationStepSize=size)
            self.time += size

    def last_error(self):
        errors = [m for s, _, m in self.messages if s >= 3]
        return errors[-1] if errors else ""

    def free(self):
        try:
            self.slave.terminate()
        except Exception:
            pass  # refused after a failed initialization; freeing is what matters
        self.slave.freeInstance()


def start_value(v):
    """The numeric start value fmpy read for a variable."""
    if v.type == "Real":
        return float(v.start)
    if v.type == "Integer":
        return int(v.start)
    return v.start in (True, "true", "1")


def other_values(v, current):
    """Values of variable v inside its declared range that differ from `current`: a tenth of
    the way to the upper bound (or up by 10 %), then a tenth of the way to the lower one (or
    down by 10 %); one or two of them."""
    if v.type == "Boolean":
        return [not current]
    lo = None if v.min is None else float(v.min)
    hi = None if v.max is None else float(v.max)
    if v.type == "Integer":
        steps = [current + 1, current - 1]
        return [x for x in steps if (hi is None or x <= hi) and (lo is None or x >= lo)]
    up = current + 0.1 * (hi - current) if hi is not None else current + 0.1 * max(abs(current), 1.0)
    down = current - 0.1 * (current - lo) if lo is not None else current - 0.1 * max(abs(current), 1.0)
    return [x for x in (up, down) if x != current]


def other_value(v, current):
    """The first of [`other_values`]."""
    return other_values(v, current)[0]
