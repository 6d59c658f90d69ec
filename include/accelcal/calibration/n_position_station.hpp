// The measurement model of the N-position tumble built from a plan: the fitted terms as
// functions of every reading and every instrument error, so that the uncertainty engine
// propagates the instruments' uncertainties through the least-squares solution itself
// (accelcal/fit/n_position.hpp gives the covariance from the residuals instead).
//
// As in accelcal/calibration/station_model.hpp, reading i gives the current
// I_i = (E_i - o) / ((1 + g_dmm) R) and sits at the actual angle theta_i + d_i + t0; the DMM's
// gain and offset and the base level are entered once, the encoder error once per position.
// The terms are those the fit identified, solved by least squares on the column-scaled design
// (modified Gram-Schmidt, reorthogonalised), which at zero errors is the fit's own solution
// (tested).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "accelcal/calibration/plan.hpp"
#include "accelcal/calibration/station_model.hpp"
#include "accelcal/fit/n_position.hpp"

namespace accelcal::calibration {

/// One position of an N-position run: the mean reading (V) and its Type A scatter.
struct PositionVoltage {
  double angle_deg = 0.0;
  model::Mounting mounting = model::Mounting::output_axis_along_head;
  double output_V = 0.0;
  std::optional<double> s_V;  ///< experimental s of the samples (divisor n - 1)
  std::size_t samples = 1;
};

/// The model of the terms `terms` (K1 first, as the fit reports them) over `positions`. The
/// outputs are the terms in their reported units (term_key). The plan's mounting is not used:
/// each position carries its own. Throws accelcal::Error for fewer positions than terms or
/// terms without K1.
StationModel n_position_station_model(const Plan& plan, std::span<const PositionVoltage> positions,
                                      std::span<const fit::Term> terms);

}  // namespace accelcal::calibration
