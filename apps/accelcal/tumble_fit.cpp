#include "tumble_fit.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <array>

#include "accelcal/core/check.hpp"
#include "accelcal/core/units.hpp"

namespace accelcal::cli {

std::vector<ReportedQuantity> reported_quantities(model::Mounting mounting) {
  const bool oa = mounting == model::Mounting::output_axis_along_head;
  return {
      {"k1_mA_per_g", "K1 (mA/g)", 1.0 / units::milli},
      {"k0_ug", "K0 (µg)", 1.0 / units::micro},
      {"k2_ug_per_g2", "K2 (µg/g²)", 1.0 / units::micro},
      {oa ? "delta_o_urad" : "delta_p_urad", oa ? "δo (µrad)" : "δp (µrad)", 1.0 / units::micro},
  };
}

double reported_value(const fit::FourPointResult& r, std::size_t index) {
  const std::array<double, 4> si{r.k1_A_per_g, r.k0_g, r.k2_g_per_g2, r.misalignment_rad};
  return si.at(index) * reported_quantities(r.mounting).at(index).from_si;
}

fit::FourPointOutputs four_point_outputs(const io::TumbleRun& run, double amperes_per_output_unit,
                                         double angle_tolerance_deg) {
  constexpr std::array<double, 4> nominal{0.0, 90.0, 180.0, 270.0};
  std::array<const io::PositionReading*, 4> at{};
  for (const auto& p : run.positions) {
    const int k = fit::four_point_position(p.angle_deg, angle_tolerance_deg);
    if (k < 0) {
      throw Error(fmt::format("angle {} deg of unit {} run {} is not a four-point position: "
                              "expected 0, 90, 180 or 270 deg within {} deg",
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
    const auto outputs =
        four_point_outputs(run, amperes_per_output, settings.options.angle_tolerance_deg);
    report.fits.push_back(
        {run.unit, run.run, fit::fit_four_point(outputs, settings.options), run.references});
  }

  const auto quantities = reported_quantities(settings.options.mounting);
  std::vector<std::string> units_in_order;
  for (const auto& f : report.fits) {
    if (std::find(units_in_order.begin(), units_in_order.end(), f.unit) == units_in_order.end()) {
      units_in_order.push_back(f.unit);
    }
  }
  for (const auto& unit : units_in_order) {
    for (std::size_t q = 0; q < quantities.size(); ++q) {
      std::vector<double> values;
      for (const auto& f : report.fits) {
        if (f.unit == unit && f.result.usable) values.push_back(reported_value(f.result, q));
      }
      if (values.empty()) continue;
      report.summaries.push_back({unit, quantities[q].key, stats::summarize(values),
                                  stats::population_std_deviation(values)});
    }
  }
  return report;
}

}  // namespace accelcal::cli
