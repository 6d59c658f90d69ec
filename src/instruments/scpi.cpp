#include "accelcal/instruments/scpi.hpp"

#include <charconv>
#include <cmath>

#include "accelcal/core/text.hpp"
#include "accelcal/instruments/instrument_error.hpp"

namespace accelcal::instruments {

namespace {

std::string_view trim(std::string_view s) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

}  // namespace

std::regex compile_reply_pattern(const std::string& pattern, const std::string& what) {
  if (pattern.size() > kMaxPattern) {
    throw Error(what + ": a pattern of " + std::to_string(pattern.size()) +
                " characters is longer than the " + std::to_string(kMaxPattern) +
                " a reply's pattern may have");
  }
  try {
    return std::regex(pattern, std::regex::ECMAScript);
  } catch (const std::regex_error& e) {
    throw Error(what + ": '" + pattern + "' is not a regular expression (" + e.what() + ")");
  }
}

std::string quoted_reply(std::string_view s) {
  return "'" + text::printable(s.substr(0, 60)) + (s.size() > 60 ? "...'" : "'");
}

double parse_scpi_number(std::string_view reply, const std::string& instrument) {
  std::string_view t = trim(reply);
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v)) {
    throw InstrumentError(FaultKind::garbled, instrument,
                          "expected a number such as +9.99047000E-02, got " + quoted_reply(reply));
  }
  if (std::abs(v) >= kScpiOverload * 0.999) {
    throw InstrumentError(FaultKind::out_of_range, instrument,
                          "overload (" + std::string(trim(reply)) +
                              "): the input exceeds the range; choose a larger range");
  }
  return v;
}

std::vector<double> parse_scpi_readings(std::string_view reply, const std::string& instrument) {
  std::vector<double> out;
  std::string_view rest = trim(reply);
  if (rest.empty()) {
    throw InstrumentError(FaultKind::garbled, instrument, "expected readings, got an empty reply");
  }
  while (true) {
    const std::size_t comma = rest.find(',');
    out.push_back(parse_scpi_number(rest.substr(0, comma), instrument));
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  return out;
}

ScpiError parse_scpi_error(std::string_view reply, const std::string& instrument) {
  const std::string_view t = trim(reply);
  const std::size_t comma = t.find(',');
  std::string_view code_text = trim(t.substr(0, comma));
  if (!code_text.empty() && code_text.front() == '+') code_text.remove_prefix(1);
  int code = 0;
  const auto [end, ec] =
      std::from_chars(code_text.data(), code_text.data() + code_text.size(), code);
  if (comma == std::string_view::npos || code_text.empty() || ec != std::errc() ||
      end != code_text.data() + code_text.size()) {
    throw InstrumentError(
        FaultKind::garbled, instrument,
        "expected an error-queue entry such as +0,\"No error\", got " + quoted_reply(reply));
  }
  std::string_view text = trim(t.substr(comma + 1));
  if (text.size() >= 2 && text.front() == '"' && text.back() == '"') {
    text = text.substr(1, text.size() - 2);
  }
  return {code, std::string(text)};
}

Identification parse_identification(std::string_view reply, const std::string& instrument) {
  std::vector<std::string> fields;
  std::string_view rest = trim(reply);
  while (true) {
    const std::size_t comma = rest.find(',');
    // Kept and shown as text: bytes that are not UTF-8, and control characters, escaped.
    fields.push_back(text::printable(trim(rest.substr(0, comma))));
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  if (fields.size() != 4 || fields[0].empty() || fields[1].empty()) {
    throw InstrumentError(
        FaultKind::garbled, instrument,
        "expected *IDN? fields manufacturer,model,serial,firmware, got " + quoted_reply(reply));
  }
  return {fields[0], fields[1], fields[2], fields[3]};
}

}  // namespace accelcal::instruments
