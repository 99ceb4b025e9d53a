// The plugin host against real modules: the shipped gravity plugin and the deliberately broken
// plugins of tests/bad_plugins. Each refusal must name the file, the stage, expected and found,
// and must not stop the other files from loading.
#include <sailforce/plugin_abi.h>
#include <sailforce/host/registry.hpp>

#include <gtest/gtest.h>

#include <dlfcn.h>

#include <cmath>
#include <filesystem>
#include <vector>

namespace fs = std::filesystem;
using sailforce::ConfigError;
using sailforce::ConfigNode;
using sailforce::ConfigView;
using sailforce::PluginContext;
using sailforce::host::LoadEntry;
using sailforce::host::LoadStage;
using sailforce::host::PluginRegistry;
using sailforce::host::SearchPath;

namespace {

const LoadEntry* entry_for(const PluginRegistry& reg, const std::string& stem) {
  for (const auto& e : reg.report())
    if (e.file.filename().string() == "libsailforce_force_" + stem + ".so") return &e;
  return nullptr;
}

bool g_bad_registry_created = false;

PluginRegistry& bad_registry() {
  g_bad_registry_created = true;
  static PluginRegistry reg;
  static bool loaded = false;
  if (!loaded) {
    SearchPath sp;
    sp.dirs = {SAILFORCE_BAD_PLUGIN_DIR};
    reg.load(sp);
    loaded = true;
  }
  return reg;
}

void expect_names_file(const LoadEntry& e) {
  EXPECT_NE(e.message.find(e.file.filename().string()), std::string::npos) << e.message;
}

}  // namespace

TEST(Loader, GravityPluginLoadsFromBuildTreeAndIsFoundByName) {
  PluginRegistry reg;
  SearchPath sp;
  sp.dirs = {SAILFORCE_PLUGIN_BUILD_DIR};
  reg.load(sp);
  ASSERT_TRUE(reg.has_model("gravity"));
  const LoadEntry* e = reg.provider("gravity");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->plugin_name, "gravity");
  EXPECT_FALSE(e->plugin_version.empty());
  ConfigNode cfg = ConfigNode::table();
  cfg.set("model", ConfigNode::string("gravity"));
  auto model = reg.create("gravity", ConfigView(&cfg, "forces[0]"), PluginContext{});
  sailforce::EvalContext ctx;
  ctx.r_gcrf_m = {7.0e6, 0.0, 0.0};
  // Point mass: a = −μ/r² x̂ with μ = 398600.4415 km³/s².
  EXPECT_NEAR(model->acceleration_gcrf_mps2(ctx).x(), -3.986004415e14 / 49.0e12, 1e-12);
}

TEST(Loader, NewerAbiVersionIsRefusedNamingExpectedAndFound) {
  const LoadEntry* e = entry_for(bad_registry(), "test_bad_abi");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->stage, LoadStage::kAbiVersion);
  EXPECT_EQ(e->expected, std::to_string(SAILFORCE_FORCE_PLUGIN_ABI));
  EXPECT_EQ(e->found, std::to_string(SAILFORCE_FORCE_PLUGIN_ABI + 1));
  expect_names_file(*e);
  EXPECT_NE(e->message.find("expected " + e->expected + ", found " + e->found), std::string::npos) << e->message;
}

TEST(Loader, OldAliasOnlyIsRefusedAtEntryPoint) {
  const LoadEntry* e = entry_for(bad_registry(), "test_old_alias");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->stage, LoadStage::kEntryPoint);
  EXPECT_NE(e->found.find("sailforce_force_plugin_v0"), std::string::npos) << e->message;
  EXPECT_NE(e->message.find("built for plugin ABI 0; this sailprop loads ABI " +
                            std::to_string(SAILFORCE_FORCE_PLUGIN_ABI) + ": rebuild it"),
            std::string::npos)
      << e->message;
  expect_names_file(*e);
}

TEST(Loader, Abi1PluginIsRefusedWithWhatToDo) {
  // A real ABI-1 descriptor under its own alias: refused before the host reads the struct.
  const LoadEntry* e = entry_for(bad_registry(), "test_abi1");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->stage, LoadStage::kEntryPoint);
  EXPECT_EQ(e->expected, SAILFORCE_FORCE_PLUGIN_ALIAS_NAME);
  EXPECT_EQ(e->found, "sailforce_force_plugin_v1");
  ASSERT_EQ(SAILFORCE_FORCE_PLUGIN_ABI, 2);
  EXPECT_NE(e->message.find("built for plugin ABI 1; this sailprop loads ABI 2: rebuild it against the current SDK"),
            std::string::npos)
      << e->message;
  expect_names_file(*e);
  EXPECT_FALSE(bad_registry().has_model("test.abi1"));
}

TEST(Loader, MissingEntryPointIsRefused) {
  const LoadEntry* e = entry_for(bad_registry(), "test_no_entry");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->stage, LoadStage::kEntryPoint);
  EXPECT_EQ(e->found, "none");
  EXPECT_NE(e->message.find(SAILFORCE_FORCE_PLUGIN_ALIAS_NAME), std::string::npos) << e->message;
}

