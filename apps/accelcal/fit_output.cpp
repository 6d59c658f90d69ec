#include "fit_output.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "text_table.hpp"

namespace accelcal::cli {

namespace {

// Digits shown per reported quantity in tables (JSON always carries full precision).
std::string format_value(const std::string& key, double v) {
  return key == "k1_mA_per_g" ? fmt::format("{:.9f}", v) : fmt::format("{:.3f}", v);
}

std::string format_spread(double v) {
  return fmt::format("{:.3g}", v);
}

}  // namespace

std::optional<std::size_t> reference_quantity_index(const io::ReferenceValue& ref,
                                                    model::Mounting mounting) {
  if (ref.quantity == "K1") return 0;
  if (ref.quantity == "K0") return 1;
  if (ref.quantity == "K2") return 2;
  if (ref.quantity == "delta_o" && mounting == model::Mounting::output_axis_along_head) return 3;
  return std::nullopt;
}

Json json_number(const std::optional<double>& v) {
  return v ? Json(*v) : Json(nullptr);
}

Json summary_json(const QuantitySummary& s) {
  return Json{{"unit", s.unit},
              {"quantity", s.quantity},
              {"n", s.summary.n},
              {"mean", s.summary.mean},
              {"s", json_number(s.summary.s)},
              {"s_mean", json_number(s.summary.s_mean)},
              {"min", s.summary.min},
              {"max", s.summary.max},
              {"range", s.summary.range},
              {"population_std_deviation", s.population_std_deviation}};
}

Json fit_json(const RunFit& f) {
  const model::Mounting mounting = f.mounting;
  Json j{{"unit", f.unit},
         {"run", f.run},
         {"method", f.method},
         {"mounting", f.mounting_name()},
         {"usable", f.usable}};
  j["reason"] = f.usable ? Json(nullptr) : Json(f.reason);
  if (f.method == "four_point") {
    for (const auto& q : reported_quantities(mounting)) {
      const KeyedValue* v = f.find(q.key);
      j[q.key] = v != nullptr ? Json(v->value) : Json(nullptr);
    }
  } else {
    for (const auto& v : f.values) j[v.key] = v.value;
    const auto& n = *f.n_position;
    j["combinations"] = n.combinations;
    j["not_identified"] = n.not_identified;
    j["positions"] = n.positions;
    j["condition_number"] = n.condition;
    j["warnings"] = n.warnings;
    j["dof"] = n.dof;
    j["residual_std_uA"] = n.residual_std_A * 1e6;
    Json res = Json::array();
    for (double r : n.residuals_A) res.push_back(r * 1e6);
    j["residuals_uA"] = std::move(res);
    j["studentized_residuals"] = n.studentized_residuals;
    Json harmonics = Json::array();
    for (std::size_t k = 0; k < n.residual_harmonics_A.size(); ++k) {
      harmonics.push_back(
          Json{{"harmonic", k + 1}, {"amplitude_uA", n.residual_harmonics_A[k] * 1e6}});
    }
    j["residual_harmonics"] = std::move(harmonics);
    j["hysteresis"] = f.hysteresis ? Json{{"pairs", f.hysteresis->pairs},
                                          {"largest_ug", f.hysteresis->largest_ug},
                                          {"at_angle_deg", f.hysteresis->at_angle_deg},
                                          {"mean_ug", f.hysteresis->mean_ug}}
                                   : Json(nullptr);
    Json out = Json::array();
    for (std::size_t i = 0; i < n.outliers.size(); ++i) {
      if (n.outliers[i]) out.push_back(i);
    }
    j["outliers"] = std::move(out);
  }
  j["uncertainty_basis"] = f.uncertainty_basis;
  if (f.uncertainty_basis != "none") {
    Json used = Json::object(), residuals = Json::object(), instruments = Json::object();
    for (const auto& v : f.values) {
      used[v.key] = json_number(v.std_uncertainty);
      residuals[v.key] = json_number(v.u_residuals);
      instruments[v.key] = json_number(v.u_instruments);
    }
    j["std_uncertainty"] = std::move(used);
    if (f.n_position) j["u_residuals"] = std::move(residuals);
    if (f.uncertainty_basis == "instruments") j["u_instruments"] = std::move(instruments);
  }
  const auto quantities = reported_quantities(mounting);
  Json refs = Json::array();
  for (const auto& ref : f.references) {
    const auto q = reference_quantity_index(ref, mounting);
    Json r{{"column", ref.column}, {"label", ref.label}};
    if (q) {
      const double value = ref.value_si * quantities[*q].from_si;
      const KeyedValue* v = f.find(quantities[*q].key);
      r["quantity"] = quantities[*q].key;
      r["value"] = value;
      r["difference"] = f.usable && v != nullptr ? Json(v->value - value) : Json(nullptr);
    } else {
      r["quantity"] = nullptr;
      r["value"] = ref.value_si;
      r["difference"] = nullptr;
    }
    refs.push_back(std::move(r));
  }
  j["references"] = std::move(refs);
  return j;
}

Json fit_report_json(const io::TumbleData& data, const FitSettings& settings,
                     const FitReport& report) {
  Json input{{"file", data.file},
             {"form", data.form == io::TumbleForm::long_form ? "long" : "wide"},
             {"output_unit", data.output_unit},
             {"resistance_ohm", json_number(settings.resistance_ohm)},
             {"level_angle_rad", settings.options.level_angle_rad},
             {"gravity_g", settings.options.gravity_g},
             {"mounting", model::to_string(settings.options.mounting)},
             {"angle_tolerance_deg", settings.options.angle_tolerance_deg}};
  Json fits = Json::array();
  for (std::size_t i = 0; i < report.fits.size(); ++i) {
    Json f = fit_json(report.fits[i]);
    // The position means the fit used, in the file's output unit (fits and runs correspond).
    Json observations = Json::array();
    for (const auto& p : data.runs.at(i).positions) {
      observations.push_back(Json{{"angle_deg", p.angle_deg},
                                  {"direction", p.direction},
                                  {"mounting", p.mounting},
                                  {"mean_output", p.mean_output},
                                  {"samples", p.samples},
                                  {"temperature_C", json_number(p.temperature_C)}});
    }
    f["observations"] = std::move(observations);
    fits.push_back(std::move(f));
  }
  Json summaries = Json::array();
  for (const auto& s : report.summaries) summaries.push_back(summary_json(s));
  return Json{{"input", std::move(input)},
              {"fits", std::move(fits)},
              {"summaries", std::move(summaries)},
              {"limitations", fit::four_point_limitations(settings.options.mounting)}};
}

void print_fit_table(std::ostream& out, const FitReport& report, model::Mounting mounting) {
  const auto quantities = reported_quantities(mounting);
  // Columns: every reported key, in order of first appearance.
  std::vector<std::string> keys;
  for (const auto& f : report.fits) {
    for (const auto& v : f.values) {
      if (std::find(keys.begin(), keys.end(), v.key) == keys.end()) keys.push_back(v.key);
    }
  }
  if (keys.empty()) {
    for (const auto& q : quantities) keys.push_back(q.key);
  }
  TextTable t;
  t.column("unit", TextTable::Align::left).column("run");
  for (const auto& k : keys) t.column(key_label(k));
  // One difference column per reference column of the file.
  std::vector<std::string> ref_columns;
  for (const auto& f : report.fits) {
    for (const auto& ref : f.references) {
      if (!reference_quantity_index(ref, mounting)) continue;
      if (std::find(ref_columns.begin(), ref_columns.end(), ref.column) == ref_columns.end()) {
        ref_columns.push_back(ref.column);
        t.column("− " + ref.column);
      }
    }
  }
  bool any_unusable = false;
  for (const auto& f : report.fits) {
    std::vector<std::string> cells{f.unit, std::to_string(f.run)};
    for (const auto& k : keys) {
      const KeyedValue* v = f.find(k);
      cells.push_back(f.usable && v != nullptr ? format_value(k, v->value) : "—");
    }
    for (const auto& column : ref_columns) {
      std::string cell;
      for (const auto& ref : f.references) {
        const auto q = reference_quantity_index(ref, mounting);
        const KeyedValue* v = q ? f.find(quantities[*q].key) : nullptr;
        if (ref.column == column && v != nullptr && f.usable) {
          cell = format_spread(v->value - ref.value_si * quantities[*q].from_si);
        }
      }
      cells.push_back(cell);
    }
    any_unusable = any_unusable || !f.usable;
    t.row(std::move(cells));
  }
  t.print(out);
  if (any_unusable) {
    out << "\n  Not usable:\n";
    for (const auto& f : report.fits) {
      if (!f.usable) out << "    unit " << f.unit << " run " << f.run << ": " << f.reason << '\n';
    }
  }
}

void print_uncertainty_table(std::ostream& out, const FitReport& report) {
  std::vector<std::string> keys;
  bool any = false;
  for (const auto& f : report.fits) {
    any = any || f.uncertainty_basis != "none";
    for (const auto& v : f.values) {
      if (std::find(keys.begin(), keys.end(), v.key) == keys.end()) keys.push_back(v.key);
    }
  }
  if (!any) return;
  out << "\nStandard uncertainties of the coefficients (u; from the instruments through the "
         "uncertainty engine when a plan is given, else from the residuals):\n";
  TextTable t;
  t.column("unit", TextTable::Align::left).column("run").column("from", TextTable::Align::left);
  for (const auto& k : keys) t.column("u " + key_label(k));
  for (const auto& f : report.fits) {
    if (f.uncertainty_basis == "none") continue;
    std::vector<std::string> cells{f.unit, std::to_string(f.run), f.uncertainty_basis};
    for (const auto& k : keys) {
      const KeyedValue* v = f.find(k);
      cells.push_back(v != nullptr && v->std_uncertainty ? format_spread(*v->std_uncertainty)
                                                         : "—");
    }
    t.row(std::move(cells));
  }
  t.print(out);
}

void print_summary_table(std::ostream& out, const FitReport& report) {
  TextTable t;
  t.column("unit", TextTable::Align::left)
      .column("quantity", TextTable::Align::left)
      .column("n")
      .column("mean")
      .column("s (n−1)")
      .column("s/√n")
      .column("min")
      .column("max")
      .column("range");
  for (const auto& s : report.summaries) {
    auto opt = [](const std::optional<double>& v) { return v ? format_spread(*v) : "—"; };
    t.row({s.unit, s.quantity, std::to_string(s.summary.n),
           format_value(s.quantity, s.summary.mean), opt(s.summary.s), opt(s.summary.s_mean),
           format_value(s.quantity, s.summary.min), format_value(s.quantity, s.summary.max),
           format_spread(s.summary.range)});
  }
  t.print(out);
}

}  // namespace accelcal::cli
