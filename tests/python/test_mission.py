"""The default mission (target/fmu/TbccMission.ssp) run three ways: the main job's Rust master
(`cargo run -p fmu`, here as `fmu --mission-only --no-plots`), libcosim loading the .ssp file
itself, and a Python master loop on fmpy's FMU2Slave. All three couple the same binaries with
the same fixed-step Jacobi scheme and the same initialization passes (see mission.py), so
they must give the same numbers within round-off and the engine solver's tolerance:

* fmpy passes the same communication points and steps as the Rust master: 1e-9 relative
  (plus 1e-9 of each signal's largest magnitude), in practice the results are identical.
* libcosim passes t(k+1) - t(k) of its integer-nanosecond clock as the step, 0.01 s give or
  take 1e-17 s. The engine solves its flow balance by Newton iteration to a relative residual
  of 1e-8 (src/solver/newton.rs), so such perturbations move its converged outputs by up to
  about 1e-8, and through the thrust the trajectory: 1e-6 of each signal's largest
  magnitude, a hundred times that. A coupling that differed by one step or one
  initialization pass moves thrust and Mach number by 1e-3 and more.

Physics of the coupled run: fuel burned equals the integral of the engine fuel flow times the
engine count and the vehicle's mass loss; the mode transition starts near the engine's
transition.Mach; installed thrust stays within 10 % of its value at the transition start
through the transition; the vehicle reaches the target Mach number on the climb path.
"""

import numpy as np
import pytest

import mission
from conftest import fmu_directory

SAME_REL = 1e-9
LIBCOSIM_REL = 1e-6


@pytest.fixture(scope="module")
def ssp_path():
    directory, origin = fmu_directory()
    path = directory / "TbccMission.ssp"
    if not path.is_file():
        pytest.fail(f"{path} (from {origin}) is missing: run `cargo run --release -p fmu` "
                    f"(or scripts/test) first", pytrace=False)
    return path


@pytest.fixture(scope="module")
def system(ssp_path):
    return mission.read_system(ssp_path)


@pytest.fixture(scope="module")
def main_job():
    return mission.run_main_job(mission.target_dir())


@pytest.fixture(scope="module")
def steps(system, main_job):
    """The main job ends the mission at the vehicle's target Mach number: the other
    importers run as many steps."""
    _, summary, _ = main_job
    return round((summary["final_time"] - system.start_time) / system.step_size)


@pytest.fixture(scope="module")
def cosim(ssp_path, steps):
    series, _ = mission.run_libcosim(ssp_path, mission.COMPARED, steps)
    return series


@pytest.fixture(scope="module")
def fmpy_run(ssp_path, steps, tmp_path_factory):
    return mission.run_fmpy(ssp_path, tmp_path_factory.mktemp("mission"), mission.COMPARED,
                            steps)


def assert_same(name, ours, reference, where, rel):
    scale = np.max(np.abs(reference))
    bad = np.abs(ours - reference) > rel * (np.abs(reference) + scale)
    if bad.any():
        i = int(np.argmax(bad))
        raise AssertionError(
            f"{name} differs from the main job at {where[i]:.2f} s: {ours[i]!r} against "
            f"{reference[i]!r} ({bad.sum()} of {len(bad)} points)")


def at_csv_rows(system, columns, series, first_step):
    """The full-rate series at the main job's CSV rows; first_step is the step of the
    series' first sample."""
    steps = np.rint((columns["time"] - system.start_time) / system.step_size).astype(int)
    keep = steps >= first_step
    return keep, steps[keep] - first_step


# ---------------------------------------------------------------------------- the SSP

def test_the_ssd_is_valid_ssp_1_0_and_connects_vehicle_and_engine(ssp_path, system):
    from fmpy.ssp.ssd import read_ssd

    # fmpy validates SystemStructure.ssd against the SSP 1.0 XML schemas it ships.
    ssd = read_ssd(str(ssp_path), validate=True)
    assert ssd.version == "1.0"
    assert {c.name for c in ssd.system.elements} == {"HypersonicVehicle", "TbccEngine"}
    assert set(system.connections) == {
        (("HypersonicVehicle", "flight.Mach"), ("TbccEngine", "flight.Mach")),
        (("HypersonicVehicle", "flight.altitude"), ("TbccEngine", "flight.altitude")),
        (("HypersonicVehicle", "flight.deltaISA"), ("TbccEngine", "flight.deltaISA")),
        (("HypersonicVehicle", "control.throttle"), ("TbccEngine", "control.throttle")),
        (("TbccEngine", "thrust.installed"), ("HypersonicVehicle", "engine.thrust")),
        (("TbccEngine", "fuel.massFlow"), ("HypersonicVehicle", "engine.fuelFlow")),
    }
    assert system.step_size == 0.01
    assert system.parameter("TbccEngine", "engine.count") == 1
    assert system.parameter("TbccEngine", "control.mode") == 0


# ---------------------------------------------------------------------------- agreement

