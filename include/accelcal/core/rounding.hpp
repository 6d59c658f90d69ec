// Rounding of a stated result: the uncertainty to at most two significant digits and the
// estimate to the same decimal place ([JCGM100] 7.2.6). One function for every place a result
// is shown to people (the uncertainty command, the report, the certificate); machine outputs
// (JSON) keep full precision.
#pragma once

#include <string>

namespace accelcal::rounding {

struct Options {
  int significant_digits = 2;  ///< of the uncertainty: 1 or 2
  /// Round up instead of to the nearest digit when rounding to the nearest would make the
  /// uncertainty smaller by more than this fraction ([JCGM100] 7.2.6 allows rounding up).
  double round_up_threshold = 0.05;

  void validate() const;
};

/// An uncertainty rounded to its significant digits.
struct RoundedUncertainty {
  double value = 0.0;       ///< the rounded uncertainty
  int last_place = 0;       ///< decimal exponent of its last digit kept (-6: a digit of 1e-6)
  bool rounded_up = false;  ///< the round-up rule applied
};

/// `u` (finite, > 0) to opts.significant_digits digits. Throws accelcal::Error otherwise.
RoundedUncertainty round_uncertainty(double u, const Options& opts = {});

/// A result as people read it: U (or u) rounded, and the estimate and the interval's ends to
/// the same decimal place, as text in fixed notation (scientific with one shared exponent
/// when fixed notation would need more than 9 decimals or 15 digits).
struct RoundedResult {
  std::string value;
  std::string uncertainty;
  std::string low;   ///< the stated value - the stated U
  std::string high;  ///< the stated value + the stated U
  RoundedUncertainty rounded;
};

/// `value` with its uncertainty `U` (the interval is value ± U). When U is not finite and
/// positive, the value is shown to 7 significant digits and the uncertainty as "—".
RoundedResult round_result(double value, double U, const Options& opts = {});

/// An uncertainty alone as people read it: round_uncertainty's digits at their place; for a
/// `u` not finite and positive, significant(u, 2).
std::string uncertainty_text(double u, const Options& opts = {});

/// `x` written to the decimal place 10^last_place (fixed or scientific, as round_result does).
std::string at_place(double x, int last_place);

/// `v` to `digits` significant digits, trailing zeros kept (they are significant): 0.069979 to
/// 3 digits is "0.0700", 2.9036 is "2.90". Non-finite values are "—".
std::string significant(double v, int digits);

/// A p-value to `digits` significant digits; below 1e-300, where the tail computation no
/// longer resolves it, the bound "< 1e-300".
std::string p_value(double p, int digits = 3);

}  // namespace accelcal::rounding
