"""Installed engine decks of the combined engine: per mode (1 turbofan only, 2 ramjet only),
installed thrust, fuel flow, SFC, Isp, airflows and the installation drags over a Mach x
altitude x throttle grid, one settled `tbcc-turbofan combined` point per task (the code
path of the FMU: the same plant, trim and engine dynamics, flown at fixed inputs until
settled). The CSV names each column as the FMU's variable with its unit, `name [unit]`.
"""

import itertools

from . import paths, tasks
from .runner import Run, key_of

MODES = {1: "turbofan", 2: "ramjet"}

# The grid's columns, `name [unit]` as the FMU's inputs and parameters.
PARAMETER_COLUMNS = [
    "control.mode []", "flight.Mach [1]", "flight.altitude [m]", "control.throttle [1]",
    "control.afterburner [1]", "engine.scale [1]",
]


def deck_runs(modes, machs, altitudes, throttles, afterburners, scale, seconds, target=None):
    binary = str(paths.binary("tbcc-turbofan", target))
    runs = []
    for mode, mach, altitude, throttle, afterburner in itertools.product(
            modes, machs, altitudes, throttles, afterburners):
        parameters = dict(zip(PARAMETER_COLUMNS,
                              [mode, mach, altitude, throttle, afterburner, scale]))
        point = {"mode": mode, "Mach": mach, "altitude": altitude, "throttle": throttle,
                 "afterburner": afterburner, "scale": scale}
        runs.append(Run(key_of(parameters), parameters, tasks.run_deck_point,
                        (point, binary, seconds)))
    return runs
