// A fresh PostgreSQL database for a test, on the server that scripts/with-postgresql starts
// (`make test` and CI run the suite under it). ACCELCAL_TEST_POSTGRESQL holds the server's URL
// without a database; without it the PostgreSQL tests are skipped, unless
// ACCELCAL_REQUIRE_POSTGRESQL=1 (set by the script), where they fail: a suite that was meant
// to reach a server never passes by skipping it.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <pqxx/pqxx>
#include <string>

namespace accelcal::testing {

inline std::string postgresql_server() {
  const char* url = std::getenv("ACCELCAL_TEST_POSTGRESQL");
  return url != nullptr ? url : "";
}

inline bool postgresql_required() {
  const char* r = std::getenv("ACCELCAL_REQUIRE_POSTGRESQL");
  return r != nullptr && std::string(r) == "1";
}

/// Call at the start of a test (or in SetUp): skips or fails when there is no server.
#define ACCELCAL_NEED_POSTGRESQL()                                                         \
  do {                                                                                     \
    if (::accelcal::testing::postgresql_server().empty()) {                                \
      if (::accelcal::testing::postgresql_required())                                      \
        FAIL() << "ACCELCAL_REQUIRE_POSTGRESQL=1 but ACCELCAL_TEST_POSTGRESQL is not set"; \
      GTEST_SKIP() << "no PostgreSQL server: set ACCELCAL_TEST_POSTGRESQL "                \
                      "(scripts/with-postgresql does)";                                    \
    }                                                                                      \
  } while (0)

/// The role with a password that scripts/with-postgresql makes: its URL (without the password)
/// and the password; empty without the script.
inline std::string postgresql_password_url() {
  const char* url = std::getenv("ACCELCAL_TEST_POSTGRESQL_PW_URL");
  return url != nullptr ? url : "";
}
inline std::string postgresql_password() {
  const char* pw = std::getenv("ACCELCAL_TEST_POSTGRESQL_PASSWORD");
  return pw != nullptr ? pw : "";
}

/// As ACCELCAL_NEED_POSTGRESQL, for a test of the role with a password.
#define ACCELCAL_NEED_POSTGRESQL_PASSWORD_ROLE()                                                \
  do {                                                                                          \
    if (::accelcal::testing::postgresql_password_url().empty() ||                               \
        ::accelcal::testing::postgresql_password().empty()) {                                   \
      if (::accelcal::testing::postgresql_required())                                           \
        FAIL() << "scripts/with-postgresql set no password role";                               \
      GTEST_SKIP() << "no PostgreSQL role with a password (scripts/with-postgresql makes one)"; \
    }                                                                                           \
  } while (0)

/// Creates (dropping any earlier one) the database `name`, unique to this process, and
/// returns its URL.
inline std::string fresh_postgresql_database(const std::string& name) {
  std::string db = "t" + std::to_string(::getpid()) + "_";
  for (char c : name) db += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  pqxx::connection admin(postgresql_server() + "/postgres");
  pqxx::nontransaction t(admin);
  t.exec("DROP DATABASE IF EXISTS " + db);
  t.exec("CREATE DATABASE " + db);
  return postgresql_server() + "/" + db;
}

/// Runs `sql` on the database at `url` outside any transaction of the store's.
inline void postgresql_exec(const std::string& url, const std::string& sql) {
  pqxx::connection c(url);
  pqxx::nontransaction t(c);
  t.exec(sql);
}

}  // namespace accelcal::testing