def test_libcosim_runs_the_ssp_file_like_the_main_job(system, main_job, cosim, steps):
    columns, _, _ = main_job
    assert len(cosim["time"]) == steps, "libcosim did not record every step"
    np.testing.assert_allclose(
        cosim["time"], system.start_time + system.step_size * np.arange(1, steps + 1),
        rtol=0, atol=1e-9)
    keep, index = at_csv_rows(system, columns, cosim, first_step=1)
    for name in mission.COMPARED:
        assert_same(f"libcosim {name}", cosim[name][index], columns[name][keep],
                    columns["time"][keep], LIBCOSIM_REL)


def test_fmpy_master_loop_matches_the_main_job(system, main_job, fmpy_run):
    columns, _, _ = main_job
    keep, index = at_csv_rows(system, columns, fmpy_run, first_step=0)
    assert keep.all()
    for name in mission.COMPARED:
        assert_same(f"fmpy {name}", fmpy_run[name][index], columns[name], columns["time"],
                    SAME_REL)


def test_summary_figures_are_those_of_the_main_job(main_job, cosim, fmpy_run):
    _, summary, stdout = main_job
    for label, series, rel in (("libcosim", cosim, LIBCOSIM_REL), ("fmpy", fmpy_run, SAME_REL)):
        ours = mission.summary_of(series)
        for key in ("time_to_mach4", "fuel_burned", "transition_start_mach",
                    "transition_end_mach", "thrust_deviation", "final_mach"):
            assert (ours[key] is None) == (summary[key] is None), (label, key)
            if ours[key] is not None:
                assert ours[key] == pytest.approx(summary[key], rel=rel, abs=1e-9), (
                    label, key, ours[key], summary[key])
    assert "time to Mach 4" in stdout and "wall time" in stdout


# ---------------------------------------------------------------------------- physics

def test_fuel_burned_is_the_integral_of_fuel_flow_and_the_mass_loss(system, fmpy_run,
                                                                   main_job):
    count = system.parameter("HypersonicVehicle", "engine.count")
    h = system.step_size
    burned = fmpy_run["HypersonicVehicle.vehicle.fuelBurned"]
    mass = fmpy_run["HypersonicVehicle.vehicle.mass"]
    flow = fmpy_run["TbccEngine.fuel.massFlow"]
    assert burned[-1] > 0
    # The vehicle holds each step's input over the step: the integral is exactly this sum.
    integral = np.cumsum(count * flow[:-1] * h)
    np.testing.assert_allclose(burned[1:], integral, rtol=1e-9, atol=1e-9 * burned[-1])
    np.testing.assert_allclose(mass[0] - mass, burned, rtol=0, atol=1e-9 * mass[0])
    # The same from the main job's CSV at 0.1 s, by the trapezoidal rule: the rows thin the
    # fuel flow tenfold, so a tolerance of 0.5 % of the fuel burned.
    columns, _, _ = main_job
    t = columns["time"]
    f = count * columns["TbccEngine.fuel.massFlow"]
    csv_integral = np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(t))
    assert csv_integral == pytest.approx(columns["HypersonicVehicle.vehicle.fuelBurned"][-1], rel=5e-3)
    assert columns["HypersonicVehicle.vehicle.mass"][0] - columns["HypersonicVehicle.vehicle.mass"][-1] == (
        pytest.approx(columns["HypersonicVehicle.vehicle.fuelBurned"][-1], rel=1e-12))


def test_mode_transition_starts_near_the_transition_mach(system, main_job):
    _, summary, _ = main_job
    transition_mach = system.parameter("TbccEngine", "transition.Mach")
    assert summary["transition_start_mach"] is not None, "no mode transition in the mission"
    assert abs(summary["transition_start_mach"] - transition_mach) <= 0.1, summary
    assert summary["transition_end_mach"] is not None, "the transition never ends"
    assert transition_mach < summary["transition_end_mach"] < summary["final_mach"], summary


def test_installed_thrust_stays_within_ten_percent_through_the_transition(main_job, cosim):
    _, summary, _ = main_job
    assert summary["thrust_deviation"] <= 0.10, summary
    assert mission.summary_of(cosim)["thrust_deviation"] <= 0.10


def test_the_vehicle_reaches_the_target_mach_number_on_the_climb_path(system, main_job):
    columns, summary, _ = main_job
    target = system.parameter("HypersonicVehicle", "guidance.targetMach")
    assert summary["time_to_mach4"] is not None
    assert summary["final_time"] < system.stop_time, "the target Mach number is not reached"
    assert target <= summary["final_mach"] < target + 0.01
    # On the constant-q path from Mach 1.5 on (below it the climb-out and the transonic
    # climb are still joining it): within 5 % of guidance.dynamicPressure.
    q = columns["HypersonicVehicle.flight.dynamicPressure"]
    on_path = columns["HypersonicVehicle.flight.Mach"] >= 1.5
    wanted = system.parameter("HypersonicVehicle", "guidance.dynamicPressure")
    assert np.all(np.abs(q[on_path] / wanted - 1.0) < 0.05), (q[on_path].min(),
                                                              q[on_path].max())
    assert columns["HypersonicVehicle.flight.Mach"][0] == pytest.approx(
        system.parameter("HypersonicVehicle", "initial.Mach"), abs=1e-6)
