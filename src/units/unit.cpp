#include "accelcal/units/unit.hpp"

#include <udunits2.h>

#include <charconv>
#include <cmath>
#include <mutex>

#include "accelcal/core/error.hpp"

namespace accelcal::units {

namespace {

constexpr std::size_t kMaxUnitLength = 128;

// UDUNITS-2's parser keeps global state: every call into the library holds this lock.
std::mutex& library_mutex() {
  static std::mutex m;
  return m;
}

// The unit system: the UDUNITS-2 database with accelcal's symbols (see unit.hpp). Loaded once.
ut_system* unit_system() {
  static ut_system* system = [] {
    ut_set_error_message_handler(ut_ignore);
    ut_system* s = ut_read_xml(nullptr);
    if (s == nullptr) {
      throw Error(
          "cannot read the UDUNITS-2 unit database (install libudunits2-data, or set "
          "UDUNITS2_XML_PATH to its udunits2.xml)");
    }
    ut_unit* g_n = ut_parse(s, "standard_free_fall", UT_ASCII);
    ut_unit* degree = ut_parse(s, "arc_degree", UT_ASCII);
    // ut_get_unit_by_symbol returns a unit of the caller's, to be freed.
    ut_unit* existing_deg = ut_get_unit_by_symbol(s, "deg");
    const bool map_deg = degree != nullptr && existing_deg == nullptr;
    ut_free(existing_deg);
    for (ut_encoding enc : {UT_ASCII, UT_LATIN1, UT_UTF8}) {
      ut_unmap_symbol_to_unit(s, "g", enc);
      if (g_n != nullptr) ut_map_symbol_to_unit("g", enc, g_n);
      if (map_deg) ut_map_symbol_to_unit("deg", enc, degree);
    }
    ut_free(g_n);
    ut_free(degree);
    return s;
  }();
  return system;
}

}  // namespace

struct Unit::Handle {
  ut_unit* unit = nullptr;
  explicit Handle(ut_unit* u) : unit(u) {}
  ~Handle() {
    const std::lock_guard lock(library_mutex());
    ut_free(unit);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
};

Unit::Unit(std::shared_ptr<Handle> handle, std::string text)
    : handle_(std::move(handle)), text_(std::move(text)) {}

Unit::Unit() {
  const std::lock_guard lock(library_mutex());
  handle_ = std::make_shared<Handle>(ut_clone(ut_get_dimensionless_unit_one(unit_system())));
}

std::optional<Unit> Unit::try_parse(std::string_view text) {
  std::string t(text);
  const auto first = t.find_first_not_of(" \t");
  if (first == std::string::npos) return Unit();
  t = t.substr(first, t.find_last_not_of(" \t") - first + 1);
  // A unit is a short printable text: anything else is refused before the parser sees it.
  if (t.size() > kMaxUnitLength) return std::nullopt;
  for (unsigned char c : t) {
    if (c < 0x20 || c == 0x7f) return std::nullopt;
  }
  const std::lock_guard lock(library_mutex());
  ut_unit* u = ut_parse(unit_system(), t.c_str(), UT_UTF8);
  if (u == nullptr) return std::nullopt;
  return Unit(std::make_shared<Handle>(u), t);
}

Unit Unit::parse(std::string_view text) {
  if (auto u = try_parse(text)) {
    if (!u->is_linear()) {
      throw Error("'" + std::string(text) +
                  "' is not a unit a quantity can be measured in here (a logarithmic unit, or a "
                  "time stamp or other unit with an origin): give a plain unit such as s or dB "
                  "as a number");
    }
    return *u;
  }
  throw Error(
      "unknown unit '" + std::string(text) +
      "': write SI symbols or names with prefixes (mm, um, kOhm, mA), '.' or '/' between "
      "them and powers as m/s^2; g is g_n, the gram is 'gram' (docs/uncertainty-file.md, Units)");
}

std::string Unit::definition() const {
  const std::lock_guard lock(library_mutex());
  char buf[256];
  const int n = ut_format(handle_->unit, buf, sizeof buf, UT_ASCII | UT_DEFINITION);
  return n < 0 || static_cast<std::size_t>(n) >= sizeof buf ? std::string("?") : std::string(buf);
}

bool Unit::commensurable(const Unit& other) const {
  const std::lock_guard lock(library_mutex());
  return ut_are_convertible(handle_->unit, other.handle_->unit) != 0;
}

double Unit::factor_to(const Unit& other) const {
  const std::lock_guard lock(library_mutex());
  cv_converter* cv = ut_get_converter(handle_->unit, other.handle_->unit);
  if (cv == nullptr) {
    throw Error("cannot convert " + describe(*this) + " to " + describe(other) +
                ": they measure different quantities");
  }
  const double factor = cv_convert_double(cv, 1.0) - cv_convert_double(cv, 0.0);
  cv_free(cv);
  return factor;
}

double Unit::convert(double value, const Unit& other) const {
  const std::lock_guard lock(library_mutex());
  cv_converter* cv = ut_get_converter(handle_->unit, other.handle_->unit);
  if (cv == nullptr) {
    throw Error("cannot convert " + describe(*this) + " to " + describe(other) +
                ": they measure different quantities");
  }
  const double out = cv_convert_double(cv, value);
  cv_free(cv);
  return out;
}

bool Unit::is_linear() const {
  // Against the same unit times a metre divided by a metre, in which UDUNITS-2 keeps the scale
  // alone: a logarithmic unit cannot be multiplied, a time stamp (s since 2000) does not convert
  // to its scale, and a unit with an origin other than a temperature's (m @ 2) is a shifted
  // scale, not a quantity's unit.
  double at0 = 0.0, at1 = 0.0, at2 = 0.0;
  {
    const std::lock_guard lock(library_mutex());
    ut_unit* metre = ut_parse(unit_system(), "m", UT_ASCII);
    ut_unit* times = metre != nullptr ? ut_multiply(handle_->unit, metre) : nullptr;
    ut_unit* product = times != nullptr ? ut_divide(times, metre) : nullptr;
    ut_free(times);
    ut_free(metre);
    if (product == nullptr) return false;
    cv_converter* cv = ut_get_converter(handle_->unit, product);
    ut_free(product);
    if (cv == nullptr) return false;
    at0 = cv_convert_double(cv, 0.0);
    at1 = cv_convert_double(cv, 1.0);
    at2 = cv_convert_double(cv, 2.0);
    cv_free(cv);
  }
  if (!(std::abs(at2 - 2.0 * at1 + at0) <= 1e-12 * (std::abs(at1) + std::abs(at2)))) return false;
  if (at0 == 0.0) return true;
  static const Unit kelvin = *try_parse("K");
  return commensurable(kelvin);
}

bool Unit::dimensionless() const {
  const std::lock_guard lock(library_mutex());
  return ut_are_convertible(handle_->unit, ut_get_dimensionless_unit_one(unit_system())) != 0;
}

bool Unit::has_offset() const {
  const std::lock_guard lock(library_mutex());
  ut_unit* base = ut_get_dimensionless_unit_one(unit_system());
  // Compare with the product of the unit and one: UDUNITS-2 drops the offset there.
  ut_unit* scaled = ut_multiply(handle_->unit, base);
  if (scaled == nullptr) return false;
  cv_converter* cv = ut_get_converter(handle_->unit, scaled);
  ut_free(scaled);
  if (cv == nullptr) return false;
  const double zero = cv_convert_double(cv, 0.0);
  cv_free(cv);
  return zero != 0.0;
}

namespace {

std::string formatted(const ut_unit* u);

}  // namespace

Unit Unit::without_offset() const {
  if (!has_offset()) return *this;
  const std::lock_guard lock(library_mutex());
  // UDUNITS-2 drops the origin in a product: the unit times one keeps the scale alone.
  ut_unit* u = ut_multiply(handle_->unit, ut_get_dimensionless_unit_one(unit_system()));
  if (u == nullptr) throw Error("cannot take the scale of " + text_);
  return Unit(std::make_shared<Handle>(u), formatted(u));
}

namespace {

std::string formatted(const ut_unit* u) {
  char buf[256];
  const int n = ut_format(u, buf, sizeof buf, UT_ASCII);
  return n < 0 || static_cast<std::size_t>(n) >= sizeof buf ? std::string("?") : std::string(buf);
}

}  // namespace

Unit Unit::operator*(const Unit& other) const {
  const std::lock_guard lock(library_mutex());
  ut_unit* u = ut_multiply(handle_->unit, other.handle_->unit);
  if (u == nullptr) throw Error("cannot multiply " + text_ + " by " + other.text_);
  return Unit(std::make_shared<Handle>(u), formatted(u));
}

Unit Unit::operator/(const Unit& other) const {
  const std::lock_guard lock(library_mutex());
  ut_unit* u = ut_divide(handle_->unit, other.handle_->unit);
  if (u == nullptr) throw Error("cannot divide " + text_ + " by " + other.text_);
  return Unit(std::make_shared<Handle>(u), formatted(u));
}

Unit Unit::pow(int power) const {
  const std::lock_guard lock(library_mutex());
  ut_unit* u = ut_raise(handle_->unit, power);
  if (u == nullptr) throw Error("cannot raise " + text_ + " to the power " + std::to_string(power));
  return Unit(std::make_shared<Handle>(u), formatted(u));
}

std::optional<Unit> Unit::root(int order) const {
  const std::lock_guard lock(library_mutex());
  ut_unit* u = ut_root(handle_->unit, order);
  if (u == nullptr) return std::nullopt;
  return Unit(std::make_shared<Handle>(u), formatted(u));
}

std::string gram_hint(const Unit& a, const Unit& b) {
  const Unit kg = Unit::parse("kg");
  const Unit g_n = Unit::parse("g");
  const bool mass_and_g =
      (a.commensurable(kg) && b.commensurable(g_n) && b.text().find('g') != std::string::npos) ||
      (b.commensurable(kg) && a.commensurable(g_n) && a.text().find('g') != std::string::npos);
  if (!mass_and_g) return "";
  return " (in accelcal files g is the standard acceleration of gravity g_n = 9.80665 m/s^2; "
         "write the gram as gram, e.g. 500 gram or milligram)";
}

std::string describe(const Unit& u) {
  if (u.text().empty() || u.text() == "1") return "1 (a number)";
  return u.text();
}

namespace {

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

}  // namespace

double value_in(std::string_view text_view, const std::string& unit, const std::string& option) {
  const std::string text(text_view);
  const std::string t = trimmed(text);
  const char* first = t.data();
  const char* last = t.data() + t.size();
  if (first != last && *first == '+') ++first;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(first, last, value);
  if (ec != std::errc()) {
    throw Error("'" + text + "' is not a number (give e.g. " + option + " 500, or " + option +
                " '500 " + unit + "')");
  }
  const std::string written = trimmed(std::string(end, last));
  // A bare number is the option's own (NaN and infinity too: the option's check refuses them).
  if (written.empty()) return value;
  const auto from = Unit::try_parse(written);
  const Unit to = Unit::parse(unit);
  if (!from || !from->is_linear()) {
    throw Error("'" + written + "' in '" + text + "' is not a unit: give the number in " + unit +
                " (the unit in the option's name), or with a unit such as " + unit);
  }
  if (!from->commensurable(to)) {
    throw Error("'" + text + "' is in " + written + ", which does not measure what " + unit +
                " does: give the number in " + unit);
  }
  return from->convert(value, to);
}

}  // namespace accelcal::units
