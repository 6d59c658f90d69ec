// `accelcal db import FILE`: long-form CSV readings stored as new runs, checked whole first.
#include <fmt/format.h>

#include "accelcal/campaign/stored_run.hpp"
#include "accelcal/core/utc.hpp"
#include "accelcal/store/store.hpp"
#include "commands.hpp"

namespace accelcal::cli {

namespace {

struct ImportArgs {
  std::string db = "accelcal.db";
  std::string file;
  bool again = false;
  DataFileOptions file_options;  ///< how the file is written
  std::string date;              ///< the readings' date, where the file has no time_utc
  std::string plan;              ///< the plan the readings were measured under
  std::string user;              ///< a technician, in a database with users
};

int db_import(const ImportArgs& a) {
  campaign::ImportOptions request;
  request.file = a.file;
  request.dialect = a.file_options.dialect();
  request.plan = a.plan;
  if (!a.date.empty()) {
    const auto d = utc::parse(a.date);
    if (!d) {
      throw Error("--date '" + a.date +
                  "' is not a date: write it as 2026-03-01 or 2026-03-01T09:00:00Z (" +
                  utc::kRangeText + ")");
    }
    request.date_utc = utc::format(*d);
  }
  // Checked whole before the database is opened: a file refused leaves no database behind.
  const campaign::CheckedImport checked =
      campaign::check_import(request, calibration::Catalogue(catalogue_directory("")));
  for (const auto& note : checked.notes) {
    std::cerr << "accelcal db import: note: " << a.file << ": " << note << '\n';
  }
  store::Store db(a.db);
  authorise(db, a.user, access::Action::import);
  const std::vector<long> ids = campaign::store_import(db, checked, a.again);
  std::cout << fmt::format("imported {} run(s) from {} into {}:", ids.size(), a.file, db.path());
  for (long id : ids) std::cout << ' ' << id;
  std::cout << '\n';
  return 0;
}

}  // namespace

void add_db_import(CLI::App& db, Action& action) {
  auto args = std::make_shared<ImportArgs>();
  CLI::App* imp = db.add_subcommand("import", "Long-form CSV readings as new runs");
  add_db_option(imp, args->db);
  imp->add_option("FILE", args->file, "Long-form tumble CSV with voltage outputs")->required();
  imp->add_flag("--again", args->again, "Import a file whose content was imported before");
  imp->add_option("--plan", args->plan,
                  "The plan the readings were measured under, stored with the runs");
  imp->add_option("--date", args->date,
                  "When the readings were taken (UTC), for a file without a time_utc column");
  add_data_file_options(imp, args->file_options);
  add_user_option(imp, args->user, "A technician (in a database with users)");
  imp->footer("Example:\n  accelcal db import examples/long-form/sn1042.csv --db lab.db");
  imp->callback([args, &action] { action = [args] { return db_import(*args); }; });
}

}  // namespace accelcal::cli
