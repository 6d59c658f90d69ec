#include "accelcal/access/access.hpp"

#include <sodium.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "accelcal/core/error.hpp"
#include "accelcal/core/file.hpp"

namespace accelcal::access {

namespace {

void initialise_sodium() {
  if (sodium_init() < 0) throw Error("the password library (libsodium) cannot start");
}

// The first line of `path`, without its line end.
std::string first_line_of(const std::string& path) {
  const std::string text = file::read_text(path);
  std::string line = text.substr(0, text.find('\n'));
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return line;
}

// A line typed on the terminal with echo off.
std::string typed_secret(const std::string& prompt) {
  if (::isatty(STDIN_FILENO) == 0) {
    throw Error(
        "a password is needed and there is no terminal to type it on: set "
        "ACCELCAL_PASSWORD_FILE to a file (readable by you alone) whose first line is it");
  }
  std::cerr << prompt << std::flush;
  termios old{};
  ::tcgetattr(STDIN_FILENO, &old);
  termios silent = old;
  silent.c_lflag &= ~static_cast<tcflag_t>(ECHO);
  ::tcsetattr(STDIN_FILENO, TCSANOW, &silent);
  std::string line;
  std::getline(std::cin, line);
  ::tcsetattr(STDIN_FILENO, TCSANOW, &old);
  std::cerr << '\n';
  return line;
}

}  // namespace

// [RFC9106] Argon2id, through libsodium's crypto_pwhash_str (random salt, parameters stored).
std::string hash_password(std::string_view password) {
  initialise_sodium();
  char out[crypto_pwhash_STRBYTES];
  if (crypto_pwhash_str(out, password.data(), password.size(), crypto_pwhash_OPSLIMIT_INTERACTIVE,
                        crypto_pwhash_MEMLIMIT_INTERACTIVE) != 0) {
    throw Error("cannot hash the password: not enough memory (Argon2id needs 64 MiB)");
  }
  return out;
}

bool password_matches(const std::string& hash, std::string_view password) {
  initialise_sodium();
  return crypto_pwhash_str_verify(hash.c_str(), password.data(), password.size()) == 0;
}

// [SP800-63B] §5.1.1.2: at least 8 characters; a cap keeps the hash's input bounded.
void check_new_password(std::string_view password) {
  if (password.size() < 8) throw Error("a password has at least 8 characters");
  if (password.size() > 256) throw Error("a password has at most 256 characters");
}

std::vector<store::Role> roles_for(Action a) {
  using store::Role;
  switch (a) {
    case Action::run:
    case Action::import:
      return {Role::technician};
    case Action::void_run:
      return {Role::technician, Role::approver};
    case Action::issue:
    case Action::withdraw:
      return {Role::approver};
    case Action::manage_users:
      return {Role::administrator};
  }
  return {};
}

std::string_view describe(Action a) {
  switch (a) {
    case Action::run:
      return "run a campaign";
    case Action::import:
      return "import readings";
    case Action::issue:
      return "issue a certificate";
    case Action::withdraw:
      return "withdraw a certificate";
    case Action::void_run:
      return "make a run void";
    case Action::manage_users:
      return "manage users";
  }
  return "";
}

store::User sign_in(const store::Store& db, const std::string& name, std::string_view password) {
  const SourceLocation where{db.path(), 0, 0, "users"};
  const auto user = db.user(name);
  if (!user || !password_matches(user->password_hash, password)) {
    throw Error("user '" + name + "' and the password given do not match (check both)", where);
  }
  if (!user->active) {
    throw Error("user " + name + " is disabled: an administrator can enable it again", where);
  }
  return *user;
}

std::optional<store::User> authorise(store::Store& db, const std::string& name,
                                     const std::function<std::string()>& password, Action a) {
  const SourceLocation where{db.path(), 0, 0, "users"};
  if (db.users().empty()) {
    if (!name.empty()) {
      throw Error("--user " + name +
                      ": this database has no users yet (add the first, an administrator, with "
                      "accelcal user add)",
                  where);
    }
    return std::nullopt;
  }
  if (name.empty()) {
    throw Error(
        "this database has users: say who you are with --user NAME to " + std::string(describe(a)),
        where);
  }
  store::User user = sign_in(db, name, password());
  const std::vector<store::Role> allowed = roles_for(a);
  if (std::none_of(allowed.begin(), allowed.end(), [&](store::Role r) { return user.has(r); })) {
    throw Error("user " + name + " (" + store::roles_text(user.roles) + ") may not " +
                    std::string(describe(a)) + ": that needs the role" +
                    (allowed.size() > 1 ? "s " : " ") + store::roles_text(allowed) +
                    (allowed.size() > 1 ? " (either)" : ""),
                where);
  }
  db.set_actor(user.name);
  return user;
}

std::string read_password(const std::string& prompt) {
  if (const char* f = std::getenv("ACCELCAL_PASSWORD_FILE"); f != nullptr && *f != '\0') {
    return first_line_of(f);
  }
  return typed_secret(prompt);
}

std::string read_new_password(const std::string& path, const std::string& whose) {
  std::string password;
  if (!path.empty()) {
    password = first_line_of(path);
  } else {
    password = typed_secret("New password for " + whose + ": ");
    if (typed_secret("The same again: ") != password) {
      throw Error("the two passwords typed differ: nothing was changed");
    }
  }
  check_new_password(password);
  return password;
}

namespace {

void check_user_name(const std::string& name) {
  const auto ok = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '_' || c == '-';
  };
  if (name.empty() || name.size() > 64 || std::isalnum(static_cast<unsigned char>(name[0])) == 0 ||
      !std::all_of(name.begin(), name.end(), ok)) {
    throw Error("user name '" + name +
                "': write a letter or digit, then letters, digits, '.', '_' or '-' (at most 64)");
  }
}

store::User existing_user(const store::Store& db, const std::string& name) {
  auto u = db.user(name);
  if (!u)
    throw Error("no user " + name + " in the database", SourceLocation{db.path(), 0, 0, "users"});
  return *u;
}

}  // namespace

