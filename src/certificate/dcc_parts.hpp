// The parts of a DCC shared by its administrative data and its measurement results (private):
// texts in every language, D-SI numbers and quantities ([DCC312], [DSI210]).
#pragma once

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "accelcal/certificate/dcc.hpp"
#include "accelcal/certificate/dcc_json.hpp"
#include "accelcal/certificate/labels.hpp"
#include "xml.hpp"

namespace accelcal::certificate::dcc_detail {

using xml::Element;

/// Every text element is in both languages of the catalogue, whatever the page's language:
/// the English and the Chinese certificate share one DCC ([DCC312] usedLangCodeISO639_1).
const std::vector<std::string>& languages();

/// dcc:`element` with one dcc:content per language, each `text_in(language)`.
template <class TextIn>
Element words_by(Element parent, const char* element, TextIn text_in) {
  Element t = parent.add(element);
  for (const auto& lang : languages()) t.add("content", text_in(lang)).attribute("lang", lang);
  return t;
}

/// dcc:`element` with the catalogue's label `key` in every language.
Element words(Element parent, const char* element, std::string_view key);

/// A text as the lab, the plan or the inventory writes it (a name, an address): one
/// dcc:content in no particular language.
Element as_written(Element parent, const char* element, const std::string& text);

/// `name`, or "not stated" in `lang` where it is empty.
std::string name_or_not_stated(const std::string& lang, const std::string& name);

/// A label with its {placeholders} filled.
template <class... Args>
std::string fill(const std::string& lang, std::string_view key, Args&&... args) {
  return fmt::format(fmt::runtime(label(lang, key)), std::forward<Args>(args)...);
}

/// An instrument's role in `lang` (roles.*), or as the run recorded it.
std::string role_in(const std::string& lang, const std::string& role);

/// A number in D-SI's decimal form: the shortest text that reads back to the same double.
std::string number(double v);

/// An si:real with its label, value, unit and, where given, its expanded uncertainty (k, p).
void si_real(Element parent, const std::string& label_text, double value, const char* unit,
             const std::optional<double>& expanded = std::nullopt, double k = 1.0, double p = 0.0);

/// A value in a coefficient's reported unit (mA/g, µg, µg/g², µg/g³, µrad) as an si:hybrid:
/// its SI form first, then as reported.
void hybrid(Element parent, const std::string& label_text, const std::string& unit, double value,
            const std::optional<double>& expanded = std::nullopt, double k = 1.0, double p = 0.0);

/// dcc:software of accelcal in `list` (a dccSoftware or usedSoftware), from the document's
/// calibration.software ("accelcal 0.1.0 (commit ...)").
void software(Element list, const nlohmann::ordered_json& document);

/// The DCC of a certificate's document and page (dcc_xml, in the module).
std::string write(const nlohmann::ordered_json& document, const std::string& html);

/// A DCC read and validated (read_dcc, in the module).
Dcc read(std::string_view xml, const std::string& file, const std::string& language);

/// The measurement results of a certificate's document, one per set point.
void measurement_results(Element root, const nlohmann::ordered_json& document);

}  // namespace accelcal::certificate::dcc_detail
