#include "accelcal/history/history_text.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "accelcal/core/rounding.hpp"
#include "accelcal/io/table.hpp"
#include "accelcal/model/coefficient.hpp"

namespace accelcal::history {

namespace {

// A change stated with its U: at the place of the rounded U, with its sign.
std::string signed_at_place(double change, double U) {
  const std::string text = rounding::round_result(change, U).value;
  return change >= 0.0 && text.front() != '-' ? "+" + text : text;
}

std::string set_point_text(const CoefficientHistory& c) {
  return c.temperature_C ? fmt::format(" at {:g} °C", *c.temperature_C) : std::string();
}

void print_points(std::ostream& out, const CoefficientHistory& c, const std::string& unit) {
  io::Table t;
  t.column("date (UTC)", io::Align::left)
      .column("run")
      .column("value (" + unit + ")")
      .column("U")
      .column("k")
      .column("change")
      .column("U(change)")
      .column("E_n")
      .column("", io::Align::left);
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    const auto& p = c.points[i];
    // Each value with its U as stated ([JCGM100] 7.2.6): U to two digits, the value to its place.
    const rounding::RoundedResult stated = rounding::round_result(p.value, p.expanded_uncertainty);
    std::vector<io::TableCell> row = {p.date_utc.substr(0, 10), std::to_string(p.run_id),
                                      stated.value, stated.uncertainty,
                                      fmt::format("{:.2f}", p.coverage_factor)};
    if (i == 0) {
      row.insert(row.end(), {"", "", "", ""});
    } else {
      const auto& s = c.steps[i - 1];
      row.insert(row.end(), {signed_at_place(s.change, s.expanded_uncertainty),
                             rounding::uncertainty_text(s.expanded_uncertainty),
                             fmt::format("{:.2f}", s.normalised_error),
                             s.consistent ? "consistent" : "CHANGED"});
    }
    t.row(row);
  }
  io::print_text(out, t);
}

void print_coefficient(std::ostream& out, const CoefficientHistory& c) {
  const model::CoefficientInfo& info = model::info(c.coefficient);
  const std::string unit(info.unit);
  out << fmt::format("\n{}{} ({})\n", info.symbol, set_point_text(c), unit);
  print_points(out, c, unit);
  if (c.drift) {
    const auto& d = *c.drift;
    out << fmt::format(
        "  drift {:+.3g} ± {:.2g} {}/year (standard uncertainty{}); |t| = {:.2f} {} {:.2f}: {}\n",
        d.rate_per_year, d.u_rate, unit,
        d.scale > 1.0 ? fmt::format(", scaled by the Birge ratio {:.2f}", d.birge_ratio) : "",
        std::abs(d.t_statistic), d.significant ? ">" : "<=", d.critical,
        d.significant ? "a significant drift" : "no significant drift");
    if (d.shared_sources > 0) {
      out << fmt::format(
          "  generalised least squares: {} component source(s) shared by the calibrations, "
          "which cancel in the drift\n",
          d.shared_sources);
    }
  } else {
    out << "  drift: " << c.drift_reason << '\n';
  }
  if (c.stability) {
    out << fmt::format(
        "  stability: s = {:.3g} {} about the mean{}{}\n", c.stability->s_about_mean, unit,
        c.stability->relative_ppm ? fmt::format(" ({:.3g} ppm)", *c.stability->relative_ppm) : "",
        c.stability->s_about_drift
            ? fmt::format(", {:.3g} {} about the drift line", *c.stability->s_about_drift, unit)
            : "");
  }
  if (c.chart) {
    out << fmt::format(
        "  control chart: centre {:.7g}, limits {:.7g} to {:.7g}{}{}{}\n", c.chart->centre,
        c.chart->lower, c.chart->upper,
        c.chart->outside.empty() ? "" : fmt::format(", {} run(s) outside", c.chart->outside.size()),
        c.chart->run_on_one_side ? ", nine in a row on one side" : "",
        c.chart->trend ? ", six in a row rising or falling" : "");
  }
  if (c.interval.available) {
    out << fmt::format("  next calibration by {} ({:.2f} years after the last){}\n",
                       c.interval.next_date_utc, c.interval.years_after_last,
                       c.interval.capped ? ": capped, the tolerance is not reached"
                       : c.interval.limit.empty()
                           ? ""
                           : ": the " + c.interval.limit + " tolerance limit");
  } else {
    out << "  interval: " << c.interval.reason << '\n';
  }
}

}  // namespace

void print_history(std::ostream& out, const UnitHistory& h, const HistoryOptions& options) {
  out << fmt::format("unit {}: {} calibration(s) from {} to {}\n", h.serial, h.calibrations.size(),
                     h.calibrations.front().date_utc.substr(0, 10),
                     h.calibrations.back().date_utc.substr(0, 10));
  for (const auto& n : h.notes) out << "note: " << n << '\n';
  for (const auto& c : h.coefficients) print_coefficient(out, c);
  out << '\n'
      << (h.next_calibration_utc.empty()
              ? "no recommended date: " + h.next_calibration_basis
              : fmt::format("recommended next calibration: {} ({}; ILAC-G24 method 2 on "
                            "the drift line, {:g} % one-sided)",
                            h.next_calibration_utc, h.next_calibration_basis,
                            100.0 * options.confidence))
      << '\n';
}

}  // namespace accelcal::history
