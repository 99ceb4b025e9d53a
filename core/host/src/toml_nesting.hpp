#pragma once
// Internal to the host: a lexical pre-scan of TOML text for nesting depth.
//
// Why: toml++ 3 caps nested arrays and inline tables (256) but not dotted keys
// or table headers, and it builds, walks (update_region_ends) and destroys its
// tree recursively. A key `a.a.a...` 200 000 parts deep (400 KB, well under
// the text-file size limit) overflows the stack inside toml::parse itself, so
// the depth must be known before toml++ sees the text.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace sailforce::host::detail {

/// Where a TOML text first nests deeper than the limit.
struct DeepNesting {
  int line = 0;         ///< 1-based line of the key, header or bracket
  int depth = 0;        ///< depth reached there (> the limit)
  std::string context;  ///< the key or header text seen so far (unclipped)
};

/// Scans `text` (strings and comments skipped, dots counted only in keys and
/// headers) and returns the first place where a table, array or value lies
/// more than max_depth levels below the root, or nullopt. The depth counted
/// is the tree depth: root table 0, `a = 1` 1, `[a.b]` 2, `[[a]]` 2 (array
/// then element), `x = [[1]]` 3. It never overestimates; it underestimates
/// only where a header passes through an array of tables (`[a.b]` under
/// `[[a]]`), which at most doubles the depth and is caught exactly by the
/// conversion's own check. Malformed text is not reported: toml++ does that.
std::optional<DeepNesting> find_deep_nesting(std::string_view text, int max_depth);

}  // namespace sailforce::host::detail
