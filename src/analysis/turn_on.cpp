#include "accelcal/analysis/turn_on.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "accelcal/analysis/turn_on_json.hpp"
#include "accelcal/stats/summary.hpp"
#include "accelcal/stats/variance_test.hpp"

namespace accelcal::analysis {

namespace {

// The standard deviation of one position's mean output from the readings' scatter, pooled over
// every position of the runs ([ISO5725-2] §7.4.4: the repeatability variance pooled over cells),
// V. Empty when no position has more than one reading.
std::optional<double> pooled_position_sd(const io::TumbleData& data,
                                         const std::vector<long>& runs) {
  double ss = 0.0, dof = 0.0, n = 0.0;
  int positions = 0;
  for (const auto& r : data.runs) {
    if (std::find(runs.begin(), runs.end(), r.run) == runs.end()) continue;
    for (const auto& p : r.positions) {
      if (!p.s_output || p.samples < 2) continue;
      const double k = static_cast<double>(p.samples) - 1.0;
      ss += k * *p.s_output * *p.s_output;
      dof += k;
      n += static_cast<double>(p.samples);
      ++positions;
    }
  }
  if (dof <= 0.0) return std::nullopt;
  return std::sqrt(ss / dof) / std::sqrt(n / positions);
}

// [ISO5725-2] §7.4.5: the between-group component, never below zero.
TurnOnQuantity quantity(const std::string& key, std::vector<double> values, double s_in_run) {
  TurnOnQuantity q;
  q.key = key;
  q.values = std::move(values);
  const stats::Summary summary = stats::summarize(q.values);  // n >= 3 here: s is there
  q.mean = summary.mean;
  q.s_between = *summary.s;
  q.s_in_run = s_in_run;
  auto component = [&](double s) { return std::sqrt(std::max(0.0, s * s - s_in_run * s_in_run)); };
  q.sigma_turn_on = component(q.s_between);
  const stats::SdInterval ci =
      stats::sd_confidence_interval(q.s_between, static_cast<double>(q.values.size() - 1));
  q.sigma_lower = component(ci.lower);
  q.sigma_upper = component(ci.upper);
  return q;
}

}  // namespace

TurnOnRepeatability turn_on_repeatability(const io::TumbleData& data, const FitResult& fits,
                                          double resistance_ohm, double gravity_g) {
  TurnOnRepeatability t;
  std::vector<double> k0, k1;
  for (const auto& f : fits.fits) {
    if (t.unit.empty()) t.unit = f.unit;
    if (f.unit != t.unit) {
      t.notes.push_back(fmt::format("unit {} run {} left out: one unit per test", f.unit, f.run));
      continue;
    }
    if (!f.usable || f.method != FitMethod::four_point) {
      t.notes.push_back(fmt::format("run {} left out: {}", f.run,
                                    f.usable ? "not a four-point tumble" : f.reason));
      continue;
    }
    t.runs.push_back(f.run);
    k0.push_back(f.result.k0_g * 1e6);
    k1.push_back(f.result.k1_A_per_g * 1e3);
  }
  t.turn_ons = static_cast<int>(t.runs.size());
  if (t.turn_ons < 3) {
    t.reason = fmt::format("{} usable turn-on(s): the spread needs at least 3", t.turn_ons);
    return t;
  }
  const std::optional<double> sd_V = pooled_position_sd(data, t.runs);
  if (!sd_V) t.notes.push_back("no position has two readings: the in-run part is taken as 0");
  // A run's K1 = (I90 − I270) / 2g and K0 = (I0 + I180) / 2 K1 at θ0 = 0 (docs/conventions.md):
  // each a difference or sum of two position means, so √2 σ_I over 2g, or over 2 K1.
  const double sd_A = sd_V.value_or(0.0) / resistance_ohm;
  const double k1_mean_A_per_g = stats::summarize(k1).mean * 1e-3;
  t.quantities.push_back(
      quantity("k0_ug", k0, std::sqrt(2.0) * sd_A / (2.0 * k1_mean_A_per_g) * 1e6));
  TurnOnQuantity q1 = quantity("k1_mA_per_g", k1, std::sqrt(2.0) * sd_A / (2.0 * gravity_g) * 1e3);
  q1.sigma_turn_on_ppm = q1.sigma_turn_on / q1.mean * 1e6;
  t.quantities.push_back(q1);
  t.usable = true;
  return t;
}

Json turn_on_json(const TurnOnRepeatability& t) {
  Json q = Json::array();
  for (const auto& x : t.quantities) {
    Json j{{"quantity", x.key},
           {"values", x.values},
           {"mean", x.mean},
           {"s_between", x.s_between},
           {"s_in_run", x.s_in_run},
           {"sigma_turn_on", x.sigma_turn_on},
           {"sigma_turn_on_interval_95", {x.sigma_lower, x.sigma_upper}}};
    j["sigma_turn_on_ppm"] = x.sigma_turn_on_ppm ? Json(*x.sigma_turn_on_ppm) : Json(nullptr);
    q.push_back(j);
  }
  return {{"unit", t.unit},
          {"turn_ons", t.turn_ons},
          {"runs", t.runs},
          {"usable", t.usable},
          {"reason", t.usable ? Json(nullptr) : Json(t.reason)},
          {"quantities", q},
          {"notes", t.notes},
          {"method",
           "each run after a power cycle; per turn-on the four-point K0 and K1; sigma_turn_on = "
           "sqrt(s_between^2 - s_in_run^2) (ISO 5725-2 7.4)"}};
}

Json turn_on_section(const io::TumbleData& data, const CalibrationResult& analysis,
                     const calibration::Plan& plan) {
  if (plan.test != calibration::StaticTest::turn_on) return nullptr;
  const double r = analysis.settings.resistance_ohm.value_or(plan.resistor_ohm);
  return turn_on_json(
      turn_on_repeatability(data, analysis.fit, r, analysis.settings.gravity.value_g()));
}

}  // namespace accelcal::analysis
