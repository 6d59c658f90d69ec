// A test plan: the station's instruments by catalogue name, the mounting, the resistor, local
// gravity and the lab's temperature band. Format: docs/plan-file.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "accelcal/calibration/catalogue.hpp"
#include "accelcal/core/gravity.hpp"
#include "accelcal/model/coefficient.hpp"
#include "accelcal/model/static_model.hpp"

namespace accelcal::calibration {

/// Standard uncertainties a source printed, to reproduce its own arithmetic (optional).
struct PublishedFigures {
  double u_level_rad = 0.0;
  double u_output_V = 0.0;
  double u_angle_rad = 0.0;
  double u_resistance_ohm = 0.0;
};

/// The unit under calibration as a certificate identifies it ([ISO17025] §7.8.2.1).
struct Item {
  std::string manufacturer;
  std::string model;
  std::string serial;
  std::string description;
};

/// A tolerance interval in a coefficient's reported unit (model::CoefficientInfo::unit): either
/// limit may be absent (one-sided).
struct ToleranceLimits {
  std::optional<double> lower;
  std::optional<double> upper;
};

/// A specification limit a certificate states conformity with ([ILACG8] §3).
struct SpecLimit {
  model::Coefficient coefficient;
  ToleranceLimits limits;
};

/// Who the calibration is for ([ISO17025] §7.8.2.1).
struct Customer {
  std::string name;
  std::string address;
};

/// What a plan's runs measure: tumbles (with a chamber's set points, the temperature
/// coefficients), or one of the other static tests its table names (docs/test-programme.md).
enum class StaticTest { tumble, turn_on, warm_up, bias_stability, threshold };

struct Plan {
  std::string file;
  std::string title;
  StaticTest test = StaticTest::tumble;
  model::Mounting mounting = model::Mounting::output_axis_along_head;
  double coverage_probability = 0.95;
  std::optional<double> coverage_factor;
  double nominal_output_V = 0.1;  ///< the output at +1 g, for an evaluation without data

  /// The site's gravity ([gravity]): the fit's input accelerations are (g_local / g_n) sin phi,
  /// so that coefficients are per g_n, and its uncertainty is the budget's input g. Taken as g_n
  /// (coefficients per local g) when the plan states none, unless the station's [site] gives it
  /// (apply_site_gravity).
  gravity::SiteGravity gravity = gravity::assumed_standard();
  bool gravity_stated = false;  ///< the plan has a [gravity] table of its own

  double lab_temperature_C = 23.0;
  double lab_half_range_C = 5.0;
  ErrorClass temperature_class = ErrorClass::random;

  Dmm dmm;
  DmmRange dmm_range;
  std::string dmm_interval;
  /// The integration time the budget assumes, in power-line cycles, when the plan states it
  /// (a station set to another is warned before its first reading).
  std::optional<double> dmm_nplc;
  DmmErrorBounds dmm_bounds;
  ErrorClass gain_class = ErrorClass::systematic;
  ErrorClass offset_class = ErrorClass::systematic;

  double resistor_ohm = 0.0;
  double tcr_ppm_per_C = 0.0;
  std::string resistor_instrument;       ///< e.g. "Keysight 34401A, ohm4w 1 kOhm, 1y"
  double resistor_half_width_ohm = 0.0;  ///< the measuring instrument's bound at the value
  /// From a calibration certificate instead: U / k, normal (0 when measured by a DMM).
  double resistor_certificate_u_ohm = 0.0;
  ErrorClass resistor_class = ErrorClass::systematic;

  Level level;
  double level_reading_digits = 0.0;
  double level_angle_rad = 0.0;
  ErrorClass level_class = ErrorClass::systematic;

  Encoder encoder;
  ErrorClass ruling_class = ErrorClass::systematic;
  ErrorClass counting_class = ErrorClass::random;

  /// The calibration certificate each instrument is under, when the plan names it
  /// (`certificate_number` in [dmm], [resistor.measured] or [resistor.certificate], [level],
  /// [encoder]): calibrations under one certificate share its errors, under two they do not
  /// (a unit's history, docs/history.md).
  std::string dmm_certificate, resistor_certificate, level_certificate, encoder_certificate;

  std::optional<PublishedFigures> published;

  /// [fit] terms: the terms an N-position run is fitted with; empty: the largest set its
  /// positions identify (accelcal/fit/n_position.hpp).
  std::vector<model::Coefficient> fit_terms;

  std::optional<Item> item;          ///< [item], when the plan says
  std::optional<Customer> customer;  ///< [customer], when the plan says
  std::vector<SpecLimit> limits;     ///< [limits], in Coefficient order
};

/// Reads a plan, resolving instruments in the catalogue. Throws accelcal::Error with the file,
/// line and key on malformed input, and when the lab's temperature band lies outside the band
/// in which the DMM's accuracy applies.
Plan read_plan(const std::string& path, const Catalogue& catalogue);
/// The same from text; `file` names it in messages (a plan stored with a run).
Plan parse_plan(const std::string& text, const std::string& file, const Catalogue& catalogue);

/// The station's site gravity (its station file's [site]) for a plan that states none, or that
/// assumes g_n (with a note); a plan's own measured or computed [gravity] stays, with a note when
/// it differs from the site's. Returns the note, if any.
std::string apply_site_gravity(Plan& plan, const gravity::SiteGravity& site);

}  // namespace accelcal::calibration
