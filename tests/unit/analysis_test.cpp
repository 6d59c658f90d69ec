// The analysis layer: each run's uncertainty at its own readings, the mean of a unit's runs with
// an uncertainty of its own, runs grouped per temperature set point, one evaluation shared by
// the fit and the budget.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "accelcal/analysis/calibration.hpp"
#include "accelcal/analysis/tumble_fit.hpp"
#include "accelcal/io/tumble_data.hpp"
#include "accelcal/seed/demo.hpp"
#include "accelcal/seed/demo_json.hpp"
#include "accelcal/seed/seed.hpp"

namespace accelcal::analysis {
namespace {

using seed::seed_demo;
using seed::seed_demo_json;
using seed::seed_demo_report;
using seed::SeedDemo;

std::string source(const std::string& relative) {
  return std::string(ACCELCAL_SOURCE_DIR) + "/" + relative;
}

calibration::Plan seed_plan() {
  return calibration::read_plan(source("examples/yu-xiong-2018/plan.toml"),
                                calibration::Catalogue(source("catalogue")));
}

const QuantitySummary& k1_summary(const FitResult& r, std::size_t group = 0) {
  std::size_t seen = 0;
  for (const auto& s : r.summaries) {
    if (s.quantity == "k1_mA_per_g" && seen++ == group) return s;
  }
  throw std::runtime_error("no K1 summary");
}

// SN1042 (K1 = 1.2 mA/g, a 0.6 V output at 1 g) under the seed plan, whose nominal output is
// 0.1 V. Its relative standard uncertainties from the plan's instruments (rectangular bounds
// over sqrt(3)): R measured on the 34401A's 1 kOhm range, (0.010 % of 500 + 0.001 % of 1000)
// ohm / 500 ohm = 1.2e-4; the resistor's 15 ppm/degC over the lab's +-5 degC, 7.5e-5 (random
// class); the DMM's gain, 0.004 % of reading, 4e-5 (its offset cancels in E90 - E270). So one
// run: u(K1)/K1 = sqrt(1.2e-4^2 + 7.5e-5^2 + 4e-5^2) / sqrt(3) = 8.49e-5, U = 1.96 u =
// 2.0e-4 mA/g at K1 = 1.2 mA/g: six times the 3.3e-5 mA/g of the plan's nominal 0.2 mA/g unit.
TEST(Analysis, EachRunsUncertaintyIsAtItsOwnReadings) {
  const auto plan = seed_plan();
  const auto data = io::read_tumble_csv_file(source("examples/long-form/sn1042.csv"));
  const CalibrationResult a = analyse(data, &plan, {});
  ASSERT_TRUE(a.usable());
  const double k1 = 1.2;  // mA/g
  const double u_run =
      k1 * std::sqrt(1.2e-4 * 1.2e-4 + 7.5e-5 * 7.5e-5 + 4e-5 * 4e-5) / std::sqrt(3.0);
  for (const RunFit& f : a.fit.fits) {
    const KeyedValue* v = f.find("k1_mA_per_g");
    ASSERT_NE(v, nullptr);
    EXPECT_NEAR(*v->u_instruments, u_run, 0.01 * u_run);  // 1 %: the hand figures' rounding
  }
  const QuantitySummary& s = k1_summary(a.fit);
  ASSERT_TRUE(s.one_run);
  EXPECT_NEAR(s.one_run->expanded_uncertainty, 1.96 * u_run, 0.01 * 1.96 * u_run);
  EXPECT_NEAR(s.one_run->coverage_factor, 1.96, 0.005);
  // The mean of the 3 runs: R's calibration and the DMM's gain once (systematic), the lab
  // temperature's effect on R (random) over sqrt(3), since the runs agree far more closely.
  ASSERT_TRUE(s.mean);
  const double u_sys = k1 * std::sqrt(1.2e-4 * 1.2e-4 + 4e-5 * 4e-5) / std::sqrt(3.0);
  const double u_rand = k1 * 7.5e-5 / std::sqrt(3.0) / std::sqrt(3.0);
  EXPECT_NEAR(s.mean->u_systematic, u_sys, 0.01 * u_sys);
  EXPECT_NEAR(s.mean->u_random, u_rand, 0.01 * u_rand);
  EXPECT_EQ(s.mean->random_basis, RandomBasis::budget);
  EXPECT_NEAR(s.mean->expanded_uncertainty, 1.96 * std::hypot(u_sys, u_rand),
              0.01 * 1.96 * std::hypot(u_sys, u_rand));
  // The plan's nominal unit is not this one (0.6 V against 0.1 V), and K1 is 6 times the plan's
  // nominal (more than a factor of 2: the check of mislabelled units).
  ASSERT_EQ(a.fit.warnings.size(), 2u);
  EXPECT_NE(a.fit.warnings[0].find("nominal_output_V"), std::string::npos);
  EXPECT_NE(a.fit.warnings[1].find("K1 is 6 times the plan's nominal"), std::string::npos)
      << a.fit.warnings[1];
}

// A plan's [fit] terms are what its N-position runs are fitted with (issue 23); without them
// the largest set the positions identify.
TEST(Analysis, PlanFitTermsChooseTheNPositionModel) {
  auto plan = seed_plan();
  const auto data = io::read_tumble_csv_file(source("examples/long-form/sn2001-12-position.csv"));
  const CalibrationResult largest = analyse(data, &plan, {});
  ASSERT_TRUE(largest.fit.fits.at(0).n_position);
  EXPECT_EQ(largest.fit.fits[0].n_position->terms.size(), 6u);  // K1, K0, delta_o, K2, K3, Kip
  using C = model::Coefficient;
  plan.fit_terms = {C::k1, C::k0, C::delta_o, C::k2};
  const CalibrationResult four = analyse(data, &plan, {});
  const auto& terms = four.fit.fits.at(0).n_position->terms;
  ASSERT_EQ(terms.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(terms[i].term, plan.fit_terms[i]);
  EXPECT_EQ(four.fit.fits[0].uncertainty_basis, UncertaintyBasis::instruments);
}

// The warning is per unit: Table 1 (both units at 0.1 V, the plan's nominal output) has none; a
// file of SN1042 and SN3003 (both 0.6 V) warns of each (the first version stopped at the first
// warning, so SN3003 went unwarned).
TEST(Analysis, NominalOutputWarningIsPerUnit) {
  const auto plan = seed_plan();
  const auto table1 = io::read_tumble_csv_file(source("examples/yu-xiong-2018/table1.csv"));
  EXPECT_TRUE(analyse(table1, &plan, {}).fit.warnings.empty());
  auto both = io::read_tumble_csv_file(source("examples/long-form/sn1042.csv"));
  const auto sn3003 = io::read_tumble_csv_file(source("examples/long-form/sn3003-temperature.csv"));
  both.runs.insert(both.runs.end(), sn3003.runs.begin(), sn3003.runs.end());
  std::vector<std::string> warnings;
  for (const auto& w : analyse(both, &plan, {}).fit.warnings) {
    if (w.find("nominal_output_V") != std::string::npos) warnings.push_back(w);
  }
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("unit SN1042"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("unit SN3003"), std::string::npos) << warnings[1];
}

// The fit and the budget read one evaluation: every run's budget uncertainty is its fit's, to
// the bit.
TEST(Analysis, TheBudgetIsTheFitsEvaluation) {
  const auto plan = seed_plan();
  const auto data = io::read_tumble_csv_file(source("examples/yu-xiong-2018/table1.csv"));
  const CalibrationResult a = analyse(data, &plan, {});
  ASSERT_TRUE(a.budget);
  ASSERT_EQ(a.budget->runs.size(), a.fit.fits.size());
  for (std::size_t i = 0; i < a.fit.fits.size(); ++i) {
    const auto& outputs = a.budget->runs[i].result.outputs;
    const auto& values = a.fit.fits[i].values;
    ASSERT_EQ(outputs.size(), values.size());
    for (std::size_t q = 0; q < values.size(); ++q) {
      // The closed form and the station model agree to rounding (tests of calibration/).
      EXPECT_NEAR(outputs[q].value, values[q].value, 1e-9 * std::abs(values[q].value) + 1e-12)
          << values[q].key;
      EXPECT_EQ(outputs[q].std_uncertainty, *values[q].u_instruments) << values[q].key;
      EXPECT_EQ(outputs[q].expanded_uncertainty, *values[q].expanded_uncertainty);
    }
  }
  // Two units (001, 002), no temperature: one group each, 8 runs, one spread test per unit
  // and coefficient the random effects reach.
  ASSERT_EQ(a.fit.groups.size(), 2u);
  EXPECT_EQ(a.fit.groups[0].runs.size(), 8u);
  EXPECT_FALSE(a.fit.groups[0].temperature_C);
  EXPECT_FALSE(a.budget->spread.empty());
}

// examples/long-form/sn3003-temperature.csv: runs at 20, 40 and 60 degC (3, 3 and 2 runs, in
// the order 20, 40, 60, 40, 20, 20, 40, 60): three set points, never one pooled mean.
TEST(Analysis, TemperatureCampaignsArePerSetPoint) {
  const auto data = io::read_tumble_csv_file(source("examples/long-form/sn3003-temperature.csv"));
  const auto groups = group_runs(data, 2.0);
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_DOUBLE_EQ(*groups[0].temperature_C, 20.0);
  EXPECT_DOUBLE_EQ(*groups[1].temperature_C, 40.0);
  EXPECT_DOUBLE_EQ(*groups[2].temperature_C, 60.0);
  EXPECT_EQ(groups[0].runs, (std::vector<std::size_t>{0, 4, 5}));
  EXPECT_EQ(groups[1].runs, (std::vector<std::size_t>{1, 3, 6}));
  EXPECT_EQ(groups[2].runs, (std::vector<std::size_t>{2, 7}));
  FitOptions s;
  s.resistance_ohm = 500.0;
  const FitResult r = fit_tumble_data(data, s);
  // K1 = 1.2 mA/g (1 + 40e-6 (T - 25) + 0.2e-6 (T - 25)^2), the file's header.
  for (std::size_t g = 0; g < 3; ++g) {
    const double t = 20.0 * static_cast<double>(g + 1) - 25.0;
    const double k1 = 1.2 * (1.0 + 40e-6 * t + 0.2e-6 * t * t);
    EXPECT_NEAR(k1_summary(r, g).summary.mean, k1, 2e-6) << "set point " << g;
  }
  // A tolerance wider than the steps pools them (as it says).
  EXPECT_EQ(group_runs(data, 25.0).size(), 1u);
}

// JCGM 100 4.2.3 and G.2b with numbers worked by hand: two runs 1.000 and 1.004 (s = 2.83e-3,
// s/sqrt(2) = 2e-3, nu = 1) over a systematic 1e-3 (nu infinite): u = sqrt(5) e-3, nu_eff =
// u^4 / (2e-3^4 / 1) = 25/16 = 1.5625, k = t_0.975(1.5625).
TEST(Analysis, MeanUncertaintyByHand) {
  KeyedValue a, b;
  for (KeyedValue* v : {&a, &b}) {
    v->u_systematic = 1e-3;
    v->u_random = 1e-4;
    v->dof_systematic = std::numeric_limits<double>::infinity();
  }
  const std::vector<double> values{1.000, 1.004};
  const std::vector<KeyedValue> runs{a, b};
  const MeanUncertainty m = mean_uncertainty(values, runs, 0.95, std::nullopt, false);
  EXPECT_EQ(m.random_basis, RandomBasis::observed_spread);
  EXPECT_NEAR(m.u_random, 2e-3, 1e-12);
  EXPECT_NEAR(m.std_uncertainty, std::sqrt(5.0) * 1e-3, 1e-12);
  EXPECT_NEAR(m.dof_eff, 1.5625, 1e-9);
  EXPECT_GT(m.coverage_factor, 4.3);  // t_0.975 at nu = 2 is 4.30; at 1.56 it is larger
  EXPECT_NEAR(m.expanded_uncertainty, m.coverage_factor * m.std_uncertainty, 1e-15);
  // A fixed k is used as given.
  EXPECT_DOUBLE_EQ(mean_uncertainty(values, runs, 0.95, 2.0, false).coverage_factor, 2.0);
}

TEST(Analysis, OptionsAreChecked) {
  AnalysisOptions o;
  o.fit.set_point_tolerance_C = 0.0;
  EXPECT_THROW(o.validate(), Error);
  o.fit.set_point_tolerance_C = 2.0;
  o.monte_carlo_trials = 10;
  EXPECT_THROW(o.validate(), Error);
}

// The demo's analysis of [YuXiong2018] Table 1, every number `accelcal demo` prints: each run's K1
// within 2e-5 mA/g of the paper's column (seed digest §7.3: eq. (7) of the printed outputs
// differs from it by up to 1.73e-5 mA/g), eq. (18) from the printed u(x) 2.66e-8 A/g (§3.5,
// stated as 2.6e-8), and the station's budget under the seed plan with its Monte Carlo, in
// which K0, K2 and the misalignment spread more than the station's random effects predict.
TEST(SeedDemo, TableOneAsPublishedAndTheStationsBudget) {
  const calibration::Catalogue catalogue(source("catalogue"));
  const SeedDemo d = seed_demo(seed::table1(), catalogue);
  ASSERT_EQ(d.fit.fits.size(), 16u);
  for (const auto& f : d.fit.fits) {
    ASSERT_FALSE(f.references.empty());
    EXPECT_NEAR(reported_value(f.result, 0), f.references[0].value_si * 1e3, 2e-5)
        << "unit " << f.unit << " run " << f.run;
  }
  EXPECT_NEAR(d.printed.u_c_A_per_g, 2.66e-8, 0.005e-8);
  EXPECT_GT(d.exact.u_c_A_per_g, 0.0);
  ASSERT_EQ(d.proper.outputs.size(), 1u);
  ASSERT_TRUE(d.station.budget);
  ASSERT_TRUE(d.station_budget().monte_carlo);
  EXPECT_EQ(d.station_budget().monte_carlo->trials, 200000u);
  EXPECT_TRUE(d.others_spread_more());
  EXPECT_FALSE(seed_demo_json(d, catalogue, "").contains("report_file"));
  EXPECT_EQ(seed_demo_json(d, catalogue, "r.html")["report_file"], "r.html");
  EXPECT_EQ(seed_demo_report(d, catalogue, "Table 1", "0")["report"]["source"], "Table 1");
}

// Runs that are not four-point runs have no station budget: refused naming the file.
TEST(SeedDemo, RunsOfOtherPositionsAreRefused) {
  const calibration::Catalogue catalogue(source("catalogue"));
  io::TumbleData data = seed::table1();
  data.file = "eight.csv";
  for (auto& run : data.runs) {
    run.positions.insert(run.positions.end(), run.positions.begin(), run.positions.end());
    for (std::size_t p = 4; p < 8; ++p) run.positions[p].angle_deg += 45.0;
  }
  try {
    seed_demo(data, catalogue);
    FAIL() << "an eight-position file was taken";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("eight.csv"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace accelcal::analysis
