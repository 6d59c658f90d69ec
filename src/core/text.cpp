#include "accelcal/core/text.hpp"

#include <fmt/format.h>
#include <iconv.h>
#include <openssl/evp.h>
#include <utf8proc.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <memory>
#include <vector>

#include "accelcal/core/error.hpp"

namespace accelcal::text {

namespace {

// The length of the well-formed UTF-8 sequence at s[i], or 0 if there is none ([RFC3629]
// §4, the table of well-formed byte sequences).
std::size_t sequence_length(std::string_view s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b0 = byte(i);
  if (b0 < 0x80) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xbf;  // the range of the second byte
  if (b0 >= 0xc2 && b0 <= 0xdf) {
    n = 2;
  } else if (b0 >= 0xe0 && b0 <= 0xef) {
    n = 3;
    if (b0 == 0xe0) lo = 0xa0;  // no overlong forms
    if (b0 == 0xed) hi = 0x9f;  // no surrogates
  } else if (b0 >= 0xf0 && b0 <= 0xf4) {
    n = 4;
    if (b0 == 0xf0) lo = 0x90;
    if (b0 == 0xf4) hi = 0x8f;  // nothing above U+10FFFF
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xbf) return 0;
  }
  return n;
}

bool is_control(unsigned char c, bool keep_tab) {
  return (c < 0x20 && !(keep_tab && c == '\t')) || c == 0x7f;
}

void append_escape(std::string& out, unsigned char c) {
  static const char* hex = "0123456789abcdef";
  out += "\\x";
  out += hex[c >> 4];
  out += hex[c & 0xf];
}

// The code points of valid UTF-8 text.
std::vector<utf8proc_int32_t> code_points(std::string_view s) {
  std::vector<utf8proc_int32_t> out;
  const auto* p = reinterpret_cast<const utf8proc_uint8_t*>(s.data());
  for (std::size_t i = 0; i < s.size();) {
    utf8proc_int32_t c = 0;
    const utf8proc_ssize_t n =
        utf8proc_iterate(p + i, static_cast<utf8proc_ssize_t>(s.size() - i), &c);
    if (n <= 0) break;
    out.push_back(c);
    i += static_cast<std::size_t>(n);
  }
  return out;
}

std::string to_utf8(const std::vector<utf8proc_int32_t>& cps) {
  std::string out;
  utf8proc_uint8_t buf[4];
  for (const auto c : cps) {
    const utf8proc_ssize_t n = utf8proc_encode_char(c, buf);
    out.append(reinterpret_cast<const char*>(buf), static_cast<std::size_t>(n));
  }
  return out;
}

// Unicode's White_Space property: the space separators, tab to carriage return, NEL.
bool is_white_space(utf8proc_int32_t c) {
  return (c >= 0x09 && c <= 0x0d) || c == 0x85 || utf8proc_category(c) == UTF8PROC_CATEGORY_ZS ||
         c == 0x2028 || c == 0x2029;
}

// Characters no name may hold: controls, format characters (zero-width space and joiners,
// the byte-order mark, bidirectional marks), line and paragraph separators, surrogates.
bool is_refused_in_name(utf8proc_int32_t c) {
  switch (utf8proc_category(c)) {
    case UTF8PROC_CATEGORY_CC:
    case UTF8PROC_CATEGORY_CF:
    case UTF8PROC_CATEGORY_ZL:
    case UTF8PROC_CATEGORY_ZP:
    case UTF8PROC_CATEGORY_CS:
      return true;
    default:
      return false;
  }
}

// A utf8proc result, freed with free().
std::string take_utf8proc(utf8proc_uint8_t* p) {
  if (p == nullptr) return {};
  const std::unique_ptr<utf8proc_uint8_t, decltype(&std::free)> hold(p, &std::free);
  return std::string(reinterpret_cast<const char*>(p));
}

}  // namespace

Name normalise_name(std::string_view s) {
  Name n;
  if (const std::size_t bad = first_invalid_utf8(s); bad != std::string_view::npos) {
    n.problem = fmt::format("byte {} is not UTF-8", bad + 1);
    return n;
  }
  std::vector<utf8proc_int32_t> cps = code_points(s);
  std::size_t first = 0;
  std::size_t last = cps.size();
  while (first < last && is_white_space(cps[first])) ++first;
  while (last > first && is_white_space(cps[last - 1])) --last;
  if (first == last) {
    n.problem = "it is empty";
    return n;
  }
  for (std::size_t i = first; i < last; ++i) {
    if (is_refused_in_name(cps[i])) {
      n.problem = fmt::format("character {} is U+{:04X} ({}), which no name may hold", i + 1,
                              static_cast<unsigned>(cps[i]), utf8proc_category_string(cps[i]));
      return n;
    }
  }
  const std::string trimmed =
      to_utf8(std::vector<utf8proc_int32_t>(cps.begin() + static_cast<std::ptrdiff_t>(first),
                                            cps.begin() + static_cast<std::ptrdiff_t>(last)));
  n.value = take_utf8proc(utf8proc_NFC(reinterpret_cast<const utf8proc_uint8_t*>(trimmed.c_str())));
  n.changed = n.value != s;
  return n;
}

