// Threshold and resolution ([IEEE1293] §12.3): small input steps by tilting the head, each
// step's output change against the change its input should give.
#include <fmt/format.h>

#include <cmath>
#include <map>
#include <numbers>

#include "accelcal/analysis/static_tests.hpp"

namespace accelcal::analysis {

namespace {

struct PositionMean {
  double output_V = 0.0;
  double head_deg = 0.0;
  std::size_t n = 0;
};

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double deg_to_rad(double d) {
  return d * std::numbers::pi / 180.0;
}

// One step size about one input from its base and stepped positions' means. The change's
// standard uncertainty is Type A from the positions' means about their own group's mean
// (pooled), the applied input's from the encoder's counting error at both positions.
ThresholdStep evaluate_step(const std::vector<PositionMean>& base,
                            const std::vector<PositionMean>& stepped, double step_g,
                            double volts_per_g, double gravity_g, double u_angle_rad,
                            double fraction) {
  std::vector<double> bv, sv, bh, sh;
  for (const auto& p : base) bv.push_back(p.output_V), bh.push_back(p.head_deg);
  for (const auto& p : stepped) sv.push_back(p.output_V), sh.push_back(p.head_deg);
  const double b = mean(bv), s = mean(sv);
  double ss = 0.0;
  for (double x : bv) ss += (x - b) * (x - b);
  for (double x : sv) ss += (x - s) * (x - s);
  const double dof = static_cast<double>(bv.size() + sv.size()) - 2.0;
  const double sp = dof > 0 ? std::sqrt(ss / dof) : 0.0;
  ThresholdStep t;
  t.step_g = step_g;
  t.change_g = (s - b) / volts_per_g;
  t.u_change_g =
      sp / volts_per_g * std::sqrt(1.0 / static_cast<double>(bv.size()) + 1.0 / sv.size());
  const double theta_b = deg_to_rad(mean(bh)), theta_s = deg_to_rad(mean(sh));
  t.applied_g = gravity_g * (std::sin(theta_s) - std::sin(theta_b));
  t.u_applied_g = gravity_g * std::cos(theta_s) * std::sqrt(2.0) * u_angle_rad;
  if (t.applied_g != 0.0) {
    t.ratio = t.change_g / t.applied_g;
    t.u_ratio = std::hypot(t.u_change_g / t.applied_g, t.ratio * t.u_applied_g / t.applied_g);
  }
  t.passed = t.ratio >= fraction;
  return t;
}

// The smallest step from which every larger one passes, and the failing step below it.
void conclude(ThresholdInput& in) {
  std::size_t k = in.steps.size();
  while (k > 0 && in.steps[k - 1].passed) --k;
  if (k == in.steps.size()) return;
  in.result_g = in.steps[k].applied_g;
  in.u_result_g = in.steps[k].u_applied_g;
  if (k > 0) in.below_g = in.steps[k - 1].applied_g;
}

}  // namespace

ThresholdResult threshold(const std::vector<RecordReading>& readings, long run,
                          const calibration::Sequence::Threshold& spec, double volts_per_g,
                          double gravity_g, double u_angle_rad) {
  ThresholdResult r;
  r.run = run;
  r.fraction = spec.fraction;
  std::map<long, PositionMean> by_step;
  long first = -1;
  for (const RecordReading& x : readings) {
    if (x.repeat != run) continue;
    if (first < 0 || x.step < first) first = x.step;
    PositionMean& p = by_step[x.step];
    p.output_V += x.output_V;
    p.head_deg += x.head_deg.value_or(x.angle_deg);
    ++p.n;
  }
  const std::vector<calibration::ThresholdPoint> points = calibration::threshold_points(spec);
  // The run's positions are its steps first .. first + n - 1, in the plan's order (an imported
  // run numbered otherwise is not one the plan describes).
  const bool as_planned =
      by_step.size() == points.size() &&
      (by_step.empty() || by_step.rbegin()->first == first + static_cast<long>(points.size()) - 1);
  if (!as_planned) {
    r.reason = fmt::format("run {} has {} of the plan's {} positions, or not in its order", run,
                           by_step.size(), points.size());
    return r;
  }
  // groups[(input, step)] = (base positions, stepped positions)
  std::map<std::pair<std::size_t, std::size_t>,
           std::pair<std::vector<PositionMean>, std::vector<PositionMean>>>
      groups;
  for (std::size_t j = 0; j < points.size(); ++j) {
    PositionMean p = by_step.at(first + static_cast<long>(j));
    p.output_V /= static_cast<double>(p.n);
    p.head_deg /= static_cast<double>(p.n);
    auto& g = groups[{points[j].input, points[j].step}];
    (points[j].stepped ? g.second : g.first).push_back(p);
  }
  for (std::size_t i = 0; i < spec.inputs_g.size(); ++i) {
    ThresholdInput in;
    in.input_g = spec.inputs_g[i];
    in.kind = in.input_g == 0.0 ? "threshold" : "resolution";
    for (std::size_t k = 0; k < spec.steps_g.size(); ++k) {
      const auto& g = groups.at({i, k});
      in.steps.push_back(evaluate_step(g.first, g.second, spec.steps_g[k], volts_per_g, gravity_g,
                                       u_angle_rad, spec.fraction));
    }
    conclude(in);
    if (!in.result_g && r.reason.empty()) {
      r.reason = fmt::format(
          "about {:g} g even the largest step ({:g} ug) changes the output by less than {:g} of "
          "what it should: the {} lies above the steps planned",
          in.input_g, spec.steps_g.back() * 1e6, spec.fraction, in.kind);
    }
    r.inputs.push_back(std::move(in));
  }
  r.usable = r.reason.empty();
  return r;
}

}  // namespace accelcal::analysis
