// The law of propagation of uncertainty ([JCGM100] 5), its higher-order terms, effective degrees
// of freedom, coverage, budgets, and the covariance of several outputs ([JCGM102]).
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "accelcal/uncertainty/input.hpp"
#include "accelcal/uncertainty/model_function.hpp"

namespace accelcal::uncertainty {

struct Correlation {
  Correlation() = default;
  Correlation(std::string input_a, std::string input_b, double r,
              std::optional<bool> joint = std::nullopt)
      : a(std::move(input_a)), b(std::move(input_b)), coefficient(r), joint_sample(joint) {}

  std::string a;
  std::string b;
  double coefficient = 0.0;
  /// Whether the two estimates come from one set of simultaneous observations (a joint Type A
  /// evaluation), which decides the degrees of freedom of their group (DofMethod): true, they
  /// do; false, they were evaluated apart; unset, assumed so when their nu agree (the budget's
  /// dof_note says it was assumed).
  std::optional<bool> joint_sample;
};

/// The highest coverage probability accepted: closer to 1 the coverage factor grows without
/// bound (and the normal quantile leaves double range at 1 - 1e-16).
inline constexpr double kHighestCoverage = 0.999999;

struct PropagationOptions {
  /// Coverage probability p for the coverage factor from Student t. Default 0.95; at most
  /// kHighestCoverage.
  double coverage_probability = 0.95;
  /// A fixed coverage factor k (e.g. 2) instead of one from p and nu_eff.
  std::optional<double> coverage_factor;
  /// Truncate nu_eff to an integer before looking up t, as the GUM's examples do ([JCGM100]
  /// G.4.1 NOTE). Default true (the conservative choice); false uses fractional nu.
  bool truncate_dof = true;
  /// 1: first order ([JCGM100] eq. (13)). 2: add the second-order terms of [JCGM100] 5.1.2 NOTE
  /// (eq. (14)); needs uncorrelated inputs.
  int order = 1;
  /// With order 1, the second-order terms are still computed (to warn when they matter) for
  /// models of at most this many uncorrelated inputs: their cost grows as inputs^2. Default 64;
  /// 0 never.
  std::size_t higher_order_auto_limit = 64;
  /// Warn when the second-order terms change u_c by more than this fraction. Default 0.05.
  double second_order_warning = 0.05;
  enum class Sort { file, share };
  Sort sort = Sort::file;  ///< budget rows in input order, or by decreasing share

  void validate() const;
};

/// One row of an uncertainty budget: a component of an input, a correlation term, or the
/// higher-order terms. Quantities are in the input's unit (value, std_uncertainty) and the
/// output's unit (contribution).
struct BudgetRow {
  enum class Kind { component, correlation, higher_order };
  Kind kind = Kind::component;
  std::string output;
  std::string input;      ///< for a correlation row: the first input
  std::string input_b;    ///< for a correlation row: the second input
  std::string component;  ///< component name; empty for a single unnamed uncertainty
  std::string unit;
  std::optional<Distribution> distribution;
  double value = 0.0;            ///< the input's estimate
  double std_uncertainty = 0.0;  ///< u of the component (correlation rows: the coefficient r)
  double dof = kInfiniteDof;
  double sensitivity = 0.0;   ///< c_i = df/dx_i at the estimates
  double contribution = 0.0;  ///< c_i u (component), 2 c_i c_j r u_i u_j (correlation: a variance)
  double percent = 0.0;       ///< share of u_c^2, in percent; correlation rows may be negative; 0
                              ///< when u_c is 0 (then no share is defined and none is shown)
};

/// How nu_eff was obtained.
enum class DofMethod {
  /// [JCGM100] G.4.1 over independent components (and, with order 2, the second-order terms,
  /// each a product of the inputs' variance estimates, with nu = 1 / (1/nu_i + 1/nu_j) for
  /// u_i^2 u_j^2 and nu_i / 4 for u_i^4).
  welch_satterthwaite,
  /// Satterthwaite's formula over independent groups, a group of correlated inputs counting as
  /// one variance c^T U c with the common nu of its inputs: exact for a joint Type A evaluation
  /// of simultaneous observations (the estimate is a scaled chi-square, [Anderson2003] ch. 7), as
  /// in [JCGM100] H.2.
  correlated_groups,
  /// As correlated_groups, but a group not from one joint sample (its inputs' nu differ, they
  /// have several components, or a correlation says joint_sample = false) counts with the
  /// smallest nu of its components: no exact formula holds there ([Willink2007]), and the
  /// smallest nu understates nu_eff, so that k errs on the large side.
  smallest_nu_in_group,
};

std::string_view to_string(DofMethod m);

struct OutputResult {
  std::string name;
  std::string unit;
  double value = 0.0;
  double std_uncertainty = 0.0;              ///< u_c, including higher-order terms if asked
  double first_order_std_uncertainty = 0.0;  ///< [JCGM100] eq. (13)
  std::optional<double> higher_order_std_uncertainty;  ///< eq. (13) + eq. (14), when computable
  double dof_eff = kInfiniteDof;                       ///< Satterthwaite's over dof_method's terms
  DofMethod dof_method = DofMethod::welch_satterthwaite;
  std::string dof_note;  ///< what the method did, in words (groups, second-order terms)
  double coverage_factor = 0.0;
  std::optional<double> coverage_probability;  ///< absent when k was fixed
  double expanded_uncertainty = 0.0;
  double interval_low = 0.0;
  double interval_high = 0.0;
  std::vector<BudgetRow> budget;
  std::vector<std::string> warnings;
};

struct PropagationResult {
  std::vector<OutputResult> outputs;
  Eigen::MatrixXd covariance;   ///< first-order covariance of the outputs, C U_x C^T
  Eigen::MatrixXd correlation;  ///< its correlation matrix
  std::vector<std::string> warnings;
};

/// The correlation matrix of the inputs from pairwise coefficients. Throws accelcal::Error naming
/// the inputs for an unknown name, a self-correlation, a pair given twice, |r| > 1, or a matrix
/// that is not positive semi-definite.
Eigen::MatrixXd correlation_matrix(const std::vector<Input>& inputs,
                                   const std::vector<Correlation>& correlations);

/// Evaluates the model at the input estimates and propagates their uncertainties.
/// output_names/output_units label the model's outputs. Throws accelcal::Error on invalid
/// options, correlations, or outputs that are not finite at the estimates.
PropagationResult propagate(const std::vector<Input>& inputs,
                            const std::vector<Correlation>& correlations, const ModelFunction& f,
                            const std::vector<std::string>& output_names,
                            const std::vector<std::string>& output_units,
                            const PropagationOptions& options);

/// The same result in another unit of the same quantity (K1 of a model in A/g shown in mA/g,
/// beside results in mA/g): the estimate, u, U, the interval, and each budget row's
/// sensitivity and contribution scaled (a correlation row's, c_i c_j and a variance, and the
/// second-order terms' variance by the square); shares, nu_eff and k unchanged. Throws
/// accelcal::Error naming both units when they measure different quantities.
OutputResult expressed_in(const OutputResult& o, const std::string& unit);

}  // namespace accelcal::uncertainty
