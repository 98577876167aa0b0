"""Runs one SSP in OMSimulator 3 (its Python package, ../shared/tools/checkers/omsimulator)
and writes the result file; test_omsimulator.py starts it in a process of its own, because
OMSimulator ends the process (exit, or a crash) on some failures of an FMU.

    python oms_run.py SSP STOP_TIME STEP RESULT_CSV LOG_FILE

The whole SSP is taken as it is: components, connections, parameter bindings. Only the stop
time and the fixed communication step are set here; the result file holds every output.
"""

import sys

from OMSimulator import SSP
from OMSimulator.capi import Capi


def main():
    ssp, stop, step, result, log = sys.argv[1:6]
    Capi.setLogFile(log)
    model = SSP(ssp)
    instance = model.instantiate()
    instance.setResultFile(result)
    instance.setStopTime(float(stop))
    instance.setFixedStepSize(float(step))
    instance.initialize()
    instance.simulate()
    instance.terminate()
    instance.delete()


if __name__ == "__main__":
    main()