TEST(Loader, WrongDescriptorSizeIsRefused) {
  const LoadEntry* e = entry_for(bad_registry(), "test_bad_size");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->stage, LoadStage::kInfoSize);
  EXPECT_EQ(e->expected, std::to_string(sizeof(sailforce_force_plugin_info)));
  EXPECT_EQ(e->found, std::to_string(sizeof(sailforce_force_plugin_info) + 8));
}

TEST(Loader, ForeignBuildIdIsRefusedWithAlignmentHint) {
  const LoadEntry* e = entry_for(bad_registry(), "test_bad_build_id");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->stage, LoadStage::kBuildId);
  EXPECT_EQ(e->expected, sailforce::host::host_build_id());
  EXPECT_NE(e->found.find("align-32"), std::string::npos);
  EXPECT_NE(e->message.find("-mavx"), std::string::npos) << e->message;
  expect_names_file(*e);
}

TEST(Loader, InvalidModelNameIsRefused) {
  const LoadEntry* e = entry_for(bad_registry(), "test_bad_name");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->stage, LoadStage::kModelName);
  EXPECT_NE(e->message.find("Bad Name"), std::string::npos) << e->message;
}

TEST(Loader, UnresolvedSymbolIsRefusedAtOpenWithDlerror) {
  const LoadEntry* e = entry_for(bad_registry(), "test_unresolved");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->stage, LoadStage::kOpen);
  EXPECT_NE(e->message.find("sailforce_test_symbol_that_does_not_exist"), std::string::npos) << e->message;
}

TEST(Loader, TextFileWithPluginNameIsRefusedAtFileCheck) {
  // Refused before dlopen() sees it (tests/loader/test_damaged_plugins.cpp has the other cases).
  const LoadEntry* e = entry_for(bad_registry(), "junk");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->stage, LoadStage::kFileCheck);
  EXPECT_NE(e->message.find("file check: not an ELF file"), std::string::npos) << e->message;
  expect_names_file(*e);
}

TEST(Loader, TwoPluginsClaimingOneNameInOneDirectory) {
  // Files are loaded in name order: test_counter first, then test_zz_duplicate.
  const LoadEntry* first = entry_for(bad_registry(), "test_counter");
  const LoadEntry* second = entry_for(bad_registry(), "test_zz_duplicate");
  ASSERT_NE(first, nullptr);
  ASSERT_NE(second, nullptr);
  EXPECT_EQ(first->stage, LoadStage::kLoaded);
  EXPECT_EQ(second->stage, LoadStage::kDuplicate);
  EXPECT_NE(second->message.find("libsailforce_force_test_counter.so"), std::string::npos) << second->message;
  EXPECT_NE(second->message.find("same search directory"), std::string::npos) << second->message;
  EXPECT_EQ(bad_registry().provider("test.counter")->file, first->file);
}

TEST(Loader, BadFilesDoNotStopTheGoodOnes) {
  const auto& reg = bad_registry();
  EXPECT_TRUE(reg.has_model("test.counter"));
  EXPECT_TRUE(reg.has_model("test.throwing"));
  EXPECT_FALSE(reg.has_model("test.null"));  // every file offering it was refused
  int refused = 0;
  for (const auto& e : reg.report()) refused += e.ok() ? 0 : 1;
  // abi, size, build id, name, old alias, ABI 1, duplicate, law clash, no entry, unresolved, junk
  EXPECT_EQ(refused, 11);
}

TEST(Loader, ThrowingFactoryBecomesConfigErrorNamingPluginAndModel) {
  ConfigNode cfg = ConfigNode::table();
  cfg.set("model", ConfigNode::string("test.throwing"));
  try {
    (void)bad_registry().create("test.throwing", ConfigView(&cfg, "forces[0] (test.throwing)"), PluginContext{});
    FAIL() << "no exception";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("test.throwing"), std::string::npos) << msg;
    EXPECT_NE(msg.find("bad_plugin"), std::string::npos) << msg;
    EXPECT_NE(msg.find("deliberate failure"), std::string::npos) << msg;
  }
}

TEST(Loader, UnknownModelListsAvailableAndNearestSpelling) {
  ConfigNode cfg = ConfigNode::table();
  cfg.set("model", ConfigNode::string("test.countr"));
  try {
    (void)bad_registry().create("test.countr", ConfigView(&cfg, "forces[0]"), PluginContext{});
    FAIL() << "no exception";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("did you mean \"test.counter\""), std::string::npos) << msg;
    EXPECT_NE(msg.find("test.throwing"), std::string::npos) << msg;  // the list of available models
  }
}

