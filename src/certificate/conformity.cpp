#include "accelcal/certificate/conformity.hpp"

#include <cmath>

namespace accelcal::certificate {

namespace {

double normal_cdf(double z) {
  return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

bool within(double y, const Limits& l, double w) {
  return (!l.lower || y >= *l.lower + w) && (!l.upper || y <= *l.upper - w);
}

}  // namespace

std::string_view to_string(Verdict v) {
  switch (v) {
    case Verdict::pass:
      return "pass";
    case Verdict::conditional_pass:
      return "conditional_pass";
    case Verdict::conditional_fail:
      return "conditional_fail";
    case Verdict::fail:
      break;
  }
  return "fail";
}

// [JCGM106] §7: p_c = Φ((T_U − y)/u) − Φ((T_L − y)/u), a missing limit at infinity.
double conformance_probability(double y, double u, const Limits& limits) {
  if (!(u > 0.0)) return within(y, limits, 0.0) ? 1.0 : 0.0;
  const double upper = limits.upper ? normal_cdf((*limits.upper - y) / u) : 1.0;
  const double lower = limits.lower ? normal_cdf((*limits.lower - y) / u) : 0.0;
  return upper - lower;
}

// [ILACG8] §4.2.1 (w = 0: pass inside the tolerance limits, fail outside) and §4.2.3, the
// non-binary statement (w = U: pass inside the limits narrowed by w, fail outside the limits
// widened by w; between, a conditional pass inside the tolerance limits and a conditional fail
// outside them).
Conformity decide(double y, double U, double k, const Limits& limits, DecisionRule rule) {
  Conformity c;
  c.limits = limits;
  c.rule = rule;
  c.guard_band = rule == DecisionRule::guarded_acceptance ? U : 0.0;
  if (within(y, limits, c.guard_band)) {
    c.verdict = Verdict::pass;
  } else if (within(y, limits, -c.guard_band)) {
    c.verdict = within(y, limits, 0.0) ? Verdict::conditional_pass : Verdict::conditional_fail;
  } else {
    c.verdict = Verdict::fail;
  }
  c.conformance_probability = conformance_probability(y, k > 0.0 ? U / k : 0.0, limits);
  if (c.verdict == Verdict::pass) c.specific_risk = 1.0 - c.conformance_probability;
  if (c.verdict == Verdict::fail) c.specific_risk = c.conformance_probability;
  return c;
}

}  // namespace accelcal::certificate
