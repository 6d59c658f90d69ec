// Polynomial least squares of two columns of a CSV file, optionally weighted by a column of
// y's standard uncertainties: `accelcal curvefit`.
#pragma once

#include <string>

#include "accelcal/analysis/json.hpp"
#include "accelcal/fit/polynomial.hpp"

namespace accelcal::analysis {

struct ColumnFitRequest {
  std::string file;
  std::string x;  ///< column names
  std::string y;
  int degree = 1;
  std::string weights;   ///< a column of u(y); empty: unweighted
  std::string encoding;  ///< the file's, if not UTF-8 (an iconv name)
};

struct ColumnFit {
  fit::PolynomialFit fit;
  std::size_t n = 0;  ///< rows fitted
};

/// Throws accelcal::Error naming the file, line and column for a column that is not there, a
/// cell that is not a number, u(y) <= 0, or a file without data rows.
ColumnFit fit_columns(const ColumnFitRequest& request);

/// `accelcal curvefit --json` (docs/json.md).
Json column_fit_json(const ColumnFitRequest& request, const ColumnFit& result);

}  // namespace accelcal::analysis
