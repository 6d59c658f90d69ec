// Outputs never destroy inputs, and the database is never created or changed by a command that
// only reads it: as a user who mistypes a name would meet it.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "accelcal/store/store.hpp"
#include "postgresql_db.hpp"
#include "run_command.hpp"
#include "sim_station.hpp"
#include "small_disk.hpp"

namespace accelcal::testing {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kSn1042 = "examples/long-form/sn1042.csv";
const std::string kPlan = "examples/yu-xiong-2018/plan.toml";

// A database with one imported run (sn1042, three runs of four positions).
std::string imported_database(const std::string& name) {
  const std::string db = temp_path(name);
  const auto r = run_accelcal({"db", "import", source_path(kSn1042), "--db", db});
  EXPECT_EQ(r.status, 0) << r.err;
  return db;
}

// Before, `report 1 --db victim.db --html victim.db` replaced the database with the HTML (exit
// 0). Every output that is one of the command's inputs, by name, by symbolic link or by hard
// link, is refused with exit 2, --force or not, and the input stays as it was.
TEST(CliFiles, OutputsNeverReplaceTheirInputs) {
  const std::string db = imported_database("victim.db");
  const std::string before = read_file(db);
  const std::string link = temp_path("to-victim.html");
  fs::create_symlink(db, link);
  const std::string hard = temp_path("hard-victim.html");
  fs::create_hard_link(db, hard);
  for (const std::string& out : {db, link, hard}) {
    for (const bool force : {false, true}) {
      std::vector<std::string> args{"report",           "1",      "--db", db, "--plan",
                                    source_path(kPlan), "--html", out};
      if (force) args.push_back("--force");
      const auto r = run_accelcal(args);
      EXPECT_EQ(r.status, 2) << out << r.out;
      EXPECT_THAT(r.err, HasSubstr("is an input of this command")) << out;
    }
    const auto e = run_accelcal({"db", "export", "1", "--db", db, "--out", out, "--force"});
    EXPECT_EQ(e.status, 2) << out;
    EXPECT_THAT(e.err, HasSubstr("an output never replaces it"));
  }
  EXPECT_EQ(read_file(db), before);
  EXPECT_EQ(run_accelcal({"db", "list", "--db", db}).status, 0);
  // The data file and the plan of a report from files are inputs too.
  const std::string data = temp_path("data-copy.csv");
  fs::copy_file(source_path(kSn1042), data);
  const auto r = run_accelcal(
      {"report", "--data", data, "--plan", source_path(kPlan), "--html", data, "--force"});
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("data-copy.csv: is an input of this command"));
  EXPECT_EQ(read_file(data), read_file(source_path(kSn1042)));
}

// An existing output is refused unless --force; with it, it is replaced whole, through a file
// of an unpredictable name (nothing is left beside it), and a symbolic link planted at the
// output's name is replaced, not followed.
TEST(CliFiles, ExistingOutputNeedsForce) {
  const std::string db = imported_database("force.db");
  const fs::path dir = temp_path("force-out");
  fs::create_directories(dir);
  const std::string out = (dir / "report.html").string();
  const std::vector<std::string> report{"report",           "1",      "--db", db, "--plan",
                                        source_path(kPlan), "--html", out};
  ASSERT_EQ(run_accelcal(report).status, 0);
  const auto again = run_accelcal(report);
  EXPECT_EQ(again.status, 2);
  EXPECT_THAT(again.err, HasSubstr("report.html: exists already: give --force to replace it"));
  auto forced = report;
  forced.push_back("--force");
  EXPECT_EQ(run_accelcal(forced).status, 0);
  // A link planted at the output's name to a file of someone else's.
  const std::string other = (dir / "other.txt").string();
  std::ofstream(other) << "not mine";
  fs::remove(out);
  fs::create_symlink(other, out);
  EXPECT_EQ(run_accelcal(forced).status, 0);
  EXPECT_EQ(read_file(other), "not mine");
  EXPECT_FALSE(fs::is_symlink(out));
  EXPECT_THAT(read_file(out), HasSubstr("<html"));
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 2);  // report.html and other.txt: no temporary left behind
  // A directory is no file to write.
  const auto to_dir = run_accelcal({"db", "export", "1", "--db", db, "--out", dir.string()});
  EXPECT_EQ(to_dir.status, 2);
  EXPECT_THAT(to_dir.err, HasSubstr("is a directory: name a file to write"));
}

