// The PostgreSQL back end as a module of its own, libaccelcal_store_postgresql.so, loaded the
// first time a postgresql:// database is opened (docs/decisions/0017-postgresql-module.md):
// libpq brings 25 shared libraries (Kerberos, LDAP, TLS) whose loading cost every run of the
// program 6 ms of start-up, PostgreSQL or not. The module's own undefined symbols (the store's
// schema and text helpers, accelcal::Error) come from the program, which exports them.
#pragma once

#include <memory>
#include <string>

#include "schema.hpp"

namespace accelcal::store::detail {

/// What the module hands the program. `version` is the project version it was built with: a
/// module of another build is refused rather than called through a table that may not match.
struct PostgresqlModule {
  const char* version;
  std::unique_ptr<Backend> (*open)(const std::string& url, const std::string& location,
                                   Access access);
  void (*create_at_version)(const std::string& url, const std::string& location, int version);
};

}  // namespace accelcal::store::detail

/// The module's one entry point, found by name with dlsym.
extern "C" const accelcal::store::detail::PostgresqlModule* accelcal_store_postgresql_module();
