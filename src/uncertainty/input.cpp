#include "accelcal/uncertainty/input.hpp"

#include <algorithm>
#include <cmath>

#include "accelcal/core/check.hpp"
#include "accelcal/stats/summary.hpp"
#include "accelcal/uncertainty/coverage.hpp"

namespace accelcal::uncertainty {

std::string_view to_string(Distribution d) {
  switch (d) {
    case Distribution::normal:
      return "normal";
    case Distribution::rectangular:
      return "rectangular";
    case Distribution::triangular:
      return "triangular";
    case Distribution::arcsine:
      return "arcsine";
    case Distribution::student_t:
      return "student_t";
    case Distribution::trapezoidal:
      return "trapezoidal";
    case Distribution::type_a:
      return "type_a";
  }
  return "unknown";
}

namespace {

void check_dof(double dof) {
  if (!(dof > 0.0)) {
    throw Error("dof must be > 0 (or left out for infinite), got " + format_number(dof));
  }
}

Component make(Distribution d, double u, double dof) {
  check_dof(dof);
  Component c;
  c.distribution = d;
  c.std_uncertainty = u;
  c.dof = dof;
  return c;
}

}  // namespace

Component normal_component(double std_uncertainty, double dof) {
  check::non_negative(std_uncertainty, "std_uncertainty");
  return make(Distribution::normal, std_uncertainty, dof);
}

Component normal_from_expanded(double expanded_uncertainty, double coverage_factor, double dof) {
  check::non_negative(expanded_uncertainty, "expanded_uncertainty");
  check::positive(coverage_factor, "coverage_factor");
  return make(Distribution::normal, expanded_uncertainty / coverage_factor, dof);
}

// [JCGM100] 4.3.7, eq. (7).
Component rectangular_component(double half_width, double dof) {
  check::non_negative(half_width, "half_width");
  Component c = make(Distribution::rectangular, half_width / std::sqrt(3.0), dof);
  c.half_width = half_width;
  return c;
}

// [JCGM100] 4.3.9.
Component triangular_component(double half_width, double dof) {
  check::non_negative(half_width, "half_width");
  Component c = make(Distribution::triangular, half_width / std::sqrt(6.0), dof);
  c.half_width = half_width;
  return c;
}

// [JCGM101] 6.4.6: the arcsine distribution on [-a, a] has variance a^2 / 2.
Component arcsine_component(double half_width, double dof) {
  check::non_negative(half_width, "half_width");
  Component c = make(Distribution::arcsine, half_width / std::sqrt(2.0), dof);
  c.half_width = half_width;
  return c;
}

Component student_t_component(double scale, double dof) {
  check::non_negative(scale, "scale");
  if (!(dof > 0.0) || !std::isfinite(dof)) {
    throw Error("student_t needs finite dof > 0, got " + format_number(dof));
  }
  Component c = make(Distribution::student_t, scale, dof);
  c.scale = scale;
  return c;
}

// [JCGM100] 4.3.9 / [JCGM101] 6.4.4: u^2 = a^2 (1 + beta^2) / 6.
Component trapezoidal_component(double half_width, double beta, double dof) {
  check::non_negative(half_width, "half_width");
  check::in_range(beta, 0.0, 1.0, "beta");
  Component c =
      make(Distribution::trapezoidal, half_width * std::sqrt((1.0 + beta * beta) / 6.0), dof);
  c.half_width = half_width;
  c.beta = beta;
  return c;
}

// [JCGM100] 4.2.2 - 4.2.3, 4.2.6.
TypeA type_a_component(std::span<const double> observations) {
  if (observations.size() < 2) {
    throw Error("a Type A evaluation needs at least 2 observations, got " +
                std::to_string(observations.size()));
  }
  const stats::Summary s = stats::summarize(observations);
  Component c;
  c.distribution = Distribution::type_a;
  c.std_uncertainty = *s.s_mean;
  c.dof = static_cast<double>(s.dof());
  return {s.mean, c};
}

// The root sum of squares scaled by the largest component, so that components whose squares
// would underflow or overflow double precision still combine to their true size.
double Input::std_uncertainty() const {
  double largest = 0.0;
  for (const auto& c : components) largest = std::max(largest, std::abs(c.std_uncertainty));
  if (largest == 0.0 || !std::isfinite(largest)) return largest;
  double sum = 0.0;
  for (const auto& c : components) {
    const double x = c.std_uncertainty / largest;
    sum += x * x;
  }
  return largest * std::sqrt(sum);
}

double Input::dof() const {
  std::vector<double> u;
  std::vector<double> nu;
  for (const auto& c : components) {
    u.push_back(c.std_uncertainty);
    nu.push_back(c.dof);
  }
  return welch_satterthwaite(std_uncertainty(), u, nu);
}

}  // namespace accelcal::uncertainty