// Before, `db list --db typo.db` created an empty database and listed nothing. A command that
// reads the database refuses a name that does not exist, with exit 2, and creates nothing.
TEST(CliFiles, ReadingCommandsCreateNoDatabase) {
  const std::string typo = temp_path("typo.db");
  const std::vector<std::vector<std::string>> commands{
      {"db", "list", "--db", typo},
      {"db", "show", "1", "--db", typo},
      {"db", "export", "1", "--db", typo},
      {"fit", "--db", typo, "--run", "1", "--resistance-ohm", "500"},
      {"budget", source_path(kPlan), "--db", typo, "--run", "1"},
      {"report", "1", "--db", typo, "--html", temp_path("typo.html")},
      {"run", "--resume", "1", "--db", typo}};
  for (const auto& c : commands) {
    const auto r = run_accelcal(c);
    EXPECT_EQ(r.status, 2) << c[0] << " " << c[1];
    EXPECT_THAT(r.err, HasSubstr("typo.db: no such database (nothing was created)")) << c[0];
    EXPECT_FALSE(fs::exists(typo)) << c[0] << " " << c[1];
    EXPECT_FALSE(fs::exists(typo + "-wal"));
  }
}

// A database on a read-only file system is listed, shown and exported; a run refuses it.
TEST(CliFiles, ReadOnlyDatabaseIsRead) {
  SmallDisk disk("ro-disk", "8m");
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here: " << disk.why();
  const std::string db = disk.path("lab.db");
  ASSERT_EQ(run_accelcal({"db", "import", source_path(kSn1042), "--db", db}).status, 0);
  ASSERT_TRUE(disk.make_read_only()) << std::strerror(errno);
  const auto list = run_accelcal({"db", "list", "--db", db});
  EXPECT_EQ(list.status, 0) << list.err;
  EXPECT_THAT(list.out, HasSubstr("complete"));
  EXPECT_EQ(run_accelcal({"db", "show", "1", "--db", db}).status, 0);
  const auto csv = run_accelcal({"db", "export", "1", "--db", db});
  EXPECT_EQ(csv.status, 0) << csv.err;
  EXPECT_THAT(csv.out, HasSubstr("unit,run,angle_deg"));
  const auto fit = run_accelcal({"fit", "--db", db, "--run", "1", "--resistance-ohm", "500"});
  EXPECT_EQ(fit.status, 0) << fit.err;
  const auto resume = run_accelcal({"run", "--resume", "1", "--db", db});
  EXPECT_EQ(resume.status, 2);
  EXPECT_THAT(resume.err, HasSubstr("the database is read-only"));
}

// A long-form file of `runs` four-point runs of unit T1 with a temperature column, 3 samples a
// position: K1 = 0.2 mA/g across 500 ohm.
std::string temperature_csv(const std::string& name, int runs) {
  const std::string path = temp_path(name);
  std::ofstream out(path);
  out << "unit,run,angle_deg,output_V,temperature_C\n";
  for (int run = 1; run <= runs; ++run) {
    for (const int angle : {0, 90, 180, 270}) {
      for (int k = 0; k < 3; ++k) {
        const double v = 0.1 * std::sin(angle * M_PI / 180.0) + 1e-6 * k;
        out << "T1," << run << "," << angle << "," << v << "," << 23.0 + 0.01 * run << "\n";
      }
    }
  }
  return path;
}

