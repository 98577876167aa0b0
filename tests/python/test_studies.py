"""The study runner (studies/, `python -m studies`): parameter overrides reach the mission,
a failed run is recorded with its message and does not stop the study, a rerun skips what
is done; installed deck points equal the FMU's steady states at the same inputs; and a
study runs through a real multi-process Dask cluster (`dask scheduler` and two `dask
worker` processes on 127.0.0.1), which is always stopped.

Needs the packed FMUs and the release binaries (`cargo run --release -p fmu -- --no-run`,
which scripts/test runs, builds target/release/fmu and tbcc-turbofan).
"""

import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

REPO_ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO_ROOT))

from studies import paths, tasks  # noqa: E402


def study(args, timeout=240, **kwargs):
    """`python -m studies ARGS` from the repository root; the finished process."""
    done = subprocess.run([sys.executable, "-m", "studies", *args, "--no-progress"],
                          cwd=REPO_ROOT, capture_output=True, text=True, timeout=timeout,
                          **kwargs)
    assert done.returncode == 0, done.stdout + done.stderr
    return done


def read_table(path):
    with open(path, newline="") as f:
        return {row["key"]: row for row in csv.DictReader(f)}


@pytest.fixture(scope="module")
def binaries():
    try:
        return paths.binary("fmu"), paths.binary("tbcc-turbofan")
    except FileNotFoundError as e:
        pytest.fail(str(e), pytrace=False)


def test_overrides_failures_and_rerun(tmp_path, binaries):
    # Short missions: the climb ends at Mach 1.0 or 1.2 (guidance.targetMach), before any
    # transition. transition.Mach 9 is outside the FMU's [2, 3.5]: those runs fail.
    out = tmp_path / "missions.csv"
    args = ["missions", "--set", "HypersonicVehicle.guidance.targetMach=1.0,1.2",
            "--set", "TbccEngine.transition.Mach=2.5,9", "--workers", "2", "--out", str(out)]
    study(args)
    rows = read_table(out)
    assert len(rows) == 4
    for target in ("1.0", "1.2"):
        ok = rows[f"HypersonicVehicle.guidance.targetMach={target};TbccEngine.transition.Mach=2.5"]
        assert ok["status"] == "ok", ok["message"]
        final = float(ok["final_mach"])
        assert float(target) <= final < float(target) + 0.01
        assert ok["transition_start_mach"] == ""  # never reached
        assert float(ok["tt2_max_before_transition"]) > 288.0
        assert 0.0 < float(ok["surge_margin_min"]) < 100.0  # percent, as pyCycle's SMN
        bad = rows[f"HypersonicVehicle.guidance.targetMach={target};TbccEngine.transition.Mach=9"]
        assert bad["status"] == "failed"
        assert "transition.Mach" in bad["message"] and "3.5" in bad["message"], bad["message"]
    assert (float(rows["HypersonicVehicle.guidance.targetMach=1.2;TbccEngine.transition.Mach=2.5"]
                  ["final_time"])
            > float(rows["HypersonicVehicle.guidance.targetMach=1.0;TbccEngine.transition.Mach=2.5"]
                    ["final_time"]))
    # The rerun runs nothing and leaves the table as it was.
    before = out.read_text()
    again = study(args)
    assert "4 of 4 runs are in" in again.stderr
    assert "0 runs (0 failed), 4 skipped" in again.stdout
    assert out.read_text() == before
    # A misspelled component is refused naming it.
    wrong = subprocess.run(
        [str(binaries[0]), "--mission-only", "--no-plots", "--out", str(tmp_path / "x"),
         "--set", "vehicel.aero.dragFactor=1.1"], capture_output=True, text=True, timeout=60)
    assert wrong.returncode != 0 and "vehicel" in wrong.stderr, wrong.stderr


