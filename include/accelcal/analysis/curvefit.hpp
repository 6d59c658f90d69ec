// Polynomial least squares of two columns of a CSV file, optionally weighted by a column of
// y's standard uncertainties: `accelcal curvefit`.
#pragma once

#include <string>
#include <vector>

#include "accelcal/fit/polynomial.hpp"

namespace accelcal::analysis {

struct ColumnFitOptions {
  std::string file;
  std::string x;  ///< column names
  std::string y;
  int degree = 1;
  std::string weights;   ///< a column of u(y); empty: unweighted
  std::string encoding;  ///< the file's, if not UTF-8 (an iconv name)
  /// The curve is fitted in x - x0 (GUM H.3's t0 = 20 °C): the coefficients are those of
  /// y = B0 + B1 (x - x0) + ..., and their correlation falls as x0 nears the data's middle.
  double x0 = 0.0;
  std::vector<double> at;  ///< x values (not offset) to predict y at
};

struct ColumnFit {
  fit::PolynomialFit fit;
  std::size_t n = 0;            ///< rows fitted
  Eigen::MatrixXd correlation;  ///< of the coefficients (empty when not usable)
  /// The curve at each of the request's `at`, its x as given (empty when not usable).
  std::vector<fit::Prediction> predictions;
};

/// Throws accelcal::Error naming the file, line and column for a column that is not there, a
/// cell that is not a number, u(y) <= 0, or a file without data rows.
ColumnFit fit_columns(const ColumnFitOptions& request);

}  // namespace accelcal::analysis
