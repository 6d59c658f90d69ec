// Opening a postgresql:// database: the PostgreSQL back end is loaded from its module the first
// time one is asked for (postgresql_module.hpp).
#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "accelcal/core/error.hpp"
#include "postgresql_module.hpp"
#include "schema.hpp"

namespace accelcal::store::detail {

namespace {

constexpr const char* kModuleFile = "libaccelcal_store_postgresql.so";

// Where the module may be, in the order tried: ACCELCAL_POSTGRESQL_MODULE (a file), beside an
// installed program (PREFIX/bin/accelcal and PREFIX/LIBDIR/accelcal/), and the build tree.
std::vector<std::string> module_candidates() {
  std::vector<std::string> out;
  if (const char* env = std::getenv("ACCELCAL_POSTGRESQL_MODULE"); env != nullptr && *env) {
    out.emplace_back(env);
    return out;
  }
  char self[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n > 0) {
    const std::filesystem::path program(std::string(self, static_cast<std::size_t>(n)));
    out.push_back(
        (program.parent_path().parent_path() / ACCELCAL_INSTALL_LIBDIR / "accelcal" / kModuleFile)
            .string());
  }
  out.emplace_back(ACCELCAL_POSTGRESQL_MODULE_BUILT);
  return out;
}

struct Loaded {
  const PostgresqlModule* module = nullptr;
  std::string error;  ///< why there is none
};

Loaded load() {
  std::string tried;
  for (const std::string& path : module_candidates()) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
      tried += (tried.empty() ? "" : ", ") + path;
      continue;
    }
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      return {nullptr, "cannot load the PostgreSQL back end " + path + ": " + ::dlerror()};
    }
    using Entry = const PostgresqlModule* (*)();
    auto entry = reinterpret_cast<Entry>(::dlsym(handle, "accelcal_store_postgresql_module"));
    if (entry == nullptr) return {nullptr, path + " is not accelcal's PostgreSQL back end"};
    const PostgresqlModule* m = entry();
    if (std::strcmp(m->version, ACCELCAL_VERSION) != 0) {
      return {nullptr, path + " is the PostgreSQL back end of accelcal " + m->version +
                           ", this program is " + ACCELCAL_VERSION + ": install them together"};
    }
    return {m, ""};
  }
  return {nullptr, "PostgreSQL support is not installed: accelcal looked for its back end " +
                       std::string(kModuleFile) + " at " + tried +
                       " (set ACCELCAL_POSTGRESQL_MODULE to the file to use another place)"};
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
