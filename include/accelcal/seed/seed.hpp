// The seed paper [YuXiong2018] as published: its stated figures (paper.hpp), its K1 budget's
// arithmetic (published_budget.hpp) from its own inputs or from a plan's instruments, and the
// records the demo and the budget show them in. Kept apart from the generic engine: this is
// the paper's arithmetic, shown beside a proper evaluation, never one.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "accelcal/calibration/plan.hpp"
#include "accelcal/io/tumble_data.hpp"
#include "accelcal/seed/published_budget.hpp"
#include "accelcal/stats/summary.hpp"
#include "accelcal/uncertainty/model_file.hpp"

namespace accelcal::seed {

/// The paper's Table 1 (examples/yu-xiong-2018/table1.csv, compiled in).
io::TumbleData table1();
/// The seed station's plan (examples/yu-xiong-2018/plan.toml, compiled in) with `catalogue`.
calibration::Plan station_plan(const calibration::Catalogue& catalogue);
/// The K1 model with every quantity entered once (examples/yu-xiong-2018/k1-proper.toml).
uncertainty::ModelFile k1_proper_model();

/// The paper's inputs to eq. (18): its rounded standard uncertainties (as_printed), or the same
/// sources from its stated bounds without intermediate rounding.
PublishedK1Inputs published_inputs(bool as_printed);

/// [YuXiong2018] eq. (18) from a plan's instruments (or from its `published` figures).
PublishedK1Budget published_arithmetic(const calibration::Plan& plan);

/// Type A statistics of the paper's own K1 column for a unit (its reference figures, mA/g): which
/// divisor the paper's s used shows beside the data's. Empty for fewer than two runs.
struct PaperColumn {
  stats::Summary summary;
  double population_std_deviation = 0.0;  ///< divisor n
};
std::optional<PaperColumn> paper_k1_statistics(const io::TumbleData& data, const std::string& unit);

}  // namespace accelcal::seed
