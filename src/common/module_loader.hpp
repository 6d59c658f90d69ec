// A module of the program: a shared library of its own, loaded the first time it is needed, so
// that the libraries it brings are not loaded by every run (the PostgreSQL back end, decision
// 0017; the Digital Calibration Certificate, decision 0020; the web view's HTTP server and the
// spreadsheet writer, decision 0021). Its undefined symbols are the
// program's, which exports them (--export-dynamic, src/CMakeLists.txt). Internal.
#pragma once

#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <cstring>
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

/// A module whose entry point returns `const Module*`, a struct whose first member is the
/// project version it was built with; `module` is null when it could not be had, and `error`
/// says why.
template <class Module>
struct LoadedModule {
  const Module* module = nullptr;
  std::string error;
};

/// Opens the module, calls its entry point and checks that it was built with this program's
/// version (`version`). The messages name the module (`m.what`), where it was looked for and
/// the variable that names another file.
template <class Module>
LoadedModule<Module> load_module(const ModuleFile& m, const char* version) {
  const OpenedModule opened = open_module(m);
  if (opened.missing) {
    return {nullptr, "the " + m.what + " is not installed: accelcal looked for " + m.file + " at " +
                         opened.text + " (set " + m.env + " to the file to use another place)"};
  }
  if (opened.entry == nullptr) return {nullptr, opened.text};
  using Entry = const Module* (*)();
  const Module* module = reinterpret_cast<Entry>(opened.entry)();
  if (std::strcmp(module->version, version) != 0) {
    return {nullptr, opened.text + " is the " + m.what + " of accelcal " + module->version +
                         ", this program is " + version + ": install them together"};
  }
  return {module, ""};
}

}  // namespace accelcal::detail
