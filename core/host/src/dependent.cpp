#include <sailforce/host/dependent.hpp>

#include <sailforce/constants.hpp>
#include <sailforce/diagnostics.hpp>
#include <sailforce/steering/attitude.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string_view>

namespace sailforce::host {

namespace {

bool is_prp(const std::string& model) { return model.rfind("prp.", 0) == 0; }

/// The scalars a model reports (DiagnosticSink), by key.
class ScalarSink final : public DiagnosticSink {
 public:
  void scalar(std::string_view key, double value) override { values[std::string(key)] = value; }
  void vector(std::string_view, const Eigen::Vector3d&) override {}
  void text(std::string_view, std::string_view) override {}
  double get(const std::string& key) const {
    const auto it = values.find(key);
    return it == values.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
  }
  std::map<std::string, double> values;
};

double clamped_acos(double c) { return std::acos(std::clamp(c, -1.0, 1.0)); }

}  // namespace

Eigen::Vector3d rtn_components(const Eigen::Vector3d& r, const Eigen::Vector3d& v, const Eigen::Vector3d& a) {
  const Eigen::Vector3d r_hat = r.normalized();
  const Eigen::Vector3d n_hat = r.cross(v).normalized();
  const Eigen::Vector3d t_hat = n_hat.cross(r_hat);
  return {a.dot(r_hat), a.dot(t_hat), a.dot(n_hat)};
}

ConeClock cone_clock_of_normal(const Eigen::Vector3d& n_hat, const Eigen::Vector3d& s_hat, const Eigen::Vector3d& h) {
  // ê1: the reference projected onto the plane ⊥ ŝ, as steering::normal_from_cone_clock builds it.
  const steering::TargetFrame tf = steering::target_frame(s_hat, h);
  const Eigen::Vector3d e2 = s_hat.cross(tf.p_hat);
  return {clamped_acos(n_hat.dot(s_hat)), std::atan2(n_hat.dot(e2), n_hat.dot(tf.p_hat))};
}

std::vector<std::string> dependent_columns(const Dynamics& dyn) {
  std::vector<std::string> c = {"epoch_utc", "t_s"};
  for (const ForceTerm& f : dyn.forces()) {
    const std::string& m = f.model;
    for (const char* s : {".ax_gcrf_mps2", ".ay_gcrf_mps2", ".az_gcrf_mps2", ".a_r_mps2", ".a_t_mps2", ".a_n_mps2"})
      c.push_back(m + s);
    if (is_prp(m))
      for (const char* s : {".flux_albedo_wpm2", ".flux_infrared_wpm2", ".normal_nadir_angle_deg"}) c.push_back(m + s);
  }
  for (const char* s :
       {"sail.nx_gcrf", "sail.ny_gcrf", "sail.nz_gcrf", "sail.cone_deg", "sail.clock_deg", "sun_fraction"})
    c.push_back(s);
  return c;
}

std::vector<double> dependent_values(const Dynamics& dyn, double t_s, const State& x) {
  const EvalContext ctx = dyn.context(t_s, x);  // everything, as for diagnostics
  const Eigen::Vector3d& r = ctx.r_gcrf_m;
  const Eigen::Vector3d& v = ctx.v_gcrf_mps;
  const Eigen::Vector3d n = ctx.n_hat_gcrf();
  std::vector<double> out;
  for (const ForceTerm& f : dyn.forces()) {
    // A model that throws here ends the run like a fault in the right-hand side, named.
    const auto fault = [&](const std::string& what) {
      return ForceEvaluationError(fmt::format("dependent variables: model \"{}\" (plugin {}) at t = {} s: {}", f.model,
                                              f.plugin.empty() ? "?" : f.plugin, t_s, what));
    };
    try {
      const Eigen::Vector3d a = f.instance->acceleration_gcrf_mps2(ctx);
      const Eigen::Vector3d rtn = rtn_components(r, v, a);
      out.insert(out.end(), {a.x(), a.y(), a.z(), rtn.x(), rtn.y(), rtn.z()});
      if (is_prp(f.model)) {
        ScalarSink sink;
        f.instance->diagnostics(ctx, sink);
        out.push_back(sink.get("flux_albedo_wpm2"));
        out.push_back(sink.get("flux_infrared_wpm2"));
        out.push_back(clamped_acos(-n.dot(r.normalized())) * kRadToDeg);  // nadir = −r̂
      }
    } catch (const std::exception& e) {
      throw fault(e.what());
    } catch (...) {
      throw fault("a non-standard exception");
    }
  }
  const ConeClock cc = cone_clock_of_normal(n, ctx.s_hat_gcrf, r.cross(v));
  out.insert(out.end(), {n.x(), n.y(), n.z(), cc.cone_rad * kRadToDeg, cc.clock_rad * kRadToDeg, ctx.sun_fraction});
  return out;
}

DependentRecorder::DependentRecorder(const Dynamics& dyn, double step_s, DependentSamples& out)
    : dyn_(dyn), step_s_(step_s), out_(out) {
  const std::vector<std::string> cols = dependent_columns(dyn);
  out_.columns.assign(cols.begin() + 2, cols.end());  // epoch_utc and t_s are the row's time
}

void DependentRecorder::record(double t_s, const State& x) {
  out_.t_s.push_back(t_s);
  out_.rows.push_back(dependent_values(dyn_, t_s, x));
  last_written_ = t_s;
}

void DependentRecorder::sample(double t_s, const State& x) {
  if (have_last_ && t_s == last_seen_) return;
  have_last_ = true;
  last_seen_ = t_s;
  last_x_ = x;
  const double k = step_s_ > 0.0 ? std::round(t_s / step_s_) : 0.0;
  if (last_written_ < 0.0 || step_s_ <= 0.0 || std::abs(t_s - k * step_s_) <= 1e-6) record(t_s, x);
}

void DependentRecorder::finish() {
  if (have_last_ && last_seen_ != last_written_) record(last_seen_, last_x_);
}

}  // namespace sailforce::host
