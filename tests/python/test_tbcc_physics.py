"""Physics of the combined engine through the packed FMU, driven by fmpy with input signals.

An acceleration from Mach 0.3 at sea level to Mach 4.5 at the constant dynamic pressure
of 50 kPa (altitude from the reference atmosphere beside these tests), full throttle and
full reheat, at 0.05 Mach per second, for transition.Mach 2.0, 2.5 and 3.5 (and 3.5 with limits.Tt2Max 580 K); and a throttle
step at Mach 0.8. The thrust-continuity criterion is Wang et al. 2011's: installed thrust
within 10 % of its value when the transition starts.
"""

import numpy as np
import pytest
from fmpy import simulate_fmu

from standard_atmosphere import atmosphere

CLIMB_DYNAMIC_PRESSURE = 50e3
CLIMB_RATE = 0.05  # Mach per second
OUTPUTS = [
    "flight.Mach", "thrust.installed", "mode.current", "transition.fraction",
    "performance.ispInstalled", "performance.sfcInstalled", "fuel.massFlow", "fuel.turbofan",
    "fuel.ramjet", "airflow.turbofan", "airflow.ramjet", "turbofan.N1", "inlet.Tt2",
]


def constant_q_altitude(mach, q=CLIMB_DYNAMIC_PRESSURE):
    pressure = 2.0 * q / (1.4 * mach * mach)
    if pressure >= atmosphere(0.0)[1]:
        return 0.0
    low, high = 0.0, 30_000.0
    for _ in range(60):
        middle = 0.5 * (low + high)
        if atmosphere(middle)[1] > pressure:
            low = middle
        else:
            high = middle
    return 0.5 * (low + high)


def climb(fmu_path, start_values):
    stop = (4.5 - 0.3) / CLIMB_RATE
    times = np.arange(0.0, stop + 1e-9, 0.25)
    machs = 0.3 + CLIMB_RATE * times
    signals = np.array(
        [(t, m, constant_q_altitude(m)) for t, m in zip(times, machs)],
        dtype=[("time", float), ("flight.Mach", float), ("flight.altitude", float)],
    )
    start = {"control.throttle": 1.0, "control.afterburner": 1.0}
    start.update(start_values)
    return simulate_fmu(
        str(fmu_path), start_time=0.0, stop_time=stop, step_size=0.01, output_interval=0.01,
        input=signals, start_values=start, output=OUTPUTS,
    )


def transition(result):
    """Indices of the transition and the thrust when it started."""
    during = np.where(result["mode.current"] == 1)[0]
    assert during.size > 0, "no transition in the climb"
    reference = result["thrust.installed"][during[0] - 1]
    return during, reference


@pytest.fixture(scope="module")
def climbs(fmu_path):
    runs = {m: climb(fmu_path, {"transition.Mach": m}) for m in (2.0, 2.5, 3.5)}
    # The fan-face limit set below the path's Mach 3.5 fan face (about 747 K; the default,
    # tbcc_turbofan.json's 800 K, is above it).
    runs["Tt2-limited"] = climb(fmu_path, {"transition.Mach": 3.5, "limits.Tt2Max": 580.0})
    return runs


@pytest.mark.parametrize("transition_mach", [2.0, 2.5])
def test_transition_starts_at_the_transition_mach_and_holds_thrust_within_10_percent(
    climbs, transition_mach
):
    r = climbs[transition_mach]
    during, reference = transition(r)
    start_mach = r["flight.Mach"][during[0]]
    assert transition_mach <= start_mach <= transition_mach + 0.05, start_mach
    deviation = np.abs(r["thrust.installed"][during] / reference - 1.0).max()
    print(f"transition.Mach {transition_mach}: starts at Mach {start_mach:.3f}, "
          f"F_ref {reference:.0f} N, largest deviation {100 * deviation:.1f} %")
    assert deviation < 0.10


@pytest.mark.parametrize("transition_mach", [2.0, 2.5, 3.5])
def test_turbofan_runs_down_and_the_ramjet_takes_over(climbs, transition_mach):
    r = climbs[transition_mach]
    during, _ = transition(r)
    after = np.arange(during[-1] + 1, len(r))
    assert np.all(r["mode.current"][after] == 2)
    assert np.all(r["airflow.turbofan"][after] == 0.0)
    assert np.all(r["fuel.turbofan"][after] == 0.0)
    assert np.all(r["fuel.ramjet"][after] > 0.0)
    assert np.all(r["airflow.ramjet"][after] > 0.0)
    # Spools run down after the shutdown, from running speed to below 5 %.
    n1 = r["turbofan.N1"][after]
    assert n1[0] > 50.0 and n1[-1] < 5.0 and np.all(np.diff(n1) <= 0.0)
    # The turbofan's fuel was cut through the transition as the valve closed its duct.
    assert r["fuel.turbofan"][during[-1]] < 0.5 * r["fuel.turbofan"][during[0]]


