// Effective degrees of freedom and coverage factors ([JCGM100] G.3, G.4).
#pragma once

#include <span>

namespace accelcal::uncertainty {

/// Welch-Satterthwaite ([JCGM100] eq. (G.2b)): nu_eff = u_c^4 / sum(u_i^4 / nu_i), with u_i the
/// contributions |c_i| u(x_i). Terms with infinite nu add nothing; if all are infinite (or u_c is
/// 0) the result is infinite. Throws accelcal::Error if the spans differ in length.
double welch_satterthwaite(double u_c, std::span<const double> contributions,
                           std::span<const double> dofs);

/// One part of u_c^2 whose estimate has `dof` degrees of freedom: the variance (c u)^2 of an
/// independent component, the variance c^T U c of a group of correlated inputs evaluated from
/// one set of simultaneous observations, or a second-order term (which may be negative).
struct VarianceTerm {
  double variance = 0.0;
  double dof = 0.0;
};

/// Satterthwaite's approximation for a sum of independent variance estimates
/// ([Satterthwaite1946]; [JCGM100] eq. (G.2b) is its special case):
/// nu_eff = (sum v_k)^2 / sum(v_k^2 / nu_k). Terms with infinite nu or zero variance add
/// nothing to the denominator; the result is infinite when nothing does.
double satterthwaite(std::span<const VarianceTerm> terms);

/// Coverage factor k = t_{(1+p)/2}(nu) of the Student t distribution for coverage probability p
/// ([JCGM100] G.3.4, Table G.2); the normal quantile when nu is infinite. With truncate_dof, a
/// finite nu is first truncated to the next lower integer (as the GUM's examples do, G.4.1 note);
/// a truncated nu below 1 is taken as 1 (dof_used says which nu was used). Throws
/// accelcal::Error unless 0 < p < 1 and nu > 0.
double coverage_factor(double p, double dof, bool truncate_dof, double* dof_used = nullptr);

}  // namespace accelcal::uncertainty
