// sailforce.evaluate: every model of a scenario at N states in one call, as
// `sailprop eval` does at one (apps/sailprop/commands.cpp): the same
// Dynamics::context, so the same Sun, Earth rotation, shadow and attitude; one
// C++ loop with the GIL released, no per-state Python work. The context holds
// what the models declare they need (ForceModel::needs), plus the shadow and the
// attitude that evaluate() returns, as in a propagation's right-hand side.

#include "evaluate.hpp"

#include "array_pool.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <sailforce/host/propagator.hpp>
#include <sailforce/steering/attitude.hpp>

namespace sailforce::python {
namespace py = pybind11;

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// Collects one model's diagnostics over N states as columns. Keys come in the
/// same order at every state, so the next expected key is checked first (no map
/// lookup per value).
class ColumnSink final : public DiagnosticSink {
 public:
  struct Column {
    std::string key;
    int width = 1;               // 1 scalar, 3 vector, 0 text
    std::vector<double> values;  // N × width, NaN where a state did not report the key
    // Text values as indices into `distinct` (0: "", a state that did not report the key): a
    // model reports the same few texts at every state, so each is stored and converted once.
    std::vector<std::uint32_t> text_index;
    std::vector<std::string> distinct;
    std::uint32_t last = 0;
  };
  explicit ColumnSink(std::size_t n) : n_(n) {}
  void at(std::size_t i) {
    i_ = i;
    next_ = 0;
  }
  void scalar(std::string_view k, double v) override { column(k, 1).values[i_] = v; }
  void vector(std::string_view k, const Eigen::Vector3d& v) override {
    double* p = &column(k, 3).values[3 * i_];
    p[0] = v.x(), p[1] = v.y(), p[2] = v.z();
  }
  void text(std::string_view k, std::string_view v) override {
    Column& c = column(k, 0);
    if (c.distinct[c.last] != v) {
      const auto it = std::find(c.distinct.begin(), c.distinct.end(), v);
      c.last = static_cast<std::uint32_t>(it - c.distinct.begin());
      if (it == c.distinct.end()) c.distinct.emplace_back(v);
    }
    c.text_index[i_] = c.last;
  }
  const std::vector<Column>& columns() const { return cols_; }

