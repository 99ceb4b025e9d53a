"""sailforce.run against `sailprop run`: the same numbers to the last printed digit."""

import csv
import json
import os
import signal
import threading
import time

import numpy as np
import pytest

import sailforce
from conftest import sailprop, short_scenario

# trajectory.csv's columns and the format run.cpp prints each with (fmt and Python's format()
# both round correctly, so the same double gives the same text).
CSV_FORMATS = {
    "t_s": ".3f", "x_km": ".9f", "y_km": ".9f", "z_km": ".9f",
    "vx_km_s": ".12f", "vy_km_s": ".12f", "vz_km_s": ".12f",
    "a_km": ".9f", "e": ".10e", "i_deg": ".9f", "raan_deg": ".9f", "argp_deg": ".9f",
    "ta_deg": ".9f", "radial_altitude_km": ".9f",
}
# Fields of summary.json that differ between any two runs.
VOLATILE = {"created_utc", "run_time_s"}


def unsigned_zero(text):
    """trajectory.csv prints a number that rounds to zero without a sign (no "-0.000")."""
    mantissa = text[1:].split("e")[0]
    return text[1:] if text.startswith("-") and set(mantissa) <= {"0", "."} else text


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def cli_run(scenario, out):
    sailprop("run", scenario, "-o", out)
    summary = json.loads((out / "summary.json").read_text())
    return summary, read_csv(out / "trajectory.csv")


def strip(summary):
    return {k: v for k, v in summary.items() if k not in VOLATILE}


def test_run_equals_cli_to_the_last_digit(scenario_file, tmp_path):
    cli_summary, rows = cli_run(scenario_file, tmp_path / "cli")
    res = sailforce.run(scenario_file)
    assert res.status == "completed" and res.message == ""
    assert strip(res.summary) == strip(cli_summary)  # every value, floats compared exactly
    traj = res.trajectory
    assert len(rows) == len(traj["t_s"]) > 10
    assert list(rows[0].keys()) == ["epoch_utc", *CSV_FORMATS]
    assert set(traj) == set(rows[0].keys())
    for i, row in enumerate(rows):
        assert traj["epoch_utc"][i] == row["epoch_utc"]
        for col, spec in CSV_FORMATS.items():
            assert unsigned_zero(format(traj[col][i], spec)) == row[col], (i, col)
    assert res.dependent == {}  # not asked for
    assert list(res.events) == ["epoch_utc", "t_s", "event"]


def test_run_with_output_dir_writes_the_cli_files(scenario_file, tmp_path):
    cli_summary, _ = cli_run(scenario_file, tmp_path / "cli")
    out = tmp_path / "py"
    res = sailforce.run(str(scenario_file), output_dir=out)
    assert res.output_dir == str(out)
    assert (out / "trajectory.csv").read_bytes() == (tmp_path / "cli" / "trajectory.csv").read_bytes()

    def oem(path):  # all but the creation time
        return [l for l in path.read_text().splitlines() if not l.startswith("CREATION_DATE")]

    assert oem(out / "trajectory.oem") == oem(tmp_path / "cli" / "trajectory.oem")
    assert strip(json.loads((out / "summary.json").read_text())) == strip(cli_summary)


def test_run_without_output_dir_writes_nothing(scenario_file, tmp_path, monkeypatch):
    work = tmp_path / "cwd"
    work.mkdir()
    monkeypatch.chdir(work)
    sailforce.run(scenario_file)
    assert list(work.iterdir()) == []


def test_run_accepts_a_dict_and_ends_early_without_raising(tmp_path):
    # An orbit decaying through min_altitude_km is a result with its status, not an exception.
    sc = sailforce.Scenario.load(short_scenario(tmp_path, duration_days=0.05))
    d = sc.to_dict()
    d["propagation"]["min_altitude_km"] = 800.0  # above the 715 km start
    res = sailforce.run(d)
    assert res.status == "impact", res.status
    assert res.summary["status"] == "impact"


class _Stop(Exception):
    pass


def test_run_is_interruptible_and_releases_the_gil(tmp_path):
    long_run = short_scenario(tmp_path, duration_days=365.0)
    ticks = []
    running = threading.Event()

    def count():  # runs only if run() released the GIL
        while not running.is_set():
            ticks.append(1)
            time.sleep(0.001)

    def on_sigint(signum, frame):
        raise _Stop

    previous = signal.signal(signal.SIGINT, on_sigint)
    counter = threading.Thread(target=count)
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    try:
        counter.start()
        timer.start()
        t0 = time.monotonic()
        with pytest.raises(_Stop):
            sailforce.run(long_run, output_dir=tmp_path / "out")
        elapsed = time.monotonic() - t0
    finally:
        timer.join()
        running.set()
        counter.join()
        signal.signal(signal.SIGINT, previous)
    assert elapsed < 20, elapsed  # a year at 1e-12 would take minutes
    assert len(ticks) > 20, len(ticks)
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["status"] == "interrupted"
