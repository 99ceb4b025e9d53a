"""sailforce.plugins against `sailprop plugins --json`; a file that does not load is reported."""

import numpy as np

import sailforce
from conftest import sailprop_json

FIELDS = (
    "file",
    "status",
    "stage",
    "plugin",
    "version",
    "abi_version",
    "models",
    "laws",
    "entries",
    "expected",
    "found",
    "message",
)


def test_the_load_report_equals_the_clis():
    cli = sailprop_json("plugins", "--json")
    report = sailforce.plugins()
    assert report.host_build_id == cli["host_build_id"]
    assert report.abi_version == cli["abi_version"]
    # Found through the module's own location, yet the same files (paths are canonical).
    assert [{k: getattr(f, k) for k in FIELDS} for f in report.files] == cli["files"]
    assert {"gravity", "srp.optical", "prp.spherical.optical", "prp.spherical.ideal", "prp.gridded"} <= set(
        report.models
    )
    assert report.refused == []
    # The shipped steering laws come from a plugin too, each entry with its kind.
    assert {"fixed-inertial", "sun-pointing", "fixed-pitch", "orbit-raising", "inclination-change", "table"} <= set(
        report.laws
    )
    laws_file = next(f for f in report.loaded if f.laws)
    assert {e["kind"] for e in laws_file.entries} == {"attitude law"}
    assert all(e["kind"] == "force model" for f in report.loaded for e in f.entries if e["name"] in f.models)


def test_a_junk_plugin_is_reported_not_fatal(tmp_path, scenario_file):
    junk = tmp_path / "plugins"
    junk.mkdir()
    (junk / "libsailforce_force_junk.so").write_bytes(b"this is not an ELF file\n")
    report = sailforce.plugins(plugin_dirs=[junk])
    assert report.search_dirs[0] == str(junk)
    (bad,) = report.refused
    assert bad.file == str(junk / "libsailforce_force_junk.so")
    assert bad.status == "refused" and bad.stage == "file check" and "not an ELF file" in bad.message
    cli = sailprop_json("--plugin-dir", junk, "plugins", "--json")
    assert [f for f in cli["files"] if f["status"] == "refused"] == [
        {k: getattr(bad, k) for k in FIELDS}
    ]
    # The shipped plugins still load and work.
    assert "prp.spherical.optical" in report.models
    sc = sailforce.Scenario.load(scenario_file)
    r0, v0 = sc.initial_state
    ev = sailforce.evaluate(sc, 0.0, r0, v_gcrf_mps=v0, plugin_dirs=[junk])
    assert np.all(np.isfinite(ev.total))
    assert sailforce.run(sc, plugin_dirs=str(junk)).status == "completed"


def test_plugin_path_environment_is_searched(tmp_path, monkeypatch):
    extra = tmp_path / "env-plugins"
    extra.mkdir()
    monkeypatch.setenv("SAILFORCE_PLUGIN_PATH", str(extra))
    first = tmp_path / "first"
    assert sailforce.plugins(plugin_dirs=first).search_dirs[:2] == [str(first), str(extra)]
