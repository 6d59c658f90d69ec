// `accelcal curvefit` as a user meets it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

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
  const std::string file = ::testing::TempDir() + "weighted.csv";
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
  EXPECT_THAT(r.err, HasSubstr("pontius.csv:1:1 (field 't'): no column 't' (--x)"));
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