// Before, the import dropped temperature_C and imported the same file twice without a word.
// The temperature is kept (export gives it back); the same content again is refused, naming
// the run it became, unless --again.
TEST(CliDb, ImportKeepsTemperatureAndRefusesTheSameFileTwice) {
  const std::string db = temp_path("import-twice.db");
  const std::string csv = temperature_csv("t1.csv", 2);
  ASSERT_EQ(run_accelcal({"db", "import", csv, "--db", db}).status, 0);
  const auto exported = run_accelcal({"db", "export", "1", "--db", db});
  ASSERT_EQ(exported.status, 0) << exported.err;
  EXPECT_THAT(exported.out,
              HasSubstr("unit,run,angle_deg,direction,mounting,output_V,temperature_C"));
  EXPECT_THAT(exported.out, HasSubstr(",23.02\n"));
  const std::string copy = temp_path("t1-copy.csv");  // the same content under another name
  fs::copy_file(csv, copy);
  const auto again = run_accelcal({"db", "import", copy, "--db", db});
  EXPECT_EQ(again.status, 2);
  EXPECT_THAT(again.err,
              HasSubstr("t1-copy.csv: this file's content was imported before, as run 1"));
  EXPECT_THAT(again.err, HasSubstr("give --again"));
  const auto forced = run_accelcal({"db", "import", copy, "--db", db, "--again"});
  EXPECT_EQ(forced.status, 0) << forced.err;
  EXPECT_THAT(forced.out, HasSubstr("imported 1 run(s)"));
}

// Issue 19: an imported run's readings carry their time: a time_utc column (ISO 8601 with Z or
// an offset), else --date, so that the history and the certificate date it; a cell that is not
// a time is refused at its line and column.
TEST(CliDb, ImportDatesTheReadings) {
  std::istringstream in(read_file(source_path("examples/long-form/sn1042.csv")));
  std::string text, line;
  while (std::getline(in, line)) {
    if (line.rfind("unit,", 0) == 0) {
      line += ",time_utc";
    } else if (!line.empty() && line[0] != '#') {
      line += ",2021-05-04T08:00:00+08:00";
    }
    text += line + "\n";
  }
  const std::string dated = temp_path("dated.csv");
  std::ofstream(dated, std::ios::trunc) << text;
  const std::string db = temp_path("import-dated.db");
  fs::remove(db);
  const auto r = run_accelcal({"db", "import", dated, "--db", db});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.err, ::testing::Not(HasSubstr("ignored column")));
  const auto plain = run_accelcal({"db", "import", source_path("examples/long-form/sn1042.csv"),
                                   "--db", db, "--date", "2020-01-02"});
  ASSERT_EQ(plain.status, 0) << plain.err;
  {
    const store::Store s(db, store::Access::existing);
    const auto first = s.readings(1);
    ASSERT_FALSE(first.empty());
    for (const auto& reading : first) EXPECT_EQ(reading.time_utc, "2021-05-04T00:00:00.000Z");
    EXPECT_EQ(s.readings(2).front().time_utc, "2020-01-02T00:00:00.000Z");
  }
  std::string bad = text;
  bad.replace(bad.find("2021-05-04T08:00:00+08:00"), 25, "yesterday");
  const std::string bad_file = temp_path("badly-dated.csv");
  std::ofstream(bad_file, std::ios::trunc) << bad;
  const auto refused = run_accelcal({"db", "import", bad_file, "--db", db});
  EXPECT_EQ(refused.status, 2);
  EXPECT_THAT(refused.err, HasSubstr("badly-dated.csv:5:"));
  EXPECT_THAT(refused.err, HasSubstr("time_utc 'yesterday' is not a time in UTC"));
  const auto bad_date =
      run_accelcal({"db", "import", bad_file, "--db", db, "--date", "02/01/2020"});
  EXPECT_EQ(bad_date.status, 2);
  EXPECT_THAT(bad_date.err, HasSubstr("--date '02/01/2020' is not a date"));
}

// Before, an import that filled the disk left a 'complete' run with 0 of 10 000 readings. It is
// one transaction now: on a full disk nothing of it is left.
TEST(CliDb, ImportIsWholeOrNothing) {
  SmallDisk disk("import-disk", "512k");
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here: " << disk.why();
  const std::string db = disk.path("lab.db");
  ASSERT_EQ(run_accelcal({"db", "import", source_path(kSn1042), "--db", db}).status, 0);
  const std::string big = temperature_csv("big.csv", 1000);  // 12 000 readings, about 1 MB
  const auto r = run_accelcal({"db", "import", big, "--db", db});
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_THAT(r.err, HasSubstr("the disk is full"));
  const auto list = run_accelcal({"db", "list", "--db", db, "--json"});
  ASSERT_EQ(list.status, 0) << list.err;
  const auto runs = json_of(list);
  ASSERT_EQ(runs.size(), 1u);  // the first import only
  EXPECT_EQ(runs[0]["readings"], 36);
}

