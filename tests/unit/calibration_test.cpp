#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <random>

#include "accelcal/calibration/n_position_station.hpp"
#include "accelcal/calibration/station_model.hpp"
#include "accelcal/fit/four_point.hpp"
#include "accelcal/fit/n_position.hpp"
#include "accelcal/model/static_model.hpp"
#include "accelcal/seed/seed.hpp"
#include "accelcal/stats/summary.hpp"
#include "accelcal/stats/variance_test.hpp"
#include "error_message.hpp"
#include "scratch.hpp"
#include "tumble_simulation.hpp"

namespace accelcal::calibration {
namespace {

Catalogue project_catalogue() {
  return Catalogue(std::string(ACCELCAL_SOURCE_DIR) + "/catalogue");
}

Plan seed_plan() {
  return read_plan(std::string(ACCELCAL_SOURCE_DIR) + "/examples/yu-xiong-2018/plan.toml",
                   project_catalogue());
}

// The figures the catalogue must reproduce (docs/reference-values.md §3; Yu & Xiong 2018 §3.2,
// §3.4).
TEST(Catalogue, Keysight34401aArithmetic) {
  const Dmm dmm = project_catalogue().dmm("keysight-34401a");
  const auto dcv = dmm_error_bounds(dmm.range("dcv", "1 V"), "1y");
  EXPECT_NEAR(dcv.half_width(0.1), 1.1e-5, 1e-18);  // 0.004 % of 0.1 V + 0.0007 % of 1 V
  EXPECT_NEAR(dcv.half_width(1.0), 47e-6, 1e-18);   // the service guide's +-47 uV at full scale
  EXPECT_DOUBLE_EQ(dcv.gain_relative, 4e-5);
  EXPECT_DOUBLE_EQ(dcv.offset, 7e-6);
  const auto ohm = dmm_error_bounds(dmm.range("ohm4w", "1 kOhm"), "1y");
  EXPECT_NEAR(ohm.half_width(500.0), 0.06, 1e-15);  // 0.010 % of 500 + 0.001 % of 1 kOhm
  EXPECT_EQ(dmm.gain_class, ErrorClass::systematic);
}

// Yu & Xiong 2018 §3.1: (1 + 200 x 2 %) x 0.2" = 1.0" = 4.85e-6 rad (the paper rounds to 5e-6).
TEST(Catalogue, Nt11AndGrating) {
  const Level level = project_catalogue().level("nt-11");
  EXPECT_NEAR(level.max_error_rad(200), std::numbers::pi / 648000.0, 1e-20);
  const Encoder enc = project_catalogue().encoder("grating-5000");
  EXPECT_DOUBLE_EQ(enc.ruling_error_arcsec, 10.0);
  EXPECT_EQ(enc.counting_class, ErrorClass::random);
}

TEST(Catalogue, ErrorsSayWhatThereIs) {
  const Catalogue c = project_catalogue();
  EXPECT_NE(testing::error_message([&] { c.dmm("fluke-8508a"); }).find("it has: "),
            std::string::npos);
  const Dmm dmm = c.dmm("keysight-34401a");
  EXPECT_NE(testing::error_message([&] { dmm.range("dcv", "2 V"); }).find("dcv \"1 V\""),
            std::string::npos);
  EXPECT_NE(testing::error_message([&] {
              dmm_error_bounds(dmm.range("dcv", "1 V"), "2y");
            }).find("it has: 1y, 24h, 90d"),
            std::string::npos);
  EXPECT_NE(
      testing::error_message([&] { c.level("keysight-34401a"); }).find("is a dmm, not a level"),
      std::string::npos);
}

// A range's unit is read by UDUNITS-2: its full scale comes out in the SI unit of the function
// (100 mV is 0.1 V), and a unit that is not what the function reads is refused.
TEST(Catalogue, RangeUnitsAreParsedAndConverted) {
  const auto dir = testing::scratch_dir() / "catalogue_range_units";
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& unit) {
    std::ofstream(dir / "dmm.toml") << "kind = \"dmm\"\nname = \"test DMM\"\n[[range]]\n"
                                       "function = \"dcv\"\nname = \"100 mV\"\n"
                                       "full_scale = 100\nunit = \""
                                    << unit << "\"\naccuracy = { 1y = [0.005, 0.0035] }\n";
  };
  write("mV");
  const Dmm dmm = Catalogue(dir.string()).dmm("dmm");
  EXPECT_DOUBLE_EQ(dmm.range("dcv", "100 mV").full_scale, 0.1);
  EXPECT_EQ(dmm.range("dcv", "100 mV").unit, "V");
  write("ohm");
  EXPECT_NE(testing::error_message([&] {
              Catalogue(dir.string()).dmm("dmm");
            }).find("a dcv range reads in V, not in 'ohm'"),
            std::string::npos);
  write("volts_of_the_moon");
  EXPECT_NE(testing::error_message([&] {
              Catalogue(dir.string()).dmm("dmm");
            }).find("unknown unit 'volts_of_the_moon'"),
            std::string::npos);
}

// A plan written to a file of this test's own: CTest runs tests in parallel processes.
Plan plan_from(const std::string& text) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = testing::scratch_dir() /
                   ("plan_" + std::string(info->test_suite_name()) + "_" + info->name());
  std::filesystem::create_directories(dir);
  const auto path = (dir / "plan.toml").string();
  std::ofstream(path) << text;
  return read_plan(path, project_catalogue());
}

