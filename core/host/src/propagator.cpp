#include <sailforce/host/propagator.hpp>

#include <sailforce/astro/time.hpp>
#include <sailforce/constants.hpp>
#include <sailforce/host/stepper.hpp>
#include <sailforce/radiation/eclipse_events.hpp>
#include <sailforce/radiation/shadow.hpp>

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

namespace sailforce::host {

std::string_view to_string(RunStatus status) {
  switch (status) {
    case RunStatus::kCompleted:
      return "completed";
    case RunStatus::kImpact:
      return "impact";
    case RunStatus::kMaxSteps:
      return "max_steps";
    case RunStatus::kStepUnderflow:
      return "step_underflow";
    case RunStatus::kInterrupted:
      return "interrupted";
    case RunStatus::kModelError:
      return "model_error";
    case RunStatus::kError:
      return "error";
  }
  return "error";
}

Dynamics::Dynamics(const std::vector<ForceTerm>& forces, const AttitudeLaw& law, const EnvironmentSettings& env,
                   double t0_tt_s, double tt_minus_utc_s, double duration_s)
    : forces_(forces),
      law_(law),
      env_(env),
      t0_tt_s_(t0_tt_s),
      tt_minus_utc_s_(tt_minus_utc_s),
      // Pad the table: adaptive steps overshoot the end by up to one step.
      sun_(env.sun_ephemeris, t0_tt_s - 86400.0, t0_tt_s + duration_s + 86400.0),
      earth_(env.earth_rotation, t0_tt_s, tt_minus_utc_s, t0_tt_s + duration_s),
      impact_radius_m_(kEarthRadius_m) {
  for (const auto& f : forces_) needs_ = needs_ | f.instance->needs();
  try {
    utc_offsets_ = astro::TtUtcOffsets(t0_tt_s - 86400.0, t0_tt_s + duration_s + 86400.0);
  } catch (const std::exception&) {
    // Outside the time scales: every call takes the exact check below, which throws.
  }
}

AttitudeInput Dynamics::attitude_input(double t_s, const State& x) const {
  const double t_tt_s = t0_tt_s_ + t_s;
  const Eigen::Vector3d r{x[0], x[1], x[2]};
  const Eigen::Vector3d s_hat = (r - sun_.position_gcrf_m(t_tt_s)).normalized();
  return AttitudeInput{t_tt_s, r, {x[3], x[4], x[5]}, s_hat, frozen_branch_};
}

[[gnu::always_inline]] inline EvalContext Dynamics::make_context(double t_s, const State& x, EvalNeeds needs) const {
  EvalContext ctx;
  ctx.t_tt_s = t0_tt_s_ + t_s;
  ctx.t_utc_s = ctx.t_tt_s - tt_minus_utc_s_;
  // Epochs outside the tabulated arc (leap-second days, pre-1972, past 2100) go through the exact
  // conversion, which throws outside UTC 1960–2100: a run there stops with an "error" status.
  if (utc_offsets_.offset_s_or_negative(ctx.t_tt_s) < 0.0) (void)astro::tt_minus_utc_s(ctx.t_tt_s);
  ctx.r_gcrf_m = {x[0], x[1], x[2]};
  ctx.v_gcrf_mps = {x[3], x[4], x[5]};
  const bool shadow = needs_any(needs, EvalNeeds::kSunlit | EvalNeeds::kSunFraction | EvalNeeds::kShadowFactor);
  const bool frame = needs_any(needs, EvalNeeds::kAttitude);
  const bool normal_only = !frame && needs_any(needs, EvalNeeds::kSailNormal);
  // The Sun once per call: the attitude law, the shadow and the models share ŝ, and the shadow
  // r − r_sun and its length (ŝ as normalized() gives it, the same bits).
  Eigen::Vector3d sun_to_sail = Eigen::Vector3d::Zero();
  double sun_distance_m = 0.0;
  if (frame || normal_only || shadow || needs_any(needs, EvalNeeds::kSun)) {
    ctx.r_sun_gcrf_m = sun_.position_gcrf_m(ctx.t_tt_s);
    sun_to_sail = ctx.r_gcrf_m - ctx.r_sun_gcrf_m;
    sun_distance_m = sun_to_sail.norm();
    ctx.s_hat_gcrf = sun_distance_m > 0.0 ? Eigen::Vector3d(sun_to_sail / sun_distance_m) : sun_to_sail;
  }
  if (needs_any(needs, EvalNeeds::kEarthRotation))
    ctx.rot_itrf_from_gcrf = earth_.rot_itrf_from_gcrf(ctx.t_tt_s);
  else if (needs_any(needs, EvalNeeds::kEarthPole))
    ctx.rot_itrf_from_gcrf = earth_.pole_frame();
  if (shadow && env_.shadow == Shadow::kConicalHard && frozen_sunlit_ >= 0 &&
      !needs_any(needs, EvalNeeds::kSunFraction)) {
    // Shadow events hold the hard shadow's `sunlit` over the segment: the cone geometry would
    // only give sun_fraction, which no model asked for (≈ 100 instructions per call in sweeps).
    ctx.sunlit = frozen_sunlit_ == 1;
    ctx.shadow_factor = ctx.sunlit ? 1.0 : 0.0;
  } else if (shadow && env_.shadow != Shadow::kNone) {
    const radiation::ShadowSample sh =
        radiation::conical_shadow_sample(ctx.r_gcrf_m, ctx.r_sun_gcrf_m, sun_to_sail, sun_distance_m);
    ctx.sunlit = frozen_sunlit_ >= 0 ? frozen_sunlit_ == 1 : sh.sunlit;
    ctx.sun_fraction = sh.sun_fraction;
    // The one shadow factor the models apply: the hard shadow follows `sunlit` (held per segment
    // with shadow events), the conical one the visible fraction of the disk.
    ctx.shadow_factor = env_.shadow == Shadow::kConicalHard ? (ctx.sunlit ? 1.0 : 0.0) : sh.sun_fraction;
  }
  if (frame) {
    ctx.rot_gcrf_from_body =
        law_.rot_gcrf_from_body({ctx.t_tt_s, ctx.r_gcrf_m, ctx.v_gcrf_mps, ctx.s_hat_gcrf, frozen_branch_});
  } else if (normal_only) {
    // The law's normal without its body x and y axes (≈ 110 instructions less per call); columns
    // 0 and 1 keep the identity's, as any member no model asked for keeps its default.
    ctx.rot_gcrf_from_body.col(2) =
        law_.normal_gcrf({ctx.t_tt_s, ctx.r_gcrf_m, ctx.v_gcrf_mps, ctx.s_hat_gcrf, frozen_branch_});
  }
  return ctx;
}

EvalContext Dynamics::context(double t_s, const State& x, EvalNeeds needs) const { return make_context(t_s, x, needs); }

namespace {
std::string describe_state(double t_tt_s, const State& x) {
  std::ostringstream os;
  os.precision(10);
  os << "epoch ";
  try {
    os << astro::tt_seconds_to_utc_iso(t_tt_s, 3) << " (";
  } catch (const std::exception&) {
    os << "(outside 1960-2100, ";
  }
  os << "t = " << t_tt_s << " s TT from J2000), r = [" << x[0] << ", " << x[1] << ", " << x[2]
     << "] m (|r| = " << std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) << " m), v = [" << x[3] << ", " << x[4]
     << ", " << x[5] << "] m/s";
  return os.str();
}

std::string describe_vector(const Eigen::Vector3d& a) {
  std::ostringstream os;
  os.precision(10);
  os << "[" << a.x() << ", " << a.y() << ", " << a.z() << "] m/s^2";
  return os.str();
}
}  // namespace

