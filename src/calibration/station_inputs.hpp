// The inputs every tumble's measurement model shares, built once from a plan: the readings with
// their Type A scatter, the DMM's gain and offset, the resistor, the base level, the encoder
// error of each position and local gravity, in that order.
#pragma once

#include <optional>
#include <span>
#include <string>

#include "accelcal/calibration/station_model.hpp"

namespace accelcal::calibration::detail {

struct ReadingInput {
  std::string name;
  std::string description;
  double output_V = 0.0;
  std::optional<double> s_V;
  std::size_t samples = 1;
};

/// Appends to m.inputs (and m.classes): one input per reading, then dmm_gain, dmm_offset, R,
/// t0, one angle-error input per name in angle_errors, and g.
void add_station_inputs(StationModel& m, const Plan& plan, std::span<const ReadingInput> readings,
                        std::span<const std::string> angle_errors);

}  // namespace accelcal::calibration::detail
