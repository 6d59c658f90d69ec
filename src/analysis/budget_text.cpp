#include "accelcal/analysis/budget_text.hpp"

#include <fmt/format.h>

#include "accelcal/analysis/uncertainty_text.hpp"
#include "accelcal/core/rounding.hpp"
#include "accelcal/core/units.hpp"
#include "accelcal/io/table.hpp"

namespace accelcal::analysis {

namespace {

std::string set_point_text(const std::optional<double>& t) {
  return t ? fmt::format("{:.1f}", *t) : "";
}

}  // namespace

void print_spread_table(std::ostream& out, const BudgetResult& report) {
  io::Table t;
  t.column("unit", io::Align::left)
      .column("°C")
      .column("coefficient", io::Align::left)
      .column("n")
      .column("observed s")
      .column("predicted σ (random)")
      .column("χ²")
      .column("p")
      .column("verdict", io::Align::left);
  for (const auto& s : report.spread) {
    t.row({s.unit, set_point_text(s.temperature_C), s.coefficient + " (" + s.coefficient_unit + ")",
           std::to_string(s.test.n), fmt::format("{:.3g}", s.test.observed_s),
           fmt::format("{:.3g}", s.test.predicted_sd), fmt::format("{:.3g}", s.test.statistic),
           rounding::p_value(s.test.p_value), verdict_text(s.test.verdict)});
  }
  io::print_text(out, t);
}

void print_budget_report(std::ostream& out, const BudgetResult& report) {
  out << "\nEach quantity once, at " << report.evaluated_at
      << " (every instrument error an input of its own)\n";
  print_propagation_results(out, report.nominal);
  out << "\nBudget of K1 (mA/g)\n";
  print_budget_table(out, report.nominal.outputs.at(0));
  if (!report.runs.empty()) {
    out << "\nEvery run of " << report.data_file << " at its own readings (all components)\n";
    io::Table t;
    t.column("unit", io::Align::left).column("run");
    for (const auto& o : report.nominal.outputs) {
      t.column(o.name + " (" + o.unit + ")").column("U");
    }
    for (const auto& b : report.runs) {
      std::vector<io::TableCell> cells{b.unit, std::to_string(b.run)};
      for (const auto& o : b.result.outputs) {
        const auto r = rounding::round_result(o.value, o.expanded_uncertainty);
        cells.push_back(r.value);
        cells.push_back(r.uncertainty);
      }
      t.row(std::move(cells));
    }
    io::print_text(out, t);
    out << "\nRun-to-run spread against the random components alone (two-sided χ² test, α = "
           "0.05)\n";
    print_spread_table(out, report);
  }
  if (report.monte_carlo) print_monte_carlo(out, report.nominal, *report.monte_carlo);
}

}  // namespace accelcal::analysis