const char* kPlanTail = R"(
[dmm]
catalogue = "keysight-34401a"
function = "dcv"
range = "1 V"
interval = "1y"
[resistor]
value_ohm = 500
tcr_ppm_per_C = 15
[resistor.measured]
catalogue = "keysight-34401a"
function = "ohm4w"
range = "1 kOhm"
interval = "1y"
[level]
catalogue = "nt-11"
reading_digits = 200
[encoder]
catalogue = "grating-5000"
)";

TEST(Plan, ReadsTheSeedStation) {
  const Plan p = seed_plan();
  EXPECT_EQ(p.mounting, model::Mounting::output_axis_along_head);
  EXPECT_DOUBLE_EQ(p.resistor_half_width_ohm, 0.06);
  EXPECT_EQ(p.temperature_class, ErrorClass::random);
  ASSERT_TRUE(p.published);
}

// An entry with a temperature coefficient: a lab band 3 degC beyond Tcal +- 5 degC adds
// 3 x (0.0005 % of reading + 0.0001 % of range) to the 1 year bounds (figures made up for the
// test, not a real instrument's).
TEST(Catalogue, TemperatureCoefficientOutsideTheBand) {
  const auto dir = testing::scratch_dir() / "catalogue_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "test-dmm.toml")
      << "kind = \"dmm\"\nname = \"test DMM\"\n[[range]]\nfunction = \"dcv\"\nname = \"1 V\"\n"
         "full_scale = 1.0\naccuracy = { 1y = [0.0040, 0.0007] }\n"
         "temperature_coefficient = [0.0005, 0.0001]\n";
  const Dmm d = Catalogue(dir.string()).dmm("test-dmm");
  const auto inside = dmm_error_bounds(d.range("dcv", "1 V"), "1y", 0.0, d.name);
  const auto outside = dmm_error_bounds(d.range("dcv", "1 V"), "1y", 3.0, d.name);
  EXPECT_NEAR(outside.gain_relative - inside.gain_relative, 3 * 0.0005e-2, 1e-18);
  EXPECT_NEAR(outside.offset - inside.offset, 3 * 0.0001e-2, 1e-18);
  const Dmm k = project_catalogue().dmm("keysight-34401a");
  EXPECT_THROW(dmm_error_bounds(k.range("dcv", "1 V"), "1y", 3.0, k.name), Error);
}

TEST(Plan, ResistorFromACertificate) {
  std::string text = kPlanTail;
  const std::string measured =
      "[resistor.measured]\ncatalogue = \"keysight-34401a\"\nfunction = \"ohm4w\"\nrange = "
      "\"1 kOhm\"\ninterval = \"1y\"\n";
  const auto at = text.find(measured);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, measured.size(),
               "[resistor.certificate]\nexpanded_ohm = 0.004\ncoverage_factor = 2\n");
  const Plan p = plan_from(text);
  EXPECT_DOUBLE_EQ(p.resistor_certificate_u_ohm, 0.002);
  const StationModel m = station_model(p, nominal_readings(p));
  EXPECT_EQ(m.inputs[6].components[0].distribution, uncertainty::Distribution::normal);
  EXPECT_DOUBLE_EQ(m.inputs[6].components[0].std_uncertainty, 0.002);
  // Both, or neither, is an error.
  EXPECT_NE(testing::error_message([&] {
              plan_from(std::string(kPlanTail) +
                        "[resistor.certificate]\nexpanded_ohm = 0.004\ncoverage_factor = 2\n");
            }).find("one of the two"),
            std::string::npos);
}

