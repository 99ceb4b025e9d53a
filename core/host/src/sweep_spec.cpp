// Sweep files: reading and checking them, everything refused here, before anything is written
// (the grid's cases and what is computed on them: sweep_cases.cpp).
#include "sweep_internal.hpp"

#include <sailforce/astro/time.hpp>
#include <sailforce/constants.hpp>
#include <sailforce/host/scenario.hpp>
#include <sailforce/host/toml_reader.hpp>
#include <sailforce/io/names.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

namespace sailforce::host {
namespace fs = std::filesystem;

namespace {

/// `FILE:LINE: what = shown: rule`, the value clipped (a 1 MB value is not echoed whole).
[[noreturn]] void fail_at(const fs::path& file, const ConfigNode* at, const std::string& what, std::string_view shown,
                          std::string_view rule) {
  std::string msg = at && !at->position().file.empty() ? at->position().file : file.string();
  if (at && at->position().line > 0) msg += ":" + std::to_string(at->position().line);
  msg += ": " + what;
  if (!shown.empty()) msg += " = " + io::clip_for_message(shown);
  msg += ": " + std::string(rule);
  throw ConfigError(msg);
}

std::string in_quotes(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 2);
  out += '"';
  out += s;
  out += '"';
  return out;
}

/// Labels and law names become parts of file names (band_<law>_<label>.csv) and of case ids.
bool safe_token(std::string_view s) {
  if (s.empty()) return false;
  for (unsigned char c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
          c == '-'))
      return false;
  return true;
}

std::vector<double> read_ltans(const fs::path& file, const ConfigView& grid) {
  const ConfigNode* n = grid.node()->find("ltan_h");
  if (!n) grid.fail("ltan_h", "missing: an array of hours, or {start, step, count}");
  std::vector<double> out;
  std::vector<const ConfigNode*> where;
  if (n->kind() == ConfigNode::Kind::kTable) {
    const ConfigView t = grid.child("ltan_h");
    t.allow_only({"start", "step", "count"});
    const double start = t.number("start"), step = t.number("step");
    const long long count = t.integer("count");
    t.require(count > 0 && count <= 10000, "count", "must be in [1, 10000]");
    t.require(step > 0.0, "step", "must be > 0");
    for (long long i = 0; i < count; ++i) {
      out.push_back(start + i * step);
      where.push_back(n);
    }
  } else {
    out = grid.numbers("ltan_h");
    for (const auto& item : n->items()) where.push_back(&item);
  }
  grid.require(!out.empty(), "ltan_h", "must not be empty");
  for (std::size_t i = 0; i < out.size(); ++i) {
    const std::string what = fmt::format("grid: \"ltan_h\"[{}]", i);
    if (!(out[i] >= 0.0 && out[i] < 24.0))
      fail_at(file, where[i], what, exact_decimal(out[i]), "every LTAN must be in [0, 24) hours");
    for (std::size_t j = 0; j < i; ++j)
      if (out[j] == out[i])
        fail_at(file, where[i], what, exact_decimal(out[i]),
                fmt::format("LTAN {} h is listed twice (also \"ltan_h\"[{}]); each LTAN may appear once",
                            exact_decimal(out[i]), j));
  }
  return out;
}

/// An array of distinct strings; the nodes are returned for positions.
std::vector<const ConfigNode*> read_strings(const fs::path& file, const ConfigView& t, std::string_view key) {
  const ConfigNode* n = t.node()->find(key);
  if (!n) t.fail(key, "missing: an array of strings");
  if (n->kind() != ConfigNode::Kind::kArray) t.fail(key, "must be an array of strings");
  std::vector<const ConfigNode*> out;
  for (const auto& item : n->items()) {
    const std::string what = fmt::format("{}: {}[{}]", t.path(), in_quotes(key), out.size());
    if (item.kind() != ConfigNode::Kind::kString)
      fail_at(file, &item, what, item.to_display(), "must be a string (an array of strings)");
    for (std::size_t j = 0; j < out.size(); ++j)
      if (out[j]->as_string() == item.as_string())
        fail_at(file, &item, what, in_quotes(item.as_string()),
                fmt::format("listed twice (also {}[{}]); each value may appear once", in_quotes(key), j));
    out.push_back(&item);
  }
  if (out.empty()) t.fail(key, "must not be empty");
  return out;
}

