// The one error type of accelcal: bad input at a library or program boundary.
//
// Policy (docs/conventions.md): invalid input throws accelcal::Error with a message that says
// what was wrong, where (file, line, column, field) and what would be right. Non-convergence
// and unusable results are reported in result structs, not thrown. Programmer errors are
// assertions.
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>

namespace accelcal {

/// Where in an input a problem was found. Line and column are 1-based; 0 means "not known".
struct SourceLocation {
  std::string file;
  std::size_t line = 0;
  std::size_t column = 0;
  std::string field;  ///< column or key name, when there is one
};

/// A number as the shortest text that reads back to the same double (for messages).
std::string format_number(double value);

/// Formats a location as `file:line:column (field 'name')`, leaving out what is unknown.
std::string to_string(const SourceLocation& where);

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message);
  Error(const std::string& message, SourceLocation where);

  /// The message without the location prefix.
  const std::string& message() const noexcept { return message_; }
  const std::optional<SourceLocation>& where() const noexcept { return where_; }

 private:
  std::string message_;
  std::optional<SourceLocation> where_;
};

}  // namespace accelcal
