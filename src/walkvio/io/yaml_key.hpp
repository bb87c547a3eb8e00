#pragma once
// The name of a YAML map key for the io readers' unknown-key checks. YAML allows any node as a key
// (`[a, b]: 1`, `{x: 1}: 2`); walk-vio's files only have plain names, so anything else is a
// ConfigError naming the file and the map instead of a yaml-cpp conversion error.

#include <yaml-cpp/yaml.h>

#include <string>

#include "walkvio/core/errors.hpp"

namespace walkvio::io {

/// The key's text; throws ConfigError(file, map_key, ...) when the key is not a plain scalar.
/// `map_key` names the map holding it (empty or "<root>" for the top level).
inline std::string yamlKeyName(const YAML::Node& key, const std::string& file,
                               const std::string& map_key) {
  if (!key.IsScalar()) {
    throw ConfigError(file, map_key.empty() ? "<root>" : map_key,
                      "a key is not a plain name (line " + std::to_string(key.Mark().line + 1) +
                          ")");
  }
  return key.Scalar();
}

}  // namespace walkvio::io