def test_late_transition_starts_early_at_the_fan_face_temperature_limit(climbs):
    r = climbs["Tt2-limited"]
    during, _ = transition(r)
    start = during[0]
    assert r["flight.Mach"][start] < 3.5
    # limits.Tt2Max 580 K: the sequence starts when the fan face reaches it, and
    # the ramjet lights (mode 1) one ramjet.ignitionDelay (0.5 s, 50 outputs) later.
    reached = np.argmax(r["inlet.Tt2"] >= 580.0)
    assert 49 <= start - reached <= 51, (reached, start)


def test_late_transition_holds_thrust_within_10_percent(climbs):
    r = climbs[3.5]
    during, reference = transition(r)
    deviation = np.abs(r["thrust.installed"][during] / reference - 1.0).max()
    start_mach = r["flight.Mach"][during[0]]
    print(f"transition.Mach 3.5 (starts at Mach {start_mach:.3f}): "
          f"largest deviation {100 * deviation:.1f} %")
    # With the default fan-face limit the transition starts where it was asked to (issue 12).
    assert 3.5 <= start_mach <= 3.55, start_mach
    assert deviation < 0.10


def test_installed_performance_trends_along_the_climb(climbs):
    r = climbs[2.5]
    mach = r["flight.Mach"]
    ramjet = r["mode.current"] == 2
    # Ramjet mode at constant q: installed thrust falls from Mach 3 to 4.5 (less air is
    # captured per unit dynamic pressure and the inlet recovery falls).
    thrust = r["thrust.installed"]
    at = lambda m: np.argmin(np.abs(mach - m))  # noqa: E731
    assert thrust[at(3.0)] > thrust[at(3.75)] > thrust[at(4.5)]
    # The installed Isp of the ramjet peaks between Mach 3 and 4 and is lower at 4.5.
    # The transition ends at Mach 2.85 (the valve waits while the thrust is short) and the
    # fuel leaves the thrust hold for its schedule at 0.1 per second: caught up by Mach 3.0.
    settled = ramjet & (mach >= 3.0)
    isp = np.where(settled, r["performance.ispInstalled"], 0.0)
    peak = mach[np.argmax(isp)]
    assert 3.0 <= peak <= 4.0, peak
    assert isp[at(4.5)] < isp.max()
    # Installed SFC and Isp are consistent: SFC = 3600 / (g0 Isp) where both are given.
    both = (r["performance.sfcInstalled"] > 0) & (r["performance.ispInstalled"] > 0)
    np.testing.assert_allclose(
        r["performance.sfcInstalled"][both] * r["performance.ispInstalled"][both] * 9.80665,
        3600.0, rtol=1e-9)


def test_throttle_step_spools_up_with_a_physical_time_constant(fmu_path):
    # Idle to maximum dry: below its theta break (420 K) the default engine's dry throttle
    # range is narrow at a cold fan face (Tt4 1200 to 1299 K here).
    signals = np.array([(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (10.0, 1.0)],
                       dtype=[("time", float), ("control.throttle", float)])
    r = simulate_fmu(
        str(fmu_path), start_time=0.0, stop_time=10.0, step_size=0.01, output_interval=0.01,
        input=signals, start_values={"flight.Mach": 0.8, "flight.altitude": 3000.0},
        output=["turbofan.N1", "turbofan.N2", "thrust.installed"],
    )
    t = r["time"]
    for spool in ("turbofan.N1", "turbofan.N2"):
        n = r[spool]
        before, final = n[t < 1.0][-1], n[-1]
        assert final > before + 2.0, (spool, before, final)
        rise = (n - before) / (final - before)
        t63 = t[np.argmax((t >= 1.0) & (rise >= 0.632))] - 1.0
        print(f"{spool}: {before:.1f} % -> {final:.1f} %, 63 % after {t63:.2f} s")
        assert 0.1 <= t63 <= 5.0, t63
        assert rise.max() < 1.05  # no overshoot of consequence