// An import refused for its plan leaves no database behind: the file and its plan are checked
// before the database is opened (it was created, empty, before the plan was read).
TEST(CliDb, ImportRefusedForItsPlanCreatesNoDatabase) {
  const std::string plan = temp_path("import-bad-plan.toml");
  std::ofstream(plan) << "[dut]\nname = \"x\"\nbroken = \n";
  const std::string db = temp_path("import-bad-plan.db");
  std::filesystem::remove(db);
  const auto r = run_accelcal({"db", "import", source_path(kSn1042), "--db", db, "--plan", plan});
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_THAT(r.err, HasSubstr("import-bad-plan.toml:3:10"));
  EXPECT_FALSE(std::filesystem::exists(db));
}

// A reading's value changed in the file (one bit of one double), which SQLite's own checks do
// not see: reading it is refused, naming the reading, and db check reports it (exit 1). A
// damaged page is refused on opening (PRAGMA quick_check).
TEST(CliDb, DamageIsFoundNotRead) {
  const std::string db = imported_database("damage.db");
  const std::string bytes = read_file(db);
  double value = 0.0;
  {
    const store::Store s(db);
    value = s.readings(1).at(3).output_V;
  }
  unsigned char be[8];
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, 8);
  for (int i = 0; i < 8; ++i) be[i] = static_cast<unsigned char>(bits >> (56 - 8 * i));
  const auto at = bytes.find(std::string(reinterpret_cast<const char*>(be), 8));
  ASSERT_NE(at, std::string::npos);
  std::string changed = bytes;
  changed[at + 7] = static_cast<char>(changed[at + 7] ^ 1);
  std::ofstream(db, std::ios::binary | std::ios::trunc) << changed;
  const auto exported = run_accelcal({"db", "export", "1", "--db", db});
  EXPECT_EQ(exported.status, 2);
  EXPECT_THAT(exported.err, HasSubstr("run 1 step 1 sample 0: the stored reading does not match "
                                      "its checksum"));
  const auto check = run_accelcal({"db", "check", "--db", db});
  EXPECT_EQ(check.status, 1);
  EXPECT_THAT(check.out, HasSubstr("does not match its checksum"));

  std::string paged = bytes;  // page 3's b-tree header overwritten
  paged.replace(2 * 4096, 5, "\x0d\xff\xff\xff\xff");
  const std::string db2 = temp_path("damaged-page.db");
  std::ofstream(db2, std::ios::binary) << paged;
  const auto list = run_accelcal({"db", "list", "--db", db2});
  EXPECT_EQ(list.status, 2);
  EXPECT_THAT(list.err, HasSubstr("the database is damaged"));
}

// db backup copies the database (its -wal's committed content included) to a new file, which
// reads the same; an existing file needs --force, and the database itself is refused.
TEST(CliDb, BackupIsACompleteCopy) {
  const std::string db = imported_database("to-back-up.db");
  const std::string out = temp_path("backup.db");
  const auto r = run_accelcal({"db", "backup", out, "--db", db});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(run_accelcal({"db", "check", "--db", out}).status, 0);
  EXPECT_EQ(run_accelcal({"db", "export", "1", "--db", out}).out,
            run_accelcal({"db", "export", "1", "--db", db}).out);
  EXPECT_EQ(run_accelcal({"db", "backup", out, "--db", db}).status, 2);
  EXPECT_EQ(run_accelcal({"db", "backup", out, "--db", db, "--force"}).status, 0);
  const auto self = run_accelcal({"db", "backup", db, "--db", db, "--force"});
  EXPECT_EQ(self.status, 2);
  EXPECT_THAT(self.err, HasSubstr("is an input of this command"));
}

