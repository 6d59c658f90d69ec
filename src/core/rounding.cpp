#include "accelcal/core/rounding.hpp"

#include <fmt/format.h>

#include <cmath>

#include "accelcal/core/error.hpp"

namespace accelcal::rounding {

namespace {

int decade(double x) {
  return static_cast<int>(std::floor(std::log10(std::abs(x))));
}

// Fixed notation is used while it needs at most this many decimals or integer digits.
constexpr int kMaxDecimals = 9;
constexpr int kMaxDigits = 15;

}  // namespace

void Options::validate() const {
  if (significant_digits != 1 && significant_digits != 2) {
    throw Error("an uncertainty is stated to 1 or 2 significant digits ([JCGM100] 7.2.6), not " +
                std::to_string(significant_digits));
  }
  if (!(round_up_threshold >= 0.0 && round_up_threshold < 1.0)) {
    throw Error("the round-up threshold is a fraction in [0, 1), got " +
                format_number(round_up_threshold));
  }
}

// [JCGM100] 7.2.6: at most two significant digits; rounded up where rounding to the nearest
// would understate the uncertainty by more than the threshold.
RoundedUncertainty round_uncertainty(double u, const Options& opts) {
  opts.validate();
  if (!(u > 0.0) || !std::isfinite(u)) {
    throw Error("an uncertainty to round must be finite and > 0, got " + format_number(u));
  }
  RoundedUncertainty r;
  r.last_place = decade(u) - (opts.significant_digits - 1);
  const double unit = std::pow(10.0, r.last_place);
  double digits = std::round(u / unit);
  if (digits * unit < u * (1.0 - opts.round_up_threshold)) {
    digits = std::ceil(u / unit);
    r.rounded_up = true;
  }
  r.value = digits * unit;
  // 9.96 to two digits is 10: the last digit kept is now one place higher.
  if (decade(r.value) - (opts.significant_digits - 1) > r.last_place) ++r.last_place;
  return r;
}

std::string at_place(double x, int last_place) {
  if (!std::isfinite(x)) return "—";
  const double unit = std::pow(10.0, last_place);
  double rounded = std::round(x / unit) * unit;
  if (rounded == 0.0) rounded = 0.0;  // -0.0 reads "0", not "-0"
  if (last_place < 0 && -last_place <= kMaxDecimals) {
    return fmt::format("{:.{}f}", rounded, -last_place);
  }
  if (last_place >= 0 && (rounded == 0.0 || decade(rounded) < kMaxDigits)) {
    return fmt::format("{:.0f}", rounded);
  }
  // Scientific: the mantissa keeps the digits down to last_place.
  const int exponent = rounded == 0.0 ? last_place : decade(rounded);
  const int decimals = std::max(0, exponent - last_place);
  return fmt::format("{:.{}f}e{:+03d}", rounded / std::pow(10.0, exponent), decimals, exponent);
}

RoundedResult round_result(double value, double U, const Options& opts) {
  RoundedResult r;
  if (!(U > 0.0) || !std::isfinite(U) || !std::isfinite(value)) {
    r.value = significant(value, 7);
    r.uncertainty = "—";
    r.low = r.high = "—";
    return r;
  }
  r.rounded = round_uncertainty(U, opts);
  const int place = r.rounded.last_place;
  // The ends are the stated value -+ the stated U, worked in whole units of the last place so
  // that they read as the stated figures do.
  const double unit = std::pow(10.0, place);
  const double v = std::round(value / unit);
  const double u = std::round(r.rounded.value / unit);
  r.value = at_place(v * unit, place);
  r.uncertainty = at_place(u * unit, place);
  r.low = at_place((v - u) * unit, place);
  r.high = at_place((v + u) * unit, place);
  return r;
}

std::string significant(double v, int digits) {
  if (!std::isfinite(v)) return "—";
  if (v == 0.0) return "0";
  digits = std::max(1, digits);
  const int exponent = decade(v);
  if (exponent < -4 || exponent >= kMaxDigits) return fmt::format("{:.{}e}", v, digits - 1);
  return fmt::format("{:.{}f}", v, std::max(0, digits - 1 - exponent));
}

std::string p_value(double p, int digits) {
  if (!std::isfinite(p)) return "—";
  if (p < 1e-300) return "< 1e-300";
  return fmt::format("{:.{}g}", p, std::max(1, digits));
}

std::string uncertainty_text(double u, const Options& opts) {
  if (!(u > 0.0) || !std::isfinite(u)) return significant(u, 2);
  const RoundedUncertainty r = round_uncertainty(u, opts);
  return at_place(r.value, r.last_place);
}

}  // namespace accelcal::rounding
