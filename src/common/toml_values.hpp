// Values of TOML files that several readers share: whole numbers in a range, and dates (TOML's
// own or ISO 8601 text), with messages that name file, line and key. Internal to the library
// (not installed).
#pragma once

#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <string_view>

#include "accelcal/core/utc.hpp"
#include "toml_reader.hpp"

namespace accelcal::detail {

/// A whole number in lo..hi.
inline int whole(const TomlReader& rd, const toml::table& t, std::string_view key,
                 const std::string& path, int lo, int hi) {
  const double v = rd.number(t, key, path);
  if (v != std::floor(v) || v < lo || v > hi) {
    rd.fail(*t.get(key), path + "." + std::string(key),
            std::string(key) + " must be a whole number in " + std::to_string(lo) + ".." +
                std::to_string(hi));
  }
  return static_cast<int>(v);
}

// A date or a date and time (TOML's, or a string in ISO 8601), UTC.
inline utc::Instant date_key(const TomlReader& rd, const toml::table& t, std::string_view key,
                             const std::string& path) {
  const toml::node& n = rd.required(t, key, path);
  std::string text;
  if (const auto d = n.value<toml::date>()) {
    text = fmt::format("{:04d}-{:02d}-{:02d}", d->year, d->month, d->day);
  } else if (const auto dt = n.value<toml::date_time>()) {
    if (!dt->offset) {
      rd.fail(n, path + "." + std::string(key),
              "a date and time needs its offset from UTC (Z for UTC itself): no local times");
    }
    const int off = dt->offset->minutes;
    text =
        fmt::format("{:04d}-{:02d}-{:02d}T{:02d}:{:02d}:{:02d}{}{:02d}:{:02d}", dt->date.year,
                    dt->date.month, dt->date.day, dt->time.hour, dt->time.minute, dt->time.second,
                    off < 0 ? '-' : '+', std::abs(off) / 60, std::abs(off) % 60);
  } else if (const auto s = n.value<std::string>()) {
    text = *s;
  }
  const auto instant = utc::parse(text);
  if (!instant) {
    rd.fail(n, path + "." + std::string(key),
            "'" + std::string(key) +
                "' must be a date such as 2024-03-01 or 2024-03-01T09:00:00Z (" + utc::kRangeText +
                ")");
  }
  return *instant;
}

}  // namespace accelcal::detail
