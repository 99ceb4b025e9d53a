"""sailforce: solar-sail force models and propagation from Python (docs/python.md).

    import sailforce
    sc = sailforce.Scenario.load("share/scenarios/acs3-orbit-raising.toml")
    res = sailforce.run(sc)                       # nothing written unless output_dir=...
    acc = sailforce.evaluate(sc, t_s, r_gcrf_m)   # every model at N states, one C++ loop
    err = sailforce.sweep("share/sweeps/quick.toml", jobs=2)
    sailforce.plugins().loaded

Units are SI unless a name says otherwise (trajectory columns keep trajectory.csv's km, km/s and
degrees). Times given to evaluate() are seconds from the scenario epoch, as trajectory.csv's t_s.
"""

import os
import tempfile
import json

import numpy as np

from . import _core
from ._core import Scenario, set_log_level
from ._errors import ConfigError
from ._results import Evaluation, PluginFile, PluginReport, RunResult, SweepResult, read_csv_columns
from . import _search

__all__ = [
    "ConfigError",
    "Evaluation",
    "PluginFile",
    "PluginReport",
    "RunResult",
    "Scenario",
    "SweepResult",
    "evaluate",
    "plugins",
    "run",
    "set_log_level",
    "sweep",
]
__version__ = "0.1.0"

EARTH_MU_M3PS2 = _core.EARTH_MU_M3PS2
EARTH_RADIUS_M = _core.EARTH_RADIUS_M


def _as_scenario(scenario):
    if isinstance(scenario, Scenario):
        return scenario
    if isinstance(scenario, dict):
        return Scenario.from_dict(scenario)
    return Scenario.load(os.fspath(scenario))


def run(scenario, output_dir=None, *, plugin_dirs=None, progress=False):
    """Propagates a scenario (a Scenario, a dict or a path) and returns a RunResult.

    Files (those of the scenario's [output] formats and summary.json, exactly as ``sailprop run
    -o DIR``) are written only when ``output_dir`` is given; ``.dependent`` and ``.events`` are
    filled either way. The GIL is released while propagating; Ctrl-C stops
    the run and raises KeyboardInterrupt (with output_dir, summary.json then says "interrupted").
    A run that ends early (impact, step underflow, a model fault) is a result, not an exception:
    look at ``.status`` and ``.message``."""
    sc = _as_scenario(scenario)
    out = None if output_dir is None else os.fspath(output_dir)
    raw = _core.run(sc, out, _search.plugin_dirs(plugin_dirs), _search.data_dirs(), progress)
    traj = raw["trajectory"]
    traj["epoch_utc"] = np.asarray(traj["epoch_utc"], dtype=str)
    dependent, events = raw["dependent"], raw["events"]
    if dependent:
        dependent["epoch_utc"] = np.asarray(dependent["epoch_utc"], dtype=str)
    for k in ("epoch_utc", "event"):
        events[k] = np.asarray(events[k], dtype=str)
    return RunResult(
        status=raw["status"],
        message=raw["message"],
        summary=raw["summary"],
        trajectory=traj,
        dependent=dependent,
        events=events,
        output_dir=out,
    )


def _circular_velocity(sc, r):
    # The circular velocity at r in the plane of the scenario's initial orbit (prograde), for
    # attitude laws that need a velocity when the caller gives none.
    r0, v0 = sc.initial_state
    h = np.cross(r0, v0)
    h /= np.linalg.norm(h)
    d = np.cross(h, r)
    norm = np.linalg.norm(d, axis=1, keepdims=True)
    if np.any(norm == 0):
        raise ValueError("a position lies on the initial orbit's normal: give v_gcrf_mps")
    return d / norm * np.sqrt(EARTH_MU_M3PS2 / np.linalg.norm(r, axis=1, keepdims=True))


