// Tumble-test data files: long form (one reading per row) and wide form (one run per row, as in
// [YuXiong2018] Table 1). The formats are specified in docs/formats.md.
#pragma once

#include <cstddef>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "accelcal/core/error.hpp"
#include "accelcal/core/units.hpp"
#include "accelcal/io/csv.hpp"
#include "accelcal/model/static_model.hpp"

namespace accelcal::io {

enum class TumbleForm { long_form, wide_form };

/// The readings of one run at one indexing angle, averaged over the rows that gave them.
struct PositionReading {
  double angle_deg = 0.0;
  double mean_output = 0.0;        ///< V or A (TumbleData::output_kind)
  std::optional<double> s_output;  ///< scatter of the rows, divisor n - 1; absent for one row
  std::size_t samples = 0;
  std::optional<double> temperature_C;        ///< mean of the rows' temperature_C, when given
  std::optional<model::Direction> direction;  ///< when the file says
  /// When the file says; else the mounting the command is told.
  std::optional<model::Mounting> mounting;
  SourceLocation where;  ///< first row of this position, angle field
};

/// A value given in the file for comparison only (e.g. K1_paper_mA_per_g): never used in fits.
struct ReferenceValue {
  std::string column;     ///< header name, e.g. K1_paper_mA_per_g
  std::string quantity;   ///< K1, K0, K2 or delta_o
  std::string label;      ///< e.g. paper
  double value_si = 0.0;  ///< A/g, g, g/g^2 or rad
  SourceLocation where;
};

struct TumbleRun {
  std::string unit;
  long run = 0;
  std::vector<PositionReading> positions;  ///< in order of first appearance
  std::vector<ReferenceValue> references;
  SourceLocation where;  ///< first row of the run
};

struct TumbleData {
  std::string file;
  TumbleForm form = TumbleForm::long_form;
  units::OutputKind output_kind = units::OutputKind::voltage;
  std::string output_unit;      ///< symbol used in the file, e.g. mV
  std::vector<TumbleRun> runs;  ///< in order of first appearance
  /// What the reader did that the user should know: columns it ignored (named), outputs in
  /// different units (the odd column named), the separator and decimal comma it read.
  std::vector<std::string> notes;
};

/// Reads either form (told apart by the header). Throws accelcal::Error naming file, line,
/// column and field on any malformed input.
TumbleData read_tumble_csv(std::istream& in, const std::string& file_name,
                           const CsvDialect& dialect = {});
/// `encoding`: the file's character encoding (an iconv name; empty: UTF-8, which is checked).
TumbleData read_tumble_csv_file(const std::string& path, const std::string& encoding = "");
TumbleData read_tumble_csv_file(const std::string& path, const CsvDialect& dialect);

}  // namespace accelcal::io
