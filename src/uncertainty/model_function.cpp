#include "accelcal/uncertainty/model_function.hpp"

#include "accelcal/core/error.hpp"

namespace accelcal::uncertainty {

namespace {

void check_outputs(std::size_t got, std::size_t expected) {
  if (got != expected) {
    throw Error("the model returned " + std::to_string(got) + " outputs, declared " +
                std::to_string(expected));
  }
}

}  // namespace

ModelDerivatives differentiate(const ModelFunction& f, std::span<const double> x,
                               bool higher_order) {
  const std::size_t n = x.size();
  const std::size_t m = f.outputs();
  ModelDerivatives d;
  d.value = f(x);
  check_outputs(d.value.size(), m);
  d.jacobian = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(n));

  // One forward sweep per input direction.
  std::vector<D1> x1(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < n; ++k) x1[k] = D1(x[k], k == i ? 1.0 : 0.0);
    const auto y = f(std::span<const D1>(x1));
    check_outputs(y.size(), m);
    for (std::size_t k = 0; k < m; ++k) {
      d.jacobian(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(i)) = y[k].d;
    }
  }
  if (!higher_order) return d;

  // f(x + e1 a + e2 b + e3 b) with a = e_i, b = e_j: the e1 e2 coefficient is d2f/dxi dxj and
  // the e1 e2 e3 coefficient d3f/dxi dxj^2. Levels: e1 outermost (x.d), e3 innermost.
  d.second.assign(
      m, Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n)));
  d.third = d.second;
  std::vector<D3> x3(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      for (std::size_t k = 0; k < n; ++k) {
        const double a = k == i ? 1.0 : 0.0;
        const double b = k == j ? 1.0 : 0.0;
        const D2 value_part(D1(x[k], b), D1(b, 0.0));  // v + e2 b + e3 b + e2 e3 0
        const D2 e1_part(D1(a, 0.0), D1(0.0, 0.0));
        x3[k] = D3(value_part, e1_part);
      }
      const auto y = f(std::span<const D3>(x3));
      check_outputs(y.size(), m);
      for (std::size_t k = 0; k < m; ++k) {
        const auto ii = static_cast<Eigen::Index>(i);
        const auto jj = static_cast<Eigen::Index>(j);
        d.second[k](ii, jj) = y[k].d.d.v;
        d.third[k](ii, jj) = y[k].d.d.d;
      }
    }
  }
  return d;
}

}  // namespace accelcal::uncertainty
