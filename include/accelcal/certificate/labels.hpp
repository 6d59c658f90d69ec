// The words of a certificate's page, per language, from one catalogue file compiled into the
// library (src/certificate/labels.toml): every label, statement and unit name the page shows.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace accelcal::certificate {

/// The languages the catalogue has: en first, then the others in the file's order.
std::vector<std::string> label_languages();

/// Whether `language` has labels (en, zh).
bool has_labels(std::string_view language);

/// The keys of English that `language` lacks (none for a complete translation), each as
/// "section.key" or "key".
std::vector<std::string> missing_labels(std::string_view language);

/// A label that may be absent (a run's instrument role, a lab's own signatory role): null when
/// the language or the key is not in the catalogue.
const std::string* find_label(std::string_view language, std::string_view key);

/// One label: `key` is "title", "roles.dmm", ... Throws accelcal::Error for a language or key
/// the catalogue does not have.
const std::string& label(std::string_view language, std::string_view key);

}  // namespace accelcal::certificate
