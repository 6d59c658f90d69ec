#include "crypto.hpp"

#include <dlfcn.h>
#include <openssl/opensslv.h>

#include <string>

#include "accelcal/core/error.hpp"

namespace accelcal::detail {

namespace {

#define ACCELCAL_STRINGIFY2(x) #x
#define ACCELCAL_STRINGIFY(x) ACCELCAL_STRINGIFY2(x)
// The shared library of the OpenSSL whose headers this is compiled with.
constexpr const char* kLibrary = "libcrypto.so." ACCELCAL_STRINGIFY(OPENSSL_SHLIB_VERSION);

struct Loaded {
  Crypto functions{};
  std::string error;  // why there are none
};

template <class F>
bool find(void* handle, const char* name, F& f) {
  f = reinterpret_cast<F>(::dlsym(handle, name));
  return f != nullptr;
}

Loaded load() {
  Loaded out;
  void* handle = ::dlopen(kLibrary, RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    out.error = std::string("cannot load OpenSSL's ") + kLibrary +
                " (for SHA-256 and Base64): " + ::dlerror() + "; install it (Debian: libssl3)";
    return out;
  }
  Crypto& c = out.functions;
  for (const auto& [name, ok] :
       {std::pair{"EVP_Digest", find(handle, "EVP_Digest", c.digest)},
        std::pair{"EVP_sha256", find(handle, "EVP_sha256", c.sha256)},
        std::pair{"EVP_EncodeBlock", find(handle, "EVP_EncodeBlock", c.encode_block)},
        std::pair{"EVP_DecodeBlock", find(handle, "EVP_DecodeBlock", c.decode_block)}}) {
    if (!ok) {
      out.error = std::string(kLibrary) + " has no " + name + ": it is not the OpenSSL " +
                  ACCELCAL_STRINGIFY(OPENSSL_SHLIB_VERSION) + " this program was built for";
      return out;
    }
  }
  return out;
}

}  // namespace

const Crypto& crypto() {
  static const Loaded loaded = load();
  if (!loaded.error.empty()) throw Error(loaded.error);
  return loaded.functions;
}

}  // namespace accelcal::detail
