"""sailforce.run's .dependent and .events (from the engine's typed result) against the
dependent.csv and events.csv that `sailprop run` writes for the same scenario."""

import csv

import numpy as np

import sailforce
from conftest import sailprop, short_scenario


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


def with_output(tmp_path, output, duration_days=0.1):
    path = short_scenario(tmp_path, duration_days=duration_days)
    path.write_text(path.read_text() + "\n[output]\n" + output)
    return path


def test_dependent_equals_the_cli_file_to_the_printed_digit(tmp_path):
    scenario = with_output(tmp_path, "dependent = true\ndependent_step_s = 120\n")
    sailprop("run", scenario, "-o", tmp_path / "cli")
    rows = read_rows(tmp_path / "cli" / "dependent.csv")
    header, body = rows[0], rows[1:]
    res = sailforce.run(scenario)  # no output_dir: nothing written, the variables all the same
    dep = res.dependent
    assert list(dep) == header
    assert len(body) == len(dep["t_s"]) > 10
    for i, row in enumerate(body):
        assert dep["epoch_utc"][i] == row[0]
        assert format(dep["t_s"][i], ".3f") == row[1]
        for col, text in zip(header[2:], row[2:]):
            assert format(dep[col][i], ".12e") == text, (i, col)
    assert all(isinstance(v, np.ndarray) for v in dep.values())


def test_events_equal_the_cli_file(tmp_path):
    scenario = with_output(tmp_path, "", duration_days=0.3)
    sailprop("run", scenario, "-o", tmp_path / "cli")
    rows = read_rows(tmp_path / "cli" / "events.csv")
    assert rows[0] == ["epoch_utc", "t_s", "event"]
    res = sailforce.run(scenario)
    ev = res.events
    assert len(ev["t_s"]) == len(rows) - 1 > 0
    assert set(ev["event"]) <= {"penumbra_entry", "umbra_entry", "umbra_exit", "penumbra_exit"}
    for i, row in enumerate(rows[1:]):
        assert [ev["epoch_utc"][i], format(ev["t_s"][i], ".3f"), ev["event"][i]] == row
    summary = res.summary["eclipses"]
    assert summary["penumbra_entries"] == int(np.sum(ev["event"] == "penumbra_entry"))


def test_dependent_in_the_result_without_its_file(tmp_path):
    # formats without "dependent": the variables are computed for the result, no dependent.csv.
    scenario = with_output(tmp_path, "formats = [\"csv\"]\ndependent = true\n", duration_days=0.02)
    out = tmp_path / "py"
    res = sailforce.run(scenario, output_dir=out)
    assert len(res.dependent["t_s"]) == len(res.trajectory["t_s"])
    assert sorted(p.name for p in out.iterdir()) == ["summary.json", "trajectory.csv"]
    assert len(res.events["t_s"]) == len(res.events["event"])