TEST(Plan, Errors) {
  EXPECT_NE(testing::error_message([] {
              plan_from("[lab]\ntemperature_C = 23\nhalf_range_C = 8\n" + std::string(kPlanTail));
            }).find("gives no temperature coefficient"),
            std::string::npos);
  EXPECT_NE(testing::error_message([] {
              plan_from("colour = \"red\"\n" + std::string(kPlanTail));
            }).find("unknown key 'colour'"),
            std::string::npos);
  EXPECT_NE(testing::error_message([] {
              plan_from("positions_deg = [0, 120, 240]\n" + std::string(kPlanTail));
            }).find("positions_deg must be [0, 90, 180, 270]"),
            std::string::npos);
  const std::string wrong_class = std::string(kPlanTail) + "ruling = \"sometimes\"\n";
  EXPECT_NE(testing::error_message([&] { plan_from(wrong_class); }).find("not an error class"),
            std::string::npos);
}

// Local gravity (issue 38): measured in any acceleration unit with its U and source, computed
// from latitude and height, assumed only when said, each refused with its field when wrong.
TEST(Plan, SiteGravity) {
  const Plan measured = plan_from(
      "[gravity]\nsite = \"lab 2\"\nvalue_m_s2 = \"979416.8 mGal\"\n"
      "expanded_uncertainty_m_s2 = \"0.01 mGal\"\ncoverage_factor = 2\n"
      "source = \"FG5 survey, certificate G-17\"\n" +
      std::string(kPlanTail));
  EXPECT_EQ(measured.gravity.origin, gravity::Origin::measured);
  EXPECT_NEAR(measured.gravity.value_m_per_s2, 9.794168, 1e-12);
  EXPECT_NEAR(measured.gravity.std_uncertainty_m_per_s2, 5e-8, 1e-20);
  EXPECT_EQ(measured.gravity.source, "FG5 survey, certificate G-17");
  EXPECT_TRUE(measured.gravity_stated);
  const Plan in_g_n = plan_from(
      "[gravity]\nvalue_m_s2 = \"0.998727 g_n\"\nstd_uncertainty_m_s2 = 1e-6\n"
      "source = \"network point 17\"\n" +
      std::string(kPlanTail));
  EXPECT_NEAR(in_g_n.gravity.value_g(), 0.998727, 1e-12);
  const Plan computed =
      plan_from("[gravity]\nlatitude_deg = 31.2\nheight_m = \"10 m\"\n" + std::string(kPlanTail));
  EXPECT_EQ(computed.gravity.origin, gravity::Origin::computed);
  EXPECT_NEAR(computed.gravity.value_m_per_s2, 9.794167534556, 1e-9);
  EXPECT_DOUBLE_EQ(computed.gravity.std_uncertainty_m_per_s2, 5e-4);
  // No [gravity]: taken as g_n, per local g; so is the older value_g = 1.
  EXPECT_FALSE(plan_from(kPlanTail).gravity.per_standard_gravity());
  EXPECT_FALSE(plan_from(kPlanTail).gravity_stated);
  EXPECT_FALSE(plan_from("[gravity]\nvalue_g = 1.0\n" + std::string(kPlanTail))
                   .gravity.per_standard_gravity());
  EXPECT_FALSE(plan_from("[gravity]\nassume_standard = true\n" + std::string(kPlanTail))
                   .gravity.per_standard_gravity());
  auto message = [](const std::string& gravity) {
    return testing::error_message([&] { plan_from(gravity + kPlanTail); });
  };
  EXPECT_NE(
      message("[gravity]\nvalue_m_s2 = 9.7\nstd_uncertainty_m_s2 = 0\nsource = \"x\"\n")
          .find("field 'gravity.value_m_s2'): 9.7 m/s^2 is not gravity on the Earth's surface"),
      std::string::npos);
  EXPECT_NE(message("[gravity]\nvalue_m_s2 = 9.79\nstd_uncertainty_m_s2 = 1e-6\n")
                .find("a measured gravity needs its source"),
            std::string::npos);
  EXPECT_NE(message("[gravity]\nvalue_m_s2 = 9.79\nsource = \"x\"\n")
                .find("a measured gravity needs its uncertainty"),
            std::string::npos);
  EXPECT_NE(
      message("[gravity]\nvalue_m_s2 = \"9.79 m\"\nstd_uncertainty_m_s2 = 0\nsource = \"x\"\n")
          .find("gravity.value_m_s2"),
      std::string::npos);
  EXPECT_NE(message("[gravity]\nlatitude_deg = 31.2\nheight_m = 10\nassume_standard = true\n")
                .find("give one way of knowing the site's gravity"),
            std::string::npos);
  EXPECT_NE(message("[gravity]\n").find("say how the site's gravity is known"), std::string::npos);
  EXPECT_NE(message("[gravity]\nassume_standard = false\n").find("assume_standard must be true"),
            std::string::npos);
  EXPECT_NE(message("[gravity]\nlatitude_deg = 95\nheight_m = 0\n")
                .find("latitude_deg must lie in [-90, 90]"),
            std::string::npos);
}

