#pragma once
// sailforce.evaluate: the scenario's models at N states (docs/python.md,
// "evaluate").

#include <pybind11/numpy.h>

#include <optional>

#include "engine.hpp"

namespace sailforce::python {

/// t_s (N,) seconds from the scenario epoch; r_m, v_mps (N, 3) GCRF; n_hat (N,
/// 3) unit sail normals, or none for the scenario's attitude law. Returns the
/// per-model accelerations and diagnostics and the context (normal, sun
/// fraction, sunlit) as arrays.
pybind11::dict evaluate(
    PyScenario& s, const pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>& t_s,
    const pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>& r_m,
    const std::optional<pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>>& n_hat,
    const pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>& v_mps, bool diagnostics,
    const SearchDirs& dirs);

}  // namespace sailforce::python