/// Start dates: each must parse (ISO-8601 UTC, 1960-2100) and name a distinct instant.
void read_start_dates(const fs::path& file, const ConfigView& grid, SweepSpec& spec) {
  std::vector<double> tt;
  for (const ConfigNode* n : read_strings(file, grid, "start_utc")) {
    const std::string& s = n->as_string();
    const std::string what = fmt::format("grid: \"start_utc\"[{}]", tt.size());
    double t = 0;
    try {
      t = astro::utc_iso_to_tt_seconds_j2000(s);
    } catch (const std::exception& e) {
      fail_at(file, n, what, in_quotes(s), io::clip_for_message(e.what(), 300));
    }
    for (std::size_t j = 0; j < tt.size(); ++j)
      if (tt[j] == t)
        fail_at(file, n, what, in_quotes(s),
                fmt::format("the same instant as \"start_utc\"[{}] = {}; each start date may appear once", j,
                            in_quotes(io::clip_for_message(spec.start_utc[j]))));
    tt.push_back(t);
    spec.start_utc.push_back(s);
    spec.start_utc_pos.push_back(n->position());
  }
}

void read_laws(const fs::path& file, const ConfigView& grid, SweepSpec& spec) {
  for (const ConfigNode* n : read_strings(file, grid, "laws")) {
    if (!safe_token(n->as_string()))
      fail_at(file, n, fmt::format("grid: \"laws\"[{}]", spec.laws.size()), in_quotes(n->as_string()),
              "a law name must match [A-Za-z0-9._-]+ (it names files such as band_<law>_<label>.csv)");
    spec.laws.push_back(n->as_string());
  }
}

/// A label's force tables: `model = ...` in the label's own table (one force, the single-model
/// form), or `forces = [...]` (inline tables or [[models.<label>.forces]]); `replaces` names
/// models of the base scenario to remove first. A model may appear once per label.
void read_models(const fs::path& file, const ConfigView& top, SweepSpec& spec) {
  const ConfigView models = top.child("models");
  if (!models.valid() || models.keys().empty())
    top.fail("models", "missing: one [models.<label>] table per model label (an empty table adds no force)");
  std::set<std::string> labels;
  for (const auto& [label, node] : models.node()->entries()) {
    if (!safe_token(label))
      fail_at(file, &node, "[models.<label>]: label", in_quotes(label),
              "a model label must match [A-Za-z0-9._-]+ (it names files such as band_<law>_<label>.csv)");
    if (!labels.insert(label).second)
      fail_at(file, &node, "[models.<label>]: label", in_quotes(label), "listed twice; each label may appear once");
    if (node.kind() != ConfigNode::Kind::kTable)
      fail_at(file, &node, "models: " + in_quotes(label), node.to_display(), "must be a table [models." + label + "]");
    const ConfigView m = models.child(label);
    SweepModel sm;
    sm.label = label;
    if (m.has("replaces"))
      for (const ConfigNode* r : read_strings(file, m, "replaces")) sm.replaces.push_back(r->as_string());
    if (m.has("model") && m.has("forces"))
      m.fail("forces", "give either `model = ...` (one force table) or `forces = [...]` (a list), not both");
    if (m.has("model")) {
      (void)m.text("model");
      ConfigNode force = ConfigNode::table(node.position());
      for (const auto& [k, v] : node.entries())
        if (k != "replaces") force.set(k, v);
      sm.forces.push_back(std::move(force));
    } else if (m.has("forces")) {
      m.allow_only({"forces", "replaces"});
      const ConfigNode* list = node.find("forces");
      if (list->kind() != ConfigNode::Kind::kArray || list->items().empty())
        fail_at(
            file, list, "models." + label + ": \"forces\"", list->to_display(),
            "must be a non-empty array of force tables ({ model = \"...\", ... } or [[models." + label + ".forces]])");
      for (std::size_t i = 0; i < list->items().size(); ++i) {
        const ConfigNode& f = list->items()[i];
        const std::string what = fmt::format("models.{}: \"forces\"[{}]", label, i);
        const ConfigNode* model = f.kind() == ConfigNode::Kind::kTable ? f.find("model") : nullptr;
        if (!model || model->kind() != ConfigNode::Kind::kString)
          fail_at(file, &f, what, f.to_display(), "must be a table with a string `model = \"...\"`");
        for (std::size_t j = 0; j < i; ++j)
          if (list->items()[j].find("model")->as_string() == model->as_string())
            fail_at(file, model, what + ": \"model\"", in_quotes(model->as_string()),
                    fmt::format("listed twice in this label (also \"forces\"[{}]), so it would be summed twice", j));
        sm.forces.push_back(f);
      }
    } else {
      m.allow_only({"replaces"});
    }
    spec.models.push_back(std::move(sm));
  }
}

