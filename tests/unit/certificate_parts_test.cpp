// The parts a certificate states beside its results (issue 18): conformity under a decision
// rule, the instrument inventory behind the traceability statement, the page's words.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "accelcal/certificate/conformity.hpp"
#include "accelcal/certificate/inventory.hpp"
#include "accelcal/certificate/labels.hpp"
#include "accelcal/core/error.hpp"

namespace accelcal::certificate {
namespace {

using ::testing::HasSubstr;

// The standard normal distribution at 1.959964 is 0.975 and at 1 is 0.841345 (any table of Φ,
// e.g. JCGM 100:2008 Table G.1 for the two-sided 95 % and 68.27 % intervals).
TEST(Conformity, ProbabilityOfConformityForANormalPdf) {
  constexpr double tol = 1e-6;
  EXPECT_NEAR(conformance_probability(0.0, 1.0, Limits{std::nullopt, 1.959964}), 0.975, tol);
  EXPECT_NEAR(conformance_probability(0.0, 1.0, Limits{-1.959964, 1.959964}), 0.95, tol);
  EXPECT_NEAR(conformance_probability(5.0, 2.0, Limits{3.0, std::nullopt}), 0.841345, tol);
  EXPECT_NEAR(conformance_probability(1.0, 1.0, Limits{-1.0, 1.0}), 0.5 - 0.022750, tol);
  // No uncertainty: conformity is certain inside and impossible outside.
  EXPECT_EQ(conformance_probability(0.5, 0.0, Limits{0.0, 1.0}), 1.0);
  EXPECT_EQ(conformance_probability(1.5, 0.0, Limits{0.0, 1.0}), 0.0);
}

// ILAC-G8:09/2019 §4.2.1: simple acceptance passes inside the tolerance limits (the specific
// risk up to 50 % at a limit) and fails outside.
TEST(Conformity, SimpleAcceptance) {
  const Limits l{-300.0, 300.0};
  const Conformity in = decide(-238.0, 88.0, 1.96, l, DecisionRule::simple_acceptance);
  EXPECT_EQ(in.verdict, Verdict::pass);
  EXPECT_EQ(in.guard_band, 0.0);
  // u = 88/1.96 = 44.9: p_c = Φ(538/44.9) − Φ(−62/44.9) = 1 − 0.0837
  EXPECT_NEAR(in.conformance_probability, 0.9163, 2e-4);
  ASSERT_TRUE(in.specific_risk);
  EXPECT_NEAR(*in.specific_risk, 0.0837, 2e-4);
  const Conformity at = decide(300.0, 88.0, 1.96, l, DecisionRule::simple_acceptance);
  EXPECT_EQ(at.verdict, Verdict::pass);
  EXPECT_NEAR(*at.specific_risk, 0.5, 1e-9);
  const Conformity out = decide(301.0, 88.0, 1.96, l, DecisionRule::simple_acceptance);
  EXPECT_EQ(out.verdict, Verdict::fail);
  EXPECT_NEAR(*out.specific_risk, 0.5 - 0.0089, 1e-3);  // the risk of a false reject
}

// ILAC-G8:09/2019 §4.2.3, the non-binary statement with w = U: pass inside the limits narrowed
// by U, fail beyond them widened by U; in between a conditional pass inside the tolerance limit
// and a conditional fail outside it (before, one "conditional" for both, cited as §4.2.2).
TEST(Conformity, GuardedAcceptanceWithWEqualToU) {
  const Limits l{std::nullopt, 300.0};
  const auto verdict = [&](double y) {
    return decide(y, 88.0, 2.0, l, DecisionRule::guarded_acceptance).verdict;
  };
  EXPECT_EQ(verdict(212.0), Verdict::pass);
  EXPECT_EQ(verdict(212.5), Verdict::conditional_pass);
  EXPECT_EQ(verdict(300.0), Verdict::conditional_pass);
  EXPECT_EQ(verdict(300.5), Verdict::conditional_fail);
  EXPECT_EQ(verdict(388.0), Verdict::conditional_fail);
  EXPECT_EQ(verdict(388.5), Verdict::fail);
  EXPECT_EQ(to_string(Verdict::conditional_pass), "conditional_pass");
  EXPECT_EQ(to_string(Verdict::conditional_fail), "conditional_fail");
  const Conformity c = decide(250.0, 88.0, 2.0, l, DecisionRule::guarded_acceptance);
  EXPECT_EQ(c.guard_band, 88.0);
  EXPECT_FALSE(c.specific_risk);  // a conditional verdict claims neither
  // At y = T_U − U with k = 2 the specific risk of the pass is 1 − Φ(2) = 0.02275.
  EXPECT_NEAR(*decide(212.0, 88.0, 2.0, l, DecisionRule::guarded_acceptance).specific_risk,
              0.022750, 1e-6);
}

std::string inventory_error(const std::string& text) {
  try {
    parse_inventory(text, "instruments.toml");
  } catch (const Error& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(Inventory, ReadsTheExampleAndMatchesByIdn) {
  const Inventory inv =
      read_inventory(std::string(ACCELCAL_SOURCE_DIR) + "/examples/lab/instruments.toml");
  ASSERT_EQ(inv.instruments.size(), 4u);
  // The firmware field and the case of the reply do not matter; the serial does.
  const InventoryEntry* dmm = inv.find("dmm", "hewlett-packard, 34401A ,0,11-5-2");
  ASSERT_NE(dmm, nullptr);
  EXPECT_EQ(dmm->certificate, "NIM-DCV-2026-0412");
  EXPECT_EQ(dmm->due, "2027-09-30");
  EXPECT_EQ(inv.find("dmm", "HEWLETT-PACKARD,34401A,1,11-5-2"), nullptr);
  ASSERT_NE(inv.find("level", ""), nullptr);
  EXPECT_TRUE(same_instrument("A,B,C,1", "a,b,c,2"));
  EXPECT_FALSE(same_instrument("A,B,C", "A,B,D"));
}

TEST(Inventory, ErrorsNameTheFileLineAndKey) {
  const std::string entry =
      "[[instrument]]\nrole = \"dmm\"\nidentity = \"K,2002,1\"\ncertificate = \"C1\"\n"
      "calibrated_by = \"NIM\"\ndue = 2027-01-31\n";
  EXPECT_EQ(inventory_error(entry), "(accepted)");
  EXPECT_THAT(inventory_error(""), HasSubstr("missing 'instrument'"));
  EXPECT_THAT(inventory_error(entry + entry), HasSubstr("listed twice, also at line 1"));
  std::string quoted = entry;
  quoted.replace(quoted.find("2027-01-31"), 10, "\"31.01.2027\"");
  EXPECT_THAT(inventory_error(quoted), HasSubstr("instruments.toml:6"));
  EXPECT_THAT(inventory_error(quoted), HasSubstr("'due' must be a date"));
  EXPECT_THAT(inventory_error(entry + "serial = \"x\"\n"), HasSubstr("unknown key 'serial'"));
  std::string no_certificate = entry;
  no_certificate.replace(no_certificate.find("certificate = \"C1\"\n"), 19, "");
  EXPECT_THAT(inventory_error(no_certificate), HasSubstr("missing 'certificate'"));
}

// An entry's calibration from its certificate's DCC (tests/reference/dcc/dmm-calibration.xml,
// made by hand): number, laboratory and recalibration date read from it, and refused for a
// DMM of another serial.
TEST(Inventory, CalibrationFromTheInstrumentsDcc) {
  const std::string dcc =
      std::string(ACCELCAL_SOURCE_DIR) + "/tests/reference/dcc/dmm-calibration.xml";
  const std::string entry =
      "[[instrument]]\nrole = \"dmm\"\nidentity = \"HEWLETT-PACKARD,34401A,0\"\n"
      "dcc = \"" +
      dcc + "\"\n";
  const Inventory inv = parse_inventory(entry, "instruments.toml");
  ASSERT_EQ(inv.instruments.size(), 1u);
  EXPECT_EQ(inv.instruments[0].certificate, "NIM-DCV-2026-0412");
  EXPECT_EQ(inv.instruments[0].calibrated_by, "Example National Metrology Institute");
  EXPECT_EQ(inv.instruments[0].due, "2027-09-30");  // its basic_recalibration statement
  EXPECT_EQ(inv.instruments[0].dcc_sha256.size(), 64u);
  EXPECT_EQ(parse_inventory(entry + "due = 2027-03-31\n", "i.toml").instruments[0].due,
            "2027-03-31");  // the lab's own interval over the DCC's
  std::string other = entry;
  other.replace(other.find(",0\""), 3, ",7\"");
  EXPECT_THAT(inventory_error(other), HasSubstr("not of 'HEWLETT-PACKARD,34401A,7'"));
  EXPECT_THAT(inventory_error(entry + "certificate = \"X\"\n"),
              HasSubstr("read from the instrument's DCC"));
  std::string missing = entry;
  missing.replace(missing.find("dmm-calibration.xml"), 19, "no-such.xml");
  EXPECT_THAT(inventory_error(missing), HasSubstr("its DCC cannot be used"));
}

TEST(Labels, EveryLanguageHasEveryLabel) {
  const auto languages = label_languages();
  ASSERT_EQ(languages, (std::vector<std::string>{"en", "zh"}));
  for (const auto& lang : languages) {
    EXPECT_TRUE(missing_labels(lang).empty()) << lang << " lacks " << missing_labels(lang)[0];
  }
  EXPECT_EQ(label("zh", "title"), "校准证书");
  EXPECT_EQ(label("zh", "signatories.approved by"), "批准人");
  EXPECT_EQ(label("en", "roles.dmm"), "digital multimeter");
  EXPECT_FALSE(has_labels("fr"));
  EXPECT_THROW(label("fr", "title"), Error);
  EXPECT_THROW(label("en", "no such label"), Error);
  EXPECT_FALSE(missing_labels("fr").empty());
}

}  // namespace
}  // namespace accelcal::certificate
