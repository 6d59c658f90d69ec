// Units of measurement, parsed and converted by UDUNITS-2 ([UDUNITS2]).
//
// A unit is written as UDUNITS-2 reads it: symbols or names with SI prefixes (mm, um or µm,
// kOhm or kohm, mA), products with '.', '·' or a space, quotients with '/', powers with '^' or
// a trailing integer (m/s^2, m/s2). One accelcal rule: `g` is the standard acceleration of
// gravity g_n = 9.80665 m/s² ([SI2019]), as accelerometry writes it (mg, ug and µg are milli-
// and micro-g_n); the gram is spelled `gram` (milligram, ...), and `kg` stays the kilogram.
// `deg` is the degree of arc. An empty unit is the number one.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace accelcal::units {

class Unit {
 public:
  /// The number one (dimensionless).
  Unit();

  /// Parses `text`. Throws accelcal::Error saying what could not be read and how units are
  /// written, or that it is no quantity's unit (logarithmic, a time stamp); the caller adds
  /// where the text came from.
  static Unit parse(std::string_view text);
  /// As parse without the check of is_linear, or nothing (no exception).
  static std::optional<Unit> try_parse(std::string_view text);

  /// The text it was parsed from ("" for one, or a derived unit's formatted form).
  const std::string& text() const { return text_; }
  /// The unit in SI terms, e.g. "0.001 m" for mm ("1" for one).
  std::string definition() const;

  /// Same dimension: one converts to the other.
  bool commensurable(const Unit& other) const;
  /// The number q_other / q_this for one quantity, e.g. 1000 from m to mm. A unit with an
  /// offset (degC) converts by its scale alone: 1 degC of difference is 1 K. Throws
  /// accelcal::Error when the units are not commensurable.
  double factor_to(const Unit& other) const;
  /// `value` in this unit expressed in `other`, offsets included (20 degC is 293.15 K): for
  /// absolute values such as a temperature set point. Throws as factor_to.
  double convert(double value, const Unit& other) const;
  bool dimensionless() const;
  /// A unit whose zero is not the quantity's zero (degC, degF).
  bool has_offset() const;
  /// Not logarithmic, and without an origin unless it is a temperature's (degC).
  bool is_linear() const;
  /// The unit of a difference of two values in this one: itself, or for a unit with an offset
  /// the same scale without its origin (degC: a kelvin-sized unit, whose text is "K"), as
  /// UDUNITS-2 gives for a product with one.
  Unit without_offset() const;

  Unit operator*(const Unit& other) const;
  Unit operator/(const Unit& other) const;
  Unit pow(int power) const;
  /// The root of the given order, when the unit has one (m2 has a square root, m has none).
  std::optional<Unit> root(int order) const;

 private:
  struct Handle;
  explicit Unit(std::shared_ptr<Handle> handle, std::string text);
  std::shared_ptr<Handle> handle_;
  std::string text_;
};

/// A value as people type it, in `unit`: "500" is 500 of `unit`; "500Ω", "500 ohm" and
/// "0.5 kOhm" are converted to it (offsets included: "298.15 K" in degC is 25). Throws
/// accelcal::Error saying what is not a number, what is not a unit, or what measures another
/// quantity; `option` (e.g. "--resistance-ohm") names the place in the message.
double value_in(std::string_view text, const std::string& unit, const std::string& option);

/// When one of two units that do not match is a mass and the other an acceleration written with
/// g, the reminder that g is g_n here and the gram is `gram`; else empty.
std::string gram_hint(const Unit& a, const Unit& b);

/// The text of a unit for messages: its text, or "1 (a number)" for one.
std::string describe(const Unit& u);

}  // namespace accelcal::units