TEST(Loader, ModelKeepsItsLibraryMappedAfterTheRegistryIsGone) {
  const std::string file = std::string(SAILFORCE_BAD_PLUGIN_DIR) + "/libsailforce_force_test_counter.so";
  auto is_mapped = [&] {
    void* h = ::dlopen(file.c_str(), RTLD_NOW | RTLD_NOLOAD);
    if (h) ::dlclose(h);  // RTLD_NOLOAD still takes a reference
    return h != nullptr;
  };
  sailforce::host::ModelPtr model;
  {
    PluginRegistry reg;
    reg.load_file(file);
    ConfigNode cfg = ConfigNode::table();
    model = reg.create("test.counter", ConfigView(&cfg, "forces[0]"), PluginContext{});
  }
  ASSERT_TRUE(is_mapped());
  // The model still runs plugin code: one live instance.
  EXPECT_EQ(model->acceleration_gcrf_mps2(sailforce::EvalContext{}).z(), 1.0);
  model.reset();
  // bad_registry() (a static) holds the same file when other tests ran in this process.
  if (!g_bad_registry_created) {
    EXPECT_FALSE(is_mapped());
  }
}

// --- Attitude laws: the descriptor's second table ------------------------------------------------

TEST(Loader, PluginWithOnlyLawsLoadsAndCreatesThemByName) {
  const LoadEntry* e = entry_for(bad_registry(), "test_laws");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->stage, LoadStage::kLoaded) << e->message;
  EXPECT_TRUE(e->models.empty());
  EXPECT_EQ(e->laws, (std::vector<std::string>{"test.cone", "test.sun"}));
  EXPECT_NE(e->message.find("test.cone (attitude law)"), std::string::npos) << e->message;
  const auto& reg = bad_registry();
  ASSERT_TRUE(reg.has_law("test.cone"));
  EXPECT_EQ(reg.law_provider("test.cone")->file, e->file);
  EXPECT_FALSE(reg.has_model("test.cone"));  // laws and models are looked up apart
  ConfigNode cfg = ConfigNode::table();
  cfg.set("law", ConfigNode::string("test.cone"));
  cfg.set("cone_deg", ConfigNode::number(30.0));
  const auto law = reg.create_law("test.cone", ConfigView(&cfg, "attitude"), sailforce::LawContext{});
  sailforce::AttitudeInput in;
  in.r_gcrf_m = {7.0e6, 0.0, 0.0};
  in.v_gcrf_mps = {0.0, 7.5e3, 0.0};
  in.s_hat_gcrf = {1.0, 0.0, 0.0};
  // ĥ = ẑ ⊥ ŝ = x̂: n̂ = cos 30° x̂ + sin 30° ẑ.
  const Eigen::Vector3d n = law->rot_gcrf_from_body(in).col(2);
  EXPECT_LT((n - Eigen::Vector3d(std::sqrt(3.0) / 2.0, 0.0, 0.5)).norm(), 1e-15) << n.transpose();
  EXPECT_EQ(law->name(), "test.cone");
}

TEST(Loader, TwoPluginsClaimingOneLawNameInOneDirectory) {
  const LoadEntry* first = entry_for(bad_registry(), "test_laws");
  const LoadEntry* second = entry_for(bad_registry(), "test_zz_law_clash");
  ASSERT_NE(first, nullptr);
  ASSERT_NE(second, nullptr);
  EXPECT_EQ(second->stage, LoadStage::kDuplicate);
  EXPECT_NE(second->message.find("attitude law \"test.cone\" is already provided by " + first->file.string()),
            std::string::npos)
      << second->message;
  EXPECT_NE(second->message.find("same search directory"), std::string::npos) << second->message;
  EXPECT_EQ(bad_registry().law_provider("test.cone")->file, first->file);
}

TEST(Loader, LawEarlierInTheSearchPathWins) {
  PluginRegistry reg;
  const std::string dir = SAILFORCE_BAD_PLUGIN_DIR;
  reg.load_file(dir + "/libsailforce_force_test_zz_law_clash.so", 0);
  const LoadEntry& later = reg.load_file(dir + "/libsailforce_force_test_laws.so", 1);
  EXPECT_EQ(later.stage, LoadStage::kDuplicate);
  EXPECT_NE(later.message.find("earlier in the search path; this file is ignored"), std::string::npos) << later.message;
  EXPECT_FALSE(reg.has_law("test.sun"));  // a refused file provides nothing
}

TEST(Loader, UnknownLawListsAvailableAndNearestSpelling) {
  ConfigNode cfg = ConfigNode::table();
  cfg.set("law", ConfigNode::string("test.cne"));
  try {
    (void)bad_registry().create_law("test.cne", ConfigView(&cfg, "attitude"), sailforce::LawContext{});
    FAIL() << "no exception";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("attitude: \"law\" = \"test.cne\": unknown attitude law; available: "), std::string::npos)
        << msg;
    EXPECT_NE(msg.find("did you mean \"test.cone\""), std::string::npos) << msg;
    EXPECT_NE(msg.find("test.sun"), std::string::npos) << msg;
  }
}
