// The seed paper [YuXiong2018] end to end from its Table 1, as `accelcal demo` shows it: the
// table recomputed by eq. (7), the paper's K1 budget as published and with each quantity
// entered once, and the station's own budget under the seed plan, with the report of that
// analysis. Every number the demo prints is here, for any front end.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "accelcal/analysis/calibration.hpp"
#include "accelcal/calibration/catalogue.hpp"
#include "accelcal/calibration/plan.hpp"
#include "accelcal/io/tumble_data.hpp"
#include "accelcal/seed/published_budget.hpp"
#include "accelcal/uncertainty/model_file.hpp"

namespace accelcal::seed {

struct SeedDemo {
  io::TumbleData data;
  analysis::FitOptions settings;          ///< the paper's: R = 500 ohm, theta0 = 0, g = 1 g_n
  analysis::FitResult fit;                ///< every run, four-point closed form, without a plan
  PublishedK1Budget printed;              ///< eq. (18) from the paper's rounded u(x)
  PublishedK1Budget exact;                ///< eq. (18) from its bounds, no rounding
  uncertainty::ModelFile proper_model;    ///< each quantity entered once (k1-proper.toml)
  uncertainty::PropagationResult proper;  ///< the GUM evaluation of proper_model
  /// The seed station's plan (examples/yu-xiong-2018/plan.toml with the catalogue); held apart
  /// because the station analysis points into it.
  std::unique_ptr<const calibration::Plan> plan;
  analysis::CalibrationResult
      station;  ///< under the plan, with its budget (Monte Carlo at nominal)
  const analysis::BudgetResult& station_budget() const { return *station.budget; }
  /// Table 1 is per local g at Beijing, as published; normal gravity near the paper's institute
  /// (paper::site_latitude_deg) says what its K1 would be per g_n.
  gravity::SiteGravity beijing;
  /// Each unit's mean K1 per g_n at `beijing`, mA/g, in the order of fit.summaries.
  std::vector<std::pair<std::string, double>> k1_per_g_n_at_beijing;
  /// Whether every coefficient but K1 spreads more than the station's random effects predict
  /// (the accelerometer's own bias and misalignment changing from run to run); false without
  /// a spread test.
  bool others_spread_more() const;
};

/// `data` (the paper's Table 1, or a file of the same runs) analysed as the demo does. Throws
/// accelcal::Error naming the file when its runs are not four-point runs.
SeedDemo seed_demo(io::TumbleData data, const calibration::Catalogue& catalogue);

}  // namespace accelcal::seed
