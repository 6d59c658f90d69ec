// The options several commands share, and how a command prints a document for machines.
#pragma once

#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "accelcal/access/access.hpp"
#include "accelcal/core/gravity.hpp"
#include "accelcal/core/version.hpp"
#include "accelcal/io/csv.hpp"
#include "accelcal/io/table.hpp"
#include "accelcal/io/tumble_data.hpp"

namespace accelcal::cli {

// Options whose name carries their unit (--resistance-ohm) also take a value written with a
// unit, as people type it: 500, 500Ω, 500 ohm, 0.5 kOhm. The unit is read by UDUNITS-2
// (accelcal/units/unit.hpp, value_in) and the value converted to the option's unit; a unit of
// another quantity, or one that is not known, is refused with the option's unit named.

/// A CLI11 transformer: the option's text replaced by its value in `unit`
/// (units::value_in; the parser puts the option's name before a message).
CLI::Validator in_unit(const std::string& unit, const std::string& option);

// `--csv` and `--xlsx FILE`, the same for every command with tables of results: CSV of the
// first table on stdout (instead of the tables for people), a workbook of all of them in a file
// (beside whatever else the command writes).

struct TableOutputArgs {
  bool csv = false;
  std::string xlsx;
  bool force = false;
  std::vector<std::string> inputs;  ///< files the command reads, never overwritten
};

/// Adds --csv (excluding `json`), --xlsx FILE and --force; `what` says what a CSV row is.
void add_table_output_options(CLI::App* cmd, TableOutputArgs& args, CLI::Option* json,
                              const std::string& what);

/// Refuses an --xlsx that would replace an input or an existing file (without --force), before
/// the command's work.
void check_table_outputs(const TableOutputArgs& args);

/// Writes the workbook when --xlsx was given, and the first table as CSV to stdout with --csv.
/// Returns whether the command's own output is replaced (--csv).
bool write_table_outputs(const TableOutputArgs& args, const std::vector<io::Table>& tables);

// The site's gravity on the command line, for the commands that fit a data file without a plan
// (fit, tempco): measured (--gravity-m-s2, or --gravity-g in g_n) or computed (--latitude-deg
// with --height-m). Without them the gravity is assumed (g_n) and the coefficients are per
// local g (docs/conventions.md, "What K1 is per").

struct GravityArgs {
  std::optional<double> gravity_m_s2;
  std::optional<double> gravity_g;
  std::optional<double> latitude_deg;
  double height_m = 0.0;
};

/// The options' CLI11 handles, for the commands' own checks (a plan excludes them).
struct GravityOptions {
  CLI::Option* m_s2 = nullptr;
  CLI::Option* g = nullptr;
  CLI::Option* latitude = nullptr;
};

GravityOptions add_gravity_options(CLI::App& cmd, GravityArgs& args);

/// The gravity the options state, or none when none was given. Throws accelcal::Error naming
/// the option for a value that is not gravity on the Earth's surface.
std::optional<gravity::SiteGravity> gravity_of(const GravityArgs& args);

// The options every command that reads a tumble data file takes: how the file is written
// (encoding, separator, decimal comma), and the reader's notes printed where people see them.

struct DataFileOptions {
  std::string encoding;
  std::string delimiter;  ///< "", ",", ";", "tab" (or a tab character)
  bool decimal_comma = false;
  std::string columns;  ///< "Spannung=output_V,Winkel=angle_deg"

  /// The dialect; throws accelcal::Error for a separator it does not know.
  io::CsvDialect dialect() const;
};

void add_data_file_options(CLI::App* cmd, DataFileOptions& o);

/// Reads `path` as tumble data and prints the reader's notes to stderr, each as
/// "accelcal COMMAND: note: ...".
io::TumbleData read_data_file(const std::string& path, const DataFileOptions& o,
                              const std::string& command);

// Every --json document the program prints carries the version that produced it (issue 24:
// a result names the exact software, [ISO17025] §7.11).

/// Prints `doc` indented, with "accelcal_version" (version and commit) added to an object.
template <class Json>
void print_json(Json doc, std::ostream& out = std::cout) {
  if (doc.is_object()) doc["accelcal_version"] = version_line();
  out << doc.dump(2) << '\n';
}

/// --catalogue: the instrument catalogue's directory (calibration::catalogue_directory).
CLI::Option* add_catalogue_option(CLI::App* cmd, std::string& directory);

/// --user NAME: who does a recorded action (docs/users.md); `help` says who may.
CLI::Option* add_user_option(CLI::App* cmd, std::string& user, const std::string& help);

/// access::authorise with the password asked for when needed (ACCELCAL_PASSWORD_FILE, else
/// the terminal).
void authorise(store::Store& db, const std::string& user, access::Action action);

/// --db: the run database, an SQLite file (default accelcal.db) or a postgresql:// URL.
CLI::Option* add_db_option(CLI::App* cmd, std::string& db);

}  // namespace accelcal::cli
