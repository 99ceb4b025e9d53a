#pragma once
/// \file
/// Which [spacecraft] keys a scenario may use: the host's own (radiation models, steering laws)
/// plus every key a composed model looked up (ConfigKeyRecorder). A plugin thereby declares its
/// spacecraft keys by reading them; a key that no composed model reads is refused with the
/// nearest valid spelling (docs/writing-a-plugin.md, "Spacecraft keys").

#include <sailforce/config.hpp>

#include <string>
#include <vector>

namespace sailforce::host {

/// The keys the host itself reads from [spacecraft] (`name`, `optics`, a_c or mass and area).
const std::vector<std::string>& base_spacecraft_keys();

/// Throws ConfigError (file:line, key, value, suggestion) for the first key of `spacecraft`
/// that is neither a base key nor in `keys_read_by_models`.
void check_spacecraft_keys(const ConfigView& spacecraft, const std::vector<std::string>& keys_read_by_models);

}  // namespace sailforce::host
