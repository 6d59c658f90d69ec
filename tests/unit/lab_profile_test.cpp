// The issuing lab's profile and its certificate numbers (issue 18).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "accelcal/certificate/lab_profile.hpp"
#include "accelcal/core/error.hpp"

namespace accelcal::certificate {
namespace {

using ::testing::HasSubstr;

std::string message_of(const std::string& text) {
  try {
    parse_lab_profile(text, "lab.toml");
  } catch (const Error& e) {
    return e.what();
  }
  return "(accepted)";
}

const char* kMinimal = R"(
[lab]
id = "lab1"
name = "A lab"
address = "Somewhere"
[[signatory]]
name = "A. Person"
role = "approved by"
)";

TEST(NumberPattern, FormatsYearAndZeroPaddedSequence) {
  const NumberPattern p("ACC-{year}-{seq:04}");
  EXPECT_TRUE(p.counts_by_year());
  EXPECT_EQ(p.format(2026, 7), "ACC-2026-0007");
  EXPECT_EQ(p.format(2026, 12345), "ACC-2026-12345");  // wider than the padding: all digits
  const NumberPattern plain("C/{seq}");
  EXPECT_FALSE(plain.counts_by_year());
  EXPECT_EQ(plain.format(2026, 42), "C/42");
}

TEST(NumberPattern, RefusesPatternsThatCannotNumberCertificates) {
  auto why = [](const std::string& text) {
    try {
      NumberPattern p(text);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_THAT(why("ACC-{year}"), HasSubstr("has no {seq}"));
  EXPECT_THAT(why("ACC-{month}-{seq}"), HasSubstr("unknown placeholder {month}"));
  EXPECT_THAT(why("ACC-{seq"), HasSubstr("without its '}'"));
  EXPECT_THAT(why("ACC {seq}"), HasSubstr("character ' ' cannot be part of"));
  EXPECT_THAT(why("ACC-{seq:10}"), HasSubstr("unknown placeholder {seq:10}"));
}

TEST(LabProfile, ReadsTheExampleLab) {
  const LabProfile p =
      read_lab_profile(std::string(ACCELCAL_SOURCE_DIR) + "/examples/lab/lab.toml");
  EXPECT_EQ(p.id, "example-accel-lab");
  EXPECT_EQ(p.accreditation_body, "CNAS");
  ASSERT_EQ(p.signatories.size(), 3u);
  EXPECT_EQ(p.signatories[2].role, "approved by");
  EXPECT_EQ(p.numbering.format(2026, 1), "ACC-2026-0001");
  EXPECT_EQ(p.counter(2026), "example-accel-lab/2026");  // counted from 1 each year
  EXPECT_EQ(p.decision_rule, DecisionRule::simple_acceptance);
  EXPECT_EQ(p.language, "en");
  EXPECT_EQ(p.country, "CN");  // what its DCCs state
  EXPECT_EQ(p.email, "calibration@lab.example");
}

TEST(LabProfile, DefaultsAndErrorsNameTheirKey) {
  const LabProfile p = parse_lab_profile(kMinimal, "lab.toml");
  EXPECT_EQ(p.counter(2026), "lab1");  // the default pattern {seq} never starts again
  EXPECT_THAT(message_of(std::string(kMinimal) + "[certificate]\nlanguage = \"fr\"\n"),
              HasSubstr("language must be \"en\" or \"zh\""));
  EXPECT_THAT(message_of(std::string(kMinimal) + "[certificate]\nnumber_pattern = \"X-{year}\"\n"),
              HasSubstr("lab.toml:10"));
  EXPECT_THAT(message_of(std::string(kMinimal) + "[certificate]\ndecision_rule = \"lenient\"\n"),
              HasSubstr("\"simple\" (w = 0) or \"guarded\" (w = U)"));
  EXPECT_THAT(message_of("[lab]\nid = \"a b\"\nname = \"x\"\naddress = \"y\"\n"),
              HasSubstr("without spaces or '/'"));
  EXPECT_THAT(message_of("[lab]\nid = \"a\"\nname = \"x\"\naddress = \"y\"\n"),
              HasSubstr("signatory"));
  EXPECT_THAT(message_of(std::string(kMinimal) + "colour = 1\n"), HasSubstr("unknown key"));
  EXPECT_THAT(message_of(std::string(kMinimal) + "[lab2]\n"), HasSubstr("unknown key 'lab2'"));
  EXPECT_THAT(
      message_of("[lab]\nid = \"a\"\nname = \"x\"\naddress = \"y\"\nlogo = \"http://x/y.png\"\n"
                 "[[signatory]]\nname = \"n\"\nrole = \"r\"\n"),
      HasSubstr("inline image"));
  EXPECT_THAT(message_of("[lab]\nid = \"a\"\nname = \"x\"\naddress = \"y\"\ncountry = \"China\"\n"
                         "[[signatory]]\nname = \"n\"\nrole = \"r\"\n"),
              HasSubstr("ISO 3166-1 code of two capital letters"));
}

// Issue 40: a lab profile with no approver, or an empty approver name, issued certificates that
// name nobody as authorising them (ISO/IEC 17025 7.8.2.1 o). Now refused, naming the line.
TEST(LabProfile, RefusesAProfileWithoutANamedApprover) {
  const std::string lab = "[lab]\nid = \"a\"\nname = \"x\"\naddress = \"y\"\n";
  EXPECT_THAT(message_of(lab + "[[signatory]]\nname = \"Li Ming\"\nrole = \"calibrated by\"\n"),
              HasSubstr("no signatory approves"));
  const std::string blank_name =
      message_of(lab + "[[signatory]]\nname = \" \"\nrole = \"approved by\"\n");
  EXPECT_THAT(blank_name, HasSubstr("lab.toml:6"));
  EXPECT_THAT(blank_name, HasSubstr("signatory.name"));
  EXPECT_THAT(blank_name, HasSubstr("is empty"));
  EXPECT_THAT(message_of(lab + "[[signatory]]\nname = \"Zhang Wei\"\nrole = \"\"\n"),
              HasSubstr("signatory.role"));
  // The role as the Chinese page writes it, or in capitals, approves too.
  EXPECT_EQ(message_of(lab + "[[signatory]]\nname = \"张伟\"\nrole = \"批准人\"\n"), "(accepted)");
  EXPECT_EQ(message_of(lab + "[[signatory]]\nname = \"Zhang Wei\"\nrole = \" Approved By\"\n"),
            "(accepted)");
}

}  // namespace
}  // namespace accelcal::certificate
