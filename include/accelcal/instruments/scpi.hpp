// Parsing of SCPI replies (IEEE 488.2 / SCPI-1999 response formats): numbers such as
// +9.99047000E-02, comma-separated multi-readings, the error queue's "<code>,\"<text>\"" and
// *IDN? identification. A reply that does not parse throws InstrumentError (garbled); the
// overload value +-9.9E+37 throws InstrumentError (out_of_range): it is not a number to keep.
#pragma once

#include <cstddef>
#include <regex>
#include <string>
#include <string_view>
#include <vector>

namespace accelcal::instruments {

/// The longest reply matched against a station file's pattern: a head's or a sensor's reply is
/// a short line, and the regular expression engine recurses once per character.
inline constexpr std::size_t kMaxPatternReply = 1024;

/// The longest pattern a station file may give for a reply: the standard library's regular
/// expression compiler recurses once per term, so a pattern of some thousand characters
/// overflows the stack (the station-file fuzzer found one of 24 KB); a reply's pattern is short.
inline constexpr std::size_t kMaxPattern = 256;

/// A station file's reply pattern compiled (ECMAScript). Throws accelcal::Error beginning with
/// `what` for a pattern longer than kMaxPattern or one that is not a regular expression.
std::regex compile_reply_pattern(const std::string& pattern, const std::string& what);

/// A reply as messages show it: quoted, cut after 60 bytes, control characters and bytes that
/// are not UTF-8 written as `\xNN`.
std::string quoted_reply(std::string_view reply);

/// SCPI-1999 Vol. 1 §7.2.1: the value instruments send for an overload, +-9.9E37.
inline constexpr double kScpiOverload = 9.9e37;

/// One numeric reply (NR1, NR2 or NR3, optional sign, surrounding white space and the newline
/// allowed). `instrument` names the source in error messages.
double parse_scpi_number(std::string_view reply, const std::string& instrument);

/// A comma-separated list of numeric replies (e.g. READ? with SAMP:COUN > 1).
std::vector<double> parse_scpi_readings(std::string_view reply, const std::string& instrument);

struct ScpiError {
  int code = 0;  ///< 0: no error
  std::string message;
};

/// SYST:ERR? reply: +0,"No error" or -113,"Undefined header".
ScpiError parse_scpi_error(std::string_view reply, const std::string& instrument);

struct Identification {
  std::string manufacturer, model, serial, firmware;
};

/// *IDN? reply: four comma-separated fields (IEEE 488.2 §10.14).
Identification parse_identification(std::string_view reply, const std::string& instrument);

}  // namespace accelcal::instruments