void Dynamics::operator()(const State& x, State& dxdt, double t_s) const {
  // Impact before forces: no model is ever asked for an acceleration below the impact radius.
  const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  if (r < impact_radius_m_)
    throw BelowImpactRadius("state below the impact radius at " + describe_state(t0_tt_s_ + t_s, x));
  const EvalContext ctx = make_context(t_s, x, needs_);
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  for (const auto& f : forces_) {
    Eigen::Vector3d af;
    try {
      af = f.instance->acceleration_gcrf_mps2(ctx);
    } catch (const std::exception& e) {
      throw ForceEvaluationError("model \"" + f.model + "\" (plugin " + f.plugin + ") threw: " + e.what() + " at " +
                                 describe_state(ctx.t_tt_s, x));
    } catch (...) {
      throw ForceEvaluationError("model \"" + f.model + "\" (plugin " + f.plugin + ") threw an unknown exception at " +
                                 describe_state(ctx.t_tt_s, x));
    }
    if (!af.allFinite())
      throw ForceEvaluationError("model \"" + f.model + "\" (plugin " + f.plugin +
                                 ") returned a non-finite acceleration " + describe_vector(af) + " at " +
                                 describe_state(ctx.t_tt_s, x));
    a += af;
  }
  dxdt = {x[3], x[4], x[5], a.x(), a.y(), a.z()};
}

