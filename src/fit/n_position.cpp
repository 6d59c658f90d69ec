#include "accelcal/fit/n_position.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "accelcal/core/check.hpp"
#include "accelcal/core/units.hpp"
#include "accelcal/fit/polynomial.hpp"

namespace accelcal::fit {

namespace {

constexpr Term kAll[kTermCount] = {Term::k1, Term::k0,  Term::delta_o, Term::delta_p, Term::k2,
                                   Term::k3, Term::kip, Term::kio,     Term::kpp,     Term::koo};

// Reported unit factor from the model's own (SI, g-based) value.
// The terms only the pendulous-axis mounting exercises (a_o != 0).
bool needs_pendulous_axis(Term t) {
  return t == Term::delta_p || t == Term::kio || t == Term::koo;
}

}  // namespace

std::string term_key(Term t) {
  return std::string(model::info(t).key);
}

std::string term_name(Term t) {
  return std::string(model::info(t).name);
}

std::optional<Term> term_from_name(std::string_view name) {
  const model::CoefficientInfo* c = model::coefficient_by_name(name);
  return c ? std::optional<Term>(c->id) : std::nullopt;
}

std::vector<Term> parse_terms(std::string_view list) {
  std::vector<Term> out;
  while (true) {
    const std::size_t comma = list.find(',');
    const std::string_view item = list.substr(0, comma);
    const auto term = term_from_name(item);
    if (!term) {
      throw Error("terms: unknown term '" + std::string(item) +
                  "': expected a list of K1, K0, K2, K3, delta_o, Kip, Kpp (the oa mounting) "
                  "and delta_p, Kio, Koo (the pa mounting)");
    }
    out.push_back(*term);
    if (comma == std::string_view::npos) return out;
    list.remove_prefix(comma + 1);
  }
}

void NPositionOptions::validate() const {
  check::finite(level_angle_rad, "level_angle_rad");
  check::positive(gravity_g, "gravity_g");
  if (!(rank_tolerance > 0.0 && rank_tolerance < 1e-2)) {
    throw Error("rank_tolerance must lie in (0, 0.01), got " + format_number(rank_tolerance));
  }
}

const FittedTerm* NPositionResult::find(Term t) const {
  for (const auto& f : terms) {
    if (f.term == t) return &f;
  }
  return nullptr;
}

NPositionResult fit_n_position(std::span<const double> angles_deg,
                               std::span<const double> current_A, const NPositionOptions& options) {
  return fit_n_position(angles_deg, current_A, {}, options);
}

namespace {

using Index = Eigen::Index;
constexpr int kTerms = static_cast<int>(kTermCount);

// The design of every term at every position, and the outputs.
struct Design {
  Eigen::MatrixXd full;  // n x kTerms
  Eigen::VectorXd y;
  double rank_tolerance = 0.0;

