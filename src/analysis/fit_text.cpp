#include "accelcal/analysis/fit_text.hpp"

#include "accelcal/core/rounding.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "accelcal/analysis/analysis_json.hpp"
#include "accelcal/core/gravity.hpp"
#include "accelcal/fit/four_point.hpp"
#include "accelcal/io/table.hpp"

namespace accelcal::analysis {

using analysis::KeyedValue;
using analysis::reference_quantity_index;

namespace {

// Digits shown per reported quantity in tables (JSON always carries full precision).
std::string format_value(const std::string& key, double v) {
  return key == "k1_mA_per_g" ? fmt::format("{:.9f}", v) : fmt::format("{:.3f}", v);
}

std::string format_spread(double v) {
  return fmt::format("{:.3g}", v);
}

}  // namespace

void print_fit_table(std::ostream& out, const FitResult& report, model::Mounting mounting) {
  const auto quantities = analysis::reported_quantities(mounting);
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
  io::Table t;
  t.column("unit", io::Align::left).column("run");
  for (const auto& k : keys) t.column(analysis::key_label(k));
  // One difference column per reference column of the file.
  std::vector<std::string> ref_columns;
  for (const auto& f : report.fits) {
    for (const auto& ref : f.references) {
      const auto q = reference_quantity_index(ref, mounting);
      if (!q) continue;
      if (std::find(ref_columns.begin(), ref_columns.end(), ref.column) == ref_columns.end()) {
        ref_columns.push_back(ref.column);
        // "K1 − paper (mA/g)": the difference from the file's reference column, in the
        // quantity's unit (the column's own name, K1_paper_mA_per_g, was the heading before).
        const std::string label = analysis::key_label(quantities[*q].key);
        const auto unit_at = label.find(" (");
        t.column(label.substr(0, unit_at) + " − " + ref.label +
                 (unit_at == std::string::npos ? "" : label.substr(unit_at)));
      }
    }
  }
  bool any_unusable = false;
  for (const auto& f : report.fits) {
    std::vector<io::TableCell> cells{f.unit, std::to_string(f.run)};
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
  io::print_text(out, t);
  if (any_unusable) {
    out << "\n  Not usable:\n";
    for (const auto& f : report.fits) {
      if (!f.usable) out << "    unit " << f.unit << " run " << f.run << ": " << f.reason << '\n';
    }
  }
}

void print_uncertainty_table(std::ostream& out, const FitResult& report) {
  std::vector<std::string> keys;
  bool any = false;
  for (const auto& f : report.fits) {
    any = any || f.uncertainty_basis != analysis::UncertaintyBasis::none;
    for (const auto& v : f.values) {
      if (std::find(keys.begin(), keys.end(), v.key) == keys.end()) keys.push_back(v.key);
    }
  }
  if (!any) return;
  out << "\nStandard uncertainties of the coefficients (u; from the instruments through the "
         "uncertainty engine when a plan is given, else from the residuals):\n";
  io::Table t;
  t.column("unit", io::Align::left).column("run").column("from", io::Align::left);
  for (const auto& k : keys) t.column("u " + analysis::key_label(k));
  for (const auto& f : report.fits) {
    if (f.uncertainty_basis == analysis::UncertaintyBasis::none) continue;
    std::vector<io::TableCell> cells{f.unit, std::to_string(f.run), to_string(f.uncertainty_basis)};
    for (const auto& k : keys) {
      const KeyedValue* v = f.find(k);
      cells.push_back(v != nullptr && v->std_uncertainty ? format_spread(*v->std_uncertainty)
                                                         : "—");
    }
    t.row(std::move(cells));
  }
  io::print_text(out, t);
}

void print_summary_table(std::ostream& out, const FitResult& report) {
  bool warm = false, with_u = false;
  for (const auto& s : report.summaries) {
    warm = warm || s.temperature_C.has_value();
    with_u = with_u || s.mean.has_value();
  }
  io::Table t;
  t.column("unit", io::Align::left);
  if (warm) t.column("°C");
  t.column("quantity", io::Align::left).column("n").column("mean").column("s (n−1)");
  t.column("s/√n");
  if (with_u) t.column("U of the mean").column("k").column("U of one run");
  t.column("min").column("max").column("range");
  auto opt = [](const std::optional<double>& v) { return v ? format_spread(*v) : "—"; };
  for (const auto& s : report.summaries) {
    std::vector<io::TableCell> cells{s.unit};
    if (warm) cells.push_back(s.temperature_C ? fmt::format("{:.1f}", *s.temperature_C) : "");
    // A mean stated with its U: U to two significant digits and the mean to its place
    // ([JCGM100] 7.2.6); without a U, to the quantity's usual digits.
    const std::string mean =
        s.mean ? rounding::round_result(s.summary.mean, s.mean->expanded_uncertainty).value
               : format_value(s.quantity, s.summary.mean);
    cells.insert(cells.end(), {s.quantity, std::to_string(s.summary.n), mean, opt(s.summary.s),
                               opt(s.summary.s_mean)});
    if (with_u) {
      cells.push_back(s.mean ? rounding::uncertainty_text(s.mean->expanded_uncertainty) : "");
      cells.push_back(s.mean ? fmt::format("{:.3g}", s.mean->coverage_factor) : "");
      cells.push_back(s.one_run ? rounding::uncertainty_text(s.one_run->expanded_uncertainty) : "");
    }
    cells.insert(cells.end(),
                 {format_value(s.quantity, s.summary.min), format_value(s.quantity, s.summary.max),
                  format_spread(s.summary.range)});
    t.row(std::move(cells));
  }
  io::print_text(out, t);
  if (with_u) {
    out << "\n  U of the mean: its systematic components once, its random ones through s/√n of "
           "the runs or, where larger, the budget's random part over √n; U of one run: the "
           "largest of the runs' own.\n";
  }
  for (const auto& w : report.warnings) out << "\n  warning: " << w << '\n';
}

void print_calibration_fit(std::ostream& out, const io::TumbleData& data,
                           const CalibrationResult& result, const std::string& method) {
  const FitResult& report = result.fit;
  const FitOptions& settings = result.settings;
  out << "accelcal fit: " << data.file << " ("
      << (data.form == io::TumbleForm::long_form ? "long" : "wide") << " form, outputs in "
      << data.output_unit << ")\n"
      << "  method " << method
      << (method == "auto" ? " (four-point closed form below 8 positions, else N-position)" : "")
      << "; ";
  if (settings.resistance_ohm) out << "R = " << *settings.resistance_ohm << " ohm, ";
  out << "theta0 = " << settings.options.level_angle_rad << " rad, "
      << gravity::describe(settings.gravity) << ", mounting "
      << model::to_string(settings.options.mounting);
  bool file_mountings = false;
  for (const auto& f : report.fits) file_mountings = file_mountings || f.both_mountings;
  if (file_mountings) out << " (runs in both mountings: as the file's mounting column says)";
  out << "\n  coefficients per " << gravity::basis_text(settings.gravity) << "\n\n";
  print_fit_table(out, report, settings.options.mounting);
  print_uncertainty_table(out, report);
  out << "\nRepeatability per unit (Type A, s with divisor n − 1, JCGM 100 4.2):\n";
  print_summary_table(out, report);
  for (const auto& f : report.fits) {
    if (!f.n_position) continue;
    for (const auto& w : f.n_position->warnings) {
      out << "\nUnit " << f.unit << " run " << f.run << ": warning: " << w << '\n';
    }
  }
  bool any_four = false;
  for (const auto& f : report.fits) {
    any_four = any_four || f.method == FitMethod::four_point;
    if (f.n_position && !f.n_position->combinations.empty()) {
      std::string names;
      for (const auto& t : f.n_position->not_identified) names += (names.empty() ? "" : ", ") + t;
      out << "\nUnit " << f.unit << " run " << f.run << ": not identified " << names
          << "; reported combinations:\n";
      for (const auto& c : f.n_position->combinations) out << "  - " << c << '\n';
    }
  }
  if (any_four) {
    out << "\nWhat four points cannot separate:\n";
    for (const auto& l : fit::four_point_limitations(settings.options.mounting)) {
      out << "  - " << l << '\n';
    }
  }
}

}  // namespace accelcal::analysis
