// Test design (docs/design.md): the spec's reading, the cost model, the prediction against the
// station's own budget, identifiability, the refusal of a target below what the instruments
// allow, and the simulated campaigns' coverage.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "accelcal/calibration/catalogue.hpp"
#include "accelcal/calibration/plan.hpp"
#include "accelcal/calibration/station_model.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/design/design.hpp"
#include "accelcal/design/spec.hpp"
#include "accelcal/design/verify.hpp"
#include "accelcal/simulator/station_sim.hpp"
#include "accelcal/uncertainty/propagation.hpp"

namespace accelcal {
namespace {

const std::string kSource = ACCELCAL_SOURCE_DIR;
const std::string kDesigns = kSource + "/examples/design";

calibration::Catalogue catalogue() {
  return calibration::Catalogue(kSource + "/catalogue");
}

design::DesignSpec spec_from(const std::string& body) {
  return design::parse_design_spec("plan = \"../yu-xiong-2018/plan.toml\"\n" + body, "spec.toml",
                                   kDesigns);
}

// The message of the accelcal::Error `f` throws ("" if none).
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(DesignSpec, ReadsTargetsInPpmAndUnits) {
  const auto s = spec_from(
      "[unit]\nk1_mA_per_g = 0.2\nwhite_noise_ug = 3\n[targets]\nK1 = \"40 ppm\"\nK0 = \"0.05 "
      "mg\"\n");
  ASSERT_EQ(s.targets.size(), 2u);
  EXPECT_EQ(s.targets[0].coefficient, model::Coefficient::k1);
  EXPECT_NEAR(s.targets[0].expanded, 0.2 * 40e-6, 1e-15);  // mA/g
  EXPECT_NEAR(s.targets[1].expanded, 50.0, 1e-9);          // µg
  EXPECT_NEAR(s.unit.white_noise_g, 3e-6, 1e-18);
  EXPECT_EQ(s.unit_serial, "001");
  // And back: the target is 40 ppm of the unit's 0.2 mA/g, as the tables and the JSON say.
  EXPECT_NEAR(design::k1_ppm(s.targets[0].expanded, s), 40.0, 1e-9);
}

TEST(DesignSpec, MalformedSpecsNameTheLineAndKey) {
  const std::string unit = "[unit]\nk1_mA_per_g = 0.2\n";
  EXPECT_NE(error_of([&] {
              spec_from(unit + "[targets]\nK9 = 1\n");
            }).find("spec.toml:5:6 (field 'targets.K9'): 'K9' is not a coefficient"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              spec_from(unit + "[targets]\nK0 = \"20 ppm\"\n");
            }).find("a target in ppm is one of K1's value"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              spec_from(unit + "[targets]\nK1 = \"40 ppm\"\n[candidates]\npositions = [5]\n");
            }).find("spec.toml:7:13 (field 'candidates.positions'): 5 positions: give 4"),
            std::string::npos);
  EXPECT_NE(error_of([&] { spec_from("[targets]\nK1 = \"40 ppm\"\n"); }).find("[unit]"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              design::parse_design_spec("plan = \"missing.toml\"\n", "spec.toml", kDesigns);
            }).find("the plan 'missing.toml' does not read"),
            std::string::npos);
}

// The cost model of docs/design.md, by hand: a four-point run of 10 readings at 10 NPLC (50 Hz)
// is the set-up, 270 + 270 degrees of travel at 30 deg/s, and at each of 4 positions the head's
// settling, the wait, and 10 readings of 0.2 s + 0.02 s.
TEST(Design, RunTimeIsTheCostModel) {
  const design::Costs c;  // 60 s set-up, 30 deg/s, 6 s settling, 5 s wait, 0.02 s overhead, 50 Hz
  const double expected = 60.0 + 540.0 / 30.0 + 4 * (6.0 + 5.0 + 10 * (0.2 + 0.02));
  EXPECT_NEAR(design::run_time_s(c, design::position_set(4), 10, 10.0), expected, 1e-9);
  EXPECT_EQ(design::position_set(12).at(1), 30.0);
}

// One run of the seed's plan as it stands (four points, the plan's instruments, no reading
// noise) is predicted with the station's own budget: the same u as `accelcal budget` gives
// from calibration::station_model at the same readings (here to 1e-9 relative).
TEST(Design, OneRunIsTheStationsOwnBudget) {
  const auto s = spec_from(
      "[unit]\nk1_mA_per_g = 0.2\n[targets]\nK1 = \"1000 ppm\"\nK0 = \"500 ug\"\n"
      "[candidates]\nsamples = [2]\nmax_runs = 1\n");
  const auto r = design::design_campaign(s, catalogue());
  ASSERT_TRUE(r.usable()) << r.reason;
  const design::Design& d = *r.chosen;
  EXPECT_EQ(d.runs, 1);
  EXPECT_EQ(d.position_set, "four-point");
  const calibration::Plan plan =
      calibration::read_plan(kSource + "/examples/yu-xiong-2018/plan.toml", catalogue());
  const auto m = calibration::station_model(plan, calibration::nominal_readings(plan));
  const auto budget =
      uncertainty::propagate(m.inputs, {}, m.function, m.output_names, m.output_units,
                             calibration::propagation_options(plan));
  for (std::size_t i = 0; i < 2; ++i) {
    const double u = budget.outputs[i].std_uncertainty;
    EXPECT_NEAR(d.predictions[i].std_uncertainty, u, 1e-9 * u) << d.predictions[i].name;
  }
  // The seed plan's K1 of one run: u = 1.7e-5 mA/g, 85 ppm (`accelcal budget`).
  EXPECT_NEAR(d.predictions[0].std_uncertainty / 0.2 * 1e6, 85.0, 1.0);
}

