"""The objects sailforce.run, .evaluate, .sweep and .plugins return."""

import csv
import functools
from dataclasses import dataclass, field

import numpy as np


@dataclass
class RunResult:
    """One propagation. ``summary`` is the dict summary.json holds; ``trajectory`` maps the
    trajectory.csv column names to arrays (same units, full precision: the CSV rounds them).
    ``dependent`` (dependent.csv's columns; empty unless the scenario asks for dependent variables)
    and ``events`` (events.csv's ``epoch_utc``, ``t_s``, ``event``: the eclipse entries and exits)
    are dicts of arrays too, filled with or without an output_dir."""

    status: str
    message: str
    summary: dict
    trajectory: dict
    dependent: dict = field(default_factory=dict)
    events: dict = field(default_factory=dict)
    output_dir: str = None

    @property
    def completed(self):
        return self.status == "completed"


class Evaluation(dict):
    """model name -> (N, 3) acceleration [m/s^2], GCRF. Attributes: ``diagnostics`` (model ->
    key -> array: (N,) scalars, (N, 3) vectors, (N,) str for texts; NaN or "" where a state did
    not report the key), ``total`` (N, 3), ``sail_normal_gcrf`` (N, 3), ``sun_fraction`` (N,),
    ``sunlit`` (N,) bool, ``t_s`` (N,), ``attitude_law`` ("given" when n_hat_gcrf was passed)."""

    def __init__(self, raw, t_s):
        super().__init__()
        self.diagnostics = {}
        self.plugins = {}
        names = [m["model"] for m in raw["models"]]
        for i, m in enumerate(raw["models"]):
            # A model named twice in a scenario gets its [[forces]] index.
            name = m["model"] if names.count(m["model"]) == 1 else f"{m['model']}[{i}]"
            self[name] = m["acceleration_gcrf_mps2"]
            self.plugins[name] = m["plugin"]
            self.diagnostics[name] = {
                k: (np.asarray(v[0], dtype=str)[v[1]] if isinstance(v, tuple) else v) for k, v in m["diagnostics"].items()
            }
        self.sail_normal_gcrf = raw["sail_normal_gcrf"]
        self.sun_fraction = raw["sun_fraction"]
        self.sunlit = raw["sunlit"]
        self.t_s = t_s
        self.attitude_law = raw["attitude_law"]

    @functools.cached_property
    def total(self):
        """The sum of the models' accelerations, (N, 3) [m/s^2] (computed when first read)."""
        return sum(self.values()) if self else np.zeros((len(self.t_s), 3))


class SweepResult(dict):
    """The errors table (errors.csv) as column -> array, ready for ``pandas.DataFrame(result)``.
    Attributes: ``cases`` (cases.csv the same way), ``summary`` (summary.json), ``table`` (the
    printed table of minima, medians and maxima), ``output_dir`` (None when it was temporary),
    and the counts ``total``, ``done_before``, ``done_now``, ``failed``, ``wall_time_s``."""

    def __init__(self, errors, cases, summary, raw, output_dir):
        super().__init__(errors)
        self.cases = cases
        self.summary = summary
        self.output_dir = output_dir
        self.table = raw["table"]
        self.name = raw["name"]
        self.reference = raw["reference"]
        for k in ("total", "done_before", "done_now", "failed", "wall_time_s"):
            setattr(self, k, raw[k])


@dataclass
class PluginFile:
    """One line of the load report (the fields of ``sailprop plugins --json``)."""

    file: str
    status: str  # "loaded" | "refused"
    stage: str  # how far loading got: open, entry point, abi version, ..., loaded
    plugin: str
    version: str
    abi_version: int
    models: list  # force-model names
    laws: list  # attitude-law names
    entries: list  # {"name", "kind": "force model" | "attitude law"} for each of both
    expected: str
    found: str
    message: str

    @property
    def ok(self):
        return self.status == "loaded"


@dataclass
class PluginReport:
    host_build_id: str
    abi_version: int
    search_dirs: list
    files: list

    @property
    def loaded(self):
        return [f for f in self.files if f.ok]

    @property
    def refused(self):
        return [f for f in self.files if not f.ok]

    @property
    def models(self):
        """model name -> file that provides it"""
        return {m: f.file for f in self.loaded for m in f.models}

    @property
    def laws(self):
        """attitude-law name -> file that provides it"""
        return {law: f.file for f in self.loaded for law in f.laws}


def _column(values):
    for kind in (int, float):
        try:
            return np.array([kind(v) for v in values], dtype=kind)
        except ValueError:
            pass
    return np.asarray(values, dtype=str)


def read_csv_columns(path):
    """A CSV file as column name -> array (int, float, or str where a value is not a number)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: _column([r[i] for r in body]) for i, name in enumerate(header)}
