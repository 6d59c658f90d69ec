// `accelcal curvefit`, `fit --method n-position`, `tempco` and `allan` as a user meets them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <vector>

#include "run_command.hpp"

namespace accelcal::testing {
namespace {

using ::testing::HasSubstr;

const std::string kStrd = source_path("tests/reference/data/nist-strd/");

// Wampler1 through the program: y = 1 + x + ... + x^5 exactly; every certified coefficient 1.
// The JSON's 17 significant digits carry the library's LRE >= 12.8 through.
TEST(CliCurvefit, Wampler1Json) {
  const auto r = run_accelcal(
      {"curvefit", kStrd + "wampler1.csv", "--x", "x", "--y", "y", "--degree", "5", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["coefficients"].size(), 6u);
  for (const auto& c : j["coefficients"]) {
    EXPECT_LE(std::abs(c["value"].get<double>() - 1.0), 1e-10) << c["name"];
  }
  EXPECT_EQ(j["covariance"].size(), 6u);
  EXPECT_LE(j["residual_std"].get<double>(), 1e-8);
  EXPECT_EQ(j["dof"], 15);
}

TEST(CliCurvefit, WeightedFitUsesTheGivenUncertainties) {
  const std::string file = temp_path("weighted.csv");
  // A straight line y = 1 + 2x with u(y) = 0.1 everywhere: u(B1) = 0.1 / sqrt(sum (x - mean)^2)
  // = 0.1 / sqrt(10) for x = 0..4, whatever the residuals.
  std::ofstream(file) << "x,y,u\n0,1.01,0.1\n1,2.98,0.1\n2,5.02,0.1\n3,6.99,0.1\n4,9.0,0.1\n";
  const auto r =
      run_accelcal({"curvefit", file, "--x", "x", "--y", "y", "--weights", "u", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["coefficients"][1]["std_uncertainty"].get<double>(), 0.1 / std::sqrt(10.0), 1e-12);
  EXPECT_EQ(j["weighted"], true);
}

TEST(CliCurvefit, BadInput) {
  auto r = run_accelcal({"curvefit", kStrd + "pontius.csv", "--x", "t", "--y", "y"});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("pontius.csv:1:1 (field 't'): no column 't' (x)"));
  r = run_accelcal({"curvefit", source_path("tests/cli/bad/three_points.csv"), "--x", "x", "--y",
                    "y", "--degree", "5"});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("needs at least 6 points, got 3"));
  r = run_accelcal(
      {"curvefit", source_path("tests/cli/bad/nan.csv"), "--x", "E0_mV", "--y", "E180_mV"});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("nan.csv:2:22 (field 'E180_mV')"));
  EXPECT_EQ(
      run_accelcal({"curvefit", kStrd + "pontius.csv", "--x", "x", "--y", "y", "--degree", "21"})
          .status,
      2);
}

}  // namespace
}  // namespace accelcal::testing

