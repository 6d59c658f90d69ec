// The Digital Calibration Certificate (issue 25): written from a certificate's document, valid
// against PTB's schemas, its coefficients in SI beside their printed units, and read back.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "accelcal/certificate/content_json.hpp"
#include "accelcal/certificate/dcc.hpp"
#include "accelcal/certificate/dcc_json.hpp"
#include "accelcal/certificate/issue.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/core/file.hpp"

namespace accelcal::certificate {
namespace {

using ::testing::HasSubstr;

// A certificate's document as content.cpp writes it (docs/certificate.md), made up: K1 at a
// set point of 70 °C with a conditional verdict, K0, K2 and δo at room temperature.
Json document_of_test() {
  return Json::parse(R"json({
    "certificate": {"number": "T-0002", "replaces": "T-0001", "replaces_sha256": "ab12",
                    "issued_utc": "2026-12-22T10:00:00.000Z", "language": "en",
                    "decision_rule": "guarded"},
    "lab": {"id": "t", "name": "Test Lab", "address": "1 Road", "country": "CN", "city": "X",
            "email": "t@lab.example", "accreditation_body": "", "accreditation_number": "",
            "logo": "", "signatories": [{"name": "A", "role": "calibrated by"},
                                        {"name": "B", "role": "approved by"}]},
    "customer": null,
    "item": {"manufacturer": "", "model": "QA", "serial": "7", "description": ""},
    "calibration": {"run_id": 3, "from_utc": "2026-12-21T09:00:00Z",
                    "to_utc": "2026-12-21T11:00:00Z", "method": "tumble", "plan": "p.toml",
                    "software": "accelcal 0.1.0 (commit 0)", "next_calibration_utc": null,
                    "next_calibration_basis": null},
    "environment": {"temperature_min_C": null, "temperature_max_C": null,
                    "temperature_mean_C": null, "readings_with_temperature": 0},
    "results": [
      {"quantity": "K1", "symbol": "K1", "unit": "mA/g", "temperature_C": 70.0, "runs": 4,
       "value": 0.2, "expanded_uncertainty": 2e-5, "coverage_factor": 2.0,
       "coverage_probability": 0.95, "stated_value": "0.20000", "stated_uncertainty": "0.00002",
       "conformity": {"lower": 0.19999, "upper": 0.3, "guard_band": 2e-5,
                      "verdict": "conditional", "conformance_probability": 0.84,
                      "specific_risk": null}},
      {"quantity": "K0", "symbol": "K0", "unit": "µg", "temperature_C": null, "runs": 4,
       "value": 100.0, "expanded_uncertainty": 10.0, "coverage_factor": 2.0,
       "coverage_probability": 0.95, "stated_value": "100", "stated_uncertainty": "10",
       "conformity": null},
      {"quantity": "K2", "symbol": "K2", "unit": "µg/g²", "temperature_C": null, "runs": 4,
       "value": 10.0, "expanded_uncertainty": 1.0, "coverage_factor": 2.0,
       "coverage_probability": 0.95, "stated_value": "10", "stated_uncertainty": "1",
       "conformity": null},
      {"quantity": "delta_o", "symbol": "δo", "unit": "µrad", "temperature_C": null, "runs": 4,
       "value": 100.0, "expanded_uncertainty": 5.0, "coverage_factor": 2.0,
       "coverage_probability": 0.95, "stated_value": "100", "stated_uncertainty": "5",
       "conformity": null}],
    "instruments": [{"role": "dmm", "identity": "HP,34401A,0", "certificate": "C-1",
                     "calibrated_by": "NMI", "due": "2027-01-01", "overdue": false,
                     "certificate_sha256": "cd34"}]
  })json");
}

const DccQuantity& quantity(const Dcc& d, const std::string& ref_type) {
  for (const auto& q : d.quantities)
    if (q.ref_type == ref_type) return q;
  throw std::runtime_error("no quantity " + ref_type);
}

TEST(Dcc, WrittenValidAndReadBackWithItsSiForms) {
  const std::string xml = dcc_xml(document_of_test(), "<html>page</html>");
  const Dcc d = read_dcc(xml, "t.xml");  // validated on reading
  EXPECT_EQ(d.number, "T-0002");
  EXPECT_EQ(d.replaces, "T-0001");  // an amendment names what it replaces (previousReport)
  EXPECT_EQ(d.replaces_sha256, "ab12");
  EXPECT_EQ(d.languages, (std::vector<std::string>{"en", "zh"}));
  EXPECT_EQ(d.embedded, "<html>page</html>");
  // The SI forms, g being g_n = 9.80665 m/s² exactly ([SI2019]): 0.2 mA/g is
  // 0.2e-3 / 9.80665 A s²/m; 100 µg is 100e-6 × 9.80665 m/s²; 10 µg/g² is 10e-6 / 9.80665
  // s²/m; 100 µrad is 1e-4 rad. The printed unit's value is the document's, bit for bit.
  const DccQuantity& k1 = quantity(d, "accelcal_K1");
  ASSERT_EQ(k1.values.size(), 2u);
  EXPECT_EQ(k1.values[0].unit, "\\ampere\\second\\tothe{2}\\metre\\tothe{-1}");
  EXPECT_NEAR(k1.values[0].value, 0.2e-3 / 9.80665, 1e-15 * 2.04e-5);
  EXPECT_NEAR(*k1.values[0].expanded_uncertainty, 2e-8 / 9.80665, 1e-15 * 2.04e-9);
  EXPECT_EQ(k1.values[1].unit, "|mA/g");
  EXPECT_EQ(k1.values[1].value, 0.2);
  EXPECT_EQ(*k1.values[1].coverage_factor, 2.0);
  EXPECT_EQ(*k1.values[1].coverage_probability, 0.95);
  const DccQuantity& k0 = quantity(d, "accelcal_K0");
  EXPECT_EQ(k0.values[0].unit, "\\metre\\second\\tothe{-2}");
  EXPECT_NEAR(k0.values[0].value, 100e-6 * 9.80665, 1e-15 * 1e-3);
  const DccQuantity& k2 = quantity(d, "accelcal_K2");
  EXPECT_EQ(k2.values[0].unit, "\\second\\tothe{2}\\metre\\tothe{-1}");
  EXPECT_NEAR(k2.values[0].value, 10e-6 / 9.80665, 1e-15 * 1e-6);
  const DccQuantity& delta = quantity(d, "accelcal_delta_o");
  EXPECT_EQ(delta.values[0].unit, "\\radian");
  EXPECT_NEAR(delta.values[0].value, 1e-4, 1e-19);
  EXPECT_EQ(delta.values[1].unit, "\\micro\\radian");
  // Both languages in every text, the results in two groups (70 °C and room).
  EXPECT_THAT(xml, HasSubstr("<dcc:content lang=\"zh\">标度因数 K1</dcc:content>"));
  EXPECT_THAT(xml, HasSubstr("set point 70 °C"));
  // A conditional verdict inside the limits is DCC's conditionalPass ([DCC312]).
  EXPECT_THAT(xml, HasSubstr("<dcc:conformity>conditionalPass</dcc:conformity>"));
  // The inventory's DCC of the DMM's certificate, by its hash.
  EXPECT_THAT(xml, HasSubstr("<dcc:value>cd34</dcc:value>"));
  // The same document gives the same bytes (what verify_dcc relies on).
  EXPECT_EQ(dcc_xml(document_of_test(), "<html>page</html>"), xml);
}

// A stored certificate's DCC written again is the one issued, or refused: never other bytes
// handed out as "the file issued".
TEST(Dcc, WrittenAgainOnlyAsIssued) {
  store::Certificate c;
  c.number = "T-0002";
  c.document = document_of_test().dump();
  c.sha256 = file::sha256_hex(render_html(document_of_test()));  // the page's, as issued
  EXPECT_THROW(dcc_of(c), Error);                                // issued without one
  const std::string issued = dcc_xml(document_of_test(), page_of(c));
  c.dcc_sha256 = file::sha256_hex(issued);
  EXPECT_EQ(dcc_of(c), issued);
  c.dcc_sha256 = file::sha256_hex(issued + " ");
  try {
    dcc_of(c);
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("is not the one issued"));
  }
}

