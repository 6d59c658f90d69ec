// A measurement model Y = f(X) as a callable on any scalar type, and its exact derivatives by
// nested dual numbers (accelcal/core/dual.hpp).
//
// A model is a function object with a member template
//     template <class T> std::vector<T> operator()(std::span<const T> x) const;
// returning the outputs for inputs x (a generic lambda taking `auto x` works). ModelFunction
// erases its type for the four scalar types the engine uses.
#pragma once

#include <Eigen/Dense>
#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "accelcal/core/dual.hpp"

namespace accelcal::uncertainty {

using D1 = ad::Dual<double>;
using D2 = ad::Dual<D1>;
using D3 = ad::Dual<D2>;

class ModelFunction {
 public:
  /// An empty model of no outputs (to be assigned).
  ModelFunction() = default;

  template <class F>
  ModelFunction(std::size_t n_outputs, F f)
      : n_outputs_(n_outputs),
        f0_([f](std::span<const double> x) { return f(x); }),
        f1_([f](std::span<const D1> x) { return f(x); }),
        f3_([f](std::span<const D3> x) { return f(x); }) {}

  std::size_t outputs() const { return n_outputs_; }
  std::vector<double> operator()(std::span<const double> x) const { return f0_(x); }
  std::vector<D1> operator()(std::span<const D1> x) const { return f1_(x); }
  std::vector<D3> operator()(std::span<const D3> x) const { return f3_(x); }

 private:
  std::size_t n_outputs_ = 0;
  std::function<std::vector<double>(std::span<const double>)> f0_;
  std::function<std::vector<D1>(std::span<const D1>)> f1_;
  std::function<std::vector<D3>(std::span<const D3>)> f3_;
};

struct ModelDerivatives {
  std::vector<double> value;  ///< f(x), one per output
  Eigen::MatrixXd jacobian;   ///< outputs x inputs: df_k/dx_i, the sensitivity coefficients
  /// Per output (only for order 2): second(i, j) = d2f/dx_i dx_j, third(i, j) = d3f/dx_i dx_j^2.
  std::vector<Eigen::MatrixXd> second;
  std::vector<Eigen::MatrixXd> third;
};

/// Value and derivatives at x: the Jacobian always; for higher_order also the second and the
/// mixed third derivatives that [JCGM100] 5.1.2 NOTE needs. Exact to rounding.
ModelDerivatives differentiate(const ModelFunction& f, std::span<const double> x,
                               bool higher_order);

}  // namespace accelcal::uncertainty