// A station's [site] gravity for a plan that states none; a plan's own stays, with a note.
TEST(Plan, StationSiteGravity) {
  const gravity::SiteGravity site = gravity::measured(9.7941, 1e-7, "survey", "lab 2");
  Plan p = plan_from(kPlanTail);
  EXPECT_EQ(apply_site_gravity(p, site), "");
  EXPECT_EQ(p.gravity.value_m_per_s2, 9.7941);
  Plan own = plan_from("[gravity]\nlatitude_deg = 31.2\nheight_m = 10\n" + std::string(kPlanTail));
  EXPECT_NE(apply_site_gravity(own, site).find("is used instead of the station's site gravity"),
            std::string::npos);
  EXPECT_EQ(own.gravity.origin, gravity::Origin::computed);
  // An assumption gives way to the site's gravity, with a note.
  Plan assumed = plan_from("[gravity]\nassume_standard = true\n" + std::string(kPlanTail));
  EXPECT_NE(apply_site_gravity(assumed, site).find("the plan assumes g_n"), std::string::npos);
  EXPECT_EQ(assumed.gravity.origin, gravity::Origin::measured);
}

// [fit] terms: the model an N-position run is fitted with (issue 23: a design fitting the
// four-point model's terms at twelve positions), checked at its line.
TEST(Plan, FitTerms) {
  const Plan p = plan_from(std::string(kPlanTail) + "[fit]\nterms = [\"K1\", \"K0\", \"K2\"]\n");
  EXPECT_EQ(p.fit_terms,
            (std::vector<model::Coefficient>{model::Coefficient::k1, model::Coefficient::k0,
                                             model::Coefficient::k2}));
  EXPECT_TRUE(seed_plan().fit_terms.empty());
  auto error = [](const std::string& fit) {
    return testing::error_message([&] { plan_from(std::string(kPlanTail) + "[fit]\n" + fit); });
  };
  EXPECT_NE(error("terms = [\"K1\", \"K7\"]\n").find("each of fit.terms must be one of K1, K0"),
            std::string::npos);
  EXPECT_NE(error("terms = [\"K1\", \"K0\", \"K0\"]\n").find("the term K0 is given twice"),
            std::string::npos);
  EXPECT_NE(error("terms = [\"K0\"]\n").find("fit.terms must include K1"), std::string::npos);
  EXPECT_NE(error("order = 3\n").find("unknown key 'order'"), std::string::npos);
}

