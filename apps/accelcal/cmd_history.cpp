// `accelcal history SERIAL --db DB`: a unit's calibrations in date order, the change at each
// step with E_n, each coefficient's drift, stability and control chart, and the recommended next
// calibration (docs/history.md). The numbers come from history::unit_history; this prints them.
#include <fmt/format.h>

#include <iomanip>
#include <iostream>
#include <string>

#include "accelcal/calibration/catalogue.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/core/rounding.hpp"
#include "accelcal/history/history_json.hpp"
#include "accelcal/history/unit_history.hpp"
#include "accelcal/io/text_table.hpp"
#include "accelcal/store/store.hpp"
#include "commands.hpp"
#include "json_output.hpp"

namespace accelcal::cli {

namespace {

struct HistoryArgs {
  std::string serial;
  std::string db = "accelcal.db";
  std::string catalogue;
  history::HistoryOptions options;
  std::string html;
  bool force = false;
  bool json = false;
};

// A change stated with its U: at the place of the rounded U, with its sign.
std::string signed_at_place(double change, double U) {
  const std::string text = rounding::round_result(change, U).value;
  return change >= 0.0 && text.front() != '-' ? "+" + text : text;
}

std::string set_point_text(const history::CoefficientHistory& c) {
  return c.temperature_C ? fmt::format(" at {:g} °C", *c.temperature_C) : std::string();
}

void print_points(const history::CoefficientHistory& c, const std::string& unit) {
  io::TextTable t;
  t.column("date (UTC)", io::TextTable::Align::left)
      .column("run")
      .column("value (" + unit + ")")
      .column("U")
      .column("k")
      .column("change")
      .column("U(change)")
      .column("E_n")
      .column("", io::TextTable::Align::left);
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    const auto& p = c.points[i];
    // Each value with its U as stated ([JCGM100] 7.2.6): U to two digits, the value to its place.
    const rounding::RoundedResult stated = rounding::round_result(p.value, p.expanded_uncertainty);
    std::vector<std::string> row = {p.date_utc.substr(0, 10), std::to_string(p.run_id),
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
  t.print(std::cout);
}

void print_coefficient(const history::CoefficientHistory& c) {
  const model::CoefficientInfo& info = model::info(c.coefficient);
  const std::string unit(info.unit);
  std::cout << fmt::format("\n{}{} ({})\n", info.symbol, set_point_text(c), unit);
  print_points(c, unit);
  if (c.drift) {
    const auto& d = *c.drift;
    std::cout << fmt::format(
        "  drift {:+.3g} ± {:.2g} {}/year (standard uncertainty{}); |t| = {:.2f} {} {:.2f}: {}\n",
        d.rate_per_year, d.u_rate, unit,
        d.scale > 1.0 ? fmt::format(", scaled by the Birge ratio {:.2f}", d.birge_ratio) : "",
        std::abs(d.t_statistic), d.significant ? ">" : "<=", d.critical,
        d.significant ? "a significant drift" : "no significant drift");
    if (d.shared_sources > 0) {
      std::cout << fmt::format(
          "  generalised least squares: {} component source(s) shared by the calibrations, "
          "which cancel in the drift\n",
          d.shared_sources);
    }
  } else {
    std::cout << "  drift: " << c.drift_reason << '\n';
  }
  if (c.stability) {
    std::cout << fmt::format(
        "  stability: s = {:.3g} {} about the mean{}{}\n", c.stability->s_about_mean, unit,
        c.stability->relative_ppm ? fmt::format(" ({:.3g} ppm)", *c.stability->relative_ppm) : "",
        c.stability->s_about_drift
            ? fmt::format(", {:.3g} {} about the drift line", *c.stability->s_about_drift, unit)
            : "");
  }
  if (c.chart) {
    std::cout << fmt::format(
        "  control chart: centre {:.7g}, limits {:.7g} to {:.7g}{}{}{}\n", c.chart->centre,
        c.chart->lower, c.chart->upper,
        c.chart->outside.empty() ? "" : fmt::format(", {} run(s) outside", c.chart->outside.size()),
        c.chart->run_on_one_side ? ", nine in a row on one side" : "",
        c.chart->trend ? ", six in a row rising or falling" : "");
  }
  if (c.interval.available) {
    std::cout << fmt::format("  next calibration by {} ({:.2f} years after the last){}\n",
                             c.interval.next_date_utc, c.interval.years_after_last,
                             c.interval.capped ? ": capped, the tolerance is not reached"
                             : c.interval.limit.empty()
                                 ? ""
                                 : ": the " + c.interval.limit + " tolerance limit");
  } else {
    std::cout << "  interval: " << c.interval.reason << '\n';
  }
}

int history_command(const HistoryArgs& a) {
  if (!a.html.empty()) {
    file::OutputOptions o;
    o.force = a.force;
    o.inputs = {a.db};
    file::check_output(a.html, o);
  }
  const store::Store db(a.db, store::Access::existing);
  const calibration::Catalogue catalogue(catalogue_directory(a.catalogue));
  const history::UnitHistory h = history::unit_history(db, a.serial, catalogue, a.options);
  if (!a.html.empty()) {
    file::OutputOptions o;
    o.force = a.force;
    o.inputs = {a.db};
    file::write_output(a.html, history::history_html(h, a.options), o);
    if (!a.json) std::cout << "history of unit " << h.serial << " written to " << a.html << '\n';
  }
  if (a.json) {
    print_json(history::history_json(h, a.options));
    return 0;
  }
  std::cout << fmt::format("unit {}: {} calibration(s) from {} to {}\n", h.serial,
                           h.calibrations.size(), h.calibrations.front().date_utc.substr(0, 10),
                           h.calibrations.back().date_utc.substr(0, 10));
  for (const auto& n : h.notes) std::cout << "note: " << n << '\n';
  for (const auto& c : h.coefficients) print_coefficient(c);
  std::cout << '\n'
            << (h.next_calibration_utc.empty()
                    ? "no recommended date: " + h.next_calibration_basis
                    : fmt::format("recommended next calibration: {} ({}; ILAC-G24 method 2 on "
                                  "the drift line, {:g} % one-sided)",
                                  h.next_calibration_utc, h.next_calibration_basis,
                                  100.0 * a.options.confidence))
            << '\n';
  return 0;
}

}  // namespace

void add_history_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<HistoryArgs>();
  CLI::App* cmd = app.add_subcommand(
      "history", "A unit's calibrations across time: changes, drift, stability, next date");
  cmd->add_option("SERIAL", args->serial,
                  "The unit: a run's unit, or the serial of its plan's [item]")
      ->required();
  cmd->add_option("--db", args->db,
                  "Run database: an SQLite file (default accelcal.db) or a postgresql:// URL");
  cmd->add_option("--catalogue", args->catalogue, "Instrument catalogue for the analysis");
  cmd->add_option("--confidence", args->options.confidence,
                  "One-sided confidence that the unit stays within its tolerance (default 0.95)");
  cmd->add_option("--max-interval-years", args->options.max_interval_years,
                  "The longest interval recommended (default 5 years)");
  cmd->add_option("--html", args->html,
                  "Write the history's page (charts of each coefficient) to this file");
  cmd->add_flag("--convert-local-g", args->options.convert_local_g,
                "Join calibrations per local g (their plan's site gravity assumed) to those per "
                "g_n by analysing them again with the site gravity of the newest run per g_n "
                "(only if they were made at that site); each is named in the notes");
  cmd->add_flag("--force", args->force, "Replace an existing --html file");
  cmd->add_flag("--json", args->json, "Write JSON instead of tables");
  cmd->footer("Example:\n  accelcal history 001 --db lab.db --html history-001.html");
  cmd->callback([args, &action] { action = [args] { return history_command(*args); }; });
}

}  // namespace accelcal::cli