// A PostgreSQL password need not be on the command line at all: libpq takes it from
// PGPASSWORD or from a password file (~/.pgpass, or the one PGPASSFILE names). Without one the
// message says so; a wrong one in the URL never shows.
TEST(CliDb, PostgresqlPasswordFromEnvironmentOrFile) {
  ACCELCAL_NEED_POSTGRESQL_PASSWORD_ROLE();
  const std::string url = postgresql_password_url(), password = postgresql_password();
  const auto none = run_accelcal({"db", "list", "--db", url});
  EXPECT_EQ(none.status, 2);
  EXPECT_THAT(none.err, HasSubstr("give the password in PGPASSWORD, or in ~/.pgpass"));
  ::setenv("PGPASSWORD", password.c_str(), 1);
  const auto imported =
      run_accelcal({"db", "import", source_path(kSn1042), "--db", url, "--again"});
  ::unsetenv("PGPASSWORD");
  EXPECT_EQ(imported.status, 0) << imported.err;
  const std::string passfile = temp_path("pgpass");
  {
    // host:port:database:user:password; libpq ignores a file others may read.
    const std::string rest = url.substr(url.find('@') + 1);
    const std::string host = rest.substr(0, rest.find(':'));
    const std::string port = rest.substr(rest.find(':') + 1, rest.find('/') - rest.find(':') - 1);
    std::ofstream(passfile) << host << ":" << port << ":*:accelcal_pw:" << password << "\n";
    fs::permissions(passfile, fs::perms::owner_read | fs::perms::owner_write);
  }
  ::setenv("PGPASSFILE", passfile.c_str(), 1);
  const auto listed = run_accelcal({"db", "list", "--db", url, "--json"});
  ::unsetenv("PGPASSFILE");
  EXPECT_EQ(listed.status, 0) << listed.err;
  EXPECT_GE(json_of(listed).size(), 1u);
  const std::string wrong = "postgresql://accelcal_pw:WRONGpw42@" + url.substr(url.find('@') + 1);
  const auto refused = run_accelcal({"db", "list", "--db", wrong});
  EXPECT_EQ(refused.status, 2);
  EXPECT_THAT(refused.err, HasSubstr("password authentication failed"));
  EXPECT_THAT(refused.err, ::testing::Not(HasSubstr("WRONGpw42")));
}