// A value with its unit where a key's name gives one (issue 17: "500 Ω in a file"): converted
// by the units library, and a value of another quantity refused at its line.
TEST(Plan, ValuesWithTheirUnits) {
  auto with = [](const std::string& from, const std::string& to) {
    std::string text = std::string("nominal_output_V = \"600 mV\"\n") + kPlanTail;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  const Plan p = plan_from(with("value_ohm = 500", "value_ohm = \"0.5 kΩ\""));
  EXPECT_DOUBLE_EQ(p.resistor_ohm, 500.0);
  EXPECT_DOUBLE_EQ(p.nominal_output_V, 0.6);
  EXPECT_DOUBLE_EQ(
      plan_from(with("reading_digits = 200", "reading_digits = 200\nangle_rad = \"21 urad\""))
          .level_angle_rad,
      21e-6);
  const std::string wrong =
      testing::error_message([&] { plan_from(with("value_ohm = 500", "value_ohm = \"500 V\"")); });
  EXPECT_NE(wrong.find("resistor.value_ohm"), std::string::npos) << wrong;
  EXPECT_NE(wrong.find(":9:"), std::string::npos) << wrong;  // the line of value_ohm
}

// [limits] (issue 18): a coefficient's tolerance limits with their units, in the coefficient's
// reported unit, one-sided or two; a wrong name or order refused at its key.
TEST(Plan, SpecificationLimits) {
  const Plan p = plan_from(std::string(kPlanTail) +
                           "[limits]\nK0 = { lower = \"-2 mg\", upper = 2000 }\n"
                           "K1 = { upper = \"1.2 mA/g\" }\ndelta_o = { lower = \"-1 mrad\" }\n");
  ASSERT_EQ(p.limits.size(), 3u);  // in Coefficient order: K1, K0, delta_o
  EXPECT_EQ(p.limits[0].coefficient, model::Coefficient::k1);
  EXPECT_FALSE(p.limits[0].limits.lower);
  EXPECT_DOUBLE_EQ(*p.limits[0].limits.upper, 1.2);
  EXPECT_EQ(p.limits[1].coefficient, model::Coefficient::k0);
  EXPECT_DOUBLE_EQ(*p.limits[1].limits.lower, -2000.0);  // µg
  EXPECT_DOUBLE_EQ(*p.limits[1].limits.upper, 2000.0);
  EXPECT_DOUBLE_EQ(*p.limits[2].limits.lower, -1000.0);  // µrad
  const auto error = [](const std::string& limits) {
    return testing::error_message(
        [&] { plan_from(std::string(kPlanTail) + "[limits]\n" + limits + "\n"); });
  };
  EXPECT_THAT(error("K9 = { upper = 1 }"), ::testing::HasSubstr("'K9' is not a coefficient"));
  EXPECT_THAT(error("K0 = { lower = 5, upper = 1 }"), ::testing::HasSubstr("is not below"));
  EXPECT_THAT(error("K0 = { }"), ::testing::HasSubstr("give the limit's 'lower', 'upper'"));
  EXPECT_THAT(error("K0 = { upper = \"5 V\" }"), ::testing::HasSubstr("limits.K0.upper"));
  EXPECT_THAT(error("K0 = { max = 5 }"), ::testing::HasSubstr("unknown key 'max'"));
}

// At zero instrument errors the station model is the four-point closed form (both mountings,
// tilted base, random readings).
TEST(StationModel, ReducesToTheClosedForm) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> e(-1e-3, 1e-3);
  for (auto mounting :
       {model::Mounting::output_axis_along_head, model::Mounting::pendulous_axis_along_head}) {
    Plan p = plan_from(kPlanTail);
    p.mounting = mounting;
    p.level_angle_rad = 2e-4;
    RunReadings r;
    r.output_V = {e(rng), 0.1 + e(rng), e(rng), -0.1 + e(rng)};
    const StationModel m = station_model(p, r);
    std::vector<double> x;
    for (const auto& in : m.inputs) x.push_back(in.value);
    const auto y = m.function(std::span<const double>(x));
    fit::FourPointOptions o;
    o.level_angle_rad = 2e-4;
    o.mounting = mounting;
    const auto cf = fit::fit_four_point(
        {r.output_V[0] / 500, r.output_V[1] / 500, r.output_V[2] / 500, r.output_V[3] / 500}, o);
    EXPECT_NEAR(y[0], cf.k1_A_per_g * 1e3, 1e-15);
    EXPECT_NEAR(y[1], cf.k0_g * 1e6, 1e-8);
    EXPECT_NEAR(y[2], cf.k2_g_per_g2 * 1e6, 1e-8);
    EXPECT_NEAR(y[3], cf.misalignment_rad * 1e6, 1e-8);
  }
}

