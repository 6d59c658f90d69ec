// The static model of a pendulous (servo, quartz-flexure) accelerometer and its mountings on a
// dividing head.
//
// ---------------------------------------------------------------------------------------------
// SIGN CONVENTIONS (the one place they are written; tested in tests/unit/model_test.cpp)
//
// Axes: IA input, PA pendulous, OA output reference axes of the accelerometer. a_i, a_p, a_o are
// the components of the specific force (the reaction to gravity) along them, in g: a unit at
// rest with IA pointing up reads a_i = +g.
//
// Model equation, [IEEE1293] / [GJB1037A] form, as in [YuXiong2018] eq. (1) extended:
//   A = I / K1 = E / (K1 R)
//     = K0 + a_i + K2 a_i^2 + K3 a_i^3 + Kip a_i a_p + Kio a_i a_o + Kpo a_p a_o
//       + Kpp a_p^2 + Koo a_o^2 + delta_o a_p - delta_p a_o
// with A the indicated acceleration (g), I the output current (A), E the voltage across the
// sampling resistor R (V, ohm), K1 the scale factor (A/g), K0 the bias (g), K2, Kij (g/g^2),
// K3 (g/g^3), delta_o and delta_p the misalignments of IA about OA and about PA (rad).
//
// Mountings on a dividing head turned to indexing angle theta, with base level angle theta0
// ([YuXiong2018] eq. (2), phi = theta + theta0, g the local gravity magnitude in g):
//   output_axis_along_head   (OA along the head axis; the paper's "pendulum" mounting):
//       a_i = g sin(phi),  a_p = -g cos(phi),  a_o = 0
//   pendulous_axis_along_head (PA along the head axis; the paper's "door" mounting):
//       a_i = g sin(phi),  a_o = -g cos(phi),  a_p = 0
// theta = 0 puts IA horizontal, theta = 90 deg puts IA up (a_i = +g).
// ---------------------------------------------------------------------------------------------
#pragma once

#include <cmath>
#include <optional>
#include <string_view>

namespace accelcal::model {

/// Coefficients of the static model. Default: an ideal unit with K1 = 0 (set it).
struct Coefficients {
  double k0_g = 0.0;
  double k1_A_per_g = 0.0;
  double k2_g_per_g2 = 0.0;
  double k3_g_per_g3 = 0.0;
  double kip_g_per_g2 = 0.0;
  double kio_g_per_g2 = 0.0;
  double kpo_g_per_g2 = 0.0;
  double kpp_g_per_g2 = 0.0;
  double koo_g_per_g2 = 0.0;
  double delta_o_rad = 0.0;
  double delta_p_rad = 0.0;
};

enum class Mounting { output_axis_along_head, pendulous_axis_along_head };

std::string_view to_string(Mounting m);
/// The mounting's code in files and on the command line: "oa" (output axis along the head axis)
/// or "pa" (pendulous axis along it).
std::string_view code(Mounting m);
/// The mounting of a code as code() gives it; nullopt for anything else. Every reader of files
/// and options parses mountings here.
std::optional<Mounting> parse_mounting(std::string_view code);

/// Which way the head turns through a tumble's positions: a forward sequence and its reverse
/// (hysteresis is the difference of the two at one angle).
enum class Direction { forward, reverse };

/// "forward" or "reverse", in files, the database and the documents.
std::string_view code(Direction d);
/// The direction of a code as code() gives it; nullopt for anything else.
std::optional<Direction> parse_direction(std::string_view code);

/// Specific-force components along IA, PA, OA, in g.
template <class T>
struct GravityComponents {
  T a_i_g;
  T a_p_g;
  T a_o_g;
};

/// Gravity components at indexing angle theta for a mounting ([YuXiong2018] eq. (2)).
/// gravity_g is the local gravity magnitude in units of g_n.
template <class T>
GravityComponents<T> gravity_components(Mounting mounting, const T& theta_rad, const T& theta0_rad,
                                        const T& gravity_g) {
  using std::cos;
  using std::sin;
  const T phi = theta_rad + theta0_rad;
  const T along_ia = gravity_g * sin(phi);
  const T across = -gravity_g * cos(phi);
  if (mounting == Mounting::output_axis_along_head) return {along_ia, across, T(0)};
  return {along_ia, T(0), across};
}

/// Indicated acceleration A = I / K1 in g: the model equation above, [IEEE1293] form.
template <class T>
T indicated_acceleration_g(const Coefficients& c, const GravityComponents<T>& a) {
  const T& ai = a.a_i_g;
  const T& ap = a.a_p_g;
  const T& ao = a.a_o_g;
  return c.k0_g + ai + c.k2_g_per_g2 * ai * ai + c.k3_g_per_g3 * ai * ai * ai +
         c.kip_g_per_g2 * ai * ap + c.kio_g_per_g2 * ai * ao + c.kpo_g_per_g2 * ap * ao +
         c.kpp_g_per_g2 * ap * ap + c.koo_g_per_g2 * ao * ao + c.delta_o_rad * ap -
         c.delta_p_rad * ao;
}

/// Output current I = K1 A, in A.
template <class T>
T output_current_A(const Coefficients& c, const GravityComponents<T>& a) {
  return c.k1_A_per_g * indicated_acceleration_g(c, a);
}

/// Output voltage across the sampling resistor E = K1 R A, in V ([YuXiong2018] eq. (1)).
template <class T>
T output_voltage_V(const Coefficients& c, const GravityComponents<T>& a, const T& resistance_ohm) {
  return resistance_ohm * output_current_A(c, a);
}

}  // namespace accelcal::model
