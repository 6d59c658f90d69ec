#include "accelcal/analysis/tumble_fit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>

#include "accelcal/calibration/n_position_station.hpp"
#include "accelcal/core/check.hpp"
#include "accelcal/core/units.hpp"
#include "accelcal/uncertainty/coverage.hpp"

namespace accelcal::analysis {

std::vector<ReportedQuantity> reported_quantities(model::Mounting mounting) {
  using model::Coefficient;
  const bool oa = mounting == model::Mounting::output_axis_along_head;
  std::vector<ReportedQuantity> out;
  for (Coefficient c : {Coefficient::k1, Coefficient::k0, Coefficient::k2,
                        oa ? Coefficient::delta_o : Coefficient::delta_p}) {
    const auto& i = model::info(c);
    out.push_back({i.key.data(), i.from_si});
  }
  return out;
}

double reported_value(const fit::FourPointResult& r, std::size_t index) {
  const std::array<double, 4> si{r.k1_A_per_g, r.k0_g, r.k2_g_per_g2, r.misalignment_rad};
  return si.at(index) * reported_quantities(r.mounting).at(index).from_si;
}

std::string key_label(const std::string& key) {
  const model::CoefficientInfo* c = model::coefficient_by_key(key);
  return c ? model::label(*c) : key;
}

std::string RunFit::mounting_name() const {
  return both_mountings ? "both" : std::string(model::to_string(mounting));
}

const KeyedValue* RunFit::find(const std::string& key) const {
  for (const auto& v : values) {
    if (v.key == key) return &v;
  }
  return nullptr;
}

fit::FourPointOutputs four_point_outputs(const io::TumbleRun& run, double amperes_per_output_unit,
                                         double angle_tolerance_deg) {
  constexpr std::array<double, 4> nominal{0.0, 90.0, 180.0, 270.0};
  std::array<const io::PositionReading*, 4> at{};
  for (const auto& p : run.positions) {
    const int k = fit::four_point_position(p.angle_deg, angle_tolerance_deg);
    if (k < 0) {
      throw Error(fmt::format("angle {} deg of unit {} run {} is not a four-point position: "
                              "expected 0, 90, 180 or 270 deg within {} deg (for other positions "
                              "use --method n-position)",
                              p.angle_deg, run.unit, run.run, angle_tolerance_deg),
                  p.where);
    }
    if (at[k] != nullptr) {
      throw Error(fmt::format("duplicate angle: {} deg and {} deg (line {}) of unit {} run {} "
                              "both fall on the {} deg position",
                              p.angle_deg, at[k]->angle_deg, at[k]->where.line, run.unit, run.run,
                              nominal[k]),
                  p.where);
    }
    at[k] = &p;
  }
  for (std::size_t k = 0; k < 4; ++k) {
    if (at[k] == nullptr) {
      // The angle field of the run's first row: where the run's positions are listed.
      const SourceLocation where = run.positions.empty() ? run.where : run.positions.front().where;
      throw Error(fmt::format("missing angle: unit {} run {} has no reading at {} deg; a "
                              "four-point tumble needs 0, 90, 180 and 270 deg",
                              run.unit, run.run, nominal[k]),
                  where);
    }
  }
  return {
      at[0]->mean_output * amperes_per_output_unit, at[1]->mean_output * amperes_per_output_unit,
      at[2]->mean_output * amperes_per_output_unit, at[3]->mean_output * amperes_per_output_unit};
}

namespace {

void require_voltages(const io::TumbleData& data) {
  if (data.output_kind != units::OutputKind::voltage) {
    throw Error(
        "the station's model has a DMM reading the voltage across the sampling "
        "resistor, but " +
        data.file + " holds currents: give voltages (output_V, E90_mV, ...)");
  }
}

}  // namespace

calibration::RunReadings four_point_readings(const io::TumbleData& data, const io::TumbleRun& run) {
  require_voltages(data);
  const double tolerance_deg = fit::FourPointOptions{}.angle_tolerance_deg;
  four_point_outputs(run, 1.0, tolerance_deg);  // checks the positions, naming any culprit
  calibration::RunReadings r;
  for (const auto& p : run.positions) {
    const auto k = static_cast<std::size_t>(fit::four_point_position(p.angle_deg, tolerance_deg));
    r.output_V[k] = p.mean_output;
    r.s_V[k] = p.s_output;
    r.samples[k] = p.samples;
  }
  return r;
}

namespace {

model::Mounting mounting_of(const io::PositionReading& p, model::Mounting otherwise) {
  return p.mounting.value_or(otherwise);
}

// A coefficient as the fit reports it; u_residuals: from an N-position fit's residuals.
KeyedValue keyed(std::string key, double value, std::optional<double> u_residuals) {
  KeyedValue v;
  if (const model::CoefficientInfo* info = model::coefficient_by_key(key)) v.coefficient = info->id;
  v.key = std::move(key);
  v.value = value;
  v.std_uncertainty = u_residuals;
  v.u_residuals = u_residuals;
  return v;
}

// Bounds no reading of a pendulous servo accelerometer can reach: a DMM's overload value
// (±9.9E+37 on 34401A-class meters) or a mislabelled unit, never an output to fit. A mean beyond
// kOverload holds an overload value among its samples, whatever their number.
constexpr double kOverload = 1e30;
constexpr double kLargestCurrent_A = 0.1;  // servo units give a few mA at 1 g, 30 mA at most
constexpr double kOverRange = 1.2;         // a DMM reads to 120 % of its range
constexpr double kColdest_C = -100.0, kHottest_C = 250.0;

// Why a position's readings cannot be fitted, if they cannot: not finite, the overload value,
// beyond any servo accelerometer's output, beyond the plan's DMM range, or a temperature no
// calibration is made at.
std::optional<std::string> implausible(const io::PositionReading& p, double amperes, bool voltages,
                                       const FitOptions& s) {
  const double v = p.mean_output;
  const std::string at = fmt::format("the position at {:g} deg", p.angle_deg);
  if (!std::isfinite(v)) return at + " has an output that is not a finite number";
  if (std::abs(v) >= kOverload) {
    return fmt::format(
        "{} reads {:.3g}: a DMM's overload value (9.9E+37) among its samples, "
        "or beyond any reading",
        at, v);
  }
  if (std::abs(v * amperes) > kLargestCurrent_A) {
    return fmt::format(
        "{} reads {:.4g} A, beyond any servo accelerometer's output ({:g} A): check "
        "the output's unit and the resistor",
        at, v * amperes, kLargestCurrent_A);
  }
  if (voltages && s.plan != nullptr && std::abs(v) > kOverRange * s.plan->dmm_range.full_scale) {
    return fmt::format("{} reads {:.6g} V, beyond the plan's DMM range ({})", at, v,
                       s.plan->dmm_range.name);
  }
  if (p.temperature_C && !(*p.temperature_C >= kColdest_C && *p.temperature_C <= kHottest_C)) {
    return fmt::format("{} has a temperature of {:.4g} °C, outside {:g} to {:g} °C", at,
                       *p.temperature_C, kColdest_C, kHottest_C);
  }
  return std::nullopt;
}

// A run one of whose positions cannot be fitted: not usable, with the position's reason.
std::optional<RunFit> implausible_run(const io::TumbleRun& run, double amperes, bool voltages,
                                      const FitOptions& s, bool four, model::Mounting mounting) {
  for (const auto& p : run.positions) {
    const auto why = implausible(p, amperes, voltages, s);
    if (!why) continue;
    RunFit f;
    f.method = four ? FitMethod::four_point : FitMethod::n_position;
    f.mounting = mounting;
    f.usable = false;
    f.reason = *why + " (" + to_string(p.where) + ")";
    if (!four) {
      f.n_position = fit::NPositionResult{};
      f.n_position->usable = false;
      f.n_position->reason = f.reason;
    }
    return f;
  }
  return std::nullopt;
}

RunFit fit_four_point_run(const io::TumbleRun& run, double amperes, const FitOptions& s,
                          model::Mounting mounting) {
  RunFit f;
  f.method = FitMethod::four_point;
  f.mounting = mounting;
  const auto outputs = four_point_outputs(run, amperes, s.options.angle_tolerance_deg);
  fit::FourPointOptions options = s.options;
  options.mounting = mounting;
  f.result = fit::fit_four_point(outputs, options);
  f.usable = f.result.usable;
  f.reason = f.result.reason;
  if (f.usable) {
    const auto q = reported_quantities(mounting);
    for (std::size_t k = 0; k < q.size(); ++k)
      f.values.push_back(keyed(q[k].key, reported_value(f.result, k), std::nullopt));
  }
  return f;
}

RunFit fit_n_position_run(const io::TumbleRun& run, double amperes, const FitOptions& s) {
  RunFit f;
  f.method = FitMethod::n_position;
  std::vector<double> angles, currents;
  std::vector<model::Mounting> mountings;
  for (const auto& p : run.positions) {
    angles.push_back(p.angle_deg);
    currents.push_back(p.mean_output * amperes);
    mountings.push_back(mounting_of(p, s.options.mounting));
  }
  f.mounting = mountings.front();
  f.both_mountings = std::any_of(mountings.begin(), mountings.end(),
                                 [&](model::Mounting m) { return m != f.mounting; });
  fit::NPositionOptions o;
  o.level_angle_rad = s.options.level_angle_rad;
  o.gravity_g = s.gravity.value_g();
  o.mounting = s.options.mounting;
  o.terms = s.terms;
  try {
    f.n_position = fit::fit_n_position(angles, currents, mountings, o);
  } catch (const Error& e) {
    if (e.where()) throw;
    throw Error(fmt::format("unit {} run {}: {}", run.unit, run.run, e.message()), run.where);
  }
  f.usable = f.n_position->usable;
  f.reason = f.n_position->reason;
  // Hysteresis between the forward and reverse sequences at the angles both visit.
  if (f.usable) {
    const double k1_A_per_g = f.n_position->terms.front().value;
    SequenceHysteresis h;
    double sum = 0.0;
    for (const auto& fw : run.positions) {
      if (fw.direction != model::Direction::forward) continue;
      for (const auto& rv : run.positions) {
        if (rv.direction != model::Direction::reverse || rv.mounting != fw.mounting ||
            std::abs(rv.angle_deg - fw.angle_deg) > 1e-9)
          continue;
        const double d_ug = (rv.mean_output - fw.mean_output) * amperes / k1_A_per_g / units::micro;
        ++h.pairs;
        sum += d_ug;
        if (std::abs(d_ug) >= std::abs(h.largest_ug)) {
          h.largest_ug = d_ug;
          h.at_angle_deg = fw.angle_deg;
        }
      }
    }
    if (h.pairs > 0) {
      h.mean_ug = sum / static_cast<double>(h.pairs);
      f.hysteresis = h;
    }
  }
  // The fit is in SI; the run's values are in their keys' units, as the documents write them.
  for (const auto& t : f.n_position->terms)
    f.values.push_back(keyed(t.key, t.reported(), t.reported_std_uncertainty()));
  f.uncertainty_basis = UncertaintyBasis::residuals;
  return f;
}

// The station's measurement model of a fitted run, from the plan's instruments.
calibration::StationModel run_station_model(const RunFit& f, const io::TumbleData& data,
                                            const io::TumbleRun& run, const FitOptions& s) {
  const calibration::Plan& plan = *s.plan;
  if (f.method == FitMethod::four_point) {
    calibration::Plan p = plan;
    p.mounting = f.mounting;
    return calibration::station_model(p, four_point_readings(data, run));
  }
  require_voltages(data);
  std::vector<calibration::PositionVoltage> positions;
  for (const auto& p : run.positions) {
    positions.push_back(
        {p.angle_deg, mounting_of(p, s.options.mounting), p.mean_output, p.s_output, p.samples});
  }
  std::vector<fit::Term> terms;
  for (const auto& t : f.n_position->terms) terms.push_back(t.term);
  return calibration::n_position_station_model(plan, positions, terms);
}

// The rows of a budget of the systematic components alone, each with its source in the model.
std::vector<SystematicPart> systematic_parts(const calibration::StationModel& m,
                                             const uncertainty::OutputResult& out) {
  std::vector<SystematicPart> parts;
  for (const auto& row : out.budget) {
    if (row.kind != uncertainty::BudgetRow::Kind::component || row.contribution == 0.0) continue;
    for (std::size_t i = 0; i < m.inputs.size(); ++i) {
      if (m.inputs[i].name != row.input) continue;
      for (std::size_t c = 0; c < m.inputs[i].components.size(); ++c) {
        if (m.inputs[i].components[c].name == row.component &&
            m.classes[i][c] == calibration::ErrorClass::systematic) {
          parts.push_back({m.sources[i][c], row.contribution});
        }
      }
    }
  }
  return parts;
}

// The coefficients' uncertainty from the plan's instruments: the station's measurement model of
// the run propagated by the engine, all components and then each class alone. The four-point
// model is small enough for the second-order terms the plan's options ask for; an N-position
// model (inputs per position) is taken to first order, its model being linear but for the
// angles' sines.
void add_instrument_uncertainty(RunFit& f, const io::TumbleData& data, const io::TumbleRun& run,
                                const FitOptions& s) {
  const calibration::StationModel m = run_station_model(f, data, run, s);
  uncertainty::PropagationOptions o = calibration::propagation_options(*s.plan);
  if (f.method != FitMethod::four_point) o.higher_order_auto_limit = 0;
  auto propagate = [&](const std::vector<uncertainty::Input>& inputs) {
    return uncertainty::propagate(inputs, {}, m.function, m.output_names, m.output_units, o);
  };
  auto all = propagate(m.inputs);
  o.higher_order_auto_limit = 0;
  const auto systematic =
      propagate(calibration::inputs_of_class(m, calibration::ErrorClass::systematic));
  const auto random = propagate(calibration::inputs_of_class(m, calibration::ErrorClass::random));
  for (std::size_t k = 0; k < f.values.size(); ++k) {
    const auto& out = all.outputs.at(k);
    KeyedValue& v = f.values[k];
    v.u_instruments = out.std_uncertainty;
    v.std_uncertainty = out.std_uncertainty;
    v.expanded_uncertainty = out.expanded_uncertainty;
    v.coverage_factor = out.coverage_factor;
    v.dof_eff = out.dof_eff;
    v.u_systematic = systematic.outputs.at(k).std_uncertainty;
    v.dof_systematic = systematic.outputs.at(k).dof_eff;
    v.systematic_parts = systematic_parts(m, systematic.outputs.at(k));
    v.u_random = random.outputs.at(k).std_uncertainty;
  }
  f.instrument_result = std::move(all);
  f.uncertainty_basis = UncertaintyBasis::instruments;
}

std::optional<double> run_temperature(const io::TumbleRun& run) {
  double sum = 0.0;
  for (const auto& p : run.positions) {
    if (!p.temperature_C) return std::nullopt;
    sum += *p.temperature_C;
  }
  if (run.positions.empty()) return std::nullopt;
  return sum / static_cast<double>(run.positions.size());
}

// The summaries of one quantity over a group's usable runs, with the uncertainty of one run and
// of the mean when the runs have it from a plan.
QuantitySummary summarise(const FitResult& report, const RunGroup& g, const std::string& key,
                          const FitOptions& s) {
  std::vector<double> values;
  std::vector<KeyedValue> with_u;
  std::optional<RunUncertainty> one_run;
  for (std::size_t i : g.runs) {
    const RunFit& f = report.fits[i];
    const KeyedValue* v = f.usable ? f.find(key) : nullptr;
    if (v == nullptr) continue;
    values.push_back(v->value);
    if (v->expanded_uncertainty) {
      with_u.push_back(*v);
      if (!one_run || *v->expanded_uncertainty > one_run->expanded_uncertainty)
        one_run = RunUncertainty{*v->u_instruments, *v->coverage_factor, *v->expanded_uncertainty};
    }
  }
  QuantitySummary q;
  q.unit = g.unit;
  q.temperature_C = g.temperature_C;
  for (std::size_t i : g.runs) q.runs.push_back(report.fits[i].run);
  q.quantity = key;
  if (const model::CoefficientInfo* info = model::coefficient_by_key(key)) q.coefficient = info->id;
  q.summary = stats::summarize(values);
  q.population_std_deviation = stats::population_std_deviation(values);
  if (s.plan != nullptr && !with_u.empty() && with_u.size() == values.size()) {
    const auto o = calibration::propagation_options(*s.plan);
    q.one_run = one_run;
    q.mean =
        mean_uncertainty(values, with_u, o.coverage_probability, o.coverage_factor, o.truncate_dof);
  }
  return q;
}

// A plan's nominal output far from a unit's own: its nominal budget (and the published
// arithmetic) describe another unit, so say so, once per unit. The readings' uncertainties scale
// with the readings, so beyond 20 % the nominal U is visibly not this unit's.
void check_nominal_output(FitResult& report, const io::TumbleData& data, const FitOptions& s) {
  if (s.plan == nullptr || data.output_kind != units::OutputKind::voltage) return;
  const double nominal_V = s.plan->nominal_output_V;
  std::vector<std::string> warned;
  for (const QuantitySummary& q : report.summaries) {
    if (q.coefficient != model::Coefficient::k1 || q.summary.n == 0) continue;
    if (std::find(warned.begin(), warned.end(), q.unit) != warned.end()) continue;
    const double own_V =
        q.summary.mean * units::milli * s.plan->gravity.value_g() * s.plan->resistor_ohm;
    if (std::abs(own_V - nominal_V) <= 0.2 * nominal_V) continue;
    warned.push_back(q.unit);
    report.warnings.push_back(fmt::format(
        "unit {}: its output at 1 g is {} V, the plan's nominal_output_V {} V: the plan's "
        "nominal budget is of another unit; each run's and each mean's uncertainty here is "
        "evaluated at the unit's own readings",
        q.unit, format_number(own_V), format_number(nominal_V)));
    const double ratio = own_V / nominal_V;
    if (ratio > 2.0 || ratio < 0.5) {
      report.warnings.push_back(fmt::format(
          "unit {}: K1 is {:.3g} times the plan's nominal: unless the unit is of another model "
          "than the plan's, check the output columns' unit (values in mV labelled uV read 1000 "
          "times smaller) and the sampling resistor",
          q.unit, ratio));
    }
  }
}

// Coefficients no pendulous servo accelerometer has: a mislabelled column is the usual cause
// (one output in V among mV ones gives a bias of tenths of g).
constexpr double kImplausibleK0_ug = 1e5;  // 0.1 g
constexpr double kImplausibleK2_ug = 1e4;  // 1 %/g
void check_plausibility(FitResult& report) {
  for (const QuantitySummary& q : report.summaries) {
    if (q.summary.n == 0) continue;
    const double m = std::abs(q.summary.mean);
    if (q.coefficient == model::Coefficient::k0 && m > kImplausibleK0_ug) {
      report.warnings.push_back(fmt::format(
          "unit {}: |K0| = {:.4g} µg is above 0.1 g, implausible for a servo accelerometer: check "
          "the output columns' units (one mislabelled column shifts the bias)",
          q.unit, m));
    } else if (q.coefficient == model::Coefficient::k2 && m > kImplausibleK2_ug) {
      report.warnings.push_back(fmt::format(
          "unit {}: |K2| = {:.4g} µg/g² is above 1 %/g, implausible for a servo accelerometer: "
          "check the output columns' units and the angles",
          q.unit, m));
    }
  }
}

}  // namespace

namespace {

// Each source's contribution averaged over the runs (0 in a run without it), scaled so that
// the squares add up to u_systematic², the mean's systematic part.
std::vector<SystematicPart> averaged_parts(std::span<const KeyedValue> runs, double u_systematic) {
  std::vector<SystematicPart> parts;
  for (const KeyedValue& v : runs) {
    for (const SystematicPart& p : v.systematic_parts) {
      auto it = std::find_if(parts.begin(), parts.end(),
                             [&](const SystematicPart& q) { return q.source == p.source; });
      if (it == parts.end()) it = parts.insert(parts.end(), {p.source, 0.0});
      it->contribution += p.contribution / static_cast<double>(runs.size());
    }
  }
  double sum = 0.0;
  for (const auto& p : parts) sum += p.contribution * p.contribution;
  if (sum > 0.0) {
    for (auto& p : parts) p.contribution *= u_systematic / std::sqrt(sum);
  }
  return parts;
}

}  // namespace

const char* to_string(FitMethod m) {
  switch (m) {
    case FitMethod::automatic:
      return "automatic";
    case FitMethod::four_point:
      return "four_point";
    case FitMethod::n_position:
      return "n_position";
  }
  return "?";
}

const char* to_string(UncertaintyBasis b) {
  switch (b) {
    case UncertaintyBasis::none:
      return "none";
    case UncertaintyBasis::instruments:
      return "instruments";
    case UncertaintyBasis::residuals:
      return "residuals";
  }
  return "?";
}

const char* to_string(RandomBasis b) {
  return b == RandomBasis::observed_spread ? "observed_spread" : "budget";
}

// [JCGM100] 4.2.3 (s/sqrt(n), nu = n - 1), 5.1.2 (the sum of the squares), eq. (G.2b) and
// G.3.4 (k from Student t).
MeanUncertainty mean_uncertainty(std::span<const double> values, std::span<const KeyedValue> runs,
                                 double coverage_probability, std::optional<double> fixed_k,
                                 bool truncate_dof) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  MeanUncertainty m;
  double dof_sys_sum = 0.0;
  for (const KeyedValue& v : runs) {
    m.u_systematic += v.u_systematic.value_or(0.0);
    dof_sys_sum += v.dof_systematic.value_or(inf);
  }
  const double n = static_cast<double>(runs.size());
  m.u_systematic /= n;
  m.dof_systematic = dof_sys_sum / n;
  m.systematic_parts = averaged_parts(runs, m.u_systematic);
  // The random part: the runs' s / sqrt(n), or the budget's random part over sqrt(n) where that
  // is larger, so that runs which happen to agree closely are not credited with less scatter
  // than the station's random effects allow.
  double u_random_run = 0.0;
  for (const KeyedValue& v : runs) u_random_run += v.u_random.value_or(0.0);
  u_random_run /= n;
  m.u_random = u_random_run / std::sqrt(n);
  m.dof_random = inf;
  m.random_basis = RandomBasis::budget;
  const stats::Summary s = stats::summarize(std::vector<double>(values.begin(), values.end()));
  if (s.s_mean && *s.s_mean > m.u_random) {
    m.u_random = *s.s_mean;
    m.dof_random = static_cast<double>(s.dof());
    m.random_basis = RandomBasis::observed_spread;
  }
  m.std_uncertainty = std::hypot(m.u_systematic, m.u_random);
  const std::array<double, 2> parts{m.u_systematic, m.u_random};
  const std::array<double, 2> dofs{m.dof_systematic, m.dof_random};
  m.dof_eff = uncertainty::welch_satterthwaite(m.std_uncertainty, parts, dofs);
  m.coverage_factor =
      fixed_k ? *fixed_k
              : uncertainty::coverage_factor(coverage_probability, m.dof_eff, truncate_dof);
  m.expanded_uncertainty = m.coverage_factor * m.std_uncertainty;
  return m;
}

