// The PostgreSQL back end's face to the store (decision 0027): accelcal::store_postgresql,
// libpqxx inside, whose libpq brings 25 shared libraries (Kerberos, LDAP, TLS) that a program
// which never opens a postgresql:// database need not load.
#pragma once

#include <memory>
#include <string>

#include "schema.hpp"

namespace accelcal::store::detail {

/// What the back end hands the store.
struct PostgresqlModule {
  std::unique_ptr<Backend> (*open)(const std::string& url, const std::string& location,
                                   Access access);
  void (*create_at_version)(const std::string& url, const std::string& location, int version);
};

}  // namespace accelcal::store::detail

/// The back end's one entry point: weak, null in a program without the back end.
extern "C" [[gnu::weak]] const accelcal::store::detail::PostgresqlModule*
accelcal_store_postgresql_module();
