// The web view's HTTP server, the back end accelcal::serve_http (decision 0027): cpp-httplib
// brings OpenSSL's libssl, zlib and Brotli, and initialises OpenSSL as it is loaded, which a
// program that never serves need not do.
#pragma once

#include "accelcal/serve/server.hpp"

namespace accelcal::serve::detail {

/// What the back end hands the serve module. `open` binds the address (throwing accelcal::Error
/// saying what failed) and returns the server that the other functions take; `close` frees it.
struct ServeModule {
  void* (*open)(const ServeOptions& options);
  void (*close)(void* server);
  int (*port)(void* server);
  void (*run)(void* server);
  void (*stop)(void* server);
};

}  // namespace accelcal::serve::detail

/// The back end's one entry point: weak, null in a program without the back end.
extern "C" [[gnu::weak]] const accelcal::serve::detail::ServeModule* accelcal_serve_http_module();
