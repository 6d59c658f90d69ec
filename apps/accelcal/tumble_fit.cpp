#include "tumble_fit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <map>
#include <unordered_map>

#include "accelcal/calibration/n_position_station.hpp"
#include "accelcal/core/check.hpp"
#include "accelcal/core/units.hpp"

namespace accelcal::cli {

std::vector<ReportedQuantity> reported_quantities(model::Mounting mounting) {
  const bool oa = mounting == model::Mounting::output_axis_along_head;
  return {
      {"k1_mA_per_g", 1.0 / units::milli},
      {"k0_ug", 1.0 / units::micro},
      {"k2_ug_per_g2", 1.0 / units::micro},
      {oa ? "delta_o_urad" : "delta_p_urad", 1.0 / units::micro},
  };
}

double reported_value(const fit::FourPointResult& r, std::size_t index) {
  const std::array<double, 4> si{r.k1_A_per_g, r.k0_g, r.k2_g_per_g2, r.misalignment_rad};
  return si.at(index) * reported_quantities(r.mounting).at(index).from_si;
}

std::string key_label(const std::string& key) {
  static const std::map<std::string, std::string> labels{
      {"k1_mA_per_g", "K1 (mA/g)"},     {"k0_ug", "K0 (µg)"},
      {"k2_ug_per_g2", "K2 (µg/g²)"},   {"k3_ug_per_g3", "K3 (µg/g³)"},
      {"kip_ug_per_g2", "Kip (µg/g²)"}, {"kio_ug_per_g2", "Kio (µg/g²)"},
      {"kpp_ug_per_g2", "Kpp (µg/g²)"}, {"koo_ug_per_g2", "Koo (µg/g²)"},
      {"delta_o_urad", "δo (µrad)"},    {"delta_p_urad", "δp (µrad)"}};
  const auto it = labels.find(key);
  return it == labels.end() ? key : it->second;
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
  if (p.mounting == "oa") return model::Mounting::output_axis_along_head;
  if (p.mounting == "pa") return model::Mounting::pendulous_axis_along_head;
  return otherwise;
}

RunFit fit_four_point_run(const io::TumbleRun& run, double amperes, const FitSettings& s,
                          model::Mounting mounting) {
  RunFit f;
  f.method = "four_point";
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
      f.values.push_back({q[k].key, reported_value(f.result, k), {}, {}, {}});
  }
  return f;
}

RunFit fit_n_position_run(const io::TumbleRun& run, double amperes, const FitSettings& s) {
  RunFit f;
  f.method = "n_position";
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
  o.gravity_g = s.options.gravity_g;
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
    const double k1_A_per_g = f.n_position->terms.front().value * units::milli;
    SequenceHysteresis h;
    double sum = 0.0;
    for (const auto& fw : run.positions) {
      if (fw.direction != "forward") continue;
      for (const auto& rv : run.positions) {
        if (rv.direction != "reverse" || rv.mounting != fw.mounting ||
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
  for (const auto& t : f.n_position->terms)
    f.values.push_back({t.key, t.value, t.std_uncertainty, t.std_uncertainty, {}});
  f.uncertainty_basis = "residuals";
  return f;
}

// The coefficients' uncertainty from the plan's instruments: the station's measurement model of
// the run propagated by the engine (first order: the model is linear but for the angles' sines).
void add_instrument_uncertainty(RunFit& f, const io::TumbleData& data, const io::TumbleRun& run,
                                const FitSettings& s) {
  const calibration::Plan& plan = *s.plan;
  calibration::StationModel m;
  if (f.method == "four_point") {
    calibration::Plan p = plan;
    p.mounting = f.mounting;
    m = calibration::station_model(p, four_point_readings(data, run));
  } else {
    require_voltages(data);
    std::vector<calibration::PositionVoltage> positions;
    for (const auto& p : run.positions) {
      positions.push_back(
          {p.angle_deg, mounting_of(p, s.options.mounting), p.mean_output, p.s_output, p.samples});
    }
    std::vector<fit::Term> terms;
    for (const auto& t : f.n_position->terms) terms.push_back(t.term);
    m = calibration::n_position_station_model(plan, positions, terms);
  }
  uncertainty::PropagationOptions o = calibration::propagation_options(plan);
  o.higher_order_auto_limit = 0;
  const auto result =
      uncertainty::propagate(m.inputs, {}, m.function, m.output_names, m.output_units, o);
  for (std::size_t k = 0; k < f.values.size(); ++k) {
    f.values[k].u_instruments = result.outputs.at(k).std_uncertainty;
    f.values[k].std_uncertainty = f.values[k].u_instruments;
  }
  f.uncertainty_basis = "instruments";
}

}  // namespace

FitReport fit_tumble_data(const io::TumbleData& data, const FitSettings& settings) {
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

  FitReport report;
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
    RunFit f = four ? fit_four_point_run(run, amperes_per_output, settings, first)
                    : fit_n_position_run(run, amperes_per_output, settings);
    f.unit = run.unit;
    f.run = run.run;
    if (settings.plan != nullptr && f.usable) add_instrument_uncertainty(f, data, run, settings);
    f.references = run.references;
    report.fits.push_back(std::move(f));
  }

  // Group the runs by unit once (files may hold thousands of units).
  std::vector<std::string> units_in_order;
  std::unordered_map<std::string, std::vector<std::size_t>> runs_of;
  for (std::size_t i = 0; i < report.fits.size(); ++i) {
    auto [it, inserted] = runs_of.try_emplace(report.fits[i].unit);
    if (inserted) units_in_order.push_back(report.fits[i].unit);
    it->second.push_back(i);
  }
  for (const auto& unit : units_in_order) {
    const auto& idx = runs_of[unit];
    std::vector<std::string> keys;
    for (std::size_t i : idx) {
      if (!report.fits[i].usable) continue;
      for (const auto& v : report.fits[i].values) {
        if (std::find(keys.begin(), keys.end(), v.key) == keys.end()) keys.push_back(v.key);
      }
    }
    for (const auto& key : keys) {
      std::vector<double> values;
      for (std::size_t i : idx) {
        if (!report.fits[i].usable) continue;
        if (const KeyedValue* v = report.fits[i].find(key)) values.push_back(v->value);
      }
      report.summaries.push_back(
          {unit, key, stats::summarize(values), stats::population_std_deviation(values)});
    }
  }
  return report;
}

void use_plan(FitSettings& settings, const calibration::Plan& plan) {
  settings.plan = &plan;
  settings.resistance_ohm = plan.resistor_ohm;
  settings.options.level_angle_rad = plan.level_angle_rad;
  settings.options.gravity_g = plan.gravity_g;
  settings.options.mounting = plan.mounting;
}

bool all_four_point(const FitReport& report) {
  return std::all_of(report.fits.begin(), report.fits.end(),
                     [](const RunFit& f) { return f.method == "four_point"; });
}

}  // namespace accelcal::cli
