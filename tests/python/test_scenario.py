"""Scenario.load / from_dict / to_dict, and configuration errors as sailforce.ConfigError."""

import numpy as np
import pytest

import sailforce
from conftest import SHARE, sailprop, short_scenario


def cli_error(path):
    """The message `sailprop eval` prints for a bad scenario (its independent account)."""
    p = sailprop("eval", path, check=False)
    assert p.returncode == 2, p.stderr
    prefix = "sailprop: error: "
    line = [l for l in p.stderr.splitlines() if l.startswith(prefix)][0]
    return line[len(prefix):]


def test_to_dict_and_back_is_the_same_scenario(scenario_file):
    sc = sailforce.Scenario.load(scenario_file)
    d = sc.to_dict()
    assert d["forces"][2] == {"model": "prp.spherical.optical", "flux": "knocke"}
    assert isinstance(d["propagation"]["duration_days"], float)
    again = sailforce.Scenario.from_dict(d)
    assert again.to_dict() == d
    assert again.name == sc.name and again.models == sc.models
    for a, b in zip(again.initial_state, sc.initial_state):
        np.testing.assert_array_equal(a, b)
    r0, v0 = sc.initial_state
    e1 = sailforce.evaluate(sc, 0.0, r0, v_gcrf_mps=v0)
    e2 = sailforce.evaluate(again, 0.0, r0, v_gcrf_mps=v0)
    for name in e1:
        np.testing.assert_array_equal(e1[name], e2[name])


def test_from_dict_accepts_numpy_values(scenario_file):
    d = sailforce.Scenario.load(scenario_file).to_dict()
    d["orbit"]["inclination_deg"] = np.float64(98.249)
    d["propagation"]["max_steps"] = np.int64(1000000)
    sc = sailforce.Scenario.from_dict(d)
    assert sc.to_dict()["propagation"]["max_steps"] == 1000000


def test_a_bad_value_in_a_file_names_file_line_and_key(tmp_path):
    path = short_scenario(tmp_path, rel_tol="-1e-12")
    line = 1 + path.read_text().splitlines().index("rel_tol = -1e-12")
    with pytest.raises(sailforce.ConfigError) as info:
        sailforce.Scenario.load(path)
    err = info.value
    assert str(err) == cli_error(path)
    assert (err.file, err.line, err.key, err.path) == (str(path), line, "rel_tol", "propagation")
    assert isinstance(err, ValueError)


def test_malformed_toml_names_line_and_column(tmp_path):
    path = tmp_path / "broken.toml"
    path.write_text('name = "x"\n[epoch\nutc = "2023-01-15T00:00:00"\n')
    with pytest.raises(sailforce.ConfigError) as info:
        sailforce.Scenario.load(path)
    assert str(info.value) == cli_error(path)
    assert info.value.file == str(path) and info.value.line == 2 and info.value.column is not None
    assert info.value.key is None


def test_an_unknown_model_is_a_config_error_at_composition(tmp_path):
    path = short_scenario(tmp_path)
    text = path.read_text().replace('model = "srp.optical"', 'model = "srp.optcal"')
    path.write_text(text)
    sc = sailforce.Scenario.load(path)  # models are checked when composed
    with pytest.raises(sailforce.ConfigError) as info:
        sailforce.run(sc)
    err = info.value
    assert str(err) == cli_error(path)
    assert err.key == "model" and err.path == "forces[1] (srp.optcal)" and err.file == str(path)
    assert 'did you mean "srp.optical"' in str(err)


def test_a_bad_dict_names_the_key_without_a_file():
    d = sailforce.Scenario.load(SHARE / "scenarios" / "two-body-leo.toml").to_dict()
    d["orbit"]["eccentricity"] = 1.5
    with pytest.raises(sailforce.ConfigError) as info:
        sailforce.Scenario.from_dict(d)
    err = info.value
    assert (err.file, err.line, err.key, err.path) == (None, None, "eccentricity", "orbit")
    d["orbit"]["eccentricity"] = object()
    with pytest.raises(sailforce.ConfigError, match="orbit.eccentricity"):
        sailforce.Scenario.from_dict(d)
    del d["orbit"]
    with pytest.raises(sailforce.ConfigError) as info:
        sailforce.Scenario.from_dict(d)
    assert info.value.key == "orbit"


def test_a_missing_file_is_a_config_error(tmp_path):
    with pytest.raises(sailforce.ConfigError) as info:
        sailforce.Scenario.load(tmp_path / "nope.toml")
    assert info.value.file == str(tmp_path / "nope.toml")
