// Reading an error class ("systematic" or "random") from a TOML key, for the catalogue and plan
// readers. Internal to the calibration module.
#pragma once

#include <string>

#include "accelcal/calibration/catalogue.hpp"
#include "toml_reader.hpp"

namespace accelcal::calibration::detail {

/// The class under `key` of table t (at `path`), or `fallback` when the key is absent; an
/// unknown class is an error at the key's line.
inline ErrorClass error_class_key(const accelcal::detail::TomlReader& rd, const toml::table& t,
                                  const char* key, const std::string& path, ErrorClass fallback) {
  if (!t.contains(key)) return fallback;
  const std::string text = rd.string(t, key, path);
  try {
    return parse_error_class(text, path + "." + key);
  } catch (const Error& e) {
    rd.fail(*t.get(key), path + "." + key, e.message());
  }
}

}  // namespace accelcal::calibration::detail
