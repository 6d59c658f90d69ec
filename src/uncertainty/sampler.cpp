#include "sampler.hpp"

#include <boost/math/distributions/students_t.hpp>
#include <boost/random/normal_distribution.hpp>
#include <boost/random/student_t_distribution.hpp>
#include <cmath>
#include <numbers>

#include "accelcal/core/error.hpp"
#include "batch_math.hpp"
#include "clones.hpp"

namespace accelcal::uncertainty {

namespace {

// u times the t quantile with nu degrees of freedom at probability p.
double scaled_t_quantile(double u, double nu, double p) {
  const double clamped = std::min(std::max(p, 1e-300), 1.0 - 1e-16);
  return u * boost::math::quantile(boost::math::students_t_distribution<double>(nu), clamped);
}

// A component drawn as a scaled and shifted t ([JCGM101] 6.4.9): a Student t or Type A one,
// and a standard uncertainty given with finite degrees of freedom (6.4.9.7), which a normal
// draw would make as narrow as infinite ones.
bool drawn_as_t(const Component& c) {
  return c.distribution == Distribution::student_t || c.distribution == Distribution::type_a ||
         (c.distribution == Distribution::normal && std::isfinite(c.dof));
}

// Inverse distribution functions of the zero-mean components, for the copula.
double inverse_cdf(const Component& c, double u, double z) {
  const double a = c.half_width;
  if (drawn_as_t(c)) return scaled_t_quantile(c.std_uncertainty, c.dof, u);
  switch (c.distribution) {
    case Distribution::normal:
      return c.std_uncertainty * z;
    case Distribution::rectangular:
      return a * (2.0 * u - 1.0);
    case Distribution::triangular:
      return u < 0.5 ? a * (std::sqrt(2.0 * u) - 1.0) : a * (1.0 - std::sqrt(2.0 * (1.0 - u)));
    case Distribution::arcsine:
      return -a * std::cos(std::numbers::pi * u);
    case Distribution::trapezoidal: {
      // Density 1/(a + b) on the top [-b, b], linear flanks down to -a and a; b = beta a.
      const double b = c.beta * a;
      const double h = 1.0 / (a + b);
      const double flank = 0.5 * h * (a - b);  // probability of each flank
      if (u < flank) return -a + std::sqrt(2.0 * (a - b) * u / h);
      if (u > 1.0 - flank) return a - std::sqrt(2.0 * (a - b) * (1.0 - u) / h);
      return -b + (u - flank) / h;
    }
    case Distribution::student_t:
    case Distribution::type_a:
      break;  // drawn_as_t
  }
  return 0.0;
}

// The elementwise steps of drawing, as loops the compiler vectorises.
ACCELCAL_CLONES
void fill(double* x, double v, std::size_t n) {
  for (std::size_t t = 0; t < n; ++t) x[t] = v;
}

// x += w1 u1 + w2 u2 + c.
ACCELCAL_CLONES
void add_linear(double* __restrict x, const double* __restrict u1, const double* __restrict u2,
                double w1, double w2, double c, std::size_t n) {
  for (std::size_t t = 0; t < n; ++t) x[t] += w1 * u1[t] + w2 * u2[t] + c;
}

}  // namespace

InputSampler::InputSampler(const std::vector<Input>& inputs, const Eigen::MatrixXd& correlation) {
  const std::size_t n = inputs.size();
  std::vector<bool> is_correlated(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    values_.push_back(inputs[i].value);
    for (std::size_t j = 0; j < n; ++j) {
      if (i != j &&
          correlation(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) != 0.0) {
        is_correlated[i] = true;
      }
    }
  }
  std::vector<std::size_t> group;
  for (std::size_t i = 0; i < n; ++i) {
    if (is_correlated[i]) {
      if (inputs[i].components.size() != 1) {
        throw Error("Monte Carlo draws a correlated input through its one distribution, but '" +
                    inputs[i].name + "' has " + std::to_string(inputs[i].components.size()) +
                    " components: give it a single distribution, or correlate its components' "
                    "inputs separately");
      }
      group.push_back(i);
      correlated_.push_back({i, inputs[i].components[0]});
    } else {
      for (const auto& c : inputs[i].components) independent_.push_back({i, c});
    }
  }
  if (!group.empty()) {
    const auto k = static_cast<Eigen::Index>(group.size());
    Eigen::MatrixXd r(k, k);
    for (Eigen::Index a = 0; a < k; ++a) {
      for (Eigen::Index b = 0; b < k; ++b) {
        r(a, b) = correlation(static_cast<Eigen::Index>(group[static_cast<std::size_t>(a)]),
                              static_cast<Eigen::Index>(group[static_cast<std::size_t>(b)]));
      }
    }
    // A symmetric square root that also serves singular (|r| = 1) matrices.
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(r);
    const Eigen::VectorXd root = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
    factor_ = eig.eigenvectors() * root.asDiagonal();
  }
}

void InputSampler::sample(TrialStreams& s, std::span<double* const> x, std::size_t n,
                          std::vector<double>& scratch) const {
  scratch.resize(3 * kChunk);
  double* u1 = scratch.data();
  double* u2 = u1 + kChunk;
  double* tmp = u2 + kChunk;
  for (std::size_t i = 0; i < values_.size(); ++i) fill(x[i], values_[i], n);
  boost::random::normal_distribution<double> normal;
  for (const Draw& d : independent_) {
    double* xi = x[d.input];
    const Component& c = d.component;
    const double a = c.half_width;
    if (drawn_as_t(c)) {  // [JCGM101] 6.4.9.7: scale times t with nu dof
      boost::random::student_t_distribution<double> student(c.dof);
      for (std::size_t t = 0; t < n; ++t) xi[t] += c.std_uncertainty * student(s.scalar);
      continue;
    }
    switch (c.distribution) {
      case Distribution::normal:
        for (std::size_t t = 0; t < n; ++t) xi[t] += c.std_uncertainty * normal(s.scalar);
        break;
      case Distribution::rectangular:  // [JCGM101] 6.4.2.4: a (2U - 1)
        s.uniform.add_uniform(xi, n, 2.0 * a, -a);
        break;
      case Distribution::triangular:  // [JCGM101] 6.4.5.4: a (U1 + U2 - 1)
        s.uniform.fill_uniform(u1, n);
        s.uniform.fill_uniform(u2, n);
        add_linear(xi, u1, u2, a, a, -a, n);
        break;
      case Distribution::trapezoidal:  // [JCGM101] 6.4.4.4
        s.uniform.fill_uniform(u1, n);
        s.uniform.fill_uniform(u2, n);
        add_linear(xi, u1, u2, (1.0 + c.beta) * a, (1.0 - c.beta) * a, -a, n);
        break;
      case Distribution::arcsine:  // [JCGM101] 6.4.6.4: a sin(2 pi U), written as a sin(pi (2U-1))
        s.uniform.fill_uniform(u1, n);
        for (std::size_t t = 0; t < n; ++t) u1[t] = std::numbers::pi * (2.0 * u1[t] - 1.0);
        batch::sin(u1, tmp, n);
        for (std::size_t t = 0; t < n; ++t) xi[t] += a * tmp[t];
        break;
      case Distribution::student_t:
      case Distribution::type_a:
        break;  // drawn_as_t
    }
  }
  if (!correlated_.empty()) {
    const auto k = static_cast<Eigen::Index>(correlated_.size());
    Eigen::VectorXd e(k);
    for (std::size_t t = 0; t < n; ++t) {
      for (Eigen::Index j = 0; j < k; ++j) e(j) = normal(s.scalar);
      const Eigen::VectorXd z = factor_ * e;
      for (Eigen::Index j = 0; j < k; ++j) {
        const Draw& d = correlated_[static_cast<std::size_t>(j)];
        const double phi = 0.5 * std::erfc(-z(j) / std::numbers::sqrt2);
        x[d.input][t] += inverse_cdf(d.component, phi, z(j));
      }
    }
  }
}

}  // namespace accelcal::uncertainty
