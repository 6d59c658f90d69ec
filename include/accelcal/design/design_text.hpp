// A campaign design as text for a terminal: what `accelcal design` prints (its JSON:
// accelcal/design/design_json.hpp).
#pragma once

#include <optional>
#include <ostream>

#include "accelcal/design/design.hpp"
#include "accelcal/design/spec.hpp"
#include "accelcal/design/verify.hpp"

namespace accelcal::design {

/// The spec and the candidates evaluated, the targets no design reaches, then the chosen
/// design with its predicted budget, the front of U against station time and, when `verified`,
/// the simulated campaigns' coverage; or why there is no design. Returns whether a design was
/// chosen.
bool print_design_result(std::ostream& out, const DesignSpec& spec, const DesignResult& result,
                         const std::optional<VerifyResult>& verified);

}  // namespace accelcal::design
