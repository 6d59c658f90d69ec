// Opening a postgresql:// database: the PostgreSQL back end is loaded from its module the first
// time one is asked for (postgresql_module.hpp).
#include <cstring>
#include <string>

#include "accelcal/core/error.hpp"
#include "module_loader.hpp"
#include "postgresql_module.hpp"
#include "schema.hpp"

namespace accelcal::store::detail {

namespace {

using accelcal::detail::ModuleFile;
using accelcal::detail::open_module;
using accelcal::detail::OpenedModule;

constexpr const char* kModuleFile = "libaccelcal_store_postgresql.so";

struct Loaded {
  const PostgresqlModule* module = nullptr;
  std::string error;  ///< why there is none
};

Loaded load() {
  const ModuleFile file{kModuleFile,
                        "ACCELCAL_POSTGRESQL_MODULE",
                        ACCELCAL_INSTALL_LIBDIR,
                        ACCELCAL_POSTGRESQL_MODULE_BUILT,
                        "accelcal_store_postgresql_module",
                        "PostgreSQL back end"};
  const OpenedModule opened = open_module(file);
  if (opened.missing) {
    return {nullptr, "PostgreSQL support is not installed: accelcal looked for its back end " +
                         std::string(kModuleFile) + " at " + opened.text +
                         " (set ACCELCAL_POSTGRESQL_MODULE to the file to use another place)"};
  }
  if (opened.entry == nullptr) return {nullptr, opened.text};
  using Entry = const PostgresqlModule* (*)();
  const PostgresqlModule* m = reinterpret_cast<Entry>(opened.entry)();
  if (std::strcmp(m->version, ACCELCAL_VERSION) != 0) {
    return {nullptr, opened.text + " is the PostgreSQL back end of accelcal " + m->version +
                         ", this program is " + ACCELCAL_VERSION + ": install them together"};
  }
  return {m, ""};
}

// Loaded once; the module stays loaded for the program's life.
const PostgresqlModule& module(const std::string& location) {
  static const Loaded loaded = load();
  if (loaded.module == nullptr) throw Error(loaded.error, SourceLocation{location, 0, 0, ""});
  return *loaded.module;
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