std::string model_name(const ConfigNode& force) { return force.find("model")->as_string(); }

/// The base scenario must not bring a PRP model of its own, nor any model a label adds without
/// replacing it: both would be summed. A label's `replaces` must name a model of the base.
void refuse_base_prp(const SweepSpec& spec) {
  const ConfigNode* forces = spec.base_root.find("forces");
  std::set<std::string> base_models;
  if (forces && forces->kind() == ConfigNode::Kind::kArray)
    for (std::size_t i = 0; i < forces->items().size(); ++i) {
      const ConfigNode* model = forces->items()[i].find("model");
      if (!model || model->kind() != ConfigNode::Kind::kString) continue;
      const std::string& name = model->as_string();
      base_models.insert(name);
      std::string adder;
      for (const auto& m : spec.models)
        for (const auto& f : m.forces)
          if (model_name(f) == name && std::find(m.replaces.begin(), m.replaces.end(), name) == m.replaces.end())
            adder = m.label;
      if (name.rfind("prp.", 0) == 0 || !adder.empty())
        fail_at(spec.base_scenario, model, fmt::format("forces[{}]: \"model\"", i), in_quotes(name),
                fmt::format("the base scenario of sweep {} already holds this {}model, and the sweep adds its own "
                            "per [models.<label>] table{}, so it would be summed twice: remove it from the base "
                            "scenario{}",
                            spec.file.string(), name.rfind("prp.", 0) == 0 ? "PRP " : "",
                            adder.empty() ? "" : " (label " + in_quotes(adder) + ")",
                            adder.empty() ? "" : " or list it in the label's `replaces`"));
    }
  for (const auto& m : spec.models)
    for (const auto& r : m.replaces)
      if (!base_models.count(r))
        throw ConfigError(
            fmt::format("{}: models.{}: \"replaces\" = {}: the base scenario {} has no such model "
                        "in its [[forces]]",
                        spec.file.string(), m.label, in_quotes(r), spec.base_scenario.string()));
}

/// [grid] altitude_km: each in (0, 1e5) km and distinct.
void read_altitudes(const fs::path& file, const ConfigView& grid, SweepSpec& spec) {
  const ConfigNode* n = grid.node()->find("altitude_km");
  if (!n) return;
  spec.altitude_km = grid.numbers("altitude_km");
  grid.require(!spec.altitude_km.empty(), "altitude_km", "must not be empty (leave it out for the base orbit)");
  for (std::size_t i = 0; i < spec.altitude_km.size(); ++i) {
    const double h = spec.altitude_km[i];
    const ConfigNode* at = &n->items()[i];
    const std::string what = fmt::format("grid: \"altitude_km\"[{}]", i);
    if (!(h > 0.0 && h < 1e5)) fail_at(file, at, what, exact_decimal(h), "every altitude must be in (0, 1e5) km");
    for (std::size_t j = 0; j < i; ++j)
      if (spec.altitude_km[j] == h)
        fail_at(file, at, what, exact_decimal(h),
                fmt::format("listed twice (also \"altitude_km\"[{}]); each altitude may appear once", j));
  }
  spec.sun_synchronous =
      grid.choice("inclination", {"sun-synchronous", "base"}, "sun-synchronous") == "sun-synchronous";
  if (spec.sun_synchronous)
    for (std::size_t i = 0; i < spec.altitude_km.size(); ++i) try {
        (void)sun_synchronous_inclination_deg(spec.altitude_km[i]);
      } catch (const std::exception& e) {
        fail_at(file, &n->items()[i], fmt::format("grid: \"altitude_km\"[{}]", i), exact_decimal(spec.altitude_km[i]),
                e.what());
      }
}

