#include "accelcal/certificate/lab_profile.hpp"

#include <fmt/format.h>

#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include "accelcal/core/error.hpp"
#include "toml_reader.hpp"

namespace accelcal::certificate {

namespace {

bool allowed_literal(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '_' || c == '.' ||
         c == '/';
}

// One placeholder of a pattern: {year}, {seq} or {seq:0N}; returns the width (0: none) for seq.
struct Placeholder {
  bool year = false;
  int width = 0;
};

Placeholder parse_placeholder(const std::string& inner, const std::string& pattern) {
  if (inner == "year") return {true, 0};
  if (inner == "seq") return {false, 0};
  if (inner.size() == 6 && inner.rfind("seq:0", 0) == 0 && inner[5] >= '1' && inner[5] <= '9') {
    return {false, inner[5] - '0'};
  }
  throw Error(
      fmt::format("number pattern '{}': unknown placeholder {{{}}}: use {{year}}, {{seq}} "
                  "or {{seq:04}} (zero-padded to 4 digits)",
                  pattern, inner));
}

bool blank(const std::string& s) {
  return s.find_first_not_of(" \t\r\n") == std::string::npos;
}

// The role that authorises, as written in English or Chinese, case and outer blanks aside.
bool is_approver_role(std::string role) {
  role.erase(0, role.find_first_not_of(" \t"));
  role.erase(role.find_last_not_of(" \t") + 1);
  for (char& c : role) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return role == "approved by" || role == "批准人" || role == "批准";
}

// A signatory with a name and a role, neither blank: the certificate shows both.
Signatory read_signatory(const detail::TomlReader& rd, const toml::node& e) {
  const toml::table& t = rd.table(e, "signatory");
  rd.allow_only(t, "signatory", {"name", "role"});
  Signatory s{rd.string(t, "name", "signatory"), rd.string(t, "role", "signatory")};
  for (const auto& [key, value] : {std::pair{"name", &s.name}, std::pair{"role", &s.role}}) {
    if (blank(*value)) {
      rd.fail(*t.get(key), std::string("signatory.") + key,
              std::string("is empty: give the ") +
                  (key == std::string("name") ? "person's name" : "role, e.g. \"approved by\"") +
                  " as the certificate shows it");
    }
  }
  return s;
}

// [ISO17025] §7.8.2.1 (o): a certificate names who authorised it, so one signatory approves.
void check_someone_approves(const detail::TomlReader& rd, const toml::node& list,
                            const std::vector<Signatory>& all) {
  for (const Signatory& s : all) {
    if (is_approver_role(s.role)) return;
  }
  rd.fail(list, "signatory",
          "no signatory approves: give one [[signatory]] with role = \"approved by\" (批准人), "
          "the person who authorises the certificate (ISO/IEC 17025 7.8.2.1 o)");
}

}  // namespace

NumberPattern::NumberPattern(std::string text) : text_(std::move(text)) {
  bool has_seq = false;
  for (std::size_t i = 0; i < text_.size(); ++i) {
    if (text_[i] == '{') {
      const auto close = text_.find('}', i);
      if (close == std::string::npos) {
        throw Error(fmt::format("number pattern '{}': a '{{' without its '}}'", text_));
      }
      const Placeholder p = parse_placeholder(text_.substr(i + 1, close - i - 1), text_);
      by_year_ = by_year_ || p.year;
      has_seq = has_seq || !p.year;
      i = close;
    } else if (!allowed_literal(text_[i])) {
      throw Error(fmt::format(
          "number pattern '{}': character '{}' cannot be part of a certificate number (letters, "
          "digits and - _ . / only; a number goes into file names and the database)",
          text_, text_[i]));
    }
  }
  if (!has_seq) {
    throw Error(
        fmt::format("number pattern '{}' has no {{seq}}: every certificate needs a number "
                    "of its own (e.g. ACC-{{year}}-{{seq:04}})",
                    text_));
  }
}

std::string NumberPattern::format(int year, long seq) const {
  std::string out;
  for (std::size_t i = 0; i < text_.size(); ++i) {
    if (text_[i] != '{') {
      out += text_[i];
      continue;
    }
    const auto close = text_.find('}', i);
    const Placeholder p = parse_placeholder(text_.substr(i + 1, close - i - 1), text_);
    out += p.year ? fmt::format("{:04d}", year) : fmt::format("{:0{}d}", seq, p.width);
    i = close;
  }
  return out;
}

std::string_view to_string(DecisionRule r) {
  return r == DecisionRule::guarded_acceptance ? "guarded acceptance" : "simple acceptance";
}

std::string LabProfile::counter(int year) const {
  return numbering.counts_by_year() ? id + "/" + std::to_string(year) : id;
}

LabProfile parse_lab_profile(const std::string& text, const std::string& file) {
  detail::TomlReader rd(file);
  const toml::table root = rd.parse(text);
  rd.allow_only(root, "the lab profile", {"lab", "accreditation", "signatory", "certificate"});
  LabProfile p;
  p.file = file;
  const toml::table& lab = rd.table(rd.required(root, "lab", ""), "lab");
  rd.allow_only(lab, "lab",
                {"id", "name", "address", "country", "city", "email", "logo", "inventory"});
  if (lab.contains("inventory")) {
    const std::string inv = rd.string(lab, "inventory", "lab");
    const std::filesystem::path path(inv);
    p.inventory =
        path.is_absolute() ? inv : (std::filesystem::path(file).parent_path() / path).string();
  }
  p.id = rd.string(lab, "id", "lab");
  if (p.id.empty() || p.id.find_first_of("/ \t") != std::string::npos) {
    rd.fail(*lab.get("id"), "lab.id", "the lab's id must be a short key without spaces or '/'");
  }
  p.name = rd.string(lab, "name", "lab");
  p.address = rd.string(lab, "address", "lab");
  p.country = rd.optional_string(lab, "country", "lab");
  if (!p.country.empty() &&
      (p.country.size() != 2 || !std::isupper(static_cast<unsigned char>(p.country[0])) ||
       !std::isupper(static_cast<unsigned char>(p.country[1])))) {
    rd.fail(*lab.get("country"), "lab.country",
            "the country is an ISO 3166-1 code of two capital letters, e.g. \"CN\" or \"DE\"");
  }
  p.city = rd.optional_string(lab, "city", "lab");
  p.email = rd.optional_string(lab, "email", "lab");
  p.logo = rd.optional_string(lab, "logo", "lab");
  if (!p.logo.empty() && p.logo.rfind("data:image/", 0) != 0) {
    rd.fail(*lab.get("logo"), "lab.logo",
            "the logo is an inline image, a data:image/png;base64,... URL (nothing is fetched)");
  }
  if (const toml::node* a = root.get("accreditation")) {
    const toml::table& acc = rd.table(*a, "accreditation");
    rd.allow_only(acc, "accreditation", {"body", "number"});
    p.accreditation_body = rd.string(acc, "body", "accreditation");
    p.accreditation_number = rd.string(acc, "number", "accreditation");
  }
  const toml::node& s = rd.required(root, "signatory", "");
  const toml::array* list = s.as_array();
  if (list == nullptr || list->empty()) {
    rd.fail(s, "signatory", "give at least one [[signatory]] with name and role");
  }
  for (const toml::node& e : *list) p.signatories.push_back(read_signatory(rd, e));
  check_someone_approves(rd, s, p.signatories);
  if (const toml::node* c = root.get("certificate")) {
    const toml::table& cert = rd.table(*c, "certificate");
    rd.allow_only(cert, "certificate", {"number_pattern", "decision_rule", "language"});
    if (cert.contains("number_pattern")) {
      try {
        p.numbering = NumberPattern(rd.string(cert, "number_pattern", "certificate"));
      } catch (const Error& e) {
        rd.fail(*cert.get("number_pattern"), "certificate.number_pattern", e.message());
      }
    }
    if (cert.contains("decision_rule")) {
      const std::string r = rd.string(cert, "decision_rule", "certificate");
      if (r == "simple") {
        p.decision_rule = DecisionRule::simple_acceptance;
      } else if (r == "guarded") {
        p.decision_rule = DecisionRule::guarded_acceptance;
      } else {
        rd.fail(*cert.get("decision_rule"), "certificate.decision_rule",
                "decision_rule must be \"simple\" (w = 0) or \"guarded\" (w = U)");
      }
    }
    if (cert.contains("language")) {
      p.language = rd.string(cert, "language", "certificate");
      if (p.language != "en" && p.language != "zh") {
        rd.fail(*cert.get("language"), "certificate.language", "language must be \"en\" or \"zh\"");
      }
    }
  }
  return p;
}

LabProfile read_lab_profile(const std::string& path) {
  return parse_lab_profile(file::read_text(path), path);
}

}  // namespace accelcal::certificate