void add_user(store::Store& db, const std::string& name, const std::string& full_name,
              const std::vector<store::Role>& roles, std::string_view password) {
  check_user_name(name);
  if (full_name.empty()) throw Error("user " + name + ": give the full name a certificate prints");
  if (roles.empty()) throw Error("user " + name + ": give at least one role");
  const bool first = db.users().empty();
  if (first && std::find(roles.begin(), roles.end(), store::Role::administrator) == roles.end()) {
    throw Error(
        "the first user of a database is its administrator: give --role administrator "
        "(with other roles after a comma if this person also has them)",
        SourceLocation{db.path(), 0, 0, "users"});
  }
  check_new_password(password);
  store::User u{name, full_name, roles, hash_password(password), true, store::utc_now()};
  db.save_user(u, true, "user.add", full_name + "; roles " + store::roles_text(roles));
}

void set_active(store::Store& db, const std::string& name, bool active) {
  store::User u = existing_user(db, name);
  if (!active && u.active && u.has(store::Role::administrator)) {
    const auto users = db.users();
    const auto admins = std::count_if(users.begin(), users.end(), [](const store::User& x) {
      return x.active && x.has(store::Role::administrator);
    });
    if (admins <= 1) {
      throw Error("user " + name + " is the last active administrator: add or enable another first",
                  SourceLocation{db.path(), 0, 0, "users"});
    }
  }
  u.active = active;
  db.save_user(u, false, active ? "user.enable" : "user.disable", "");
}

void set_password(store::Store& db, const std::string& name, std::string_view password) {
  store::User u = existing_user(db, name);
  check_new_password(password);
  u.password_hash = hash_password(password);
  db.save_user(u, false, "user.passwd", "");
}

void authorise_password_change(store::Store& db, const std::string& acting,
                               const std::function<std::string()>& password,
                               const std::string& target) {
  if (!acting.empty() && acting == target) {
    db.set_actor(sign_in(db, acting, password()).name);
    return;
  }
  authorise(db, acting, password, Action::manage_users);
}

std::vector<store::Role> parse_roles(const std::string& text) {
  std::string bad;
  if (auto roles = store::parse_roles_text(text, bad)) return *roles;
  throw Error("--role: '" + bad +
              "' is not a role: technician, reviewer, approver or administrator (several with "
              "commas)");
}

std::vector<store::AuditEntry> audit_of(const std::vector<store::AuditEntry>& entries,
                                        const AuditFilter& f) {
  std::vector<store::AuditEntry> out;
  for (const auto& e : entries) {
    // A run's own entries, and those whose detail begins with it ("run 3, replaces ..."):
    // the certificates of the run. "run 1" is not "run 12".
    const std::string run = f.run ? "run " + std::to_string(*f.run) : "";
    if (f.run && e.object != run && e.detail != run && e.detail.rfind(run + ",", 0) != 0) {
      continue;
    }
    if (!f.certificate.empty() && e.object != "certificate " + f.certificate) continue;
    if (!f.user.empty() && e.user != f.user && e.object != "user " + f.user) continue;
    out.push_back(e);
  }
  return out;
}

AuditVerification verify_audit(const store::Store& db) {
  AuditVerification v;
  const auto entries = db.audit_trail();
  v.chain = store::check_audit_chain(entries);
  const auto recorded = [&](const std::string& object, const std::string& prefix) {
    return std::any_of(entries.begin(), entries.end(), [&](const store::AuditEntry& e) {
      return e.object == object && e.action.rfind(prefix, 0) == 0;
    });
  };
  const store::Store::AuditStart start = db.audit_start();
  for (const auto& r : db.runs()) {
    if (r.id < start.first_run) continue;
    const std::string object = "run " + std::to_string(r.id);
    if (!recorded(object, "run.start") && !recorded(object, "run.import"))
      v.unrecorded.push_back(object);
  }
  for (const auto& c : db.certificates()) {
    if (c.issued_utc < start.began_utc) continue;
    const std::string object = "certificate " + c.number;
    if (!recorded(object, "certificate.issue")) v.unrecorded.push_back(object);
  }
  return v;
}

}  // namespace accelcal::access
