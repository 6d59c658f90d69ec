// The SQLite back end's thin layer over the C API (private): errors as accelcal::Error naming
// the database (a full disk and a damaged file said as such), SQL run at once, and a prepared
// statement finalised on scope exit.
#pragma once

#include <sqlite3.h>

#include <optional>
#include <string>

#include "accelcal/core/error.hpp"
#include "schema.hpp"

namespace accelcal::store::detail {

inline bool is_full(int rc) {
  return (rc & 0xff) == SQLITE_FULL;
}

inline constexpr const char* kDamaged =
    "the database is damaged ({}); nothing was changed. accelcal db check lists every problem; "
    "restore the file from a backup (accelcal db backup)";

[[noreturn]] inline void fail(const std::string& path, const std::string& what, int rc) {
  if ((rc & 0xff) == SQLITE_CORRUPT) {
    std::string message = kDamaged;
    message.replace(message.find("{}"), 2, sqlite3_errstr(rc));
    throw Error(message, SourceLocation{path, 0, 0, ""});
  }
  throw Error(database_message(what, is_full(rc)), SourceLocation{path, 0, 0, ""});
}

inline void exec(sqlite3* db, const std::string& path, const std::string& sql) {
  char* err = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err);
  if (rc != SQLITE_OK) {
    const std::string m = err != nullptr ? err : sqlite3_errstr(rc);
    sqlite3_free(err);
    fail(path, ": " + m, rc);
  }
}

// A prepared statement, finalised on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::string& path) : db_(db), path_(path) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s_, nullptr) != SQLITE_OK) raise("prepare");
  }
  ~Statement() { sqlite3_finalize(s_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement& bind(int i, long v) {
    sqlite3_bind_int64(s_, i, v);
    return *this;
  }
  Statement& bind(int i, double v) {
    sqlite3_bind_double(s_, i, v);
    return *this;
  }
  Statement& bind(int i, const std::string& v) {
    sqlite3_bind_text(s_, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind(int i, const std::optional<double>& v) {
    if (v) return bind(i, *v);
    sqlite3_bind_null(s_, i);
    return *this;
  }
  /// true: a row is ready.
  bool step() {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    raise("write", rc);
  }
  void reset() {
    sqlite3_reset(s_);
    sqlite3_clear_bindings(s_);
  }
  long integer(int c) const { return static_cast<long>(sqlite3_column_int64(s_, c)); }
  double real(int c) const { return sqlite3_column_double(s_, c); }
  std::optional<long> optional_integer(int c) const {
    if (sqlite3_column_type(s_, c) == SQLITE_NULL) return std::nullopt;
    return integer(c);
  }
  std::optional<double> optional_real(int c) const {
    if (sqlite3_column_type(s_, c) == SQLITE_NULL) return std::nullopt;
    return real(c);
  }
  std::string text(int c) const {
    const auto* p = sqlite3_column_text(s_, c);
    return p != nullptr ? reinterpret_cast<const char*>(p) : "";
  }

 private:
  [[noreturn]] void raise(const char* what, int rc = SQLITE_ERROR) {
    const int code = is_full(rc) ? rc : sqlite3_errcode(db_);
    fail(path_, " " + std::string(what) + ": " + sqlite3_errmsg(db_), code);
  }
  sqlite3* db_;
  std::string path_;
  sqlite3_stmt* s_ = nullptr;
};

}  // namespace accelcal::store::detail
