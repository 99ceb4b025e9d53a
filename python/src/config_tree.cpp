#include "config_tree.hpp"

namespace sailforce::python {
namespace py = pybind11;

namespace {

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

[[noreturn]] void unsupported(const py::handle& obj, const std::string& path) {
  const std::string type = py::str(py::type::of(obj).attr("__name__"));
  throw ConfigError((path.empty() ? std::string("scenario") : "\"" + path + "\"") + ": a value of type " + type +
                    " has no TOML equivalent (use bool, int, float, str, list or dict)");
}

}  // namespace

ConfigNode tree_from_python(const py::handle& obj, const std::string& path) {
  // bool before int: Python's bool is an int.
  if (py::isinstance<py::bool_>(obj)) return ConfigNode::boolean(obj.cast<bool>());
  const py::module_ np = py::module_::import("numpy");
  if (py::isinstance(obj, np.attr("bool_"))) return ConfigNode::boolean(obj.cast<bool>());
  if (py::isinstance<py::int_>(obj) || py::isinstance(obj, np.attr("integer"))) {
    try {
      return ConfigNode::integer(obj.cast<std::int64_t>());
    } catch (const py::cast_error&) {
      throw ConfigError("\"" + path + "\": integer out of the 64-bit range");
    }
  }
  if (py::isinstance<py::float_>(obj) || py::isinstance(obj, np.attr("floating")))
    return ConfigNode::number(obj.cast<double>());
  if (py::isinstance<py::str>(obj)) return ConfigNode::string(obj.cast<std::string>());
  if (py::isinstance<py::dict>(obj)) {
    ConfigNode t = ConfigNode::table();
    for (const auto& [k, v] : obj.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k))
        throw ConfigError((path.empty() ? std::string("scenario") : "\"" + path + "\"") +
                          ": keys must be strings, found " + std::string(py::repr(k)));
      const std::string key = k.cast<std::string>();
      t.set(key, tree_from_python(v, join(path, key)));
    }
    return t;
  }
  if (py::isinstance(obj, np.attr("ndarray"))) return tree_from_python(obj.attr("tolist")(), path);
  if (py::isinstance<py::list>(obj) || py::isinstance<py::tuple>(obj)) {
    ConfigNode a = ConfigNode::array();
    std::size_t i = 0;
    for (const auto& item : obj) a.push_back(tree_from_python(item, path + "[" + std::to_string(i++) + "]"));
    return a;
  }
  const py::module_ dt = py::module_::import("datetime");
  if (py::isinstance(obj, dt.attr("date")) || py::isinstance(obj, dt.attr("time")))
    return ConfigNode::string(obj.attr("isoformat")().cast<std::string>());
  unsupported(obj, path);
}

py::object tree_to_python(const ConfigNode& node) {
  switch (node.kind()) {
    case ConfigNode::Kind::kNull:
      return py::none();
    case ConfigNode::Kind::kBool:
      return py::bool_(node.as_bool());
    case ConfigNode::Kind::kInteger:
      return py::int_(node.as_integer());
    case ConfigNode::Kind::kNumber:
      return py::float_(node.as_number());
    case ConfigNode::Kind::kString:
      return py::str(node.as_string());
    case ConfigNode::Kind::kArray: {
      py::list l;
      for (const auto& item : node.items()) l.append(tree_to_python(item));
      return l;
    }
    case ConfigNode::Kind::kTable: {
      py::dict d;
      for (const auto& [k, v] : node.entries()) d[py::str(k)] = tree_to_python(v);
      return d;
    }
  }
  return py::none();
}

void register_config_error(py::module_&) {
  py::register_exception_translator([](std::exception_ptr p) {
    if (!p) return;
    try {
      std::rethrow_exception(p);
    } catch (const ConfigError& e) {
      const py::object cls = py::module_::import("sailforce._errors").attr("ConfigError");
      const py::object err = cls.attr("from_message")(e.what());
      PyErr_SetObject(cls.ptr(), err.ptr());
    }
  });
}

}  // namespace sailforce::python
