// The static model's coefficients as words: one registry of each coefficient's name, its JSON key
// (which carries its reported unit), its symbol and unit for people, and the factor from its SI
// value to the reported one. Tables, JSON, the report, term lists and station files all read
// it, so a coefficient is spelt the same everywhere.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "accelcal/model/static_model.hpp"

namespace accelcal::model {

/// In the order fits and reports list them.
enum class Coefficient { k1, k0, delta_o, delta_p, k2, k3, kip, kio, kpp, koo };
inline constexpr std::size_t kCoefficientCount = 10;

struct CoefficientInfo {
  Coefficient id;
  std::string_view name;    ///< in term lists and budgets: K1, K0, delta_o, ...
  std::string_view key;     ///< in JSON and station files, with the unit: k1_mA_per_g, k0_ug, ...
  std::string_view symbol;  ///< for people: K1, δo, ...
  std::string_view unit;    ///< the reported unit: mA/g, µg, µg/g², µg/g³, µrad
  /// Reported value = SI value × from_si (SI: K1 in A/g, K0 in g, K2 in g/g², angles in rad).
  double from_si;
};

/// Every coefficient, in Coefficient order.
std::span<const CoefficientInfo> coefficients();
const CoefficientInfo& info(Coefficient c);
const CoefficientInfo* coefficient_by_key(std::string_view key);
const CoefficientInfo* coefficient_by_name(std::string_view name);
/// Every coefficient's name, comma-separated in Coefficient order ("K1, K0, delta_o, ..."), for
/// messages that list what would be right.
std::string coefficient_names();
/// The table heading of a coefficient, e.g. "K3 (µg/g³)".
std::string label(const CoefficientInfo& c);

/// The coefficient's SI value in a Coefficients record.
double& value_of(Coefficients& c, Coefficient id);

}  // namespace accelcal::model
