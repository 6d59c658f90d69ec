// `accelcal fit`: its arguments, shared by the option declarations (cmd_fit.cpp) and the run
// (cmd_fit_run.cpp).
#pragma once

#include "commands.hpp"

namespace accelcal::cli {

struct FitArgs {
  std::string file;
  std::optional<double> resistance_ohm;
  std::optional<double> level_angle_rad;
  GravityArgs gravity;
  std::optional<std::string> mounting;
  double angle_tolerance_deg = 1e-3;
  std::string method = "auto";
  std::string terms;
  std::string plan;
  std::string catalogue;
  std::string db;
  std::optional<long> run;
  bool partial = false;  ///< a stored run's complete tumbles only (a run still going)
  bool json = false;
  TableOutputArgs tables;
  DataFileOptions file_options;
};

/// Fits the file, or the stored run, as the arguments say, and prints the result.
int run_fit(FitArgs a);

}  // namespace accelcal::cli
