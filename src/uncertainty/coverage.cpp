#include "accelcal/uncertainty/coverage.hpp"

#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>

#include "accelcal/core/check.hpp"

namespace accelcal::uncertainty {

// [JCGM100] eq. (G.2b).
double welch_satterthwaite(double u_c, std::span<const double> contributions,
                           std::span<const double> dofs) {
  if (contributions.size() != dofs.size()) {
    throw Error("welch_satterthwaite: contributions and dofs differ in length");
  }
  double denominator = 0.0;
  for (std::size_t i = 0; i < contributions.size(); ++i) {
    if (std::isinf(dofs[i]) || contributions[i] == 0.0) continue;
    const double u2 = contributions[i] * contributions[i];
    denominator += u2 * u2 / dofs[i];
  }
  if (!(denominator > 0.0) || !(u_c > 0.0)) return std::numeric_limits<double>::infinity();
  const double uc2 = u_c * u_c;
  return uc2 * uc2 / denominator;
}

// [Satterthwaite1946]: the effective degrees of freedom of a sum of independent variance
// estimates.
double satterthwaite(std::span<const VarianceTerm> terms) {
  double sum = 0.0;
  double denominator = 0.0;
  for (const auto& t : terms) {
    sum += t.variance;
    if (std::isinf(t.dof) || t.variance == 0.0) continue;
    denominator += t.variance * t.variance / t.dof;
  }
  if (!(denominator > 0.0) || !(sum > 0.0)) return std::numeric_limits<double>::infinity();
  return sum * sum / denominator;
}

// [JCGM100] G.3.4: k_p = t_p(nu), the two-sided quantile.
double coverage_factor(double p, double dof, bool truncate_dof, double* dof_used) {
  if (!(p > 0.0 && p < 1.0)) {
    throw Error("coverage probability must lie strictly between 0 and 1, got " + format_number(p));
  }
  if (!(dof > 0.0)) throw Error("degrees of freedom must be > 0, got " + format_number(dof));
  const double q = 0.5 * (1.0 + p);
  if (dof_used != nullptr) *dof_used = dof;
  if (std::isinf(dof)) return boost::math::quantile(boost::math::normal_distribution<double>(), q);
  double nu = truncate_dof ? std::floor(dof) : dof;
  if (nu < 1.0) nu = 1.0;
  if (dof_used != nullptr) *dof_used = nu;
  return boost::math::quantile(boost::math::students_t_distribution<double>(nu), q);
}

}  // namespace accelcal::uncertainty
