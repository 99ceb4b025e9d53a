// Well-formed plugins with attitude laws and no force model, for the loader's law tests:
//   (default)   test.cone, a fixed cone angle from the Sun line about the orbit normal, and
//               test.sun, n̂ = ŝ
//   LAW_CLASH   test.cone again, from a second file in the same directory
#include <sailforce/plugin.hpp>

#include <Eigen/Geometry>

#include <cmath>

namespace {
using namespace sailforce;

// n̂ = cos(cone) ŝ + sin(cone) ĥ⊥, ĥ⊥ the orbit normal's part ⊥ ŝ; the body x axis along ŝ × n̂.
class Cone final : public AttitudeLaw {
 public:
  Cone(const ConfigView& cfg, const LawContext&) {
    cfg.allow_only({"law", "cone_deg"});
    cone_rad_ = cfg.number_or("cone_deg", 30.0) * 3.14159265358979323846 / 180.0;
  }
  Eigen::Matrix3d rot_gcrf_from_body(const AttitudeInput& in) const override {
    const Eigen::Vector3d h = in.r_gcrf_m.cross(in.v_gcrf_mps);
    const Eigen::Vector3d p = (h - h.dot(in.s_hat_gcrf) * in.s_hat_gcrf).normalized();
    const Eigen::Vector3d n = std::cos(cone_rad_) * in.s_hat_gcrf + std::sin(cone_rad_) * p;
    Eigen::Matrix3d rot;
    rot.col(2) = n;
    rot.col(0) = in.s_hat_gcrf.cross(n).normalized();
    rot.col(1) = n.cross(rot.col(0));
    return rot;
  }
  std::string name() const override { return "test.cone"; }

 private:
  double cone_rad_ = 0.0;
};

#ifndef LAW_CLASH
class Sun final : public AttitudeLaw {
 public:
  Sun(const ConfigView&, const LawContext&) {}
  Eigen::Matrix3d rot_gcrf_from_body(const AttitudeInput& in) const override {
    Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();
    rot.col(2) = in.s_hat_gcrf;
    return rot;
  }
  std::string name() const override { return "test.sun"; }
};
#endif

}  // namespace

#ifdef LAW_CLASH
SAILFORCE_FORCE_PLUGIN("test_law_clash", "0.0.1", sailforce::law_entry<Cone>("test.cone"))
#else
SAILFORCE_FORCE_PLUGIN("test_laws", "0.0.1", sailforce::law_entry<Cone>("test.cone"),
                       sailforce::law_entry<Sun>("test.sun"))
#endif
