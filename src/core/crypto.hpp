// OpenSSL's libcrypto, loaded the first time a hash or a Base64 text is made: linked into the
// program, it cost every run about 2.7 ms of start-up (decision 0021), and most runs need
// neither. The functions are OpenSSL's own, found by name; their types come from its headers,
// so that a changed signature fails to compile. Internal to core.
#pragma once

#include <openssl/evp.h>

namespace accelcal::detail {

struct Crypto {
  decltype(&::EVP_Digest) digest;
  decltype(&::EVP_sha256) sha256;
  decltype(&::EVP_EncodeBlock) encode_block;
  decltype(&::EVP_DecodeBlock) decode_block;
};

/// Loaded once, for the program's life. Throws accelcal::Error naming the library and why it
/// could not be loaded.
const Crypto& crypto();

}  // namespace accelcal::detail
