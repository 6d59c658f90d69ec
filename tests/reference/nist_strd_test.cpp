// Polynomial least squares against the NIST StRD certified values (tests/reference/data/
// nist-strd/). Required: LRE >= 10 on every coefficient, >= 8 on every non-zero certified
// standard deviation. The achieved LREs are printed.
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "accelcal/fit/polynomial.hpp"

namespace accelcal::fit {
namespace {

std::vector<std::vector<double>> read_columns(const std::string& path, std::size_t columns,
                                              std::size_t skip_first_column = 0) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> out(columns);
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::size_t c = 0, k = 0;
    while (std::getline(ss, cell, ',')) {
      if (k++ < skip_first_column) continue;
      out.at(c++).push_back(std::stod(cell));
    }
  }
  return out;
}

void check(const std::string& name, int degree) {
  const std::string dir = std::string(ACCELCAL_SOURCE_DIR) + "/tests/reference/data/nist-strd/";
  const auto data = read_columns(dir + name + ".csv", 2);
  const auto cert = read_columns(dir + name + "_certified.csv", 2, 1);
  const auto f = fit_polynomial(data[0], data[1], degree);
  ASSERT_TRUE(f.usable) << f.reason;
  EXPECT_TRUE(f.warnings.empty()) << name << ": " << f.warnings.front();  // none is flagged
  ASSERT_EQ(f.coefficients.size(), cert[0].size());
  for (std::size_t j = 0; j < cert[0].size(); ++j) {
    const double lre_b = log_relative_error(f.coefficients[j], cert[0][j]);
    const double lre_s = log_relative_error(f.std_uncertainty[j], cert[1][j]);
    std::cout << "  " << name << " B" << j << ": LRE " << lre_b << " (coefficient), " << lre_s
              << " (standard deviation" << (cert[1][j] == 0.0 ? ", certified 0" : "") << ")\n";
    EXPECT_GE(lre_b, 10.0) << name << " B" << j;
    if (cert[1][j] != 0.0) {
      EXPECT_GE(lre_s, 8.0) << name << " B" << j;
    }
  }
}

TEST(NistStrd, Pontius) {
  check("pontius", 2);
}
TEST(NistStrd, Wampler1) {
  check("wampler1", 5);
}
TEST(NistStrd, Wampler2) {
  check("wampler2", 5);
}

// Points bunched far from the origin (x = 1000 .. 1000.009) make x, x^2, x^3 nearly the same
// column even after scaling: the fit is flagged as having lost significance.
TEST(PolynomialGuard, BunchedPointsAreFlagged) {
  std::vector<double> x, y;
  for (int i = 0; i < 10; ++i) {
    x.push_back(1000.0 + 0.001 * i);
    y.push_back(1.0 + 2.0 * x.back());
  }
  const auto f = fit_polynomial(x, y, 3);
  EXPECT_GT(f.condition, kIllConditioned);
  ASSERT_EQ(f.warnings.size(), 1u);
  EXPECT_NE(f.warnings[0].find("significant digits"), std::string::npos);
}

}  // namespace
}  // namespace accelcal::fit
