// The seed paper's published arithmetic as JSON (docs/json.md, "demo").
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "accelcal/calibration/plan.hpp"
#include "accelcal/seed/published_budget.hpp"

namespace accelcal::seed {

using Json = nlohmann::ordered_json;

/// The eq. (18) terms as the demo's JSON gives them (docs/json.md, "demo").
Json published_terms_json(const PublishedK1Budget& b, const std::string& basis);

/// The published arithmetic in the record shape of `accelcal uncertainty --json`.
Json published_budget_json(const PublishedK1Budget& b);

/// A station budget's document (analysis::budget_json) with the seed paper's arithmetic from the
/// same plan beside it, as `published_budget` after `data` (docs/json.md, "budget").
Json with_published_budget(Json budget, const calibration::Plan& plan);

}  // namespace accelcal::seed
