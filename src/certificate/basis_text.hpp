// What a certificate's results are per, in a language: the model equation, the mounting's axes
// and signs, and g with the site's gravity (docs/certificate.md, "What the results are per").
// Shared by the page and the DCC. Internal to the certificate library.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "accelcal/certificate/labels.hpp"
#include "document_text.hpp"

namespace accelcal::certificate::detail {

/// The expanded uncertainty of the site's gravity is stated at k = 2.
inline constexpr double kGravityCoverageFactor = 2.0;

/// The site's gravity as the page states it: "g = g_n = 9.80665 m/s²; local gravity ..." or
/// that the results are per local g.
inline std::string gravity_statement(const std::string& lang, const nlohmann::ordered_json& g) {
  if (text_of(g, "per") != "g_n") return label(lang, "gravity_local");
  const double u = g.at("std_uncertainty_m_s2").get<double>();
  const std::string origin = text_of(g, "origin");
  std::string where = label(lang, origin == "measured" ? "origin_measured" : "origin_computed");
  if (!text_of(g, "source").empty()) where += ": " + text_of(g, "source");
  if (!text_of(g, "site").empty()) where = text_of(g, "site") + ", " + where;
  // U to two significant digits and the value to the same decimal place ([JCGM100] 7.2.6).
  const double U = kGravityCoverageFactor * u;
  const int decimals = U > 0.0 ? std::max(0, 1 - static_cast<int>(std::floor(std::log10(U)))) : 6;
  return fmt::format(
      fmt::runtime(label(lang, "gravity_standard")),
      fmt::arg("value", fmt::format("{:.{}f}", g.at("value_m_s2").get<double>(), decimals)),
      fmt::arg("U", fmt::format("{:.{}f}", U, decimals)),
      fmt::arg("k", fmt::format("{:g}", kGravityCoverageFactor)), fmt::arg("where", where));
}

/// The sentences of the basis: the model, the mounting's axes and signs, the gravity.
inline std::vector<std::string> basis_sentences(const std::string& lang,
                                                const nlohmann::ordered_json& basis) {
  const bool pa = text_of(basis, "mounting") == "pendulous_axis_along_head";
  return {label(lang, "basis_model"), label(lang, pa ? "basis_mounting_pa" : "basis_mounting_oa"),
          gravity_statement(lang, basis.at("gravity"))};
}

}  // namespace accelcal::certificate::detail
