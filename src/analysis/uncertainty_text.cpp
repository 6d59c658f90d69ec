#include "accelcal/analysis/uncertainty_text.hpp"

#include <fmt/format.h>

#include <cmath>

#include "accelcal/core/rounding.hpp"
#include "accelcal/io/table.hpp"

namespace accelcal::analysis {

using uncertainty::BudgetRow;

namespace {

std::string dof_text(double dof) {
  return std::isinf(dof) ? "∞" : fmt::format("{:.3g}", dof);
}

// Budget figures keep four significant digits, so that the budget can be re-calculated
// ([JCGM100] 7.2.6: additional digits to avoid round-off in subsequent calculations).
std::string budget_number(double v) {
  return rounding::significant(v, 4);
}

std::string dof_text(const uncertainty::OutputResult& o) {
  return dof_text(o.dof_eff);
}

// A standard uncertainty as stated: two significant digits.
std::string u_text(double u) {
  return rounding::uncertainty_text(u);
}

std::string method_text(const uncertainty::PropagationOptions& o) {
  std::string s = o.order == 2 ? "first and second order (JCGM 100 eqs. 13, 14)"
                               : "first order (JCGM 100 eq. 13)";
  if (o.coverage_factor) {
    s += fmt::format("; fixed coverage factor k = {}", *o.coverage_factor);
  } else {
    s += fmt::format("; coverage p = {}, k from Student t with {} nu_eff", o.coverage_probability,
                     o.truncate_dof ? "truncated" : "fractional");
  }
  return s;
}

}  // namespace

std::string format_with_uncertainty(double value, double u, bool strip_zeros) {
  if (!(u > 0.0) || value == 0.0) return fmt::format("{:.10g}", value);
  const int digits = static_cast<int>(std::floor(std::log10(std::abs(value)))) -
                     static_cast<int>(std::floor(std::log10(u))) + 3;
  const int precision = std::clamp(digits, 3, 17);
  return strip_zeros ? fmt::format("{:.{}g}", value, precision)
                     : fmt::format("{:#.{}g}", value, precision);
}

void print_monte_carlo(std::ostream& out, const uncertainty::PropagationResult& guf,
                       const uncertainty::MonteCarloResult& mc) {
  out << fmt::format(
      "\nMonte Carlo (JCGM 101): {} trials{}, seed {}, {} thread{}\n", mc.trials,
      mc.adaptive ? fmt::format(" in {} adaptive batches of {}", mc.batches, mc.batch_trials) : "",
      mc.seed, mc.threads, mc.threads == 1 ? "" : "s");
  if (!mc.usable) {
    out << "  not usable: " << mc.reason << '\n';
    return;
  }
  const std::string p = fmt::format("{:g} %", 100.0 * mc.coverage_probability);
  io::Table t;
  t.column("output", io::Align::left)
      .column("method", io::Align::left)
      .column("value")
      .column("u")
      .column("interval " + p + " (GUM: y ± U; MC: symmetric)", io::Align::left)
      .column("shortest " + p, io::Align::left)
      .column("unit", io::Align::left);
  for (std::size_t k = 0; k < mc.outputs.size(); ++k) {
    const auto& m = mc.outputs[k];
    const auto& g = guf.outputs.at(k);
    // Both methods at the decimal place of the GUM's U rounded (the validation below compares
    // the unrounded ends).
    const auto shown = rounding::round_result(g.value, g.expanded_uncertainty);
    const int place = shown.rounded.last_place;
    auto at = [&](double x) {
      return g.expanded_uncertainty > 0.0 ? rounding::at_place(x, place)
                                          : rounding::significant(x, 7);
    };
    auto iv = [&](double lo, double hi) { return "[" + at(lo) + ", " + at(hi) + "]"; };
    const std::string guf_iv = m.validation ? iv(m.validation->guf_low, m.validation->guf_high)
                                            : iv(g.interval_low, g.interval_high);
    t.row({g.name, "GUM", at(g.value), u_text(g.std_uncertainty), guf_iv, "", g.unit});
    t.row({"", "MC", at(m.mean), u_text(m.std_uncertainty),
           iv(m.intervals.symmetric.low, m.intervals.symmetric.high),
           iv(m.intervals.shortest.low, m.intervals.shortest.high), m.unit});
  }
  io::print_text(out, t);
  bool any = false;
  for (const auto& m : mc.outputs) {
    if (!m.validation) continue;
    if (!any) out << "\nValidation of the GUM framework (JCGM 101 §8)\n";
    any = true;
    const auto& v = *m.validation;
    out << fmt::format("  {}: d_low = {:.2g}, d_high = {:.2g}, delta = {:.2g} {}: {}\n", m.name,
                       v.d_low, v.d_high, v.delta, m.unit, v.verdict);
  }
  for (const auto& w : mc.warnings) out << "  - " << w << '\n';
}

void print_budget_table(std::ostream& out, const uncertainty::OutputResult& o) {
  io::Table t;
  t.column("input", io::Align::left)
      .column("component", io::Align::left)
      .column("value")
      .column("u(x)")
      .column("unit", io::Align::left)
      .column("distribution", io::Align::left)
      .column("ν")
      .column("c")
      .column(o.unit.empty() ? std::string("c·u(x)") : "c·u(x) (" + o.unit + ")")
      .column("share");
  // With u_c = 0 there are no shares (they would add up to 0 %).
  const bool shares = o.std_uncertainty > 0.0;
  for (const auto& r : o.budget) {
    const std::string share = shares ? fmt::format("{:.1f} %", r.percent) : "—";
    if (r.kind == BudgetRow::Kind::correlation) {
      t.row({r.input + " × " + r.input_b, "correlation", "",
             fmt::format("r = {:.3f}", r.std_uncertainty), "", "", "", budget_number(r.sensitivity),
             "2 c c r u u = " + budget_number(r.contribution), share});
    } else if (r.kind == BudgetRow::Kind::higher_order) {
      t.row({r.input, "", "", "", "", "", "", "", "variance " + budget_number(r.contribution),
             share});
    } else {
      t.row({r.input, r.component, format_with_uncertainty(r.value, r.std_uncertainty, true),
             r.distribution ? budget_number(r.std_uncertainty) : "exact", r.unit,
             r.distribution ? std::string(uncertainty::to_string(*r.distribution)) : "",
             r.distribution ? dof_text(r.dof) : "", budget_number(r.sensitivity),
             r.distribution ? budget_number(r.contribution) : "", r.distribution ? share : ""});
    }
  }
  io::print_text(out, t);
}

void print_propagation_results(std::ostream& out, const uncertainty::PropagationResult& result) {
  io::Table t;
  t.column("output", io::Align::left)
      .column("value")
      .column("u_c")
      .column("ν_eff")
      .column("k")
      .column("U")
      .column("interval", io::Align::left)
      .column("unit", io::Align::left);
  for (const auto& o : result.outputs) {
    // [JCGM100] 7.2.6: U to two significant digits, the estimate and the ends to its place.
    const auto r = rounding::round_result(o.value, o.expanded_uncertainty);
    t.row({o.name, r.value, u_text(o.std_uncertainty), dof_text(o),
           rounding::significant(o.coverage_factor, 3), r.uncertainty,
           "[" + r.low + ", " + r.high + "]", o.unit});
  }
  io::print_text(out, t);
  for (const auto& o : result.outputs) {
    if (!o.dof_note.empty()) out << "  ν_eff of " << o.name << ": " << o.dof_note << '\n';
  }
}

void print_propagation(std::ostream& out, const uncertainty::ModelFile& model,
                       const uncertainty::PropagationOptions& options,
                       const uncertainty::PropagationResult& result) {
  out << "accelcal uncertainty: " << model.file << '\n';
  if (!model.title.empty()) out << "  " << model.title << '\n';
  out << "  " << method_text(options) << "\n\nResults\n";
  print_propagation_results(out, result);
  for (const auto& o : result.outputs) {
    out << "\nBudget of " << o.name << (o.unit.empty() ? "" : " (" + o.unit + ")") << '\n';
    print_budget_table(out, o);
  }
  if (result.outputs.size() > 1) {
    out << "\nCorrelation of the outputs (first order)\n";
    io::Table c;
    c.column("", io::Align::left);
    for (const auto& o : result.outputs) c.column(o.name);
    for (std::size_t i = 0; i < result.outputs.size(); ++i) {
      std::vector<io::TableCell> row{result.outputs[i].name};
      for (std::size_t j = 0; j < result.outputs.size(); ++j) {
        row.push_back(fmt::format("{:.3f}", result.correlation(static_cast<Eigen::Index>(i),
                                                               static_cast<Eigen::Index>(j))));
      }
      c.row(std::move(row));
    }
    io::print_text(out, c);
  }
  std::vector<std::string> warnings = model.warnings;
  for (const auto& o : result.outputs)
    warnings.insert(warnings.end(), o.warnings.begin(), o.warnings.end());
  if (!warnings.empty()) {
    out << "\nWarnings\n";
    for (const auto& w : warnings) out << "  - " << w << '\n';
  }
}

}  // namespace accelcal::analysis
