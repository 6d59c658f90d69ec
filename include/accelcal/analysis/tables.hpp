// Results as CSV tables for spreadsheets and LIMS (`--csv`): one row per run and coefficient,
// or per averaging time, every number with all its digits (as in the JSON), a header naming the
// columns and the units in their own column or the header ([RFC4180]).
#pragma once

#include <string>

#include "accelcal/analysis/allan.hpp"
#include "accelcal/analysis/curvefit.hpp"
#include "accelcal/analysis/tempco.hpp"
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

/// unit,coefficient,reference_C,value,std_uncertainty,value_unit,slope_per_C,
/// slope_std_uncertainty,slope_unit — one row per unit and temperature coefficient: the scale
/// factor's (K1 at the reference, its slope in ppm/degC) and the bias's (K0, in µg/degC); empty
/// cells for a curve that could not be fitted, its reason in the value_unit column's place.
std::string tempco_csv(const std::vector<UnitCurves>& units);

}  // namespace accelcal::analysis
