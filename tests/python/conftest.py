"""Shared fixtures of the Python API tests. CTest (python/CMakeLists.txt) sets PYTHONPATH to the
built package, SAILPROP to the built CLI and SAILFORCE_SOURCE_DIR; the tests compare the module
against the CLI's own output, never against itself."""

import json
import os
import re
import subprocess
from pathlib import Path

import pytest

# The user's search paths must not leak into the comparison with the CLI.
for _var in ("SAILFORCE_PLUGIN_PATH", "SAILFORCE_DATA_PATH"):
    os.environ.pop(_var, None)

SOURCE_DIR = Path(os.environ.get("SAILFORCE_SOURCE_DIR", Path(__file__).resolve().parents[2]))
SHARE = SOURCE_DIR / "share"


def _sailprop():
    exe = os.environ.get("SAILPROP")
    if not exe or not Path(exe).is_file():
        pytest.fail("SAILPROP must name the built sailprop binary (run these tests through ctest)")
    return exe


def sailprop(*args, check=True):
    """Runs the CLI; returns the CompletedProcess (text)."""
    p = subprocess.run([_sailprop(), *map(str, args)], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"sailprop {' '.join(map(str, args))} failed ({p.returncode}):\n{p.stderr}")
    return p


def sailprop_json(*args):
    return json.loads(sailprop(*args).stdout)


def short_scenario(tmp_path, source="acs3-orbit-raising.toml", duration_days=0.05, name=None, **replace):
    """A shipped scenario with a short duration (and other `key = value` lines replaced)."""
    text = (SHARE / "scenarios" / source).read_text()
    replace["duration_days"] = repr(float(duration_days))
    for key, value in replace.items():
        text, n = re.subn(rf"(?m)^{key} = .*$", f"{key} = {value}", text)
        assert n == 1, f"{key} not found once in {source}"
    path = tmp_path / (name or source)
    path.write_text(text)
    return path


@pytest.fixture
def scenario_file(tmp_path):
    return short_scenario(tmp_path)
