// The instrument catalogue: specifications of DMMs, levels and encoders as data files (TOML),
// so that a lab adds its own instruments without recompiling. Format: docs/catalogue.md.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace accelcal::calibration {

/// Whether an error is the same in every run (a calibration error) or differs from run to run.
enum class ErrorClass { systematic, random };

ErrorClass parse_error_class(const std::string& text, const std::string& where);
const char* to_string(ErrorClass c);

/// +-(% of reading + % of range) for one range and calibration interval.
struct DmmAccuracy {
  double percent_of_reading = 0.0;
  double percent_of_range = 0.0;
};

struct DmmRange {
  std::string function;  ///< dcv, ohm4w
  std::string name;      ///< e.g. "1 V"
  double full_scale = 0.0;
  std::string unit;
  std::map<std::string, DmmAccuracy> accuracy;  ///< by interval: 24h, 90d, 1y
  /// Added per degC outside Tcal +- tcal_half_band_C, when the entry gives it.
  std::optional<DmmAccuracy> temperature_coefficient_per_C;
};

struct Dmm {
  std::string id;  ///< catalogue file name without .toml
  std::string name;
  std::string source;
  double tcal_half_band_C = 5.0;  ///< the accuracy applies within Tcal +- this
  std::vector<DmmRange> ranges;
  ErrorClass gain_class = ErrorClass::systematic;
  ErrorClass offset_class = ErrorClass::systematic;

  /// The range by function and name; throws accelcal::Error listing the ranges there are.
  const DmmRange& range(const std::string& function, const std::string& name) const;
};

/// The two parts of a DMM's accuracy at a reading: the gain part as a relative half-width and
/// the offset part in the reading's unit. Their sum half_width(reading) is the spec's bound.
struct DmmErrorBounds {
  double gain_relative = 0.0;  ///< % of reading / 100
  double offset = 0.0;         ///< % of range / 100 x full scale
  double half_width(double reading) const;
};

/// Throws accelcal::Error for an unknown interval, listing those the range has.
DmmErrorBounds dmm_error_bounds(const DmmRange& r, const std::string& interval);

/// The bounds with the temperature coefficient added for `degrees_outside` degC beyond the band
/// where the accuracy applies. Throws accelcal::Error if that is > 0 and the range has no
/// temperature coefficient.
DmmErrorBounds dmm_error_bounds(const DmmRange& r, const std::string& interval,
                                double degrees_outside, const std::string& instrument);

struct Level {
  std::string id, name, source;
  double resolution_arcsec = 0.0;
  double mpe_percent_of_reading = 0.0;
  ErrorClass level_class = ErrorClass::systematic;
  /// MPE (1 + A x p %) x resolution for a reading of A digits, in rad.
  double max_error_rad(double reading_digits) const;
};

struct Encoder {
  std::string id, name, source;
  double ruling_error_arcsec = 0.0;
  double counting_error_arcsec = 0.0;
  ErrorClass ruling_class = ErrorClass::systematic;
  ErrorClass counting_class = ErrorClass::random;
};

/// The instrument catalogue's directory a program uses: `given` (its --catalogue option) if not
/// empty, else $ACCELCAL_CATALOGUE, else catalogue/ beside the program (a build tree), else
/// share/accelcal/catalogue of its installation (bin/../share, or libexec/accelcal/../../share
/// for accelcal-full), else the working directory's catalogue/ (named in any error).
std::string catalogue_directory(const std::string& given);

/// Reads catalogue entries from a directory of TOML files (`<id>.toml`). Each reader throws
/// accelcal::Error naming the file, line and key on malformed entries, and on a missing file
/// names the directory and the entries it holds.
class Catalogue {
 public:
  explicit Catalogue(std::string directory);
  Dmm dmm(const std::string& id) const;
  Level level(const std::string& id) const;
  Encoder encoder(const std::string& id) const;
  const std::string& directory() const { return directory_; }

 private:
  std::string path_of(const std::string& id) const;
  std::string directory_;
};

}  // namespace accelcal::calibration