Eigen::Vector3d Dynamics::sun_gcrf_m(double t_s) const { return sun_.position_gcrf_m(t0_tt_s_ + t_s); }

double Dynamics::shadow_function(double t_s, const State& x) const {
  const Eigen::Vector3d r{x[0], x[1], x[2]};
  return radiation::shadow_event_function(r, sun_.position_gcrf_m(t0_tt_s_ + t_s));
}

double Dynamics::switching_function(double t_s, const State& x, int k) const {
  return law_.switching_function(attitude_input(t_s, x), k);
}

int Dynamics::law_switch_count() const { return std::clamp(law_.switch_count(), 0, kMaxLawSwitches); }

namespace {

/// Root of g on [a, b] (g(a), g(b) of opposite sign) by the Illinois method; returns the end of
/// the final bracket on the far side of the crossing, so the new mode holds at the returned t.
template <class G>
double locate_crossing(G&& g, double a, double b, double ga, double gb) {
  for (int it = 0; it < 100 && (b - a) > 1e-9; ++it) {
    const double c = (a * gb - b * ga) / (gb - ga);
    const double m = (c <= a || c >= b) ? 0.5 * (a + b) : c;
    const double gm = g(m);
    if ((gm > 0) == (gb > 0)) {
      b = m;
      gb = gm;
      ga *= 0.5;
    } else {
      a = m;
      ga = gm;
      gb *= 0.5;
    }
  }
  return b;
}

}  // namespace