std::vector<RunGroup> group_runs(const io::TumbleData& data, double set_point_tolerance_C) {
  check::positive(set_point_tolerance_C, "set_point_tolerance_C");
  std::vector<std::string> units_in_order;
  std::unordered_map<std::string, std::vector<std::size_t>> runs_of;
  for (std::size_t i = 0; i < data.runs.size(); ++i) {
    auto [it, inserted] = runs_of.try_emplace(data.runs[i].unit);
    if (inserted) units_in_order.push_back(data.runs[i].unit);
    it->second.push_back(i);
  }
  std::vector<RunGroup> groups;
  for (const auto& unit : units_in_order) {
    std::vector<std::pair<double, std::size_t>> warm;  // (temperature, run)
    RunGroup room{unit, std::nullopt, {}};
    for (std::size_t i : runs_of[unit]) {
      if (const auto t = run_temperature(data.runs[i])) {
        warm.emplace_back(*t, i);
      } else {
        room.runs.push_back(i);
      }
    }
    if (!room.runs.empty()) groups.push_back(std::move(room));
    std::stable_sort(warm.begin(), warm.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    // A chain of temperatures each within the tolerance of the last is one set point.
    for (std::size_t k = 0; k < warm.size(); ++k) {
      if (k == 0 || warm[k].first - warm[k - 1].first > set_point_tolerance_C)
        groups.push_back({unit, 0.0, {}});
      groups.back().runs.push_back(warm[k].second);
    }
    for (auto& g : groups) {
      if (g.unit != unit || !g.temperature_C) continue;
      double sum = 0.0;
      for (std::size_t i : g.runs) sum += *run_temperature(data.runs[i]);
      g.temperature_C = sum / static_cast<double>(g.runs.size());
      std::sort(g.runs.begin(), g.runs.end());
    }
  }
  return groups;
}

FitResult fit_tumble_data(const io::TumbleData& data, const FitOptions& given) {
  // The fits' gravity is the stated one's value: one state, derived here.
  FitOptions settings = given;
  settings.options.gravity_g = given.gravity.value_g();
  settings.options.validate();
  double amperes_per_output = 1.0;
  if (data.output_kind == units::OutputKind::voltage) {
    if (!settings.resistance_ohm) {
      throw Error("the outputs in " + data.file +
                  " are voltages: give the sampling resistor with --resistance-ohm R");
    }
    check::positive(*settings.resistance_ohm, "--resistance-ohm");
    amperes_per_output = 1.0 / *settings.resistance_ohm;
  } else if (settings.resistance_ohm) {
    check::positive(*settings.resistance_ohm, "--resistance-ohm");
  }

  FitResult report;
  for (const auto& run : data.runs) {
    // Automatic: the N-position fit for runs of 8 or more positions (a multi-position tumble)
    // or in both mountings; otherwise the four-point closed form, which checks its four
    // positions strictly, so that a missing or stray reading is reported rather than fitted
    // around.
    const model::Mounting first = mounting_of(run.positions.front(), settings.options.mounting);
    const bool both = std::any_of(run.positions.begin(), run.positions.end(), [&](const auto& p) {
      return mounting_of(p, settings.options.mounting) != first;
    });
    if (both && settings.method == FitMethod::four_point) {
      throw Error(fmt::format("unit {} run {} has positions in both mountings: the four-point "
                              "closed form takes one mounting (use --method n-position)",
                              run.unit, run.run),
                  run.where);
    }
    const bool four =
        settings.method == FitMethod::four_point ||
        (settings.method == FitMethod::automatic && run.positions.size() < 8 && !both);
    const bool voltages = data.output_kind == units::OutputKind::voltage;
    std::optional<RunFit> refused =
        implausible_run(run, amperes_per_output, voltages, settings, four, first);
    RunFit f = refused ? std::move(*refused)
               : four  ? fit_four_point_run(run, amperes_per_output, settings, first)
                       : fit_n_position_run(run, amperes_per_output, settings);
    f.unit = run.unit;
    f.run = run.run;
    if (settings.plan != nullptr && f.usable) add_instrument_uncertainty(f, data, run, settings);
    f.references = run.references;
    f.temperature_C = run_temperature(run);
    report.fits.push_back(std::move(f));
  }

  report.groups = group_runs(data, settings.set_point_tolerance_C);
  for (const RunGroup& g : report.groups) {
    std::vector<std::string> keys;  // every reported key of the group, in order
    for (std::size_t i : g.runs) {
      if (!report.fits[i].usable) continue;
      for (const auto& v : report.fits[i].values) {
        if (std::find(keys.begin(), keys.end(), v.key) == keys.end()) keys.push_back(v.key);
      }
    }
    for (const auto& key : keys) report.summaries.push_back(summarise(report, g, key, settings));
  }
  check_nominal_output(report, data, settings);
  check_plausibility(report);
  return report;
}

void use_plan(FitOptions& settings, const calibration::Plan& plan) {
  settings.plan = &plan;
  settings.resistance_ohm = plan.resistor_ohm;
  settings.options.level_angle_rad = plan.level_angle_rad;
  settings.gravity = plan.gravity;
  settings.options.mounting = plan.mounting;
  if (!plan.fit_terms.empty()) settings.terms = plan.fit_terms;
}

bool all_four_point(const FitResult& report) {
  return std::all_of(report.fits.begin(), report.fits.end(),
                     [](const RunFit& f) { return f.method == FitMethod::four_point; });
}

}  // namespace accelcal::analysis
