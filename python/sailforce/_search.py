"""Where the module looks for plugins and data: the order of `sailprop` (README, "Plugins are
found in this order"), with the default directories taken relative to this package instead of
the running program (python3 lives elsewhere)."""

import os
from pathlib import Path

from . import _core, _paths

_HERE = Path(__file__).resolve().parent


def _as_list(dirs):
    if dirs is None:
        return []
    if isinstance(dirs, (str, os.PathLike)):
        return [os.fspath(dirs)]
    return [os.fspath(d) for d in dirs]


def _env_list(name):
    return [d for d in os.environ.get(name, "").split(os.pathsep) if d]


def plugin_dirs(extra=None):
    """`plugin_dirs=` first, then SAILFORCE_PLUGIN_PATH, then lib/sailforce/plugins-<ABI>/ of this
    build or installation (earlier directories win a model-name clash)."""
    return _as_list(extra) + _env_list("SAILFORCE_PLUGIN_PATH") + [os.path.normpath(_HERE / _paths.PLUGIN_DIR)]


def data_dirs():
    """SAILFORCE_DATA_PATH, then share/sailforce/ of this installation, then the host's defaults
    (the source tree's share/ for a build tree)."""
    out = _env_list("SAILFORCE_DATA_PATH")
    installed = os.path.normpath(_HERE / _paths.DATA_DIR)
    if os.path.isdir(installed):
        out.append(installed)
    for d in _core.default_data_dirs():
        d = os.fspath(d)
        if d not in out:
            out.append(d)
    return out
