"""Initialization anywhere through the packed FMU (issue 14 item 1), driven by fmpy.

Started in cruise, the engine leaves Initialization Mode in the steady state of the mode the
logic selects there: the outputs read right after fmi2ExitInitializationMode equal those
after 20 s of constant inputs within 1 % (each against the larger of its settled value and
its scale: forces 1 kN, flows 0.1 kg/s, fuel 0.01 kg/s, spool speeds 100 % of design), with
the valve at its end, the inlet started in ramjet mode and the turbofan's spools stopped. A
forced mode that cannot run (ramjet only below ramjet.ignitionMach) refuses
fmi2ExitInitializationMode with a message naming control.mode and flight.Mach.

Engines: the FMU's default parameters (the high-Mach turbofan tbcc_turbofan.json, limits.Tt2Max
800 K) and pyCycle's mixed-flow turbofan pycycle_mixedflow.json with limits.Tt2Max 580 K.
"""

import pytest

from test_tbcc_physics import constant_q_altitude

DEFAULT = {}
MIXED_FLOW = {"engine.definition": "pycycle_mixedflow.json", "limits.Tt2Max": 580.0}
SETTLE_TIME = 20.0
STEP = 0.05
COMPARED = {
    "thrust.installed": 1e3, "thrust.net": 1e3, "thrust.gross": 1e3, "drag.total": 1e3,
    "airflow.captured": 0.1, "airflow.turbofan": 0.1, "airflow.ramjet": 0.1,
    "fuel.massFlow": 0.01, "fuel.ramjet": 0.01, "fuel.turbofan": 0.01,
    "inlet.recovery": 0.01, "turbofan.N1": 100.0, "turbofan.N2": 100.0,
    "ramjet.equivalenceRatio": 0.01, "transition.fraction": 0.01,
}

# (Mach, altitude m, control.mode, throttle, afterburner, mode.current expected).
STARTS = [
    (4.0, 21_400.0, 0, 1.0, 0.0, 2),
    (3.0, constant_q_altitude(3.0), 2, 1.0, 0.0, 2),
    (2.6, constant_q_altitude(2.6), 2, 0.7, 0.0, 2),
    (3.0, constant_q_altitude(3.0), 0, 1.0, 1.0, 2),
    (2.45, constant_q_altitude(2.45), 0, 1.0, 1.0, 0),
    (0.8, 0.0, 0, 0.8, 0.0, 0),
    (2.5, constant_q_altitude(2.5), 1, 1.0, 1.0, 0),
]


def start(make_slave, parameters, mach, altitude, mode, throttle, afterburner):
    slave = make_slave()
    slave.slave.setupExperiment(startTime=0.0)
    slave.slave.enterInitializationMode()
    for name, value in parameters.items():
        if isinstance(value, str):
            slave.slave.setString([slave.vr[name]], [value])
        else:
            slave.set({name: value})
    slave.set({
        "flight.Mach": mach, "flight.altitude": altitude,
        "control.throttle": throttle, "control.afterburner": afterburner,
    })
    slave.slave.setInteger([slave.vr["control.mode"]], [mode])
    return slave


@pytest.mark.parametrize("parameters", [DEFAULT, MIXED_FLOW], ids=["default", "mixed-flow"])
@pytest.mark.parametrize("mach, altitude, mode, throttle, afterburner, expected", STARTS)
def test_the_first_outputs_are_the_settled_ones(
    make_slave, parameters, mach, altitude, mode, throttle, afterburner, expected
):
    slave = start(make_slave, parameters, mach, altitude, mode, throttle, afterburner)
    slave.slave.exitInitializationMode()
    names = list(COMPARED)
    first = slave.get(names)
    current = slave.slave.getInteger([slave.vr["mode.current"]])[0]
    unstarted = slave.slave.getBoolean([slave.vr["inlet.unstarted"]])[0]
    assert current == expected
    assert not [m for _, _, m in slave.messages if "cannot run" in m], slave.messages
    if expected == 2:
        assert not unstarted
        assert first["turbofan.N1"] == 0.0 and first["turbofan.N2"] == 0.0
        assert first["transition.fraction"] == 1.0
    else:
        assert first["transition.fraction"] == 0.0
    for _ in range(round(SETTLE_TIME / STEP)):
        slave.step(STEP)
    settled = slave.get(names)
    assert slave.slave.getInteger([slave.vr["mode.current"]])[0] == expected
    deviations = {
        n: abs(first[n] - settled[n]) / max(abs(settled[n]), COMPARED[n]) for n in names
    }
    worst = max(deviations, key=deviations.get)
    print(f"\n{mach} {altitude:.0f} m mode {mode}: thrust.installed {first['thrust.installed']:.6g} -> "
          f"{settled['thrust.installed']:.6g}; worst {worst}: {100 * deviations[worst]:.4f} % "
          f"(first {first[worst]:.6g}, settled {settled[worst]:.6g})")
    assert deviations[worst] <= 0.01, (worst, first[worst], settled[worst])


@pytest.mark.parametrize("parameters", [DEFAULT, MIXED_FLOW], ids=["default", "mixed-flow"])
def test_ramjet_only_below_its_ignition_mach_refuses_initialization(make_slave, parameters):
    slave = start(make_slave, parameters, 1.0, 5_000.0, 2, 1.0, 0.0)
    with pytest.raises(Exception):
        slave.slave.exitInitializationMode()
    errors = " ".join(slave.errors())
    assert "control.mode = 2" in errors and "flight.Mach = 1" in errors, errors
    assert "ramjet.ignitionMach" in errors, errors


def test_parameters_set_in_initialization_mode_take_effect(make_slave):
    """engine.definition and limits.Tt2Max set in Initialization Mode give the engine they
    give when set before it (and not the default engine)."""
    def first_thrust(before, during):
        slave = make_slave()
        for name, value in before.items():
            slave.slave.setString([slave.vr[name]], [value])
        slave.slave.setupExperiment(startTime=0.0)
        slave.slave.enterInitializationMode()
        for name, value in during.items():
            slave.slave.setString([slave.vr[name]], [value])
        slave.set({"flight.Mach": 2.0, "flight.altitude": constant_q_altitude(2.0)})
        slave.slave.exitInitializationMode()
        return slave.get(["thrust.installed"])["thrust.installed"]

    mixed_flow = {"engine.definition": "pycycle_mixedflow.json"}
    assert first_thrust({}, mixed_flow) == first_thrust(mixed_flow, {})
    assert first_thrust({}, mixed_flow) != first_thrust({}, {})
