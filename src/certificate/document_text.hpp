// Shared by the certificate's document and its page: where the page carries the document, and
// how a document's text and dates are read. Internal to the certificate library.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace accelcal::certificate::detail {

inline constexpr const char* kDocumentOpen =
    "<script type=\"application/json\" id=\"certificate-document\">";
inline constexpr const char* kDocumentClose = "</script>";

inline std::string text_of(const nlohmann::ordered_json& j, const char* key) {
  return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string();
}

// A date people read: 2026-12-18 (UTC), from 2026-12-18T14:21:36.044Z.
inline std::string date_of(const std::string& utc) {
  return utc.size() >= 10 ? utc.substr(0, 10) : utc;
}

}  // namespace accelcal::certificate::detail
