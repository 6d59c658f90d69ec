#include "accelcal/certificate/labels.hpp"

#include <toml++/toml.h>

#include <map>
#include <string>
#include <vector>

#include "accelcal/core/error.hpp"
#include "labels_data.hpp"

namespace accelcal::certificate {

namespace {

using Words = std::map<std::string, std::string, std::less<>>;

struct Catalogue {
  std::vector<std::string> languages;
  std::map<std::string, Words, std::less<>> words;
};

void collect(const toml::table& t, const std::string& prefix, Words& out) {
  for (auto&& [k, v] : t) {
    const std::string key = prefix + std::string(k.str());
    if (const toml::table* sub = v.as_table()) {
      collect(*sub, key + ".", out);
    } else if (const auto s = v.value<std::string>()) {
      out.emplace(key, *s);
    }
  }
}

// Parsed once; the file is compiled in, so a syntax error is a defect of the build (the label
// test fails on it).
const Catalogue& catalogue() {
  static const Catalogue c = [] {
    Catalogue out;
    const toml::table root =
        toml::parse(std::string_view(detail::kLabelsToml), std::string_view(detail::kLabelsName));
    out.languages.push_back("en");
    for (auto&& [k, v] : root) {
      const std::string lang(k.str());
      if (lang != "en") out.languages.push_back(lang);
      if (const toml::table* t = v.as_table()) collect(*t, "", out.words[lang]);
    }
    return out;
  }();
  return c;
}

}  // namespace

std::vector<std::string> label_languages() {
  return catalogue().languages;
}

bool has_labels(std::string_view language) {
  return catalogue().words.find(language) != catalogue().words.end();
}

std::vector<std::string> missing_labels(std::string_view language) {
  std::vector<std::string> out;
  const auto& all = catalogue().words;
  const auto lang = all.find(language);
  for (const auto& [key, text] : all.at("en")) {
    if (lang == all.end() || lang->second.find(key) == lang->second.end()) out.push_back(key);
  }
  return out;
}

const std::string* find_label(std::string_view language, std::string_view key) {
  const auto& all = catalogue().words;
  const auto lang = all.find(language);
  if (lang == all.end()) return nullptr;
  const auto w = lang->second.find(key);
  return w == lang->second.end() ? nullptr : &w->second;
}

const std::string& label(std::string_view language, std::string_view key) {
  const auto& all = catalogue().words;
  const auto lang = all.find(language);
  if (lang == all.end()) {
    throw Error("no certificate labels in language '" + std::string(language) +
                "': the languages are en and zh");
  }
  const auto w = lang->second.find(key);
  if (w == lang->second.end()) {
    throw Error("the certificate label '" + std::string(key) + "' is missing in language '" +
                std::string(language) + "' (" + detail::kLabelsName + ")");
  }
  return w->second;
}

}  // namespace accelcal::certificate
