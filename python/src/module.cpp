// sailforce._core: the C++ side of `import sailforce`. The public API and its
// documentation are in sailforce/__init__.py and docs/python.md; this file only
// binds.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <sailforce/constants.hpp>
#include <sailforce/host/toml_reader.hpp>

#include "config_tree.hpp"
#include "engine.hpp"
#include "evaluate.hpp"

namespace py = pybind11;
using namespace sailforce;
using namespace sailforce::python;

namespace {

SearchDirs dirs_of(const std::vector<fs::path>& plugin_dirs, const std::vector<fs::path>& data_dirs) {
  return SearchDirs{plugin_dirs, data_dirs};
}

std::shared_ptr<PyScenario> make(host::Scenario sc) {
  auto s = std::make_shared<PyScenario>();
  s->sc = std::make_shared<const host::Scenario>(std::move(sc));
  return s;
}

py::array_t<double> vec3(double x, double y, double z) {
  py::array_t<double> a(3);
  double* p = a.mutable_data();
  p[0] = x, p[1] = y, p[2] = z;
  return a;
}

}  // namespace

PYBIND11_MODULE(SAILFORCE_MODULE_NAME, m) {
  m.doc() = "sailforce C++ core (use the `sailforce` package, not this module)";
  register_config_error(m);
  m.attr("EARTH_MU_M3PS2") = kEarthMu_m3ps2;
  m.attr("EARTH_RADIUS_M") = kEarthRadius_m;
  m.attr("PLUGIN_ABI") = SAILFORCE_FORCE_PLUGIN_ABI;
  m.attr("PLUGIN_SUBDIR") = "plugins-" + std::to_string(SAILFORCE_FORCE_PLUGIN_ABI);

  py::class_<PyScenario, std::shared_ptr<PyScenario>>(m, "Scenario",
                                                      "A checked scenario (immutable). Make one with "
                                                      "Scenario.load(path) or Scenario.from_dict(d).")
      .def_static(
          "load", [](const fs::path& path) { return make(host::load_scenario(path)); }, py::arg("path"),
          "Reads and checks a scenario TOML file; raises sailforce.ConfigError "
          "naming file, line and key.")
      .def_static(
          "from_dict",
          [](const py::dict& d, const std::optional<fs::path>& path) {
            // `path` stands in for the file: relative paths in the scenario
            // resolve against its folder and the scenario's default name is its
            // stem.
            const fs::path file = path ? *path : fs::path("<dict>");
            return make(host::scenario_from_tree(tree_from_python(d), file));
          },
          py::arg("d"), py::arg("path") = py::none(),
          "A scenario from a dict with the keys of a scenario file ([[forces]] "
          "as a list of dicts).")
      .def_static(
          "from_toml",
          [](const std::string& text, const std::string& name) {
            return make(host::scenario_from_tree(host::read_toml_text(text, name), name));
          },
          py::arg("text"), py::arg("name") = "<string>", "A scenario from TOML text.")
      .def(
          "to_dict", [](const PyScenario& s) { return tree_to_python(s.sc->root); },
          "The scenario's keys as a dict (Scenario.from_dict(s.to_dict()) is "
          "the same scenario).")
      .def_property_readonly("name", [](const PyScenario& s) { return s.sc->name; })
      .def_property_readonly("file", [](const PyScenario& s) { return s.sc->file; })
      .def_property_readonly("epoch_utc", [](const PyScenario& s) { return s.sc->epoch_utc; })
      .def_property_readonly(
          "t0_tt_s", [](const PyScenario& s) { return s.sc->t0_tt_s; }, "The epoch as TT seconds since J2000.0")
      .def_property_readonly("duration_s", [](const PyScenario& s) { return s.sc->propagation.duration_s; })
      .def_property_readonly("models", [](const PyScenario& s) { return s.sc->force_model_names(); })
      .def_property_readonly(
          "initial_state",
          [](const PyScenario& s) {
            const auto& x = s.sc->orbit.state;
            return py::make_tuple(vec3(x[0], x[1], x[2]), vec3(x[3], x[4], x[5]));
          },
          "(r_gcrf_m, v_gcrf_mps) at the epoch, as the propagation starts from "
          "it")
      .def("__repr__",
           [](const PyScenario& s) { return "<sailforce.Scenario " + s.sc->name + " (" + s.sc->file.string() + ")>"; });

  m.def("set_log_level", &set_log_level, py::arg("level"));
  m.def(
      "run",
      [](PyScenario& s, const std::optional<fs::path>& out, const std::vector<fs::path>& plugin_dirs,
         const std::vector<fs::path>& data_dirs, bool progress) {
        return run(s, out.value_or(fs::path()), out.has_value(), dirs_of(plugin_dirs, data_dirs), progress);
      },
      py::arg("scenario"), py::arg("output_dir"), py::arg("plugin_dirs"), py::arg("data_dirs"),
      py::arg("progress") = false);
  m.def(
      "evaluate",
      [](PyScenario& s, const py::array_t<double, py::array::c_style | py::array::forcecast>& t,
         const py::array_t<double, py::array::c_style | py::array::forcecast>& r,
         const std::optional<py::array_t<double, py::array::c_style | py::array::forcecast>>& n,
         const py::array_t<double, py::array::c_style | py::array::forcecast>& v, bool diagnostics,
         const std::vector<fs::path>& plugin_dirs, const std::vector<fs::path>& data_dirs) {
        return evaluate(s, t, r, n, v, diagnostics, dirs_of(plugin_dirs, data_dirs));
      },
      py::arg("scenario"), py::arg("t_s"), py::arg("r_gcrf_m"), py::arg("n_hat_gcrf"), py::arg("v_gcrf_mps"),
      py::arg("diagnostics"), py::arg("plugin_dirs"), py::arg("data_dirs"));
  m.def(
      "sweep",
      [](const fs::path& file, const fs::path& out, int jobs, bool resume, bool progress,
         const std::vector<fs::path>& plugin_dirs, const std::vector<fs::path>& data_dirs) {
        return sweep(file, out, jobs, resume, progress, dirs_of(plugin_dirs, data_dirs));
      },
      py::arg("path"), py::arg("output_dir"), py::arg("jobs"), py::arg("resume"), py::arg("progress"),
      py::arg("plugin_dirs"), py::arg("data_dirs"));
  m.def(
      "plugins", [](const std::vector<fs::path>& plugin_dirs) { return plugins(dirs_of(plugin_dirs, {})); },
      py::arg("plugin_dirs"));
  m.def(
      "default_data_dirs", [] { return host::default_data_dirs(); },
      "The host's data directories (SAILFORCE_DATA_PATH, then the source "
      "tree's share/ in a build tree)");
}
