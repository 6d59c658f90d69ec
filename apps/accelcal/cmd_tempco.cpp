// `accelcal tempco FILE`: scale-factor and bias temperature coefficients from runs at several
// temperatures, with thermal hysteresis.
#include <fmt/format.h>

#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "accelcal/analysis/tumble_fit.hpp"
#include "accelcal/fit/temperature.hpp"
#include "commands.hpp"
#include "text_table.hpp"

namespace accelcal::cli {

namespace {

using Json = nlohmann::ordered_json;

struct TempcoArgs {
  std::string file;
  std::optional<double> resistance_ohm;
  int degree = 1;
  double reference_C = 25.0;
  bool json = false;
  std::string encoding;
};

struct UnitCurves {
  std::string unit;
  std::vector<double> temperature_C, k1_mA_per_g, k0_ug;
  fit::TemperatureCurve k1, k0;
  std::optional<fit::Hysteresis> k1_hysteresis, k0_hysteresis;
};

Json curve_json(const fit::TemperatureCurve& c) {
  Json coeffs = Json::array();
  for (std::size_t j = 0; j < c.fit.coefficients.size(); ++j) {
    coeffs.push_back({{"name", "B" + std::to_string(j)},
                      {"value", c.fit.coefficients[j]},
                      {"std_uncertainty", c.fit.std_uncertainty[j]}});
  }
  return Json{{"usable", c.usable},
              {"reason", c.usable ? Json(nullptr) : Json(c.reason)},
              {"coefficients", std::move(coeffs)},
              {"residual_std", c.fit.residual_std},
              {"value_at_reference", c.value},
              {"value_std_uncertainty", c.u_value},
              {"slope_per_C", c.slope_per_C},
              {"slope_std_uncertainty", c.u_slope_per_C}};
}

Json hysteresis_json(const std::optional<fit::Hysteresis>& h) {
  if (!h) return nullptr;
  return Json{{"temperature_C", h->temperature_C},
              {"rising", h->rising},
              {"falling", h->falling},
              {"difference", h->difference}};
}

int run_tempco(const TempcoArgs& a) {
  const io::TumbleData data = io::read_tumble_csv_file(a.file, a.encoding);
  analysis::FitSettings settings;
  settings.resistance_ohm = a.resistance_ohm;
  const analysis::FitReport report = analysis::fit_tumble_data(data, settings);
  std::vector<UnitCurves> units;
  for (std::size_t i = 0; i < data.runs.size(); ++i) {
    const auto& run = data.runs[i];
    const auto& f = report.fits[i];
    double t = 0.0;
    for (const auto& p : run.positions) {
      if (!p.temperature_C) {
        throw Error("no temperature for unit " + run.unit + " run " + std::to_string(run.run) +
                        ": the file needs a temperature_C column",
                    run.where);
      }
      t += *p.temperature_C / static_cast<double>(run.positions.size());
    }
    if (!f.usable) continue;
    auto it = std::find_if(units.begin(), units.end(),
                           [&](const UnitCurves& u) { return u.unit == run.unit; });
    if (it == units.end()) {
      units.push_back({run.unit, {}, {}, {}, {}, {}, {}, {}});
      it = units.end() - 1;
    }
    it->temperature_C.push_back(t);
    it->k1_mA_per_g.push_back(f.find("k1_mA_per_g")->value);
    it->k0_ug.push_back(f.find("k0_ug")->value);
  }
  for (auto& u : units) {
    u.k1 = fit::temperature_curve(u.temperature_C, u.k1_mA_per_g, a.degree, a.reference_C);
    u.k0 = fit::temperature_curve(u.temperature_C, u.k0_ug, a.degree, a.reference_C);
    u.k1_hysteresis = fit::thermal_hysteresis(u.temperature_C, u.k1_mA_per_g);
    u.k0_hysteresis = fit::thermal_hysteresis(u.temperature_C, u.k0_ug);
  }
  if (a.json) {
    Json out = Json::array();
    for (const auto& u : units) {
      // Scale-factor coefficient relative to K1 at the reference (ppm/degC); K1's own
      // uncertainty is left out of the ratio's (it is far smaller).
      const double ppm = u.k1.usable ? u.k1.slope_per_C / u.k1.value * 1e6 : 0.0;
      const double u_ppm = u.k1.usable ? u.k1.u_slope_per_C / u.k1.value * 1e6 : 0.0;
      out.push_back(
          Json{{"unit", u.unit},
               {"runs", u.temperature_C.size()},
               {"reference_C", a.reference_C},
               {"k1_mA_per_g", curve_json(u.k1)},
               {"k0_ug", curve_json(u.k0)},
               {"scale_factor_tc_ppm_per_C", u.k1.usable ? Json(ppm) : Json(nullptr)},
               {"scale_factor_tc_std_uncertainty", u.k1.usable ? Json(u_ppm) : Json(nullptr)},
               {"bias_tc_ug_per_C", u.k0.usable ? Json(u.k0.slope_per_C) : Json(nullptr)},
               {"bias_tc_std_uncertainty", u.k0.usable ? Json(u.k0.u_slope_per_C) : Json(nullptr)},
               {"k1_hysteresis_mA_per_g", hysteresis_json(u.k1_hysteresis)},
               {"k0_hysteresis_ug", hysteresis_json(u.k0_hysteresis)}});
    }
    std::cout << Json{{"file", data.file}, {"degree", a.degree}, {"units", std::move(out)}}.dump(2)
              << '\n';
    return 0;
  }
  std::cout << "accelcal tempco: " << data.file << ", degree " << a.degree << " in T, reference "
            << a.reference_C << " degC\n\n";
  TextTable t;
  t.column("unit", TextTable::Align::left)
      .column("runs")
      .column("K1 at ref (mA/g)")
      .column("SF TC (ppm/°C)")
      .column("K0 at ref (µg)")
      .column("bias TC (µg/°C)")
      .column("K1 hysteresis (ppm)")
      .column("K0 hysteresis (µg)");
  for (const auto& u : units) {
    auto pm = [](double v, double s, const char* f) {
      return fmt::format(fmt::runtime(std::string(f) + " ± {:.2g}"), v, s);
    };
    t.row({u.unit, std::to_string(u.temperature_C.size()),
           u.k1.usable ? pm(u.k1.value, u.k1.u_value, "{:.8f}") : u.k1.reason,
           u.k1.usable ? pm(u.k1.slope_per_C / u.k1.value * 1e6,
                            u.k1.u_slope_per_C / u.k1.value * 1e6, "{:.3f}")
                       : "—",
           u.k0.usable ? pm(u.k0.value, u.k0.u_value, "{:.2f}") : u.k0.reason,
           u.k0.usable ? pm(u.k0.slope_per_C, u.k0.u_slope_per_C, "{:.3f}") : "—",
           u.k1_hysteresis && u.k1.usable
               ? fmt::format("{:.3g} at {:g} °C", u.k1_hysteresis->difference / u.k1.value * 1e6,
                             u.k1_hysteresis->temperature_C)
               : "—",
           u.k0_hysteresis ? fmt::format("{:.3g} at {:g} °C", u.k0_hysteresis->difference,
                                         u.k0_hysteresis->temperature_C)
                           : "—"});
  }
  t.print(std::cout);
  return 0;
}

}  // namespace

void add_tempco_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<TempcoArgs>();
  CLI::App* cmd = app.add_subcommand(
      "tempco", "Scale-factor and bias temperature coefficients, and thermal hysteresis");
  cmd->add_option("FILE", args->file, "Tumble data with a temperature_C column (docs/formats.md)")
      ->required();
  cmd->add_option("--resistance-ohm", args->resistance_ohm, "Sampling resistor R in ohm");
  cmd->add_option("--degree", args->degree, "Degree in T of the curves (default 1)")
      ->check(CLI::Range(1, 4));
  cmd->add_option("--reference-C", args->reference_C, "Reference temperature, degC (default 25)");
  cmd->add_flag("--json", args->json, "Write JSON instead of tables");
  cmd->add_option(
      "--encoding", args->encoding,
      "The data file's character encoding if not UTF-8 (an iconv name: gbk, latin1, ...)");
  cmd->footer(
      "Example:\n"
      "  accelcal tempco examples/long-form/sn3003-temperature.csv --resistance-ohm 500 --degree "
      "2");
  cmd->callback([args, &action] { action = [args] { return run_tempco(*args); }; });
}

}  // namespace accelcal::cli
