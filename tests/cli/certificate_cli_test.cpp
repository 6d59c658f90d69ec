// Certificates of stored runs (issue 18): issued under the example lab from the example
// campaign on the simulated station, numbered by the database, amended, verified.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "certificate_chain.hpp"
#include "postgresql_db.hpp"
#include "run_command.hpp"
#include "sim_station.hpp"

namespace accelcal::testing {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kLab = source_path("examples/lab/lab.toml");

TEST(CliCertificate, IssuedAmendedAndVerified) {
  const std::string db = campaign_database("certificate.db");
  const std::string year =
      nlohmann::json::parse(
          run_accelcal({"db", "show", "1", "--db", db, "--json"}).out)["started_utc"]
          .get<std::string>()
          .substr(0, 4);
  const std::string first_number = "ACC-" + year + "-0001";
  const std::string page = temp_path("certificate-1.html");
  fs::remove(page);
  const auto issued = run_accelcal(
      {"certificate", "issue", "--run", "1", "--db", db, "--lab", kLab, "--html", page, "--json"});
  ASSERT_EQ(issued.status, 0) << issued.err;
  const auto record = nlohmann::json::parse(issued.out);
  EXPECT_EQ(record["number"], first_number);
  EXPECT_TRUE(record["replaces"].is_null());
  const std::string html = read_file(page);
  // What ISO/IEC 17025 §7.8 asks a certificate to show, from the lab profile, the plan's
  // [item] and [customer], the stored run and its analysis.
  for (const std::string& text :
       {first_number, std::string("Example Inertial Sensor Calibration Laboratory"),
        std::string("Example Navigation Systems Ltd."),
        std::string("QA-2000 (quartz-flexure servo accelerometer)"), std::string("Li Ming"),
        std::string("approved by"), std::string("Zhang Wei"), std::string("CNAS L00000"),
        std::string("counter(page) \" of \" counter(pages)"), std::string("mA/g"),
        std::string("Temperature at the unit"), std::string("The results relate only to")}) {
    EXPECT_THAT(html, HasSubstr(text)) << text;
  }
  // K1 with its U and k, rounded together (JCGM 100 7.2.6).
  const auto shown = nlohmann::json::parse(
      run_accelcal({"certificate", "show", first_number, "--db", db, "--json"}).out);
  const auto& k1 = shown["document"]["results"][0];
  EXPECT_EQ(k1["quantity"], "K1");
  EXPECT_THAT(html, HasSubstr(k1["stated_value"].get<std::string>() + " mA/g"));
  EXPECT_THAT(html, HasSubstr(k1["stated_uncertainty"].get<std::string>() + " mA/g"));
  // 0.199835 mA/g: the simulated unit's true K1 (examples/station/simulated-001.toml); the mean
  // of two runs lies within its U of it (3 U leaves room for the chance of a 95 % interval).
  EXPECT_NEAR(k1["value"].get<double>(), 0.199835, 3 * k1["expanded_uncertainty"].get<double>());
  // No path of this machine on the certificate: the plan by its file name only.
  EXPECT_THAT(html, ::testing::Not(HasSubstr(fs::path(db).parent_path().string())));

  // Intact as issued; one digit of K1 changed is found, with or without the database.
  EXPECT_EQ(run_accelcal({"certificate", "verify", page}).status, 0);
  EXPECT_EQ(run_accelcal({"certificate", "verify", page, "--db", db}).status, 0);
  std::string changed = html;
  const std::string value = k1["stated_value"].get<std::string>();
  const auto at = changed.find(value + " mA/g");
  ASSERT_NE(at, std::string::npos);
  char& digit = changed[at + value.size() - 1];
  digit = digit == '9' ? '8' : static_cast<char>(digit + 1);
  const std::string tampered = temp_path("certificate-tampered.html");
  std::ofstream(tampered, std::ios::binary) << changed;
  const auto bad = run_accelcal({"certificate", "verify", tampered});
  EXPECT_EQ(bad.status, 1) << bad.out;
  EXPECT_THAT(bad.out, HasSubstr("NOT intact"));
  // The value changed everywhere, in the embedded document too: the page's SHA-256 is then
  // not the document's, and the stored page's hash differs as well.
  std::string everywhere = html;
  std::string forged = value;
  forged.back() = forged.back() == '9' ? '8' : static_cast<char>(forged.back() + 1);
  replace_all(everywhere, value, forged);
  std::ofstream(tampered, std::ios::binary | std::ios::trunc) << everywhere;
  EXPECT_EQ(run_accelcal({"certificate", "verify", tampered}).status, 1);
  EXPECT_EQ(run_accelcal({"certificate", "verify", tampered, "--db", db}).status, 1);
  // Issued again: an amendment, with the next number, naming the one it replaces.
  const auto again =
      run_accelcal({"certificate", "issue", "--run", "1", "--db", db, "--lab", kLab, "--json"});
  ASSERT_EQ(again.status, 0) << again.err;
  const auto amended = nlohmann::json::parse(again.out);
  EXPECT_EQ(amended["number"], "ACC-" + year + "-0002");
  EXPECT_EQ(amended["replaces"], first_number);
  const auto list =
      nlohmann::json::parse(run_accelcal({"certificate", "list", "--db", db, "--json"}).out);
  ASSERT_EQ(list.size(), 2u);  // both kept
  // Issue 40: the replaced certificate verified as intact with exit 0 against the database that
  // holds its amendment. It is still intact (its file alone cannot tell), but not in force.
  EXPECT_EQ(run_accelcal({"certificate", "verify", page}).status, 0);
  const auto replaced = run_accelcal({"certificate", "verify", page, "--db", db, "--json"});
  EXPECT_EQ(replaced.status, 1) << replaced.out;
  const auto verdict = nlohmann::json::parse(replaced.out);
  EXPECT_TRUE(verdict["intact"].get<bool>());
  EXPECT_FALSE(verdict["in_force"].get<bool>());
  EXPECT_EQ(verdict["replaced_by"], "ACC-" + year + "-0002");
  EXPECT_EQ(verdict["replaced_utc"], amended["issued_utc"]);
  EXPECT_THAT(run_accelcal({"certificate", "verify", page, "--db", db}).out,
              HasSubstr("NOT in force: replaced by ACC-" + year + "-0002, issued "));
  // The stored page is the issued one, byte for byte.
  const std::string again_page = temp_path("certificate-1-again.html");
  fs::remove(again_page);
  ASSERT_EQ(
      run_accelcal({"certificate", "show", first_number, "--db", db, "--html", again_page}).status,
      0);
  EXPECT_EQ(read_file(again_page), html);
}

TEST(CliCertificate, IssuersAtOnceMakeOneChainOnSqlite) {
  EXPECT_EQ(five_issuers_chain_problem(campaign_database("certificates-chain.db"), kLab), "");
}

TEST(CliCertificate, IssuersAtOnceMakeOneChainOnPostgresql) {
  ACCELCAL_NEED_POSTGRESQL();
  const std::string db = fresh_postgresql_database("certificate_chain");
  run_campaign_into(db, "chain-pg");
  EXPECT_EQ(five_issuers_chain_problem(db, kLab), "");
}

// Two processes issuing certificates of one lab at once get different, consecutive numbers.
TEST(CliCertificate, IssuedAtOnceFromTwoProcesses) {
  const std::string db = campaign_database("certificates-at-once.db");
  std::vector<std::unique_ptr<Background>> issuers;
  for (int k = 0; k < 2; ++k) {
    issuers.push_back(
        std::make_unique<Background>(std::vector<std::string>{"certificate", "issue", "--run", "1",
                                                              "--db", db, "--lab", kLab, "--json"},
                                     temp_path("issuer-" + std::to_string(k) + ".log")));
  }
  for (auto& p : issuers) EXPECT_EQ(p->wait(60.0), 0);
  const auto list =
      nlohmann::json::parse(run_accelcal({"certificate", "list", "--db", db, "--json"}).out);
  ASSERT_EQ(list.size(), 2u);
  std::set<std::string> numbers;
  for (const auto& c : list) numbers.insert(c["number"].get<std::string>());
  ASSERT_EQ(numbers.size(), 2u);
  EXPECT_TRUE(numbers.begin()->ends_with("-0001")) << *numbers.begin();
  EXPECT_TRUE(numbers.rbegin()->ends_with("-0002")) << *numbers.rbegin();
}

// The text of a PDF's page `page` (1-based), or of all pages with page 0, with every run of
// white space removed: a table cell's line breaks are the layout's, not the text's.
std::string pdf_text(const std::string& pdf, int page = 0) {
  std::vector<std::string> args;
  if (page > 0) args = {"-f", std::to_string(page), "-l", std::to_string(page)};
  args.insert(args.end(), {pdf, "-"});
  const auto r = run_program("pdftotext", args);
  EXPECT_EQ(r.status, 0) << r.err;
  std::string out;
  for (char c : r.out) {
    if (!std::isspace(static_cast<unsigned char>(c))) out += c;
  }
  return out;
}

std::string squeezed(std::string s) {
  std::erase_if(s, [](char c) { return std::isspace(static_cast<unsigned char>(c)); });
  return s;
}

int pdf_pages(const std::string& pdf) {
  const auto r = run_program("pdfinfo", {pdf});
  EXPECT_EQ(r.status, 0) << r.err;
  const auto at = r.out.find("Pages:");
  return at == std::string::npos ? 0 : std::stoi(r.out.substr(at + 6));
}

// What ISO/IEC 17025 §7.8 asks of the certificate, found in the PDF as Chromium printed it:
// the number and "Page x of y" on every page, the customer, the item, U and k, each
// instrument's certificate and due date, the decision statement and the signatories.
void expect_certificate_pdf(const std::string& pdf, const nlohmann::json& record,
                            const std::string& page_format, const std::vector<std::string>& words) {
  const nlohmann::json& d = record["document"];
  const int pages = pdf_pages(pdf);
  ASSERT_GE(pages, 1);
  const std::string number = d["certificate"]["number"];
  for (int i = 1; i <= pages; ++i) {
    const std::string text = pdf_text(pdf, i);
    EXPECT_NE(text.find(number), std::string::npos) << "no " << number << " on page " << i;
    std::string page = page_format;
    replace_all(page, "{page}", std::to_string(i));
    replace_all(page, "{pages}", std::to_string(pages));
    EXPECT_NE(text.find(squeezed(page)), std::string::npos) << "no '" << page << "' on page " << i;
  }
  // No orphan last page: the closing block (the signatories and the hash) is whole on it.
  const std::string last = pdf_text(pdf, pages);
  for (const auto& s : d["lab"]["signatories"]) {
    EXPECT_NE(last.find(squeezed(s["name"])), std::string::npos) << "not on the last page: " << s;
  }
  const std::string all = pdf_text(pdf);
  std::vector<std::string> expected = words;
  expected.push_back(d["customer"]["name"]);
  expected.push_back(d["item"]["model"]);
  expected.push_back(d["item"]["serial"]);
  for (const auto& r : d["results"]) {
    expected.push_back(r["stated_uncertainty"].get<std::string>() + r["unit"].get<std::string>());
    char k[16];
    std::snprintf(k, sizeof k, "%.2f", r["coverage_factor"].get<double>());
    expected.push_back(k);
  }
  for (const auto& i : d["instruments"]) {
    expected.push_back(i["certificate"]);
    expected.push_back(i["due"]);
  }
  for (const auto& s : d["lab"]["signatories"]) expected.push_back(s["name"]);
  for (const auto& w : expected) {
    EXPECT_NE(all.find(squeezed(w)), std::string::npos) << "not in the PDF's text: " << w;
  }
  // Every font is in the file: the PDF shows the same characters on any machine.
  const auto fonts = run_program("pdffonts", {pdf});
  ASSERT_EQ(fonts.status, 0) << fonts.err;
  std::istringstream lines(fonts.out);
  std::string line;
  int listed = 0;
  for (int n = 0; std::getline(lines, line); ++n) {
    if (n < 2 || line.empty()) continue;  // the heading and its rule
    ++listed;
    EXPECT_THAT(line, ::testing::ContainsRegex(" yes +(yes|no) +(yes|no) ")) << line;
  }
  EXPECT_GT(listed, 0);
}

// Done-when of issue 18: the example campaign under the example lab, as PDF in English and in
// Chinese, read back with poppler's pdftotext, pdfinfo and pdffonts.
TEST(CliCertificate, PdfInEnglishAndChinese) {
  const std::string db = campaign_database("certificate-pdf.db");
  const std::string en = temp_path("certificate-en.pdf");
  const std::string zh = temp_path("certificate-zh.pdf");
  const auto issued = run_accelcal({"certificate", "issue", "--run", "1", "--db", db, "--lab", kLab,
                                    "--pdf", en, "--force", "--json"});
  ASSERT_EQ(issued.status, 0) << issued.err;
  const auto record = nlohmann::json::parse(issued.out);
  ASSERT_EQ(record["pdf"], en);
  const auto shown = nlohmann::json::parse(
      run_accelcal(
          {"certificate", "show", record["number"].get<std::string>(), "--db", db, "--json"})
          .out);
  // The example plan's limits under the lab's simple acceptance: K1 and δo well inside, K0
  // (-238 µg or so, U 88 µg) inside ±300 µg with a specific risk of some per cent.
  expect_certificate_pdf(
      en, shown, "Page {page} of {pages}",
      {"Calibration certificate", "Statement of conformity", "Decision rule: simple acceptance",
       "pass", "calibrated by", "approved by", "Measuring instruments and traceability"});
  // The HTML beside it, and intact.
  const std::string html = record["html"];
  EXPECT_EQ(run_accelcal({"certificate", "verify", html, "--db", db}).status, 0);

  const auto chinese = run_accelcal({"certificate", "issue", "--run", "1", "--db", db, "--lab",
                                     kLab, "--pdf", zh, "--lang", "zh", "--force", "--json"});
  ASSERT_EQ(chinese.status, 0) << chinese.err;
  const auto zh_record = nlohmann::json::parse(chinese.out);
  const auto zh_shown = nlohmann::json::parse(
      run_accelcal(
          {"certificate", "show", zh_record["number"].get<std::string>(), "--db", db, "--json"})
          .out);
  EXPECT_EQ(zh_shown["document"]["certificate"]["language"], "zh");
  EXPECT_EQ(zh_shown["document"]["certificate"]["replaces"], record["number"]);
  expect_certificate_pdf(
      zh, zh_shown, "第 {page} 页，共 {pages} 页",
      {"校准证书", "证书编号", "校准依据", "校准环境条件", "校准结果", "测量不确定度", "符合性声明",
       "判定规则：简单接受", "合格", "校准所依据的计量标准/主要测量设备", "校准员", "核验员",
       "批准人", "本证书替代证书"});
}

// A copy of the example inventory with one entry's due date changed.
std::string inventory_with_due(const std::string& name, const std::string& role,
                               const std::string& due) {
  std::string text = read_file(source_path("examples/lab/instruments.toml"));
  const auto at = text.find("role = \"" + role + "\"");
  const auto due_at = text.find("due = ", at);
  text.replace(due_at + 6, 10, due);
  const std::string file = temp_path(name);
  std::ofstream(file, std::ios::trunc) << text;
  return file;
}

// An instrument past its due date at the readings blocks issue (exit 2 naming it and the
// date); --allow-overdue issues, and the certificate says so.
TEST(CliCertificate, OverdueInstrumentBlocksIssue) {
  const std::string db = campaign_database("certificate-overdue.db");
  const std::string inventory =
      inventory_with_due("overdue-instruments.toml", "thermometer", "2020-01-31");
  const auto refused = run_accelcal(
      {"certificate", "issue", "--run", "1", "--db", db, "--lab", kLab, "--inventory", inventory});
  EXPECT_EQ(refused.status, 2);
  EXPECT_THAT(refused.err, HasSubstr("the thermometer 'Pt100 probe on the unit, serial T-42'"));
  EXPECT_THAT(refused.err, HasSubstr("was due for calibration on 2020-01-31"));
  EXPECT_THAT(refused.err, HasSubstr("--allow-overdue"));
  EXPECT_EQ(
      nlohmann::json::parse(run_accelcal({"certificate", "list", "--db", db, "--json"}).out).size(),
      0u);  // nothing numbered, nothing stored
  const std::string page = temp_path("certificate-overdue.html");
  const auto issued =
      run_accelcal({"certificate", "issue", "--run", "1", "--db", db, "--lab", kLab, "--inventory",
                    inventory, "--allow-overdue", "--html", page, "--force"});
  ASSERT_EQ(issued.status, 0) << issued.err;
  const std::string html = read_file(page);
  EXPECT_THAT(html, HasSubstr("past its calibration due date (2020-01-31)"));
  EXPECT_THAT(html, HasSubstr("2020-01-31 (overdue)"));
  // An instrument of the run missing from the inventory: refused, naming its role.
  std::string text = read_file(source_path("examples/lab/instruments.toml"));
  text.resize(text.find("[[instrument]]\nrole = \"thermometer\""));
  const std::string partial = temp_path("partial-instruments.toml");
  std::ofstream(partial, std::ios::trunc) << text;
  const auto missing = run_accelcal(
      {"certificate", "issue", "--run", "1", "--db", db, "--lab", kLab, "--inventory", partial});
  EXPECT_EQ(missing.status, 2);
  EXPECT_THAT(missing.err, HasSubstr("no [[instrument]] with role = \"thermometer\""));
}

// The item and the customer from the command line over the plan's; the guarded rule from the
// command line over the lab's, with K0 near its limit stated as conditional. A serial that is
// not the measured unit's is refused unless its correction is stated (issue 39: it certified a
// unit that was not measured), and the certificate then shows the correction as a deviation.
TEST(CliCertificate, ItemCustomerAndRuleFromTheCommandLine) {
  const std::string db = campaign_database("certificate-options.db");
  const std::string page = temp_path("certificate-options.html");
  const auto refused = run_accelcal(
      {"certificate", "issue", "--run", "1", "--db", db, "--lab", kLab, "--serial", "SN-0815"});
  EXPECT_EQ(refused.status, 2);
  EXPECT_THAT(refused.err, HasSubstr("--serial SN-0815 is not the unit measured in run 1 "
                                     "(serial 001, the plan's [item])"));
  EXPECT_THAT(refused.err, HasSubstr("--serial-correction"));
  EXPECT_EQ(run_accelcal({"certificate", "list", "--db", db, "--json"}).out, "[]\n");
  const auto issued = run_accelcal({"certificate",
                                    "issue",
                                    "--run",
                                    "1",
                                    "--db",
                                    db,
                                    "--lab",
                                    kLab,
                                    "--serial",
                                    "SN-0815",
                                    "--serial-correction",
                                    "label misread at receipt",
                                    "--customer",
                                    "Other Instruments Co.",
                                    "--customer-address",
                                    "3 Other Street",
                                    "--decision-rule",
                                    "guarded",
                                    "--html",
                                    page,
                                    "--force",
                                    "--json"});
  ASSERT_EQ(issued.status, 0) << issued.err;
  const auto shown = nlohmann::json::parse(
      run_accelcal({"certificate", "show", "--run", "1", "--db", db, "--json"}).out)["document"];
  EXPECT_EQ(shown["item"]["serial"], "SN-0815");
  EXPECT_EQ(shown["item"]["manufacturer"], "Example Sensors");  // the plan's, kept
  EXPECT_EQ(shown["customer"]["name"], "Other Instruments Co.");
  EXPECT_EQ(shown["certificate"]["decision_rule"], "guarded");
  const std::string html = read_file(page);
  EXPECT_THAT(html, HasSubstr("SN-0815"));
  EXPECT_THAT(html, HasSubstr("Deviations from the record"));
  EXPECT_THAT(html, HasSubstr("serial number SN-0815 stated instead of 001 as recorded: label "
                              "misread at receipt"));
  EXPECT_EQ(shown["deviations"].size(), 1u);
  EXPECT_THAT(html, HasSubstr("Other Instruments Co., 3 Other Street"));
  EXPECT_THAT(html, HasSubstr("guarded acceptance with guard band w = U, a non-binary "
                              "statement (ILAC-G8:09/2019 §4.2.3)"));
  for (const auto& r : shown["results"]) {
    if (r["conformity"].is_null()) continue;
    const double y = r["value"], U = r["expanded_uncertainty"];
    const double lower = r["conformity"]["lower"], upper = r["conformity"]["upper"];
    const bool inside = y >= lower && y <= upper;
    const std::string expected = (y >= lower + U && y <= upper - U) ? "pass"
                                 : (y >= lower - U && y <= upper + U)
                                     ? (inside ? "conditional_pass" : "conditional_fail")
                                     : "fail";
    EXPECT_EQ(r["conformity"]["verdict"], expected) << r["quantity"];
  }
}

// Without Chromium the certificate is still issued and its HTML written; the command says so
// and exits 1.
TEST(CliCertificate, PdfWithoutChromiumSaysSo) {
  const std::string db = campaign_database("certificate-no-chromium.db");
  const std::string pdf = temp_path("no-chromium.pdf");
  fs::remove(pdf);
  ::setenv("ACCELCAL_CHROMIUM", "/nonexistent/chromium", 1);
  const auto r = run_accelcal(
      {"certificate", "issue", "--run", "1", "--db", db, "--lab", kLab, "--pdf", pdf, "--force"});
  ::unsetenv("ACCELCAL_CHROMIUM");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr("Chromium was not found"));
  EXPECT_THAT(r.err, HasSubstr("its HTML is in"));
  EXPECT_FALSE(fs::exists(pdf));
  const std::string html = fs::path(pdf).replace_extension(".html").string();
  EXPECT_EQ(run_accelcal({"certificate", "verify", html, "--db", db}).status, 0);
}

