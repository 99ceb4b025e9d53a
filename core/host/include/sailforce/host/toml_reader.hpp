#pragma once
/// \file
/// TOML → ConfigNode (toml++ stays private to this file's implementation).

#include <sailforce/config.hpp>

#include <filesystem>
#include <string_view>

namespace sailforce::host {

/// Deepest nesting a TOML input may have: the root table is level 0, `a = 1` is
/// at 1, `[a.b]` at 2, `[[a]]`'s element table at 2, `x = [[1]]`'s 1 at 3.
/// Scenarios need about 4; the bound keeps the recursive parser and conversion
/// far from the stack's end.
inline constexpr int kMaxTomlNesting = 64;

/// Parses a TOML file. Throws ConfigError "FILE:LINE:COL: <parser message>" on
/// malformed TOML (toml++ also rejects duplicated keys) and "FILE: cannot read:
/// <reason>" for a file that is missing, not a regular file (FIFO, device,
/// directory: refused without blocking) or larger than io::kMaxTextFileBytes.
ConfigNode read_toml_file(const std::filesystem::path& file);
/// Parses TOML text; `display_name` is used in positions and messages. Nesting
/// deeper than kMaxTomlNesting is a ConfigError "FILE:LINE: <key path,
/// clipped>: nested deeper than 64 levels ...", found before toml++ parses (so
/// no depth can overflow the stack).
ConfigNode read_toml_text(std::string_view text, const std::string& display_name);

}  // namespace sailforce::host