PropagationResult propagate(Dynamics& dyn, const State& x0, const PropagationSettings& s,
                            const OutputCallback& on_output, const std::atomic<bool>* stop) {
  PropagationResult res;
  const auto wall0 = std::chrono::steady_clock::now();
  long long evals = 0;
  const std::function<void(const State&, State&, double)> sys = [&](const State& x, State& dxdt, double t) {
    ++evals;
    dyn(x, dxdt, t);
  };
  const std::unique_ptr<Stepper> st = make_stepper(s.integrator, {s.abs_tol, s.rel_tol});

  const double t_end = s.duration_s;
  const double r_min = kEarthRadius_m + s.min_altitude_m;
  dyn.set_impact_radius(r_min);
  auto radius = [](const State& x) { return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]); };
  const bool shadow_events = s.shadow_events && dyn.shadow_enabled();
  const int switches = s.switch_events ? dyn.law_switch_count() : 0;
  auto sign_of = [](double g) { return g > 0.0 ? 1 : -1; };
  // Every switch frozen from the state, in order (a later switch may depend on an earlier one's
  // branch: inclination-change's feathering threshold on the sign of its target), except `keep`.
  auto freeze_switches = [&](double at_t, const State& xs, int keep) {
    for (int k = 0; k < switches; ++k)
      if (k != keep) dyn.freeze_branch(k, sign_of(dyn.switching_function(at_t, xs, k)));
  };

  State x = x0;
  double t = 0.0;
  if (shadow_events) dyn.freeze_sunlit(dyn.shadow_function(0.0, x0) > 0.0 ? 1 : 0);
  freeze_switches(0.0, x0, -1);
  long long next_out = 1;
  // Impact approach: a step whose stages reach below r_min is dropped (the RHS refuses to call the
  // models there) and retried from the last accepted state with half the length, until the
  // length is below the time tolerance of the event location (as locate_crossing's); the last
  // accepted state is then the impact, within that time of the crossing. Steps shorter than
  // min_step_s are on purpose then, not an underflow.
  bool approaching = false;
  int approach_attempts = 0;
  constexpr int kMaxApproachAttempts = 4000;  // ~40 halvings, a few attempts each: far above need
  const auto impact_message = [&](double at_t) {
    return "altitude fell below " + std::to_string(s.min_altitude_m / 1000.0) + " km at t = " + std::to_string(at_t) +
           " s";
  };
  auto output_time = [&](long long k) { return static_cast<double>(k) * s.output_step_s; };
  try {
    if (on_output) on_output(0.0, x0);
    if (radius(x0) < r_min) {
      res.status = RunStatus::kImpact;
      res.message = "initial position is below the minimum altitude";
      res.x_end = x0;
      return res;
    }
    st->initialize(x0, 0.0, std::min(s.initial_step_s, t_end));
    bool done = false;
    while (!done) {
      if (stop && stop->load(std::memory_order_relaxed)) {
        res.status = RunStatus::kInterrupted;
        res.message = "stopped by request";
        break;
      }
      if (res.steps >= s.max_steps) {
        res.status = RunStatus::kMaxSteps;
        res.message = "too many steps (" + std::to_string(s.max_steps) + ") before t = " + std::to_string(t_end) + " s";
        break;
      }
      const double t_prev = st->current_time();
      const State x_prev = st->current_state();
      const double h_try = std::abs(st->current_dt());
      bool stepped = false;
      try {
        stepped = st->do_step(sys, approaching ? 0.0 : s.min_step_s);
      } catch (const BelowImpactRadius&) {
        const double h = 0.5 * h_try;
        const double h_tol = std::max(1e-9, 8.0 * std::numeric_limits<double>::epsilon() * std::abs(t_prev));
        if (h < h_tol || ++approach_attempts > kMaxApproachAttempts) {
          ++res.events;
          t = t_prev;
          x = x_prev;
          res.status = RunStatus::kImpact;
          res.message = impact_message(t);
          if (on_output) on_output(t, x);
          break;
        }
        approaching = true;
        st->initialize(x_prev, t_prev, h);
        continue;
      }
      if (!stepped) {
        res.status = RunStatus::kStepUnderflow;
        res.message =
            "step size fell below " + std::to_string(s.min_step_s) + " s at t = " + std::to_string(t_prev) + " s";
        t = t_prev;
        x = x_prev;
        break;
      }
      ++res.steps;
      double t_new = st->current_time();
      State x_new = st->current_state();
      if (approaching && t_new - t_prev >= s.min_step_s) {  // steps grew back: the orbit passed by
        approaching = false;
        approach_attempts = 0;
      }
      // Earliest event in (t_prev, t_new]: impact, shadow boundary, law switch.
      double t_event = t_new + 1.0;
      int event_kind = 0;              // 1 impact, 2 shadow, 3 + k switch k
      bool event_to_positive = false;  // the side the event crosses into (g > 0 after it)
      auto interp = [&](double tt) {
        State xi;
        st->calc_state(tt, xi);
        return xi;
      };
      // `frozen`: the side (±1) the segment runs on, 0 for none. A segment starts at the last
      // event, a re-stepped state 1e-9 s past its root, where g may still read the old side by
      // rounding: g is then taken a millisecond later (clearly on the new side of a simple root)
      // as the bracket's start, so that neither a spurious event restarts the segment nor a
      // crossing back within this step (a grazing penumbra shorter than a step) goes unseen.
      // `reach()`: how far g can move over the step (a rate bound × its length), or 0 for no
      // bound; asked only when the step ends on its start's side. If g came within reach of zero
      // there, g is sampled every ≤ 5 s along the interpolant, so that a dip through zero and back
      // inside the step (a grazing penumbra shorter than a step) is bracketed like any crossing.
      auto consider = [&](int kind, auto g, int frozen, auto reach) {
        double ta = t_prev, ga = g(t_prev, x_prev);
        double gb = g(t_new, x_new);
        double tb = t_new;
        if (frozen != 0 && (ga > 0.0) != (frozen > 0)) {
          ta = t_prev + std::min(1e-3, 0.5 * (t_new - t_prev));
          ga = g(ta, interp(ta));
          if ((ga > 0.0) != (frozen > 0)) {  // not the segment's side even then: switch at once
            if (ta < t_event) {
              t_event = ta;
              event_kind = kind;
              event_to_positive = ga > 0.0;
            }
            return;
          }
        }
        if ((ga > 0.0) == (gb > 0.0)) {
          if (!(std::min(std::abs(ga), std::abs(gb)) <= reach())) return;
          const int pieces = std::max(2, static_cast<int>(std::ceil((t_new - ta) / 5.0)));
          bool found = false;
          for (int k = 1; k < pieces && !found; ++k) {
            const double tk = ta + (t_new - ta) * k / pieces;
            const double gk = g(tk, interp(tk));
            if ((gk > 0.0) != (ga > 0.0)) {
              tb = tk;
              gb = gk;
              found = true;
            } else {
              ta = tk;
              ga = gk;
            }
          }
          if (!found) return;
        }
        const double tc = locate_crossing([&](double tt) { return g(tt, interp(tt)); }, ta, tb, ga, gb);
        if (tc < t_event) {
          t_event = tc;
          event_kind = kind;
          event_to_positive = gb > 0.0;
        }
      };
      const auto no_bound = [] { return 0.0; };
      consider(
          1, [&](double, const State& xs) { return radius(xs) - r_min; }, 0, no_bound);
      if (shadow_events) {
        // The bound is that of the cubic Hermite path through the step's ends; the stepper's own
        // interpolant is closer to the orbit than that, so a margin of 1.5 covers it.
        const auto reach = [&] {
          const Eigen::Vector3d r0{x_prev[0], x_prev[1], x_prev[2]}, v0{x_prev[3], x_prev[4], x_prev[5]};
          const Eigen::Vector3d r1{x_new[0], x_new[1], x_new[2]}, v1{x_new[3], x_new[4], x_new[5]};
          const double h = t_new - t_prev;
          return 1.5 * radiation::shadow_event_rate_bound_radps(h, r0, v0, r1, v1, dyn.sun_gcrf_m(t_prev).norm()) * h +
                 1e-12;
        };
        consider(
            2, [&](double tt, const State& xs) { return dyn.shadow_function(tt, xs); },
            dyn.frozen_sunlit() == 1 ? 1 : -1, reach);
      }
      for (int k = 0; k < switches; ++k)
        consider(
            3 + k, [&](double tt, const State& xs) { return dyn.switching_function(tt, xs, k); }, dyn.frozen_branch(k),
            no_bound);
      const double t_stop = std::min({t_end, t_event});
      if (s.output_step_s > 0.0) {
        while (next_out * s.output_step_s < t_stop - 1e-9 * s.output_step_s && output_time(next_out) <= t_new) {
          if (on_output) on_output(output_time(next_out), interp(output_time(next_out)));
          ++next_out;
        }
      } else if (t_new < t_stop && on_output) {
        on_output(t_new, x_new);
      }
      if (t_end <= t_event && t_new >= t_end) {
        t = t_end;
        if (t_new == t_end)
          x = x_new;
        else
          st->exact_state(sys, t_end, x);
        if (on_output) on_output(t, x);
        done = true;
        break;
      }
      if (event_kind != 0) {
        ++res.events;
        t = t_event;
        if (event_kind == 1) {
          // t_event is just past the crossing (below r_min), where the RHS may refuse to call the
          // models: then the interpolant of the accepted step gives the state there.
          try {
            st->exact_state(sys, t_event, x);
          } catch (const BelowImpactRadius&) {
            st->calc_state(t_event, x);
          }
          res.status = RunStatus::kImpact;
          res.message = impact_message(t);
          if (on_output) on_output(t, x);
          break;
        }
        st->exact_state(sys, t_event, x);
        // The crossed function's new side is the one the bracket ended on: re-evaluated at the
        // re-stepped state, 1e-9 s past the root, it can still read the old side by rounding
        // (the segment would then run frozen on the wrong side until a spurious event).
        if (event_kind == 2) dyn.freeze_sunlit(event_to_positive ? 1 : 0);
        if (event_kind >= 3) {
          dyn.freeze_branch(event_kind - 3, event_to_positive ? 1 : -1);
          freeze_switches(t, x, event_kind - 3);
        }
        st->initialize(x, t, std::max(st->current_dt(), 1.0));
      } else {
        t = t_new;
        x = x_new;
      }
    }
  } catch (const BelowImpactRadius&) {
    // Reached below r_min outside a step (an event restart): the last accepted state is the impact.
    ++res.events;
    res.status = RunStatus::kImpact;
    res.message = impact_message(t);
  } catch (const ForceEvaluationError& e) {
    res.status = RunStatus::kModelError;
    res.message = e.what();
  } catch (const std::exception& e) {
    // Not a model: the environment (time scales, Earth rotation), the attitude law or the
    // output callback. Still a status, never an escape that would lose the partial result.
    res.status = RunStatus::kError;
    res.message = std::string(e.what()) + " (after t = " + std::to_string(t) + " s)";
  }
  res.t_end_s = t;
  res.x_end = x;
  res.evaluations = evals;
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

}  // namespace sailforce::host