// More runs average the random part only: U falls towards k times the systematic part.
TEST(Design, RunsAverageOnlyTheRandomPart) {
  const auto s = spec_from(
      "[unit]\nk1_mA_per_g = 0.2\n[targets]\nK1 = \"150 ppm\"\n[candidates]\nsamples = [2]\n"
      "max_runs = 40\n");
  const auto r = design::design_campaign(s, catalogue());
  ASSERT_TRUE(r.usable()) << r.reason;
  const auto& p = r.chosen->predictions[0];
  const double n = r.chosen->runs;
  EXPECT_NEAR(p.std_uncertainty, std::hypot(p.u_systematic, p.u_random_run / std::sqrt(n)), 1e-12);
  EXPECT_LE(p.expanded, p.target);
  EXPECT_GT(n, 1.0);
}

// A target below what the resistor's measurement allows is refused at any cost, the resistor
// named: the 34401A's 1-year ohm4w bound at 500 ohm is 0.06 ohm, u = 0.0346 ohm, 69.3 ppm
// of K1 (examples/yu-xiong-2018/plan.toml; docs/reference-values.md §3).
TEST(Design, TargetBelowTheResistorsLimitIsRefusedNamingIt) {
  const auto s = design::read_design_spec(kDesigns + "/below-resistor-limit.toml");
  const auto r = design::design_campaign(s, catalogue());
  EXPECT_FALSE(r.usable());
  ASSERT_EQ(r.unreachable.size(), 1u);
  const auto& u = r.unreachable[0];
  EXPECT_EQ(u.name, "K1");
  EXPECT_NE(u.limiting.name.find("R: measured with Keysight 34401A, ohm4w 1 kOhm, 1y"),
            std::string::npos);
  EXPECT_NEAR(u.limiting.std_uncertainty / 0.2 * 1e6, 69.28, 0.01);
  EXPECT_GT(u.lowest, u.target);
  EXPECT_NE(u.message.find("U(K1) is bounded below by R: measured with"), std::string::npos);
}

// K3 and Kip: the four-point tumble cannot identify them (said so), and the design's positions
// do, with both among the terms its runs are fitted with.
TEST(Design, CubicAndCrossCouplingGetPositionsThatIdentifyThem) {
  const auto s = design::read_design_spec(kDesigns + "/k3-kip.toml");
  const auto r = design::design_campaign(s, catalogue());
  ASSERT_TRUE(r.usable()) << r.reason;
  bool said = false;
  for (const auto& n : r.notes) {
    said = said || n.find("four-point: K3, Kip not identified by 4 positions") == 0;
  }
  EXPECT_TRUE(said);
  const auto& terms = r.chosen->fitted_terms;
  EXPECT_NE(std::find(terms.begin(), terms.end(), "K3"), terms.end());
  EXPECT_NE(std::find(terms.begin(), terms.end(), "Kip"), terms.end());
  EXPECT_GE(r.chosen->positions_deg.size(), 8u);
  EXPECT_TRUE(r.chosen->meets_targets());
}

// The seed's station and unit asked for U(K1) <= 40 ppm and U(K0) <= 50 µg: a design, its
// plan reading back as the plan it was predicted from, and the front cheaper to dearer.
TEST(Design, SeedStationReachesFortyPpmAndFiftyMicrog) {
  const auto s = design::read_design_spec(kDesigns + "/seed-k1-k0.toml");
  const auto r = design::design_campaign(s, catalogue());
  ASSERT_TRUE(r.usable()) << r.reason;
  EXPECT_TRUE(r.chosen->meets_targets());
  for (std::size_t i = 1; i < r.pareto.size(); ++i) {
    EXPECT_GE(r.pareto[i].total_time_s, r.pareto[i - 1].total_time_s);
    EXPECT_LT(r.pareto[i].worst_ratio(), r.pareto[i - 1].worst_ratio());
  }
  const calibration::Plan plan = design::design_plan(s, *r.chosen, catalogue());
  EXPECT_EQ(plan.dmm_range.name, r.chosen->settings.dmm_range);
  EXPECT_EQ(plan.dmm_interval, r.chosen->settings.dmm_interval);
  EXPECT_EQ(plan.dmm_nplc, r.chosen->settings.nplc);
  EXPECT_EQ(plan.fit_terms, r.chosen->fit_terms);
}

