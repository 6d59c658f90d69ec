// `accelcal run void N --reason "..."`: a run taken out of its unit's history and of
// certification, its readings kept (docs/users.md).
#include "accelcal/store/store.hpp"
#include "commands.hpp"

namespace accelcal::cli {

namespace {

struct VoidArgs {
  std::string db = "accelcal.db";
  long run = 0;
  std::string reason;
  std::string user;
};

int run_void(const VoidArgs& a) {
  store::Store db(a.db, store::Access::existing);
  authorise(db, a.user, access::Action::void_run);
  const store::RunVoid v = db.void_run(a.run, a.reason);
  std::cout << "run " << v.run_id << " is void since " << v.voided_utc << " (" << v.reason
            << "): no history or certificate uses it; its readings stay\n";
  return 0;
}

}  // namespace

void add_run_void(CLI::App& run, Action& action) {
  auto args = std::make_shared<VoidArgs>();
  CLI::App* cmd = run.add_subcommand(
      "void", "Take a run out of its unit's history and of certification, with the reason");
  cmd->add_option("RUN", args->run, "The run")->required();
  cmd->add_option("--reason", args->reason, "Why, as its history and the trail show it")
      ->required();
  add_db_option(cmd, args->db);
  add_user_option(cmd, args->user, "A technician or an approver (in a database with users)");
  cmd->footer(
      "Example:\n  accelcal run void 3 --reason \"the unit was mounted upside down\" --db lab.db");
  cmd->callback([args, &action] { action = [args] { return run_void(*args); }; });
}

}  // namespace accelcal::cli
