// The N-position tumble: linear least squares of the static model over any set of indexing
// angles, with the identifiable terms found from the design's rank and the covariance of the
// coefficients from the residuals.
//
// With the output-axis mounting (accelcal/model/static_model.hpp) the output current is
//   I = K1 [K0 + a_i + K2 a_i^2 + K3 a_i^3 + Kip a_i a_p + Kpp a_p^2 + delta_o a_p],
// linear in beta = K1 (K0, 1, K2, K3, Kip, Kpp, delta_o); the pendulous-axis mounting has
// Kio, Koo and -delta_p (a_o) in place of Kip, Kpp and delta_o. Because a_i^2 + a_p^2 = g^2 at
// every angle, no 1 g tumble separates K0, K2 and Kpp: Kpp (Koo) is always folded into K0 and
// K2, and fewer positions fold more (standards-notes §2).
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "accelcal/model/static_model.hpp"

namespace accelcal::fit {

/// Terms of the model, in the order they are taken into the fit when identifiable.
enum class Term { k1, k0, misalignment, k2, k3, cross, square };

/// The JSON key of a term's reported value for a mounting (k1_mA_per_g, ..., kpp_ug_per_g2).
std::string term_key(Term t, model::Mounting m);
/// Its name in text (K1, K0, delta_o, K2, K3, Kip, Kpp, or Kio, Koo, delta_p).
std::string term_name(Term t, model::Mounting m);

struct NPositionOptions {
  double level_angle_rad = 0.0;  ///< theta0
  double gravity_g = 1.0;
  model::Mounting mounting = model::Mounting::output_axis_along_head;
  /// The terms to fit; empty: the largest identifiable set.
  std::vector<Term> terms;
  /// Relative tolerance for the rank of the column-scaled design. Default 1e-9.
  double rank_tolerance = 1e-9;
  void validate() const;
};

struct FittedTerm {
  Term term;
  std::string key;                        ///< e.g. k3_ug_per_g3
  std::string name;                       ///< e.g. K3
  double value = 0.0;                     ///< in the key's unit
  std::optional<double> std_uncertainty;  ///< from the residuals; absent without residual dof
};

struct NPositionResult {
  bool usable = false;
  std::string reason;
  std::vector<FittedTerm> terms;          ///< the identified terms, in fit order
  std::vector<std::string> combinations;  ///< how unidentified terms fold into reported ones
  std::vector<std::string> not_identified;
  std::size_t positions = 0;
  std::size_t dof = 0;
  double residual_std_A = 0.0;                ///< of the output currents
  std::vector<double> residuals_A;            ///< per position, data order
  std::vector<double> studentized_residuals;  ///< per position (empty without dof)
  std::vector<bool> outliers;                 ///< |studentized| > 3
  /// Amplitude (A) of harmonics k = 1, 2, ... of the residuals against the indexing angle, up to
  /// the highest the positions resolve ((N - 1) / 2, at most 8). Harmonics the model's own terms
  /// span come out near zero; a dividing head's angle error shows at the others.
  std::vector<double> residual_harmonics_A;
  /// The covariance of the reported terms (in their units); empty without residual dof.
  Eigen::MatrixXd covariance;

  const FittedTerm* find(Term t) const;
};

/// Fits output currents (A) at indexing angles (deg). Throws accelcal::Error for mismatched or
/// non-finite input, fewer than 3 positions, or chosen terms the positions cannot identify
/// (naming the terms).
NPositionResult fit_n_position(std::span<const double> angles_deg,
                               std::span<const double> current_A, const NPositionOptions& options);

}  // namespace accelcal::fit