TEST(CliCertificate, RefusesWhatItCannotIssue) {
  const std::string db = campaign_database("certificate-refused.db");
  const auto no_run =
      run_accelcal({"certificate", "issue", "--run", "9", "--db", db, "--lab", kLab});
  EXPECT_EQ(no_run.status, 2);
  EXPECT_THAT(no_run.err, HasSubstr("run 9"));
  const std::string bad_lab = temp_path("bad-lab.toml");
  std::ofstream(bad_lab) << "[lab]\nid = \"x\"\nname = \"n\"\naddress = \"a\"\n";
  const auto lab =
      run_accelcal({"certificate", "issue", "--run", "1", "--db", db, "--lab", bad_lab});
  EXPECT_EQ(lab.status, 2);
  EXPECT_THAT(lab.err, HasSubstr("signatory"));
  EXPECT_EQ(run_accelcal({"certificate", "verify", kLab}).status, 1);  // not a certificate
  const auto unknown = run_accelcal({"certificate", "show", "ACC-1999-0001", "--db", db});
  EXPECT_EQ(unknown.status, 2);
  EXPECT_THAT(unknown.err, HasSubstr("no certificate ACC-1999-0001"));
}

// Issue 39: outputs that name one file (--html X --dcc X, --pdf y.pdf --html y.pdf, --pdf z.html
// whose HTML beside it is z.html) overwrote each other after the certificate was numbered; they
// are refused before, and no number is used.
TEST(CliCertificate, OutputsThatCollideAreRefusedBeforeNumbering) {
  const std::string db = campaign_database("collide.db");
  const std::string x = temp_path("x.html"), y = temp_path("y.pdf"), z = temp_path("z.html");
  const std::vector<std::vector<std::string>> outputs{
      {"--html", x, "--dcc", x}, {"--pdf", y, "--html", y}, {"--pdf", z}};
  for (const auto& o : outputs) {
    std::vector<std::string> args{"certificate", "issue", "--run", "1", "--db", db, "--lab", kLab};
    args.insert(args.end(), o.begin(), o.end());
    const auto r = run_accelcal(args);
    EXPECT_EQ(r.status, 2) << o[0] << " " << o[1];
    EXPECT_THAT(r.err, HasSubstr("name the same file: give each output a file of its own"));
  }
  EXPECT_EQ(run_accelcal({"certificate", "list", "--db", db, "--json"}).out, "[]\n");
  // A page that cannot be written (its directory is missing) used the number up; now the
  // files are written before the number is committed, and the next issue takes it.
  const auto missing = run_accelcal({"certificate", "issue", "--run", "1", "--db", db, "--lab",
                                     kLab, "--html", temp_path("no-such-dir") + "/c.html"});
  EXPECT_EQ(missing.status, 2);
  EXPECT_THAT(missing.err, HasSubstr("cannot write the file"));
  EXPECT_EQ(run_accelcal({"certificate", "list", "--db", db, "--json"}).out, "[]\n");
  const auto issued = run_accelcal({"certificate", "issue", "--run", "1", "--db", db, "--lab", kLab,
                                    "--html", temp_path("c.html"), "--json"});
  ASSERT_EQ(issued.status, 0) << issued.err;
  EXPECT_TRUE(json_of(issued)["number"].get<std::string>().ends_with("-0001"));
  // A backup named as the database's write-ahead log or shared memory would become them.
  for (const char* suffix : {"-wal", "-shm"}) {
    const auto b = run_accelcal({"db", "backup", db + suffix, "--db", db});
    EXPECT_EQ(b.status, 2) << suffix;
    EXPECT_THAT(b.err, HasSubstr("is part of an input of this command")) << suffix;
  }
}