  std::size_t n() const { return static_cast<std::size_t>(full.rows()); }
  // A term whose column is zero at every position belongs to a mounting not in the data.
  bool exercised(int t) const { return full.col(t).cwiseAbs().maxCoeff() > 0.0; }
  bool kept(const std::vector<int>& cols, int t) const {
    return std::find(cols.begin(), cols.end(), t) != cols.end();
  }
  // Column-scaled design: the rank test is then relative to each term's own size.
  Eigen::MatrixXd scaled(const std::vector<int>& cols) const {
    Eigen::MatrixXd a(full.rows(), static_cast<Index>(cols.size()));
    for (std::size_t k = 0; k < cols.size(); ++k) {
      a.col(static_cast<Index>(k)) = full.col(cols[k]);
      const double norm = a.col(static_cast<Index>(k)).norm();
      if (norm > 0.0) a.col(static_cast<Index>(k)) /= norm;
    }
    return a;
  }
  std::size_t rank_of(const std::vector<int>& cols) const {
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(scaled(cols));
    qr.setThreshold(rank_tolerance);
    return static_cast<std::size_t>(qr.rank());
  }
};

Design build_design(std::span<const double> angles_deg, std::span<const double> current_A,
                    std::span<const model::Mounting> mountings, const NPositionOptions& options) {
  const std::size_t n = angles_deg.size();
  if (current_A.size() != n) throw Error("angles and outputs differ in length");
  if (!mountings.empty() && mountings.size() != n) {
    throw Error("angles and mountings differ in length");
  }
  if (n < 3) throw Error("an N-position fit needs at least 3 positions, got " + std::to_string(n));
  Design d{Eigen::MatrixXd(static_cast<Index>(n), kTerms), Eigen::VectorXd(static_cast<Index>(n)),
           options.rank_tolerance};
  for (std::size_t i = 0; i < n; ++i) {
    check::finite(angles_deg[i], "angle_deg");
    check::finite(current_A[i], "output");
    const auto a = model::gravity_components(mountings.empty() ? options.mounting : mountings[i],
                                             units::deg_to_rad(angles_deg[i]),
                                             options.level_angle_rad, options.gravity_g);
    for (int t = 0; t < kTerms; ++t) d.full(static_cast<Index>(i), t) = design_column(kAll[t], a);
    d.y(static_cast<Index>(i)) = current_A[i];
  }
  return d;
}

// The largest identifiable set, taking the terms in order and keeping each that adds rank.
std::vector<int> largest_identifiable(const Design& d, std::vector<std::string>& not_identified) {
  std::vector<int> kept;
  for (int t = 0; t < kTerms; ++t) {
    if (!d.exercised(t)) continue;
    std::vector<int> trial = kept;
    trial.push_back(t);
    if (d.rank_of(trial) == trial.size()) {
      kept = trial;
    } else {
      not_identified.push_back(term_name(kAll[t]));
    }
  }
  return kept;
}

// The terms asked for, checked: K1 among them, each exercised, all identifiable together.
std::vector<int> requested_terms(const Design& d, std::span<const Term> terms,
                                 std::vector<std::string>& not_identified) {
  std::vector<int> kept;
  for (Term t : terms) kept.push_back(static_cast<int>(t));
  std::sort(kept.begin(), kept.end());
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
  if (kept.front() != static_cast<int>(Term::k1)) throw Error("the terms must include K1");
  for (int t : kept) {
    if (!d.exercised(t)) {
      throw Error(fmt::format(
          "{} does not enter the model in the mounting of these positions "
          "({} needs the {} mounting)",
          term_name(kAll[t]), term_name(kAll[t]),
          model::code(needs_pendulous_axis(kAll[t]) ? model::Mounting::pendulous_axis_along_head
                                                    : model::Mounting::output_axis_along_head)));
    }
  }
  if (d.rank_of(kept) < kept.size()) {
    std::string names;
    for (int t : kept) names += (names.empty() ? "" : ", ") + term_name(kAll[t]);
    throw Error(
        fmt::format("{} positions cannot identify the terms {} together: choose fewer "
                    "terms or add positions (the default takes the largest identifiable set)",
                    d.n(), names));
  }
  for (int t = 0; t < kTerms; ++t) {
    if (d.exercised(t) && !d.kept(kept, t)) not_identified.push_back(term_name(kAll[t]));
  }
  return kept;
}

// The least-squares solution on the kept columns, each scaled to unit norm.
struct Solution {
  Eigen::MatrixXd a;  // the scaled design of the kept terms
  Eigen::VectorXd norms;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr;
  Eigen::VectorXd beta;  // in the model's own units (K1 in A/g, the others times K1)
};

Solution solve(const Design& d, const std::vector<int>& kept) {
  const auto p = static_cast<Index>(kept.size());
  Solution s{d.full(Eigen::all, kept), Eigen::VectorXd(p), {}, {}};
  for (Index k = 0; k < p; ++k) {
    s.norms(k) = s.a.col(k).norm();
    s.a.col(k) /= s.norms(k);
  }
  s.qr.compute(s.a);
  s.beta = s.qr.solve(d.y).cwiseQuotient(s.norms);
  return s;
}

// How each unidentified term folds into the kept ones: its column's least-squares expression.
std::vector<std::string> combinations(const Design& d, const std::vector<int>& kept,
                                      const Solution& s) {
  std::vector<std::string> out;
  for (int t = 0; t < kTerms; ++t) {
    if (!d.exercised(t) || d.kept(kept, t)) continue;
    const Eigen::VectorXd c = s.qr.solve(d.full.col(t)).cwiseQuotient(s.norms);
    const Eigen::VectorXd rest = d.full.col(t) - s.a * c.cwiseProduct(s.norms);
    if (rest.norm() > 1e-6 * d.full.col(t).norm()) continue;  // orthogonal: simply not seen
    for (std::size_t k = 0; k < kept.size(); ++k) {
      const double ck = c(static_cast<Index>(k));
      if (std::abs(ck) < 1e-9) continue;
      const Term kt = kAll[kept[k]];
      const std::string unknown = term_name(kAll[t]);
      out.push_back(kt == Term::k1 ? fmt::format("K1 reports K1 (1 {:+.6g} {})", ck, unknown)
                                   : fmt::format("{} reports {} {:+.6g} {}", term_name(kt),
                                                 term_name(kt), ck, unknown));
    }
  }
  return out;
}

// (A^T A)^-1 of the scaled design, from R of its QR.
Eigen::MatrixXd scaled_inverse_normal(const Solution& s) {
  const auto p = s.norms.size();
  const Eigen::MatrixXd r_mat = s.qr.matrixR().topLeftCorner(p, p).triangularView<Eigen::Upper>();
  const Eigen::MatrixXd rinv =
      r_mat.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(p, p));
  const Eigen::MatrixXd perm = s.qr.colsPermutation();
  return perm * rinv * rinv.transpose() * perm.transpose();
}

// Studentized residuals r_i / (s sqrt(1 - h_ii)), h the hat matrix of the scaled design, and
// the outliers among them (|t| > 3).
void studentize(const Solution& s, const Eigen::MatrixXd& xtx_inv_scaled,
                const Eigen::VectorXd& resid, NPositionResult& r) {
  const Eigen::MatrixXd h = s.a * xtx_inv_scaled * s.a.transpose();
  for (Index i = 0; i < resid.size(); ++i) {
    const double one_minus_h = 1.0 - h(i, i);
    const double t = one_minus_h > 1e-12 && r.residual_std_A > 0.0
                         ? resid(i) / (r.residual_std_A * std::sqrt(one_minus_h))
                         : 0.0;
    r.studentized_residuals.push_back(t);
    r.outliers.push_back(std::abs(t) > 3.0);
  }
}

// Harmonic content of the residuals: least squares on cos k theta, sin k theta, k up to 8.
std::vector<double> residual_harmonics(std::span<const double> angles_deg,
                                       const Eigen::VectorXd& resid) {
  const std::size_t n = angles_deg.size();
  std::vector<double> out;
  for (std::size_t k = 1; k <= std::min<std::size_t>(8, (n - 1) / 2); ++k) {
    Eigen::MatrixXd h(static_cast<Index>(n), 2);
    for (std::size_t i = 0; i < n; ++i) {
      const double th = static_cast<double>(k) * units::deg_to_rad(angles_deg[i]);
      h(static_cast<Index>(i), 0) = std::cos(th);
      h(static_cast<Index>(i), 1) = std::sin(th);
    }
    const Eigen::Vector2d ab = h.colPivHouseholderQr().solve(resid);
    out.push_back(ab.norm());
  }
  return out;
}

// Reported terms, in SI: K1 = beta_0; the others beta_k / K1, with the covariance by the delta
// method.
void report_terms(const std::vector<int>& kept, const Solution& s, const Eigen::MatrixXd& cov_beta,
                  NPositionResult& r) {
  const auto p = static_cast<Index>(kept.size());
  const double k1 = s.beta(0);
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(p, p);
  for (Index k = 0; k < p; ++k) {
    const Term t = kAll[kept[static_cast<std::size_t>(k)]];
    FittedTerm ft{t, term_key(t), term_name(t), 0.0, std::nullopt};
    if (k == 0) {
      ft.value = k1;
      jac(0, 0) = 1.0;
    } else {
      ft.value = s.beta(k) / k1;
      jac(k, k) = 1.0 / k1;
      jac(k, 0) = -s.beta(k) / (k1 * k1);
    }
    r.terms.push_back(ft);
  }
  if (r.dof > 0) {
    r.covariance = jac * cov_beta * jac.transpose();
    for (Index k = 0; k < p; ++k) {
      r.terms[static_cast<std::size_t>(k)].std_uncertainty =
          std::sqrt(std::max(0.0, r.covariance(k, k)));
    }
  }
}

}  // namespace

