#include "accelcal/analysis/tables.hpp"

#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "accelcal/core/units.hpp"
#include "accelcal/uncertainty/input.hpp"

namespace accelcal::analysis {

namespace {

using io::Table;
using io::TableCell;

TableCell cell(const std::optional<double>& v) {
  return v ? TableCell(*v) : TableCell();
}

// An infinite number of degrees of freedom is an empty cell (as the JSON's null).
TableCell dof_cell(double nu) {
  return std::isfinite(nu) ? TableCell(nu) : TableCell();
}

// "K1 (mA/g)" as its name and its unit.
std::pair<std::string, std::string> name_and_unit(const std::string& key) {
  const std::string label = key_label(key);
  const auto open = label.find(" (");
  if (open == std::string::npos || label.back() != ')') return {label, ""};
  return {label.substr(0, open), label.substr(open + 2, label.size() - open - 3)};
}

Table table(std::string name, std::vector<io::TableColumn> columns) {
  Table t;
  t.name = std::move(name);
  t.columns = std::move(columns);
  return t;
}

// The rows of one propagation (at nominal readings when `unit` is empty), with the Monte Carlo
// of the same readings beside them when there is one.
void add_budget_rows(Table& t, const std::string& unit, std::optional<long> run,
                     const std::optional<double>& temperature_C,
                     const uncertainty::PropagationResult& r,
                     const std::optional<uncertainty::MonteCarloResult>& mc) {
  for (std::size_t i = 0; i < r.outputs.size(); ++i) {
    const auto& o = r.outputs[i];
    TableCell mc_u, mc_low, mc_high;
    if (mc && mc->usable && i < mc->outputs.size()) {
      const auto& m = mc->outputs[i];
      mc_u = m.std_uncertainty;
      mc_low = m.intervals.symmetric.low;
      mc_high = m.intervals.symmetric.high;
    }
    t.add_row({unit, run ? TableCell(static_cast<double>(*run)) : TableCell(), cell(temperature_C),
               o.name, o.value, o.unit, o.std_uncertainty, dof_cell(o.dof_eff), o.coverage_factor,
               cell(o.coverage_probability), o.expanded_uncertainty, o.interval_low,
               o.interval_high, mc_u, mc_low, mc_high});
  }
}

std::string kind_text(uncertainty::BudgetRow::Kind k) {
  switch (k) {
    case uncertainty::BudgetRow::Kind::correlation:
      return "correlation";
    case uncertainty::BudgetRow::Kind::higher_order:
      return "higher order";
    case uncertainty::BudgetRow::Kind::component:
      break;
  }
  return "component";
}

}  // namespace

Table fit_table(const FitResult& report) {
  Table t = table("fit", {{"unit"},
                          {"run"},
                          {"coefficient"},
                          {"key"},
                          {"value"},
                          {"value_unit"},
                          {"std_uncertainty"},
                          {"expanded_uncertainty"},
                          {"coverage_factor"},
                          {"uncertainty_basis"}});
  for (const auto& f : report.fits) {
    const TableCell run = static_cast<double>(f.run);
    if (!f.usable) {
      t.add_row({f.unit, run, {}, {}, {}, {}, {}, {}, {}, "not usable: " + f.reason});
      continue;
    }
    for (const auto& v : f.values) {
      const auto [name, unit] = name_and_unit(v.key);
      t.add_row({f.unit, run, name, v.key, v.value, unit, cell(v.std_uncertainty),
                 cell(v.expanded_uncertainty), cell(v.coverage_factor),
                 to_string(f.uncertainty_basis)});
    }
  }
  return t;
}

Table budget_table(const BudgetResult& report) {
  Table t = table("budget", {{"unit"},
                             {"run"},
                             {"temperature_C", "temperature", "°C"},
                             {"coefficient"},
                             {"value"},
                             {"value_unit"},
                             {"std_uncertainty"},
                             {"dof_eff"},
                             {"coverage_factor"},
                             {"coverage_probability"},
                             {"expanded_uncertainty"},
                             {"interval_low"},
                             {"interval_high"},
                             {"mc_std_uncertainty"},
                             {"mc_interval_low"},
                             {"mc_interval_high"}});
  add_budget_rows(t, "", std::nullopt, std::nullopt, report.nominal, report.monte_carlo);
  for (const auto& b : report.runs) {
    add_budget_rows(t, b.unit, b.run, b.temperature_C, b.result, b.monte_carlo);
  }
  return t;
}

Table budget_components_table(const BudgetResult& report) {
  Table t = table("components", {{"coefficient"},
                                 {"kind"},
                                 {"input"},
                                 {"input_b"},
                                 {"component"},
                                 {"distribution"},
                                 {"value"},
                                 {"input_unit"},
                                 {"std_uncertainty"},
                                 {"correlation"},
                                 {"dof"},
                                 {"sensitivity"},
                                 {"contribution"},
                                 {"percent", "share", "%"}});
  using Kind = uncertainty::BudgetRow::Kind;
  for (const auto& o : report.nominal.outputs) {
    for (const auto& r : o.budget) {
      const bool component = r.kind == Kind::component;
      const TableCell share = o.std_uncertainty > 0.0 ? TableCell(r.percent) : TableCell();
      t.add_row({o.name, kind_text(r.kind), r.input, r.input_b, r.component,
                 r.distribution ? TableCell(std::string(uncertainty::to_string(*r.distribution)))
                                : TableCell(),
                 component ? TableCell(r.value) : TableCell(), component ? r.unit : "",
                 component ? TableCell(r.std_uncertainty) : TableCell(),
                 r.kind == Kind::correlation ? TableCell(r.std_uncertainty) : TableCell(),
                 component ? dof_cell(r.dof) : TableCell(),
                 r.kind == Kind::higher_order ? TableCell() : TableCell(r.sensitivity),
                 r.contribution, share});
    }
  }
  return t;
}

Table repeatability_table(const BudgetResult& report) {
  Table t = table("repeatability", {{"unit"},
                                    {"temperature_C", "temperature", "°C"},
                                    {"coefficient"},
                                    {"coefficient_unit"},
                                    {"n"},
                                    {"observed_s"},
                                    {"predicted_sd"},
                                    {"statistic"},
                                    {"dof"},
                                    {"p_value"},
                                    {"alpha"},
                                    {"verdict"}});
  for (const auto& s : report.spread) {
    t.add_row({s.unit, cell(s.temperature_C), s.coefficient, s.coefficient_unit,
               static_cast<double>(s.test.n), s.test.observed_s, s.test.predicted_sd,
               s.test.statistic, static_cast<double>(s.test.dof), s.test.p_value, s.test.alpha,
               verdict_text(s.test.verdict)});
  }
  return t;
}

Table allan_table(const AllanFileResult& a, const std::string& unit) {
  Table t = table("allan", {{"tau_s", "tau", "s"},
                            {"deviation", "deviation", unit},
                            {"ci_low", "68 % low", unit},
                            {"ci_high", "68 % high", unit},
                            {"edf"},
                            {"noise_alpha"},
                            {"n"}});
  for (const auto& p : a.points) {
    t.add_row({p.tau_s, p.deviation, cell(p.ci_low), cell(p.ci_high),
               p.edf > 0.0 ? TableCell(p.edf) : TableCell(), static_cast<double>(p.noise_alpha),
               static_cast<double>(p.n)});
  }
  return t;
}

Table curvefit_table(const ColumnFit& r) {
  Table t = table("curvefit", {{"coefficient"}, {"power"}, {"value"}, {"std_uncertainty"}});
  for (std::size_t j = 0; j < r.fit.coefficients.size(); ++j) {
    t.add_row({"B" + std::to_string(j), static_cast<double>(j), r.fit.coefficients[j],
               r.fit.std_uncertainty.at(j)});
  }
  return t;
}

Table tempco_table(const std::vector<UnitCurves>& units) {
  Table t = table("tempco", {{"unit"},
                             {"coefficient"},
                             {"reference_C", "reference", "°C"},
                             {"value"},
                             {"std_uncertainty"},
                             {"value_unit"},
                             {"slope_per_C"},
                             {"slope_std_uncertainty"},
                             {"slope_unit"}});
  for (const auto& u : units) {
    const struct {
      const char* name;
      const fit::TemperatureCurve& c;
      const char* unit;
      const char* slope_unit;
      bool relative;  ///< the slope in ppm of the value at the reference (as the JSON's)
    } curves[] = {
        {"scale factor K1", u.k1, "mA/g", "ppm/degC", true},
        {"bias K0", u.k0, "µg", "µg/degC", false},
    };
    for (const auto& c : curves) {
      if (!c.c.usable) {
        t.add_row(
            {u.unit, c.name, c.c.reference_C, {}, {}, "not usable: " + c.c.reason, {}, {}, {}});
        continue;
      }
      const std::optional<RelativeSlope> r = relative_slope(c.c);
      const double slope = c.relative ? units::relative_to_ppm(r->per_C) : c.c.slope_per_C;
      const double u_slope = c.relative ? units::relative_to_ppm(r->u_per_C) : c.c.u_slope_per_C;
      t.add_row({u.unit, c.name, c.c.reference_C, c.c.value, c.c.u_value, c.unit, slope, u_slope,
                 c.slope_unit});
    }
  }
  return t;
}

}  // namespace accelcal::analysis
