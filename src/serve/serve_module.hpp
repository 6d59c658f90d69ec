// The web view's HTTP server as a module of its own, libaccelcal_serve_http.so, loaded when
// `accelcal serve` starts (decision 0021): cpp-httplib brings OpenSSL's libssl and libcrypto,
// zlib and Brotli, and initialises OpenSSL as it is loaded, which cost every run of the program
// about 5 ms of start-up, serving or not. Its undefined symbols (the live pages, the analysis,
// the store, accelcal::Error) are the program's, which exports them.
#pragma once

#include "accelcal/serve/server.hpp"

namespace accelcal::serve::detail {

/// What the module hands the program; `version` is the project version it was built with.
/// `open` binds the address (throwing accelcal::Error saying what failed) and returns the server
/// that the other functions take; `close` frees it.
struct ServeModule {
  const char* version;
  void* (*open)(const ServeOptions& options);
  void (*close)(void* server);
  int (*port)(void* server);
  void (*run)(void* server);
  void (*stop)(void* server);
};

}  // namespace accelcal::serve::detail

/// The module's one entry point, found by name with dlsym.
extern "C" const accelcal::serve::detail::ServeModule* accelcal_serve_http_module();