NPositionResult fit_n_position(std::span<const double> angles_deg,
                               std::span<const double> current_A,
                               std::span<const model::Mounting> mountings,
                               const NPositionOptions& options) {
  options.validate();
  const Design d = build_design(angles_deg, current_A, mountings, options);
  const std::size_t n = d.n();
  NPositionResult r;
  r.positions = n;
  const std::vector<int> kept = options.terms.empty()
                                    ? largest_identifiable(d, r.not_identified)
                                    : requested_terms(d, options.terms, r.not_identified);
  const std::size_t p = kept.size();
  if (n < p) throw Error("fewer positions than terms");
  const Solution s = solve(d, kept);
  const Eigen::VectorXd diag = s.qr.matrixR().diagonal().head(static_cast<Index>(p)).cwiseAbs();
  r.condition = diag.maxCoeff() / diag.minCoeff();
  if (auto w = conditioning_warning(r.condition); !w.empty()) r.warnings.push_back(w);
  if (!(std::abs(s.beta(0)) > 0.0)) {
    r.reason = "K1 came out zero: the outputs do not follow the input acceleration";
    return r;
  }
  r.combinations = combinations(d, kept, s);
  // Residuals and their statistics.
  const Eigen::VectorXd resid = d.y - d.full(Eigen::all, kept) * s.beta;
  r.dof = n - p;
  r.residuals_A.assign(resid.data(), resid.data() + n);
  r.residual_std_A = r.dof > 0 ? std::sqrt(resid.squaredNorm() / static_cast<double>(r.dof)) : 0.0;
  const Eigen::MatrixXd xtx_inv_scaled = scaled_inverse_normal(s);
  const Eigen::MatrixXd cov_beta = s.norms.cwiseInverse().asDiagonal() * xtx_inv_scaled *
                                   s.norms.cwiseInverse().asDiagonal() *
                                   (r.residual_std_A * r.residual_std_A);
  if (r.dof > 0) studentize(s, xtx_inv_scaled, resid, r);
  r.residual_harmonics_A = residual_harmonics(angles_deg, resid);
  report_terms(kept, s, cov_beta, r);
  r.usable = true;
  return r;
}

}  // namespace accelcal::fit
