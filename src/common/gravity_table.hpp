// A site's gravity as a TOML table states it: a plan's [gravity] or a station file's [site]
// (docs/plan-file.md, "Local gravity"). Internal to the library (not installed).
#pragma once

#include <fmt/format.h>
#include <toml++/toml.h>

#include <string>
#include <vector>

#include "accelcal/core/gravity.hpp"
#include "toml_reader.hpp"

namespace accelcal::detail {

/// An acceleration in m/s^2: a number, or a value with its unit ("979416.8 mGal", "0.99873 g_n",
/// "9.794 m/s^2"), converted by the units library.
inline double acceleration_m_s2(const TomlReader& rd, const toml::table& t, std::string_view key,
                                const std::string& path) {
  const toml::node& n = rd.required(t, key, path);
  const std::string field = path + "." + std::string(key);
  if (!n.is_string()) return rd.number(t, key, path);
  std::string text = *n.value<std::string>();
  // g_n is how people write standard gravity; the units library knows it as g.
  for (auto at = text.find("g_n"); at != std::string::npos; at = text.find("g_n", at)) {
    text.replace(at, 3, "g");
  }
  double v = 0.0;
  try {
    v = units::value_in(text, "m/s^2", field);
  } catch (const Error& e) {
    rd.fail(n, field, e.message());
  }
  if (!std::isfinite(v)) rd.fail(n, field, "'" + std::string(key) + "' must be finite");
  return v;
}

inline void check_gravity_range(const TomlReader& rd, const toml::node& n, const std::string& field,
                                double value_m_s2) {
  if (!(value_m_s2 >= gravity::lowest_m_per_s2 && value_m_s2 <= gravity::highest_m_per_s2)) {
    rd.fail(n, field,
            fmt::format("{} m/s^2 is not gravity on the Earth's surface: give a value between "
                        "{} and {} m/s^2 (9.78 at the equator, 9.83 at the poles)",
                        format_number(value_m_s2), gravity::lowest_m_per_s2,
                        gravity::highest_m_per_s2));
  }
}

/// The standard uncertainty of a measured value: std_uncertainty_m_s2, or
/// expanded_uncertainty_m_s2 with its coverage_factor.
inline double gravity_std_uncertainty(const TomlReader& rd, const toml::table& g,
                                      const std::string& path, double fallback, bool required) {
  const bool u = g.contains("std_uncertainty_m_s2");
  const bool expanded = g.contains("expanded_uncertainty_m_s2");
  if (u && expanded) {
    rd.fail(*g.get("expanded_uncertainty_m_s2"), path + ".expanded_uncertainty_m_s2",
            "give std_uncertainty_m_s2 or expanded_uncertainty_m_s2 with coverage_factor, not "
            "both");
  }
  if (expanded != g.contains("coverage_factor")) {
    rd.fail_table(g, path + (expanded ? ".coverage_factor" : ".expanded_uncertainty_m_s2"),
                  "expanded_uncertainty_m_s2 and coverage_factor go together (U and its k)");
  }
  double value = fallback;
  const std::string key = u ? "std_uncertainty_m_s2" : "expanded_uncertainty_m_s2";
  if (u || expanded) {
    value = acceleration_m_s2(rd, g, key, path);
    if (expanded) value /= rd.positive(g, "coverage_factor", path);
  } else if (required) {
    rd.fail_table(g, path + ".std_uncertainty_m_s2",
                  "a measured gravity needs its uncertainty: std_uncertainty_m_s2, or "
                  "expanded_uncertainty_m_s2 with coverage_factor (from the survey's certificate)");
  }
  if (!(value >= 0.0 && value < 0.01)) {
    rd.fail(*g.get(key), path + "." + key,
            "the gravity's uncertainty must lie in [0, 0.01) m/s^2, got " + format_number(value));
  }
  return value;
}

inline gravity::SiteGravity measured_gravity(const TomlReader& rd, const toml::table& g,
                                             const std::string& path, const std::string& site) {
  const double v = acceleration_m_s2(rd, g, "value_m_s2", path);
  check_gravity_range(rd, *g.get("value_m_s2"), path + ".value_m_s2", v);
  const double u = gravity_std_uncertainty(rd, g, path, 0.0, true);
  if (!g.contains("source")) {
    rd.fail_table(g, path + ".source",
                  "a measured gravity needs its source: source = \"...\" (the survey or gravity "
                  "network point, and its certificate)");
  }
  const std::string source = rd.string(g, "source", path);
  if (source.find_first_not_of(" \t") == std::string::npos)
    rd.fail(*g.get("source"), path + ".source", "the gravity's source must not be empty");
  return gravity::measured(v, u, source, site);
}

inline gravity::SiteGravity computed_gravity(const TomlReader& rd, const toml::table& g,
                                             const std::string& path, const std::string& site) {
  gravity::ComputedSpec spec;
  spec.site = site;
  spec.latitude_deg = rd.number(g, "latitude_deg", path);
  if (!(spec.latitude_deg >= -90.0 && spec.latitude_deg <= 90.0))
    rd.fail(*g.get("latitude_deg"), path + ".latitude_deg", "latitude_deg must lie in [-90, 90]");
  spec.height_m = rd.quantity(g, "height_m", path, "m");
  if (!(spec.height_m >= -500.0 && spec.height_m <= 9000.0)) {
    rd.fail(*g.get("height_m"), path + ".height_m",
            "height_m (above the ellipsoid) must lie in [-500, 9000] m");
  }
  if (g.contains("formula")) {
    const auto f = gravity::parse_formula(rd.string(g, "formula", path));
    if (!f) {
      rd.fail(*g.get("formula"), path + ".formula",
              "formula must be \"grs80\", \"wgs84\" or \"igf1980\"");
    }
    spec.formula = *f;
  }
  if (g.contains("terrain_density_kg_m3"))
    spec.terrain_density_kg_per_m3 = rd.positive(g, "terrain_density_kg_m3", path);
  spec.std_uncertainty_m_per_s2 =
      gravity_std_uncertainty(rd, g, path, gravity::default_anomaly_u_m_per_s2, false);
  try {
    return gravity::computed(spec);
  } catch (const Error& e) {
    rd.fail_table(g, path, e.message());
  }
}

/// The plans of earlier versions: value_g (local gravity in g_n) and std_uncertainty_g. 1 with
/// no uncertainty is the seed paper's "local g taken as g_n".
inline gravity::SiteGravity legacy_gravity(const TomlReader& rd, const toml::table& g,
                                           const std::string& path, const std::string& site) {
  const double v = rd.positive(g, "value_g", path);
  const double u = rd.optional_number(g, "std_uncertainty_g", path).value_or(0.0);
  if (!(u >= 0.0))
    rd.fail(*g.get("std_uncertainty_g"), path + ".std_uncertainty_g", "must be >= 0");
  if (v == 1.0 && u == 0.0) return gravity::assumed_standard();
  const double g_n = constants::standard_gravity_m_per_s2;
  check_gravity_range(rd, *g.get("value_g"), path + ".value_g", v * g_n);
  return gravity::measured(v * g_n, u * g_n, "the plan's value_g (no source stated)", site);
}

/// Reads a [gravity] (or [site]) table: measured (value_m_s2, its uncertainty, source),
/// computed (latitude_deg, height_m, ...), assumed (assume_standard = true) or the older
/// value_g. `extra` names further keys the table may hold (the station's site name).
inline gravity::SiteGravity read_gravity_table(const TomlReader& rd, const toml::table& g,
                                               const std::string& path,
                                               std::vector<std::string_view> extra = {}) {
  std::vector<std::string_view> keys{"site",
                                     "value_m_s2",
                                     "std_uncertainty_m_s2",
                                     "expanded_uncertainty_m_s2",
                                     "coverage_factor",
                                     "source",
                                     "latitude_deg",
                                     "height_m",
                                     "formula",
                                     "terrain_density_kg_m3",
                                     "assume_standard",
                                     "value_g",
                                     "std_uncertainty_g"};
  keys.insert(keys.end(), extra.begin(), extra.end());
  rd.allow_only(g, path, keys);
  const std::string site = rd.optional_string(g, "site", path);
  const int forms = int(g.contains("value_m_s2")) + int(g.contains("latitude_deg")) +
                    int(g.contains("assume_standard")) + int(g.contains("value_g"));
  if (forms != 1) {
    rd.fail_table(g, path,
                  std::string(forms == 0 ? "say how the site's gravity is known"
                                         : "give one way of knowing the site's gravity") +
                      ": value_m_s2 with its uncertainty and source (measured), latitude_deg "
                      "and height_m (normal gravity computed), or assume_standard = true (taken "
                      "as g_n: results per local g)");
  }
  if (g.contains("value_m_s2")) return measured_gravity(rd, g, path, site);
  if (g.contains("latitude_deg")) return computed_gravity(rd, g, path, site);
  if (g.contains("value_g")) return legacy_gravity(rd, g, path, site);
  const toml::node& a = *g.get("assume_standard");
  if (!a.is_boolean() || !*a.value<bool>()) {
    rd.fail(a, path + ".assume_standard",
            "assume_standard must be true (or state the site's gravity instead)");
  }
  for (std::string_view k : {"std_uncertainty_m_s2", "expanded_uncertainty_m_s2", "source",
                             "height_m", "formula", "terrain_density_kg_m3"}) {
    if (g.contains(k)) {
      rd.fail(*g.get(k), path + "." + std::string(k),
              "assume_standard = true takes no '" + std::string(k) +
                  "': gravity taken as g_n is not measured");
    }
  }
  gravity::SiteGravity out = gravity::assumed_standard();
  out.site = site;
  return out;
}

}  // namespace accelcal::detail
