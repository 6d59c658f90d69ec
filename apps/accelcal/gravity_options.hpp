// The site's gravity on the command line, for the commands that fit a data file without a plan
// (fit, tempco): measured (--gravity-m-s2, or --gravity-g in g_n) or computed (--latitude-deg
// with --height-m). Without them the gravity is assumed (g_n) and the coefficients are per
// local g (docs/conventions.md, "What K1 is per").
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "accelcal/core/gravity.hpp"

namespace accelcal::cli {

struct GravityArgs {
  std::optional<double> gravity_m_s2;
  std::optional<double> gravity_g;
  std::optional<double> latitude_deg;
  double height_m = 0.0;
};

/// The options' CLI11 handles, for the commands' own checks (a plan excludes them).
struct GravityOptions {
  CLI::Option* m_s2 = nullptr;
  CLI::Option* g = nullptr;
  CLI::Option* latitude = nullptr;
};

GravityOptions add_gravity_options(CLI::App& cmd, GravityArgs& args);

/// The gravity the options state, or none when none was given. Throws accelcal::Error naming
/// the option for a value that is not gravity on the Earth's surface.
std::optional<gravity::SiteGravity> gravity_of(const GravityArgs& args);

}  // namespace accelcal::cli