// Issue 39: a SIGTERM while Chromium printed left the .pdf.part and the browser's temporary
// profile (2.3 MB) behind; the print is now stopped, both removed, and the signal then ends the
// program as it would have.
TEST(CliCertificate, ASignalWhilePrintingLeavesNoPartOrProfile) {
  const std::string db = campaign_database("signal-pdf.db");
  const fs::path tmp = temp_path("tmp-for-chromium");
  fs::create_directories(tmp);
  const std::string pdf = temp_path("signal.pdf");
  ::setenv("TMPDIR", tmp.c_str(), 1);
  Background issuer({"certificate", "issue", "--run", "1", "--db", db, "--lab", kLab, "--pdf", pdf},
                    temp_path("signal-pdf.log"));
  ::unsetenv("TMPDIR");
  bool printing = false;
  for (int i = 0; i < 400 && !printing; ++i) {
    for (const auto& e : fs::directory_iterator(tmp)) {
      printing = printing || e.path().filename().string().starts_with("accelcal-chromium-");
    }
    if (!printing) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  ASSERT_TRUE(printing) << read_file(temp_path("signal-pdf.log"));
  ::kill(issuer.pid(), SIGTERM);
  const int status = issuer.wait(30.0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  EXPECT_TRUE(fs::is_empty(tmp)) << fs::directory_iterator(tmp)->path();
  EXPECT_FALSE(fs::exists(pdf + ".part"));
  EXPECT_FALSE(fs::exists(pdf));
}

}  // namespace
}  // namespace accelcal::testing
