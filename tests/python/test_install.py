"""`cmake --install` puts an importable package into the prefix's site directory, and the
installed module finds the installed plugins and library, not the build tree's."""

import os
import subprocess
import sys

import pytest


def test_installed_module_uses_the_installed_plugins(tmp_path):
    build, cmake = os.environ.get("SAILFORCE_BUILD_DIR"), os.environ.get("CMAKE_COMMAND")
    site = os.environ.get("SAILFORCE_PYTHON_INSTALL_DIR")
    if not (build and cmake and site):
        pytest.skip("run through ctest (needs the build directory)")
    prefix = tmp_path / "prefix"
    subprocess.run([cmake, "--install", build, "--prefix", prefix], check=True, capture_output=True)
    pkg = prefix / site / "sailforce"
    assert (pkg / "__init__.py").is_file() and (pkg / "_paths.py").is_file()
    script = (
        "import sailforce, json, os\n"
        "r = sailforce.plugins()\n"
        "print(json.dumps({'pkg': os.path.dirname(sailforce.__file__), 'files': [f.file for f in r.loaded],"
        " 'refused': [f.message for f in r.refused]}))\n"
    )
    env = {k: v for k, v in os.environ.items() if not k.startswith("SAILFORCE_")}
    env["PYTHONPATH"] = str(prefix / site)
    p = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    import json

    out = json.loads(p.stdout)
    real = os.path.realpath(prefix)
    assert os.path.realpath(out["pkg"]) == os.path.realpath(pkg)
    assert len(out["files"]) >= 5 and out["refused"] == []
    assert all(os.path.realpath(f).startswith(real + os.sep) for f in out["files"]), out["files"]
    core = next(pkg.glob("_core*.so"))
    ldd = subprocess.run(["ldd", core], capture_output=True, text=True, check=True).stdout
    api = [l.split("=>")[1].split()[0] for l in ldd.splitlines() if "libsailforce_force_api" in l]
    assert api and os.path.realpath(api[0]).startswith(real + os.sep), ldd
