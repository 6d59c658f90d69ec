#include "options.hpp"

#include <fmt/format.h>

#include <iostream>

#include "accelcal/core/constants.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/spreadsheet/xlsx.hpp"
#include "accelcal/units/unit.hpp"

namespace accelcal::cli {

CLI::Validator in_unit(const std::string& unit, const std::string& option) {
  return CLI::Validator(
      [unit, option](std::string& s) -> std::string {
        try {
          s = fmt::format("{:.17g}", units::value_in(s, unit, option));
          return {};
        } catch (const Error& e) {
          return e.message();
        }
      },
      "", "");
}

namespace {

file::OutputOptions output_options(const TableOutputArgs& a) {
  file::OutputOptions o;
  o.force = a.force;
  o.inputs = a.inputs;
  return o;
}

}  // namespace

void add_table_output_options(CLI::App* cmd, TableOutputArgs& args, CLI::Option* json,
                              const std::string& what) {
  cmd->add_flag("--csv", args.csv, "Write CSV instead of tables: " + what + " (docs/json.md, CSV)")
      ->excludes(json);
  cmd->add_option("--xlsx", args.xlsx,
                  "Also write the tables to this Excel workbook (.xlsx), units in the header row");
  cmd->add_flag("--force", args.force, "Replace an existing --xlsx file");
}

void check_table_outputs(const TableOutputArgs& args) {
  if (!args.xlsx.empty()) file::check_output(args.xlsx, output_options(args));
}

bool write_table_outputs(const TableOutputArgs& args, const std::vector<io::Table>& tables) {
  if (!args.xlsx.empty()) spreadsheet::write_xlsx(args.xlsx, tables, output_options(args));
  if (args.csv && !tables.empty()) std::cout << io::to_csv(tables.front());
  return args.csv;
}

GravityOptions add_gravity_options(CLI::App& cmd, GravityArgs& args) {
  GravityOptions o;
  o.m_s2 = cmd.add_option("--gravity-m-s2", args.gravity_m_s2,
                          "The site's gravity, measured, in m/s^2 or with a unit (9.794168, "
                          "\"979416.8 mGal\"); default: not measured, taken as g_n, and the "
                          "coefficients are per local g")
               ->transform(in_unit("m/s^2", "--gravity-m-s2"));
  o.g = cmd.add_option("--gravity-g", args.gravity_g,
                       "The same in units of g_n = 9.80665 m/s^2 (0.998727)");
  o.latitude = cmd.add_option("--latitude-deg", args.latitude_deg,
                              "The site's gravity computed instead: GRS80 normal gravity at this "
                              "geodetic latitude (u 50 mGal for the anomaly it omits)");
  cmd.add_option("--height-m", args.height_m,
                 "Ellipsoidal height for --latitude-deg, m (default 0)")
      ->needs(o.latitude);
  o.m_s2->excludes(o.g)->excludes(o.latitude);
  o.g->excludes(o.latitude);
  return o;
}

std::optional<gravity::SiteGravity> gravity_of(const GravityArgs& a) {
  try {
    if (a.latitude_deg) {
      gravity::ComputedSpec spec;
      spec.latitude_deg = *a.latitude_deg;
      spec.height_m = a.height_m;
      return gravity::computed(spec);
    }
    if (a.gravity_m_s2) return gravity::measured(*a.gravity_m_s2, 0.0, "--gravity-m-s2 given");
    if (a.gravity_g) {
      return gravity::measured(*a.gravity_g * constants::standard_gravity_m_per_s2, 0.0,
                               "--gravity-g given");
    }
  } catch (const Error& e) {
    const char* option = a.latitude_deg   ? "--latitude-deg/--height-m"
                         : a.gravity_m_s2 ? "--gravity-m-s2"
                                          : "--gravity-g";
    throw Error(std::string(option) + ": " + e.message());
  }
  return std::nullopt;
}

io::CsvDialect DataFileOptions::dialect() const {
  io::CsvDialect d;
  d.encoding = encoding;
  d.decimal_comma = decimal_comma;
  d.delimiter = io::parse_delimiter(delimiter, "--delimiter");
  d.columns = io::parse_column_renames(columns, "--columns");
  d.validate();
  return d;
}

void add_data_file_options(CLI::App* cmd, DataFileOptions& o) {
  cmd->add_option(
      "--encoding", o.encoding,
      "The data file's character encoding if not UTF-8 (an iconv name: gbk, latin1, ...)");
  cmd->add_option("--delimiter", o.delimiter,
                  "The data file's field separator: ',', ';' or tab (default: told from the "
                  "header line)");
  cmd->add_option("--columns", o.columns,
                  "Read the file's columns under the names accelcal knows, e.g. "
                  "'Spannung=output_V,Winkel=angle_deg' (docs/formats.md)");
  cmd->add_flag("--decimal-comma", o.decimal_comma,
                "Numbers have a decimal comma (0,1234); implied when fields are separated by "
                "';' or a tab");
}

io::TumbleData read_data_file(const std::string& path, const DataFileOptions& o,
                              const std::string& command) {
  io::TumbleData data = io::read_tumble_csv_file(path, o.dialect());
  for (const auto& note : data.notes) {
    std::cerr << "accelcal " << command << ": note: " << path << ": " << note << '\n';
  }
  return data;
}

CLI::Option* add_catalogue_option(CLI::App* cmd, std::string& directory) {
  return cmd->add_option("--catalogue", directory,
                         "Directory of instrument entries (default: $ACCELCAL_CATALOGUE, else the "
                         "catalogue installed with accelcal)");
}

CLI::Option* add_db_option(CLI::App* cmd, std::string& db) {
  return cmd->add_option(
      "--db", db, "Run database: an SQLite file (default accelcal.db) or a postgresql:// URL");
}

CLI::Option* add_user_option(CLI::App* cmd, std::string& user, const std::string& help) {
  return cmd->add_option("--user", user,
                         help + "; its password from $ACCELCAL_PASSWORD_FILE, else typed");
}

void authorise(store::Store& db, const std::string& user, access::Action action) {
  access::authorise(
      db, user, [&] { return access::read_password("Password for " + user + ": "); }, action);
}

}  // namespace accelcal::cli