namespace accelcal::testing {
namespace {

// examples/long-form/sn2001-12-position.csv is synthetic: K1 = 1.2 mA/g, K0 = 50 ug,
// K2 = 10 ug/g^2, K3 = 2 ug/g^3, Kip = 20 ug/g^2, delta_o = 100 urad, 0.3 uV noise. Each
// identified term must lie within 4 of its own standard uncertainties of the truth.
TEST(CliNPosition, TwelvePositionExample) {
  const auto r = run_accelcal({"fit", source_path("examples/long-form/sn2001-12-position.csv"),
                               "--resistance-ohm", "500", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const std::map<std::string, double> truth{{"k1_mA_per_g", 1.2},    {"k0_ug", 50.0},
                                            {"k2_ug_per_g2", 10.0},  {"k3_ug_per_g3", 2.0},
                                            {"kip_ug_per_g2", 20.0}, {"delta_o_urad", 100.0}};
  for (const auto& f : j["fits"]) {
    EXPECT_EQ(f["method"], "n_position");
    EXPECT_FALSE(f.contains("kpp_ug_per_g2"));  // never reported alone
    EXPECT_EQ(f["combinations"].size(), 2u);
    for (const auto& [key, value] : truth) {
      const double u = f["std_uncertainty"][key].get<double>();
      EXPECT_NEAR(f[key].get<double>(), value, 4 * u) << key;
    }
  }
  // The repeatability summary covers every identified term.
  EXPECT_EQ(j["summaries"].size(), 6u);
}

TEST(CliNPosition, TermsAndMethod) {
  const std::string f = source_path("examples/long-form/sn2001-12-position.csv");
  auto r = run_accelcal({"fit", f, "--resistance-ohm", "500", "--terms", "K1,K0,K2,Kpp"});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("cannot identify the terms K1, K0, K2, Kpp together"));
  r = run_accelcal({"fit", f, "--resistance-ohm", "500", "--terms", "K1,K9"});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("unknown term 'K9'"));
  r = run_accelcal({"fit", f, "--resistance-ohm", "500", "--terms", "K1,K0,delta_o", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["fits"][0]["dof"], 9);
  // The seed's four-point table through the N-position fit: the same K1 as the closed form.
  r = run_accelcal({"fit", source_path("examples/yu-xiong-2018/table1.csv"), "--resistance-ohm",
                    "500", "--method", "n-position", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["fits"][0]["k1_mA_per_g"].get<double>(), 0.1998351, 1e-12);
  EXPECT_EQ(j["fits"][0]["dof"], 0);
}

}  // namespace
}  // namespace accelcal::testing

namespace accelcal::testing {
namespace {

// examples/long-form/sn3003-temperature.csv is synthetic: scale-factor TC 40 ppm/degC and bias TC
// 2 ug/degC at 25 degC (with a 0.2 ppm/degC^2 curvature); both recovered within 4 of their
// standard uncertainties by a quadratic.
TEST(CliTempco, RecoversTheSyntheticCoefficients) {
  const auto r = run_accelcal({"tempco", source_path("examples/long-form/sn3003-temperature.csv"),
                               "--resistance-ohm", "500", "--degree", "2", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto u = nlohmann::json::parse(r.out)["units"][0];
  EXPECT_EQ(u["runs"], 8);
  EXPECT_NEAR(u["scale_factor_tc_ppm_per_C"].get<double>(), 40.0,
              4 * u["scale_factor_tc_std_uncertainty"].get<double>());
  EXPECT_NEAR(u["bias_tc_ug_per_C"].get<double>(), 2.0,
              4 * u["bias_tc_std_uncertainty"].get<double>());
  EXPECT_FALSE(u["k1_hysteresis_mA_per_g"].is_null());
}

TEST(CliTempco, NeedsTemperatures) {
  const auto r = run_accelcal(
      {"tempco", source_path("examples/yu-xiong-2018/table1.csv"), "--resistance-ohm", "500"});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("the file needs a temperature_C column"));
}

}  // namespace
}  // namespace accelcal::testing

namespace accelcal::testing {
namespace {

// White noise of 0.5 (record units) at 100 Hz written as float64: ADEV(tau) = 0.5 / sqrt(100 tau)
// and the velocity random walk 0.5 / sqrt(100) = 0.05 per sqrt(Hz).
TEST(CliAllan, BinaryRecordOfWhiteNoise) {
  const std::string file = temp_path("white.f64");
  {
    std::mt19937_64 rng(8);
    std::normal_distribution<double> d(0.0, 0.5);
    std::ofstream out(file, std::ios::binary);
    for (int i = 0; i < 1 << 17; ++i) {
      const double v = d(rng);
      out.write(reinterpret_cast<const char*>(&v), sizeof v);
    }
  }
  const auto r = run_accelcal({"allan", file, "--rate-hz", "100", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["samples"], 1 << 17);
  for (const auto& p : j["points"]) {
    if (p["n"].get<int>() < 2000) continue;
    const double expected = 0.5 / std::sqrt(100.0 * p["tau_s"].get<double>());
    const double half = 0.5 * (p["ci_high"].get<double>() - p["ci_low"].get<double>());
    EXPECT_NEAR(p["deviation"].get<double>(), expected, 3 * half) << p["tau_s"];
  }
  ASSERT_FALSE(j["noise_terms"].empty());
  EXPECT_EQ(j["noise_terms"][0]["name"], "velocity_random_walk");
  EXPECT_NEAR(j["noise_terms"][0]["value"].get<double>(), 0.05,
              3 * j["noise_terms"][0]["std_uncertainty"].get<double>());
  // The same record's total and modified deviations run too.
  EXPECT_EQ(run_accelcal({"allan", file, "--rate-hz", "100", "--kind", "totdev"}).status, 0);
  EXPECT_EQ(run_accelcal({"allan", file, "--rate-hz", "100", "--kind", "mdev", "--taus", "decade"})
                .status,
            0);
}

// Issue 22 made the Allan deviations faster (the record read into huge pages, its phase made in
// place, octave factors summed together, kernels for AVX2 and AVX-512) on the condition that the
// results stay those of before to 1e-12 relative. The deviations below are accelcal's at 70200d1,
// before those changes, of a record anyone can rebuild: two Weyl sequences, 1 000 003 samples at
// 10 Hz (past the two-thread split of 400 000 and over many whole blocks of 65 536 terms).
TEST(CliAllan, DeviationsAsBeforeTheSpeedWork) {
  const std::string file = temp_path("weyl.f64");
  {
    std::ofstream out(file, std::ios::binary);
    for (long i = 0; i < 1000003; ++i) {
      const auto x = static_cast<double>(i);
      const double v =
          std::fmod(x * 0.6180339887498949, 1.0) + std::fmod(x * 1.4142135623730951, 1.0) - 1.0;
      out.write(reinterpret_cast<const char*>(&v), sizeof v);
    }
  }
  const std::map<std::string, std::vector<double>> before = {
      {"oadev",
       {0.4892597344820048, 0.24356675056873078, 0.1615986235081842, 0.07689004443200709,
        0.043251549447157527, 0.022978243049898286, 0.013343973035917047, 0.005846715336397536,
        0.0032343985353882475, 0.0018096382569480296, 0.0008398405863813515, 0.0005079159408979921,
        0.0002611438574850196, 0.00012071375733401407, 6.99696381614754e-05, 3.405625861597384e-05,
        1.721026654849119e-05, 9.124451166402348e-06, 4.29058396665568e-06}},
      {"totdev",
       {0.4892597344820048, 0.2435685646201172, 0.16159911162591903, 0.07689206055591098,
        0.04325312535447846, 0.02297883183448749, 0.013344963965218897, 0.005847533453938608,
        0.0032356266323634187, 0.001810445734646847, 0.0008418291661355195, 0.0005100062516611778,
        0.0002625995055385597, 0.00012282026171673888, 7.213401044404646e-05, 3.527650729125043e-05,
        1.854078911282459e-05, 1.0375504705566333e-05, 6.3715825748246575e-06}},
      {"mdev",
       {0.48925973448199184, 0.1839797784474736, 0.08629782138360542, 0.04148141027087725,
        0.021255125253350063, 0.010411195535923796, 0.005081386867477399, 0.0025078675195805544,
        0.0012880984927951516, 0.0006633621495200047, 0.00032211578045853416,
        0.00015980541337853597, 8.108129076609697e-05, 4.268088053980183e-05, 2.442973312418571e-05,
        1.0947506264867045e-05, 5.043615944755004e-06, 2.0596448587559604e-06,
        9.24176252291383e-07}}};
  for (const auto& [kind, expected] : before) {
    const auto r = run_accelcal({"allan", file, "--rate-hz", "10", "--kind", kind, "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["points"].size(), expected.size()) << kind;
    for (std::size_t k = 0; k < expected.size(); ++k) {
      const double got = j["points"][k]["deviation"].get<double>();
      EXPECT_NEAR(got, expected[k], 1e-12 * expected[k])
          << kind << " at tau " << j["points"][k]["tau_s"];
    }
  }
}

// A logger's CSV starts with time (issue 17: the first column was taken, the Allan deviation of
// the clock). A column named t, time, time_s, timestamp (or time_ms) is time: it checks
// --rate-hz, and the samples are the first other column, which a note names.
TEST(CliAllan, TimeColumnChecksTheRateAndIsNotTheRecord) {
  const std::string csv = source_path("examples/allan/static-100hz.csv");
  const auto r = run_accelcal({"allan", csv, "--rate-hz", "100", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("note: " + csv + ": column 'time_s' is time"));
  EXPECT_THAT(r.err, HasSubstr("the samples are column 'output_V'"));
  const auto chosen =
      run_accelcal({"allan", csv, "--rate-hz", "100", "--column", "output_V", "--json"});
  ASSERT_EQ(chosen.status, 0) << chosen.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["column"], "output_V");
  EXPECT_EQ(j["points"], nlohmann::json::parse(chosen.out)["points"]);
  // The same samples as the raw record of examples/allan (both written by make_record.py).
  const auto raw = run_accelcal(
      {"allan", source_path("examples/allan/static-100hz.f64"), "--rate-hz", "100", "--json"});
  ASSERT_EQ(raw.status, 0) << raw.err;
  EXPECT_EQ(j["points"], nlohmann::json::parse(raw.out)["points"]);
  const auto wrong = run_accelcal({"allan", csv, "--rate-hz", "50"});
  EXPECT_EQ(wrong.status, 2);
  EXPECT_THAT(wrong.err, HasSubstr("--rate-hz 50 does not match the time column 'time_s', whose "
                                   "median step is 0.01 s (100 Hz)"));
}

// The noise terms carry the record's unit when it is given (issue 17: "(record unit)" was shown
// even with the report's --allan-unit V).
TEST(CliAllan, NoiseTermsInTheRecordsUnit) {
  const std::string csv = source_path("examples/allan/static-100hz.csv");
  const auto j = nlohmann::json::parse(
      run_accelcal({"allan", csv, "--rate-hz", "100", "--unit", "V", "--json"}).out);
  ASSERT_FALSE(j["noise_terms"].empty());
  EXPECT_EQ(j["noise_terms"][0]["unit"], "V / sqrt(Hz)");
  const auto plain =
      nlohmann::json::parse(run_accelcal({"allan", csv, "--rate-hz", "100", "--json"}).out);
  EXPECT_EQ(plain["noise_terms"][0]["unit"], "(record unit) / sqrt(Hz)");
}

TEST(CliAllan, BadInput) {
  const std::string csv = temp_path("short.csv");
  std::ofstream(csv) << "a_g\n1\n2\n3\n4\n5\n6\n";
  auto r = run_accelcal({"allan", csv, "--rate-hz", "1", "--taus", "10"});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("tau = 10 s is longer than the record allows"));
  const std::string nan = temp_path("nan.f64");
  {
    std::ofstream out(nan, std::ios::binary);
    const double v[4] = {1.0, std::nan(""), 2.0, 3.0};
    out.write(reinterpret_cast<const char*>(v), sizeof v);
  }
  r = run_accelcal({"allan", nan, "--rate-hz", "1"});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("sample 2 is not a finite number"));
  const std::string odd = temp_path("odd.bin");
  std::ofstream(odd, std::ios::binary) << "12345";
  r = run_accelcal({"allan", odd, "--rate-hz", "1"});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("8 bytes each, but the file has 5 bytes"));
  EXPECT_EQ(run_accelcal({"allan", csv, "--rate-hz", "0"}).status, 2);
}

}  // namespace
}  // namespace accelcal::testing

namespace accelcal::testing {
namespace {

// examples/long-form/sn4004-forward-reverse.csv is synthetic: the reverse sequence reads 3 ug
// higher at every angle; with 0.2 uV noise on 0.5 V per g the mean of 8 pairs is within 0.3 ug.
TEST(CliNPosition, ForwardReverseHysteresis) {
  const auto r = run_accelcal({"fit", source_path("examples/long-form/sn4004-forward-reverse.csv"),
                               "--resistance-ohm", "500", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto f = nlohmann::json::parse(r.out)["fits"][0];
  EXPECT_EQ(f["positions"], 16);
  EXPECT_EQ(f["hysteresis"]["pairs"], 8);
  EXPECT_NEAR(f["hysteresis"]["mean_ug"].get<double>(), 3.0, 0.3);
  const std::string bad = temp_path("direction.csv");
  std::ofstream(bad) << "unit,run,angle_deg,direction,output_V\nA,1,0,sideways,0.1\n";
  const auto e = run_accelcal({"fit", bad, "--resistance-ohm", "500"});
  EXPECT_EQ(e.status, 2);
  EXPECT_THAT(e.err,
              HasSubstr("direction.csv:2:7 (field 'direction'): 'sideways' is not a direction"));
}

// examples/long-form/sn5005-both-mountings.csv is synthetic (coefficients in its header): both
// mountings fitted together give every term but Koo, with K0, K2 and Kpp carrying Koo = 3 ug/g2.
// Each value lies within 4 of its own standard uncertainty (from the residuals of 0.1 uV noise)
// of the true value or combination.
TEST(CliNPosition, BothMountingsInOneFit) {
  const std::string f = source_path("examples/long-form/sn5005-both-mountings.csv");
  const auto r = run_accelcal({"fit", f, "--resistance-ohm", "500", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::map<std::string, double> truth{
      {"k1_mA_per_g", 1.2},   {"k0_ug", 53.0},         {"k2_ug_per_g2", 7.0},
      {"k3_ug_per_g3", 2.0},  {"kip_ug_per_g2", 20.0}, {"kio_ug_per_g2", -15.0},
      {"kpp_ug_per_g2", 4.0}, {"delta_o_urad", 100.0}, {"delta_p_urad", -40.0}};
  const auto j = nlohmann::json::parse(r.out);  // kept: a loop over a temporary's member dangles
  for (const auto& fit : j["fits"]) {
    EXPECT_EQ(fit["mounting"], "both");
    EXPECT_EQ(fit["positions"], 24);
    EXPECT_EQ(fit["not_identified"], nlohmann::json::array({"Koo"}));
    for (const auto& [key, value] : truth) {
      const double u = fit["std_uncertainty"][key].get<double>();
      EXPECT_GT(u, 0.0) << key;
      EXPECT_NEAR(fit[key].get<double>(), value, 4.0 * u) << key;
    }
  }
  const auto four = run_accelcal({"fit", f, "--resistance-ohm", "500", "--method", "four-point"});
  EXPECT_EQ(four.status, 2);
  EXPECT_THAT(four.err, HasSubstr("has positions in both mountings"));
  const std::string bad = temp_path("mounting.csv");
  std::ofstream(bad) << "unit,run,angle_deg,mounting,output_V\nA,1,0,door,0.1\n";
  const auto e = run_accelcal({"fit", bad, "--resistance-ohm", "500"});
  EXPECT_EQ(e.status, 2);
  EXPECT_THAT(e.err, HasSubstr("mounting.csv:2:7 (field 'mounting'): 'door' is not a mounting"));
}

// With a plan the coefficients' uncertainty comes from the instruments through the engine. For
// the seed's four-point runs it is the budget's own (`accelcal budget --data`, first order), run
// by run; for the both-mountings example both sources are reported, the instruments' is used,
// and for K1 it exceeds the residuals' (the DMM's gain and the resistor are systematic: no
// residual sees them).
TEST(CliFitPlan, UncertaintyFromTheInstruments) {
  const std::string plan = source_path("examples/yu-xiong-2018/plan.toml");
  const std::string table = source_path("examples/yu-xiong-2018/table1.csv");
  const auto fit = run_accelcal({"fit", table, "--plan", plan, "--json"});
  ASSERT_EQ(fit.status, 0) << fit.err;
  const auto budget = run_accelcal({"budget", plan, "--data", table, "--json"});
  ASSERT_EQ(budget.status, 0) << budget.err;
  const auto fits = nlohmann::json::parse(fit.out)["fits"];
  const auto runs = nlohmann::json::parse(budget.out)["runs"];
  ASSERT_EQ(fits.size(), runs.size());
  const char* keys[] = {"k1_mA_per_g", "k0_ug", "k2_ug_per_g2", "delta_o_urad"};
  for (std::size_t i = 0; i < fits.size(); ++i) {
    EXPECT_EQ(fits[i]["uncertainty_basis"], "instruments");
    for (std::size_t k = 0; k < 4; ++k) {
      const double expected =
          runs[i]["budget"]["outputs"][k]["first_order_std_uncertainty"].get<double>();
      EXPECT_NEAR(fits[i]["std_uncertainty"][keys[k]].get<double>() / expected, 1.0, 1e-12)
          << i << ' ' << keys[k];
    }
  }
  const auto both =
      run_accelcal({"fit", source_path("examples/long-form/sn5005-both-mountings.csv"), "--plan",
                    plan, "--json"});
  ASSERT_EQ(both.status, 0) << both.err;
  const auto f = nlohmann::json::parse(both.out)["fits"][0];
  EXPECT_EQ(f["uncertainty_basis"], "instruments");
  EXPECT_EQ(f["std_uncertainty"], f["u_instruments"]);
  EXPECT_EQ(f["u_instruments"].size(), 9u);
  EXPECT_GT(f["u_instruments"]["k1_mA_per_g"].get<double>(),
            10.0 * f["u_residuals"]["k1_mA_per_g"].get<double>());
  const auto clash = run_accelcal({"fit", table, "--plan", plan, "--resistance-ohm", "500"});
  EXPECT_EQ(clash.status, 2);
  EXPECT_THAT(clash.err, HasSubstr("--plan excludes --resistance-ohm"));
}

}  // namespace
}  // namespace accelcal::testing