// One DMM on one range for all readings: its offset cancels in K1 (E90 - E270, E180 - E0) and
// its gain does not. By hand: dK1/dg = -K1, so the gain's contribution is K1 a_g / sqrt(3) with
// a_g = 4e-5 (0.004 % of reading), i.e. 0.2 mA/g x 2.309e-5 = 4.62e-6 mA/g.
TEST(StationModel, DmmOffsetCancelsInK1AndGainDoesNot) {
  const Plan p = seed_plan();
  const StationModel m = station_model(p, nominal_readings(p));
  const auto r = uncertainty::propagate(m.inputs, {}, m.function, m.output_names, m.output_units,
                                        propagation_options(p));
  const auto& k1 = r.outputs[0];
  double gain = -1.0, offset = -1.0;
  for (const auto& row : k1.budget) {
    if (row.input == "dmm_gain") gain = row.contribution;
    if (row.input == "dmm_offset") offset = row.contribution;
  }
  EXPECT_NEAR(gain, -0.2 * 4e-5 / std::sqrt(3.0), 1e-15);
  EXPECT_EQ(offset, 0.0);
  // Whereas K0, from E0 + E180, sees the offset twice over.
  double k0_offset = 0.0;
  for (const auto& row : r.outputs[1].budget) {
    if (row.input == "dmm_offset") k0_offset = row.contribution;
  }
  EXPECT_NEAR(std::abs(k0_offset), 7e-6 / std::sqrt(3.0) / (0.2e-3 * 500) * 1e6, 1e-6);
}

TEST(StationModel, ClassesSplitTheComponents) {
  const Plan p = seed_plan();
  const StationModel m = station_model(p, nominal_readings(p));
  const auto random = inputs_of_class(m, ErrorClass::random);
  std::size_t n = 0;
  for (const auto& in : random) n += in.components.size();
  EXPECT_EQ(n, 5u);  // the resistor's temperature part and the four counting errors
}

// Yu & Xiong 2018 §3.5 from the plan's printed figures: u_c = 2.66e-8 A/g, which the paper states
// as 2.6e-8 A/g, U = 5.2e-5 mA/g (k = 2).
TEST(StationModel, PublishedArithmeticFromThePlan) {
  const auto b = seed::published_arithmetic(seed_plan());
  EXPECT_NEAR(b.u_c_A_per_g, 2.66e-8, 0.005e-8);
  EXPECT_EQ(std::floor(b.u_c_A_per_g * 1e9) / 10.0, 2.6);
  EXPECT_NEAR(2.0 * std::floor(b.u_c_A_per_g * 1e9) / 10.0 * 1e-8 * 1e3, 5.2e-5, 1e-18);
}

// A 12-position run in both mountings of the docs/reference-values.md §2 unit with Kio and delta_p
// added, noise_V of noise per reading (its s of 4 samples given), at the seed plan's 500 ohm;
// fitted, and its station model built for the terms the fit identified.
struct BothMountingsCase {
  Plan plan = seed_plan();
  std::vector<PositionVoltage> run;
  fit::NPositionResult fit;
  std::vector<fit::Term> terms;
  StationModel model;
};

BothMountingsCase both_mountings_case(std::uint64_t seed, double noise_V) {
  model::Coefficients c = testing::standards_notes_case();
  c.kio_g_per_g2 = -15e-6;
  c.delta_p_rad = -40e-6;
  BothMountingsCase b;
  b.plan.level_angle_rad = 2e-4;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_V);
  std::vector<double> angles, currents;
  std::vector<model::Mounting> mountings;
  for (auto m :
       {model::Mounting::output_axis_along_head, model::Mounting::pendulous_axis_along_head}) {
    for (int k = 0; k < 12; ++k) {
      const double deg = 30.0 * k;
      const double v = b.plan.resistor_ohm * testing::current_at(c, m, deg, 2e-4, 1.0);
      b.run.push_back({deg, m, v + noise(rng), 2.0 * noise_V, 4});  // s/sqrt(4) = noise_V
      angles.push_back(deg);
      currents.push_back(b.run.back().output_V / b.plan.resistor_ohm);
      mountings.push_back(m);
    }
  }
  fit::NPositionOptions o;
  o.level_angle_rad = 2e-4;
  b.fit = fit::fit_n_position(angles, currents, mountings, o);
  for (const auto& t : b.fit.terms) b.terms.push_back(t.term);
  b.model = n_position_station_model(b.plan, b.run, b.terms);
  return b;
}