def evaluate(scenario, t_s, r_gcrf_m, n_hat_gcrf=None, *, v_gcrf_mps=None, diagnostics=True, plugin_dirs=None):
    """Every force model of ``scenario`` at N states in one call; returns an Evaluation
    (model -> (N, 3) acceleration [m/s^2], GCRF, plus diagnostics and context arrays).

    t_s         (N,) or scalar: seconds from the scenario epoch (TT-uniform, as trajectory.csv's
                t_s; the epoch is ``scenario.t0_tt_s`` TT seconds since J2000). >= -86400.
    r_gcrf_m    (N, 3) or (3,): positions, GCRF, m.
    n_hat_gcrf  (N, 3) or (3,): unit sail normals, GCRF; None: the scenario's attitude law.
    v_gcrf_mps  (N, 3) or (3,): velocities; None: the circular velocity in the initial orbit's
                plane (what the optical steering laws and velocity-dependent models see).
    diagnostics False skips the models' diagnostics (they cost more than the accelerations).

    Sun, Earth rotation and shadow are the propagation's (the same Sun table as ``sailprop eval``
    and ``sailprop run``), so at t_s = 0 and the initial state the numbers are ``sailprop eval``'s.
    """
    sc = _as_scenario(scenario)
    r = np.atleast_2d(np.asarray(r_gcrf_m, dtype=float))
    if r.ndim != 2 or r.shape[1] != 3:
        raise ValueError("r_gcrf_m must have shape (N, 3) or (3,)")
    n = r.shape[0]
    t = np.ascontiguousarray(np.broadcast_to(np.asarray(t_s, dtype=float), (n,)))
    nh = None if n_hat_gcrf is None else np.ascontiguousarray(np.broadcast_to(np.asarray(n_hat_gcrf, float), (n, 3)))
    if v_gcrf_mps is None:
        v = _circular_velocity(sc, r)
    else:
        v = np.broadcast_to(np.asarray(v_gcrf_mps, dtype=float), (n, 3))
    raw = _core.evaluate(
        sc, t, np.ascontiguousarray(r), nh, np.ascontiguousarray(v), diagnostics,
        _search.plugin_dirs(plugin_dirs), _search.data_dirs(),
    )
    return Evaluation(raw, t)


def sweep(path, jobs=None, output_dir=None, *, resume=False, progress=False, plugin_dirs=None):
    """Runs a sweep file (as ``sailprop sweep``) and returns its errors table as a SweepResult:
    column -> array, so ``pandas.DataFrame(sailforce.sweep(...))`` is errors.csv. With
    ``output_dir`` the sweep's files stay there (and ``resume=True`` completes an interrupted
    sweep); without, they go to a temporary directory that is removed. ``jobs``: parallel cases
    (default: the number of cores). Ctrl-C stops it (finished cases are kept in output_dir)."""
    sweep_file = os.fspath(path)
    if output_dir is None:
        with tempfile.TemporaryDirectory(prefix="sailforce-sweep-") as tmp:
            return _sweep_into(sweep_file, os.path.join(tmp, "out"), jobs, resume, progress, plugin_dirs, False)
    return _sweep_into(sweep_file, os.fspath(output_dir), jobs, resume, progress, plugin_dirs, True)


def _sweep_into(sweep_file, out, jobs, resume, progress, plugin_dirs, keep):
    raw = _core.sweep(
        sweep_file, out, int(jobs or 0), resume, progress, _search.plugin_dirs(plugin_dirs), _search.data_dirs()
    )
    errors = read_csv_columns(os.path.join(out, "errors.csv"))
    cases = read_csv_columns(os.path.join(out, "cases.csv"))
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    return SweepResult(errors, cases, summary, raw, out if keep else None)


def plugins(plugin_dirs=None):
    """The plugin load report (as ``sailprop plugins --json``): what loaded, what was refused and
    why. A file that does not load is reported here, never raised."""
    raw = _core.plugins(_search.plugin_dirs(plugin_dirs))
    files = [PluginFile(**f) for f in raw["files"]]
    return PluginReport(raw["host_build_id"], raw["abi_version"], raw["search_dirs"], files)
