// A module of the program: a shared library of its own, loaded the first time it is needed, so
// that the libraries it brings are not loaded by every run (the PostgreSQL back end, decision
// 0017; the Digital Calibration Certificate, decision 0020). Its undefined symbols are the
// program's, which exports them (--export-dynamic, src/CMakeLists.txt). Internal.
#pragma once

#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace accelcal::detail {

struct ModuleFile {
  const char* file;    ///< e.g. libaccelcal_store_postgresql.so
  const char* env;     ///< a variable naming another file to use
  const char* libdir;  ///< the install's library directory, relative to its prefix
  const char* built;   ///< where the build tree has it
  const char* entry;   ///< its one entry point, found by name
  std::string what;    ///< for messages: "PostgreSQL back end"
};

struct OpenedModule {
  void* entry = nullptr;  ///< the entry point; null when the module was not found or opened
  bool missing = false;   ///< not found anywhere: `text` lists where it was looked for
  std::string text;       ///< the file opened; else why none was (or where it was looked for)
};

/// Where the module may be, in the order tried: the variable's file, beside an installed
/// program (PREFIX/bin/accelcal and PREFIX/LIBDIR/accelcal/), and the build tree.
inline std::vector<std::string> module_candidates(const ModuleFile& m) {
  std::vector<std::string> out;
  if (const char* env = std::getenv(m.env); env != nullptr && *env) {
    out.emplace_back(env);
    return out;
  }
  char self[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n > 0) {
    const std::filesystem::path program(std::string(self, static_cast<std::size_t>(n)));
    out.push_back((program.parent_path().parent_path() / m.libdir / "accelcal" / m.file).string());
  }
  out.emplace_back(m.built);
  return out;
}

/// Opens the first candidate that exists and finds its entry point.
inline OpenedModule open_module(const ModuleFile& m) {
  std::string tried;
  for (const std::string& path : module_candidates(m)) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
      tried += (tried.empty() ? "" : ", ") + path;
      continue;
    }
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      return {nullptr, false, "cannot load the " + m.what + " " + path + ": " + ::dlerror()};
    }
    void* entry = ::dlsym(handle, m.entry);
    if (entry == nullptr) return {nullptr, false, path + " is not accelcal's " + m.what};
    return {entry, false, path};
  }
  return {nullptr, true, tried};
}

}  // namespace accelcal::detail