TEST(Dcc, ALabWithoutCountryIsSaidSo) {
  Json d = document_of_test();
  d["lab"]["country"] = "";
  try {
    dcc_xml(d, "");
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("[lab] country"));
  }
}

TEST(Dcc, RefusesWhatTheSchemaRefusesWithItsMessage) {
  std::string xml = dcc_xml(document_of_test(), "");
  const auto at = xml.find("<dcc:uniqueIdentifier>");
  xml.replace(at, std::string("<dcc:uniqueIdentifier>").size(), "<dcc:uniqueId>");
  const auto close = xml.find("</dcc:uniqueIdentifier>");
  xml.replace(close, std::string("</dcc:uniqueIdentifier>").size(), "</dcc:uniqueId>");
  try {
    read_dcc(xml, "changed.xml");
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("changed.xml:"));
    EXPECT_THAT(e.what(), HasSubstr("uniqueId"));  // libxml2's own message names the element
    EXPECT_THAT(e.what(), HasSubstr("not a valid DCC 3.1.2 document"));
  }
  EXPECT_THROW(read_dcc("<dcc:digitalCalibrationCertificate", "cut.xml"), Error);
  EXPECT_THROW(read_dcc("", "empty.xml"), Error);
}

}  // namespace
}  // namespace accelcal::certificate
