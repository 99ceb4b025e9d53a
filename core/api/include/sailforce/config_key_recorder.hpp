#pragma once
/// \file
/// ConfigKeyRecorder: which keys of a configuration table were looked up. Used by the host to
/// accept a plugin's own [spacecraft] keys (docs/writing-a-plugin.md, "Spacecraft keys").

#include <sailforce/force_api_export.h>
#include <sailforce/config.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace sailforce {

/// Records which keys of one table are looked up on the calling thread while it is alive.
///
/// Every ConfigView accessor (has, number, text_or, child, fail, ...) looks a key up through
/// ConfigNode::find, which notes the key in each live recorder watching that table. The host
/// wraps model creation in one over [spacecraft], so that a plugin's own spacecraft keys
/// (`drag_coefficient`) are accepted exactly when a composed model reads them. Thread-local:
/// lookups on other threads are not recorded. Adds exported functions only: no layout of an API
/// type changes (no ABI bump; plugins built before it load unchanged).
class SAILFORCE_FORCE_API ConfigKeyRecorder {
 public:
  explicit ConfigKeyRecorder(const ConfigNode* table);
  ~ConfigKeyRecorder();
  ConfigKeyRecorder(const ConfigKeyRecorder&) = delete;
  ConfigKeyRecorder& operator=(const ConfigKeyRecorder&) = delete;

  /// Keys looked up so far (present or not), each once, in first-lookup order.
  const std::vector<std::string>& keys() const { return keys_; }

  /// Called by ConfigNode::find: notes `key` in every live recorder of this thread watching `table`.
  static void note(const ConfigNode* table, std::string_view key);

 private:
  const ConfigNode* table_;
  ConfigKeyRecorder* outer_;  // recorders nest (a stack per thread)
  std::vector<std::string> keys_;
};

}  // namespace sailforce
