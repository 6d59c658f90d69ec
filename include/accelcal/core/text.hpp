// Text that enters from outside (instruments' replies, files): checked as UTF-8, and made
// printable where it is kept or shown, so that what is stored and printed is always valid.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace accelcal::text {

/// The offset of the first byte that is not part of well-formed UTF-8 (RFC 3629: no overlong
/// forms, no surrogates, nothing above U+10FFFF), or npos when all of `s` is valid.
std::size_t first_invalid_utf8(std::string_view s);

inline bool is_valid_utf8(std::string_view s) {
  return first_invalid_utf8(s) == std::string_view::npos;
}

/// `s` with every byte that is not valid UTF-8, and every control character (C0, DEL; tab
/// kept when `keep_tab`), written as a visible `\xNN` escape; a backslash stays as it is.
std::string printable(std::string_view s, bool keep_tab = false);

/// Whether `printable(s)` would change `s`.
bool needs_escaping(std::string_view s, bool keep_tab = false);

/// A serial number or unit name as it is kept: in Unicode normalisation form C, white space
/// around it trimmed. When it cannot be one, `value` is empty and `problem` says why: not
/// UTF-8, empty, or holding a control, format (zero-width, bidirectional) or line-separator
/// character, named by its code point and position.
struct Name {
  std::string value;
  std::string problem;
  bool changed = false;  ///< `value` differs from the text given (normalised or trimmed)
};
Name normalise_name(std::string_view s);

/// The key that two names share when they differ only by case, width (full-width forms),
/// other compatibility forms or white space: NFKC case-folded, white space removed. Names with
/// one key and different spellings are possible duplicates of one unit.
std::string name_key(std::string_view s);

/// `bytes` in the character encoding `encoding` (an iconv name: gbk, gb18030, latin1,
/// windows-1252, utf-16, ...; utf-8 or an empty name leaves them as they are) as UTF-8.
/// Throws accelcal::Error naming `file` for an encoding iconv does not know, or a byte
/// sequence that is not valid in it (with its offset).
std::string to_utf8(std::string_view bytes, const std::string& encoding, const std::string& file);

/// `bytes` in Base64 (RFC 4648, one line, with padding).
std::string base64_encode(std::string_view bytes);
/// The bytes of Base64 text (spaces and line breaks ignored), or nothing when it is not Base64.
std::optional<std::string> base64_decode(std::string_view text);

/// Of `names`, the one nearest to `word` in Levenshtein distance (insertions, deletions and
/// substitutions of bytes) if it is within `max_edits`, else empty: what "did you mean" offers
/// for a mistyped command or key. The first of equally near names is taken.
std::string nearest_name(std::string_view word, const std::vector<std::string>& names,
                         std::size_t max_edits);

}  // namespace accelcal::text