def fmu_steady_state(fmu_path, unzipped, inputs, seconds, step=0.01):
    """The TbccEngine FMU held at `inputs` for `seconds` from initialization, its outputs
    read at the end (name -> value)."""
    md = read_model_description(str(fmu_path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="deck")
    slave.instantiate()
    try:
        slave.setInteger([vr["control.mode"]], [inputs.pop("control.mode")])
        slave.setReal([vr[n] for n in inputs], list(inputs.values()))
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        for k in range(round(seconds / step)):
            slave.doStep(k * step, step)
        names = [name for name, _, _ in tasks.DECK_OUTPUTS if name != "mode.current"]
        values = dict(zip(names, slave.getReal([vr[n] for n in names])))
        values["mode.current"] = slave.getInteger([vr["mode.current"]])[0]
        slave.terminate()
        return values
    finally:
        slave.freeInstance()


def test_deck_points_are_fmu_steady_states(tmp_path, binaries):
    fmu_path = paths.target_dir() / "fmu" / "TbccEngine.fmu"
    unzipped = extract(str(fmu_path), str(tmp_path / "fmu"))
    out = tmp_path / "deck.csv"
    seconds = 5.0
    # A ramjet cruise point and a subsonic turbofan point.
    study(["deck", "--mode", "2", "--mach", "3.5", "--altitude", "20000", "--throttle", "0.8",
           "--seconds", str(seconds), "--workers", "1", "--out", str(out)])
    study(["deck", "--mode", "1", "--mach", "0.8", "--altitude", "9000", "--throttle", "0.9",
           "--afterburner", "0", "--seconds", str(seconds), "--workers", "1",
           "--out", str(tmp_path / "deck_turbofan.csv")])
    rows = list(read_table(out).values()) + list(
        read_table(tmp_path / "deck_turbofan.csv").values())
    with open(out) as f:
        header = f.readline().strip().split(",")
    assert "thrust.installed [N]" in header and "performance.sfcInstalled [kg/(N.h)]" in header
    worst = 0.0
    for row in rows:
        assert row["status"] == "ok", row["message"]
        inputs = {
            "control.mode": int(row["control.mode []"]),
            "flight.Mach": float(row["flight.Mach [1]"]),
            "flight.altitude": float(row["flight.altitude [m]"]),
            "control.throttle": float(row["control.throttle [1]"]),
            "control.afterburner": float(row["control.afterburner [1]"]),
        }
        fmu = fmu_steady_state(fmu_path, unzipped, dict(inputs), seconds)
        assert fmu["mode.current"] == int(row["mode.current []"])
        for name, unit, _ in tasks.DECK_OUTPUTS:
            deck_value = float(row[f"{name} [{unit}]"])
            scale = max(abs(fmu["thrust.net"]), 1.0) if unit == "N" else max(abs(fmu[name]),
                                                                               1e-9)
            error = abs(deck_value - fmu[name]) / scale
            worst = max(worst, error)
            assert error < 1e-6, f"{inputs}: {name} deck {deck_value} FMU {fmu[name]}"
    print(f"largest deck-to-FMU difference {worst:.2e} (relative)")


def _stop(process):
    """Ends a process this test started, and its children (its own process group)."""
    if process.poll() is None:
        os.killpg(process.pid, signal.SIGTERM)
        try:
            process.wait(timeout=15)
        except subprocess.TimeoutExpired:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait(timeout=15)


def test_study_on_a_scheduler_and_two_worker_processes(tmp_path, binaries):
    from dask.distributed import Client

    dask = Path(sys.executable).parent / "dask"
    scheduler_file = tmp_path / "scheduler.json"
    logs = []
    started = []

    def start(*args):
        log = open(tmp_path / f"dask-{len(started)}.log", "w")
        logs.append(log)
        # As on a cluster: elsewhere, with the checkout on the PYTHONPATH.
        env = {**os.environ, "PYTHONPATH": str(REPO_ROOT)}
        started.append(subprocess.Popen([str(dask), *args], cwd=tmp_path, env=env, stdout=log,
                                        stderr=subprocess.STDOUT, start_new_session=True))

    try:
        start("scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
              "--scheduler-file", str(scheduler_file))
        deadline = time.monotonic() + 60
        while not scheduler_file.exists() and time.monotonic() < deadline:
            assert started[0].poll() is None, "dask scheduler exited"
            time.sleep(0.2)
        address = json.loads(scheduler_file.read_text())["address"]
        assert address.startswith("tcp://127.0.0.1:")
        for _ in range(2):
            start("worker", address, "--host", "127.0.0.1", "--nthreads", "1",
                  "--nworkers", "1", "--no-dashboard", "--death-timeout", "60")
        with Client(address, timeout="30s") as client:
            client.wait_for_workers(2, timeout=90)
            assert len(client.scheduler_info()["workers"]) == 2
        out = tmp_path / "deck.csv"
        study(["deck", "--scheduler", address, "--mode", "1,2", "--mach", "2.0",
               "--altitude", "15000,18000", "--throttle", "1", "--seconds", "2",
               "--out", str(out)], timeout=180)
        rows = read_table(out)
        assert len(rows) == 4
        assert all(r["status"] == "ok" for r in rows.values()), rows
        assert all(float(r["thrust.installed [N]"]) != 0.0 for r in rows.values())
    finally:
        for process in reversed(started):
            _stop(process)
        for log in logs:
            log.close()
    assert all(p.poll() is not None for p in started)


def test_the_paper_study_assessment_applies_both_constraints():
    from studies import missions

    row = {missions.DYNAMIC_PRESSURE: "50000", "status": "ok", "message": "",
           "time_to_mach4": "250", "fuel_to_mach4": "20000", "over_temperature": "false",
           "fuel_burned": "21000", "final_time": "270"}
    rows = [
        {**row, missions.TRANSITION: "2.5", "transition_start_mach": "2.51",
         "thrust_deviation": "0.05", "tt2_max_before_transition": "560"},
        {**row, missions.TRANSITION: "2.0", "transition_start_mach": "2.001",
         "thrust_deviation": "0.12", "tt2_max_before_transition": "500"},
        {**row, missions.TRANSITION: "3.2", "transition_start_mach": "2.9",
         "thrust_deviation": "0.03", "tt2_max_before_transition": "580"},
        {**row, missions.TRANSITION: "2.6", "status": "failed", "message": "boom",
         "transition_start_mach": "", "thrust_deviation": "", "time_to_mach4": "",
         "tt2_max_before_transition": ""},
    ]
    assessed = {a["mach"]: a for a in missions.assess(rows, 580.0)}
    assert assessed[2.5]["allowed"]
    assert not assessed[2.0]["allowed"] and not assessed[2.0]["thrust_ok"]
    assert assessed[3.2]["early"] and not assessed[3.2]["allowed"]
    assert not assessed[2.6]["allowed"]
    text = missions.summary_markdown(list(assessed.values()), 580.0)
    assert ("| 50 kPa | 2.5 | Mach 2.5: 20000 kg | Mach 2.5: 250.0 s | 2.0 | 3.2 | none | none |"
            in text)
    assert "boom" in text
