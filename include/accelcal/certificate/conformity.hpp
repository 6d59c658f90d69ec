// Statements of conformity with a specification limit under a decision rule ([ILACG8] §4,
// [JCGM106] §7, §8): the verdict a certificate states for a coefficient, and the probability
// that the coefficient conforms given its value and standard uncertainty.
#pragma once

#include <optional>
#include <string_view>

#include "accelcal/calibration/plan.hpp"
#include "accelcal/certificate/lab_profile.hpp"

namespace accelcal::certificate {

enum class Verdict {
  pass,              ///< within the acceptance limits
  conditional_pass,  ///< guarded acceptance: within the tolerance limits, but within w of one
  conditional_fail,  ///< guarded acceptance: outside the tolerance limits, by less than w
  fail,              ///< outside the tolerance limits (simple) or beyond them by more than w
};

std::string_view to_string(Verdict v);

using Limits = calibration::ToleranceLimits;

struct Conformity {
  Limits limits;
  DecisionRule rule = DecisionRule::simple_acceptance;
  double guard_band = 0.0;  ///< w: 0 for simple acceptance, U for guarded
  Verdict verdict = Verdict::fail;
  /// The probability that the coefficient lies within the tolerance limits ([JCGM106] §7).
  double conformance_probability = 0.0;
  /// The probability that the verdict is wrong: 1 - p_c for a pass (a false accept), p_c for
  /// a fail (a false reject); none for a conditional verdict, which claims neither.
  std::optional<double> specific_risk;
};

/// The probability that a quantity with a normal PDF of mean `y` and standard deviation `u`
/// lies within `limits` ([JCGM106] §7, normal PDF).
double conformance_probability(double y, double u, const Limits& limits);

/// The verdict for a value `y` with expanded uncertainty `U` and coverage factor `k` under
/// `rule` ([ILACG8] §4.2.1, the binary statement of simple acceptance; §4.2.3, the non-binary
/// statement with a guard band w = U: pass, conditional pass, conditional fail, fail).
Conformity decide(double y, double U, double k, const Limits& limits, DecisionRule rule);

}  // namespace accelcal::certificate
