// A design and its verification as JSON (docs/json.md, "design"): every number the tables show.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>

#include "accelcal/design/design.hpp"
#include "accelcal/design/spec.hpp"
#include "accelcal/design/verify.hpp"

namespace accelcal::design {

nlohmann::ordered_json design_json(const Design& d, const DesignSpec& spec);
nlohmann::ordered_json verify_json(const VerifyResult& v);
/// The whole answer of `accelcal design --json`.
nlohmann::ordered_json result_json(const DesignSpec& spec, const DesignResult& r,
                                   const std::optional<VerifyResult>& verified);

}  // namespace accelcal::design
