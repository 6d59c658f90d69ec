// Forward-mode automatic differentiation by dual numbers, nestable for higher derivatives.
//
// Dual<T> holds a value and one directional derivative: x = v + d eps with eps^2 = 0. Nesting
// Dual<Dual<double>> (and deeper) gives mixed second and third derivatives, each exact to
// rounding. Functions are found by argument-dependent lookup, so code templated on its scalar
// type (`using std::sin; sin(x)`) runs unchanged on double and on any Dual.
#pragma once

#include <cmath>
#include <numbers>

namespace accelcal::ad {

template <class T>
struct Dual {
  T v{};  ///< value
  T d{};  ///< derivative along the seeded direction

  constexpr Dual() = default;
  constexpr Dual(double value) : v(value), d(0.0) {}  // NOLINT: constants promote implicitly
  constexpr Dual(T value, T derivative) : v(value), d(derivative) {}
};

/// The plain value of a (possibly nested) dual number.
inline double primal(double x) {
  return x;
}
template <class T>
double primal(const Dual<T>& x) {
  return primal(x.v);
}

template <class T>
Dual<T> operator+(const Dual<T>& a, const Dual<T>& b) {
  return {a.v + b.v, a.d + b.d};
}
template <class T>
Dual<T> operator-(const Dual<T>& a, const Dual<T>& b) {
  return {a.v - b.v, a.d - b.d};
}
template <class T>
Dual<T> operator*(const Dual<T>& a, const Dual<T>& b) {
  return {a.v * b.v, a.d * b.v + a.v * b.d};
}
template <class T>
Dual<T> operator/(const Dual<T>& a, const Dual<T>& b) {
  const T q = a.v / b.v;
  return {q, (a.d - q * b.d) / b.v};
}
template <class T>
Dual<T> operator-(const Dual<T>& a) {
  return {-a.v, -a.d};
}
template <class T>
Dual<T> operator+(const Dual<T>& a, double b) {
  return {a.v + b, a.d};
}
template <class T>
Dual<T> operator+(double a, const Dual<T>& b) {
  return {a + b.v, b.d};
}
template <class T>
Dual<T> operator-(const Dual<T>& a, double b) {
  return {a.v - b, a.d};
}
template <class T>
Dual<T> operator-(double a, const Dual<T>& b) {
  return {a - b.v, -b.d};
}
template <class T>
Dual<T> operator*(const Dual<T>& a, double b) {
  return {a.v * b, a.d * b};
}
template <class T>
Dual<T> operator*(double a, const Dual<T>& b) {
  return {a * b.v, a * b.d};
}
template <class T>
Dual<T> operator/(const Dual<T>& a, double b) {
  return {a.v / b, a.d / b};
}
template <class T>
Dual<T> operator/(double a, const Dual<T>& b) {
  return Dual<T>(a) / b;
}

/// True when every part of a (possibly nested) derivative is exactly zero.
inline bool is_zero(double x) {
  return x == 0.0;
}
template <class T>
bool is_zero(const Dual<T>& x) {
  return is_zero(x.v) && is_zero(x.d);
}

/// dx / q for a chain-rule denominator q that may vanish where the function's derivative is
/// singular (sqrt, asin, acos at their end points). Along a direction the argument does not
/// depend on (dx exactly zero) the derivative is zero, not 0/0: only the inputs the singular
/// argument depends on get an infinite sensitivity.
template <class T>
T chain_divide(const T& dx, const T& q) {
  if (is_zero(dx)) return T(0.0);
  return dx / q;
}

// Elementary functions: value and chain rule.
template <class T>
Dual<T> sin(const Dual<T>& x) {
  using std::cos;
  using std::sin;
  return {sin(x.v), cos(x.v) * x.d};
}
template <class T>
Dual<T> cos(const Dual<T>& x) {
  using std::cos;
  using std::sin;
  return {cos(x.v), -(sin(x.v) * x.d)};
}
template <class T>
Dual<T> tan(const Dual<T>& x) {
  using std::tan;
  const T t = tan(x.v);
  return {t, (1.0 + t * t) * x.d};
}
template <class T>
Dual<T> asin(const Dual<T>& x) {
  using std::asin;
  using std::sqrt;
  return {asin(x.v), chain_divide(x.d, T(sqrt(1.0 - x.v * x.v)))};
}
template <class T>
Dual<T> acos(const Dual<T>& x) {
  using std::acos;
  using std::sqrt;
  return {acos(x.v), -chain_divide(x.d, T(sqrt(1.0 - x.v * x.v)))};
}
template <class T>
Dual<T> atan(const Dual<T>& x) {
  using std::atan;
  return {atan(x.v), x.d / (1.0 + x.v * x.v)};
}
template <class T>
Dual<T> atan2(const Dual<T>& y, const Dual<T>& x) {
  using std::atan2;
  return {atan2(y.v, x.v), (x.v * y.d - y.v * x.d) / (x.v * x.v + y.v * y.v)};
}
template <class T>
Dual<T> exp(const Dual<T>& x) {
  using std::exp;
  const T e = exp(x.v);
  return {e, e * x.d};
}
template <class T>
Dual<T> log(const Dual<T>& x) {
  using std::log;
  return {log(x.v), x.d / x.v};
}
template <class T>
Dual<T> log10(const Dual<T>& x) {
  using std::log10;
  return {log10(x.v), x.d / (x.v * std::numbers::ln10)};
}
template <class T>
Dual<T> sqrt(const Dual<T>& x) {
  using std::sqrt;
  const T s = sqrt(x.v);
  return {s, chain_divide(x.d, T(2.0 * s))};
}
/// |x|; at x = 0 the derivative taken is that of +x (a one-sided choice, documented).
template <class T>
Dual<T> abs(const Dual<T>& x) {
  return primal(x) >= 0.0 ? x : -x;
}
/// x^c for a constant exponent: defined for negative x when c is an integer.
template <class T>
Dual<T> pow(const Dual<T>& x, double c) {
  using std::pow;
  if (c == 0.0) return Dual<T>(1.0);
  if (is_zero(x.d)) return {pow(x.v, c), T(0.0)};  // x^(c-1) may be infinite at 0
  return {pow(x.v, c), c * pow(x.v, c - 1.0) * x.d};
}
/// x^y with both variable: exp(y log x) for x > 0. For x <= 0 the power is real only for a
/// constant exponent, so y is taken as the constant primal(y) there (its derivative dropped).
template <class T>
Dual<T> pow(const Dual<T>& x, const Dual<T>& y) {
  if (primal(x) > 0.0) return exp(y * log(x));
  return pow(x, primal(y));
}
template <class T>
Dual<T> min(const Dual<T>& a, const Dual<T>& b) {
  return primal(b) < primal(a) ? b : a;
}
template <class T>
Dual<T> max(const Dual<T>& a, const Dual<T>& b) {
  return primal(a) < primal(b) ? b : a;
}

}  // namespace accelcal::ad
