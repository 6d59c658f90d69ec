// Results as tables for spreadsheets and LIMS (`--csv`, `--xlsx`): one row per run and
// coefficient, or per averaging time, every number with all its digits (as in the JSON), the
// units in the header where a column has one and in a unit column where rows differ.
#pragma once

#include <string>
#include <vector>

#include "accelcal/analysis/allan.hpp"
#include "accelcal/analysis/budget.hpp"
#include "accelcal/analysis/curvefit.hpp"
#include "accelcal/analysis/tempco.hpp"
#include "accelcal/analysis/tumble_fit.hpp"
#include "accelcal/io/table.hpp"

namespace accelcal::analysis {

/// unit,run,coefficient,key,value,value_unit,std_uncertainty,expanded_uncertainty,
/// coverage_factor,uncertainty_basis — one row per run and reported coefficient; empty cells
/// where there is no uncertainty (four points without a plan) or no value (an unusable run,
/// with its reason in the last column).
io::Table fit_table(const FitResult& report);

/// The budget's outputs: unit,run,temperature_C,coefficient,value,value_unit,std_uncertainty,
/// dof_eff,coverage_factor,coverage_probability,expanded_uncertainty,interval_low,interval_high,
/// mc_std_uncertainty,mc_interval_low,mc_interval_high — a row per coefficient at the plan's
/// nominal readings (unit and run empty), then per run and coefficient at its own readings; an
/// infinite dof_eff is empty, as are the Monte Carlo cells without --mc.
io::Table budget_table(const BudgetResult& report);

/// The nominal budget's components: coefficient,input,component,value,input_unit,
/// std_uncertainty,dof,sensitivity,contribution,contribution_unit,percent — a row per
/// component and correlation term of each output (docs/json.md's proper_budget).
io::Table budget_components_table(const BudgetResult& report);

/// The repeatability test per unit and set point: unit,temperature_C,coefficient,
/// coefficient_unit,n,observed_s,predicted_sd,statistic,dof,p_value,alpha,verdict.
io::Table repeatability_table(const BudgetResult& report);

/// tau_s,deviation,ci_low,ci_high,edf,noise_alpha,n — one row per averaging time, the deviation
/// in the record's unit (`unit`, empty when not known).
io::Table allan_table(const AllanFileResult& a, const std::string& unit);

/// coefficient,power,value,std_uncertainty — one row per coefficient B0..Bn of y = sum Bj x^j,
/// in the units of the file's columns.
io::Table curvefit_table(const ColumnFit& r);

/// unit,coefficient,reference_C,value,std_uncertainty,value_unit,slope_per_C,
/// slope_std_uncertainty,slope_unit — one row per unit and temperature coefficient: the scale
/// factor's (K1 at the reference, its slope in ppm/degC) and the bias's (K0, in µg/degC); empty
/// cells for a curve that could not be fitted, its reason in the value_unit column's place.
io::Table tempco_table(const std::vector<UnitCurves>& units);

}  // namespace accelcal::analysis