// At zero instrument errors the model is the fit: the same terms, the same values.
// The sources a unit's history matches calibrations by (issue 45): the instrument as the plan
// names it, with its certificate when the plan gives one; a new certificate is a new source.
TEST(StationModel, SourcesNameTheInstrumentsCertificate) {
  std::ifstream in(std::string(ACCELCAL_SOURCE_DIR) + "/examples/yu-xiong-2018/plan.toml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto with_dmm_certificate = [&](const std::string& number) {
    std::string t = text;
    const std::string at = "interval = \"1y\"\n";
    t.insert(t.find(at) + at.size(), "certificate_number = \"" + number + "\"\n");
    return parse_plan(t, "plan.toml", project_catalogue());
  };
  const auto source_of = [](const Plan& p, const std::string& input) {
    const StationModel m = station_model(p, nominal_readings(p));
    for (std::size_t i = 0; i < m.inputs.size(); ++i) {
      if (m.inputs[i].name == input) return m.sources.at(i).at(0);
    }
    return std::string("none");
  };
  const Plan a = with_dmm_certificate("NIM-DCV-2026-0412");
  const Plan b = with_dmm_certificate("NIM-DCV-2027-0388");
  EXPECT_EQ(a.dmm_certificate, "NIM-DCV-2026-0412");
  EXPECT_THAT(source_of(a, "dmm_gain"), ::testing::HasSubstr("certificate NIM-DCV-2026-0412"));
  EXPECT_NE(source_of(a, "dmm_gain"), source_of(b, "dmm_gain"));
  EXPECT_EQ(source_of(a, "dmm_gain"),
            source_of(with_dmm_certificate("NIM-DCV-2026-0412"), "dmm_gain"));
  // The other instruments are the same in both (the seed plan assumes g_n: g has no component).
  for (const char* same : {"R", "t0", "d0"}) {
    EXPECT_EQ(source_of(a, same), source_of(b, same)) << same;
  }
  // Each component of each input has its source.
  const StationModel m = station_model(a, nominal_readings(a));
  ASSERT_EQ(m.sources.size(), m.inputs.size());
  for (std::size_t i = 0; i < m.inputs.size(); ++i) {
    EXPECT_EQ(m.sources[i].size(), m.inputs[i].components.size()) << m.inputs[i].name;
  }
  // A certificate number is a name: control characters are refused at the key.
  std::string bad = text;
  bad.insert(bad.find("[level]\n") + 8, "certificate_number = \"EX\\u0007-1\"\n");
  EXPECT_THAT(testing::error_message([&] { parse_plan(bad, "plan.toml", project_catalogue()); }),
              ::testing::HasSubstr("level.certificate_number"));
}

TEST(NPositionStation, ReducesToTheFit) {
  const auto b = both_mountings_case(11, 1e-7);
  const auto& r = b.fit;
  const auto& m = b.model;
  ASSERT_EQ(r.terms.size(), 9u);
  ASSERT_EQ(m.function.outputs(), r.terms.size());
  std::vector<double> x;
  for (const auto& in : m.inputs) x.push_back(in.value);
  const auto y = m.function(std::span<const double>(x));
  EXPECT_NEAR(y[0] / r.terms[0].reported(), 1.0, 1e-13);
  for (std::size_t k = 1; k < y.size(); ++k) {
    EXPECT_NEAR(y[k], r.terms[k].reported(), 1e-8) << r.terms[k].name;  // ug, urad
  }
}

