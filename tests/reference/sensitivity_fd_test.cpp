// Sensitivity coefficients from the expression tree (dual numbers) against central finite
// differences, on every model file in examples/.
//
// The finite difference is Richardson-extrapolated (error O(h^4)) with the step h = u(x_i), or
// 1e-4 |x_i| for an exact input: well above the rounding floor and small enough for the
// truncation error to sit far below the 1e-7 asked for. Sensitivities whose contribution is
// below 1e-9 of u_c (zero by symmetry, such as those of the mass example's densities) are
// checked on the contribution scale instead of relatively.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "accelcal/uncertainty/model_file.hpp"

namespace accelcal::uncertainty {
namespace {

std::vector<std::string> example_models() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(
           std::string(ACCELCAL_SOURCE_DIR) + "/examples")) {
    if (e.path().extension() != ".toml") continue;
    // Model files are the TOML files with inputs (plans and station files have none).
    std::ifstream in(e.path());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.find("[input.") != std::string::npos) files.push_back(e.path().string());
  }
  return files;
}

TEST(SensitivityFiniteDifferences, EveryExampleAgreesTo1e7) {
  const auto files = example_models();
  ASSERT_GE(files.size(), 6u);
  for (const auto& file : files) {
    SCOPED_TRACE(file);
    const ModelFile m = read_model_file(file);
    const ModelFunction f = m.function();
    std::vector<double> x;
    for (const auto& in : m.inputs) x.push_back(in.value);
    const ModelDerivatives d = differentiate(f, x, false);
    const auto result =
        propagate(m.inputs, m.correlations, f, m.output_names(), m.output_units(), m.options);
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double u = m.inputs[i].std_uncertainty();
      const double h = u > 0.0 ? u : 1e-4 * std::max(std::abs(x[i]), 1e-300);
      auto central = [&](double step) {
        std::vector<double> up = x;
        std::vector<double> down = x;
        up[i] += step;
        down[i] -= step;
        const auto fu = f(std::span<const double>(up));
        const auto fd = f(std::span<const double>(down));
        std::vector<double> g(fu.size());
        for (std::size_t k = 0; k < fu.size(); ++k) g[k] = (fu[k] - fd[k]) / (2 * step);
        return g;
      };
      const auto d1 = central(h);
      const auto d2 = central(h / 2);
      for (std::size_t k = 0; k < d1.size(); ++k) {
        const double fd = (4 * d2[k] - d1[k]) / 3;
        const double ad = d.jacobian(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(i));
        const double u_c = result.outputs[k].std_uncertainty;
        SCOPED_TRACE(m.inputs[i].name);
        if (u > 0.0 && std::abs(ad) * u < 1e-9 * u_c) {
          EXPECT_LE(std::abs(fd - ad) * u, 1e-9 * u_c);
        } else if (ad != 0.0) {
          EXPECT_LE(std::abs(fd - ad), 1e-7 * std::abs(ad)) << "ad " << ad << " fd " << fd;
        } else {
          EXPECT_LE(std::abs(fd), 1e-12);
        }
      }
    }
  }
}

}  // namespace
}  // namespace accelcal::uncertainty
