// The N-position tumble: linear least squares of the static model over any set of indexing
// angles, with the identifiable terms found from the design's rank and the covariance of the
// coefficients from the residuals.
//
// With the output-axis mounting (accelcal/model/static_model.hpp) the output current is
//   I = K1 [K0 + a_i + K2 a_i^2 + K3 a_i^3 + Kip a_i a_p + Kpp a_p^2 + delta_o a_p],
// linear in beta = K1 (K0, 1, K2, K3, Kip, Kpp, delta_o); the pendulous-axis mounting has
// Kio, Koo and -delta_p (a_o) in place of Kip, Kpp and delta_o. Because a_i^2 + a_p^2 = g^2 at
// every angle, no 1 g tumble in one mounting separates K0, K2 and Kpp: Kpp (Koo) is always
// folded into K0 and K2, and fewer positions fold more (docs/reference-values.md §2). Positions in
// both mountings fitted together identify Kpp - Koo, both misalignments and both cross-couplings;
// Koo then folds into K0, K2 and Kpp. The fit finds all this from the rank of the design.
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "accelcal/model/coefficient.hpp"
#include "accelcal/model/static_model.hpp"

namespace accelcal::fit {

/// Terms of the model, in the order they are taken into the fit when identifiable. A term a
/// mounting does not exercise (delta_p, Kio, Koo with the output axis along the head; delta_o,
/// Kip, Kpp with the pendulous axis) has a zero design column there.
/// The terms are the model's coefficients (accelcal/model/coefficient.hpp).
using Term = model::Coefficient;
inline constexpr std::size_t kTermCount = model::kCoefficientCount;

/// The JSON key of a term's reported value (k1_mA_per_g, k0_ug, ..., koo_ug_per_g2).
std::string term_key(Term t);
/// Its name in text (K1, K0, delta_o, delta_p, K2, K3, Kip, Kio, Kpp, Koo).
std::string term_name(Term t);
/// The term of a name as term_name gives it; nullopt for anything else.
std::optional<Term> term_from_name(std::string_view name);
/// A comma-separated list of term names (e.g. "K1,K0,K2,K3,delta_o"). Throws accelcal::Error
/// naming the term that is not one and listing those that are.
std::vector<Term> parse_terms(std::string_view list);

struct NPositionOptions {
  double level_angle_rad = 0.0;  ///< theta0
  double gravity_g = 1.0;
  /// The mounting of positions that do not state their own.
  model::Mounting mounting = model::Mounting::output_axis_along_head;
  /// The terms to fit; empty: the largest identifiable set.
  std::vector<Term> terms;
  /// Relative tolerance for the rank of the column-scaled design. Default 1e-9.
  double rank_tolerance = 1e-9;
  void validate() const;
};

/// A fitted term in SI (K1 in A/g, K0 in g, K2 in g/g², K3 in g/g³, angles in rad); reported()
/// gives it in the unit of its key, as the documents write it.
struct FittedTerm {
  Term term;
  std::string key;                        ///< e.g. k3_ug_per_g3
  std::string name;                       ///< e.g. K3
  double value = 0.0;                     ///< SI
  std::optional<double> std_uncertainty;  ///< SI, from the residuals; absent without residual dof

  /// The value and its standard uncertainty in the key's unit (mA/g, µg, µrad, ...).
  double reported() const { return value * model::info(term).from_si; }
  std::optional<double> reported_std_uncertainty() const {
    if (!std_uncertainty) return std::nullopt;
    return *std_uncertainty * model::info(term).from_si;
  }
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
  /// The covariance of the reported terms, SI; empty without residual dof.
  Eigen::MatrixXd covariance;
  double condition = 0.0;             ///< of the column-scaled design of the kept terms
  std::vector<std::string> warnings;  ///< e.g. an ill-conditioned design

  const FittedTerm* find(Term t) const;
};

/// Fits output currents (A) at indexing angles (deg), all in options.mounting. Throws
/// accelcal::Error for mismatched or non-finite input, fewer than 3 positions, or chosen terms
/// the positions cannot identify (naming the terms).
NPositionResult fit_n_position(std::span<const double> angles_deg,
                               std::span<const double> current_A, const NPositionOptions& options);

/// The same with a mounting per position (positions in both mountings fitted together).
NPositionResult fit_n_position(std::span<const double> angles_deg,
                               std::span<const double> current_A,
                               std::span<const model::Mounting> mountings,
                               const NPositionOptions& options);

/// A term's design column at gravity components a: its factor in I / K1 (K1's own factor is
/// a_i). Shared with the station's measurement model so that both fit the same columns.
template <class T>
T design_column(Term t, const model::GravityComponents<T>& a) {
  switch (t) {
    case Term::k1:
      return a.a_i_g;
    case Term::k0:
      return T(1.0);
    case Term::delta_o:
      return a.a_p_g;
    case Term::delta_p:
      return -a.a_o_g;
    case Term::k2:
      return a.a_i_g * a.a_i_g;
    case Term::k3:
      return a.a_i_g * a.a_i_g * a.a_i_g;
    case Term::kip:
      return a.a_i_g * a.a_p_g;
    case Term::kio:
      return a.a_i_g * a.a_o_g;
    case Term::kpp:
      return a.a_p_g * a.a_p_g;
    case Term::koo:
      return a.a_o_g * a.a_o_g;
  }
  return T(0.0);
}

}  // namespace accelcal::fit
