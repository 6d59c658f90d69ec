// The Allan family of a static record ([Riley2008], NIST SP 1065): overlapping Allan deviation,
// modified Allan deviation and total deviation of rate data (an accelerometer's output sampled
// at a fixed rate), and the accelerometer noise terms read from the ADEV curve
// ([IEEE952]-style: velocity random walk on the -1/2 slope at tau = 1 s, bias instability from
// the flat minimum / 0.664, acceleration random walk on the +1/2 slope at tau = 3 s).
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "accelcal/core/huge_array.hpp"

namespace accelcal::stats {

enum class AllanKind { oadev, mdev, totdev };

struct AllanPoint {
  double tau_s = 0.0;
  std::size_t m = 0;  ///< averaging factor, tau = m / rate
  double deviation = 0.0;
  std::size_t n = 0;  ///< number of terms summed
  /// The noise type the EDF assumes: alpha of S_y ~ f^alpha (accelcal/stats/allan_edf.hpp),
  /// identified from the data at this tau unless AllanOptions fixes it.
  int noise_alpha = 0;
  /// How noise_alpha was chosen: "identified" (lag-1 autocorrelation at this tau), "bounded"
  /// (identified as whiter than at the shorter tau, which is taken instead), "neighbour"
  /// (too few averages here: the nearest shorter tau's), "assumed" (white rate: nothing to
  /// identify from) or "given" (AllanOptions).
  std::string noise_source;
  double edf = 0.0;              ///< equivalent degrees of freedom for noise_alpha
  std::optional<double> ci_low;  ///< 68.3 % chi-square interval from edf
  std::optional<double> ci_high;
};

struct AllanOptions {
  /// The noise type for every tau's EDF instead of identifying it (alpha in [-2, 2]).
  std::optional<int> noise_alpha;
  void validate() const;
};

/// Averaging factors: octave (1, 2, 4, ...), decade (1, 2, 5, 10, 20, 50, ...), or all. Throws
/// accelcal::Error for fewer than 3 samples or an unknown spacing.
std::vector<std::size_t> allan_factors(const std::string& spacing, std::size_t n_samples,
                                       AllanKind kind);

/// The phase x_0 = 0, x_k = tau0 sum_{i<k} (y_i - mean) of N rate samples y at a fixed rate
/// (the SP 1065 §5.2 form, centred so that long records keep their digits): what every deviation
/// of the family is computed from. Made once, it serves as many deviations as are asked of it.
class Phase {
 public:
  /// From samples in memory (copied). Throws accelcal::Error for rate <= 0, fewer than 3
  /// samples or a sample that is not finite (naming it).
  Phase(std::span<const double> samples, double rate_hz);
  /// From N samples already in buffer[1 .. N] (buffer[0] unused), as a long record is read from
  /// its file: the phase is made where they lie, and a record takes its own size in memory once.
  /// Throws as the other constructor does.
  static Phase in_place(HugeArray<double> buffer, double rate_hz);

  std::size_t samples() const { return x_.size() - 1; }
  double rate_hz() const { return rate_hz_; }
  std::span<const double> values() const { return {x_.data(), x_.size()}; }  ///< x_0 .. x_N

 private:
  Phase(HugeArray<double> x, double rate_hz);
  HugeArray<double> x_;
  double rate_hz_ = 0.0;
};

/// The deviation of `kind` at each averaging factor. Throws accelcal::Error for rate <= 0, a
/// non-finite sample, or a factor too large for the record (naming it and the largest allowed).
std::vector<AllanPoint> allan_deviation(std::span<const double> samples, double rate_hz,
                                        AllanKind kind, std::span<const std::size_t> factors,
                                        const AllanOptions& options = {});
/// The same from a record's phase.
std::vector<AllanPoint> allan_deviation(const Phase& phase, AllanKind kind,
                                        std::span<const std::size_t> factors,
                                        const AllanOptions& options = {});

struct NoiseTerm {
  std::string name;  ///< velocity_random_walk, bias_instability, acceleration_random_walk
  double value = 0.0;
  double std_uncertainty = 0.0;  ///< from the confidence intervals of the points used
  std::string unit_note;         ///< e.g. "(record unit) / sqrt(Hz)"
  double tau_s = 0.0;            ///< where it was read
  double slope = 0.0;            ///< local log-log slope there
};

/// Reads the noise terms from an ADEV curve: each only where the curve shows its slope, and
/// only from points of at least 10 equivalent degrees of freedom.
/// `record_unit`: the record's unit for the terms' unit notes ("V" gives "V / sqrt(Hz)");
/// empty: "(record unit)".
std::vector<NoiseTerm> noise_terms(const std::vector<AllanPoint>& adev,
                                   const std::string& record_unit = "");

}  // namespace accelcal::stats