// Propagated through the engine, reading noise of u per reading alone gives the least-squares
// covariance u^2 / R^2 (A^T A)^-1: here the fit's residual covariance, rescaled from its s to
// u. The DMM's gain moves K1 by K1 u(gain) and no ratio term; the resistor likewise.
TEST(NPositionStation, EngineCovarianceIsTheLeastSquaresOne) {
  const double u_V = 1e-7;
  const auto b = both_mountings_case(12, u_V);
  const auto& [p, run, r, terms, m] = b;
  uncertainty::PropagationOptions po;
  po.higher_order_auto_limit = 0;
  std::vector<uncertainty::Input> readings_only = m.inputs;
  for (std::size_t i = run.size(); i < readings_only.size(); ++i)
    readings_only[i].components.clear();
  const auto res =
      uncertainty::propagate(readings_only, {}, m.function, m.output_names, m.output_units, po);
  const double scale = (u_V / p.resistor_ohm) / r.residual_std_A;
  for (std::size_t k = 0; k < terms.size(); ++k) {
    // The fit's covariance is SI, the model's outputs are in the reported units.
    const double expected = std::sqrt(r.covariance(k, k)) * model::info(terms[k]).from_si * scale;
    EXPECT_NEAR(res.outputs[k].std_uncertainty / expected, 1.0, 1e-6) << m.output_names[k];
  }
  // The gain alone: u(K1) = K1 a / sqrt(3), every ratio term untouched.
  std::vector<uncertainty::Input> gain_only = m.inputs;
  for (std::size_t i = 0; i < gain_only.size(); ++i) {
    if (gain_only[i].name != "dmm_gain") gain_only[i].components.clear();
  }
  const auto g =
      uncertainty::propagate(gain_only, {}, m.function, m.output_names, m.output_units, po);
  EXPECT_NEAR(g.outputs[0].std_uncertainty,
              g.outputs[0].value * p.dmm_bounds.gain_relative / std::sqrt(3.0), 1e-15);
  for (std::size_t k = 1; k < terms.size(); ++k) {
    EXPECT_LT(g.outputs[k].std_uncertainty, 1e-9) << m.output_names[k];
  }
  EXPECT_THROW(n_position_station_model(p, std::span(run).first(3), terms), Error);
}

// Simulated campaigns whose true spread is known: the temperature of each run drawn from the
// lab band moves R, and with it the fitted K1 = K1 R_true / R. With nothing else varying the
// verdict is "consistent" in about 95 % of campaigns (alpha = 0.05); with an extra run-to-run
// instability of three times the predicted sigma it is "more spread" nearly always.
TEST(SpreadTest, SimulatedCampaigns) {
  const Plan p = seed_plan();
  const StationModel m = station_model(p, nominal_readings(p));
  const auto random =
      uncertainty::propagate(inputs_of_class(m, ErrorClass::random), {}, m.function, m.output_names,
                             m.output_units, propagation_options(p));
  const double sigma = random.outputs[0].std_uncertainty;          // mA/g
  EXPECT_NEAR(sigma, 0.2 * 15e-6 * 5 / std::sqrt(3.0), 0.002e-6);  // by hand, the counting adds ~0
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> dt(-5.0, 5.0);
  std::normal_distribution<double> extra(0.0, 3 * sigma);
  int consistent = 0, too_large = 0;
  const int campaigns = 400;
  for (int c = 0; c < campaigns; ++c) {
    std::vector<double> k1, k1_unstable;
    for (int run = 0; run < 8; ++run) {
      const double fitted = 0.2 * (1.0 + 15e-6 * dt(rng));
      k1.push_back(fitted);
      k1_unstable.push_back(fitted + extra(rng));
    }
    consistent += stats::chi_square_variance_test(*stats::summarize(k1).s, 8, sigma).verdict ==
                  stats::SpreadVerdict::consistent;
    too_large +=
        stats::chi_square_variance_test(*stats::summarize(k1_unstable).s, 8, sigma).verdict ==
        stats::SpreadVerdict::more_than_predicted;
  }
  // Binomial(400, 0.95): 380 expected, sd 4.4; the rectangular draws make the test a little
  // conservative, so the bound is 360.
  EXPECT_GE(consistent, 360);
  EXPECT_GE(too_large, 380);
}

// The chi-square test by hand: n = 8, s = sigma gives X = 7; the chi-square(7) distribution
// function at 7 is 0.5711, so p = 2 (1 - 0.5711) = 0.858.
TEST(SpreadTest, ByHand) {
  const auto t = stats::chi_square_variance_test(2.0, 8, 2.0);
  EXPECT_DOUBLE_EQ(t.statistic, 7.0);
  EXPECT_NEAR(t.p_value, 0.858, 0.001);
  EXPECT_EQ(t.verdict, stats::SpreadVerdict::consistent);
  EXPECT_EQ(stats::chi_square_variance_test(0.5, 8, 2.0).verdict,
            stats::SpreadVerdict::less_than_predicted);
  EXPECT_EQ(stats::chi_square_variance_test(4.0, 8, 2.0).verdict,
            stats::SpreadVerdict::more_than_predicted);
  EXPECT_THROW(stats::chi_square_variance_test(1.0, 1, 2.0), Error);
  EXPECT_THROW(stats::chi_square_variance_test(1.0, 8, 0.0), Error);
}

}  // namespace
}  // namespace accelcal::calibration
