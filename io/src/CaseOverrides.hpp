#pragma once
// The CLI's --set key=value overrides, applied to the parsed TOML tree before conversion.

#include "TomlReader.hpp"

#include <toml++/toml.h>

#include <string>

namespace spsph::io::detail {

/// Applies one `key=value` to the TOML tree; returns the canonical key path (messages about that
/// key then say which --set gave it).
Override apply_override(toml::table& root, const std::string& text, const std::string& source);

}  // namespace spsph::io::detail
