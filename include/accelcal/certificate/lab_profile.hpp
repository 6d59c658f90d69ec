// The calibration laboratory that issues certificates (issue 18): who it is, who signs, how its
// certificates are numbered, and the decision rule it states by default. Read once from a lab
// profile (TOML, docs/lab-profile.md; examples/lab/lab.toml).
#pragma once

#include <string>
#include <vector>

namespace accelcal::certificate {

struct Signatory {
  std::string name;
  std::string role;  ///< e.g. "calibrated by", "checked by", "approved by" (校准员, 核验员, 批准人)
};

/// A certificate number pattern: text with {year} (four digits) and {seq} or {seq:0N} (the
/// counter's value, padded with zeros to N digits), e.g. "ACC-{year}-{seq:04}".
class NumberPattern {
 public:
  /// Throws accelcal::Error saying what is wrong: no {seq}, an unknown placeholder, an
  /// unclosed brace, a width outside 1..9, or a character a file name or a URL cannot carry
  /// (only letters, digits and - _ . / are allowed outside the placeholders).
  explicit NumberPattern(std::string text);

  const std::string& text() const { return text_; }
  /// Whether the numbers count by year (the pattern has {year}): the counter starts again
  /// at 1 each year.
  bool counts_by_year() const { return by_year_; }
  /// The number of the counter's value `seq` (>= 1) in `year`.
  std::string format(int year, long seq) const;

 private:
  std::string text_;
  bool by_year_ = false;
};

/// How conformity with a specification limit is decided ([ILACG8] §4, [JCGM106] §8).
enum class DecisionRule {
  simple_acceptance,   ///< pass when the value is within the limits (w = 0)
  guarded_acceptance,  ///< pass when it is within the limits narrowed by w = U
};

std::string_view to_string(DecisionRule r);

struct LabProfile {
  std::string file;  ///< where it was read (messages)
  std::string id;    ///< a short stable key the certificate counter is kept under
  std::string name;
  std::string address;
  /// Where the lab is, as its Digital Calibration Certificates state it: the country as an
  /// ISO 3166-1 code of two capital letters (CN, DE), the city, an e-mail address. Empty where
  /// the profile gives none; a DCC needs the country.
  std::string country;
  std::string city;
  std::string email;
  std::string accreditation_body;    ///< e.g. CNAS; empty: not accredited
  std::string accreditation_number;  ///< e.g. CNAS L0000
  std::string logo;                  ///< a data: URL of an image, or empty
  std::vector<Signatory> signatories;
  NumberPattern numbering{"{seq}"};
  DecisionRule decision_rule = DecisionRule::simple_acceptance;
  std::string language = "en";  ///< en or zh
  /// The lab's instrument inventory (inventory.hpp), as [lab] inventory names it, relative to
  /// the profile's directory; empty when the profile names none.
  std::string inventory;

  /// The counter a certificate issued in `year` takes its number from.
  std::string counter(int year) const;
};

/// Reads a lab profile. Throws accelcal::Error naming the file, line and key for a missing or
/// malformed entry, an unknown key, a number pattern that cannot number certificates, or a
/// language other than en and zh.
LabProfile read_lab_profile(const std::string& path);
/// The same from text; `file` names it in messages.
LabProfile parse_lab_profile(const std::string& text, const std::string& file);

}  // namespace accelcal::certificate
