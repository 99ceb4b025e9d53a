#pragma once
/// \file
/// TOML → ConfigNode (toml++ stays private to this file's implementation).

#include <sailforce/config.hpp>

#include <filesystem>
#include <string_view>

namespace sailforce::host {

/// Parses a TOML file. Throws ConfigError "FILE:LINE:COL: <parser message>" on malformed TOML
/// (toml++ also rejects duplicated keys) and "FILE: cannot read" for a missing file.
ConfigNode read_toml_file(const std::filesystem::path& file);
/// Parses TOML text; `display_name` is used in positions and messages.
ConfigNode read_toml_text(std::string_view text, const std::string& display_name);

}  // namespace sailforce::host
