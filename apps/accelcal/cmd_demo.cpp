// `accelcal demo`: the seed paper [YuXiong2018] end to end, from its Table 1.
#include <fmt/format.h>

#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "accelcal/calibration/station_model.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/core/rounding.hpp"
#include "accelcal/core/units.hpp"
#include "accelcal/core/version.hpp"
#include "accelcal/io/text_table.hpp"
#include "accelcal/report/certificate.hpp"
#include "accelcal/report/certificate_json.hpp"
#include "accelcal/seed/demo.hpp"
#include "accelcal/seed/demo_json.hpp"
#include "accelcal/seed/paper.hpp"
#include "accelcal/seed/seed.hpp"
#include "accelcal/uncertainty/model_file.hpp"
#include "accelcal/uncertainty/type_b.hpp"
#include "budget_output.hpp"
#include "commands.hpp"
#include "fit_output.hpp"
#include "json_output.hpp"
#include "uncertainty_output.hpp"

namespace accelcal::cli {

namespace {

namespace paper = seed::paper;

struct DemoArgs {
  std::string data;
  std::string report = "yu-xiong-2018-report.html";
  bool json = false;
  bool force = false;
  bool report_named = false;  ///< --report was given
};

using analysis::FitResult;
using analysis::Json;

// `x` at the place of the rounded uncertainty `u` ([JCGM100] 7.2.6): an interval's ends.
std::string at_place_of(double x, double u) {
  return rounding::at_place(x, rounding::round_uncertainty(u).last_place);
}

void print_station(std::ostream& out, const seed::SeedDemo& s) {
  const auto& k1 = s.station_budget().nominal.outputs.at(0);
  out << "6. The station's own budget: examples/yu-xiong-2018/plan.toml and catalogue/ (one DMM\n"
         "   on one range: its gain and its offset are each one input, common to all readings)\n";
  print_budget_table(out, k1);
  const auto& mc = s.station_budget().monte_carlo->outputs.at(0);
  out << fmt::format(
      "\n  u_c(K1) = {} mA/g, U = {} mA/g (k = {:.3g}); Monte Carlo ({} trials): u = {} mA/g,\n"
      "  95 % interval [{}, {}] mA/g, narrower than ±1.96 u_c because the resistor's "
      "rectangular terms dominate.\n",
      rounding::uncertainty_text(k1.std_uncertainty),
      rounding::uncertainty_text(k1.expanded_uncertainty), k1.coverage_factor,
      s.station_budget().monte_carlo->trials, rounding::uncertainty_text(mc.std_uncertainty),
      at_place_of(mc.intervals.symmetric.low, mc.std_uncertainty),
      at_place_of(mc.intervals.symmetric.high, mc.std_uncertainty));
  out << "  Lower than section 5 because the DMM's offset cancels in E90 − E270 and only its gain\n"
         "  (0.004 % of reading) remains, instead of two independent reading errors.\n\n";
  out << "7. Run-to-run spread against the random effects alone (two-sided χ² test, α = 0.05)\n";
  print_spread_table(out, s.station_budget());
  // What the table says, in words: K1 per unit, then the other coefficients.
  out << "  The station's random effects are the lab temperature's effect on R (its temperature\n"
         "  anywhere in the lab band, run by run) and the encoder's counting error.\n";
  for (const auto& r : s.station_budget().spread) {
    if (r.coefficient == "K1") {
      out << fmt::format(
          "  K1 of unit {}: predicted σ = {:.2g} mA/g, observed s = {:.2g} mA/g: {}.\n", r.unit,
          r.test.predicted_sd, r.test.observed_s,
          r.test.verdict == stats::SpreadVerdict::consistent
              ? "the random effects explain the spread"
          : r.test.verdict == stats::SpreadVerdict::more_than_predicted
              ? "more spread than they explain"
              : "less spread than they predict (runs closer in temperature than "
                "the whole band?)");
    }
  }
  if (s.others_spread_more()) {
    out << "  K0, K2 and the misalignment spread far more than any instrument's random error: the\n"
           "  accelerometer's own bias and misalignment change from run to run.\n";
  }
  out << "  Repeatability is not uncertainty: the calibration errors of R and of the DMM shift\n"
         "  every run alike, so the absolute u_c(K1) above stays a separate result.\n";
}

void print_table1(std::ostream& out, const io::TumbleData& data, const FitResult& report) {
  io::TextTable t;
  t.column("unit", io::TextTable::Align::left).column("run");
  for (const char* h : {"E0 (mV)", "E90 (mV)", "E180 (mV)", "E270 (mV)"}) t.column(h);
  t.column("K1 (mA/g)").column("K1 paper (mA/g)").column("difference (mA/g)");
  for (std::size_t i = 0; i < report.fits.size(); ++i) {
    const auto& f = report.fits[i];
    const auto& run = data.runs[i];
    std::vector<std::string> cells{f.unit, std::to_string(f.run)};
    // Voltages at 0/90/180/270 deg, whatever the order of the file's positions.
    const auto e = analysis::four_point_outputs(run, 1.0, 1e-6);
    for (double e_V : {e.at_0_A, e.at_90_A, e.at_180_A, e.at_270_A}) {
      cells.push_back(fmt::format("{:.4f}", e_V / units::milli));
    }
    const double k1 = analysis::reported_value(f.result, 0);
    cells.push_back(fmt::format("{:.9f}", k1));
    std::string ref = "—";
    std::string diff = "—";
    for (const auto& r : f.references) {
      if (r.quantity == "K1") {
        const double v = units::A_per_g_to_mA_per_g(r.value_si);
        ref = fmt::format("{:.6f}", v);
        diff = fmt::format("{:+.2e}", k1 - v);
      }
    }
    cells.push_back(ref);
    cells.push_back(diff);
    t.row(std::move(cells));
  }
  t.print(out);
}

// Table 1 is per local g (the paper's site, its gravity not stated); per g_n at normal gravity
// near its institute.
void print_per_g_n(std::ostream& out, const seed::SeedDemo& demo) {
  const gravity::SiteGravity& g = demo.beijing;
  out << "  K1 here is per local g, as the paper publishes it (it states no site gravity). Per\n"
      << fmt::format(
             "  g_n = 9.80665 m/s², at normal gravity near the paper's institute in Beijing "
             "(GRS80,\n  {:g}°, {:g} m: {:.7f} m/s² ± {:.1g} m/s²), the mean K1 would be\n ",
             *g.latitude_deg, *g.height_m, g.value_m_per_s2, g.std_uncertainty_m_per_s2);
  for (std::size_t i = 0; i < demo.k1_per_g_n_at_beijing.size(); ++i) {
    const auto& [unit, k1] = demo.k1_per_g_n_at_beijing[i];
    out << (i == 0                                       ? " "
            : i + 1 == demo.k1_per_g_n_at_beijing.size() ? " and "
                                                         : ", ")
        << fmt::format("{:.7f} mA/g (unit {})", k1, unit);
  }
  out << ".\n\n";
}

void print_repeatability(std::ostream& out, const io::TumbleData& data, const FitResult& report) {
  io::TextTable t;
  t.column("unit", io::TextTable::Align::left)
      .column("K1 from", io::TextTable::Align::left)
      .column("n")
      .column("s (n−1)")
      .column("σ (n), population")
      .column("range")
      .column("paper: s")
      .column("paper: range");
  for (const auto& s : report.summaries) {
    if (s.coefficient != model::Coefficient::k1) continue;
    std::string paper_s = "—";
    std::string paper_range = "—";
    for (const auto& p : paper::repeatability) {
      if (s.unit == p.unit) {
        paper_s = fmt::format("{:.1e}", p.std_deviation_mA_per_g);
        paper_range = fmt::format("{:.1e}", p.range_mA_per_g);
      }
    }
    t.row({s.unit, "data (eq. 7)", std::to_string(s.summary.n), fmt::format("{:.2e}", *s.summary.s),
           fmt::format("{:.2e}", s.population_std_deviation),
           fmt::format("{:.2e}", s.summary.range), paper_s, paper_range});
    if (const auto c = seed::paper_k1_statistics(data, s.unit)) {
      t.row({s.unit, "paper's column", std::to_string(c->summary.n),
             fmt::format("{:.2e}", *c->summary.s),
             fmt::format("{:.2e}", c->population_std_deviation),
             fmt::format("{:.2e}", c->summary.range), paper_s, paper_range});
    }
  }
  t.print(out);
}

void print_budget(std::ostream& out, const seed::PublishedK1Budget& printed,
                  const seed::PublishedK1Budget& exact) {
  io::TextTable t;
  t.column("source", io::TextTable::Align::left)
      .column("paper", io::TextTable::Align::left)
      .column("u(x)")
      .column("unit", io::TextTable::Align::left)
      .column("|c| (mA/g per unit)")
      .column("|c|·u (mA/g)")
      .column("× in eq. 18");
  for (const auto& term : printed.terms) {
    t.row({term.source, term.equation, fmt::format("{:.2g}", term.u_input), term.input_unit,
           fmt::format("{:.3g}", units::A_per_g_to_mA_per_g(std::abs(term.sensitivity))),
           fmt::format("{:.3g}", units::A_per_g_to_mA_per_g(term.contribution_A_per_g)),
           std::to_string(term.multiplicity)});
  }
  t.print(out);
  out << fmt::format(
      "\n  u_c(K1) = sqrt(2 u²(θ0) + 4 u²(E) + 4 u²(a) + 2 u²(R))        (eq. 18)\n"
      "          = {:.3g} mA/g from the paper's rounded u(x); published: {:.1e} mA/g\n"
      "          = {:.3g} mA/g from the same bounds without rounding\n"
      "  U(K1)   = k u_c, k = 2: as published {:.1e} mA/g = 2 × {:.1e} mA/g; the paper "
      "truncates u_c\n"
      "          to two digits (2 × u_c from the rounded u(x) = {:.2e} mA/g)\n"
      "  (The paper states u_c in A/g, {:.1e} A/g; every figure here is in mA/g.)\n",
      units::A_per_g_to_mA_per_g(printed.u_c_A_per_g),
      units::A_per_g_to_mA_per_g(paper::u_c_A_per_g), units::A_per_g_to_mA_per_g(exact.u_c_A_per_g),
      paper::expanded_mA_per_g, units::A_per_g_to_mA_per_g(paper::u_c_A_per_g),
      units::A_per_g_to_mA_per_g(printed.expanded_A_per_g), paper::u_c_A_per_g);
}

int run_demo(const DemoArgs& a) {
  const calibration::Catalogue catalogue(catalogue_directory(""));
  const seed::SeedDemo demo = seed::seed_demo(
      a.data.empty() ? seed::table1() : io::read_tumble_csv_file(a.data), catalogue);
  const io::TumbleData& data = demo.data;
  const FitResult& report = demo.fit;
  // The report: the same fit and station budget as the sections below and the JSON.
  if (!a.report.empty()) {
    file::OutputOptions output;
    // The demo's own default file is its to replace; a file the user named is not.
    output.force = a.force || !a.report_named;
    if (!a.data.empty()) output.inputs.push_back(a.data);
    const Json doc = seed::seed_demo_report(
        demo, catalogue, a.data.empty() ? "the seed paper's Table 1 (Yu & Xiong 2018)" : a.data,
        version_line());
    file::write_output(a.report, report::certificate_html(doc), output);
  }
  if (a.json) {
    print_json(seed::seed_demo_json(demo, catalogue, a.report));
    return 0;
  }

  std::cout << "accelcal demo — Yu & Xiong 2018, \"Repeated test error analysis of the "
               "accelerometer scale factor\"\n"
               "Four-point tumble of two quartz-flexure accelerometers, 8 runs each, R = 500 ohm, "
               "theta0 = 0.\nData: "
            << data.file << "\n\n";

  std::cout << "1. Table 1 recomputed: K1 = [cos θ0 (E90 − E270) − sin θ0 (E180 − E0)] / (2 g R) "
               "(paper eq. 7)\n";
  print_table1(std::cout, data, report);
  std::cout << "  The paper's K1 column is not exactly what eq. 7 gives from its printed outputs;\n"
               "  accelcal computes from the data and shows the difference.\n\n";

  std::cout << "2. All coefficients of every run (four-point closed form)\n";
  print_fit_table(std::cout, report, demo.settings.options.mounting);

  std::cout << "\n3. Repeatability of K1 (mA/g)\n";
  print_repeatability(std::cout, data, report);
  std::cout << "  The paper's figures match the population formula (divisor n) applied to its own\n"
               "  K1 column; the experimental standard deviation of JCGM 100 4.2.2 divides by "
               "n − 1.\n";
  print_per_g_n(std::cout, demo);

  std::cout << "4. The paper's K1 budget, as published (§3, eq. 18)\n";
  print_budget(std::cout, demo.printed, demo.exact);
  std::cout
      << "  This is the paper's arithmetic reproduced as published: fixed multiplicities,\n"
         "  nominal outputs, R counted twice, no correlation (see docs/yu-xiong-2018.md).\n\n";

  // The model file states K1 in A/g (as the paper's equations); shown in mA/g like the rest.
  const auto k1 = uncertainty::expressed_in(demo.proper.outputs.at(0), "mA/g");
  std::cout << "5. The same sources, each quantity entered once (JCGM 100 eq. 10; "
            << demo.proper_model.file << ")\n";
  print_budget_table(std::cout, k1);
  std::cout << fmt::format(
      "\n  u_c(K1) = {} mA/g, U = {} mA/g (k = {:.3g}, p = 0.95); published: u_c = "
      "{:.1e} mA/g.\n",
      rounding::uncertainty_text(k1.std_uncertainty),
      rounding::uncertainty_text(k1.expanded_uncertainty), k1.coverage_factor,
      units::A_per_g_to_mA_per_g(paper::u_c_A_per_g));
  std::cout
      << "  They differ because eq. 18 counts four DMM readings where only E90 and E270 carry\n"
         "  sensitivity at θ0 = 0, counts the one resistor twice, and gives the encoder a\n"
         "  first-order effect it does not have: at 90° and 270° an angle error changes the\n"
         "  gravity component only as its cosine, to second order.\n\n";
  print_station(std::cout, demo);
  if (!a.report.empty()) {
    std::cout << "\nThe report (results, budget, charts; open it in a browser): " << a.report
              << '\n';
  }
  return 0;
}

}  // namespace

void add_demo_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* cmd =
      app.add_subcommand("demo", "The seed paper (Yu & Xiong 2018) end to end from its Table 1");
  cmd->add_option("--data", args->data,
                  "Read Table 1 from this file instead of the copy built into the program");
  CLI::Option* report_option = cmd->add_option(
      "--report", args->report,
      "Write the HTML report here (default yu-xiong-2018-report.html; \"\" for none)");
  cmd->add_flag("--json", args->json, "Write JSON instead of tables");
  cmd->add_flag("--force", args->force, "Replace an existing report file");
  cmd->footer(
      "Example:\n  accelcal demo\n  accelcal demo --report seed.html\n  accelcal demo --json "
      "--report \"\" > demo.json");
  cmd->callback([args, report_option, &action] {
    args->report_named = report_option->count() > 0;
    action = [args] { return run_demo(*args); };
  });
}

}  // namespace accelcal::cli
