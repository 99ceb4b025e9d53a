#include <sailforce/astro/elements.hpp>

#include <sailforce/constants.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace sailforce::astro {
namespace {

std::string fmt(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// The orbit-plane frame of the conventions in elements.hpp.
struct PlaneFrame {
  Eigen::Vector3d h_hat;
  Eigen::Vector3d node_hat;  // N̂ (x̂ when equatorial)
  Eigen::Vector3d p_hat;     // ĥ × N̂
  double inclination_rad;
  double raan_rad;
};

// |r × v| after the checks every element conversion makes (throws naming `caller`).
double checked_angular_momentum(const CartesianState& s, const char* caller, Eigen::Vector3d& h) {
  const Eigen::Vector3d& r = s.r_m;
  const Eigen::Vector3d& v = s.v_mps;
  if (!r.allFinite() || !v.allFinite()) {
    throw std::invalid_argument(std::string(caller) + ": state is not finite");
  }
  const double rn = r.norm();
  if (rn == 0.0) throw std::invalid_argument(std::string(caller) + ": position is zero");
  h = r.cross(v);
  const double hn = h.norm();
  // Relative test: |r × v| against |r||v| catches rectilinear motion at any scale.
  if (!(hn > 1e-14 * rn * v.norm())) {
    throw std::invalid_argument(std::string(caller) + ": rectilinear motion (r × v = 0), the orbit plane is undefined");
  }
  return hn;
}

void check_mu(double mu_m3ps2, const char* caller) {
  if (!(mu_m3ps2 > 0.0) || !std::isfinite(mu_m3ps2)) {
    throw std::invalid_argument(std::string(caller) + ": mu = " + fmt(mu_m3ps2) + " must be > 0");
  }
}

PlaneFrame plane_frame(const CartesianState& s, const char* caller) {
  Eigen::Vector3d h;
  const double hn = checked_angular_momentum(s, caller, h);
  PlaneFrame f;
  f.h_hat = h / hn;
  const double sin_i = std::hypot(f.h_hat.x(), f.h_hat.y());
  f.inclination_rad = std::atan2(sin_i, f.h_hat.z());
  if (sin_i < kEquatorialSinInclination) {
    f.node_hat = Eigen::Vector3d::UnitX();
    f.raan_rad = 0.0;
  } else {
    f.node_hat = Eigen::Vector3d(-f.h_hat.y(), f.h_hat.x(), 0.0) / sin_i;
    f.raan_rad = wrap_two_pi(std::atan2(f.node_hat.y(), f.node_hat.x()));
  }
  // For an equatorial orbit x̂ is (to within sin i) in the plane; re-orthogonalise so P̂ is unit.
  f.node_hat = (f.node_hat - f.node_hat.dot(f.h_hat) * f.h_hat).normalized();
  f.p_hat = f.h_hat.cross(f.node_hat);
  return f;
}

double angle_in_plane(const PlaneFrame& f, const Eigen::Vector3d& w) {
  return wrap_two_pi(std::atan2(w.dot(f.p_hat), w.dot(f.node_hat)));
}

}  // namespace

double wrap_two_pi(double angle_rad) {
  double a = std::fmod(angle_rad, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  // fmod of a tiny negative angle can round back up to exactly 2π.
  if (a >= kTwoPi) a = 0.0;
  return a;
}

CartesianState elements_to_cartesian(const KeplerElements& el, double mu_m3ps2) {
  const double a = el.semi_major_axis_m;
  const double e = el.eccentricity;
  if (!(mu_m3ps2 > 0.0) || !std::isfinite(mu_m3ps2)) {
    throw std::invalid_argument("elements_to_cartesian: mu = " + fmt(mu_m3ps2) + " must be > 0");
  }
  if (!(a > 0.0) || !std::isfinite(a)) {
    throw std::invalid_argument("elements_to_cartesian: semi_major_axis_m = " + fmt(a) +
                                " must be finite and > 0 (elliptic orbits only)");
  }
  if (!(e >= 0.0 && e < 1.0)) {
    throw std::invalid_argument("elements_to_cartesian: eccentricity = " + fmt(e) +
                                " must be in [0, 1) (elliptic orbits only)");
  }
  if (!std::isfinite(el.inclination_rad) || !std::isfinite(el.raan_rad) || !std::isfinite(el.arg_perigee_rad) ||
      !std::isfinite(el.true_anomaly_rad)) {
    throw std::invalid_argument("elements_to_cartesian: angles must be finite");
  }
  const double p = a * (1.0 - e * e);
  const double cnu = std::cos(el.true_anomaly_rad);
  const double snu = std::sin(el.true_anomaly_rad);
  const double r = p / (1.0 + e * cnu);
  const double vp = std::sqrt(mu_m3ps2 / p);
  const Eigen::Vector3d r_pf(r * cnu, r * snu, 0.0);
  const Eigen::Vector3d v_pf(-vp * snu, vp * (e + cnu), 0.0);
  const Eigen::Matrix3d rot = (Eigen::AngleAxisd(el.raan_rad, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(el.inclination_rad, Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(el.arg_perigee_rad, Eigen::Vector3d::UnitZ()))
                                  .toRotationMatrix();
  return CartesianState{rot * r_pf, rot * v_pf};
}

double osculating_semi_major_axis_m(const CartesianState& state, double mu_m3ps2) {
  // The checks and messages of cartesian_to_elements (a run's callers see the same errors).
  check_mu(mu_m3ps2, "cartesian_to_elements");
  Eigen::Vector3d h;
  (void)checked_angular_momentum(state, "cartesian_to_elements", h);
  const double rn = state.r_m.norm();
  return 1.0 / (2.0 / rn - state.v_mps.squaredNorm() / mu_m3ps2);
}

KeplerElements cartesian_to_elements(const CartesianState& state, double mu_m3ps2) {
  check_mu(mu_m3ps2, "cartesian_to_elements");
  const PlaneFrame f = plane_frame(state, "cartesian_to_elements");
  const Eigen::Vector3d& r = state.r_m;
  const Eigen::Vector3d& v = state.v_mps;
  const double rn = r.norm();
  const Eigen::Vector3d h = r.cross(v);
  // e = v × h/μ − r̂: better conditioned near e = 0 than ((v² − μ/r) r − (r·v) v)/μ.
  const Eigen::Vector3d e_vec = v.cross(h) / mu_m3ps2 - r / rn;

  KeplerElements el;
  el.semi_major_axis_m = 1.0 / (2.0 / rn - v.squaredNorm() / mu_m3ps2);
  el.eccentricity = e_vec.norm();
  el.inclination_rad = f.inclination_rad;
  el.raan_rad = f.raan_rad;
  const double u = angle_in_plane(f, r);
  if (el.eccentricity < kCircularEccentricity) {
    el.arg_perigee_rad = 0.0;
    el.true_anomaly_rad = u;
  } else {
    el.arg_perigee_rad = angle_in_plane(f, e_vec);
    el.true_anomaly_rad = wrap_two_pi(u - el.arg_perigee_rad);
  }
  return el;
}

double argument_of_latitude_rad(const CartesianState& state) {
  const PlaneFrame f = plane_frame(state, "argument_of_latitude_rad");
  return angle_in_plane(f, state.r_m);
}

}  // namespace sailforce::astro
