#include "accelcal/fit/exponential.hpp"

#include <fmt/format.h>

#include <boost/math/tools/minima.hpp>
#include <cmath>

#include "accelcal/core/error.hpp"

namespace accelcal::fit {

namespace {

// For a time constant, the linear least-squares final value and amplitude, and the residual
// sum of squares.
struct Linear {
  double final_value = 0.0;
  double amplitude = 0.0;
  double rss = 0.0;
};

Linear solve_linear(std::span<const double> t, std::span<const double> y, double tau) {
  Eigen::MatrixXd a(t.size(), 2);
  Eigen::VectorXd b(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    a(static_cast<Eigen::Index>(i), 0) = 1.0;
    a(static_cast<Eigen::Index>(i), 1) = std::exp(-(t[i] - t[0]) / tau);
    b(static_cast<Eigen::Index>(i)) = y[i];
  }
  const Eigen::Vector2d x = a.colPivHouseholderQr().solve(b);
  return {x(0), x(1), (a * x - b).squaredNorm()};
}

// The model's derivatives by (final, amplitude at t[0], tau) at each point.
Eigen::MatrixXd jacobian(std::span<const double> t, const ExponentialFit& f) {
  Eigen::MatrixXd j(t.size(), 3);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double dt = t[i] - t[0];
    const double e = std::exp(-dt / f.time_constant);
    const auto r = static_cast<Eigen::Index>(i);
    j(r, 0) = 1.0;
    j(r, 1) = e;
    j(r, 2) = f.amplitude * e * dt / (f.time_constant * f.time_constant);
  }
  return j;
}

// Gauss-Newton steps from the search's optimum (amplitude at t[0]): the search locates the
// minimum of the residual sum to about the square root of the machine precision in tau, these
// to the precision of the data.
void polish(std::span<const double> t, std::span<const double> y, ExponentialFit& f) {
  for (int iteration = 0; iteration < 4; ++iteration) {
    Eigen::VectorXd r(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
      r(static_cast<Eigen::Index>(i)) =
          y[i] - f.final_value - f.amplitude * std::exp(-(t[i] - t[0]) / f.time_constant);
    }
    const Eigen::MatrixXd j = jacobian(t, f);
    const Eigen::Vector3d step = (j.transpose() * j).ldlt().solve(j.transpose() * r);
    if (!step.allFinite() || !(f.time_constant + step(2) > 0.0)) return;
    f.final_value += step(0);
    f.amplitude += step(1);
    f.time_constant += step(2);
  }
}

}  // namespace

double ExponentialFit::at(double t) const {
  return final_value + amplitude * std::exp(-t / time_constant);
}

ExponentialFit fit_exponential(std::span<const double> t, std::span<const double> y) {
  if (t.size() != y.size()) throw Error("fit_exponential: t and y differ in length");
  if (t.size() < 4) throw Error("fit_exponential: needs 4 or more points");
  double spacing = t.back() - t.front();
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || !std::isfinite(y[i]))
      throw Error(fmt::format("fit_exponential: point {} is not finite", i + 1));
    if (i > 0) {
      if (!(t[i] > t[i - 1])) throw Error("fit_exponential: t must be ascending");
      spacing = std::min(spacing, t[i] - t[i - 1]);
    }
  }
  const double span = t.back() - t.front();
  const double lo = std::log(spacing / 10.0), hi = std::log(span * 10.0);
  // A grid of 200 log-spaced time constants finds the basin; Brent's method its minimum.
  constexpr int kGrid = 200;
  int best = 0;
  double best_rss = INFINITY;
  for (int k = 0; k <= kGrid; ++k) {
    const double rss = solve_linear(t, y, std::exp(lo + (hi - lo) * k / kGrid)).rss;
    if (rss < best_rss) best_rss = rss, best = k;
  }
  ExponentialFit f;
  f.dof = t.size() - 3;
  if (best == 0 || best == kGrid) {
    f.reason = fmt::format(
        "the record shows no transient it resolves: the best time constant lies at the end of "
        "the range searched ({:.3g} s to {:.3g} s)",
        std::exp(lo), std::exp(hi));
    return f;
  }
  const double log_tau =
      boost::math::tools::brent_find_minima(
          [&](double lt) { return solve_linear(t, y, std::exp(lt)).rss; },
          lo + (hi - lo) * (best - 1) / kGrid, lo + (hi - lo) * (best + 1) / kGrid, 40)
          .first;
  const Linear l = solve_linear(t, y, std::exp(log_tau));
  // The amplitude at the record's first point until it is moved back to t = 0 below.
  f.final_value = l.final_value;
  f.amplitude = l.amplitude;
  f.time_constant = std::exp(log_tau);
  polish(t, y, f);
  const double tau = f.time_constant;
  const Eigen::MatrixXd j = jacobian(t, f);
  f.amplitude *= std::exp(t[0] / tau);
  double ss = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    f.residuals.push_back(y[i] - f.at(t[i]));
    ss += f.residuals.back() * f.residuals.back();
  }
  f.residual_std = f.dof > 0 ? std::sqrt(ss / static_cast<double>(f.dof)) : 0.0;
  // s^2 (J^T J)^-1 ([GolubPereyra2003] §2: the covariance of the full problem at its optimum).
  f.covariance = f.residual_std * f.residual_std * (j.transpose() * j).inverse();
  if (t[0] != 0.0) {
    // The amplitude moved to t = 0 scales with exp(t0 / tau): its variance and covariances too.
    const double g = std::exp(t[0] / tau);
    const double da_dtau = -f.amplitude * t[0] / (tau * tau);
    Eigen::Matrix3d jac = Eigen::Matrix3d::Identity();
    jac(1, 1) = g;
    jac(1, 2) = da_dtau;
    f.covariance = jac * f.covariance * jac.transpose();
  }
  f.usable = std::isfinite(f.u_time_constant());
  if (!f.usable) f.reason = "the fit's covariance is singular: the transient is not resolved";
  return f;
}

}  // namespace accelcal::fit
