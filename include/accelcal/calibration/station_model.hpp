// The measurement model of the four-point tumble built from a plan: K1, K0, K2 and the
// misalignment as functions of the four readings and of every instrument error, each error a
// model input of its own so that errors common to several readings are entered once (the DMM's
// gain and offset on its range, the base level) and errors of one reading are entered there
// (the encoder at each position).
//
// With V_k = (E_k - o) / (1 + g_dmm) the true voltage of reading k (o the DMM offset, g_dmm its
// gain error), I_k = V_k / R, and phi_k = theta_k + d_k + t0 the actual angle (d_k the encoder
// error, t0 the base level angle), the four model equations (accelcal/model/static_model.hpp)
//   I_k = K1 K0 + K1 g sin phi_k + K1 K2 g^2 sin^2 phi_k -/+ K1 delta g cos phi_k
// are solved exactly as a linear system in (K1 K0, K1, K1 K2, K1 delta). At d_k = 0 this is the
// closed form of accelcal/fit/four_point.hpp (tested).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "accelcal/calibration/plan.hpp"
#include "accelcal/uncertainty/model_function.hpp"
#include "accelcal/uncertainty/propagation.hpp"

namespace accelcal::calibration {

/// The readings of one run at 0, 90, 180, 270 deg, in V, with their Type A scatter when the
/// data had several samples per position.
struct RunReadings {
  std::array<double, 4> output_V{};
  std::array<std::optional<double>, 4> s_V{};  ///< experimental s of the samples
  std::array<std::size_t, 4> samples{1, 1, 1, 1};
};

/// Nominal readings of a plan: +-nominal_output_V at 90 and 270 deg, 0 at 0 and 180 deg.
RunReadings nominal_readings(const Plan& plan);

struct StationModel {
  std::vector<uncertainty::Input> inputs;
  /// classes[i][c]: the class of component c of input i.
  std::vector<std::vector<ErrorClass>> classes;
  uncertainty::ModelFunction function;
  std::vector<std::string> output_names;  ///< K1, K0, K2, delta_o (or delta_p)
  std::vector<std::string> output_units;  ///< mA/g, µg, µg/g², µrad (as every output spells them)
  /// sources[i][c]: where component c of input i comes from, as one text: the input, the
  /// component and the instrument (or survey) it is of. Two runs' components with one source
  /// have one error: what calibrations on one station share (a unit's history).
  std::vector<std::vector<std::string>> sources;
};

StationModel station_model(const Plan& plan, const RunReadings& readings);

/// The inputs with only the components of one class kept (the others removed).
std::vector<uncertainty::Input> inputs_of_class(const StationModel& m, ErrorClass c);

/// The propagation options a plan asks for (coverage probability or a fixed k).
uncertainty::PropagationOptions propagation_options(const Plan& plan);

}  // namespace accelcal::calibration
