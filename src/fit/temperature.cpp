#include "accelcal/fit/temperature.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "accelcal/core/check.hpp"

namespace accelcal::fit {

TemperatureCurve temperature_curve(std::span<const double> temperature_C,
                                   std::span<const double> value, int degree, double reference_C) {
  check::finite(reference_C, "reference temperature");
  if (temperature_C.size() != value.size()) throw Error("temperatures and values differ in length");
  std::vector<double> distinct(temperature_C.begin(), temperature_C.end());
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end(),
                             [](double a, double b) { return std::abs(a - b) < 1e-6; }),
                 distinct.end());
  TemperatureCurve c;
  c.reference_C = reference_C;
  if (static_cast<int>(distinct.size()) <= degree) {
    c.reason = "a degree-" + std::to_string(degree) + " curve needs at least " +
               std::to_string(degree + 1) + " distinct temperatures, the data have " +
               std::to_string(distinct.size());
    return c;
  }
  c.fit = fit_polynomial(temperature_C, value, degree);
  if (!c.fit.usable) {
    c.reason = c.fit.reason;
    return c;
  }
  // value(T_ref) = sum B_j T^j and slope = sum j B_j T^(j-1): both linear in B, so their
  // variances are g^T C g with the gradients below.
  const auto p = static_cast<Eigen::Index>(c.fit.coefficients.size());
  Eigen::VectorXd gv(p), gs(p);
  for (Eigen::Index j = 0; j < p; ++j) {
    gv(j) = std::pow(reference_C, static_cast<double>(j));
    gs(j) =
        j == 0 ? 0.0 : static_cast<double>(j) * std::pow(reference_C, static_cast<double>(j - 1));
    c.value += c.fit.coefficients[static_cast<std::size_t>(j)] * gv(j);
    c.slope_per_C += c.fit.coefficients[static_cast<std::size_t>(j)] * gs(j);
  }
  c.u_value = std::sqrt(std::max(0.0, gv.dot(c.fit.covariance * gv)));
  c.u_slope_per_C = std::sqrt(std::max(0.0, gs.dot(c.fit.covariance * gs)));
  c.usable = true;
  return c;
}

std::optional<Hysteresis> thermal_hysteresis(std::span<const double> temperature_C,
                                             std::span<const double> value, double match_C) {
  if (temperature_C.size() != value.size()) throw Error("temperatures and values differ in length");
  const std::size_t n = temperature_C.size();
  // Direction of each run: +1 when the temperature rose to it, -1 when it fell; the first run
  // takes the direction of the step that follows it.
  std::vector<int> dir(n, 0);
  for (std::size_t i = 1; i < n; ++i) {
    const double step = temperature_C[i] - temperature_C[i - 1];
    dir[i] = step > match_C ? 1 : step < -match_C ? -1 : dir[i - 1];
  }
  if (n > 1 && dir[0] == 0) dir[0] = dir[1];
  std::optional<Hysteresis> best;
  for (std::size_t i = 0; i < n; ++i) {
    if (dir[i] != 1) continue;
    for (std::size_t j = 0; j < n; ++j) {
      if (dir[j] != -1 || std::abs(temperature_C[i] - temperature_C[j]) > match_C) continue;
      const double d = value[i] - value[j];
      if (!best || std::abs(d) > std::abs(best->difference)) {
        best = Hysteresis{0.5 * (temperature_C[i] + temperature_C[j]), value[i], value[j], d};
      }
    }
  }
  return best;
}

}  // namespace accelcal::fit
