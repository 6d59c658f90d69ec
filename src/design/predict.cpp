#include "predict.hpp"

#include <fmt/format.h>
#include <array>
#include <cmath>
#include <map>

#include "accelcal/calibration/n_position_station.hpp"
#include "accelcal/calibration/station_model.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/core/units.hpp"
#include "accelcal/fit/n_position.hpp"
#include "accelcal/uncertainty/coverage.hpp"

namespace accelcal::design::detail {

namespace {

constexpr double kNoiseReference_V = 1e-6;  // a position mean's noise the model is built with

bool is_four_point(const std::vector<double>& p) {
  return p == std::vector<double>{0.0, 90.0, 180.0, 270.0};
}

double expected_output_V(const DesignSpec& spec, const calibration::Plan& plan, double angle_deg) {
  const auto a = model::gravity_components(plan.mounting, units::deg_to_rad(angle_deg),
                                           plan.level_angle_rad, plan.gravity.value_g());
  return model::output_voltage_V(spec.unit.coefficients, a, plan.resistor_ohm);
}

// The station model of a candidate, without reading noise (noise_V 0) or with it.
struct Models {
  calibration::StationModel quiet, noisy;
};

Models four_point_models(const calibration::Plan& plan, const std::vector<double>& v) {
  calibration::RunReadings quiet;
  for (std::size_t k = 0; k < 4; ++k) quiet.output_V[k] = v[k];
  calibration::RunReadings noisy = quiet;
  for (std::size_t k = 0; k < 4; ++k) {
    noisy.s_V[k] = kNoiseReference_V * std::sqrt(2.0);
    noisy.samples[k] = 2;
  }
  return {calibration::station_model(plan, quiet), calibration::station_model(plan, noisy)};
}

Models n_position_models(const calibration::Plan& plan, const std::vector<double>& angles,
                         const std::vector<double>& v, const std::vector<fit::Term>& terms) {
  std::vector<calibration::PositionVoltage> quiet, noisy;
  for (std::size_t i = 0; i < angles.size(); ++i) {
    quiet.push_back({angles[i], plan.mounting, v[i], std::nullopt, 1});
    noisy.push_back({angles[i], plan.mounting, v[i], kNoiseReference_V * std::sqrt(2.0), 2});
  }
  return {calibration::n_position_station_model(plan, quiet, terms),
          calibration::n_position_station_model(plan, noisy, terms)};
}

// The budget's components grouped by name (the ruling error of every position is one group),
// the largest of them.
Component largest_group(const uncertainty::OutputResult& out) {
  std::map<std::string, std::pair<double, int>> groups;  // name -> (variance, inputs)
  for (const auto& row : out.budget) {
    if (row.kind != uncertainty::BudgetRow::Kind::component) continue;
    auto& g = groups[row.component.empty() ? row.input : row.component];
    g.first += row.contribution * row.contribution;
    g.second += 1;
  }
  Component best;
  double best_var = -1.0;
  for (const auto& [name, g] : groups) {
    if (g.first <= best_var) continue;
    best_var = g.first;
    best.std_uncertainty = std::sqrt(g.first);
    best.name = name;
    if (g.second > 1) best.name += fmt::format(" (at {} positions)", g.second);
  }
  for (const auto& row : out.budget) {  // one input's component: name it with its input
    if (row.component == best.name && !row.component.empty()) {
      best.name = row.input + ": " + row.component;
    }
  }
  return best;
}

std::optional<std::size_t> output_index(const calibration::StationModel& m, model::Coefficient c) {
  for (std::size_t i = 0; i < m.output_names.size(); ++i) {
    if (m.output_names[i] == model::info(c).name) return i;
  }
  return std::nullopt;
}

// Why the positions do not identify every wanted term: the fit's own words.
std::string not_identified(const DesignSpec& spec, const fit::NPositionResult& r,
                           const std::vector<double>& angles) {
  std::string missing;
  for (const Target& t : spec.targets) {
    if (r.find(t.coefficient) == nullptr) {
      missing += (missing.empty() ? "" : ", ") + std::string(model::info(t.coefficient).name);
    }
  }
  if (missing.empty()) return {};
  std::string folds;
  for (const auto& c : r.combinations) folds += (folds.empty() ? "" : "; ") + c;
  return fmt::format("{} not identified by {} positions{}", missing, angles.size(),
                     folds.empty() ? "" : " (" + folds + ")");
}

}  // namespace

PositionSetParts position_set_parts(const DesignSpec& spec, const calibration::Plan& plan,
                                    const std::vector<double>& angles,
                                    const std::vector<model::Coefficient>& terms) {
  PositionSetParts out;
  std::vector<double> v, current;
  for (double a : angles) {
    v.push_back(expected_output_V(spec, plan, a));
    current.push_back(v.back() / plan.resistor_ohm);
    if (std::abs(v.back()) > plan.dmm_range.full_scale * (1.0 + 1e-9)) {
      out.reason = fmt::format("the reading at {} deg, {:.6g} V, is beyond the {} range", a,
                               v.back(), plan.dmm_range.name);
      return out;
    }
  }
  fit::NPositionOptions fo;
  fo.level_angle_rad = plan.level_angle_rad;
  fo.gravity_g = plan.gravity.value_g();
  fo.mounting = plan.mounting;
  if (!is_four_point(angles)) fo.terms = terms;
  fit::NPositionResult identified;
  try {
    identified = fit::fit_n_position(angles, current, fo);
  } catch (const Error& e) {
    out.reason = e.what();  // terms the positions cannot identify, named
    return out;
  }
  out.reason = not_identified(spec, identified, angles);
  if (!out.reason.empty()) return out;
  Models m;
  if (is_four_point(angles)) {
    m = four_point_models(plan, v);
  } else {
    std::vector<fit::Term> fitted;
    for (const auto& t : identified.terms) fitted.push_back(t.term);
    m = n_position_models(plan, angles, v, fitted);
  }
  out.fitted_terms = m.quiet.output_names;
  uncertainty::PropagationOptions o = calibration::propagation_options(plan);
  o.higher_order_auto_limit = 0;
  auto propagate = [&](const calibration::StationModel& sm, calibration::ErrorClass c) {
    return uncertainty::propagate(calibration::inputs_of_class(sm, c), {}, sm.function,
                                  sm.output_names, sm.output_units, o);
  };
  const auto sys = propagate(m.quiet, calibration::ErrorClass::systematic);
  const auto rnd = propagate(m.quiet, calibration::ErrorClass::random);
  const auto rnd_noisy = propagate(m.noisy, calibration::ErrorClass::random);
  for (const Target& t : spec.targets) {
    const auto k = output_index(m.quiet, t.coefficient);
    if (!k) {
      out.reason = fmt::format("{} is not an output of the {}-position model",
                               model::info(t.coefficient).name, angles.size());
      return out;
    }
    TargetParts p;
    p.u_systematic = sys.outputs[*k].std_uncertainty;
    p.dof_systematic = sys.outputs[*k].dof_eff;
    p.u_random_instruments = rnd.outputs[*k].std_uncertainty;
    const double noisy = rnd_noisy.outputs[*k].std_uncertainty;
    p.u_per_noise_V =
        std::sqrt(std::max(0.0, noisy * noisy - p.u_random_instruments * p.u_random_instruments)) /
        kNoiseReference_V;
    p.dominant = largest_group(sys.outputs[*k]);
    out.targets.push_back(p);
  }
  out.usable = true;
  return out;
}

namespace {

// The record's Allan deviation at tau, log-log between its taus; below the shortest as white
// noise (sigma ~ tau^-1/2), beyond the longest held at the longest's.
double allan_at(const std::vector<UnitSpec::AllanPoint>& a, double tau) {
  if (tau <= a.front().tau_s) return a.front().deviation_V * std::sqrt(a.front().tau_s / tau);
  for (std::size_t i = 1; i < a.size(); ++i) {
    if (tau <= a[i].tau_s) {
      const double f = std::log(tau / a[i - 1].tau_s) / std::log(a[i].tau_s / a[i - 1].tau_s);
      return std::exp(std::log(a[i - 1].deviation_V) +
                      f * (std::log(a[i].deviation_V) - std::log(a[i - 1].deviation_V)));
    }
  }
  return a.back().deviation_V;
}

}  // namespace

double position_noise_V(const DesignSpec& spec, const calibration::Plan& plan, double nplc,
                        int samples) {
  // With a record of the station's own output: its Allan deviation at the dwell, how much one
  // dwell's average differs from the next ([IEEE952] annex C; for white noise exactly the
  // standard deviation of an average).
  if (!spec.unit.allan.empty()) {
    return allan_at(spec.unit.allan, samples * nplc / spec.costs.line_hz);
  }
  const double volts_per_g = spec.unit.coefficients.k1_A_per_g * plan.resistor_ohm;
  const double integration_s = nplc / spec.costs.line_hz;
  const double unit_V = spec.unit.white_noise_g / std::sqrt(integration_s) * volts_per_g;
  const double dmm_V = spec.candidates.dmm_noise_V_at_1plc / std::sqrt(nplc);
  // The flicker floor of the Allan deviation, 0.664 B for a bias instability B ([IEEE952]
  // annex C): a position's mean is no better than it, however many readings.
  const double floor_V = 0.664 * spec.unit.bias_instability_g * volts_per_g;
  return std::sqrt((unit_V * unit_V + dmm_V * dmm_V) / samples + floor_V * floor_V);
}

Prediction predict(const Target& target, const TargetParts& parts, double noise_V, int runs,
                   const DesignSpec& spec, const calibration::Plan& plan) {
  const model::CoefficientInfo& info = model::info(target.coefficient);
  Prediction p;
  p.coefficient = target.coefficient;
  p.name = std::string(info.name);
  p.unit = std::string(info.unit);
  p.target = target.expanded;
  p.u_systematic = parts.u_systematic;
  p.dof_systematic = parts.dof_systematic;
  double unit_repeatability = 0.0;
  if (target.coefficient == model::Coefficient::k0) {
    unit_repeatability = spec.unit.repeatability_k0_g * info.from_si;
  } else if (target.coefficient == model::Coefficient::k1) {
    unit_repeatability =
        spec.unit.repeatability_k1_ppm * 1e-6 * spec.unit.coefficients.k1_A_per_g * info.from_si;
  }
  const double noise = parts.u_per_noise_V * noise_V;
  p.u_random_run = std::sqrt(parts.u_random_instruments * parts.u_random_instruments +
                             noise * noise + unit_repeatability * unit_repeatability);
  // As analysis::mean_uncertainty: the systematic part once, the random part over sqrt(n),
  // nu_eff by [JCGM100] eq. (G.2b), k from Student t ([JCGM100] G.3.4) or the plan's fixed k.
  const double u_random = p.u_random_run / std::sqrt(static_cast<double>(runs));
  p.std_uncertainty = std::hypot(p.u_systematic, u_random);
  const std::array<double, 2> u{p.u_systematic, u_random};
  const std::array<double, 2> dof{p.dof_systematic, uncertainty::kInfiniteDof};
  const double nu = uncertainty::welch_satterthwaite(p.std_uncertainty, u, dof);
  p.coverage_factor = plan.coverage_factor
                          ? *plan.coverage_factor
                          : uncertainty::coverage_factor(plan.coverage_probability, nu, true);
  p.expanded = p.coverage_factor * p.std_uncertainty;
  p.dominant = parts.dominant;
  return p;
}

}  // namespace accelcal::design::detail