// A candidate level or encoder replaces the plan's table: the plan of a design with the second
// level reads that level's digits.
TEST(Design, CandidateTablesReplaceThePlans) {
  const auto s = spec_from(
      "[unit]\nk1_mA_per_g = 0.2\n[targets]\nK1 = \"1000 ppm\"\n[candidates]\nsamples = [2]\n"
      "max_runs = 1\n[[candidates.level]]\nname = \"within 200 digits\"\ncatalogue = \"nt-11\"\n"
      "reading_digits = 200\n[[candidates.level]]\nname = \"within 20 digits\"\n"
      "catalogue = \"nt-11\"\nreading_digits = 20\n");
  ASSERT_EQ(s.candidates.levels.size(), 2u);
  const auto r = design::design_campaign(s, catalogue());
  ASSERT_TRUE(r.usable()) << r.reason;
  design::Design d = *r.chosen;
  d.settings.level = 1;
  EXPECT_EQ(design::design_plan(s, d, catalogue()).level_reading_digits, 20.0);
  d.settings.level = 0;
  EXPECT_EQ(design::design_plan(s, d, catalogue()).level_reading_digits, 200.0);
}

// A candidate that does not make a plan is refused at its own line in the spec, not at a line
// of the plan text made from it.
TEST(Design, CandidateThatMakesNoPlanIsNamedAtItsLine) {
  const auto s = spec_from(
      "[unit]\nk1_mA_per_g = 0.2\n[targets]\nK1 = \"40 ppm\"\n[[candidates.resistor]]\n"
      "name = \"unmeasured\"\nvalue_ohm = 500\ntcr_ppm_per_C = 15\n");
  const std::string e = error_of([&] { design::design_campaign(s, catalogue()); });
  EXPECT_EQ(e.find("spec.toml:6:1 (field 'candidates.resistor'): the resistor 'unmeasured' does "
                   "not make a plan with"),
            0u)
      << e;
}

// 400 simulated campaigns of that design (seed 1): the results' spread is the predicted u
// (within 15 %, the sampling spread of s for 400 campaigns being 3.5 %), and the fraction within
// the predicted 95 % U lies in 0.93 to 0.97 (issue 23's bounds). 400 rather than the 200 of
// issue 23: a coverage from 200 has a binomial u of 1.5 %, so that the bounds are 1.3 of them
// either side and one campaign decides (K0 covered 195 of 200 once the simulator's drift drew
// from a generator of its own); from 400 it has 1.1 %.
TEST(DesignVerify, SeedDesignCoversAsPredicted) {
  const auto s = design::read_design_spec(kDesigns + "/seed-k1-k0.toml");
  const auto cat = catalogue();
  const auto r = design::design_campaign(s, cat);
  ASSERT_TRUE(r.usable());
  design::VerifyOptions o;
  o.campaigns = 400;
  const auto v = design::verify_design(s, *r.chosen, cat, o);
  ASSERT_EQ(v.coefficients.size(), 2u);
  for (const auto& c : v.coefficients) {
    EXPECT_NEAR(c.spread / c.predicted_u, 1.0, 0.15) << c.name;
    EXPECT_GE(c.coverage, 0.93) << c.name;
    EXPECT_LE(c.coverage, 0.97) << c.name;
    EXPECT_LT(std::abs(c.mean_error), 4.0 * c.spread / std::sqrt(400.0)) << c.name;
  }
}

// The simulator in a program's own time: the clock moves only when told, never back, and an
// indexing angle's own error is where the head rests.
TEST(StationSimClock, ManualClockAndPositionErrors) {
  simulator::StationSimOptions o;
  o.unit.coefficients.k1_A_per_g = 0.2e-3;
  o.manual_clock = true;
  o.head.position_errors.push_back({90.0, 1e-5});
  simulator::StationSim sim(o);
  EXPECT_EQ(sim.now_s(), 0.0);
  sim.set_time_s(100.0);
  sim.set_time_s(50.0);
  EXPECT_EQ(sim.now_s(), 100.0);
  sim.head_move(90.0);
  EXPECT_FALSE(sim.head_settled());
  sim.set_time_s(100.0 + 3.0 + 3 * o.head.settle_s + 1.0);
  EXPECT_TRUE(sim.head_settled());
  // At rest at 90 deg + 1e-5 rad the output is K1 R g cos(1e-5) to first order K1 R g.
  const double v = sim.dmm_read_V(1.0, 10.0, sim.now_s());
  EXPECT_NEAR(v, 0.2e-3 * 500.0, 5e-5);
  simulator::StationSimOptions wall = o;
  wall.manual_clock = false;
  simulator::StationSim on_wall(wall);
  EXPECT_THROW(on_wall.set_time_s(1.0), Error);
}

}  // namespace
}  // namespace accelcal
