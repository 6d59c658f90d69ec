// `accelcal user add|list|disable|enable|passwd`: the lab's users and their roles, in the run
// database (docs/users.md).
#include "accelcal/access/access.hpp"
#include "accelcal/access/people_json.hpp"
#include "accelcal/access/people_text.hpp"
#include "accelcal/store/store.hpp"
#include "commands.hpp"

namespace accelcal::cli {

namespace {

struct UserArgs {
  std::string db = "accelcal.db";
  std::string acting;  ///< --user: who does it
  std::string name;    ///< the user acted on
  std::string full_name;
  std::string roles;
  std::string password_file;  ///< the new password's file
  bool json = false;
};

int user_add(const UserArgs& a) {
  store::Store db(a.db);
  if (!db.users().empty()) authorise(db, a.acting, access::Action::manage_users);
  access::add_user(db, a.name, a.full_name, access::parse_roles(a.roles),
                   access::read_new_password(a.password_file, a.name));
  std::cout << "user " << a.name << " added (" << a.roles << ") by " << db.actor() << '\n';
  return 0;
}

int user_list(const UserArgs& a) {
  const store::Store db(a.db, store::Access::existing);
  if (a.json) {
    print_json(access::users_json(db.users()));
  } else {
    access::print_users(std::cout, db.users());
  }
  return 0;
}

int user_active(const UserArgs& a, bool active) {
  store::Store db(a.db, store::Access::existing);
  authorise(db, a.acting, access::Action::manage_users);
  access::set_active(db, a.name, active);
  std::cout << "user " << a.name << (active ? " enabled" : " disabled") << '\n';
  return 0;
}

int user_passwd(const UserArgs& a) {
  store::Store db(a.db, store::Access::existing);
  access::authorise_password_change(
      db, a.acting, [&] { return access::read_password("Password for " + a.acting + ": "); },
      a.name);
  access::set_password(db, a.name, access::read_new_password(a.password_file, a.name));
  std::cout << "password of user " << a.name << " changed\n";
  return 0;
}

}  // namespace

void add_user_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<UserArgs>();
  CLI::App* cmd = app.add_subcommand(
      "user", "The lab's users and their roles: add, list, disable, enable, passwd");
  cmd->require_subcommand(1);
  const auto common = [&](CLI::App* c, int (*run)(const UserArgs&)) {
    add_db_option(c, args->db);
    c->callback([args, &action, run] { action = [args, run] { return run(*args); }; });
  };
  CLI::App* add = cmd->add_subcommand("add", "Add a user (a database's first: its administrator)");
  add->add_option("NAME", args->name, "The sign-in name, e.g. wang.li")->required();
  add->add_option("--full-name", args->full_name, "The name a certificate prints")->required();
  add->add_option("--role", args->roles,
                  "technician, reviewer, approver or administrator; several with commas")
      ->required();
  add->add_option("--password-file", args->password_file,
                  "The new user's password: this file's first line (default: typed twice)");
  add_user_option(add, args->acting, "An administrator (not for the first user)");
  common(add, user_add);
  add->footer(
      "Examples:\n  accelcal user add admin --full-name \"Zhao Min\" --role administrator --db "
      "lab.db\n  accelcal user add wang.li --full-name \"Wang Li\" --role technician --db lab.db "
      "--user admin");
  CLI::App* list = cmd->add_subcommand("list", "The users, their roles and whether active");
  list->add_flag("--json", args->json, "Write JSON instead of a table");
  common(list, user_list);
  list->footer("Example:\n  accelcal user list --db lab.db");
  for (const bool active : {false, true}) {
    CLI::App* c = cmd->add_subcommand(
        active ? "enable" : "disable",
        active ? "Let a disabled user sign in again" : "Stop a user signing in (never deleted)");
    c->add_option("NAME", args->name, "The user")->required();
    add_user_option(c, args->acting, "An administrator");
    common(
        c, active ? +[](const UserArgs& a) { return user_active(a, true); }
                  : +[](const UserArgs& a) { return user_active(a, false); });
    c->footer(std::string("Example:\n  accelcal user ") + (active ? "enable" : "disable") +
              " wang.li --db lab.db --user admin");
  }
  CLI::App* passwd = cmd->add_subcommand("passwd",
                                         "Set a user's password (one's own, or as an "
                                         "administrator anyone's)");
  passwd->add_option("NAME", args->name, "The user")->required();
  passwd->add_option("--password-file", args->password_file,
                     "The new password: this file's first line (default: typed twice)");
  add_user_option(passwd, args->acting, "The user itself, or an administrator");
  common(passwd, user_passwd);
  passwd->footer("Example:\n  accelcal user passwd wang.li --db lab.db --user wang.li");
}

}  // namespace accelcal::cli