std::string name_key(std::string_view s) {
  const std::string folded = take_utf8proc(
      utf8proc_NFKC_Casefold(reinterpret_cast<const utf8proc_uint8_t*>(std::string(s).c_str())));
  std::vector<utf8proc_int32_t> cps = code_points(folded);
  std::erase_if(cps, is_white_space);
  return to_utf8(cps);
}

std::size_t first_invalid_utf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = sequence_length(s, i);
    if (n == 0) return i;
    i += n;
  }
  return std::string_view::npos;
}

std::string printable(std::string_view s, bool keep_tab) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = sequence_length(s, i);
    const auto c = static_cast<unsigned char>(s[i]);
    if (n == 0 || (n == 1 && is_control(c, keep_tab))) {
      append_escape(out, c);
      ++i;
    } else {
      out.append(s.substr(i, n));
      i += n;
    }
  }
  return out;
}

bool needs_escaping(std::string_view s, bool keep_tab) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = sequence_length(s, i);
    if (n == 0 || (n == 1 && is_control(static_cast<unsigned char>(s[i]), keep_tab))) return true;
    i += n;
  }
  return false;
}

std::string to_utf8(std::string_view bytes, const std::string& encoding, const std::string& file) {
  std::string name;
  for (char c : encoding) name += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (name.empty() || name == "utf-8" || name == "utf8") return std::string(bytes);
  iconv_t cd = ::iconv_open("UTF-8", name.c_str());
  if (cd == reinterpret_cast<iconv_t>(-1)) {
    throw Error("unknown encoding '" + encoding +
                    "': give a name iconv knows (iconv -l lists them), e.g. gbk, gb18030, "
                    "latin1, windows-1252",
                SourceLocation{file, 0, 0, ""});
  }
  std::string out;
  out.resize(bytes.size() * 4 + 16);
  char* in = const_cast<char*>(bytes.data());
  std::size_t in_left = bytes.size();
  char* to = out.data();
  std::size_t out_left = out.size();
  const std::size_t rc = ::iconv(cd, &in, &in_left, &to, &out_left);
  const int err = errno;
  ::iconv_close(cd);
  if (rc == static_cast<std::size_t>(-1)) {
    const std::size_t at = bytes.size() - in_left;
    throw Error("the bytes at offset " + std::to_string(at) + " are not valid " + encoding +
                    (err == EINVAL ? " (the file ends inside a character)" : "") +
                    ": check the file's encoding",
                SourceLocation{file, 0, 0, ""});
  }
  out.resize(out.size() - out_left);
  return out;
}

// Base64 by OpenSSL's EVP block coder (decision 0010): one maintained implementation.
std::string base64_encode(std::string_view bytes) {
  std::string out(4 * ((bytes.size() + 2) / 3), '\0');
  const int n = ::EVP_EncodeBlock(reinterpret_cast<unsigned char*>(out.data()),
                                  reinterpret_cast<const unsigned char*>(bytes.data()),
                                  static_cast<int>(bytes.size()));
  out.resize(static_cast<std::size_t>(n));
  return out;
}

std::optional<std::string> base64_decode(std::string_view text) {
  std::string compact;
  compact.reserve(text.size());
  for (const char c : text) {
    if (c != ' ' && c != '\n' && c != '\r' && c != '\t') compact += c;
  }
  if (compact.size() % 4 != 0) return std::nullopt;
  std::string out(compact.size() / 4 * 3, '\0');
  const int n = ::EVP_DecodeBlock(reinterpret_cast<unsigned char*>(out.data()),
                                  reinterpret_cast<const unsigned char*>(compact.data()),
                                  static_cast<int>(compact.size()));
  if (n < 0) return std::nullopt;
  // EVP_DecodeBlock counts the padding's bytes as data: take them off again.
  std::size_t size = static_cast<std::size_t>(n);
  if (!compact.empty() && compact.back() == '=') --size;
  if (compact.size() >= 2 && compact[compact.size() - 2] == '=') --size;
  out.resize(size);
  return out;
}

namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1] ? 1 : 0)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string nearest_name(std::string_view word, const std::vector<std::string>& names,
                         std::size_t max_edits) {
  std::string best;
  std::size_t best_distance = max_edits + 1;
  for (const std::string& name : names) {
    const std::size_t d = edit_distance(word, name);
    if (d < best_distance) {
      best_distance = d;
      best = name;
    }
  }
  return best;
}

}  // namespace accelcal::text