// Files as spreadsheets on lab PCs save them, made from the project's own files by
// tests/cli/excel/make_excel_files.py: Excel "CSV UTF-8" in a European locale (BOM, CRLF, ';',
// decimal comma, a notes column with a quoted ';'), Excel "CSV" on a Chinese Windows (GBK, CRLF,
// a 备注 column) and "Unicode Text" (UTF-16LE, tabs). Each fits to exactly the coefficients of
// the plain file: the digits are the same, only how they are written differs.
TEST(CliFiles, FilesAsSpreadsheetsWriteThem) {
  for (const std::string& source :
       std::vector<std::string>{kSn1042, "examples/yu-xiong-2018/table1.csv"}) {
    SCOPED_TRACE(source);
    const std::string dir = temp_path(fs::path(source).stem().string() + "-excel");
    const auto made = run_program(
        "python3", {source_path("tests/cli/excel/make_excel_files.py"), source_path(source), dir});
    ASSERT_EQ(made.status, 0) << made.err;
    auto fits_of = [](const std::vector<std::string>& args) {
      const auto r = run_accelcal(args);
      EXPECT_EQ(r.status, 0) << r.err;
      return std::make_pair(nlohmann::json::parse(r.out)["fits"], r.err);
    };
    const auto plain = fits_of({"fit", source_path(source), "--resistance-ohm", "500", "--json"});
    ASSERT_FALSE(plain.first.empty());
    const std::vector<std::vector<std::string>> variants{
        {dir + "/semicolon.csv"},
        {dir + "/gbk.csv", "--encoding", "gbk"},
        {dir + "/unicode.txt", "--encoding", "utf-16"},
        {dir + "/semicolon.csv", "--delimiter", ";", "--decimal-comma"},
    };
    for (const auto& v : variants) {
      SCOPED_TRACE(v[0]);
      std::vector<std::string> args{"fit"};
      args.insert(args.end(), v.begin(), v.end());
      args.insert(args.end(), {"--resistance-ohm", "500", "--json"});
      const auto [fits, notes] = fits_of(args);
      ASSERT_EQ(fits.size(), plain.first.size());
      for (std::size_t i = 0; i < fits.size(); ++i) {
        for (const char* key : {"k1_mA_per_g", "k0_ug", "k2_ug_per_g2", "delta_o_urad"}) {
          EXPECT_EQ(fits[i][key], plain.first[i][key]) << key;
        }
      }
      if (v[0].ends_with("semicolon.csv")) {
        EXPECT_THAT(notes, HasSubstr("note: " + v[0] + ": fields separated by ';'"));
        EXPECT_THAT(notes, HasSubstr("ignored column 'Notes'"));
      }
      if (v[0].ends_with("gbk.csv")) {
        EXPECT_THAT(notes, HasSubstr("ignored column '备注'"));
      }
    }
    // Imported into a database, each gives the plain file's readings: a decimal comma was read
    // as 0 there before (std::stod stops at it), which the checksum of the -0 it made of
    // "-0,00001753" happened to catch at the next read.
    if (source == kSn1042) {
      const std::string db = temp_path("excel-import.db");
      fs::remove(db);
      auto imported_fits = [&](std::vector<std::string> import_args) {
        std::vector<std::string> args{"db", "import"};
        args.insert(args.end(), import_args.begin(), import_args.end());
        args.insert(args.end(), {"--db", db, "--again"});
        const auto imported = run_accelcal(args);
        EXPECT_EQ(imported.status, 0) << imported.err;
        const std::string id = imported.out.substr(imported.out.rfind(' ') + 1);
        return fits_of({"fit", "--db", db, "--run", id.substr(0, id.size() - 1), "--resistance-ohm",
                        "500", "--json"})
            .first;
      };
      const auto stored_plain = imported_fits({source_path(source)});
      ASSERT_EQ(stored_plain.size(), plain.first.size());
      for (const auto& v : variants) {
        SCOPED_TRACE("db import " + v[0]);
        const auto fits = imported_fits(v);
        ASSERT_EQ(fits.size(), stored_plain.size());
        for (std::size_t i = 0; i < fits.size(); ++i) {
          for (const char* key : {"k1_mA_per_g", "k0_ug", "k2_ug_per_g2", "delta_o_urad"}) {
            EXPECT_EQ(fits[i][key], stored_plain[i][key]) << key;
          }
        }
      }
    }
    // Without the encoding the GBK file is refused at its first such byte, saying how to read it.
    const auto gbk = run_accelcal({"fit", dir + "/gbk.csv", "--resistance-ohm", "500"});
    EXPECT_EQ(gbk.status, 2);
    EXPECT_THAT(gbk.err, HasSubstr("give --encoding gbk"));
    // A decimal comma cannot be read where ',' separates the fields.
    const auto bad = run_accelcal({"fit", dir + "/semicolon.csv", "--delimiter", ",",
                                   "--decimal-comma", "--resistance-ohm", "500"});
    EXPECT_EQ(bad.status, 2);
    EXPECT_THAT(bad.err, HasSubstr("a decimal comma cannot be read when ',' also separates"));
  }
}

}  // namespace
}  // namespace accelcal::testing

