#pragma once
// Python objects <-> the host's configuration tree (ConfigNode), and
// ConfigError as the Python exception sailforce.ConfigError.

#include <pybind11/pybind11.h>

#include <sailforce/config.hpp>
#include <string>

namespace sailforce::python {

/// A dict with the keys of a scenario file (nested dicts for tables, lists of
/// dicts for arrays of tables) as a ConfigNode tree. Booleans, integers (also
/// numpy's), floats, strings, lists, tuples and numpy arrays; dates and
/// datetimes become their ISO text, as the TOML reader keeps TOML dates.
/// Anything else is a ConfigError naming the key path.
ConfigNode tree_from_python(const pybind11::handle& obj, const std::string& path = "");
/// The inverse: tables become dicts (in file order), arrays lists.
pybind11::object tree_to_python(const ConfigNode& node);

/// Makes C++ ConfigErrors raise sailforce.ConfigError (sailforce/_errors.py),
/// which parses file, line, key and table path out of the message.
void register_config_error(pybind11::module_& m);

}  // namespace sailforce::python
