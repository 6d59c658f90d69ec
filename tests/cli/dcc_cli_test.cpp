// The Digital Calibration Certificate of an issued certificate (issue 25): written with the
// certificate of the example campaign, valid against PTB's schema (checked with xmllint too),
// the same numbers as the certificate, one DCC for English and Chinese, registered and verified,
// an amendment naming what it replaces; `dcc read` of ours, of one made by hand, and refusals.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "accelcal/core/file.hpp"
#include "run_command.hpp"
#include "sim_station.hpp"

namespace accelcal::testing {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kLab = source_path("examples/lab/lab.toml");
const std::string kSchema = source_path("src/certificate/dcc-schema/dcc-3.1.2.xsd");
const std::string kHandMade = source_path("tests/reference/dcc/dmm-calibration.xml");

// The example inventory with the DMM's calibration taken from its certificate's DCC.
std::string inventory_with_dmm_dcc() {
  std::string text = read_file(source_path("examples/lab/instruments.toml"));
  replace_all(text,
              "certificate = \"NIM-DCV-2026-0412\"\ncalibrated_by = \"Example National Metrology "
              "Institute\"\ndue = 2027-09-30",
              "dcc = \"" + kHandMade + "\"");
  const std::string file = temp_path("instruments-with-dcc.toml");
  std::ofstream(file) << text;
  return file;
}

nlohmann::json dcc_read(const std::string& file) {
  const auto r = run_accelcal({"dcc", "read", file, "--json"});
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

const nlohmann::json& result_of(const nlohmann::json& dcc, const std::string& quantity) {
  for (const auto& q : dcc["results"])
    if (q["ref_type"] == "accelcal_" + quantity) return q;
  throw std::runtime_error("no " + quantity + " in the DCC");
}

// A value to the decimal places of the printed text (JCGM 100 7.2.6 as the page rounds).
std::string as_printed(double v, const std::string& printed) {
  const auto dot = printed.find('.');
  const int places = dot == std::string::npos ? 0 : static_cast<int>(printed.size() - dot - 1);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", places, v);
  return buf;
}

// A double as the DCC writes it: the shortest text that reads back to it.
std::string fmt_value(double v) {
  char buf[64];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  return std::string(buf, end);
}

std::string between(const std::string& s, const std::string& open, const std::string& close) {
  const auto a = s.find(open);
  const auto b = s.find(close, a);
  return a == std::string::npos || b == std::string::npos ? std::string() : s.substr(a, b - a);
}

TEST(CliDcc, IssuedWithTheCertificateValidAndTheSameNumbers) {
  const std::string db = campaign_database("dcc.db");
  const std::string page = temp_path("dcc-1.html");
  const std::string dcc = temp_path("dcc-1.xml");
  const auto issued =
      run_accelcal({"certificate", "issue", "--run", "1", "--db", db, "--lab", kLab, "--inventory",
                    inventory_with_dmm_dcc(), "--html", page, "--dcc", dcc, "--force", "--json"});
  ASSERT_EQ(issued.status, 0) << issued.err;
  const auto record = nlohmann::json::parse(issued.out);
  const std::string xml = read_file(dcc);
  EXPECT_EQ(record["dcc_sha256"], file::sha256_hex(xml));  // registered with the certificate
  // Valid by xmllint against the DCC 3.1.2 schema, independently of the library's check.
  const auto lint = run_program("xmllint", {"--noout", "--schema", kSchema, dcc});
  EXPECT_EQ(lint.status, 0) << lint.err;
  // Every coefficient: the printed unit's value and U equal the JSON document's to full
  // precision, and rounded as the page prints them, the page's digits.
  const auto shown = nlohmann::json::parse(
      run_accelcal({"certificate", "show", record["number"], "--db", db, "--json"}).out);
  const nlohmann::json& doc = shown["document"];
  const nlohmann::json read = dcc_read(dcc);
  EXPECT_EQ(read["number"], record["number"]);
  ASSERT_EQ(doc["results"].size(), 4u);  // K1, K0, K2, δo
  for (const auto& r : doc["results"]) {
    const auto& values = result_of(read, r["quantity"])["values"];
    ASSERT_EQ(values.size(), 2u) << r;  // the SI form, then as printed
    const auto& printed = values[1];
    EXPECT_EQ(printed["value"].get<double>(), r["value"].get<double>()) << r["quantity"];
    EXPECT_EQ(printed["expanded_uncertainty"].get<double>(),
              r["expanded_uncertainty"].get<double>());
    EXPECT_EQ(printed["coverage_factor"].get<double>(), r["coverage_factor"].get<double>());
    EXPECT_EQ(printed["coverage_probability"].get<double>(), 0.95);
    EXPECT_EQ(as_printed(printed["value"], r["stated_value"]), r["stated_value"]);
    EXPECT_EQ(as_printed(printed["expanded_uncertainty"], r["stated_uncertainty"]),
              r["stated_uncertainty"]);
    EXPECT_THAT(read_file(page), HasSubstr(r["stated_value"].get<std::string>()));
  }
  // K1 in SI: mA/g to A s²/m is 1e-3 / g_n, g_n = 9.80665 m/s² exactly.
  const auto& k1 = result_of(read, "K1")["values"];
  EXPECT_EQ(k1[0]["unit"], "\\ampere\\second\\tothe{2}\\metre\\tothe{-1}");
  EXPECT_NEAR(k1[0]["value"].get<double>(),
              doc["results"][0]["value"].get<double>() * 1e-3 / 9.80665, 1e-15 * 2.1e-5);
  // The DMM's calibration came from its DCC: number, laboratory, recalibration date, hash.
  const auto& dmm = doc["instruments"][0];
  EXPECT_EQ(dmm["certificate"], "NIM-DCV-2026-0412");
  EXPECT_EQ(dmm["calibrated_by"], "Example National Metrology Institute");
  EXPECT_EQ(dmm["due"], "2027-09-30");
  EXPECT_EQ(dmm["certificate_sha256"], file::sha256_hex(read_file(kHandMade)));
  EXPECT_THAT(xml, HasSubstr(dmm["certificate_sha256"].get<std::string>()));

  // Verified with and without the database; written again by show, byte for byte.
  EXPECT_EQ(run_accelcal({"certificate", "verify", dcc, "--db", db}).status, 0);
  EXPECT_EQ(run_accelcal({"certificate", "verify", dcc}).status, 0);
  const std::string again = temp_path("dcc-1-again.xml");
  ASSERT_EQ(
      run_accelcal({"certificate", "show", record["number"], "--db", db, "--dcc", again, "--force"})
          .status,
      0);
  EXPECT_EQ(read_file(again), xml);
  // One digit of K1's value changed in the DCC: found.
  std::string changed = xml;
  const std::string value = fmt_value(doc["results"][0]["value"].get<double>());
  const auto at = changed.find("<si:value>" + value + "</si:value>");
  ASSERT_NE(at, std::string::npos) << value;
  char& digit = changed[at + 10 + value.size() - 1];
  digit = digit == '9' ? '8' : static_cast<char>(digit + 1);
  const std::string tampered = temp_path("dcc-tampered.xml");
  std::ofstream(tampered, std::ios::binary) << changed;
  const auto bad = run_accelcal({"certificate", "verify", tampered});
  EXPECT_EQ(bad.status, 1) << bad.out;
  EXPECT_THAT(bad.out, HasSubstr("changed after issue"));

  // Issued again in Chinese: an amendment whose DCC names the replaced certificate, in both
  // languages like the first, with the same measurement results.
  const std::string dcc_zh = temp_path("dcc-2.xml");
  const auto amended = run_accelcal({"certificate", "issue", "--run", "1", "--db", db, "--lab",
                                     kLab, "--inventory", inventory_with_dmm_dcc(), "--lang", "zh",
                                     "--dcc", dcc_zh, "--force", "--json"});
  ASSERT_EQ(amended.status, 0) << amended.err;
  const nlohmann::json read_zh = dcc_read(dcc_zh);
  EXPECT_EQ(read_zh["replaces"], record["number"]);
  EXPECT_EQ(read_zh["replaces_sha256"], record["sha256"]);
  const std::string xml_zh = read_file(dcc_zh);
  for (const std::string* x : {&xml, &xml_zh}) {
    EXPECT_THAT(*x, HasSubstr("<dcc:usedLangCodeISO639_1>en</dcc:usedLangCodeISO639_1>"));
    EXPECT_THAT(*x, HasSubstr("<dcc:usedLangCodeISO639_1>zh</dcc:usedLangCodeISO639_1>"));
    EXPECT_THAT(*x, HasSubstr("<dcc:content lang=\"zh\">标度因数 K1</dcc:content>"));
    EXPECT_THAT(*x, HasSubstr("<dcc:content lang=\"en\">scale factor K1</dcc:content>"));
  }
  EXPECT_EQ(between(xml, "<dcc:measurementResults>", "</dcc:measurementResults>"),
            between(xml_zh, "<dcc:measurementResults>", "</dcc:measurementResults>"));
  EXPECT_EQ(run_accelcal({"certificate", "verify", dcc_zh, "--db", db}).status, 0);
  // The first certificate's page and DCC, replaced by the amendment: intact, but not in force
  // (issue 40; this said 0, "intact", before).
  for (const std::string* first : {&page, &dcc}) {
    const auto replaced = run_accelcal({"certificate", "verify", *first, "--db", db});
    EXPECT_EQ(replaced.status, 1) << replaced.out;
    EXPECT_THAT(replaced.out,
                HasSubstr("NOT in force: replaced by " +
                          nlohmann::json::parse(amended.out)["number"].get<std::string>()));
  }
  // Issued without --dcc: there is none to write again.
  const auto plain =
      run_accelcal({"certificate", "issue", "--run", "1", "--db", db, "--lab", kLab, "--json"});
  ASSERT_EQ(plain.status, 0) << plain.err;
  const auto none = run_accelcal({"certificate", "show", nlohmann::json::parse(plain.out)["number"],
                                  "--db", db, "--dcc", temp_path("dcc-none.xml"), "--force"});
  EXPECT_EQ(none.status, 2);
  EXPECT_THAT(none.err, HasSubstr("was issued without a DCC"));
}

TEST(CliDcc, ReadsOneMadeByHandAndRefusesAnInvalidOne) {
  const nlohmann::json d = dcc_read(kHandMade);
  EXPECT_EQ(d["number"], "NIM-DCV-2026-0412");
  EXPECT_EQ(d["laboratory"], "Example National Metrology Institute");
  EXPECT_EQ(d["recalibration_date"], "2027-09-30");
  ASSERT_EQ(d["results"].size(), 2u);
  // 1.2 µV ± 0.8 µV (k = 2) as written in the file; the XML list's two values.
  const auto& first = d["results"][0]["values"][0];
  EXPECT_EQ(first["value"].get<double>(), 1.2e-6);
  EXPECT_EQ(first["unit"], "\\volt");
  EXPECT_EQ(first["expanded_uncertainty"].get<double>(), 0.8e-6);
  EXPECT_EQ(first["coverage_factor"].get<double>(), 2.0);
  ASSERT_EQ(d["results"][1]["values"].size(), 2u);
  EXPECT_EQ(d["results"][1]["values"][1]["value"].get<double>(), 4.5e-5);
  EXPECT_EQ(d["results"][1]["values"][1]["expanded_uncertainty"].get<double>(), 2.2e-5);
  // German texts where asked for.
  const auto de = run_accelcal({"dcc", "read", kHandMade, "--lang", "de"});
  EXPECT_THAT(de.out, HasSubstr("Messabweichung im Bereich 100 mV"));
  // Not valid against the schema: refused with the schema's message and the line.
  std::string text = read_file(kHandMade);
  replace_all(text, "<dcc:countryCodeISO3166_1>DE</dcc:countryCodeISO3166_1>",
              "<dcc:countryCodeISO3166_1>Germany</dcc:countryCodeISO3166_1>");
  const std::string invalid = temp_path("dcc-invalid.xml");
  std::ofstream(invalid) << text;
  const auto refused = run_accelcal({"dcc", "read", invalid});
  EXPECT_EQ(refused.status, 2);
  EXPECT_THAT(refused.err, HasSubstr("not a valid DCC 3.1.2 document"));
  EXPECT_THAT(refused.err, HasSubstr("countryCodeISO3166_1"));
  EXPECT_THAT(refused.err, HasSubstr("[A-Z]{2}"));  // libxml2's message quotes the pattern
  EXPECT_THAT(refused.err, HasSubstr("dcc-invalid.xml:"));
  // Not XML at all.
  const std::string not_xml = temp_path("dcc-not-xml.xml");
  std::ofstream(not_xml) << "K1 = 0.2 mA/g\n";
  const auto garbage = run_accelcal({"dcc", "read", not_xml});
  EXPECT_EQ(garbage.status, 2);
  EXPECT_THAT(garbage.err, HasSubstr("not well-formed XML"));
  // A file that is not there.
  EXPECT_EQ(run_accelcal({"dcc", "read", temp_path("no-such.xml")}).status, 2);
}

}  // namespace
}  // namespace accelcal::testing
