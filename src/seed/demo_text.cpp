// The demo as text (`accelcal demo`): every section from the seed's analysis.
#include "accelcal/seed/demo_text.hpp"

#include <fmt/format.h>

#include <cmath>
#include <ostream>
#include <string>

#include "accelcal/analysis/budget_text.hpp"
#include "accelcal/analysis/fit_text.hpp"
#include "accelcal/analysis/uncertainty_text.hpp"
#include "accelcal/core/rounding.hpp"
#include "accelcal/core/units.hpp"
#include "accelcal/io/table.hpp"
#include "accelcal/seed/paper.hpp"
#include "accelcal/seed/seed.hpp"
#include "accelcal/uncertainty/model_file.hpp"
#include "accelcal/uncertainty/type_b.hpp"

namespace accelcal::seed {

namespace {

using analysis::FitResult;

// `x` at the place of the rounded uncertainty `u` ([JCGM100] 7.2.6): an interval's ends.
std::string at_place_of(double x, double u) {
  return rounding::at_place(x, rounding::round_uncertainty(u).last_place);
}

void print_station(std::ostream& out, const SeedDemo& s) {
  const auto& k1 = s.station_budget().nominal.outputs.at(0);
  out << "6. The station's own budget: examples/yu-xiong-2018/plan.toml and catalogue/ (one DMM\n"
         "   on one range: its gain and its offset are each one input, common to all readings)\n";
  analysis::print_budget_table(out, k1);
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
  analysis::print_spread_table(out, s.station_budget());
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
  io::Table t;
  t.column("unit", io::Align::left).column("run");
  for (const char* h : {"E0 (mV)", "E90 (mV)", "E180 (mV)", "E270 (mV)"}) t.column(h);
  t.column("K1 (mA/g)").column("K1 paper (mA/g)").column("difference (mA/g)");
  for (std::size_t i = 0; i < report.fits.size(); ++i) {
    const auto& f = report.fits[i];
    const auto& run = data.runs[i];
    std::vector<io::TableCell> cells{f.unit, std::to_string(f.run)};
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
  io::print_text(out, t);
}

// Table 1 is per local g (the paper's site, its gravity not stated); per g_n at normal gravity
// near its institute.
void print_per_g_n(std::ostream& out, const SeedDemo& demo) {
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
  io::Table t;
  t.column("unit", io::Align::left)
      .column("K1 from", io::Align::left)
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
  io::print_text(out, t);
}

void print_budget(std::ostream& out, const PublishedK1Budget& printed,
                  const PublishedK1Budget& exact) {
  io::Table t;
  t.column("source", io::Align::left)
      .column("paper", io::Align::left)
      .column("u(x)")
      .column("unit", io::Align::left)
      .column("|c| (mA/g per unit)")
      .column("|c|·u (mA/g)")
      .column("× in eq. 18");
  for (const auto& term : printed.terms) {
    t.row({term.source, term.equation, fmt::format("{:.2g}", term.u_input), term.input_unit,
           fmt::format("{:.3g}", units::A_per_g_to_mA_per_g(std::abs(term.sensitivity))),
           fmt::format("{:.3g}", units::A_per_g_to_mA_per_g(term.contribution_A_per_g)),
           std::to_string(term.multiplicity)});
  }
  io::print_text(out, t);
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

}  // namespace

void print_demo(std::ostream& out, const SeedDemo& demo) {
  const io::TumbleData& data = demo.data;
  const FitResult& report = demo.fit;
  out << "accelcal demo — Yu & Xiong 2018, \"Repeated test error analysis of the "
         "accelerometer scale factor\"\n"
         "Four-point tumble of two quartz-flexure accelerometers, 8 runs each, R = 500 ohm, "
         "theta0 = 0.\nData: "
      << data.file << "\n\n";

  out << "1. Table 1 recomputed: K1 = [cos θ0 (E90 − E270) − sin θ0 (E180 − E0)] / (2 g R) "
         "(paper eq. 7)\n";
  print_table1(out, data, report);
  out << "  The paper's K1 column is not exactly what eq. 7 gives from its printed outputs;\n"
         "  accelcal computes from the data and shows the difference.\n\n";

  out << "2. All coefficients of every run (four-point closed form)\n";
  analysis::print_fit_table(out, report, demo.settings.options.mounting);

  out << "\n3. Repeatability of K1 (mA/g)\n";
  print_repeatability(out, data, report);
  out << "  The paper's figures match the population formula (divisor n) applied to its own\n"
         "  K1 column; the experimental standard deviation of JCGM 100 4.2.2 divides by "
         "n − 1.\n";
  print_per_g_n(out, demo);

  out << "4. The paper's K1 budget, as published (§3, eq. 18)\n";
  print_budget(out, demo.printed, demo.exact);
  out << "  This is the paper's arithmetic reproduced as published: fixed multiplicities,\n"
         "  nominal outputs, R counted twice, no correlation (see docs/yu-xiong-2018.md).\n\n";

  // The model file states K1 in A/g (as the paper's equations); shown in mA/g like the rest.
  const auto k1 = uncertainty::expressed_in(demo.proper.outputs.at(0), "mA/g");
  out << "5. The same sources, each quantity entered once (JCGM 100 eq. 10; "
      << demo.proper_model.file << ")\n";
  analysis::print_budget_table(out, k1);
  out << fmt::format(
      "\n  u_c(K1) = {} mA/g, U = {} mA/g (k = {:.3g}, p = 0.95); published: u_c = "
      "{:.1e} mA/g.\n",
      rounding::uncertainty_text(k1.std_uncertainty),
      rounding::uncertainty_text(k1.expanded_uncertainty), k1.coverage_factor,
      units::A_per_g_to_mA_per_g(paper::u_c_A_per_g));
  out << "  They differ because eq. 18 counts four DMM readings where only E90 and E270 carry\n"
         "  sensitivity at θ0 = 0, counts the one resistor twice, and gives the encoder a\n"
         "  first-order effect it does not have: at 90° and 270° an angle error changes the\n"
         "  gravity component only as its cosine, to second order.\n\n";
  print_station(out, demo);
}

// The plan and, beside the station's budget, the seed paper's arithmetic from the same station.
void print_budget_header(std::ostream& out, const calibration::Plan& plan) {
  out << "accelcal budget: " << plan.file << '\n';
  if (!plan.title.empty()) out << "  " << plan.title << '\n';
  const PublishedK1Budget published = published_arithmetic(plan);
  out << fmt::format(
      "\nThe published arithmetic (Yu & Xiong 2018 eq. 18) from this station: "
      "u_c(K1) = {:.3g} mA/g, U = {:.3g} mA/g (k = {:g})\n",
      published.u_c_A_per_g / units::milli, published.expanded_A_per_g / units::milli,
      published.coverage_factor);
}

}  // namespace accelcal::seed
