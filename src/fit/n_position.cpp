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
double unit_factor(Term t) {
  return model::info(t).from_si;
}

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

NPositionResult fit_n_position(std::span<const double> angles_deg,
                               std::span<const double> current_A,
                               std::span<const model::Mounting> mountings,
                               const NPositionOptions& options) {
  options.validate();
  const std::size_t n = angles_deg.size();
  if (current_A.size() != n) throw Error("angles and outputs differ in length");
  if (!mountings.empty() && mountings.size() != n) {
    throw Error("angles and mountings differ in length");
  }
  if (n < 3) throw Error("an N-position fit needs at least 3 positions, got " + std::to_string(n));
  constexpr int kTerms = static_cast<int>(kTermCount);
  Eigen::MatrixXd full(static_cast<Eigen::Index>(n), kTerms);
  Eigen::VectorXd y(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    check::finite(angles_deg[i], "angle_deg");
    check::finite(current_A[i], "output");
    const auto a = model::gravity_components(mountings.empty() ? options.mounting : mountings[i],
                                             units::deg_to_rad(angles_deg[i]),
                                             options.level_angle_rad, options.gravity_g);
    for (int t = 0; t < kTerms; ++t)
      full(static_cast<Eigen::Index>(i), t) = design_column(kAll[t], a);
    y(static_cast<Eigen::Index>(i)) = current_A[i];
  }
  // A term whose column is zero at every position belongs to a mounting not in the data.
  auto exercised = [&](int t) { return full.col(t).cwiseAbs().maxCoeff() > 0.0; };
  // Column-scaled design: the rank test is then relative to each term's own size.
  auto scaled = [&](const std::vector<int>& cols) {
    Eigen::MatrixXd a(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(cols.size()));
    for (std::size_t k = 0; k < cols.size(); ++k) {
      a.col(static_cast<Eigen::Index>(k)) = full.col(cols[k]);
      const double norm = a.col(static_cast<Eigen::Index>(k)).norm();
      if (norm > 0.0) a.col(static_cast<Eigen::Index>(k)) /= norm;
    }
    return a;
  };
  auto rank_of = [&](const std::vector<int>& cols) {
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(scaled(cols));
    qr.setThreshold(options.rank_tolerance);
    return static_cast<std::size_t>(qr.rank());
  };

  std::vector<int> kept;
  NPositionResult r;
  r.positions = n;
  if (options.terms.empty()) {
    for (int t = 0; t < kTerms; ++t) {
      if (!exercised(t)) continue;
      std::vector<int> trial = kept;
      trial.push_back(t);
      if (rank_of(trial) == trial.size()) {
        kept = trial;
      } else {
        r.not_identified.push_back(term_name(kAll[t]));
      }
    }
  } else {
    for (Term t : options.terms) kept.push_back(static_cast<int>(t));
    std::sort(kept.begin(), kept.end());
    kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
    if (kept.front() != static_cast<int>(Term::k1)) throw Error("the terms must include K1");
    for (int t : kept) {
      if (!exercised(t)) {
        throw Error(fmt::format(
            "{} does not enter the model in the mounting of these positions "
            "({} needs the {} mounting)",
            term_name(kAll[t]), term_name(kAll[t]),
            model::code(needs_pendulous_axis(kAll[t]) ? model::Mounting::pendulous_axis_along_head
                                                      : model::Mounting::output_axis_along_head)));
      }
    }
    if (rank_of(kept) < kept.size()) {
      std::string names;
      for (int t : kept) names += (names.empty() ? "" : ", ") + term_name(kAll[t]);
      throw Error(
          fmt::format("{} positions cannot identify the terms {} together: choose fewer "
                      "terms or add positions (the default takes the largest identifiable set)",
                      n, names));
    }
    for (int t = 0; t < kTerms; ++t) {
      if (exercised(t) && std::find(kept.begin(), kept.end(), t) == kept.end()) {
        r.not_identified.push_back(term_name(kAll[t]));
      }
    }
  }
  const std::size_t p = kept.size();
  if (n < p) throw Error("fewer positions than terms");
  Eigen::MatrixXd a(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(p));
  Eigen::VectorXd norms(static_cast<Eigen::Index>(p));
  for (std::size_t k = 0; k < p; ++k) {
    a.col(static_cast<Eigen::Index>(k)) = full.col(kept[k]);
    norms(static_cast<Eigen::Index>(k)) = a.col(static_cast<Eigen::Index>(k)).norm();
    a.col(static_cast<Eigen::Index>(k)) /= norms(static_cast<Eigen::Index>(k));
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  const Eigen::VectorXd beta = qr.solve(y).cwiseQuotient(norms);
  {
    const Eigen::VectorXd d = qr.matrixR().diagonal().head(static_cast<Eigen::Index>(p)).cwiseAbs();
    r.condition = d.maxCoeff() / d.minCoeff();
    if (auto w = conditioning_warning(r.condition); !w.empty()) r.warnings.push_back(w);
  }
  const double k1 = beta(0);
  if (!(std::abs(k1) > 0.0)) {
    r.reason = "K1 came out zero: the outputs do not follow the input acceleration";
    return r;
  }
  // How each unidentified term folds into the kept ones: its column's least-squares expression.
  for (int t = 0; t < kTerms; ++t) {
    if (!exercised(t) || std::find(kept.begin(), kept.end(), t) != kept.end()) continue;
    const Eigen::VectorXd c = qr.solve(full.col(t)).cwiseQuotient(norms);
    const Eigen::VectorXd rest = full.col(t) - a * c.cwiseProduct(norms);
    if (rest.norm() > 1e-6 * full.col(t).norm()) continue;  // orthogonal: simply not seen
    for (std::size_t k = 0; k < p; ++k) {
      if (std::abs(c(static_cast<Eigen::Index>(k))) < 1e-9) continue;
      const Term kt = kAll[kept[k]];
      const std::string unknown = term_name(kAll[t]);
      if (kt == Term::k1) {
        r.combinations.push_back(
            fmt::format("K1 reports K1 (1 {:+.6g} {})", c(static_cast<Eigen::Index>(k)), unknown));
      } else {
        r.combinations.push_back(fmt::format("{} reports {} {:+.6g} {}", term_name(kt),
                                             term_name(kt), c(static_cast<Eigen::Index>(k)),
                                             unknown));
      }
    }
  }
  // Residuals and their statistics.
  const Eigen::VectorXd fitted = full(Eigen::all, kept) * beta;
  const Eigen::VectorXd resid = y - fitted;
  r.dof = n - p;
  r.residuals_A.assign(resid.data(), resid.data() + n);
  const double rss = resid.squaredNorm();
  r.residual_std_A = r.dof > 0 ? std::sqrt(rss / static_cast<double>(r.dof)) : 0.0;
  // (A^T A)^-1 of the scaled design from R.
  Eigen::MatrixXd r_mat =
      qr.matrixR()
          .topLeftCorner(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(p))
          .triangularView<Eigen::Upper>();
  const Eigen::MatrixXd rinv = r_mat.triangularView<Eigen::Upper>().solve(
      Eigen::MatrixXd::Identity(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(p)));
  const Eigen::MatrixXd perm = qr.colsPermutation();
  const Eigen::MatrixXd xtx_inv_scaled = perm * rinv * rinv.transpose() * perm.transpose();
  const Eigen::MatrixXd cov_beta = norms.cwiseInverse().asDiagonal() * xtx_inv_scaled *
                                   norms.cwiseInverse().asDiagonal() *
                                   (r.residual_std_A * r.residual_std_A);
  if (r.dof > 0) {
    // Studentized residuals r_i / (s sqrt(1 - h_ii)), h the hat matrix of the scaled design.
    const Eigen::MatrixXd h = a * xtx_inv_scaled * a.transpose();
    for (std::size_t i = 0; i < n; ++i) {
      const double one_minus_h =
          1.0 - h(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i));
      const double t =
          one_minus_h > 1e-12 && r.residual_std_A > 0.0
              ? resid(static_cast<Eigen::Index>(i)) / (r.residual_std_A * std::sqrt(one_minus_h))
              : 0.0;
      r.studentized_residuals.push_back(t);
      r.outliers.push_back(std::abs(t) > 3.0);
    }
  }
  // Harmonic content of the residuals: least squares of the residuals on cos k theta, sin k theta.
  const std::size_t k_max = std::min<std::size_t>(8, (n - 1) / 2);
  for (std::size_t k = 1; k <= k_max; ++k) {
    Eigen::MatrixXd h(static_cast<Eigen::Index>(n), 2);
    for (std::size_t i = 0; i < n; ++i) {
      const double th = static_cast<double>(k) * units::deg_to_rad(angles_deg[i]);
      h(static_cast<Eigen::Index>(i), 0) = std::cos(th);
      h(static_cast<Eigen::Index>(i), 1) = std::sin(th);
    }
    const Eigen::Vector2d ab = h.colPivHouseholderQr().solve(resid);
    r.residual_harmonics_A.push_back(ab.norm());
  }
  // Reported terms: K1 = beta_0; others beta_k / K1, by the delta method for the covariance.
  Eigen::MatrixXd jac =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(p));
  for (std::size_t k = 0; k < p; ++k) {
    const Term t = kAll[kept[k]];
    const auto kk = static_cast<Eigen::Index>(k);
    const double f = unit_factor(t);
    FittedTerm ft{t, term_key(t), term_name(t), 0.0, std::nullopt};
    if (k == 0) {
      ft.value = k1 * f;
      jac(0, 0) = f;
    } else {
      ft.value = beta(kk) / k1 * f;
      jac(kk, kk) = f / k1;
      jac(kk, 0) = -beta(kk) / (k1 * k1) * f;
    }
    r.terms.push_back(ft);
  }
  if (r.dof > 0) {
    r.covariance = jac * cov_beta * jac.transpose();
    for (std::size_t k = 0; k < p; ++k) {
      r.terms[k].std_uncertainty = std::sqrt(
          std::max(0.0, r.covariance(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k))));
    }
  }
  r.usable = true;
  return r;
}

}  // namespace accelcal::fit