void read_report(const fs::path& file, const ConfigView& top, SweepSpec& spec) {
  const ConfigView r = top.child("report");
  if (!r.valid()) return;
  r.allow_only({"kind", "paper_figures", "beside"});
  spec.report = r.choice("kind", {"relative-error", "differences"}, "relative-error") == "differences"
                    ? SweepReportKind::kDifferences
                    : SweepReportKind::kRelativeError;
  spec.paper_figures = r.boolean_or("paper_figures", false);
  spec.set_beside = r.text_or("beside", "");
  if (!spec.set_beside.empty()) {
    bool found = false;
    for (const auto& m : spec.models) found = found || m.label == spec.set_beside;
    if (!found)
      fail_at(file, r.node()->find("beside"), "report: \"beside\"", in_quotes(spec.set_beside),
              "must name one of the [models.<label>] tables");
  }
}

}  // namespace

std::string exact_decimal(double v) {
  char buf[400];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
  return std::string(buf, res.ptr);
}

SweepSpec load_sweep(const fs::path& file) {
  SweepSpec spec;
  spec.file = file;
  ConfigNode root = read_toml_file(file);
  const ConfigView top(&root, "");
  top.allow_only({"name", "description", "base_scenario", "reference", "grid", "models", "propagation", "report"});
  spec.name = top.text_or("name", file.stem().string());
  if (const auto why = io::file_component_problem(spec.name))
    fail_at(file, root.find("name"), top.has("name") ? "\"name\"" : "sweep name (the file stem)", in_quotes(spec.name),
            "names the output folder results/<name>/, so it must be one path component: " + *why);
  spec.description = top.text_or("description", "");
  const fs::path base = top.text("base_scenario");
  spec.base_scenario = base.is_absolute() ? base : file.parent_path() / base;
  try {
    spec.base_root = read_toml_file(spec.base_scenario);
  } catch (const ConfigError& e) {
    top.fail("base_scenario", e.what());
  }
  const ConfigView grid = top.child("grid");
  if (!grid.valid()) top.fail("grid", "missing table [grid] with ltan_h, start_utc, laws");
  grid.allow_only({"ltan_h", "start_utc", "laws", "altitude_km", "inclination"});
  if (grid.has("inclination") && !grid.has("altitude_km"))
    grid.fail("inclination", "only with altitude_km (the base orbit keeps its own inclination)");
  spec.ltan_h = read_ltans(file, grid);
  read_altitudes(file, grid, spec);
  read_start_dates(file, grid, spec);
  read_laws(file, grid, spec);
  read_models(file, top, spec);
  spec.reference = top.text_or("reference", spec.models.front().label);
  bool found = false;
  for (const auto& m : spec.models) found = found || m.label == spec.reference;
  if (!found) top.fail("reference", "must name one of the [models.<label>] tables");
  read_report(file, top, spec);
  if (!spec.altitude_km.empty() && spec.report != SweepReportKind::kDifferences)
    grid.fail("altitude_km",
              "an altitude axis needs [report] kind = \"differences\" (the relative-error report "
              "and its Fig. 3 bands have no altitude axis)");
  if (const ConfigView p = top.child("propagation"); p.valid()) spec.propagation_overrides = *p.node();
  refuse_base_prp(spec);

  // Every case's scenario now (cheap: no model is created), so that a bad base scenario, law
  // key, override or a start date the run cannot span fails before anything is written.
  std::set<std::string> ids;
  for (const SweepCase& c : expand_cases(spec)) {
    if (!ids.insert(c.id).second) throw ConfigError(detail::case_context(spec, c, "two cases share this id"));
    try {
      (void)scenario_from_tree(detail::case_tree(spec, c), spec.base_scenario);
    } catch (const std::exception& e) {
      throw ConfigError(detail::case_context(spec, c, e.what()));
    }
  }
  return spec;
}

}  // namespace sailforce::host
