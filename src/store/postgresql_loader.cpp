// Opening a postgresql:// database: through the PostgreSQL back end (postgresql_module.hpp)
// where the program links it.
#include <string>

#include "accelcal/core/error.hpp"
#include "backend.hpp"
#include "postgresql_module.hpp"
#include "schema.hpp"

namespace accelcal::store::detail {

namespace {

const PostgresqlModule& module(const std::string& location) {
  if (accelcal_store_postgresql_module == nullptr) {
    throw Error(accelcal::detail::missing_backend("PostgreSQL back end", "store_postgresql",
                                                  "ACCELCAL_WITH_POSTGRESQL"),
                SourceLocation{location, 0, 0, ""});
  }
  return *accelcal_store_postgresql_module();
}

}  // namespace

std::unique_ptr<Backend> open_postgresql(const std::string& url, const std::string& location,
                                         Access access) {
  return module(location).open(url, location, access);
}

void create_postgresql_at_version(const std::string& url, const std::string& location,
                                  int version) {
  module(location).create_at_version(url, location, version);
}

}  // namespace accelcal::store::detail
