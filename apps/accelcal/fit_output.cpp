#include "fit_output.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "text_table.hpp"

namespace accelcal::cli {

namespace {

// Digits shown per reported quantity in tables (JSON always carries full precision).
std::string format_quantity(std::size_t index, double v) {
  return index == 0 ? fmt::format("{:.9f}", v) : fmt::format("{:.3f}", v);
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
  const auto quantities = reported_quantities(f.result.mounting);
  Json j{{"unit", f.unit}, {"run", f.run}, {"method", "four_point"}, {"usable", f.result.usable}};
  j["reason"] = f.result.usable ? Json(nullptr) : Json(f.result.reason);
  for (std::size_t q = 0; q < quantities.size(); ++q) {
    j[quantities[q].key] = f.result.usable ? Json(reported_value(f.result, q)) : Json(nullptr);
  }
  Json refs = Json::array();
  for (const auto& ref : f.references) {
    const auto q = reference_quantity_index(ref, f.result.mounting);
    Json r{{"column", ref.column}, {"label", ref.label}};
    if (q) {
      const double value = ref.value_si * quantities[*q].from_si;
      r["quantity"] = quantities[*q].key;
      r["value"] = value;
      r["difference"] =
          f.result.usable ? Json(reported_value(f.result, *q) - value) : Json(nullptr);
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
  for (const auto& f : report.fits) fits.push_back(fit_json(f));
  Json summaries = Json::array();
  for (const auto& s : report.summaries) summaries.push_back(summary_json(s));
  return Json{{"input", std::move(input)},
              {"fits", std::move(fits)},
              {"summaries", std::move(summaries)},
              {"limitations", fit::four_point_limitations(settings.options.mounting)}};
}

void print_fit_table(std::ostream& out, const FitReport& report, model::Mounting mounting) {
  const auto quantities = reported_quantities(mounting);
  TextTable t;
  t.column("unit", TextTable::Align::left).column("run");
  for (const auto& q : quantities) t.column(q.label);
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
    for (std::size_t q = 0; q < quantities.size(); ++q) {
      cells.push_back(f.result.usable ? format_quantity(q, reported_value(f.result, q)) : "—");
    }
    for (const auto& column : ref_columns) {
      std::string cell = "";
      for (const auto& ref : f.references) {
        const auto q = reference_quantity_index(ref, mounting);
        if (ref.column == column && q && f.result.usable) {
          cell =
              format_spread(reported_value(f.result, *q) - ref.value_si * quantities[*q].from_si);
        }
      }
      cells.push_back(cell);
    }
    any_unusable = any_unusable || !f.result.usable;
    t.row(std::move(cells));
  }
  t.print(out);
  if (any_unusable) {
    out << "\n  Not usable:\n";
    for (const auto& f : report.fits) {
      if (!f.result.usable)
        out << "    unit " << f.unit << " run " << f.run << ": " << f.result.reason << '\n';
    }
  }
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
    const std::size_t q = s.quantity == "k1_mA_per_g" ? 0 : 1;
    auto opt = [](const std::optional<double>& v) { return v ? format_spread(*v) : "—"; };
    t.row({s.unit, s.quantity, std::to_string(s.summary.n), format_quantity(q, s.summary.mean),
           opt(s.summary.s), opt(s.summary.s_mean), format_quantity(q, s.summary.min),
           format_quantity(q, s.summary.max), format_spread(s.summary.range)});
  }
  t.print(out);
}

}  // namespace accelcal::cli
