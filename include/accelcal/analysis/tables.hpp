// Results as CSV tables for spreadsheets and LIMS (`--csv`): one row per run and coefficient,
// or per averaging time, every number with all its digits (as in the JSON), a header naming the
// columns and the units in their own column or the header ([RFC4180]).
#pragma once

#include <string>

#include "accelcal/analysis/allan.hpp"
#include "accelcal/analysis/curvefit.hpp"
#include "accelcal/analysis/tumble_fit.hpp"

namespace accelcal::analysis {

/// unit,run,coefficient,value,value_unit,std_uncertainty,expanded_uncertainty,coverage_factor,
/// uncertainty_basis — one row per run and reported coefficient; empty cells where there is no
/// uncertainty (four points without a plan) or no value (an unusable run, with its reason in
/// the last column).
std::string fit_csv(const FitReport& report);

/// tau_s,deviation,ci_low,ci_high,edf,noise_alpha,n — one row per averaging time, the deviation
/// in the record's unit.
std::string allan_csv(const AllanAnalysis& a);

/// coefficient,power,value,std_uncertainty — one row per coefficient B0..Bn of y = sum Bj x^j,
/// in the units of the file's columns.
std::string curvefit_csv(const ColumnFit& r);

}  // namespace accelcal::analysis