namespace accelcal::testing {
namespace {

// A lab's own column names (issue 17): --columns reads them under the names accelcal knows, and
// the fit is the plain file's; a name the header does not have is refused, listing the header.
TEST(CliFiles, ColumnsMapALabsOwnNames) {
  std::string text = read_file(source_path(kSn1042));
  const std::string header = "unit,run,angle_deg,output_V";
  const auto at = text.find(header);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, header.size(), "Prüfling,Lauf,Winkel,Spannung");
  const std::string file = temp_path("german-names.csv");
  std::ofstream(file) << text;
  const auto plain =
      run_accelcal({"fit", source_path(kSn1042), "--resistance-ohm", "500", "--json"});
  ASSERT_EQ(plain.status, 0) << plain.err;
  const auto unmapped = run_accelcal({"fit", file, "--resistance-ohm", "500"});
  EXPECT_EQ(unmapped.status, 2);
  const auto mapped = run_accelcal({"fit", file, "--columns",
                                    "Prüfling=unit,Lauf=run,Winkel=angle_deg,Spannung=output_V",
                                    "--resistance-ohm", "500", "--json"});
  ASSERT_EQ(mapped.status, 0) << mapped.err;
  const auto p = nlohmann::json::parse(plain.out)["fits"];
  const auto m = nlohmann::json::parse(mapped.out)["fits"];
  ASSERT_EQ(m.size(), p.size());
  for (std::size_t i = 0; i < m.size(); ++i) EXPECT_EQ(m[i]["k1_mA_per_g"], p[i]["k1_mA_per_g"]);
  const auto missing =
      run_accelcal({"fit", file, "--columns", "Volt=output_V", "--resistance-ohm", "500"});
  EXPECT_EQ(missing.status, 2);
  EXPECT_THAT(missing.err, HasSubstr("no column 'Volt' to read as 'output_V': the header has "
                                     "Prüfling, Lauf, Winkel, Spannung"));
  const auto twice =
      run_accelcal({"fit", file, "--columns", "Lauf=Prüfling", "--resistance-ohm", "500"});
  EXPECT_EQ(twice.status, 2);
  EXPECT_THAT(twice.err, HasSubstr("has a column 'Prüfling' already"));
  const auto malformed =
      run_accelcal({"fit", file, "--columns", "Spannung", "--resistance-ohm", "500"});
  EXPECT_EQ(malformed.status, 2);
  EXPECT_THAT(malformed.err, HasSubstr("give FILE_NAME=NAME"));
}

// SN1042 with every output scaled: its K1 scales the same.
std::string scaled_sn1042(double factor, const std::string& name) {
  std::istringstream in(read_file(source_path(kSn1042)));
  std::ostringstream out;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("SN1042,", 0) == 0) {
      std::vector<std::string> f;
      std::stringstream ss(line);
      for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
      f[3] = fmt::format("{:.10g}", std::stod(f[3]) * factor);
      line = f[0];
      for (std::size_t k = 1; k < f.size(); ++k) line += "," + f[k];
    }
    out << line << '\n';
  }
  const std::string file = temp_path(name);
  std::ofstream(file) << out.str();
  return file;
}

// Imported calibrations of one unit have no uncertainty to test a change by: a K1 that moved by
// more than 1 % since the unit's last calibration is still said (a mislabelled or rescaled
// file), one that moved by 0.1 % is not.
TEST(CliFiles, GrossChangeSinceTheLastImportIsWarned) {
  const std::string db = temp_path("gross.db");
  fs::remove(db);
  ASSERT_EQ(run_accelcal({"db", "import", source_path(kSn1042), "--db", db}).status, 0);
  ASSERT_EQ(
      run_accelcal({"db", "import", scaled_sn1042(1.001, "sn1042-x1.001.csv"), "--db", db}).status,
      0);
  ASSERT_EQ(
      run_accelcal({"db", "import", scaled_sn1042(1.05, "sn1042-x1.05.csv"), "--db", db}).status,
      0);
  const auto small = run_accelcal({"fit", "--db", db, "--run", "2", "--resistance-ohm", "500"});
  ASSERT_EQ(small.status, 0) << small.err;
  EXPECT_THAT(small.out, ::testing::Not(HasSubstr("last calibration")));
  const auto gross = run_accelcal({"fit", "--db", db, "--run", "3", "--resistance-ohm", "500"});
  ASSERT_EQ(gross.status, 0) << gross.err;
  EXPECT_THAT(gross.out, HasSubstr("where its last calibration (run 2,"));
  EXPECT_THAT(gross.out, HasSubstr("more than 1 % (neither has an uncertainty to test it by)"));
}

}  // namespace
}  // namespace accelcal::testing
