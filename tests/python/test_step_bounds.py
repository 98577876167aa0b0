"""No call hangs, and inputs tolerate a solver's round-off, in both FMUs as an importer sees
them (fmpy):

* fmi2DoStep with a communication step from 1e4 s up to the largest double (1.8e308 s) returns within a second
  with fmi2Error, and the message names the largest step the model accepts (the number of
  sub-steps a step may hold, documented in solver.subStep / solver.maxStep, times the
  sub-step); the instance then steps on as if nothing had happened. The largest step itself
  is accepted.
* A Real input set within 1e-6 of its range's width beyond a bound (what KINSOL's
  perturbation or a single-precision master produces) is accepted and used as the bound,
  with a debug message naming the variable; a value clearly outside, NaN and infinity are
  refused with fmi2Error.
"""

import math
import re
import time

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

import interop

SUB_STEP = {"TbccEngine": "solver.subStep", "HypersonicVehicle": "solver.maxStep"}


@pytest.fixture(scope="module", params=interop.MODELS)
def packed(request, tmp_path_factory):
    return interop.Packed(request.param, tmp_path_factory.mktemp(request.param))


def largest_step(packed):
    """What the documentation promises: the sub-step times the most sub-steps a step holds."""
    sub_step = packed.variables[SUB_STEP[packed.model]]
    most = re.search(r"at most (\d+) of them", sub_step.description)
    assert most, f"{sub_step.name} does not document the largest step: {sub_step.description}"
    return int(most.group(1)) * float(sub_step.start)


def test_huge_steps_are_refused_quickly_and_the_instance_stays_usable(packed):
    largest = largest_step(packed)
    step = float(packed.description.defaultExperiment.stepSize)
    s = packed.instance()
    try:
        s.initialize()
        s.step(step)
        before = s.get(["flight.Mach", "flight.altitude"])
        worst = 0.0
        for huge in [1.0e4, 1.0e6, 1.0e100, 1.79e308, np.finfo(float).max]:
            started = time.perf_counter()
            with pytest.raises(FMICallException) as refused:
                s.slave.doStep(currentCommunicationPoint=s.time, communicationStepSize=huge)
            worst = max(worst, time.perf_counter() - started)
            assert refused.value.status == 3, f"step {huge}: status {refused.value.status}"
            message = s.last_error()
            named = re.search(r"the largest step .*?, ([0-9.e+-]+) s", message)
            assert named, message
            assert math.isclose(float(named.group(1)), largest, rel_tol=1e-12), message
            assert s.get(["flight.Mach", "flight.altitude"]) == before
        print(f"{packed.model}: largest step {largest} s; slowest refusal {worst * 1e3:.3f} ms")
        assert worst < 1.0
        s.step(step)
        s.slave.doStep(currentCommunicationPoint=s.time, communicationStepSize=largest)
    finally:
        s.free()


def test_round_off_beyond_a_bound_is_clamped_and_the_rest_refused(packed):
    s = packed.instance()
    try:
        s.initialize()
        s.slave.setDebugLogging(True, ["logAll"])
        checked = 0
        for v in packed.description.modelVariables:
            if v.causality != "input" or v.type != "Real" or v.min is None or v.max is None:
                continue
            lo, hi = float(v.min), float(v.max)
            width = hi - lo
            for bound, outward in ((hi, 1.0), (lo, -1.0)):
                for excess in (1e-9, 1e-7, 0.9e-6):
                    s.messages.clear()
                    s.set(v.name, bound + outward * excess * width)
                    assert s.get([v.name])[v.name] == bound, v.name
                    assert any(v.name in m and "round-off" in m for _, _, m in s.messages), \
                        s.messages
                    checked += 1
                for clearly in (2e-6 * width, 0.01 * width):
                    with pytest.raises(FMICallException):
                        s.set(v.name, bound + outward * clearly)
                    assert v.name in s.last_error() and "outside" in s.last_error()
            for bad in (math.nan, math.inf, -math.inf):
                with pytest.raises(FMICallException):
                    s.set(v.name, bad)
            s.set(v.name, float(v.start))
        print(f"{packed.model}: {checked} round-off values clamped")
        assert checked > 0
    finally:
        s.free()
