// Input quantities of a measurement model: an estimate, a unit, and the standard uncertainty of
// each of its components with the distribution it came from ([JCGM100] 4.2, 4.3; [JCGM101] 6.4).
#pragma once

#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace accelcal::uncertainty {

inline constexpr double kInfiniteDof = std::numeric_limits<double>::infinity();

enum class Distribution {
  normal,
  rectangular,
  triangular,
  arcsine,
  student_t,
  trapezoidal,
  type_a,  ///< from repeated observations: s / sqrt(n), nu = n - 1
};

std::string_view to_string(Distribution d);

/// One source of uncertainty of an input, in the input's unit. Its expectation is zero: the
/// input's estimate carries the value.
struct Component {
  std::string name;  ///< empty when the input has a single, unnamed uncertainty
  Distribution distribution = Distribution::normal;
  double std_uncertainty = 0.0;
  double dof = kInfiniteDof;  ///< degrees of freedom; infinite for Type B unless given
  // The distribution's parameters, for sampling (Monte Carlo):
  double half_width = 0.0;  ///< rectangular, triangular, arcsine, trapezoidal
  double beta = 0.0;        ///< trapezoidal: half-width of the top / half-width of the base
  double scale = 0.0;       ///< student_t: scale (the standard uncertainty used by the GUM)
};

/// Factories: each checks its parameters (NaN-safe) and throws accelcal::Error naming the bad one.
/// Normal with a standard uncertainty u, or an expanded uncertainty U with coverage factor k.
Component normal_component(double std_uncertainty, double dof = kInfiniteDof);
Component normal_from_expanded(double expanded_uncertainty, double coverage_factor,
                               double dof = kInfiniteDof);
/// Rectangular of half-width a: u = a / sqrt(3) ([JCGM100] 4.3.7).
Component rectangular_component(double half_width, double dof = kInfiniteDof);
/// Triangular (isosceles) of half-width a: u = a / sqrt(6) ([JCGM100] 4.3.9).
Component triangular_component(double half_width, double dof = kInfiniteDof);
/// Arcsine (U-shaped) of half-width a: u = a / sqrt(2) ([JCGM101] 6.4.6).
Component arcsine_component(double half_width, double dof = kInfiniteDof);
/// Student t with scale s and nu degrees of freedom: the GUM framework uses u = s with nu
/// ([JCGM100] G.3); sampling uses s t_nu ([JCGM101] 6.4.9).
Component student_t_component(double scale, double dof);
/// Symmetric trapezoid of half-width a and top/base ratio beta in [0, 1]:
/// u^2 = a^2 (1 + beta^2) / 6 ([JCGM100] 4.3.9, [JCGM101] 6.4.4).
Component trapezoidal_component(double half_width, double beta, double dof = kInfiniteDof);

/// Type A from repeated observations ([JCGM100] 4.2): mean, u = s / sqrt(n), nu = n - 1.
struct TypeA {
  double mean;
  Component component;
};
TypeA type_a_component(std::span<const double> observations);

struct Input {
  std::string name;
  std::string unit;
  double value = 0.0;
  std::vector<Component> components;  ///< none: an exact constant
  std::string description;

  /// Combined standard uncertainty of the components (root sum of squares, independent).
  double std_uncertainty() const;
  /// Welch-Satterthwaite degrees of freedom of the combination ([JCGM100] eq. (G.2b)).
  double dof() const;
};

}  // namespace accelcal::uncertainty
