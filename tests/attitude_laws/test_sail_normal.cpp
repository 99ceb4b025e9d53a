// AttitudeLaw::normal_gcrf(), the normal-only path the host takes when the composed models read
// only n̂ (EvalNeeds::kSailNormal): for every shipped law, at random states, it equals column 2 of
// the full body frame rot_gcrf_from_body() bit for bit, so a run gets the same accelerations
// whichever of the two the host calls. The laws are created through the shipped plugin.
#include <sailforce/host/attitude.hpp>
#include <sailforce/host/registry.hpp>

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using sailforce::ConfigNode;
using sailforce::ConfigView;

constexpr double kT0 = 1000.0;     // the laws' epoch [s TT]
constexpr double kSpan = 86400.0;  // the run the laws are created for [s]

sailforce::host::LawPtr make_law(ConfigNode& cfg) {
  static sailforce::host::PluginRegistry reg;
  if (!reg.has_law("orbit-raising")) reg.load_file(SAILFORCE_ATTITUDE_LAWS_PLUGIN);
  sailforce::LawContext ctx;
  ctx.t0_tt_s = kT0;
  ctx.duration_s = kSpan;
  const ConfigView view(&cfg, "attitude");
  return reg.create_law(view.text("law"), view, ctx);
}

std::string table_file(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("sailforce_normal_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p.string();
}

/// One [attitude] table per shipped law and variant.
std::vector<ConfigNode> law_tables() {
  std::vector<ConfigNode> out;
  const auto add = [&](std::initializer_list<std::pair<const char*, ConfigNode>> keys) {
    ConfigNode t = ConfigNode::table();
    for (const auto& [k, v] : keys) t.set(k, v);
    out.push_back(std::move(t));
  };
  const auto s = [](const char* v) { return ConfigNode::string(v); };
  ConfigNode normal = ConfigNode::array();
  for (double c : {0.3, -0.5, 0.8}) normal.push_back(ConfigNode::number(c));
  add({{"law", s("fixed-inertial")}, {"normal", normal}});
  add({{"law", s("sun-pointing")}});
  add({{"law", s("fixed-pitch")}, {"cone_deg", ConfigNode::number(35)}, {"clock_deg", ConfigNode::number(-120)}});
  add({{"law", s("orbit-raising")}});
  add({{"law", s("orbit-raising")}, {"optimizer", s("ideal")}});
  add({{"law", s("inclination-change")}});
  add({{"law", s("inclination-change")}, {"direction", s("decrease")}, {"optimizer", s("ideal")}});
  add({{"law", s("table")},
       {"file",
        ConfigNode::string(table_file("cone.csv", "t_s,cone_deg,clock_deg\n0,10,0\n40000,60,200\n90000,5,-30\n"))}});
  add({{"law", s("table")},
       {"file", ConfigNode::string(table_file("normal.csv", "t_s,nx,ny,nz\n0,1,2,2\n50000,-1,0.5,3\n90000,0,1,0\n"))},
       {"interpolation", s("previous")}});
  return out;
}

TEST(SailNormal, EqualsColumnTwoOfTheFrameForEveryShippedLaw) {
  std::mt19937_64 rng(20261217);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> radius(6.6e6, 4.2e7), speed(1e3, 1e4), t(0.0, kSpan);
  const auto unit = [&] { return Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized(); };
  for (ConfigNode& cfg : law_tables()) {
    const sailforce::host::LawPtr law = make_law(cfg);
    for (int i = 0; i < 4000; ++i) {
      sailforce::host::AttitudeInput in;
      in.t_tt_s = kT0 + t(rng);
      in.r_gcrf_m = radius(rng) * unit();
      in.v_gcrf_mps = speed(rng) * unit();
      // Three states in sixteen have the Sun along ±v̂ or r̂: the laws' degenerate branches.
      const int k = i % 16;
      in.s_hat_gcrf = k == 0   ? Eigen::Vector3d(in.v_gcrf_mps.normalized())
                      : k == 4 ? Eigen::Vector3d(-in.v_gcrf_mps.normalized())
                      : k == 8 ? Eigen::Vector3d(in.r_gcrf_m.normalized())
                               : unit();
      for (int k = 0; k < law->switch_count(); ++k) in.branch[static_cast<std::size_t>(k)] = (i + k) % 3 - 1;
      const Eigen::Matrix3d frame = law->rot_gcrf_from_body(in);
      const Eigen::Vector3d n = law->normal_gcrf(in);
      ASSERT_EQ(n.x(), frame(0, 2)) << law->name() << " state " << i;
      ASSERT_EQ(n.y(), frame(1, 2)) << law->name() << " state " << i;
      ASSERT_EQ(n.z(), frame(2, 2)) << law->name() << " state " << i;
      ASSERT_NEAR(n.norm(), 1.0, 1e-14) << law->name() << " state " << i;
    }
  }
}

/// A law that overrides only the frame: the default normal_gcrf() is its third column.
class FrameOnly final : public sailforce::AttitudeLaw {
 public:
  Eigen::Matrix3d rot_gcrf_from_body(const sailforce::AttitudeInput& in) const override {
    const Eigen::Vector3d z = in.s_hat_gcrf, x = z.unitOrthogonal();
    Eigen::Matrix3d m;
    m << x, z.cross(x), z;
    return m;
  }
  std::string name() const override { return "frame-only"; }
};

TEST(SailNormal, TheDefaultIsTheFramesThirdColumn) {
  FrameOnly law;
  sailforce::AttitudeInput in;
  in.s_hat_gcrf = Eigen::Vector3d(0.48, -0.6, 0.64);
  EXPECT_EQ(law.normal_gcrf(in), Eigen::Vector3d(0.48, -0.6, 0.64));
}

}  // namespace
