// Reading a DCC ([DCC312]), ours or another lab's: validated against the schema first, then its
// identification, laboratory, items and every quantity of its measurement results, whatever
// D-SI form it takes (real, hybrid, constant, list, XML list).
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "accelcal/certificate/dcc.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/core/text.hpp"
#include "dcc_parts.hpp"
#include "xml.hpp"

namespace accelcal::certificate {

namespace {

using xml::child;
using xml::children;
using xml::text_of;

// A dcc:textType's content in `lang`, else the one without a language, else the first.
std::string text_in(const xmlNode* text, const std::string& lang) {
  const auto contents = children(text, "content");
  for (const xmlNode* c : contents)
    if (xml::attribute_of(c, "lang") == lang) return text_of(c);
  for (const xmlNode* c : contents)
    if (xml::attribute_of(c, "lang").empty()) return text_of(c);
  return contents.empty() ? std::string() : text_of(contents.front());
}

double number_of(const xmlNode* n) {
  return std::strtod(text_of(n).c_str(), nullptr);  // the schema checked its form (xs:double)
}

std::optional<double> optional_number(const xmlNode* n) {
  if (n == nullptr) return std::nullopt;
  return number_of(n);
}

std::vector<std::string> words_of(const xmlNode* n) {
  std::istringstream in(text_of(n));
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// si:real, si:constant: the value, its unit, and an expanded uncertainty where it has one.
DccValue real_of(const xmlNode* r) {
  DccValue v;
  v.label = text_of(child(r, "label", true));
  v.value = number_of(child(r, "value", true));
  v.unit = text_of(child(r, "unit", true));
  if (const xmlNode* u = child(r, "expandedUnc", true)) {
    v.expanded_uncertainty = optional_number(child(u, "uncertainty", true));
    v.coverage_factor = optional_number(child(u, "coverageFactor", true));
    v.coverage_probability = optional_number(child(u, "coverageProbability", true));
  }
  return v;
}

// si:realListXMLList: lists of values, units and uncertainties side by side (a single unit or
// uncertainty standing for all).
std::vector<DccValue> xml_list_of(const xmlNode* l) {
  const auto values = words_of(child(l, "valueXMLList", true));
  const auto units = words_of(child(l, "unitXMLList", true));
  const auto labels = words_of(child(l, "labelXMLList", true));
  const xmlNode* unc = child(l, "expandedUncXMLList", true);
  const auto u = words_of(child(unc, "uncertaintyXMLList", true));
  const auto k = words_of(child(unc, "coverageFactorXMLList", true));
  const auto p = words_of(child(unc, "coverageProbabilityXMLList", true));
  auto at = [](const std::vector<std::string>& w, std::size_t i) -> const std::string* {
    if (w.empty()) return nullptr;
    return &w[std::min(i, w.size() - 1)];
  };
  std::vector<DccValue> out;
  for (std::size_t i = 0; i < values.size(); ++i) {
    DccValue v;
    v.value = std::strtod(values[i].c_str(), nullptr);
    if (const auto* s = at(units, i)) v.unit = *s;
    if (const auto* s = at(labels, i)) v.label = *s;
    if (const auto* s = at(u, i)) v.expanded_uncertainty = std::strtod(s->c_str(), nullptr);
    if (const auto* s = at(k, i)) v.coverage_factor = std::strtod(s->c_str(), nullptr);
    if (const auto* s = at(p, i)) v.coverage_probability = std::strtod(s->c_str(), nullptr);
    out.push_back(std::move(v));
  }
  return out;
}

// The values of one D-SI element of a dcc:quantity.
void values_of(const xmlNode* si, std::vector<DccValue>& out) {
  const std::string_view kind = xml::name_in(si, xml::kSiNamespace);
  if (kind == "real" || kind == "constant") {
    out.push_back(real_of(si));
  } else if (kind == "hybrid" || kind == "list") {
    for (const xmlNode* c = si->children; c != nullptr; c = c->next) values_of(c, out);
  } else if (kind == "realListXMLList") {
    for (auto& v : xml_list_of(si)) out.push_back(std::move(v));
  }
}

DccQuantity quantity_of(const xmlNode* q, const std::string& result, const std::string& lang) {
  DccQuantity out;
  out.result = result;
  out.name = text_in(child(q, "name"), lang);
  out.ref_type = xml::attribute_of(q, "refType");
  out.line = static_cast<int>(xmlGetLineNo(q));
  if (const xmlNode* none = child(q, "noQuantity")) out.text = text_in(none, lang);
  for (const xmlNode* c = q->children; c != nullptr; c = c->next) values_of(c, out.values);
  return out;
}

// A dcc:data or dcc:list: its quantities, its lists' quantities, its texts.
void quantities_in(const xmlNode* data, const std::string& result, const std::string& lang,
                   std::vector<DccQuantity>& out) {
  for (const xmlNode* c = data != nullptr ? data->children : nullptr; c != nullptr; c = c->next) {
    const std::string_view kind = xml::name_in(c, xml::kDccNamespace);
    if (kind == "quantity") {
      out.push_back(quantity_of(c, result, lang));
    } else if (kind == "list") {
      quantities_in(c, result, lang, out);
    } else if (kind == "text") {
      DccQuantity t;
      t.result = result;
      t.text = text_in(c, lang);
      t.line = static_cast<int>(xmlGetLineNo(c));
      out.push_back(std::move(t));
    }
  }
}

bool names_recalibration(std::string ref_type) {
  std::transform(ref_type.begin(), ref_type.end(), ref_type.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return ref_type.find("recalibration") != std::string::npos ||
         ref_type.find("nextcalibration") != std::string::npos;
}

void read_core(const xmlNode* core, Dcc& d) {
  d.country = text_of(child(core, "countryCodeISO3166_1"));
  for (const xmlNode* l : children(core, "usedLangCodeISO639_1")) d.languages.push_back(text_of(l));
  d.number = text_of(child(core, "uniqueIdentifier"));
  d.begin_date = text_of(child(core, "beginPerformanceDate"));
  d.end_date = text_of(child(core, "endPerformanceDate"));
  if (const xmlNode* p = child(core, "previousReport")) {
    d.replaces = text_of(child(p, "referralID"));
    d.replaces_sha256 = text_of(child(p, "value"));
  }
}

void read_admin(const xmlNode* admin, const std::string& lang, Dcc& d) {
  read_core(child(admin, "coreData"), d);
  for (const xmlNode* s : children(child(admin, "dccSoftware"), "software")) {
    d.software += (d.software.empty() ? "" : "; ") + text_in(child(s, "name"), lang) + " " +
                  text_of(child(s, "release"));
  }
  d.laboratory =
      text_in(child(child(child(admin, "calibrationLaboratory"), "contact"), "name"), lang);
  d.customer = text_in(child(child(admin, "customer"), "name"), lang);
  for (const xmlNode* i : children(child(admin, "items"), "item")) {
    DccItem item;
    item.name = text_in(child(i, "name"), lang);
    item.manufacturer = text_in(child(child(i, "manufacturer"), "name"), lang);
    item.model = text_of(child(i, "model"));
    for (const xmlNode* id : children(child(i, "identifications"), "identification")) {
      const std::string name = text_in(child(id, "name"), lang);
      item.identifications.emplace_back(name.empty() ? text_of(child(id, "issuer")) : name,
                                        text_of(child(id, "value")));
    }
    d.items.push_back(std::move(item));
  }
  for (const xmlNode* s : children(child(admin, "statements"), "statement")) {
    const xmlNode* date = child(s, "date");
    if (date != nullptr && names_recalibration(xml::attribute_of(s, "refType"))) {
      d.recalibration_date = text_of(date);
    }
  }
}

void read_results(const xmlNode* root, const std::string& lang, Dcc& d) {
  for (const xmlNode* m : children(child(root, "measurementResults"), "measurementResult")) {
    for (const xmlNode* r : children(child(m, "results"), "result")) {
      quantities_in(child(r, "data"), text_in(child(r, "name"), lang), lang, d.quantities);
    }
  }
}

std::string schema_problems(const std::vector<xml::Problem>& problems) {
  std::string out;
  const std::size_t shown = std::min<std::size_t>(problems.size(), 20);
  for (std::size_t i = 0; i < shown; ++i) {
    out += fmt::format("\n  line {}: {}", problems[i].line, problems[i].message);
  }
  if (shown < problems.size()) out += fmt::format("\n  ... and {} more", problems.size() - shown);
  return out;
}

}  // namespace

Dcc dcc_detail::read(std::string_view text, const std::string& file, const std::string& language) {
  const xml::Doc doc = xml::parse(text, file);
  if (const auto problems = xml::validate(doc.get()); !problems.empty()) {
    throw Error(
        fmt::format("not a valid DCC 3.1.2 document: the schema finds {} problem{}:{}",
                    problems.size(), problems.size() == 1 ? "" : "s", schema_problems(problems)),
        SourceLocation{file, static_cast<std::size_t>(std::max(problems.front().line, 0)), 0, ""});
  }
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  Dcc d;
  d.file = file;
  d.schema_version = xml::attribute_of(root, "schemaVersion");
  read_admin(child(root, "administrativeData"), language, d);
  read_results(root, language, d);
  if (const xmlNode* page = child(root, "document")) {
    d.embedded_mime_type = text_of(child(page, "mimeType"));
    d.embedded = text::base64_decode(text_of(child(page, "dataBase64"))).value_or("");
  }
  return d;
}

}  // namespace accelcal::certificate
