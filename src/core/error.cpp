#include "accelcal/core/error.hpp"

#include <charconv>
#include <utility>

namespace accelcal {

std::string format_number(double value) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, r.ptr);
}

std::string to_string(const SourceLocation& where) {
  std::string out = where.file.empty() ? std::string("<input>") : where.file;
  if (where.line > 0) {
    out += ':' + std::to_string(where.line);
    if (where.column > 0) out += ':' + std::to_string(where.column);
  }
  if (!where.field.empty()) out += " (field '" + where.field + "')";
  return out;
}

Error::Error(const std::string& message) : std::runtime_error(message), message_(message) {}

Error::Error(const std::string& message, SourceLocation where)
    : std::runtime_error(to_string(where) + ": " + message),
      message_(message),
      where_(std::move(where)) {}

}  // namespace accelcal