 private:
  Column& column(std::string_view k, int width) {
    std::size_t j = next_;
    if (j >= cols_.size() || cols_[j].key != k || cols_[j].width != width) {
      for (j = 0; j < cols_.size() && (cols_[j].key != k || cols_[j].width != width); ++j) {
      }
      if (j == cols_.size()) {
        Column c;
        c.key = std::string(k);
        c.width = width;
        if (width > 0) {
          c.values.assign(n_ * width, std::numeric_limits<double>::quiet_NaN());
        } else {
          c.text_index.assign(n_, 0);
          c.distinct.assign(1, std::string());
        }
        cols_.push_back(std::move(c));
      }
    }
    next_ = j + 1;
    return cols_[j];
  }
  std::size_t n_, i_ = 0, next_ = 0;
  std::vector<Column> cols_;
};

py::array_t<double> array_of(const std::vector<double>& v, std::size_t n, int width) {
  py::array_t<double> a = pooled_array(n, width);
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

/// A text column as (distinct values, (N,) index into them): Python turns it into one str array
/// by indexing (python/sailforce/_results.py), converting each distinct text once.
py::tuple text_column(const std::vector<std::uint32_t>& index, const std::vector<std::string>& distinct) {
  py::array_t<std::uint32_t> idx(static_cast<py::ssize_t>(index.size()));
  std::copy(index.begin(), index.end(), idx.mutable_data());
  return py::make_tuple(py::cast(distinct), idx);
}

void require_shape(const Array& a, std::size_t n, bool vec, const char* name) {
  const bool ok = vec ? (a.ndim() == 2 && a.shape(0) == static_cast<py::ssize_t>(n) && a.shape(1) == 3)
                      : (a.ndim() == 1 && a.shape(0) == static_cast<py::ssize_t>(n));
  if (!ok) throw py::value_error(std::string(name) + " must have shape (" + std::to_string(n) + (vec ? ", 3)" : ",)"));
}

struct States {
  std::size_t n;
  const double *t, *r, *v, *n_hat;  // (N,), (N, 3), (N, 3), (N, 3) or null
};

struct Outputs {
  double *normal, *sun_fraction;
  bool* sunlit;
  const std::vector<double*>& acc;  // per model, (N, 3)
};

[[noreturn]] void model_failed(const host::ForceTerm& f, std::size_t i, const char* what) {
  throw std::runtime_error("model \"" + f.model + "\" (plugin " + f.plugin + ") threw " +
                           (what ? std::string("at state ") + std::to_string(i) + ": " + what
                                 : "an unknown exception at state " + std::to_string(i)));
}

/// The per-state loop, one instance with the normals given (the law replaced, each checked as it
/// is read) and one with the scenario's law: no branch on that inside the loop.
template <bool kNormalGiven>
void evaluate_states(const host::Dynamics& dyn, const std::vector<host::ForceTerm>& forces, const States& in,
                     bool diagnostics, const std::vector<std::unique_ptr<ColumnSink>>& sinks, const Outputs& out) {
  // The shadow and the normal are returned: always filled. A given n̂ replaces the law.
  auto bits = static_cast<std::uint32_t>(dyn.needs() | EvalNeeds::kSunlit | EvalNeeds::kSunFraction);
  const auto attitude_bits = static_cast<std::uint32_t>(EvalNeeds::kAttitude | EvalNeeds::kSailNormal);
  bits = kNormalGiven ? bits & ~attitude_bits : bits | static_cast<std::uint32_t>(EvalNeeds::kSailNormal);
  const auto needs = static_cast<EvalNeeds>(bits);
  const std::size_t m = forces.size();
  for (std::size_t i = 0; i < in.n; ++i) {
    const double* r = in.r + 3 * i;
    const double* v = in.v + 3 * i;
    EvalContext ctx = dyn.context(in.t[i], host::State{r[0], r[1], r[2], v[0], v[1], v[2]}, needs);
    if constexpr (kNormalGiven) {
      // |n| within 1e-6 of 1, compared as |n|² (no square root per state).
      const Eigen::Vector3d nh(in.n_hat[3 * i], in.n_hat[3 * i + 1], in.n_hat[3 * i + 2]);
      const double n2 = nh.squaredNorm();
      if (!(n2 > (1.0 - 1e-6) * (1.0 - 1e-6) && n2 < (1.0 + 1e-6) * (1.0 + 1e-6)))
        throw py::value_error("n_hat_gcrf must hold unit vectors (|n| = 1 within 1e-6)");
      // Models see the attitude only through n̂ (every shipped sail is axisymmetric).
      ctx.rot_gcrf_from_body = steering::rotation_about_normal(nh);
    } else {
      const Eigen::Vector3d nn = ctx.n_hat_gcrf();
      out.normal[3 * i] = nn.x(), out.normal[3 * i + 1] = nn.y(), out.normal[3 * i + 2] = nn.z();
    }
    out.sun_fraction[i] = ctx.sun_fraction;
    out.sunlit[i] = ctx.sunlit;
    for (std::size_t k = 0; k < m; ++k) {
      const host::ForceTerm& f = forces[k];
      try {  // as sailprop eval: name the faulty model; a non-std exception must not abort
        const Eigen::Vector3d a = f.instance->acceleration_gcrf_mps2(ctx);
        double* acc = out.acc[k] + 3 * i;
        acc[0] = a.x(), acc[1] = a.y(), acc[2] = a.z();
        if (diagnostics) {
          sinks[k]->at(i);
          f.instance->diagnostics(ctx, *sinks[k]);
        }
      } catch (const std::exception& e) {
        model_failed(f, i, e.what());
      } catch (...) {
        model_failed(f, i, nullptr);
      }
    }
  }
}

}  // namespace

py::dict evaluate(PyScenario& s, const Array& t_s, const Array& r_m, const std::optional<Array>& n_hat,
                  const Array& v_mps, bool diagnostics, const SearchDirs& dirs) {
  if (t_s.ndim() != 1) throw py::value_error("t_s must have shape (N,)");
  const std::size_t n = static_cast<std::size_t>(t_s.shape(0));
  require_shape(r_m, n, true, "r_gcrf_m");
  require_shape(v_mps, n, true, "v_gcrf_mps");
  if (n_hat) require_shape(*n_hat, n, true, "n_hat_gcrf");
  const double* t = t_s.data();
  const double* r = r_m.data();
  const double* v = v_mps.data();
  const double* nh = n_hat ? n_hat->data() : nullptr;

  // The Sun table starts one day before the epoch and is laid out from there
  // whatever its length (environment.cpp): a state gets the same Sun in any
  // batch, and at t = 0 the same as `sailprop eval`. Its end must cover the
  // latest state.
  double t_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(t[i]) || t[i] < -86400.0)
      throw py::value_error("t_s must be finite and >= -86400 (seconds from the scenario epoch)");
    t_max = std::max(t_max, t[i]);
  }
  const auto models = composed_for(s, dirs);
  const host::Scenario& sc = *s.sc;
  const std::size_t m = models->forces.size();
  std::vector<py::array_t<double>> acc_arrays;
  std::vector<double*> acc;
  for (std::size_t k = 0; k < m; ++k) {
    acc_arrays.push_back(pooled_array(n, 3));
    acc.push_back(acc_arrays.back().mutable_data());
  }
  // Filled below with the GIL released: the results go straight into numpy's memory.
  py::array_t<double> normal_array = pooled_array(n, 3), sun_fraction_array = pooled_array(n, 1);
  py::array_t<bool> sunlit_array(static_cast<py::ssize_t>(n));
  Outputs out{normal_array.mutable_data(), sun_fraction_array.mutable_data(), sunlit_array.mutable_data(), acc};
  std::vector<std::unique_ptr<ColumnSink>> sinks;  // sinks are not copyable (DiagnosticSink)
  for (std::size_t k = 0; k < m; ++k) sinks.push_back(std::make_unique<ColumnSink>(n));
  // As a run's Dynamics: the Sun table from a day before the epoch to a day past the latest state
  // (its nodes sit at the same epochs whatever its length: a state gets the same Sun in any batch).
  PyScenario::Context& cached = s.contexts[dirs.key()];
  if (!cached.dynamics || t_max > cached.span_s) {
    cached.span_s = std::max({t_max, 2.0 * cached.span_s, sc.propagation.duration_s, 3600.0});
    py::gil_scoped_release nogil;
    cached.dynamics = std::make_shared<host::Dynamics>(models->forces, *models->law, sc.environment, sc.t0_tt_s,
                                                       sc.tt_minus_utc_s, cached.span_s);
  }
  const std::shared_ptr<const host::Dynamics> held = cached.dynamics;
  {
    py::gil_scoped_release nogil;
    const States in{n, t, r, v, nh};
    if (nh) {
      evaluate_states<true>(*held, models->forces, in, diagnostics, sinks, out);
      // Column 2 of the frame is n̂ as given, bit for bit: the normals returned are the input's.
      std::copy(nh, nh + 3 * n, out.normal);
    } else {
      evaluate_states<false>(*held, models->forces, in, diagnostics, sinks, out);
    }
  }

  py::list per_model;
  for (std::size_t k = 0; k < m; ++k) {
    py::dict diag;
    for (const auto& c : sinks[k]->columns()) {
      if (c.width == 0)
        diag[py::str(c.key)] = text_column(c.text_index, c.distinct);
      else
        diag[py::str(c.key)] = array_of(c.values, n, c.width);
    }
    py::dict d;
    d["model"] = models->forces[k].model;
    d["plugin"] = models->forces[k].plugin;
    d["acceleration_gcrf_mps2"] = acc_arrays[k];
    d["diagnostics"] = diag;
    per_model.append(d);
  }
  py::dict result;
  result["models"] = per_model;
  result["sail_normal_gcrf"] = normal_array;
  result["sun_fraction"] = sun_fraction_array;
  result["sunlit"] = sunlit_array;
  result["attitude_law"] = nh ? std::string("given") : models->law->name();
  return result;
}

}  // namespace sailforce::python
